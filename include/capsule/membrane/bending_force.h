#ifndef capsule_membrane_bending_force_h
#define capsule_membrane_bending_force_h

#include <capsule/membrane/shell_mesh.h>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace Capsule
{
  struct MembraneParameters;

  /**
   * Helfrich bending, E_b = (kappa/2) sum_i A_i (2H_i - c_0)^2, the discrete
   * form of (kappa/2) oint (2H - c_0)^2 dA, with H > 0 on a sphere and the
   * outward normal; c_0 is uniform, or each node's own
   * (prefer_curvature_of(): bending about a reference shape). The schemes
   * differ in how they define the nodal area A_i and the integrated curvature
   * Q_i = 2 A_i (2H_i) from the positions (JuelicherBending: edge lengths times
   * dihedral angles; CotangentBending: the cotangent Laplacian of the positions
   * on the normal; FittedBending: a local quartic fit), and in their nodal
   * force. The two variational schemes give -dE_b/dx exactly: this class turns
   * E_b into the adjoints dE/dQ_i and dE/dA_i, and each scheme's local stencils
   * contract them with the derivatives of their own Q_i and A_i (forward
   * automatic differentiation on each stencil). FittedBending instead evaluates
   * the continuum shape equation at the node, which converges pointwise where
   * no gradient of these energies does (doc/membrane.md).
   *
   * Bending adds to any in-plane law. Nothing is allocated after
   * construction.
   */
  class BendingForce
  {
  public:
    /** Bending modulus @p kappa (an energy) and spontaneous curvature @p c0
     * (1/length) on @p mesh, which must outlive this. */
    BendingForce(const ShellMesh &mesh, double kappa, double c0);

    virtual ~BendingForce() = default;

    /** Adds the bending forces of @p positions to @p forces (3 x n_nodes)
     * and returns the bending energy. */
    double
    add_force(const Eigen::Matrix3Xd &positions, Eigen::Matrix3Xd &forces);

    /** The bending energy alone. */
    double
    energy(const Eigen::Matrix3Xd &positions);

    /** Makes @p shape free of bending energy and force: c_0 at each node
     * becomes the scheme's 2H_i on @p shape (bending about a reference
     * shape instead of a uniform c_0). The variational schemes stay exact
     * gradients; FittedBending refuses it, its shape equation holding for a
     * uniform c_0 only. */
    virtual void
    prefer_curvature_of(const Eigen::Matrix3Xd &shape);
    /** The nodal mean curvature H_i and area A_i of the scheme. */
    void
    curvature(const Eigen::Matrix3Xd &positions,
              std::vector<double>    &mean_curvature,
              std::vector<double>    &area);

    /** The scheme the parameters name, or none when the bending modulus is
     * 0. Add a new scheme here (one file and one line). */
    static std::unique_ptr<BendingForce>
    create(const MembraneParameters &parameters, const ShellMesh &mesh);

  protected:
    /** An edge (i, j) of the triangle (i, j, k) and of (j, i, l): both
     * outward oriented. */
    struct Edge
    {
      unsigned int i, j, k, l;
    };

    /** Writes Q_i into integrated and A_i into area (both zeroed before). */
    virtual void
    accumulate(const Eigen::Matrix3Xd &positions) = 0;

    /** Adds the scheme's nodal force to @p forces, after accumulate() and
     * the adjoints of the same positions: for the variational schemes minus
     * the gradient of sum_i q_i Q_i + a_i A_i with q_i = dQ[i], a_i = dA[i]. */
    virtual void
    add_nodal_force(const Eigen::Matrix3Xd &positions,
                    Eigen::Matrix3Xd       &forces) const = 0;

    const ShellMesh    &mesh;
    std::vector<Edge>   edges;
    std::vector<double> integrated, area;
    std::vector<double> dQ, dA;
    const double        kappa;
    /** c_0 at each node. */
    std::vector<double> c0;

  private:
    double
    evaluate(const Eigen::Matrix3Xd &positions, bool with_adjoints);
  };
} // namespace Capsule

#endif
