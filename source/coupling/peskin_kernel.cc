#include <capsule/coupling/peskin_kernel.h>

#include <cmath>

namespace Capsule
{
  double
  PeskinKernel::weight(const double r) const
  {
    const double a = std::abs(r);
    if (a <= 1.)
      return (3. - 2. * a + std::sqrt(1. + 4. * a - 4. * a * a)) / 8.;
    if (a < 2.)
      return (5. - 2. * a -
              std::sqrt(std::max(-7. + 12. * a - 4. * a * a, 0.))) /
             8.;
    return 0.;
  }



  unsigned int
  PeskinKernel::support() const
  {
    return 2;
  }
} // namespace Capsule
