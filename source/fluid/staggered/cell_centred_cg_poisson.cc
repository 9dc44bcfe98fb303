#include <capsule/fluid/staggered/cell_centred_cg_poisson.h>

#include <numeric>

namespace Capsule
{
  using namespace dealii;

  namespace
  {
    /** The first row of each rank's k-slab, and one past the last rank's. */
    std::vector<int>
    slab_offsets(const LatticeLayout &cells, const MPI_Comm communicator)
    {
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
      const std::size_t  plane =
        std::size_t(cells.n_points(0)) * cells.n_points(1);
      std::vector<int> offsets;
      for (unsigned int r = 0; r <= n_ranks; ++r)
        offsets.push_back(int(std::size_t(cells.n_points(2)) * r / n_ranks * plane));
      return offsets;
    }

    /** The rows of this rank's slab. */
    IndexSet
    slab_rows(const std::size_t       size,
              const std::vector<int> &offsets,
              const MPI_Comm          communicator)
    {
      const unsigned int rank = Utilities::MPI::this_mpi_process(communicator);
      IndexSet           rows(size);
      rows.add_range(offsets[rank], offsets[rank + 1]);
      return rows;
    }
  } // namespace



  CellCentredCgPoisson::CellCentredCgPoisson(const LatticeLayout &cells,
                                             const MPI_Comm       communicator,
                                             const double         tolerance)
    : communicator(communicator)
    , tolerance(tolerance)
    , offsets(slab_offsets(cells, communicator))
    , owned(slab_rows(cells.size(), offsets, communicator))
    , laplacian(
        owned,
        communicator,
        0,
        [](PinnedLaplacian::Index) { return false; },
        [&cells](const PinnedLaplacian::Index p,
                 const std::function<void(PinnedLaplacian::Index, double)>
                   &add) {
          // sum_d (2 phi_p - phi_+ - phi_-) / h_d^2 with the neighbours
          // that exist (a wall drops one: the Neumann mirror).
          const std::size_t plane =
            std::size_t(cells.n_points(0)) * cells.n_points(1);
          const std::array<unsigned int, 3> s = {
            {static_cast<unsigned int>(p % cells.n_points(0)),
             static_cast<unsigned int>((p / cells.n_points(0)) %
                                       cells.n_points(1)),
             static_cast<unsigned int>(p / plane)}};
          for (unsigned int d = 0; d < 3; ++d)
            {
              const double w = 1. / (cells.spacing(d) * cells.spacing(d));
              if (cells.is_periodic(d) || s[d] + 1 < cells.n_points(d))
                add(p + cells.plus_offset(d, s[d]), w);
              if (cells.is_periodic(d) || s[d] > 0)
                add(p + cells.minus_offset(d, s[d]), w);
            }
        })
  {
    for (std::size_t r = 0; r + 1 < offsets.size(); ++r)
      counts.push_back(offsets[r + 1] - offsets[r]);
    offsets.pop_back();
    local.resize(owned.n_elements());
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
    const SolveReport report = laplacian.solve(rhs, solution, tolerance);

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
    return report;
  }
} // namespace Capsule
