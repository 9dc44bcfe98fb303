#include <capsule/fluid/lattice/implicit_viscous_step.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

namespace Capsule
{
  using namespace dealii;



  types::global_dof_index
  ImplicitViscousStep::neighbour_dof(const std::array<unsigned int, 3> &point,
                                     const unsigned int                 d,
                                     const int step) const
  {
    std::array<int, 3> q = {{int(point[0]), int(point[1]), int(point[2])}};
    q[d] += step;
    return grid.dof_at(q);
  }



  ImplicitViscousStep::ImplicitViscousStep(const CartesianGrid &grid,
                                           const LatticeLayout &layout)
    : grid(grid)
    , layout(layout)
    , transfer(grid, layout)
    , wall(layout.size(), 0)
    , point_values(layout.size())
  {
    for (unsigned int k = 0; k < layout.n_points(2); ++k)
      for (unsigned int j = 0; j < layout.n_points(1); ++j)
        for (unsigned int i = 0; i < layout.n_points(0); ++i)
          wall[layout.index(i, j, k)] = layout.on_wall({{i, j, k}});
    const IndexSet                   &owned = grid.locally_owned_dofs();
    TrilinosWrappers::SparsityPattern pattern(owned, grid.get_communicator());
    for (const auto dof : owned)
      {
        pattern.add(dof, dof);
        const auto point = layout.point(grid.lattice_index(dof));
        row_ijk.push_back(point);
        if (grid.constraints().is_constrained(dof) || layout.on_wall(point))
          {
            row_point.push_back(-1);
            continue;
          }
        row_point.push_back(layout.index(point[0], point[1], point[2]));
        for (unsigned int d = 0; d < 3; ++d)
          for (const int step : {-1, 1})
            {
              auto q = point;
              q[d]   = (q[d] + step + layout.n_points(d)) % layout.n_points(d);
              if (layout.on_wall(q))
                continue;
              pattern.add(dof, neighbour_dof(point, d, step));
            }
      }
    pattern.compress();
    for (auto &m : matrix)
      m.reinit(pattern);
    rhs.reinit(owned, grid.get_communicator());
    solution.reinit(rhs);
  }



  void
  ImplicitViscousStep::set_material(const double  dt,
                                    const double *rho,
                                    const double *mu)
  {
    assemble(dt, rho, mu);
  }



  void
  ImplicitViscousStep::apply(std::array<std::vector<double>, 3> &u_star,
                             const std::array<std::vector<double>, 3> &)
  {
    for (unsigned int c = 0; c < 3; ++c)
      apply(c, u_star[c].data());
  }



  void
  ImplicitViscousStep::assemble(const double  dt,
                                const double *rho,
                                const double *mu)
  {
    density               = rho;
    viscosity             = mu;
    mass_factor           = 1. / dt;
    const IndexSet &owned = grid.locally_owned_dofs();
    for (unsigned int c = 0; c < 3; ++c)
      {
        matrix[c]      = 0;
        unsigned int n = 0;
        for (const auto dof : owned)
          {
            const auto &point = row_ijk[n];
            const long  p     = row_point[n++];
            if (p < 0)
              {
                matrix[c].set(dof, dof, 1.);
                continue;
              }
            // Rows scaled by h^2 (not the dual volume): the same for every
            // interior point of a uniform grid, so symmetry is kept.
            double diagonal = rho[p] / dt;
            for (unsigned int d = 0; d < 3; ++d)
              {
                const double scale =
                  (c == d ? 2. : 1.) / (layout.spacing(d) * layout.spacing(d));
                for (const int step : {-1, 1})
                  {
                    const std::size_t q = layout.neighbour(point, d, step);
                    const double      a = 0.5 * (mu[p] + mu[q]) * scale;
                    diagonal += a;
                    if (!wall[q])
                      matrix[c].set(dof, neighbour_dof(point, d, step), -a);
                  }
              }
            matrix[c].set(dof, dof, diagonal);
          }
        matrix[c].compress(VectorOperation::insert);
        jacobi[c].initialize(matrix[c]);
      }
  }



  unsigned int
  ImplicitViscousStep::apply(const unsigned int component,
                             double            *u,
                             const double       tolerance)
  {
    Assert(density != nullptr, ExcMessage("call assemble() first"));
    const unsigned int c     = component;
    const IndexSet    &owned = grid.locally_owned_dofs();
    unsigned int       n     = 0;
    for (const auto dof : owned)
      {
        const auto &point = row_ijk[n];
        const long  p     = row_point[n++];
        if (p < 0)
          {
            rhs[dof] = 0.;
            continue;
          }
        double value = density[p] * mass_factor * u[p];
        // Wall neighbours are known: their couplings move to the rhs.
        for (unsigned int d = 0; d < 3; ++d)
          for (const int step : {-1, 1})
            {
              const std::size_t q = layout.neighbour(point, d, step);
              if (!wall[q])
                continue;
              value += 0.5 * (viscosity[p] + viscosity[q]) *
                       (c == d ? 2. : 1.) /
                       (layout.spacing(d) * layout.spacing(d)) * u[q];
            }
        rhs[dof] = value;
      }
    rhs.compress(VectorOperation::insert);

    transfer.to_dofs(u, solution); // warm start
    SolverControl control(1000, tolerance * rhs.l2_norm());
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    cg.solve(matrix[c], solution, rhs, jacobi[c]);

    transfer.to_lattice(solution, point_values.data());
    for (std::size_t p = 0; p < layout.size(); ++p)
      if (!wall[p])
        u[p] = point_values[p];
    return control.last_step();
  }
} // namespace Capsule
