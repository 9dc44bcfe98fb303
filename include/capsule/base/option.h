#ifndef capsule_base_option_h
#define capsule_base_option_h

#include <capsule/base/input_error.h>

#include <deal.II/base/patterns.h>

#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace Capsule
{
  /** The parameter-file names of the values of an enum. */
  template <typename Enum>
  using OptionNames = std::vector<std::pair<Enum, std::string>>;

  /**
   * A choice among named alternatives, stored as its enum. Reading a
   * parameter file or assigning a name converts it once (an unknown name
   * throws InputError listing the allowed ones), so the code that acts on
   * the choice switches on an enum and never compares strings.
   *
   * The names come from a function `option_names(Enum)` found next to the
   * enum (argument-dependent lookup); they are also the parameter file's
   * Patterns::Selection, through the Patterns::Tools::Convert below, so an
   * entry bound with ParameterHandler::add_parameter needs no pattern.
   */
  template <typename Enum>
  class Option
  {
  public:
    Option(const Enum value)
      : value(value)
    {}

    Option(const std::string &name)
      : value(parse(name))
    {}

    Option(const char *name)
      : value(parse(name))
    {}

    operator Enum() const
    {
      return value;
    }

    /** The name in the parameter file. */
    const std::string &
    name() const
    {
      for (const auto &[v, n] : option_names(Enum{}))
        if (v == value)
          return n;
      throw std::logic_error("an Option holds an enum value without a name");
    }

    /** The allowed names, separated by '|' (Patterns::Selection). */
    static std::string
    selection()
    {
      std::string names;
      for (const auto &entry : option_names(Enum{}))
        names += (names.empty() ? "" : "|") + entry.second;
      return names;
    }

  private:
    static Enum
    parse(const std::string &name)
    {
      for (const auto &[v, n] : option_names(Enum{}))
        if (n == name)
          return v;
      throw InputError("<" + name + "> is not one of: " + selection() + ".");
    }

    Enum value;
  };



  template <typename Enum>
  std::ostream &
  operator<<(std::ostream &out, const Option<Enum> &option)
  {
    return out << option.name();
  }
} // namespace Capsule



namespace dealii::Patterns::Tools
{
  /** Lets ParameterHandler::add_parameter bind an Option directly. */
  template <typename Enum>
  struct Convert<Capsule::Option<Enum>>
  {
    static std::unique_ptr<Patterns::PatternBase>
    to_pattern()
    {
      return std::make_unique<Patterns::Selection>(
        Capsule::Option<Enum>::selection());
    }

    static std::string
    to_string(const Capsule::Option<Enum> &option,
              const Patterns::PatternBase & = *to_pattern())
    {
      return option.name();
    }

    static Capsule::Option<Enum>
    to_value(const std::string &s,
             const Patterns::PatternBase & = *to_pattern())
    {
      return Capsule::Option<Enum>(s);
    }
  };
} // namespace dealii::Patterns::Tools

#endif
