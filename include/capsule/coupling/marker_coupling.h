#ifndef capsule_coupling_marker_coupling_h
#define capsule_coupling_marker_coupling_h

#include <capsule/coupling/kernel.h>
#include <capsule/fluid/lattice_layout.h>

#include <Eigen/Core>

#include <array>
#include <limits>
#include <utility>
#include <vector>

namespace Capsule
{
  /**
   * Spreading and interpolation between membrane nodes and the grid
   * (paper eq. 10) through the lattice, without any point search. update()
   * finds, for every node X_j, the first lattice point of its stencil and
   * the 1D kernel weights per direction (3 x 2s values for a support of s);
   * spread() and interpolate() then reuse them:
   *   f(x_q) += F_j prod_d phi_d / (h_x h_y h_z)   (force density),
   *   U_j     = sum_q u(x_q) prod_d phi_d           (D Delta V = prod phi).
   * With the same weights the two are adjoint:
   * sum_q f_q . u_q Delta V = sum_j F_j . U_j. Periodic directions wrap; a
   * stencil that would reach a wall point is refused. The membrane is
   * replicated on every rank: every rank spreads every node onto its own z
   * layers, and interpolates at the nodes it moves (a node range).
   */
  class MarkerCoupling
  {
  public:
    /** Nodes, or lattice layers, [first, second). */
    using IndexRange = std::pair<unsigned int, unsigned int>;

    /** Every node, or every layer. */
    static constexpr IndexRange all_indices =
      {0u, std::numeric_limits<unsigned int>::max()};

    /** @p lower is the position of lattice point (0, 0, 0). */
    MarkerCoupling(const LatticeLayout         &layout,
                   const std::array<double, 3> &lower,
                   const Kernel                &kernel);

    /** The same with kernel @p kernels[d] along direction d (a staggered
     * component's divergence-conforming pair). */
    MarkerCoupling(const LatticeLayout                 &layout,
                   const std::array<double, 3>         &lower,
                   const std::array<const Kernel *, 3> &kernels);

    /** Stencils and weights for @p positions; throws std::runtime_error
     * naming the node if a stencil reaches a wall or leaves the box. */
    void
    update(const Eigen::Matrix3Xd &positions);

    /** Nodes of the last update(). */
    unsigned int
    n_nodes() const
    {
      return first.size();
    }

    /** Adds the spread nodal forces @p forces to @p density, at the
     * lattice points of the z layers @p layers (one rank's k-slab; every
     * node contributes to them, in node order: on every layer the result
     * is the whole spreading's to the bit). */
    void
    spread(const Eigen::Matrix3Xd             &forces,
           std::array<std::vector<double>, 3> &density,
           const IndexRange                   &layers = all_indices) const;

    /** The same for component @p c alone: the staggered grid spreads each
     * component onto its own lattice. */
    void
    spread(const Eigen::Matrix3Xd &forces,
           std::vector<double>    &density,
           unsigned int            c,
           const IndexRange       &layers = all_indices) const;

    /** The velocity @p u interpolated at @p nodes (sized 3 x nodes; the
     * other columns are left as they are). */
    void
    interpolate(const std::array<std::vector<double>, 3> &u,
                Eigen::Matrix3Xd                         &velocities,
                const IndexRange &nodes = all_indices) const;

    /** Row @p c of @p velocities (sized 3 x nodes) from component @p u, at
     * @p nodes. */
    void
    interpolate(const std::vector<double> &u,
                Eigen::Matrix3Xd          &velocities,
                unsigned int               c,
                const IndexRange          &nodes = all_indices) const;

  private:
    /** Adds components [c_begin, c_end) of @p forces to density[c] on
     * the z layers @p layers. */
    void
    spread_components(const Eigen::Matrix3Xd        &forces,
                      const std::array<double *, 3> &density,
                      unsigned int                   c_begin,
                      unsigned int                   c_end,
                      const IndexRange              &layers) const;

    /** Rows [c_begin, c_end) of @p velocities from u[c], at @p nodes. */
    void
    interpolate_components(const std::array<const double *, 3> &u,
                           Eigen::Matrix3Xd                    &velocities,
                           unsigned int                         c_begin,
                           unsigned int                         c_end,
                           const IndexRange                    &nodes) const;

    const LatticeLayout                &layout;
    std::array<double, 3>               lower;
    const std::array<const Kernel *, 3> kernels;
    /** Half the stencil points per direction, the largest support(). */
    const unsigned int half_width;
    const unsigned int width; ///< stencil points per direction
    /** Per node and direction: the first stencil index (unwrapped). */
    std::vector<std::array<int, 3>> first;
    /** Per node: width weights for x, then y, then z. */
    std::vector<double> weights;
  };
} // namespace Capsule

#endif
