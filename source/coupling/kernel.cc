#include <capsule/coupling/cosine_kernel.h>
#include <capsule/coupling/kernel.h>
#include <capsule/coupling/linear_kernel.h>
#include <capsule/coupling/peskin_kernel.h>

#include <stdexcept>

namespace Capsule
{
  std::unique_ptr<Kernel>
  Kernel::create(const std::string &name)
  {
    if (name == "cosine")
      return std::make_unique<CosineKernel>();
    if (name == "peskin 4-point")
      return std::make_unique<PeskinKernel>();
    if (name == "linear")
      return std::make_unique<LinearKernel>();
    throw std::logic_error("Kernel::create: <" + name +
                           "> is in the parameter pattern but not here.");
  }
} // namespace Capsule
