#ifndef capsule_fluid_finite_difference_pressure_h
#define capsule_fluid_finite_difference_pressure_h

#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/pinned_laplacian.h>
#include <capsule/fluid/pressure_projection.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace Capsule
{
  /**
   * The finite-difference pressure operator: the 7-point Laplacian -Delta
   * on the vertex lattice of a uniform CartesianGrid, in its finite-volume
   * (dual cell) form so that it is symmetric: each lattice edge couples its
   * two end points with weight (dual face area) / h, walls are homogeneous
   * Neumann (half dual cells), periodic copies are tied to their masters
   * (identity rows; constraints().distribute() fills them after a solve),
   * and one DoF is pinned to make the operator definite: a
   * PinnedLaplacian, assembled once, solved by CG with ML AMG.
   *
   * Right-hand sides are point values f times the dual volume; the problem
   * is singular (constants), so solve() removes the volume-weighted mean of
   * f first and returns the solution with zero mean.
   */
  class FiniteDifferencePressure
  {
  public:
    explicit FiniteDifferencePressure(const CartesianGrid &grid);

    /** Dual-cell volume of each owned DoF (0 for constrained copies). */
    const dealii::TrilinosWrappers::MPI::Vector &
    dual_volumes() const;

    /**
     * Solves -Delta p = f with f given at the owned DoFs (values of copies
     * are ignored). @p p is the initial guess (warm start) and the result.
     */
    SolveReport
    solve(const dealii::TrilinosWrappers::MPI::Vector &f,
          dealii::TrilinosWrappers::MPI::Vector       &p,
          double                                       relative_tolerance);

    /** The pinned, volume-weighted, mean-free right-hand side for point
     * values @p f: what solve() hands to CG with matrix(). */
    void
    right_hand_side(const dealii::TrilinosWrappers::MPI::Vector &f,
                    dealii::TrilinosWrappers::MPI::Vector       &rhs) const;

    /** Zero volume-weighted mean and zero periodic copies: the
     * normalization of solve()'s result. */
    void
    normalize(dealii::TrilinosWrappers::MPI::Vector &p) const;

    const dealii::TrilinosWrappers::SparseMatrix &
    matrix() const;

  private:
    const CartesianGrid &grid;
    /** The DoF held at zero to make the operator definite: the smallest
     * unconstrained one. */
    const dealii::types::global_dof_index pinned;
    PinnedLaplacian                       laplacian;
    dealii::TrilinosWrappers::MPI::Vector volume, rhs, ones;
  };
} // namespace Capsule

#endif
