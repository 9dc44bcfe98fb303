#ifndef capsule_fluid_adaptive_adaptive_coupling_h
#define capsule_fluid_adaptive_adaptive_coupling_h

#include <capsule/coupling/kernel.h>
#include <capsule/fluid/adaptive/adaptive_grid.h>

#include <deal.II/lac/trilinos_vector.h>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace Capsule
{
  /**
   * Spreading and interpolation (paper eq. 10) between membrane nodes and
   * the finest-level vertices of an AdaptiveGrid, through its index by
   * integer coordinates: no point search. Every stencil vertex is an
   * unconstrained finest vertex (the grid's check), so the kernel sees a
   * uniform lattice. The membrane is replicated; each rank adds the
   * contributions of the stencil DoFs it owns (periodic copies that are
   * constrained are left to the rank owning the unconstrained one), so
   * spreading needs no communication and interpolation one sum over the
   * ranks per call.
   *   f_i += F_j prod_d phi_d / h^3 (force density at the DoF),
   *   U_j  = sum_i u_i prod_d phi_d,
   * adjoint with the finest cell volume as weight: sum_i f_i . u_i h^3 =
   * sum_j F_j . U_j.
   */
  class AdaptiveCoupling
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /** @p kernel in every direction (Q1 velocity lives on the vertices). */
    AdaptiveCoupling(const AdaptiveGrid &grid, const Kernel &kernel);

    /** Stencil DoFs and weights for @p positions, from the grid's current
     * index: call after every re-mesh and every node move. @p prove (one
     * reduction over the ranks): throw std::runtime_error naming the node if
     * a stencil vertex is not an owned-or-ghost finest vertex anywhere (the
     * grid must be adapted); needed once per mesh, as the band's margin
     * covers the motion until the next re-mesh. */
    void
    update(const Eigen::Matrix3Xd &positions, bool prove = true);

    /** Adds the spread nodal forces to @p density (owned entries). */
    void
    spread(const Eigen::Matrix3Xd &forces,
           std::array<Vector, 3>  &density) const;

    /** The velocity @p u at the nodes (owned entries suffice), on every
     * rank. */
    void
    interpolate(const std::array<Vector, 3> &u,
                Eigen::Matrix3Xd            &velocities) const;

  private:
    const AdaptiveGrid &grid;
    const Kernel       &kernel;
    const unsigned int  width;
    /** Per node, width^3 entries: the owned unconstrained DoF of each
     * stencil vertex (x fastest) or invalid, and its weight. */
    std::vector<dealii::types::global_dof_index> dofs;
    std::vector<double>                          weights;
    /** Per stencil vertex, whether this rank holds it (update()'s proof). */
    std::vector<unsigned int> found;
    unsigned int              n_nodes = 0;
  };
} // namespace Capsule

#endif
