#include <capsule/fluid/pinned_laplacian.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

namespace Capsule
{
  using namespace dealii;

  PinnedLaplacian::PinnedLaplacian(const IndexSet                   &owned,
                                   const MPI_Comm                    comm,
                                   const Index                       pinned,
                                   const std::function<bool(Index)> &identity,
                                   const Couplings &couplings)
  {
    const auto fixed = [&](const Index i) {
      return i == pinned || identity(i);
    };
    TrilinosWrappers::SparsityPattern pattern(owned, comm);
    for (const auto i : owned)
      {
        pattern.add(i, i);
        if (!fixed(i))
          couplings(i, [&](const Index j, double) {
            if (j != pinned)
              pattern.add(i, j);
          });
      }
    pattern.compress();
    laplacian.reinit(pattern);
    for (const auto i : owned)
      {
        // add, not set: mixing the two implies a collective compress.
        if (fixed(i))
          {
            laplacian.add(i, i, 1.);
            continue;
          }
        double diagonal = 0;
        couplings(i, [&](const Index j, const double w) {
          if (j != pinned)
            laplacian.add(i, j, -w);
          diagonal += w;
        });
        laplacian.add(i, i, diagonal);
      }
    laplacian.compress(VectorOperation::add);

    TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.elliptic              = true;
    amg_data.higher_order_elements = false;
    amg_data.smoother_sweeps       = 1; // measured: 14% faster than 2
    amg_data.aggregation_threshold = 0.02;
    amg.initialize(laplacian, amg_data);
  }



  SolveReport
  PinnedLaplacian::solve(const Vector &rhs,
                         Vector       &solution,
                         const double  relative_tolerance)
  {
    SolverControl control(1000, relative_tolerance * rhs.l2_norm());
    SolverCG<Vector> cg(control);
    cg.solve(laplacian, solution, rhs, amg);
    return {control.last_step(), control.last_value()};
  }



  const TrilinosWrappers::SparseMatrix &
  PinnedLaplacian::matrix() const
  {
    return laplacian;
  }
} // namespace Capsule
