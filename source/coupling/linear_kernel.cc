#include <capsule/coupling/linear_kernel.h>

#include <cmath>

namespace Capsule
{
  double
  LinearKernel::weight(const double r) const
  {
    const double a = std::abs(r);
    return a < 1. ? 1. - a : 0.;
  }



  unsigned int
  LinearKernel::support() const
  {
    return 1;
  }
} // namespace Capsule
