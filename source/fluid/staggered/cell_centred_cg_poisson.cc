#include <capsule/fluid/staggered/cell_centred_cg_poisson.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <numeric>

namespace Capsule
{
  using namespace dealii;

  CellCentredCgPoisson::CellCentredCgPoisson(const LatticeLayout &cells,
                                             const MPI_Comm       communicator,
                                             const double         tolerance)
    : communicator(communicator)
    , tolerance(tolerance)
    , owned(cells.size())
  {
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
    const unsigned int rank    = Utilities::MPI::this_mpi_process(communicator);
    const std::size_t  plane =
      std::size_t(cells.n_points(0)) * cells.n_points(1);
    const unsigned int nz = cells.n_points(2);
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        const std::size_t k0 = std::size_t(nz) * r / n_ranks,
                          k1 = std::size_t(nz) * (r + 1) / n_ranks;
        offsets.push_back(int(k0 * plane));
        counts.push_back(int((k1 - k0) * plane));
      }
    const std::size_t begin = offsets[rank], end = begin + counts[rank];
    owned.add_range(begin, end);
    local.resize(counts[rank]);

    // Row p: sum_d (2 phi_p - phi_+ - phi_-) / h_d^2 with the neighbours
    // that exist (a wall drops one: the Neumann mirror); the pinned cell 0
    // neither has nor gives entries off the diagonal.
    const auto neighbours = [&](const std::size_t p, const auto &add) {
      const unsigned int i = p % cells.n_points(0),
                         j = (p / cells.n_points(0)) % cells.n_points(1),
                         k = p / plane;
      const std::array<unsigned int, 3> s = {{i, j, k}};
      for (unsigned int d = 0; d < 3; ++d)
        {
          const double w = 1. / (cells.spacing(d) * cells.spacing(d));
          if (cells.is_periodic(d) || s[d] + 1 < cells.n_points(d))
            add(p + cells.plus_offset(d, s[d]), w);
          if (cells.is_periodic(d) || s[d] > 0)
            add(p + cells.minus_offset(d, s[d]), w);
        }
    };
    TrilinosWrappers::SparsityPattern pattern(owned, communicator);
    for (std::size_t p = begin; p < end; ++p)
      {
        pattern.add(p, p);
        if (p != 0)
          neighbours(p, [&](const std::size_t q, double) {
            if (q != 0)
              pattern.add(p, q);
          });
      }
    pattern.compress();
    laplacian.reinit(pattern);
    for (std::size_t p = begin; p < end; ++p)
      {
        if (p == 0)
          {
            laplacian.add(0, 0, 1.);
            continue;
          }
        double diagonal = 0;
        neighbours(p, [&](const std::size_t q, const double w) {
          diagonal += w;
          if (q != 0)
            laplacian.add(p, q, -w);
        });
        laplacian.add(p, p, diagonal);
      }
    laplacian.compress(VectorOperation::add);

    TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.elliptic              = true;
    amg_data.higher_order_elements = false;
    amg_data.smoother_sweeps       = 1;
    amg_data.aggregation_threshold = 0.02;
    amg.initialize(laplacian, amg_data);
    rhs.reinit(owned, communicator);
    solution.reinit(owned, communicator);
  }



  SolveReport
  CellCentredCgPoisson::solve(std::vector<double> &field)
  {
    const double mean =
      std::accumulate(field.begin(), field.end(), 0.) / field.size();
    for (const auto p : owned)
      rhs[p] = p == 0 ? 0. : field[p] - mean;
    rhs.compress(VectorOperation::insert);
    SolverControl control(1000, tolerance * rhs.l2_norm());
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    cg.solve(laplacian, solution, rhs, amg);

    std::size_t n = 0;
    for (const auto p : owned)
      local[n++] = solution[p];
    MPI_Allgatherv(local.data(),
                   int(local.size()),
                   MPI_DOUBLE,
                   field.data(),
                   counts.data(),
                   offsets.data(),
                   MPI_DOUBLE,
                   communicator);
    const double phi_mean =
      std::accumulate(field.begin(), field.end(), 0.) / field.size();
    for (double &phi : field)
      phi -= phi_mean;
    return {control.last_step(), control.last_value()};
  }
} // namespace Capsule
