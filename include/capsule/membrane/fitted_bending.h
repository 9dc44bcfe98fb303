#ifndef capsule_membrane_fitted_bending_h
#define capsule_membrane_fitted_bending_h

#include <capsule/membrane/bending_force.h>

#include <vector>

namespace Capsule
{
  /**
   * Bending from a local fit: at every node a quartic height function over
   * its tangent plane is fitted by least squares to the nodes within two
   * edges, the tangent plane refined once to the fit's own, and H, the
   * Gaussian curvature K and the surface Laplacian of H taken from it. The
   * nodal force is the continuum shape equation times a third of the
   * node's triangles' area,
   *   f_i = kappa [2 Delta H + (2H - c0)(2H^2 - 2K + c0 H)] n_i A_i,
   * and the energy (kappa/2) sum_i A_i (2H_i - c0)^2 with the fitted H_i.
   *
   * Why: no gradient of a discrete energy on the icosphere's irregular
   * nodes has a nodal force that converges pointwise (doc/membrane.md); a
   * quartic fit depends on where the nodes lie, not on how they are
   * connected, and its fourth derivatives converge at order 1 on any mesh
   * of bounded shape. The price: the force is not a gradient, so its total
   * force and torque vanish only to the discretization error and the
   * energy is not conserved exactly by the force.
   */
  class FittedBending : public BendingForce
  {
  public:
    /** Throws if a node has fewer than 14 nodes within two edges (a fit of
     * the 14 coefficients needs them; any icosphere from level 1 has 15). */
    FittedBending(const ShellMesh &mesh, double kappa, double c0);

    /** Throws: a non-uniform c0 adds gradient terms to the shape equation
     * that this force does not have. */
    void
    prefer_curvature_of(const Eigen::Matrix3Xd &shape) override;

  private:
    void
    accumulate(const Eigen::Matrix3Xd &positions) override;

    void
    add_nodal_force(const Eigen::Matrix3Xd &positions,
                    Eigen::Matrix3Xd       &forces) const override;

    /** The nodes within two edges of node i: ring[ring_start[i]] to
     * ring[ring_start[i + 1]], the first neighbours' count in n_first[i]. */
    std::vector<unsigned int> ring_start, ring, n_first;

    /** The fit's normal, K and Delta H at each node, of the last
     * accumulate(). */
    Eigen::Matrix3Xd    normal;
    std::vector<double> gauss, laplacian_of_mean;
  };
} // namespace Capsule

#endif
