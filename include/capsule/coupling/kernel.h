#ifndef capsule_coupling_kernel_h
#define capsule_coupling_kernel_h

#include <capsule/base/option.h>

#include <memory>
#include <string>

namespace Capsule
{
  /** 'Kernel': the regularized delta function of the coupling. */
  enum class KernelType
  {
    cosine,
    peskin_4_point,
    linear,
    cubic_b_spline,
    divergence_conforming_b_spline
  };

  inline const OptionNames<KernelType> &
  option_names(KernelType)
  {
    static const OptionNames<KernelType> names = {
      {KernelType::cosine, "cosine"},
      {KernelType::peskin_4_point, "peskin 4-point"},
      {KernelType::linear, "linear"},
      {KernelType::cubic_b_spline, "cubic B-spline"},
      {KernelType::divergence_conforming_b_spline,
       "divergence-conforming B-spline"}};
    return names;
  }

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

    /** The kernel across the direction of a staggered velocity component
     * (for component c: this one along c, transverse() along the others).
     * This kernel itself, except for a divergence-conforming pair. */
    virtual const Kernel &
    transverse() const;

    /** The kernel of @p type (or of its parameter name). Add a kernel here
     * (one file, one enum value and one case). */
    static std::unique_ptr<Kernel>
    create(const Option<KernelType> &type);
  };
} // namespace Capsule

#endif
