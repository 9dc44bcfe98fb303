#ifndef capsule_membrane_juelicher_bending_h
#define capsule_membrane_juelicher_bending_h

#include <capsule/membrane/bending_force.h>

namespace Capsule
{
  /**
   * Juelicher's (1996) discrete bending energy: the integrated mean
   * curvature of node i is Q_i = sum_j l_ij theta_ij over its edges, with
   * theta the signed angle between the two triangles' normals (> 0 where
   * the surface is convex), and its area A_i a third of its triangles'.
   * Exact on a cylinder's facets, it needs no normal at the node; only the
   * edges' lengths and dihedral angles enter.
   */
  class JuelicherBending : public BendingForce
  {
  public:
    JuelicherBending(const ShellMesh &mesh, double kappa, double c0);

  private:
    void
    accumulate(const Eigen::Matrix3Xd &positions) override;

    void
    add_nodal_force(const Eigen::Matrix3Xd &positions,
                    Eigen::Matrix3Xd       &forces) const override;
  };
} // namespace Capsule

#endif
