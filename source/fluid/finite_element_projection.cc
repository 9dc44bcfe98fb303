#include <capsule/fluid/finite_element_projection.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>

#include <cmath>

namespace Capsule
{
  using namespace dealii;

  FiniteElementProjection::FiniteElementProjection(
    const CartesianGrid &grid,
    const LatticeLayout &layout,
    const double         relative_tolerance)
    : grid(grid)
    , layout(layout)
    , transfer(grid, layout)
    , tolerance(relative_tolerance)
    , point_values(layout.size())
  {
    const MPI_Comm  comm        = grid.get_communicator();
    const IndexSet &owned       = grid.locally_owned_dofs();
    const IndexSet &relevant    = grid.locally_relevant_dofs();
    const auto     &dofs        = grid.dof_handler();
    const auto     &constraints = grid.constraints();

    // Pin the smallest unconstrained DoF: K becomes definite, and for the
    // mean-free right-hand side the solution is exact up to a constant.
    types::global_dof_index first = numbers::invalid_dof_index;
    for (const auto dof : owned)
      if (!constraints.is_constrained(dof))
        {
          first = dof;
          break;
        }
    const auto pin = Utilities::MPI::min(first, comm);
    pinned_constraints.reinit(relevant);
    pinned_constraints.merge(constraints);
    if (relevant.is_element(pin))
      pinned_constraints.add_line(pin);
    pinned_constraints.close();

    DynamicSparsityPattern pattern(relevant);
    DoFTools::make_sparsity_pattern(dofs, pattern, constraints, false);
    SparsityTools::distribute_sparsity_pattern(pattern, owned, comm, relevant);
    stiffness.reinit(owned, owned, pattern, comm);
    for (auto &b : weak_derivative)
      b.reinit(owned, owned, pattern, comm);
    lumped_mass.reinit(owned, comm);

    const QGauss<3>                   quadrature(2);
    FEValues<3>                       fe_values(dofs.get_fe(),
                          quadrature,
                          update_values | update_gradients | update_JxW_values);
    const unsigned int                n = dofs.get_fe().n_dofs_per_cell();
    FullMatrix<double>                cell_k(n, n);
    std::array<FullMatrix<double>, 3> cell_b;
    for (auto &b : cell_b)
      b.reinit(n, n);
    Vector<double>                       cell_m(n);
    std::vector<types::global_dof_index> indices(n);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_k = 0;
          cell_m = 0;
          for (auto &b : cell_b)
            b = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n; ++i)
              {
                const double w = fe_values.JxW(q);
                cell_m(i) += fe_values.shape_value(i, q) * w;
                for (unsigned int j = 0; j < n; ++j)
                  {
                    cell_k(i, j) += fe_values.shape_grad(i, q) *
                                    fe_values.shape_grad(j, q) * w;
                    for (unsigned int d = 0; d < 3; ++d)
                      cell_b[d](i, j) += fe_values.shape_value(i, q) *
                                         fe_values.shape_grad(j, q)[d] * w;
                  }
              }
          cell->get_dof_indices(indices);
          pinned_constraints.distribute_local_to_global(cell_k,
                                                        indices,
                                                        stiffness);
          for (unsigned int d = 0; d < 3; ++d)
            constraints.distribute_local_to_global(cell_b[d],
                                                   indices,
                                                   weak_derivative[d]);
          constraints.distribute_local_to_global(cell_m, indices, lumped_mass);
        }
    stiffness.compress(VectorOperation::add);
    for (auto &b : weak_derivative)
      b.compress(VectorOperation::add);
    lumped_mass.compress(VectorOperation::add);

    inverse_mass.reinit(owned, comm);
    for (const auto dof : owned)
      inverse_mass[dof] =
        constraints.is_constrained(dof) ? 0. : 1. / lumped_mass[dof];
    inverse_mass.compress(VectorOperation::insert);

    TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.elliptic              = true;
    amg_data.higher_order_elements = false;
    amg_data.smoother_sweeps       = 2;
    amg.initialize(stiffness, amg_data);

    component.reinit(owned, comm);
    weak.reinit(owned, comm);
    phi.reinit(owned, comm);
    old_pressure.reinit(owned, comm);
  }



  void
  FiniteElementProjection::weak_divergence(
    const std::array<std::vector<double>, 3> &u)
  {
    weak = 0;
    for (unsigned int d = 0; d < 3; ++d)
      {
        transfer.to_dofs(u[d].data(), component);
        weak_derivative[d].vmult_add(weak, component);
      }
  }



  SolveReport
  FiniteElementProjection::project(const double                        dt,
                                   const double                        density,
                                   const std::vector<unsigned char>   &on_wall,
                                   std::array<std::vector<double>, 3> &u,
                                   std::vector<double>                &pressure)
  {
    // rhs = -(rho/dt) sum_d B_d u*_d, made mean-free against the constant
    // null space of the unpinned K, zero on constrained rows.
    weak_divergence(u);
    weak *= -density / dt;
    grid.constraints().set_zero(weak);
    const double mean = weak.mean_value() * weak.size() / lumped_mass.l1_norm();
    weak.add(-mean, lumped_mass);
    pinned_constraints.set_zero(weak);

    SolverControl control(1000, tolerance * weak.l2_norm());
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    cg.solve(stiffness, phi, weak, amg);
    pinned_constraints.distribute(phi);
    phi.add(-(phi * lumped_mass) / lumped_mass.l1_norm());
    transfer.to_lattice(phi, pressure.data());

    subtract_dof_gradient(phi, dt / density, nullptr, on_wall, u);
    return {control.last_step(), control.last_value()};
  }



  void
  FiniteElementProjection::subtract_gradient(
    const std::vector<double>          &pressure,
    const double                        factor,
    const double                       *weight,
    const std::vector<unsigned char>   &on_wall,
    std::array<std::vector<double>, 3> &u)
  {
    transfer.to_dofs(pressure.data(), old_pressure);
    subtract_dof_gradient(old_pressure, factor, weight, on_wall, u);
  }



  void
  FiniteElementProjection::subtract_dof_gradient(
    const TrilinosWrappers::MPI::Vector &p,
    const double                         factor,
    const double                        *weight,
    const std::vector<unsigned char>    &on_wall,
    std::array<std::vector<double>, 3>  &u)
  {
    for (unsigned int d = 0; d < 3; ++d)
      {
        weak_derivative[d].vmult(component, p);
        component.scale(inverse_mass);
        transfer.to_lattice(component, point_values.data());
        for (std::size_t q = 0; q < point_values.size(); ++q)
          if (!on_wall[q])
            u[d][q] -= (weight ? factor * weight[q] : factor) * point_values[q];
      }
  }



  double
  FiniteElementProjection::max_divergence(
    const std::array<std::vector<double>, 3> &u,
    const std::vector<unsigned char>         &on_wall)
  {
    weak_divergence(u);
    weak.scale(inverse_mass);
    transfer.to_lattice(weak, point_values.data());
    return max_off_wall(point_values, on_wall);
  }
} // namespace Capsule
