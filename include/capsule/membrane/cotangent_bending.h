#ifndef capsule_membrane_cotangent_bending_h
#define capsule_membrane_cotangent_bending_h

#include <capsule/membrane/bending_force.h>

#include <vector>

namespace Capsule
{
  /**
   * The cotangent-Laplacian bending energy (Meyer et al. 2003): the mean
   * curvature normal at node i is K_i / (2 A_i), K_i = sum_j (cot alpha_ij
   * + cot beta_ij)(x_i - x_j), A_i the mixed Voronoi area (the Voronoi
   * region where the triangles are not obtuse, halves and quarters where
   * they are), and Q_i = K_i . N_i / |N_i| with N_i the area-weighted
   * normal, so that H keeps its sign when c_0 != 0.
   */
  class CotangentBending : public BendingForce
  {
  public:
    CotangentBending(const ShellMesh &mesh, double kappa, double c0);

  private:
    void
    accumulate(const Eigen::Matrix3Xd &positions) override;

    void
    add_nodal_force(const Eigen::Matrix3Xd &positions,
                    Eigen::Matrix3Xd       &forces) const override;

    /** K_i and N_i of the last accumulate(). */
    Eigen::Matrix3Xd laplacian, normal;
  };
} // namespace Capsule

#endif
