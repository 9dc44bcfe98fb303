#include <capsule/base/linear_map.h>
#include <capsule/fluid/adaptive/adaptive_stokes_solver.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparsity_tools.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace Capsule
{
  using namespace dealii;

  AdaptiveStokesSolver::AdaptiveStokesSolver(
    const DoFHandler<3, 3>          &dofs,
    const AffineConstraints<double> &constraints,
    const AffineConstraints<double> &velocity_constraints,
    const IndexSet                  &wall_dofs,
    VelocityFunction                 imposed,
    const MPI_Comm                   comm)
    : dofs(dofs)
    , constraints(constraints)
    , velocity_constraints(velocity_constraints)
    , imposed(std::move(imposed))
    , comm(comm)
  {
    if (Utilities::MPI::sum(wall_dofs.n_elements(), comm) == 0)
      throw std::invalid_argument(
        "AdaptiveStokesSolver: the Stokes solve needs a wall (a non-periodic "
        "direction); a fully periodic box leaves the velocity's mean free");
    const IndexSet &owned = dofs.locally_owned_dofs();
    IndexSet        relevant;
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);

    // One layout for all: the walls only remove couplings.
    DynamicSparsityPattern pattern(relevant);
    DoFTools::make_sparsity_pattern(dofs, pattern, constraints, false);
    SparsityTools::distribute_sparsity_pattern(pattern, owned, comm, relevant);
    c.reinit(owned, owned, pattern, comm);
    for (unsigned int i = 0; i < 3; ++i)
      {
        b[i].reinit(c);
        for (unsigned int j = i; j < 3; ++j)
          a[i][j].reinit(c);
      }
    const std::vector<IndexSet> blocks(4, owned);
    for (BlockVector *v : {&lifting, &lifting_rhs, &solution, &rhs, &work})
      v->reinit(blocks, comm);
    inverse_schur.reinit(owned, comm);
    lumped_mass.reinit(owned, comm);
    pressure_mass.reinit(owned, comm);
    velocity_distributor.reinit(velocity_constraints, lumped_mass);
    distributor.reinit(constraints, lumped_mass);

    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          {
            const auto dof = cell->vertex_dof_index(v, 0);
            if (owned.is_element(dof))
              {
                const auto u = this->imposed(cell->vertex(v));
                for (unsigned int d = 0; d < 3; ++d)
                  lifting.block(d)[dof] = u[d];
              }
          }
    lifting.compress(VectorOperation::insert);
  }



  AdaptiveStokesSolver::~AdaptiveStokesSolver() = default;



  void
  AdaptiveStokesSolver::assemble(const Vector &mu)
  {
    Vector mu_ghosted;
    {
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      mu_ghosted.reinit(dofs.locally_owned_dofs(), relevant, comm);
    }
    mu_ghosted = mu;
    for (unsigned int i = 0; i < 3; ++i)
      {
        b[i] = 0;
        for (unsigned int j = i; j < 3; ++j)
          a[i][j] = 0;
      }
    c                    = 0;
    lifting_rhs          = 0;
    double lifting_terms = 0;
    pressure_mass        = 0;
    Vector schur(dofs.locally_owned_dofs(), comm);

    const QGauss<3>    quadrature(2);
    FEValues<3>        fe_values(dofs.get_fe(),
                          quadrature,
                          update_values | update_gradients | update_JxW_values);
    const unsigned int n = dofs.get_fe().n_dofs_per_cell();
    std::array<std::array<FullMatrix<double>, 3>, 3> cell_a;
    std::array<FullMatrix<double>, 3>                cell_b;
    FullMatrix<double>                               cell_c(n, n);
    for (unsigned int i = 0; i < 3; ++i)
      {
        cell_b[i].reinit(n, n);
        for (unsigned int j = 0; j < 3; ++j)
          cell_a[i][j].reinit(n, n);
      }
    std::array<dealii::Vector<double>, 4> cell_rhs;
    for (auto &v : cell_rhs)
      v.reinit(n);
    dealii::Vector<double>               cell_m(n), cell_s(n);
    std::vector<double>                  mu_q(quadrature.size());
    std::array<std::vector<double>, 3>   u_inf;
    std::vector<types::global_dof_index> indices(n);
    for (auto &u : u_inf)
      u.resize(n);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_values(mu_ghosted, mu_q);
          double volume = 0, mu_volume = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              volume += fe_values.JxW(q);
              mu_volume += mu_q[q] * fe_values.JxW(q);
            }
          const double mu_cell = mu_volume / volume;
          cell_c               = 0;
          cell_m               = 0;
          for (unsigned int i = 0; i < 3; ++i)
            {
              cell_b[i] = 0;
              for (unsigned int j = 0; j < 3; ++j)
                cell_a[i][j] = 0;
            }
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const double w = fe_values.JxW(q);
              for (unsigned int i = 0; i < n; ++i)
                {
                  const double       phi_i  = fe_values.shape_value(i, q);
                  const Tensor<1, 3> grad_i = fe_values.shape_grad(i, q);
                  cell_m(i) += phi_i * w;
                  for (unsigned int j = 0; j < n; ++j)
                    {
                      const Tensor<1, 3> grad_j  = fe_values.shape_grad(j, q);
                      const double       mw      = mu_q[q] * w;
                      const double       laplace = mw * (grad_i * grad_j);
                      // 2 mu eps(u) : eps(v) for v = phi_i e_c, u = phi_j e_d.
                      for (unsigned int cc = 0; cc < 3; ++cc)
                        for (unsigned int d = 0; d < 3; ++d)
                          cell_a[cc][d](i, j) += (cc == d ? laplace : 0.) +
                                                 mw * grad_i[d] * grad_j[cc];
                      for (unsigned int d = 0; d < 3; ++d)
                        cell_b[d](i, j) -= phi_i * grad_j[d] * w;
                      cell_c(i, j) +=
                        phi_i * fe_values.shape_value(j, q) * w / mu_cell;
                    }
                }
            }
          // The local projection: the cell mean's part removed.
          for (unsigned int i = 0; i < n; ++i)
            {
              for (unsigned int j = 0; j < n; ++j)
                cell_c(i, j) -= cell_m(i) * cell_m(j) / (volume * mu_cell);
              cell_s(i) = cell_m(i) / mu_cell;
            }
          // The imposed flow at the vertices (the Q1 DoFs) and its
          // residual, -A u_inf and -B u_inf.
          for (unsigned int i = 0; i < n; ++i)
            {
              const auto u = imposed(cell->vertex(i));
              for (unsigned int d = 0; d < 3; ++d)
                u_inf[d][i] = u[d];
            }
          for (auto &v : cell_rhs)
            v = 0;
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int cc = 0; cc < 4; ++cc)
              {
                double terms = 0;
                for (unsigned int j = 0; j < n; ++j)
                  for (unsigned int d = 0; d < 3; ++d)
                    {
                      const double t =
                        (cc < 3 ? cell_a[cc][d](i, j) : cell_b[d](i, j)) *
                        u_inf[d][j];
                      cell_rhs[cc](i) -= t;
                      terms += std::abs(t);
                    }
                lifting_terms += terms * terms;
              }

          cell->get_dof_indices(indices);
          for (unsigned int i = 0; i < 3; ++i)
            {
              velocity_constraints.distribute_local_to_global(cell_a[i][i],
                                                              indices,
                                                              a[i][i]);
              for (unsigned int j = i + 1; j < 3; ++j)
                velocity_constraints.distribute_local_to_global(
                  cell_a[i][j],
                  indices,
                  velocity_constraints,
                  indices,
                  a[i][j]);
              constraints.distribute_local_to_global(
                cell_b[i], indices, velocity_constraints, indices, b[i]);
              velocity_constraints.distribute_local_to_global(
                cell_rhs[i], indices, lifting_rhs.block(i));
            }
          constraints.distribute_local_to_global(cell_c, indices, c);
          constraints.distribute_local_to_global(cell_rhs[3],
                                                 indices,
                                                 lifting_rhs.block(3));
          constraints.distribute_local_to_global(cell_s, indices, schur);
          constraints.distribute_local_to_global(cell_m,
                                                 indices,
                                                 pressure_mass);
        }
    for (unsigned int i = 0; i < 3; ++i)
      {
        b[i].compress(VectorOperation::add);
        for (unsigned int j = i; j < 3; ++j)
          a[i][j].compress(VectorOperation::add);
      }
    c.compress(VectorOperation::add);
    lifting_rhs.compress(VectorOperation::add);
    lifting_scale = std::sqrt(Utilities::MPI::sum(lifting_terms, comm));
    schur.compress(VectorOperation::add);
    pressure_mass.compress(VectorOperation::add);
    box_volume  = pressure_mass.l1_norm();
    lumped_mass = pressure_mass;

    for (const auto dof : dofs.locally_owned_dofs())
      {
        inverse_schur[dof] =
          constraints.is_constrained(dof) ? 0. : 1. / schur[dof];
        if (velocity_constraints.is_constrained(dof))
          lumped_mass[dof] = 0.;
      }
    inverse_schur.compress(VectorOperation::insert);
    lumped_mass.compress(VectorOperation::insert);

    TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.elliptic              = true;
    amg_data.higher_order_elements = false;
    amg_data.smoother_sweeps       = 2;
    amg_data.aggregation_threshold = 0.02;
    for (unsigned int i = 0; i < 3; ++i)
      amg[i].initialize(a[i][i], amg_data);
  }



  void
  AdaptiveStokesSolver::apply(BlockVector &dst, const BlockVector &src) const
  {
    for (unsigned int i = 0; i < 3; ++i)
      {
        a[i][i].vmult(dst.block(i), src.block(i));
        for (unsigned int j = 0; j < 3; ++j)
          if (j > i)
            a[i][j].vmult_add(dst.block(i), src.block(j));
          else if (j < i)
            a[j][i].Tvmult_add(dst.block(i), src.block(j));
        b[i].Tvmult_add(dst.block(i), src.block(3));
      }
    c.vmult(dst.block(3), src.block(3));
    dst.block(3) *= -1.;
    for (unsigned int j = 0; j < 3; ++j)
      b[j].vmult_add(dst.block(3), src.block(j));
  }



  void
  AdaptiveStokesSolver::precondition(BlockVector       &dst,
                                     const BlockVector &src) const
  {
    dst.block(3) = src.block(3);
    dst.block(3).scale(inverse_schur);
    dst.block(3) *= -1.;
    for (unsigned int i = 0; i < 3; ++i)
      {
        b[i].Tvmult(work.block(i), dst.block(3));
        work.block(i).sadd(-1., 1., src.block(i));
        amg[i].vmult(dst.block(i), work.block(i));
      }
  }



  SolveReport
  AdaptiveStokesSolver::solve(const std::array<Vector, 3> &force,
                              std::array<Vector, 3>       &velocity,
                              Vector                      &pressure,
                              const double                 tolerance)
  {
    const IndexSet &owned = dofs.locally_owned_dofs();
    for (unsigned int d = 0; d < 3; ++d)
      {
        solution.block(d) = velocity[d];
        solution.block(d) -= lifting.block(d);
        rhs.block(d) = force[d];
        rhs.block(d).scale(lumped_mass);
        rhs.block(d) += lifting_rhs.block(d);
      }
    solution.block(3) = pressure;
    rhs.block(3)      = lifting_rhs.block(3);
    // Constrained entries start at their solution, zero.
    for (const auto dof : owned)
      {
        if (velocity_constraints.is_constrained(dof))
          for (unsigned int d = 0; d < 3; ++d)
            solution.block(d)[dof] = 0.;
        if (constraints.is_constrained(dof))
          solution.block(3)[dof] = 0.;
      }
    solution.compress(VectorOperation::insert);

    // Relative to the right-hand side, unless that is the round-off of an
    // imposed flow that solves the equations (-A u_inf cancels to 1e-16 of
    // its terms for a linear flow and a uniform viscosity).
    const double threshold =
      std::max(tolerance * rhs.l2_norm(), 1e-12 * lifting_scale);
    SolverControl control(1000, threshold);
    SolveReport   report;
    if (threshold > 0)
      {
        SolverGMRES<BlockVector> gmres(
          control, SolverGMRES<BlockVector>::AdditionalData(100, true));
        try
          {
            gmres.solve(
              linear_map(
                [this](BlockVector &d, const BlockVector &s) { apply(d, s); }),
              solution,
              rhs,
              linear_map([this](BlockVector &d, const BlockVector &s) {
                precondition(d, s);
              }));
          }
        catch (const SolverControl::NoConvergence &e)
          {
            std::ostringstream message;
            message << "the adaptive Stokes GMRES did not converge in 1000 "
                       "iterations (residual "
                    << e.last_residual << " against " << control.tolerance()
                    << ")";
            throw std::runtime_error(message.str());
          }
        report.iterations = control.last_step();
        report.residual   = control.last_value();
      }
    else
      solution = 0.;

    // u = u_inf + w with the constraints' values; the pressure mean-free.
    for (unsigned int d = 0; d < 3; ++d)
      {
        velocity[d] = solution.block(d);
        velocity_distributor.distribute(velocity[d]);
        velocity[d] += lifting.block(d);
      }
    pressure = solution.block(3);
    distributor.distribute(pressure);
    pressure.add(-(pressure * pressure_mass) / box_volume);
    return report;
  }
} // namespace Capsule
