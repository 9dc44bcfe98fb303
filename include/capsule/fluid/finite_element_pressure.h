#ifndef capsule_fluid_finite_element_pressure_h
#define capsule_fluid_finite_element_pressure_h

#include <capsule/fluid/constraint_distributor.h>
#include <capsule/fluid/pressure_projection.h>

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <functional>

namespace Capsule
{
  /**
   * The Q1 pressure operators on any mesh a DoFHandler describes, uniform or
   * adaptively refined: the stiffness K_ij = (grad phi_i, grad phi_j), the
   * weak derivatives B_d,ij = (phi_i, d phi_j / dx_d) and the lumped mass
   * M_i = (phi_i, 1), all assembled once through the given constraints
   * (periodicity, hanging nodes), so every operator acts on the
   * unconstrained DoFs and the constrained ones follow by distribute().
   * One DoF is pinned to make K definite; CG, warm started from the last
   * solution, preconditioned by ML AMG built once or by a given
   * approximate inverse of K (on uniform periodic meshes the FFT solve is
   * one, and CG then needs 1-3 steps). Vectors are owned-only Trilinos
   * vectors of the DoFHandler's partition.
   */
  class FiniteElementPressure
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /** dst = P^-1 src for a symmetric positive definite P close to K. */
    using Preconditioner = std::function<void(Vector &, const Vector &)>;

    /** @p preconditioner: empty for ML AMG. Without
     * @p weak_derivatives only K and M are assembled (for callers that
     * apply B_d themselves, UniformQ1Operators); then weak_divergence(),
     * gradient() and project() must not be called. */
    FiniteElementPressure(const dealii::DoFHandler<3>             &dofs,
                          const dealii::AffineConstraints<double> &constraints,
                          MPI_Comm                                 comm,
                          Preconditioner preconditioner   = {},
                          bool           weak_derivatives = true);

    /** weak = sum_d B_d u_d (zero on constrained rows). */
    void
    weak_divergence(const std::array<const Vector *, 3> &u, Vector &weak) const;

    /**
     * Solves K phi = rhs to relative residual @p tolerance, after making
     * @p rhs (modified) mean-free against the constant null space; @p phi
     * is the warm start on entry, mean-free and distributed on exit.
     */
    SolveReport
    solve(Vector &rhs, Vector &phi, double tolerance);

    /** gradient = M^-1 B_d p on the unconstrained DoFs, 0 on the
     * constrained ones (distribute() fills them where needed). */
    void
    gradient(unsigned int d, const Vector &p, Vector &gradient) const;

    /**
     * The projection on DoF vectors: phi from K phi = -(rho/dt) sum_d B_d
     * u_d, then u_d -= (dt/rho) M^-1 B_d phi off the DoFs in
     * @p fixed (Dirichlet, may be empty), constrained entries distributed.
     */
    SolveReport
    project(double                  dt,
            double                  density,
            const dealii::IndexSet &fixed,
            std::array<Vector, 3>  &u,
            Vector                 &phi,
            double                  tolerance);

    /** 1 / M_i on unconstrained DoFs, 0 on constrained ones. */
    const Vector &
    inverse_lumped_mass() const;

  private:
    const dealii::AffineConstraints<double>              &constraints;
    dealii::AffineConstraints<double>                     pinned_constraints;
    /** distribute() of constraints and of pinned_constraints. */
    ConstraintDistributor distributor, pinned_distributor;
    dealii::TrilinosWrappers::SparseMatrix                stiffness;
    std::array<dealii::TrilinosWrappers::SparseMatrix, 3> weak_derivative;
    dealii::TrilinosWrappers::PreconditionAMG             amg;
    Preconditioner                                        preconditioner;
    Vector lumped_mass, inverse_mass;
    /** Work vectors for project(). */
    Vector rhs, correction;
  };
} // namespace Capsule

#endif
