#ifndef capsule_fluid_adaptive_adaptive_stokes_solver_h
#define capsule_fluid_adaptive_adaptive_stokes_solver_h

#include <capsule/fluid/constraint_distributor.h>
#include <capsule/fluid/pressure_projection.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <functional>

namespace dealii
{
  template <int dim, int spacedim>
  class DoFHandler;
}

namespace Capsule
{
  /**
   * 'Flow regime = Stokes' on any mesh a DoFHandler of Q1 elements
   * describes, with hanging nodes and periodicity: the steady Stokes
   * equations -div(mu (grad u + grad u^T)) + grad p = f, div u = 0, with
   * equal-order Q1 velocity and pressure made stable by the local pressure
   * projection of Dohrmann & Bochev (2004),
   *   c(p, q) = sum_K (1/mu_K) (p - Pi_K p, q - Pi_K q)_K,
   * Pi_K the cell mean: parameter free, symmetric, consistent to the
   * pair's order (velocity O(h^2), pressure O(h) and better) and blind to
   * hanging nodes, so the velocity uses the DoFs, coupling and lifting of
   * the projection step. The saddle-point system
   *   [A  B^T] [w]   [M_L f - A u_inf]
   *   [B  -C ] [p] = [      - B u_inf]
   * is for the departure w = u - u_inf from the imposed flow, zero on the
   * walls. GMRES with the block-triangular preconditioner of step-22 and
   * step-55, [A^ B^T; 0 -S^], A^ one ML AMG V-cycle per component on
   * A_cc and S^ the viscosity-weighted lumped pressure mass (spectrally
   * equivalent to the Schur complement B A^-1 B^T + C), warm started from
   * the last solution. The matrices are assembled by assemble(), once per
   * mesh and again when mu changes (lambda != 1), never per step for a
   * uniform viscosity.
   */
  class AdaptiveStokesSolver
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;
    using VelocityFunction =
      std::function<std::array<double, 3>(const dealii::Point<3> &)>;

    /** @p constraints: hanging nodes and periodicity (closed);
     * @p velocity_constraints: those plus homogeneous lines on @p wall_dofs,
     * the locally relevant DoFs where u = @p imposed (the projection step's
     * predictor constraints; at least one wall DoF, else the velocity's
     * translations are free: throws std::invalid_argument). The references
     * must outlive this. */
    AdaptiveStokesSolver(
      const dealii::DoFHandler<3, 3>          &dofs,
      const dealii::AffineConstraints<double> &constraints,
      const dealii::AffineConstraints<double> &velocity_constraints,
      const dealii::IndexSet                  &wall_dofs,
      VelocityFunction                         imposed,
      MPI_Comm                                 comm);

    ~AdaptiveStokesSolver();

    /** The matrices, the imposed flow's lifting and the preconditioner for
     * the viscosity @p mu at the owned DoFs (interpolated to the
     * quadrature points; cell means in c and S^). */
    void
    assemble(const Vector &mu);

    /**
     * Solves for the force density @p force (per volume, at the DoFs, as
     * the projection step takes it) to GMRES residual @p tolerance relative
     * to the right-hand side (or 1e-12 of the imposed flow's terms, where
     * the right-hand side is only their round-off); @p velocity and @p pressure
     * (owned DoFs) are the warm start on entry and the solution on exit,
     * constrained entries distributed, the pressure's mean over the box zero.
     * Throws std::runtime_error if GMRES does not converge in 1000 iterations.
     */
    SolveReport
    solve(const std::array<Vector, 3> &force,
          std::array<Vector, 3>       &velocity,
          Vector                      &pressure,
          double                       tolerance);

  private:
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;

    /** dst = [A B^T; B -C] src. */
    void
    apply(BlockVector &dst, const BlockVector &src) const;

    /** dst = [A^ B^T; 0 -S^]^-1 src. */
    void
    precondition(BlockVector &dst, const BlockVector &src) const;

    const dealii::DoFHandler<3, 3>          &dofs;
    const dealii::AffineConstraints<double> &constraints;
    /** constraints plus homogeneous lines on the walls: those of w. */
    const dealii::AffineConstraints<double> &velocity_constraints;
    const VelocityFunction                   imposed;
    const MPI_Comm                           comm;

    /** A_cd for c <= d (A_dc = A_cd^T), B_d, C. */
    std::array<std::array<dealii::TrilinosWrappers::SparseMatrix, 3>, 3> a;
    std::array<dealii::TrilinosWrappers::SparseMatrix, 3>                b;
    dealii::TrilinosWrappers::SparseMatrix                               c;
    std::array<dealii::TrilinosWrappers::PreconditionAMG, 3>             amg;
    /** 1 / S^_i, zero on constrained rows. */
    Vector inverse_schur;
    /** The lumped mass (phi_i, 1), zero on the constrained rows, and the
     * same zero on the walls too: the force's weights. */
    Vector pressure_mass, lumped_mass;
    double box_volume = 0;
    /** distribute() of velocity_constraints and of constraints. */
    ConstraintDistributor velocity_distributor, distributor;
    /** u_inf at the owned DoFs, and -A u_inf, -B u_inf condensed. */
    BlockVector lifting, lifting_rhs;
    /** The norm of -A u_inf, -B u_inf's terms before they cancel: the
     * scale of its round-off. */
    double lifting_scale = 0;
    /** The system's solution (the warm start) and right-hand side. */
    mutable BlockVector solution, rhs, work;
  };
} // namespace Capsule

#endif
