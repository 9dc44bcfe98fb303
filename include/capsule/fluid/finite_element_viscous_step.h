#ifndef capsule_fluid_finite_element_viscous_step_h
#define capsule_fluid_finite_element_viscous_step_h

#include <capsule/fluid/constraint_distributor.h>

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>
#include <set>

namespace Capsule
{
  /**
   * The implicit viscous operator in Q1 finite-element form on any mesh a
   * DoFHandler describes, uniform or adaptively refined (the lattice
   * operators need whole grid lines):
   *   (rho/dt) M u_new + K_c u_new = (rho/dt) M u_old,
   *   (K_c)_ij = (mu sum_d (1 + delta_cd) d phi_i/dx_d, d phi_j/dx_d),
   * the weak form of sum_d d/dx_d (mu (1 + delta_cd) du_c/dx_d), with the
   * mass lumped per cell, (rho phi_i, 1). The wall DoFs keep their given
   * values: the solve is for the change u_new - u_old, zero on the walls,
   * with right-hand side -K_c u_old, so no lifting is assembled.
   * Hanging-node and periodicity constraints are condensed.
   * CG started from the component's previous change: it varies smoothly
   * in time, and the warm start halves the iterations at viscous numbers
   * of a few. Preconditioner Jacobi, or ML AMG where the stiffness
   * dominates the mass (measured, doc/adaptive.md: at nu dt/h^2 = 7.4 the
   * two cost the same, 29 against 7 iterations; at 29.5 AMG saves 20-35%
   * of the section, 51 against 8 iterations). The AMG is built per
   * assemble() (per mesh); after update_viscosity() has changed a matrix
   * the solves take Jacobi until the next assemble().
   */
  class FiniteElementViscousStep
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /** @p walls: the boundary ids with prescribed velocity;
     * @p multigrid: ML AMG instead of Jacobi. */
    FiniteElementViscousStep(
      const dealii::DoFHandler<3>                &dofs,
      const dealii::AffineConstraints<double>    &constraints,
      const std::set<dealii::types::boundary_id> &walls,
      MPI_Comm                                    comm,
      bool                                        multigrid = false);

    ~FiniteElementViscousStep();

    /** Sets the matrices for the DoF fields @p rho and @p mu (owned
     * vectors; interpolated to the quadrature points). Call again when
     * they or dt change. */
    void
    assemble(double dt, const Vector &rho, const Vector &mu);

    /** The matrices for the viscosity @p mu, rho and dt unchanged: adds
     * the change of K_c on the cells where mu changed by more than 1e-8
     * of max |mu|, so a capsule's moving viscosity field costs its cells,
     * not the mesh's. */
    void
    update_viscosity(const Vector &mu);

    /**
     * Component @p c of the velocity (in: the predicted field with its
     * wall values, out: the result) to @p tolerance relative to the
     * residual of a zero change; returns the CG iteration count.
     */
    unsigned int
    apply(unsigned int c, Vector &u, double tolerance = 1e-10);

    /** The last change of component @p c, the next solve's start: a
     * checkpoint carries it, so that a resumed run repeats the solves of
     * the uninterrupted one. */
    const Vector &
    warm_start(unsigned int c) const;

    /** Sets warm_start(@p c) to @p value (owned DoFs, the same layout). */
    void
    set_warm_start(unsigned int c, const Vector &value);

  private:
    /** Adds the cells' (mass_scale rho) M + K_c(mu) with the ghosted
     * fields; @p changed_only: skips cells whose mu values are all zero
     * (update_viscosity()'s change). Returns the local cells added. */
    unsigned int
    add_cells(double mass_scale, bool changed_only);

    const dealii::DoFHandler<3>             &dofs;
    const dealii::AffineConstraints<double> &constraints;
    /** constraints plus homogeneous lines on the wall DoFs. */
    dealii::AffineConstraints<double> wall_constraints;
    /** distribute() of wall_constraints and of constraints. */
    ConstraintDistributor wall_distributor, distributor;
    /** K_c, and (rho/dt) M + K_c with the wall lines. */
    std::array<dealii::TrilinosWrappers::SparseMatrix, 3> stiffness, reduced;
    const bool                                            multigrid;
    /** The AMG was built for the present matrices: no update_viscosity()
     * changed them since assemble(). */
    bool multigrid_current = false;
    std::array<dealii::TrilinosWrappers::PreconditionJacobi, 3> jacobi;
    std::array<dealii::TrilinosWrappers::PreconditionAMG, 3>    amg;
    Vector                                                      residual;
    /** The last change of each component, the next solve's start. */
    std::array<Vector, 3> change;
    Vector                rho_ghosted, mu_ghosted;
    struct Scratch;
    std::unique_ptr<Scratch> scratch;
    /** mu of the matrices, and a work vector for its change. */
    Vector assembled_mu, change_of_mu;
  };
} // namespace Capsule

#endif
