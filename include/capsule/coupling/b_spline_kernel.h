#ifndef capsule_coupling_b_spline_kernel_h
#define capsule_coupling_b_spline_kernel_h

#include <capsule/coupling/kernel.h>

#include <memory>

namespace Capsule
{
  /**
   * The centred cardinal B-spline of degree 2 or 3 (support 3h or 4h).
   * B-splines satisfy B_n'(r) = B_(n-1)(r + 1/2) - B_(n-1)(r - 1/2), so the
   * divergence-conforming kernel interpolates a staggered velocity
   * component with B_3 along its own direction and B_2 across it: the
   * continuous divergence of the interpolated field is then the B_2-weighted
   * sum of the discrete cell divergences, zero for a projected field
   * (the tensor-product form of the divergence-preserving interpolation of
   * Bao, Donev, Griffith, McQueen and Peskin, J. Comput. Phys. 2017).
   */
  class BSplineKernel : public Kernel
  {
  public:
    /** @p degree 2 or 3; @p divergence_conforming (degree 3 only) gives
     * transverse() the degree-2 companion. */
    explicit BSplineKernel(unsigned int degree,
                           bool         divergence_conforming = false);

    double
    weight(double r) const override;

    /** 2 for both degrees (B_2 is zero at one end of the 4-point stencil). */
    unsigned int
    support() const override;

    const Kernel &
    transverse() const override;

  private:
    const unsigned int             degree;
    std::unique_ptr<BSplineKernel> companion;
  };
} // namespace Capsule

#endif
