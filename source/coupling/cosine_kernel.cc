#include <capsule/coupling/cosine_kernel.h>

#include <cmath>

namespace Capsule
{
  double
  CosineKernel::weight(const double r) const
  {
    return std::abs(r) < 2. ? 0.25 * (1. + std::cos(0.5 * M_PI * r)) : 0.;
  }



  unsigned int
  CosineKernel::support() const
  {
    return 2;
  }
} // namespace Capsule
