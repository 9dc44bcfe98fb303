#include <capsule/fluid/finite_difference_pressure.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

namespace Capsule
{
  using namespace dealii;

  FiniteDifferencePressure::FiniteDifferencePressure(const CartesianGrid &grid)
    : grid(grid)
  {
    const MPI_Comm  comm        = grid.get_communicator();
    const IndexSet &owned       = grid.locally_owned_dofs();
    const auto     &constraints = grid.constraints();

    // Width of the dual cell of lattice point i in direction d: h inside,
    // h/2 on a wall.
    const auto width = [&grid](const unsigned int d, const int i) {
      const bool on_wall =
        !grid.is_periodic(d) && (i == 0 || i == int(grid.n_cells(d)));
      return on_wall ? 0.5 * grid.spacing(d) : grid.spacing(d);
    };

    // Pin the smallest unconstrained DoF to zero (identity row and column):
    // the rest is SPD, and for a consistent right-hand side the solution is
    // the exact one up to the constant we remove afterwards. AMG with its
    // coarse direct solve fails on the singular operator itself.
    types::global_dof_index first = numbers::invalid_dof_index;
    for (const auto dof : owned)
      if (!constraints.is_constrained(dof))
        {
          first = dof;
          break;
        }
    pinned = Utilities::MPI::min(first, comm);

    TrilinosWrappers::SparsityPattern pattern(owned, comm);
    for (const auto dof : owned)
      {
        pattern.add(dof, dof);
        if (constraints.is_constrained(dof))
          continue;
        const auto ijk = grid.lattice_index(dof);
        for (unsigned int d = 0; d < 3; ++d)
          for (const int step : {-1, 1})
            {
              auto q = ijk;
              q[d] += step;
              const auto neighbour = grid.dof_at(q);
              if (neighbour != numbers::invalid_dof_index)
                pattern.add(dof, neighbour);
            }
      }
    pattern.compress();
    laplacian.reinit(pattern);
    volume.reinit(owned, comm);

    for (const auto dof : owned)
      {
        // add, not set: mixing the two implies a collective compress.
        if (constraints.is_constrained(dof))
          {
            laplacian.add(dof, dof, 1.);
            continue;
          }
        const auto ijk = grid.lattice_index(dof);
        volume[dof]    = width(0, ijk[0]) * width(1, ijk[1]) * width(2, ijk[2]);
        if (dof == pinned)
          {
            laplacian.add(dof, dof, 1.);
            continue;
          }
        double diagonal = 0;
        for (unsigned int d = 0; d < 3; ++d)
          {
            const unsigned int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
            const double       weight =
              width(d1, ijk[d1]) * width(d2, ijk[d2]) / grid.spacing(d);
            for (const int step : {-1, 1})
              {
                auto q = ijk;
                q[d] += step;
                const auto neighbour = grid.dof_at(q);
                if (neighbour == numbers::invalid_dof_index)
                  continue; // wall: no flux
                if (neighbour != pinned)
                  laplacian.add(dof, neighbour, -weight);
                diagonal += weight;
              }
          }
        laplacian.add(dof, dof, diagonal);
      }
    laplacian.compress(VectorOperation::add);
    volume.compress(VectorOperation::insert);

    TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.elliptic              = true;
    amg_data.higher_order_elements = false;
    amg_data.smoother_sweeps       = 1; // measured: 14% faster than 2
    amg_data.aggregation_threshold = 0.02;
    amg.initialize(laplacian, amg_data);

    rhs.reinit(owned, comm);
    ones.reinit(owned, comm);
    for (const auto dof : owned)
      ones[dof] = constraints.is_constrained(dof) ? 0. : 1.;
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
    return laplacian;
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
    SolverControl control(1000, relative_tolerance * rhs.l2_norm());
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    cg.solve(laplacian, p, rhs, amg);
    normalize(p);
    return {control.last_step(), control.last_value()};
  }
} // namespace Capsule
