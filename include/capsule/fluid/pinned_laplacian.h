#ifndef capsule_fluid_pinned_laplacian_h
#define capsule_fluid_pinned_laplacian_h

#include <capsule/fluid/pressure_projection.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>

namespace Capsule
{
  /**
   * A symmetric graph Laplacian on distributed rows, solved by CG with an
   * ML AMG preconditioner: the 7-point pressure operators of both lattices
   * (FiniteDifferencePressure on the vertices, CellCentredCgPoisson on the
   * cells). Row i is sum_j w_ij (x_i - x_j) over the couplings its caller
   * lists; the operator is singular (constants), so one row is pinned:
   * identity row and column, which leaves an SPD system whose solution
   * for a consistent right-hand side is the singular one's up to a
   * constant (AMG with its coarse direct solve fails on the singular
   * operator itself). Rows the caller marks as identity rows (periodic
   * copies) are 1 on the diagonal. Assembled and preconditioned once.
   */
  class PinnedLaplacian
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;
    using Index  = dealii::types::global_dof_index;
    /** Calls add(j, w_ij) for every coupling of row i. */
    using Couplings =
      std::function<void(Index i, const std::function<void(Index, double)> &)>;

    /** @p owned: this rank's rows; @p pinned: the row held at zero;
     * @p identity: whether a row is an identity row. */
    PinnedLaplacian(const dealii::IndexSet            &owned,
                    MPI_Comm                           communicator,
                    Index                              pinned,
                    const std::function<bool(Index)> &identity,
                    const Couplings                   &couplings);

    /** CG to @p relative_tolerance times |@p rhs| (pinned row zero);
     * @p solution is the start and the result. */
    SolveReport
    solve(const Vector &rhs, Vector &solution, double relative_tolerance);

    const dealii::TrilinosWrappers::SparseMatrix &
    matrix() const;

  private:
    dealii::TrilinosWrappers::SparseMatrix    laplacian;
    dealii::TrilinosWrappers::PreconditionAMG amg;
  };
} // namespace Capsule

#endif
