#include <capsule/fluid/finite_element_pressure.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>

namespace Capsule
{
  using namespace dealii;

  FiniteElementPressure::FiniteElementPressure(
    const DoFHandler<3>             &dofs,
    const AffineConstraints<double> &constraints,
    const MPI_Comm                   comm,
    Preconditioner                   given_preconditioner,
    const bool                       weak_derivatives)
    : constraints(constraints)
    , preconditioner(std::move(given_preconditioner))
  {
    const IndexSet &owned = dofs.locally_owned_dofs();
    IndexSet        relevant;
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);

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
    // B_d copy K's layout: a reinit from the pattern would build the
    // Epetra graph again (0.25 s each at 3.3e5 DoFs on two ranks).
    if (weak_derivatives)
      for (auto &b : weak_derivative)
        b.reinit(stiffness);
    lumped_mass.reinit(owned, comm);
    distributor.reinit(constraints, lumped_mass);
    pinned_distributor.reinit(pinned_constraints, lumped_mass);

    const QGauss<3>                   quadrature(2);
    FEValues<3>                       fe_values(dofs.get_fe(),
                          quadrature,
                          update_values | update_gradients | update_JxW_values);
    const unsigned int                n = dofs.get_fe().n_dofs_per_cell();
    FullMatrix<double>                cell_k(n, n);
    std::array<FullMatrix<double>, 3> cell_b;
    for (auto &b : cell_b)
      b.reinit(n, n);
    dealii::Vector<double>               cell_m(n);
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
                    if (weak_derivatives)
                      for (unsigned int d = 0; d < 3; ++d)
                        cell_b[d](i, j) += fe_values.shape_value(i, q) *
                                           fe_values.shape_grad(j, q)[d] * w;
                  }
              }
          cell->get_dof_indices(indices);
          pinned_constraints.distribute_local_to_global(cell_k,
                                                        indices,
                                                        stiffness);
          if (weak_derivatives)
            for (unsigned int d = 0; d < 3; ++d)
              constraints.distribute_local_to_global(cell_b[d],
                                                     indices,
                                                     weak_derivative[d]);
          constraints.distribute_local_to_global(cell_m, indices, lumped_mass);
        }
    stiffness.compress(VectorOperation::add);
    if (weak_derivatives)
      for (auto &b : weak_derivative)
        b.compress(VectorOperation::add);
    lumped_mass.compress(VectorOperation::add);

    inverse_mass.reinit(owned, comm);
    for (const auto dof : owned)
      inverse_mass[dof] =
        constraints.is_constrained(dof) ? 0. : 1. / lumped_mass[dof];
    inverse_mass.compress(VectorOperation::insert);

    if (!preconditioner)
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
        amg_data.elliptic              = true;
        amg_data.higher_order_elements = false;
        amg_data.smoother_sweeps       = 1; // measured: 40% faster than 2
        amg_data.aggregation_threshold = 0.02;
        amg.initialize(stiffness, amg_data);
      }

    rhs.reinit(owned, comm);
    correction.reinit(owned, comm);
  }



  void
  FiniteElementPressure::weak_divergence(const std::array<const Vector *, 3> &u,
                                         Vector &weak) const
  {
    weak = 0;
    for (unsigned int d = 0; d < 3; ++d)
      weak_derivative[d].vmult_add(weak, *u[d]);
    constraints.set_zero(weak);
  }



  SolveReport
  FiniteElementPressure::solve(Vector &b, Vector &phi, const double tolerance)
  {
    constraints.set_zero(b);
    const double mean = b.mean_value() * b.size() / lumped_mass.l1_norm();
    b.add(-mean, lumped_mass);
    pinned_constraints.set_zero(b);

    // The warm start's constrained and pinned entries (set by distribute()
    // and the mean shift last time) are not unknowns of the pinned system.
    pinned_constraints.set_zero(phi);
    SolverControl    control(1000, tolerance * b.l2_norm());
    SolverCG<Vector> cg(control);
    if (preconditioner)
      {
        struct
        {
          const Preconditioner &apply;
          void
          vmult(Vector &dst, const Vector &src) const
          {
            apply(dst, src);
          }
        } wrapped{preconditioner};
        cg.solve(stiffness, phi, b, wrapped);
      }
    else
      cg.solve(stiffness, phi, b, amg);
    pinned_distributor.distribute(phi);
    phi.add(-(phi * lumped_mass) / lumped_mass.l1_norm());
    return {control.last_step(), control.last_value()};
  }



  void
  FiniteElementPressure::gradient(const unsigned int d,
                                  const Vector      &p,
                                  Vector            &gradient) const
  {
    weak_derivative[d].vmult(gradient, p);
    gradient.scale(inverse_mass);
  }



  SolveReport
  FiniteElementPressure::project(const double           dt,
                                 const double           density,
                                 const IndexSet        &fixed,
                                 std::array<Vector, 3> &u,
                                 Vector                &phi,
                                 const double           tolerance)
  {
    weak_divergence({{&u[0], &u[1], &u[2]}}, rhs);
    rhs *= -density / dt;
    const SolveReport report = solve(rhs, phi, tolerance);
    for (unsigned int d = 0; d < 3; ++d)
      {
        gradient(d, phi, correction);
        for (const auto dof : fixed)
          if (correction.in_local_range(dof))
            correction[dof] = 0;
        correction.compress(VectorOperation::insert);
        u[d].add(-dt / density, correction);
        distributor.distribute(u[d]);
      }
    return report;
  }



  const FiniteElementPressure::Vector &
  FiniteElementPressure::inverse_lumped_mass() const
  {
    return inverse_mass;
  }
} // namespace Capsule
