#ifndef capsule_base_linear_map_h
#define capsule_base_linear_map_h

#include <utility>

namespace Capsule
{
  /**
   * A linear map given by a callable apply(dst, src), with the vmult()
   * that deal.II's Krylov solvers ask of an operator or a preconditioner.
   * Held by value, so a solve allocates nothing for it, unlike a
   * LinearOperator's std::function members.
   */
  template <typename Apply>
  struct LinearMap
  {
    Apply apply;

    template <typename VectorType>
    void
    vmult(VectorType &dst, const VectorType &src) const
    {
      apply(dst, src);
    }
  };

  /** The LinearMap of @p apply. */
  template <typename Apply>
  LinearMap<Apply>
  linear_map(Apply apply)
  {
    return {std::move(apply)};
  }
} // namespace Capsule

#endif
