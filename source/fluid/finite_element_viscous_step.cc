#include <capsule/fluid/box_cell_values.h>
#include <capsule/fluid/finite_element_viscous_step.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>

#include <algorithm>
#include <cmath>

namespace Capsule
{
  using namespace dealii;

  /** The cell loop's state, built once: assembly recurs with mu(I). The
   * cells are boxes (MappingCartesian). */
  struct FiniteElementViscousStep::Scratch : BoxCellValues
  {
    Scratch(const FiniteElement<3> &fe)
      : BoxCellValues(fe)
      , rho_q(quadrature.size())
      , mu_q(quadrature.size())
      , indices(fe.n_dofs_per_cell())
    {
      for (unsigned int c = 0; c < 3; ++c)
        {
          cell_a[c].reinit(fe.n_dofs_per_cell(), fe.n_dofs_per_cell());
          cell_k[c].reinit(fe.n_dofs_per_cell(), fe.n_dofs_per_cell());
        }
    }

    std::array<FullMatrix<double>, 3>    cell_a, cell_k;
    std::vector<double>                  rho_q, mu_q;
    std::vector<types::global_dof_index> indices;
  };



  FiniteElementViscousStep::~FiniteElementViscousStep() = default;



  FiniteElementViscousStep::FiniteElementViscousStep(
    const DoFHandler<3>                &dofs,
    const AffineConstraints<double>    &constraints,
    const std::set<types::boundary_id> &walls,
    const MPI_Comm                      comm,
    const bool                          multigrid)
    : dofs(dofs)
    , constraints(constraints)
    , multigrid(multigrid)
  {
    const IndexSet &owned = dofs.locally_owned_dofs();
    IndexSet        relevant;
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);

    wall_constraints.reinit(relevant);
    if (!walls.empty())
      for (const auto dof :
           DoFTools::extract_boundary_dofs(dofs, ComponentMask(), walls))
        if (!constraints.is_constrained(dof))
          wall_constraints.add_line(dof);
    wall_constraints.merge(constraints,
                           AffineConstraints<double>::left_object_wins);
    wall_constraints.close();

    DynamicSparsityPattern pattern(relevant);
    DoFTools::make_sparsity_pattern(dofs, pattern, constraints, false);
    SparsityTools::distribute_sparsity_pattern(pattern, owned, comm, relevant);
    // One Epetra graph, built once: the other matrices copy its layout
    // (a reinit from the pattern builds it again, 0.25 s per matrix at
    // 3.3e5 DoFs on two ranks).
    stiffness[0].reinit(owned, owned, pattern, comm);
    for (unsigned int c = 0; c < 3; ++c)
      {
        if (c > 0)
          stiffness[c].reinit(stiffness[0]);
        reduced[c].reinit(stiffness[0]);
      }
    residual.reinit(owned, comm);
    wall_distributor.reinit(wall_constraints, residual);
    distributor.reinit(constraints, residual);
    for (auto &c : change)
      c.reinit(owned, comm);
    rho_ghosted.reinit(owned, relevant, comm);
    mu_ghosted.reinit(owned, relevant, comm);
    assembled_mu.reinit(owned, comm);
    change_of_mu.reinit(owned, comm);
    scratch = std::make_unique<Scratch>(dofs.get_fe());
  }



  void
  FiniteElementViscousStep::assemble(const double  dt,
                                     const Vector &rho,
                                     const Vector &mu)
  {
    rho_ghosted = rho;
    mu_ghosted  = mu;
    for (unsigned int c = 0; c < 3; ++c)
      {
        stiffness[c] = 0;
        reduced[c]   = 0;
      }
    add_cells(1. / dt, false);
    assembled_mu      = mu;
    multigrid_current = multigrid;
  }



  void
  FiniteElementViscousStep::update_viscosity(const Vector &mu)
  {
    // K_c is linear in mu: add K_c(mu - mu_assembled) on the cells where
    // it changed (the capsule's, not the far field's). Changes below
    // 1e-8 of |mu| are left for later (the indicator's far field carries
    // solver noise): the matrices' mu stays within that of @p mu.
    change_of_mu = mu;
    change_of_mu.add(-1., assembled_mu);
    const double floor = 1e-8 * mu.linfty_norm();
    for (const auto dof : change_of_mu.locally_owned_elements())
      if (std::abs(change_of_mu[dof]) <= floor)
        change_of_mu[dof] = 0.;
    change_of_mu.compress(VectorOperation::insert);
    mu_ghosted = change_of_mu;
    // ML's finest smoother reads the changed matrix, its Chebyshev bounds
    // and coarse levels are the old one's: with mu doubled in a ball CG
    // stalled (tests/finite_element_viscous_step_test.cc). Jacobi until
    // the next assemble().
    if (Utilities::MPI::sum(add_cells(0., true), dofs.get_communicator()) > 0)
      multigrid_current = false;
    assembled_mu.add(1., change_of_mu);
  }



  unsigned int
  FiniteElementViscousStep::add_cells(const double mass_scale,
                                      const bool   changed_only)
  {
    unsigned int       added     = 0;
    FEValues<3>       &fe_values = scratch->fe_values;
    const unsigned int n         = fe_values.dofs_per_cell;
    const unsigned int n_q       = fe_values.n_quadrature_points;
    auto              &cell_a    = scratch->cell_a;
    auto              &cell_k    = scratch->cell_k;
    auto              &rho_q     = scratch->rho_q;
    auto              &mu_q      = scratch->mu_q;
    auto              &indices   = scratch->indices;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(indices);
          if (changed_only &&
              std::all_of(indices.begin(), indices.end(), [&](const auto i) {
                return mu_ghosted[i] == 0.;
              }))
            continue;
          ++added;
          fe_values.reinit(cell);
          if (mass_scale != 0.)
            fe_values.get_function_values(rho_ghosted, rho_q);
          fe_values.get_function_values(mu_ghosted, mu_q);
          for (auto &a : cell_a)
            a = 0;
          for (auto &k : cell_k)
            k = 0;
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const double w = fe_values.JxW(q);
              for (unsigned int i = 0; i < n; ++i)
                {
                  if (mass_scale != 0.)
                    {
                      const double m =
                        rho_q[q] * fe_values.shape_value(i, q) * w;
                      for (unsigned int c = 0; c < 3; ++c)
                        cell_a[c](i, i) += m * mass_scale;
                    }
                  for (unsigned int j = 0; j < n; ++j)
                    {
                      const auto  &gi = fe_values.shape_grad(i, q);
                      const auto  &gj = fe_values.shape_grad(j, q);
                      const double k  = mu_q[q] * (gi * gj) * w;
                      for (unsigned int c = 0; c < 3; ++c)
                        cell_k[c](i, j) += k + mu_q[q] * gi[c] * gj[c] * w;
                    }
                }
            }
          for (unsigned int c = 0; c < 3; ++c)
            {
              constraints.distribute_local_to_global(cell_k[c],
                                                     indices,
                                                     stiffness[c]);
              cell_a[c].add(1., cell_k[c]);
              wall_constraints.distribute_local_to_global(cell_a[c],
                                                          indices,
                                                          reduced[c]);
            }
        }
    for (unsigned int c = 0; c < 3; ++c)
      {
        stiffness[c].compress(VectorOperation::add);
        reduced[c].compress(VectorOperation::add);
        jacobi[c].initialize(reduced[c]);
        if (multigrid && !changed_only)
          {
            TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
            amg_data.elliptic              = true;
            amg_data.higher_order_elements = false;
            amg_data.smoother_sweeps       = 1;
            amg_data.aggregation_threshold = 0.02;
            amg[c].initialize(reduced[c], amg_data);
          }
      }
    return added;
  }



  unsigned int
  FiniteElementViscousStep::apply(const unsigned int c,
                                  Vector            &u,
                                  const double       tolerance)
  {
    // (rho/dt) M (u_new - u) + K_c (u_new - u) = -K_c u off the walls and
    // the constrained rows, u_new - u = 0 on them.
    stiffness[c].vmult(residual, u);
    residual *= -1.;
    wall_constraints.set_zero(residual);
    Vector &du = change[c];
    wall_constraints.set_zero(du);
    SolverControl    control(1000, tolerance * residual.l2_norm());
    SolverCG<Vector> cg(control);
    if (residual.l2_norm() == 0)
      du = 0;
    else if (multigrid_current)
      cg.solve(reduced[c], du, residual, amg[c]);
    else
      cg.solve(reduced[c], du, residual, jacobi[c]);
    wall_distributor.distribute(du);
    u += du;
    distributor.distribute(u);
    return control.last_step();
  }



  const FiniteElementViscousStep::Vector &
  FiniteElementViscousStep::warm_start(const unsigned int c) const
  {
    return change[c];
  }



  void
  FiniteElementViscousStep::set_warm_start(const unsigned int c,
                                           const Vector      &value)
  {
    change[c] = value;
  }
} // namespace Capsule
