#ifndef capsule_coupling_cosine_kernel_h
#define capsule_coupling_cosine_kernel_h

#include <capsule/coupling/kernel.h>

namespace Capsule
{
  /** the paper's cosine kernel (eq. 9), phi(r) = (1 + cos(pi r / 2)) / 4 for
   * |r| < 2: smooth, support 4h. */
  class CosineKernel : public Kernel
  {
  public:
    double
    weight(double r) const override;

    unsigned int
    support() const override;
  };
} // namespace Capsule

#endif
