#include <capsule/fluid/adaptive/adaptive_stepper.h>
#include <capsule/fluid/adaptive/adaptive_stokes_solver.h>
#include <capsule/fluid/finite_element_pressure.h>
#include <capsule/fluid/finite_element_viscous_step.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

namespace Capsule
{
  using namespace dealii;

  AdaptiveStepper::AdaptiveStepper(AdaptiveGrid          &grid,
                                   const FluidParameters &parameters,
                                   TimerOutput           *timer)
    : grid(grid)
    , parameters(parameters)
    , timer(timer)
    , density(parameters.density())
  {
    setup();
  }



  /**
   * The predictor's cell loop state. The cells are axis-aligned bricks, so
   * the Q1 shape values at the 2-point Gauss points are the reference
   * cell's and the gradients its gradients over the cell's extents: the
   * loop needs no FEValues::reinit, and fixed-size tables let the compiler
   * unroll it (it was a fifth of the step).
   */
  struct AdaptiveStepper::Scratch
  {
    static constexpr unsigned int n_v = 8, n_q = 8;

    explicit Scratch(const FiniteElement<3> &fe)
      : wall_p(n_q)
      , wall_mu(n_q)
    {
      for (auto &g : wall_grad_u)
        g.resize(n_q);
      for (auto &g : wall_grad_psi)
        g.resize(n_q);
      AssertDimension(fe.n_dofs_per_cell(), n_v);
      const QGauss<3> quadrature(2);
      AssertDimension(quadrature.size(), n_q);
      for (unsigned int q = 0; q < n_q; ++q)
        {
          weight[q] = quadrature.weight(q);
          for (unsigned int i = 0; i < n_v; ++i)
            {
              value[q][i] = fe.shape_value(i, quadrature.point(q));
              const Tensor<1, 3> gradient =
                fe.shape_grad(i, quadrature.point(q));
              for (unsigned int d = 0; d < 3; ++d)
                reference_gradient[q][i][d] = gradient[d];
            }
        }
    }

    double weight[n_q];
    double value[n_q][n_v];
    double reference_gradient[n_q][n_v][3];
    /** Per locally owned cell, in the loop's order, built per mesh: its
     * DoFs, their local indices in the ghosted vectors (one map for all of
     * them: an element access by global index on the ghosted map of
     * several ranks is a hash lookup, 32 of them per cell) and its
     * extents. */
    std::vector<types::global_dof_index> dofs;
    std::vector<int>                     entries;
    std::vector<std::array<double, 3>>   extents;

    /** The wall reaction (wall_shear_rate()), built per mesh with walls
     * normal to y: per wall (bottom, top) psi, the sum of its DoFs' basis
     * functions (ghosted, hanging values distributed), and the condensed
     * lumped mass at its owned DoFs; the owned cells where a psi is not
     * zero; ghosted copies of u and p for the cell loop. */
    std::array<Vector, 2> wall_test;
    std::array<std::vector<std::pair<types::global_dof_index, double>>, 2>
                                                     wall_mass;
    std::vector<DoFHandler<3>::active_cell_iterator> wall_cells;
    std::array<Vector, 4>                            reaction_state;
    /** The wall cells' values and gradients at the 2-point Gauss points,
     * built per mesh (an FEValues remembers the last cell it saw). */
    std::unique_ptr<FEValues<3>>             wall_values;
    std::array<std::vector<Tensor<1, 3>>, 3> wall_grad_u;
    std::array<std::vector<Tensor<1, 3>>, 2> wall_grad_psi;
    std::vector<double>                      wall_p, wall_mu;
  };



  AdaptiveStepper::~AdaptiveStepper() = default;



  void
  AdaptiveStepper::setup(const bool carried)
  {
    const MPI_Comm               comm = grid.triangulation().get_communicator();
    const IndexSet              &owned    = grid.locally_owned_dofs();
    const IndexSet              &relevant = grid.locally_relevant_dofs();
    const auto                  &dofs     = grid.dof_handler();
    const auto                   periodic = parameters.periodic();
    std::set<types::boundary_id> walls;
    for (unsigned int d = 0; d < 3; ++d)
      if (!periodic[d])
        walls.insert(
          {types::boundary_id(2 * d), types::boundary_id(2 * d + 1)});

    pressure_operators =
      std::make_unique<FiniteElementPressure>(dofs, grid.constraints(), comm);
    if (!carried)
      {
        viscosity.reinit(owned, comm);
        viscosity = parameters.viscosity;
      }
    ghosted_viscosity.reinit(owned, relevant, comm);
    ghosted_viscosity = viscosity;
    stokes.reset();
    viscous.reset();
    if (!parameters.stokes())
      {
        viscous = std::make_unique<FiniteElementViscousStep>(
          dofs,
          grid.constraints(),
          walls,
          comm,
          parameters.viscous_number() > multigrid_viscous_number);
        Vector rho(owned, comm);
        rho = density;
        viscous->assemble(parameters.time_step, rho, viscosity);
      }

    // The wall DoFs (locally relevant), which keep the imposed flow's
    // values it starts with.
    wall_dofs = IndexSet(dofs.n_dofs());
    if (!carried)
      for (unsigned int c = 0; c < 3; ++c)
        velocity[c].reinit(owned, comm);
    for (const auto &cell : dofs.active_cell_iterators())
      if (!cell->is_artificial())
        {
          for (const unsigned int v : cell->vertex_indices())
            {
              const types::global_dof_index dof = cell->vertex_dof_index(v, 0);
              if (!carried && owned.is_element(dof))
                {
                  const Point<3> &x = cell->vertex(v);
                  const auto      u =
                    parameters.imposed_velocity({{x[0], x[1], x[2]}});
                  for (unsigned int c = 0; c < 3; ++c)
                    velocity[c][dof] = u[c];
                }
            }
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                walls.count(cell->face(f)->boundary_id()) != 0)
              for (unsigned int v = 0; v < cell->face(f)->n_vertices(); ++v)
                wall_dofs.add_index(cell->face(f)->vertex_dof_index(v, 0));
        }
    wall_dofs.compress();

    // The walls and the grid's constraints, which the predictor's
    // assembly condenses.
    predictor_constraints.clear();
    predictor_constraints.reinit(relevant);
    for (const auto dof : wall_dofs)
      predictor_constraints.add_line(dof);
    predictor_constraints.merge(grid.constraints(),
                                AffineConstraints<double>::left_object_wins);
    predictor_constraints.close();
    if (parameters.stokes())
      {
        stokes = std::make_unique<AdaptiveStokesSolver>(
          dofs,
          grid.constraints(),
          predictor_constraints,
          wall_dofs,
          [this](const Point<3> &x) {
            return this->parameters.imposed_velocity({{x[0], x[1], x[2]}});
          },
          comm);
        stokes->assemble(viscosity);
      }
    for (unsigned int c = 0; c < 3; ++c)
      {
        if (!carried)
          velocity[c].compress(VectorOperation::insert);
        ghosted_velocity[c].reinit(owned, relevant, comm);
        rhs[c].reinit(owned, comm);
        force[c].reinit(owned, comm);
      }
    if (!carried)
      pressure.reinit(owned, comm);
    phi.reinit(owned, comm);
    if (!scratch)
      scratch = std::make_unique<Scratch>(dofs.get_fe());
    const Epetra_BlockMap &map = ghosted_velocity[0].trilinos_partitioner();
    Assert(map.SameAs(ghosted_viscosity.trilinos_partitioner()),
           ExcInternalError());
    scratch->dofs.clear();
    scratch->entries.clear();
    scratch->extents.clear();
    std::vector<types::global_dof_index> local(Scratch::n_v);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(local);
          for (const auto dof : local)
            {
              scratch->dofs.push_back(dof);
              scratch->entries.push_back(
                map.LID(static_cast<TrilinosWrappers::types::int_type>(dof)));
            }
          // Signed, as MappingCartesian takes them: from vertex 0 along
          // the reference cell's axes.
          const Point<3> &origin = cell->vertex(0);
          scratch->extents.push_back({{cell->vertex(1)[0] - origin[0],
                                       cell->vertex(2)[1] - origin[1],
                                       cell->vertex(4)[2] - origin[2]}});
        }
    acceleration.reinit(owned, comm);
    divergence_rhs.reinit(owned, comm);
    distributor.reinit(grid.constraints(), acceleration);
    setup_wall_reaction();
  }



  void
  AdaptiveStepper::setup_wall_reaction()
  {
    Scratch &s = *scratch;
    s.wall_cells.clear();
    for (auto &m : s.wall_mass)
      m.clear();
    if (parameters.periodic()[1])
      return;
    const MPI_Comm  comm     = grid.triangulation().get_communicator();
    const IndexSet &owned    = grid.locally_owned_dofs();
    const IndexSet &relevant = grid.locally_relevant_dofs();
    const auto     &dofs     = grid.dof_handler();
    const unsigned  n_v      = Scratch::n_v;
    std::vector<types::global_dof_index> local(n_v);
    for (unsigned int w = 0; w < 2; ++w)
      {
        // 1 at the wall's vertices (colorized ids: 2 at y = min, 3 at
        // y = max), hanging ones as their constraints give them.
        Vector psi(owned, comm);
        for (const auto &cell : dofs.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == 2 + w)
                for (unsigned int v = 0; v < cell->face(f)->n_vertices(); ++v)
                  {
                    const auto dof = cell->face(f)->vertex_dof_index(v, 0);
                    if (owned.is_element(dof))
                      psi[dof] = 1.;
                  }
        psi.compress(VectorOperation::insert);
        distributor.distribute(psi);
        s.wall_test[w].reinit(owned, relevant, comm);
        s.wall_test[w] = psi;
      }
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(local);
          if (std::any_of(local.begin(), local.end(), [&](const auto dof) {
                return s.wall_test[0][dof] != 0. || s.wall_test[1][dof] != 0.;
              }))
            s.wall_cells.push_back(cell);
        }
    // The lumped mass (phi_i, 1) = V_K / 8 per cell vertex, condensed as
    // the solves' force weights are; complete at the wall DoFs, whose
    // cells are all wall cells.
    Vector                 mass(owned, comm);
    dealii::Vector<double> cell_mass(n_v);
    for (const auto &cell : s.wall_cells)
      {
        cell->get_dof_indices(local);
        cell_mass = cell->measure() / n_v;
        grid.constraints().distribute_local_to_global(cell_mass, local, mass);
      }
    mass.compress(VectorOperation::add);
    for (unsigned int w = 0; w < 2; ++w)
      for (const auto dof : owned)
        if (s.wall_test[w][dof] == 1. && mass[dof] != 0.)
          s.wall_mass[w].emplace_back(dof, mass[dof]);
    for (auto &v : s.reaction_state)
      v.reinit(owned, relevant, comm);
    s.wall_values =
      std::make_unique<FEValues<3>>(dofs.get_fe(),
                                    QGauss<3>(2),
                                    update_values | update_gradients |
                                      update_JxW_values);
  }



  double
  AdaptiveStepper::wall_shear_rate() const
  {
    return stokes && !std::isnan(solve_wall_shear_rate) ?
             solve_wall_shear_rate :
             wall_reaction_rate();
  }



  double
  AdaptiveStepper::wall_reaction_rate() const
  {
    if (parameters.periodic()[1])
      return std::numeric_limits<double>::quiet_NaN();
    Scratch &s = *scratch;
    for (unsigned int c = 0; c < 3; ++c)
      s.reaction_state[c] = velocity[c];
    s.reaction_state[3]          = pressure;
    FEValues<3>       &fe_values = *s.wall_values;
    auto              &grad_u    = s.wall_grad_u;
    auto              &grad_psi  = s.wall_grad_psi;
    auto              &p         = s.wall_p;
    auto              &mu        = s.wall_mu;
    const unsigned int n_q       = Scratch::n_q;
    // R_w = a(u, psi_w e_x) - (p, d_x psi_w) - (f_x, psi_w)_h: the x
    // force the wall exerts on the fluid, int sigma_xy n_y dA.
    std::array<double, 2> reaction = {{0., 0.}};
    for (const auto &cell : s.wall_cells)
      {
        fe_values.reinit(cell);
        for (unsigned int c = 0; c < 3; ++c)
          fe_values.get_function_gradients(s.reaction_state[c], grad_u[c]);
        fe_values.get_function_values(s.reaction_state[3], p);
        fe_values.get_function_values(ghosted_viscosity, mu);
        for (unsigned int w = 0; w < 2; ++w)
          fe_values.get_function_gradients(s.wall_test[w], grad_psi[w]);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            // mu (d_j u_x + d_x u_j) for j = x, y, z.
            Tensor<1, 3> stress;
            for (unsigned int j = 0; j < 3; ++j)
              stress[j] = mu[q] * (grad_u[0][q][j] + grad_u[j][q][0]);
            for (unsigned int w = 0; w < 2; ++w)
              reaction[w] += fe_values.JxW(q) * (stress * grad_psi[w][q] -
                                                 p[q] * grad_psi[w][q][0]);
          }
      }
    for (unsigned int w = 0; w < 2; ++w)
      for (const auto &[dof, mass] : s.wall_mass[w])
        reaction[w] -= mass * force[0][dof];
    const MPI_Comm comm   = grid.triangulation().get_communicator();
    const double   bottom = Utilities::MPI::sum(reaction[0], comm),
                 top      = Utilities::MPI::sum(reaction[1], comm);
    // sigma_xy = R_top / A on the top wall (n_y = 1), -R_bottom / A on the
    // bottom one; their mean over mu.
    const double area = parameters.extent[0] * parameters.extent[2];
    return (top - bottom) / (2. * area * parameters.viscosity);
  }



  void
  AdaptiveStepper::predictor()
  {
    constexpr unsigned int n_v = Scratch::n_v, n_q = Scratch::n_q;
    for (unsigned int c = 0; c < 3; ++c)
      {
        ghosted_velocity[c] = velocity[c];
        rhs[c]              = 0;
      }
    const Scratch                &s = *scratch;
    std::array<const double *, 3> u;
    for (unsigned int c = 0; c < 3; ++c)
      u[c] = ghosted_velocity[c].trilinos_vector()[0];
    const double *mu_values = ghosted_viscosity.trilinos_vector()[0];
    const int    *entry     = s.entries.data();
    const auto   *dof       = s.dofs.data();
    double        nodal[3][n_v], nodal_mu[n_v], cell_rhs[3][n_v];
    double        gradient[n_q][n_v][3];
    for (const auto &extent : s.extents)
      {
        const double inverse[3] = {1. / extent[0],
                                   1. / extent[1],
                                   1. / extent[2]};
        const double volume     = std::abs(extent[0] * extent[1] * extent[2]);
        for (unsigned int q = 0; q < n_q; ++q)
          for (unsigned int i = 0; i < n_v; ++i)
            for (unsigned int d = 0; d < 3; ++d)
              gradient[q][i][d] = s.reference_gradient[q][i][d] * inverse[d];
        // The nodal values through the local indices.
        for (unsigned int i = 0; i < n_v; ++i)
          {
            for (unsigned int c = 0; c < 3; ++c)
              {
                nodal[c][i]    = u[c][entry[i]];
                cell_rhs[c][i] = 0;
              }
            nodal_mu[i] = mu_values[entry[i]];
          }
        for (unsigned int q = 0; q < n_q; ++q)
          {
            // Values and gradients (grad_u[c][d] = d u_c / d x_d) at q.
            double value[3] = {0, 0, 0}, grad_u[3][3] = {}, mu = 0;
            for (unsigned int i = 0; i < n_v; ++i)
              {
                mu += nodal_mu[i] * s.value[q][i];
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    value[c] += nodal[c][i] * s.value[q][i];
                    for (unsigned int d = 0; d < 3; ++d)
                      grad_u[c][d] += nodal[c][i] * gradient[q][i][d];
                  }
              }
            const double w = s.weight[q] * volume;
            for (unsigned int c = 0; c < 3; ++c)
              {
                double convection = 0;
                for (unsigned int d = 0; d < 3; ++d)
                  convection += value[d] * grad_u[c][d];
                for (unsigned int i = 0; i < n_v; ++i)
                  {
                    double mixed = 0;
                    for (unsigned int d = 0; d < 3; ++d)
                      if (d != c)
                        mixed += gradient[q][i][d] * grad_u[d][c];
                    cell_rhs[c][i] -=
                      w * (density * convection * s.value[q][i] + mu * mixed);
                  }
              }
          }
        for (unsigned int c = 0; c < 3; ++c)
          predictor_constraints.distribute_local_to_global(
            std::begin(cell_rhs[c]), std::end(cell_rhs[c]), dof, rhs[c]);
        entry += n_v;
        dof += n_v;
      }
    const double dt = parameters.time_step;
    for (unsigned int c = 0; c < 3; ++c)
      {
        rhs[c].compress(VectorOperation::add);
        // M_L^-1 (rhs - B_c p^n) + f_c at the nodes.
        pressure_operators->gradient(c, pressure, acceleration);
        acceleration.sadd(-1., 1., force[c]);
        rhs[c].scale(pressure_operators->inverse_lumped_mass());
        acceleration.add(1., rhs[c]);
        add_off_walls(dt / density, acceleration, velocity[c]);
        distributor.distribute(velocity[c]);
      }
  }



  namespace
  {
    /** @p from (owned DoFs) as a ghosted deal.II vector on @p grid's DoFs:
     * SolutionTransfer takes deal.II's own distributed vectors. */
    void
    to_carried(const AdaptiveGrid            &grid,
               const AdaptiveStepper::Vector &from,
               AdaptiveGrid::Vector          &to)
    {
      grid.initialize(to);
      for (const auto dof : grid.locally_owned_dofs())
        to[dof] = from[dof];
      to.update_ghost_values();
    }



    /** @p from on the owned DoFs of @p grid's (new) mesh into @p to. */
    void
    from_carried(const AdaptiveGrid         &grid,
                 const AdaptiveGrid::Vector &from,
                 AdaptiveStepper::Vector    &to)
    {
      to.reinit(grid.locally_owned_dofs(),
                grid.triangulation().get_communicator());
      for (const auto dof : grid.locally_owned_dofs())
        to[dof] = from[dof];
      to.compress(VectorOperation::insert);
    }
  } // namespace



  bool
  AdaptiveStepper::refine(const Eigen::Matrix3Xd &positions)
  {
    if (!grid.needs_adapting(positions))
      return false;
    const auto state = carried_fields(*this);
    std::array<AdaptiveGrid::Vector, state.size()> carried;
    std::vector<AdaptiveGrid::Vector *>            fields;
    for (unsigned int f = 0; f < state.size(); ++f)
      {
        to_carried(grid, *state[f], carried[f]);
        fields.push_back(&carried[f]);
      }
    grid.adapt(positions, fields);
    for (unsigned int f = 0; f < state.size(); ++f)
      from_carried(grid, carried[f], *state[f]);
    setup(true);
    return true;
  }



  void
  AdaptiveStepper::save(const std::string &filename) const
  {
    std::vector<const Vector *> state;
    for (const Vector *field : carried_fields(*this))
      state.push_back(field);
    state.push_back(&phi);
    for (unsigned int c = 0; c < 3; ++c)
      state.push_back(viscous ? &viscous->warm_start(c) : &phi);
    AssertDimension(state.size(), n_saved);
    std::array<AdaptiveGrid::Vector, n_saved> carried;
    std::vector<const AdaptiveGrid::Vector *> fields;
    for (unsigned int f = 0; f < n_saved; ++f)
      {
        to_carried(grid, *state[f], carried[f]);
        fields.push_back(&carried[f]);
      }
    grid.save(filename, fields);
  }



  void
  AdaptiveStepper::load(const std::string      &filename,
                        const Eigen::Matrix3Xd &positions,
                        const double            time)
  {
    std::array<AdaptiveGrid::Vector, n_saved> carried;
    std::vector<AdaptiveGrid::Vector *>       fields;
    for (auto &field : carried)
      fields.push_back(&field);
    grid.load(filename, positions, fields);
    const auto state = carried_fields(*this);
    for (unsigned int f = 0; f < state.size(); ++f)
      from_carried(grid, carried[f], *state[f]);
    setup(true);
    from_carried(grid, carried[state.size()], phi);
    Vector change;
    if (viscous)
      for (unsigned int c = 0; c < 3; ++c)
        {
          from_carried(grid, carried[state.size() + 1 + c], change);
          viscous->set_warm_start(c, change);
        }
    current_time = time;
  }



  void
  AdaptiveStepper::add_off_walls(const double scale,
                                 Vector      &increment,
                                 Vector      &target) const
  {
    for (const auto dof : wall_dofs)
      if (increment.in_local_range(dof))
        increment[dof] = 0.;
    increment.compress(VectorOperation::insert);
    target.add(scale, increment);
  }



  SolveReport
  AdaptiveStepper::step()
  {
    std::optional<TimerOutput::Scope> scope;
    const auto                        section = [&](const char *name) {
      scope.reset();
      if (timer != nullptr)
        scope.emplace(*timer, name);
    };
    if (stokes)
      {
        section("Stokes solve");
        const SolveReport report =
          stokes->solve(force, velocity, pressure, parameters.stokes_tolerance);
        // The walls' reaction in the solve's own balance, before the
        // projection passes move u off it (they break the identity with
        // the particle stress by 6e-4 of the shear rate in
        // adaptive_stokes_test's body-force case).
        solve_wall_shear_rate = wall_reaction_rate();
        for (unsigned int k = 0; k < stokes_projection_passes; ++k)
          pressure_operators->project(
            1., 1., wall_dofs, velocity, phi, parameters.pressure_tolerance);
        current_time += parameters.time_step;
        return report;
      }
    section("predictor");
    predictor();
    section("viscous solve");
    for (unsigned int c = 0; c < 3; ++c)
      viscous->apply(c, velocity[c], viscous_tolerance);
    section("pressure and correction");
    // The projection: K phi = -(rho/dt) sum_d B_d u_d, then the gradient
    // with the lumped mass, u_d -= (dt/rho) M_L^-1 B_d phi.
    const double dt = parameters.time_step;
    pressure_operators->weak_divergence(
      {{&velocity[0], &velocity[1], &velocity[2]}}, divergence_rhs);
    divergence_rhs *= -density / dt;
    // phi starts from the last step's increment (zero after a re-mesh).
    const SolveReport report =
      pressure_operators->solve(divergence_rhs,
                                phi,
                                parameters.pressure_tolerance);
    for (unsigned int d = 0; d < 3; ++d)
      {
        pressure_operators->gradient(d, phi, acceleration);
        add_off_walls(-dt / density, acceleration, velocity[d]);
        distributor.distribute(velocity[d]);
      }
    pressure.add(1., phi);
    current_time += parameters.time_step;
    return report;
  }



  double
  AdaptiveStepper::max_divergence() const
  {
    Vector weak(grid.locally_owned_dofs(),
                grid.triangulation().get_communicator());
    pressure_operators->weak_divergence(
      {{&velocity[0], &velocity[1], &velocity[2]}}, weak);
    const Vector &inverse_mass = pressure_operators->inverse_lumped_mass();
    double        m            = 0;
    for (const auto dof : grid.locally_owned_dofs())
      if (!wall_dofs.is_element(dof))
        m = std::max(m, std::abs(weak[dof] * inverse_mass[dof]));
    return Utilities::MPI::max(m, grid.triangulation().get_communicator());
  }



  double
  AdaptiveStepper::time() const
  {
    return current_time;
  }



  void
  AdaptiveStepper::set_viscosity(const Vector &mu)
  {
    viscosity         = mu;
    ghosted_viscosity = viscosity;
    if (stokes)
      stokes->assemble(viscosity);
    else
      viscous->update_viscosity(viscosity);
  }



  FiniteElementPressure &
  AdaptiveStepper::operators()
  {
    return *pressure_operators;
  }



  const std::array<AdaptiveStepper::Vector, 3> &
  AdaptiveStepper::velocity_field() const
  {
    return velocity;
  }



  const AdaptiveStepper::Vector &
  AdaptiveStepper::pressure_field() const
  {
    return pressure;
  }



  void
  AdaptiveStepper::set_velocity(
    const std::function<std::array<double, 3>(const Point<3> &)> &u)
  {
    const IndexSet &owned = grid.locally_owned_dofs();
    for (const auto &cell : grid.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          {
            const auto dof = cell->vertex_dof_index(v, 0);
            if (!owned.is_element(dof))
              continue;
            const auto value = u(cell->vertex(v));
            for (unsigned int c = 0; c < 3; ++c)
              velocity[c][dof] = value[c];
          }
    for (auto &component : velocity)
      {
        component.compress(VectorOperation::insert);
        grid.constraints().distribute(component);
      }
  }



  std::array<AdaptiveStepper::Vector, 3> &
  AdaptiveStepper::reset_force(const std::array<double, 3> &body_force)
  {
    for (unsigned int c = 0; c < 3; ++c)
      force[c] = body_force[c];
    return force;
  }
} // namespace Capsule
