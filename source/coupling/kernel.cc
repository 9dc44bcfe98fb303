#include <capsule/coupling/b_spline_kernel.h>
#include <capsule/coupling/cosine_kernel.h>
#include <capsule/coupling/kernel.h>
#include <capsule/coupling/linear_kernel.h>
#include <capsule/coupling/peskin_kernel.h>

#include <stdexcept>

namespace Capsule
{
  std::unique_ptr<Kernel>
  Kernel::create(const Option<KernelType> &type)
  {
    switch (type)
      {
        case KernelType::cosine:
          return std::make_unique<CosineKernel>();
        case KernelType::peskin_4_point:
          return std::make_unique<PeskinKernel>();
        case KernelType::linear:
          return std::make_unique<LinearKernel>();
        case KernelType::cubic_b_spline:
          return std::make_unique<BSplineKernel>(3);
        case KernelType::divergence_conforming_b_spline:
          return std::make_unique<BSplineKernel>(3, true);
      }
    throw std::logic_error("Kernel::create: no kernel for <" + type.name() +
                           ">.");
  }



  const Kernel &
  Kernel::transverse() const
  {
    return *this;
  }
} // namespace Capsule
