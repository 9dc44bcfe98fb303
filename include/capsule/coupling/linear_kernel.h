#ifndef capsule_coupling_linear_kernel_h
#define capsule_coupling_linear_kernel_h

#include <capsule/coupling/kernel.h>

namespace Capsule
{
  /** the 2-point hat, phi(r) = 1 - |r| for |r| < 1: trilinear interpolation,
   * the narrowest support. */
  class LinearKernel : public Kernel
  {
  public:
    double
    weight(double r) const override;

    unsigned int
    support() const override;
  };
} // namespace Capsule

#endif
