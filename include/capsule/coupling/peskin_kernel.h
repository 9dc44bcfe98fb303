#ifndef capsule_coupling_peskin_kernel_h
#define capsule_coupling_peskin_kernel_h

#include <capsule/coupling/kernel.h>

namespace Capsule
{
  /** Peskin's 4-point kernel, phi(r) = (3 - 2|r| + sqrt(1 + 4|r| - 4r^2))/8 for
   * |r| <= 1 and (5 - 2|r| - sqrt(-7 + 12|r| - 4r^2))/8 for 1 <= |r| < 2: also
   * the even-odd sums are 1/2, which suppresses grid-scale noise. */
  class PeskinKernel : public Kernel
  {
  public:
    double
    weight(double r) const override;

    unsigned int
    support() const override;
  };
} // namespace Capsule

#endif
