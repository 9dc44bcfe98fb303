#include <capsule/coupling/b_spline_kernel.h>

#include <cmath>
#include <stdexcept>

namespace Capsule
{
  BSplineKernel::BSplineKernel(const unsigned int degree,
                               const bool         divergence_conforming)
    : degree(degree)
  {
    if (degree != 2 && degree != 3)
      throw std::logic_error("BSplineKernel: degree must be 2 or 3.");
    if (divergence_conforming)
      {
        if (degree != 3)
          throw std::logic_error(
            "BSplineKernel: the divergence-conforming pair is (3, 2).");
        companion = std::make_unique<BSplineKernel>(2);
      }
  }



  double
  BSplineKernel::weight(const double r) const
  {
    const double a = std::abs(r);
    if (degree == 2)
      {
        if (a < 0.5)
          return 0.75 - a * a;
        if (a < 1.5)
          return 0.5 * (1.5 - a) * (1.5 - a);
        return 0.;
      }
    if (a < 1.)
      return 2. / 3. - a * a + 0.5 * a * a * a;
    if (a < 2.)
      return (2. - a) * (2. - a) * (2. - a) / 6.;
    return 0.;
  }



  unsigned int
  BSplineKernel::support() const
  {
    return 2;
  }



  const Kernel &
  BSplineKernel::transverse() const
  {
    return companion ? *companion : *this;
  }
} // namespace Capsule
