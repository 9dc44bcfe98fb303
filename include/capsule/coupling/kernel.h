#ifndef capsule_coupling_kernel_h
#define capsule_coupling_kernel_h

#include <memory>
#include <string>

namespace Capsule
{
  /**
   * A one-dimensional regularized delta function phi(r), r in grid
   * spacings; the 3D kernel is D(x) = prod_d phi((x_d - X_d)/h_d) / h_d
   * (paper eq. 9). Every kernel here sums to one over the grid points,
   * sum_i phi(r - i) = 1 for all r, so spreading conserves force.
   */
  class Kernel
  {
  public:
    virtual ~Kernel() = default;

    /** phi(r); zero for |r| >= support(). */
    virtual double
    weight(double r) const = 0;

    /** Half-width of the support in grid spacings (1 or 2): the stencil
     * has 2 support() points per direction. */
    virtual unsigned int
    support() const = 0;

    /** "cosine" (eq. 9), "peskin 4-point" or "linear". Add a kernel here
     * (one file and one line). */
    static std::unique_ptr<Kernel>
    create(const std::string &name);
  };
} // namespace Capsule

#endif
