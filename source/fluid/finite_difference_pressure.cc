#include <capsule/fluid/finite_difference_pressure.h>

#include <deal.II/lac/affine_constraints.h>

namespace Capsule
{
  using namespace dealii;

  namespace
  {
    /** Width of the dual cell of lattice point @p i in direction @p d: h
     * inside, h/2 on a wall. */
    double
    dual_width(const CartesianGrid &grid, const unsigned int d, const int i)
    {
      const bool on_wall =
        !grid.is_periodic(d) && (i == 0 || i == int(grid.n_cells(d)));
      return on_wall ? 0.5 * grid.spacing(d) : grid.spacing(d);
    }

    types::global_dof_index
    first_unconstrained(const CartesianGrid &grid)
    {
      types::global_dof_index first = numbers::invalid_dof_index;
      for (const auto dof : grid.locally_owned_dofs())
        if (!grid.constraints().is_constrained(dof))
          {
            first = dof;
            break;
          }
      return Utilities::MPI::min(first, grid.get_communicator());
    }
  } // namespace



  FiniteDifferencePressure::FiniteDifferencePressure(const CartesianGrid &grid)
    : grid(grid)
    , pinned(first_unconstrained(grid))
    , laplacian(
        grid.locally_owned_dofs(),
        grid.get_communicator(),
        pinned,
        [&grid](const types::global_dof_index dof) {
          return grid.constraints().is_constrained(dof);
        },
        [&grid](const types::global_dof_index                 dof,
                const std::function<void(types::global_dof_index, double)>
                  &add) {
          // Each lattice edge: (dual face area) / h; none through a wall.
          const auto ijk = grid.lattice_index(dof);
          for (unsigned int d = 0; d < 3; ++d)
            {
              const unsigned int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
              const double       weight = dual_width(grid, d1, ijk[d1]) *
                                    dual_width(grid, d2, ijk[d2]) /
                                    grid.spacing(d);
              for (const int step : {-1, 1})
                {
                  auto q = ijk;
                  q[d] += step;
                  const auto neighbour = grid.dof_at(q);
                  if (neighbour != numbers::invalid_dof_index)
                    add(neighbour, weight);
                }
            }
        })
  {
    const MPI_Comm  comm        = grid.get_communicator();
    const IndexSet &owned       = grid.locally_owned_dofs();
    const auto     &constraints = grid.constraints();
    volume.reinit(owned, comm);
    rhs.reinit(owned, comm);
    ones.reinit(owned, comm);
    for (const auto dof : owned)
      if (!constraints.is_constrained(dof))
        {
          const auto ijk = grid.lattice_index(dof);
          volume[dof]    = dual_width(grid, 0, ijk[0]) *
                        dual_width(grid, 1, ijk[1]) *
                        dual_width(grid, 2, ijk[2]);
          ones[dof] = 1.;
        }
    volume.compress(VectorOperation::insert);
    ones.compress(VectorOperation::insert);
  }



  const TrilinosWrappers::MPI::Vector &
  FiniteDifferencePressure::dual_volumes() const
  {
    return volume;
  }



  const TrilinosWrappers::SparseMatrix &
  FiniteDifferencePressure::matrix() const
  {
    return laplacian.matrix();
  }



  void
  FiniteDifferencePressure::right_hand_side(
    const TrilinosWrappers::MPI::Vector &f,
    TrilinosWrappers::MPI::Vector       &b) const
  {
    // b = V (f - mean_V(f)): consistent with the constant null space.
    b = f;
    b.scale(volume);
    const double mean = b.mean_value() * b.size() / volume.l1_norm();
    b.add(-mean, volume);
    if (b.in_local_range(pinned))
      b[pinned] = 0.;
    b.compress(VectorOperation::insert);
  }



  void
  FiniteDifferencePressure::normalize(TrilinosWrappers::MPI::Vector &p) const
  {
    p.scale(ones);
    const double p_mean = (p * volume) / volume.l1_norm();
    p.add(-p_mean, ones);
  }



  SolveReport
  FiniteDifferencePressure::solve(const TrilinosWrappers::MPI::Vector &f,
                                  TrilinosWrappers::MPI::Vector       &p,
                                  const double relative_tolerance)
  {
    right_hand_side(f, rhs);
    const SolveReport report = laplacian.solve(rhs, p, relative_tolerance);
    normalize(p);
    return report;
  }
} // namespace Capsule
