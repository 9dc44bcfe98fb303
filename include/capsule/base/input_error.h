#ifndef capsule_base_input_error_h
#define capsule_base_input_error_h

#include <stdexcept>
#include <string>

namespace Capsule
{
  /**
   * Bad user input (a parameter, a file, a mesh). Distinct from deal.II's
   * Assert so that main() can print the message alone and exit non-zero
   * before any work starts; the message must say what is wrong, where, and
   * what would be allowed.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {}
  };
} // namespace Capsule

#endif
