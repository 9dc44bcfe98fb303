#ifndef capsule_membrane_elastic_force_h
#define capsule_membrane_elastic_force_h

#include <capsule/membrane/constitutive_law.h>
#include <capsule/membrane/force_area.h>
#include <capsule/membrane/shell_mesh.h>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace Capsule
{
  /**
   * Elastic nodal forces of the membrane by constant-strain triangles (paper
   * eqs. 11-14). Each triangle is mapped to its own plane in the reference
   * configuration; the in-plane deformation gradient F (3x2) is constant on
   * it, the principal stretches are the singular values of F, and the nodal
   * force is F_a = -A_e^0 dW/dx_a, the exact gradient of the discrete energy
   * sum_e A_e^0 W(lambda_1, lambda_2). This equals the edge-traction sum of
   * eq. 14 for flat elements, and makes energy, forces and tensions
   * consistent by construction. With ForceArea::current the force of each
   * triangle is scaled by its area ratio J (the convention of some
   * front-tracking codes, for comparison with them): no longer a gradient.
   *
   * Each component of the mesh (capsule) may carry its own law. The
   * reference geometry (area and shape-function gradients per triangle)
   * is computed once; compute() allocates nothing.
   */
  class ElasticForce
  {
  public:
    /** The state of one triangle, for output and diagnostics. */
    struct ElementState
    {
      double          lambda_1, lambda_2; ///< principal stretches, l1 >= l2
      double          tau_1, tau_2;       ///< principal Cauchy tensions
      Eigen::Vector3d direction_1;        ///< current direction of lambda_1
      Eigen::Vector3d direction_2;        ///< current direction of lambda_2
      double          reference_area;
      /** min(tau_1, tau_2) < 0 beyond round-off (1e-10 of the modulus). */
      bool compressive;
    };

    /** Keeps references to @p mesh and @p law; both must outlive this. */
    ElasticForce(const ShellMesh       &mesh,
                 const ConstitutiveLaw &law,
                 ForceArea              force_area = ForceArea::reference);

    /** The law @p laws[k] on component k of @p mesh (one per component);
     * the mesh and the laws must outlive this. */
    ElasticForce(const ShellMesh                            &mesh,
                 const std::vector<const ConstitutiveLaw *> &laws,
                 ForceArea force_area = ForceArea::reference);

    /**
     * Writes the nodal forces for @p positions (3 x n_nodes) into @p forces
     * (resized if needed) and returns the elastic energy.
     */
    double
    compute(const Eigen::Matrix3Xd &positions, Eigen::Matrix3Xd &forces) const;

    /** The same from triangles [first, second) alone (one rank's capsules):
     * the forces of the other nodes are zero, the energy theirs. */
    double
    compute(const Eigen::Matrix3Xd                      &positions,
            Eigen::Matrix3Xd                            &forces,
            const std::pair<unsigned int, unsigned int> &triangles) const;

    /** The elastic energy alone. */
    double
    energy(const Eigen::Matrix3Xd &positions) const;

    /** Stretches, tensions and directions of every triangle. */
    void
    element_states(const Eigen::Matrix3Xd    &positions,
                   std::vector<ElementState> &states) const;

  private:
    struct ReferenceTriangle
    {
      double          area;
      Eigen::Vector2d grad_1, grad_2; ///< gradients of N_1, N_2 (N_0 = -sum)
    };

    /** F, the eigen-decomposition of F^T F and the stretches, of triangle
     * @p e. */
    struct Kinematics
    {
      Eigen::Matrix<double, 3, 2> F;
      Eigen::Vector2d             v_1, v_2; ///< right principal directions
      double                      lambda_1, lambda_2;
    };

    Kinematics
    kinematics(const Eigen::Matrix3Xd &positions, unsigned int e) const;

    const ShellMesh               &mesh;
    const bool                     current_area;
    std::vector<ReferenceTriangle> reference;
    /** The law of each triangle: its component's. */
    std::vector<const ConstitutiveLaw *> law;
  };
} // namespace Capsule

#endif
