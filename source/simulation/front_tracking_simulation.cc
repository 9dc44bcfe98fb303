#include <capsule/base/atomic_output_file.h>
#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/base/stop_request.h>
#include <capsule/coupling/kernel.h>
#include <capsule/coupling/marker_coupling.h>
#include <capsule/fluid/discretization.h>
#include <capsule/fluid/fluid_solver.h>
#include <capsule/membrane/bending_force.h>
#include <capsule/membrane/constitutive_law.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>
#include <capsule/membrane/surface_curvature.h>
#include <capsule/simulation/capsule_layout.h>
#include <capsule/simulation/front_tracking_simulation.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace Capsule
{
  namespace
  {
    /**
     * The first-order small-deformation D_xy and its source. Capsules
     * (Barthes-Biesel & Rallison 1981): D = (5/4) (2 + nu_s)/(1 + nu_s)
     * epsilon in shear, independent of the viscosity ratio; nu_s = 1/2
     * for Neo-Hookean (25/12), C/(1 + C) for Skalak, which gives
     * (5/4)(2 + 3C)/(1 + 2C) (the paper prints (2 + 3C)/(1 + 2C), which
     * would not equal the Neo-Hookean value at C = 1, where the two laws
     * share G_s and the area modulus 3 G_s). The drop: Taylor (1932),
     * Ca (19 lambda + 16)/(16 lambda + 16). Planar extension strains at
     * twice the rate of shear at the same gamma_dot: twice the value.
     * Other flows: NaN.
     */
    std::pair<double, std::string>
    small_deformation_estimate(const RunParameters &p)
    {
      const double                   eps    = p.membrane.capillary_number;
      const double                   lambda = p.front_tracking.viscosity_ratio;
      std::pair<double, std::string> d;
      switch (p.membrane.law)
        {
          case LawType::drop:
            d = {eps * (19. * lambda + 16.) / (16. * lambda + 16.),
                 "Taylor: Ca (19 lambda + 16) / (16 lambda + 16)"};
            break;
          case LawType::skalak:
            {
              const double c = p.membrane.skalak_c;
              d              = {1.25 * (2. + 3. * c) / (1. + 2. * c) * eps,
                                "Barthes-Biesel: 5 (2 + 3C) epsilon / (4 (1 + 2C))"};
              break;
            }
          case LawType::neo_hookean:
          case LawType::yeoh:
            // The Yeoh law's cubic term is sixth order in the strain.
            d = {25. * eps / 12., "Barthes-Biesel: 25 epsilon / 12"};
            break;
        }
      if (p.fluid.imposed_flow == ImposedFlow::planar_extension)
        {
          d.first *= 2.;
          d.second = "twice the shear value, " + d.second;
        }
      else if (p.fluid.imposed_flow != ImposedFlow::simple_shear)
        d = {std::numeric_limits<double>::quiet_NaN(),
             "no theory for the flow '" + p.fluid.imposed_flow.name() + "'"};
      return d;
    }
  } // namespace



  namespace
  {
    /** The measured constant of an explicit membrane time-step limit for
     * the run's kernel and node advection: @p by_kernel holds it for the
     * B-spline kernels, the 4-Delta ones (cosine, Peskin) and the linear
     * one with Adams-Bashforth 2 nodes; forward Euler's stability interval
     * on the negative axis is twice AB2's, and so is its measured limit. */
    double
    measured_constant(const FrontTrackingParameters &f,
                      const std::array<double, 3>   &by_kernel)
    {
      double c = by_kernel[0];
      switch (f.kernel)
        {
          case KernelType::cosine:
          case KernelType::peskin_4_point:
            c = by_kernel[1];
            break;
          case KernelType::linear:
            c = by_kernel[2];
            break;
          case KernelType::cubic_b_spline:
          case KernelType::divergence_conforming_b_spline:
            break;
        }
      return f.node_advection == NodeAdvectionScheme::forward_euler ? 2. * c :
                                                                      c;
    }



    /** The membrane's sampling against the grid: the mean and largest
     * edge of its current positions and the finest fluid spacing. */
    struct Sampling
    {
      double mean_edge, largest_edge, spacing;
    };

    Sampling
    sampling(const ShellMesh &mesh, const FluidParameters &fluid)
    {
      const auto &x     = mesh.current_positions;
      double      total = 0, largest = 0;
      for (const auto &t : mesh.triangles())
        for (unsigned int c = 0; c < 3; ++c)
          {
            const double length = (x.col(t[c]) - x.col(t[(c + 1) % 3])).norm();
            total += length;
            largest = std::max(largest, length);
          }
      const auto h = fluid.spacing();
      return {total / (3. * mesh.n_triangles()),
              largest,
              std::min({h[0], h[1], h[2]})};
    }



    /**
     * Refuses `Bending model = fitted` with membrane edges well below the
     * fluid spacing: the membrane is then only as smooth as the velocity
     * interpolant (C^2 for the cubic B-splines), the fit resolves the kinks
     * that puts on it at the grid's scale, and its force grows as 1/h_e
     * there; measured with the divergence-conforming pair, D drifts by
     * 2-5% at h_e = Delta/2 and is steady at 0.9 Delta and 1.2 Delta
     * (doc/bending.md).
     */
    void
    check_fitted_bending_resolution(const RunParameters &p,
                                    const ShellMesh     &mesh)
    {
      const MembraneParameters &m = p.membrane;
      if (m.bending_modulus == 0. || m.bending_model != BendingModel::fitted)
        return;
      const Sampling edges = sampling(mesh, p.fluid);
      const double   h_e = edges.mean_edge, delta = edges.spacing;
      if (h_e < 0.8 * delta)
        throw InputError(ParameterReader::entry_error(
          "Membrane",
          "Bending model",
          "is fitted, but the mean membrane edge " + std::to_string(h_e) +
            " is below 0.8 times the finest fluid spacing " +
            std::to_string(delta) +
            ": below the grid's scale the fitted force resolves the kinks "
            "of the velocity interpolant and the run drifts (doc/bending.md). "
            "Coarsen the membrane ('Icosphere level'), refine the grid, or "
            "use cotangent."));
    }



    /**
     * Refuses a time step above the explicit stability limit of the bending
     * force, dt < C mu h_e Delta^2 / kappa (h_e the mean membrane edge,
     * Delta the finest fluid spacing, mu the mean of the two viscosities),
     * with C measured in Stokes flow, the most restrictive regime measured
     * (doc/bending.md): 2.3 for Adams-Bashforth 2 nodes and the B-spline
     * kernels, 2.5 times that with the cosine and Peskin kernels, 0.3 times
     * that with the linear kernel; twice each with forward Euler.
     */
    void
    check_bending_time_step(const RunParameters &p, const ShellMesh &mesh)
    {
      const MembraneParameters &m = p.membrane;
      if (m.bending_modulus == 0.)
        return;
      const Sampling edges = sampling(mesh, p.fluid);
      const double   h_e = edges.mean_edge, delta = edges.spacing;
      const double   kappa =
        m.bending_modulus * m.modulus() * m.radius * m.radius;
      const double mu =
        0.5 * p.fluid.viscosity * (1. + p.front_tracking.viscosity_ratio);
      const double c =
        measured_constant(p.front_tracking, {{2.3, 2.5 * 2.3, 0.3 * 2.3}});
      const double limit = c * mu * h_e * delta * delta / kappa;
      if (p.fluid.time_step > limit)
        {
          std::ostringstream message;
          message << "is " << p.fluid.time_step
                  << ", above the stability limit of the membrane's bending "
                     "force, "
                  << limit << " = " << c
                  << " mu h_e Delta^2 / kappa (kappa = " << kappa
                  << " from 'Bending modulus', mean membrane edge h_e = " << h_e
                  << ", finest fluid spacing Delta = " << delta
                  << "; the constant " << c
                  << " is the measured limit of this node advection and "
                     "kernel, doc/bending.md). Reduce 'Time step' below it, "
                     "or coarsen the membrane or the grid.";
          throw InputError(
            ParameterReader::entry_error("Fluid", "Time step", message.str()));
        }
    }



    /**
     * Refuses a time step above the explicit stability limit of the
     * in-plane force, dt < C mu Delta / M (M = K + G_s the sheet's
     * small-strain longitudinal modulus, K its area modulus, Delta the
     * finest fluid spacing, mu the geometric mean of the two viscosities):
     * the rate of a grid-scale compression mode. C was measured with Skalak
     * C = 50 at two grids and lambda = 1 and 5, and with NH at one grid,
     * Adams-Bashforth 2 nodes (doc/rbc.md): 11
     * with the B-spline kernels, 16 with the cosine and Peskin kernels, 4.5
     * with the linear one (whose limit falls with refinement); twice that
     * with forward Euler (measured with three kernels).
     */
    void
    check_membrane_time_step(const RunParameters                   &p,
                             const std::vector<MembraneParameters> &membranes)
    {
      // The fluid's own limit first, so that a time step beyond both is
      // refused with the convective message the fluid gives anyway.
      FluidSolver::checked_time_step(p.fluid);
      // The stiffest capsule's sheet, and the contact spring, which takes
      // the largest modulus (FrontTrackingCoupling).
      double K = 0, G = 0, G_max = 0;
      for (const MembraneParameters &m : membranes)
        {
          const auto law = ConstitutiveLaw::create(m);
          G_max          = std::max(G_max, law->modulus());
          if (law->area_modulus() + law->modulus() > K + G)
            {
              K = law->area_modulus();
              G = law->modulus();
            }
        }
      if (K == 0.)
        return;
      // A contact spring stiffer than the sheet takes its place (the
      // default, G_s, is softer than K + G_s; a stiffer one is unmeasured).
      const double M     = std::max(K + G, p.capsules.contact_strength * G_max);
      const auto   h     = p.fluid.spacing();
      const double delta = std::min({h[0], h[1], h[2]});
      // The geometric mean of the two viscosities: it collapses the limits
      // measured at lambda = 1 and 5, which the arithmetic mean does not.
      const double mu =
        p.fluid.viscosity * std::sqrt(p.front_tracking.viscosity_ratio);
      const double c = measured_constant(p.front_tracking, {{11., 16., 4.5}});
      const double limit = c * mu * delta / M;
      if (p.fluid.time_step > limit)
        {
          std::ostringstream message;
          message << "is " << p.fluid.time_step
                  << ", above the stability limit of the membrane's in-plane "
                     "force, "
                  << limit << " = " << c << " mu Delta / M (M = K + G_s = " << M
                  << ", the sheet's longitudinal modulus of the stiffest "
                     "capsule from 'Capillary number' or the capsule list's "
                     "and 'Skalak C'; finest fluid spacing Delta = "
                  << delta << "; the constant " << c
                  << " is the measured limit of this node advection and "
                     "kernel, doc/rbc.md). Reduce 'Time step' below it.";
          throw InputError(
            ParameterReader::entry_error("Fluid", "Time step", message.str()));
        }
    }



    /** Where the capsules of subsection Capsules start, described for
     * messages. */
    std::string
    layout_source(const RunParameters &p)
    {
      return p.capsules.capsule_list.empty() ?
               "the random placement (seed " +
                 std::to_string(p.capsules.placement_seed) + ")" :
               "<" + p.capsules.capsule_list + ">";
    }



    /** The contact gap: 'Contact range' finest spacings. */
    double
    contact_gap(const RunParameters &p)
    {
      const auto h = p.fluid.spacing();
      return p.capsules.contact_range * std::min({h[0], h[1], h[2]});
    }



    /** The placements of subsection Capsules (the single capsule of
     * subsection Membrane by default). */
    std::vector<CapsulePlacement>
    capsule_placements(const RunParameters &p, const Kernel &kernel)
    {
      if (!p.capsules.many())
        return CapsuleLayout::placements(p, 0., {}, 0.);
      // The random placement's capsules: subsection Membrane's mesh about
      // the origin, at 'Radius'.
      MembraneParameters one = p.membrane;
      one.center             = {{0., 0., 0.}};
      const ShellMesh single = ShellMeshFactory::create(one);
      const double reach = single.current_positions.colwise().norm().maxCoeff();
      return CapsuleLayout::placements(
        p,
        reach,
        FrontTrackingCoupling::contact_box(p, kernel),
        contact_gap(p));
    }



    /** The capsules of @p placements as one membrane of several
     * components, refused with an InputError naming them if two overlap or
     * come within the contact range, or one comes that near a wall's band.
     */
    ShellMesh
    suspension(const RunParameters                 &p,
               const std::vector<CapsulePlacement> &placements,
               const Kernel                        &kernel)
    {
      ShellMesh mesh = ShellMeshFactory::create(p.membrane, placements);
      CapsuleLayout::check(mesh,
                           FrontTrackingCoupling::contact_box(p, kernel),
                           contact_gap(p),
                           layout_source(p));
      return mesh;
    }



    /**
     * The membrane of @p p, refused with an InputError if the kernel
     * support of a node reaches a wall or the capsule with its support
     * spans a whole period (it would overlap its own image). Checked
     * before the fluid is built, so that a refused case costs nothing.
     */
    ShellMesh
    fitting_membrane(const RunParameters                   &p,
                     const std::vector<CapsulePlacement>   &placements,
                     const std::vector<MembraneParameters> &membranes,
                     const Kernel                          &kernel)
    {
      const FluidParameters      &f = p.fluid;
      const std::array<double, 3> h = f.spacing();
      ShellMesh mesh = p.capsules.many() ? suspension(p, placements, kernel) :
                                           ShellMeshFactory::create(p.membrane);
      // The lattice the kernel sees (the finest level of an adaptive mesh).
      const std::array<unsigned int, 3> n = f.finest_cells();
      std::array<double, 3>             lower;
      for (unsigned int d = 0; d < 3; ++d)
        lower[d] = -0.5 * f.extent[d];
      const std::string advice =
        " Enlarge 'Box extent' or refine 'Cells' (subsection Fluid), or "
        "move 'Center' or reduce 'Radius' (subsection Membrane).";
      try
        {
          MarkerCoupling(LatticeLayout(n, f.periodic(), h), lower, kernel)
            .update(mesh.current_positions);
        }
      catch (const std::runtime_error &e)
        {
          throw InputError("the capsule does not fit in the fluid box with "
                           "the kernel support: " +
                           std::string(e.what()) + advice);
        }
      for (unsigned int k = 0; k < mesh.n_components(); ++k)
        for (unsigned int d = 0; d < 3; ++d)
          {
            const auto [begin, end] = mesh.component_nodes(k);
            const auto row =
              mesh.current_positions.row(d).segment(begin, end - begin);
            const double span =
              row.maxCoeff() - row.minCoeff() + 2. * kernel.support() * h[d];
            if (f.periodic()[d] && span >= f.extent[d])
              throw InputError(
                "the capsule with its kernel support spans " +
                std::to_string(span) + " in the periodic direction " +
                "xyz"[d] + ", not less than the period " +
                std::to_string(f.extent[d]) +
                ": it would overlap its periodic image." + advice);
          }
      check_bending_time_step(p, mesh);
      check_fitted_bending_resolution(p, mesh);
      check_membrane_time_step(p, membranes);
      // A scheme that cannot serve this mesh says so now, not at step 1.
      BendingForce::create(p.membrane, mesh);
      return mesh;
    }



    /** The fluid of @p p ('Grid arrangement'), its mesh adapted to @p mesh
     * and @p kernel (the coupling's stencils must exist before the first
     * spreading). */
    std::unique_ptr<FluidSolver>
    fluid_around(MPI_Comm             communicator,
                 const RunParameters &p,
                 const ShellMesh     &mesh,
                 const Kernel        &kernel,
                 dealii::TimerOutput &timer)
    {
      auto fluid = Discretization::named(p.fluid.grid_arrangement)
                     .create(communicator, p.fluid, kernel.support(), &timer);
      fluid->refine(mesh.current_positions);
      return fluid;
    }
  } // namespace



  FrontTrackingSimulation::FrontTrackingSimulation(
    const RunParameters &parameters,
    MPI_Comm             communicator)
    : parameters(parameters)
    , root(dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
    , kernel(Kernel::create(parameters.front_tracking.kernel))
    , placements(capsule_placements(parameters, *kernel))
    , membranes(CapsuleLayout::membranes(parameters.membrane,
                                         placements,
                                         layout_source(parameters)))
    , mesh(fitting_membrane(parameters, placements, membranes, *kernel))
    , timer(communicator,
            std::cout,
            dealii::TimerOutput::never,
            dealii::TimerOutput::wall_times)
    , fluid_solver(fluid_around(communicator, parameters, mesh, *kernel, timer))
    , coupling(parameters, membranes, mesh, *fluid_solver, *kernel)
    , membrane_writer(parameters.output_folder, "membrane")
    , fluid_output(coupling.make_output(parameters.output_folder, "fluid"))
    , series(parameters.fluid.time_step, parameters.log_every)
    , rheology(parameters.fluid.time_step, parameters.log_every)
    , stateful_parts{&series,
                     &rheology,
                     fluid_solver.get(),
                     &coupling,
                     &tank_treading,
                     fluid_output.get()}
  {
    // The membrane series' collection file is the root's alone.
    if (root)
      stateful_parts.push_back(&membrane_writer);
    const FluidParameters &f = parameters.fluid;
    const std::size_t      n_steps_planned =
      static_cast<std::size_t>(std::ceil(f.end_time / f.time_step)) + 2;
    for (unsigned int k = 0; k < mesh.n_components(); ++k)
      {
        const ShapeDiagnostics shape(mesh, mesh.current_positions, k);
        reference_volume.push_back(shape.volume);
        reference_area.push_back(shape.area);
        const auto [begin, end] = mesh.component_nodes(k);
        unsigned int top;
        mesh.current_positions.row(1)
          .segment(begin, end - begin)
          .maxCoeff(&top);
        tracked_node.push_back(begin + top);
        if (mesh.n_components() > 1)
          capsule_series.emplace_back(f.time_step,
                                      parameters.log_every,
                                      "run.samples.capsule_" +
                                        std::to_string(k + 1));
      }
    for (CapsuleSeries &c : capsule_series)
      {
        c.reserve(n_steps_planned / parameters.log_every + 2);
        stateful_parts.push_back(&c);
      }
    tank_treading.reserve(n_steps_planned);
    series.reserve(n_steps_planned / parameters.log_every + 2);
    rheology.reserve(n_steps_planned / parameters.log_every + 2);
    record_tracked_node();
  }



  namespace
  {
    /** ", law L, capillary number e", or with capsules of several laws or
     * capillary numbers each pair with its number of capsules. */
    std::string
    laws_text(const std::vector<MembraneParameters> &membranes)
    {
      std::vector<std::pair<std::string, unsigned int>> kinds;
      for (const MembraneParameters &m : membranes)
        {
          std::ostringstream kind;
          kind << m.law.name() << " " << m.capillary_number;
          const auto seen =
            std::find_if(kinds.begin(), kinds.end(), [&](const auto &k) {
              return k.first == kind.str();
            });
          if (seen != kinds.end())
            ++seen->second;
          else
            kinds.emplace_back(kind.str(), 1);
        }
      if (kinds.size() == 1)
        {
          std::ostringstream text;
          text << ", law " << membranes[0].law.name() << ", capillary number "
               << membranes[0].capillary_number;
          return text.str();
        }
      std::string text = ", laws and capillary numbers ";
      for (unsigned int k = 0; k < kinds.size(); ++k)
        text += (k > 0 ? " + " : "") + kinds[k].first + " (" +
                std::to_string(kinds[k].second) + ")";
      return text;
    }



    std::string
    entries_text(const std::map<std::string, std::string> &entries)
    {
      std::string text;
      for (const auto &[key, value] : entries)
        text += key + " = " + value + "\n";
      return text;
    }
  } // namespace



  FluidSolver::StepReport
  FrontTrackingSimulation::step()
  {
    {
      dealii::TimerOutput::Scope scope(timer, "membrane force");
      coupling.compute_force();
    }
    const bool material_due = coupling.material_due(n_steps_done);
    {
      dealii::TimerOutput::Scope scope(timer, "kernel weights, spreading");
      coupling.spread_force(material_due);
    }
    if (material_due)
      {
        dealii::TimerOutput::Scope scope(timer, "indicator, material");
        coupling.update_material();
      }
    // Throws with the fluid state of the previous step unchanged.
    const auto report = fluid_solver->step();
    ++n_steps_done;
    {
      dealii::TimerOutput::Scope scope(timer, "interpolation, advance");
      if (!coupling.interpolate_velocity())
        throw FluidSolver::StateLost(
          "the membrane velocity is not finite (NaN or Inf): "
          "the run is unstable; try a smaller time step.");
      coupling.advance(mesh.current_positions, parameters.fluid.time_step);
    }
    // Outside that section: an adaptive fluid times it as "re-mesh".
    fluid_solver->refine(mesh.current_positions);
    record_tracked_node();
    return report;
  }



  FrontTrackingSimulation::Sample
  FrontTrackingSimulation::sample(const unsigned int capsule) const
  {
    std::vector<ElasticForce::ElementState> element;
    coupling.elastic_force().element_states(mesh.current_positions, element);
    return sample(capsule, element);
  }



  FrontTrackingSimulation::Sample
  FrontTrackingSimulation::sample(
    const unsigned int                             capsule,
    const std::vector<ElasticForce::ElementState> &element) const
  {
    const ShapeDiagnostics shape(mesh, mesh.current_positions, capsule);
    Sample                 s;
    s.time                = fluid_solver->time();
    s.taylor_deformation  = shape.taylor_deformation();
    s.profile_deformation = shape.profile_deformation;
    s.theta               = shape.theta;
    s.L                   = shape.L;
    s.B                   = shape.B;
    s.W                   = shape.W;
    s.volume_ratio        = shape.volume / reference_volume[capsule];
    s.area_ratio          = shape.area / reference_area[capsule];
    s.centroid            = shape.centroid;
    s.tracked_node        = mesh.current_positions.col(tracked_node[capsule]);
    s.tau_min             = std::numeric_limits<double>::max();
    s.tau_max             = -std::numeric_limits<double>::max();
    double compressive = 0, total = 0;
    const auto [first, last] = mesh.component_triangles(capsule);
    for (unsigned int t = first; t < last; ++t)
      {
        const ElasticForce::ElementState &e = element[t];
        s.tau_min                           = std::min(s.tau_min, e.tau_2);
        s.tau_max                           = std::max(s.tau_max, e.tau_1);
        total += e.reference_area;
        if (e.compressive)
          compressive += e.reference_area;
      }
    s.compressive_fraction = compressive / total;
    return s;
  }



  void
  FrontTrackingSimulation::add_samples()
  {
    coupling.elastic_force().element_states(mesh.current_positions, states);
    series.add(sample(0, states));
    for (unsigned int k = 0; k < capsule_series.size(); ++k)
      capsule_series[k].add(k == 0 ? series.back() : sample(k, states));
    if (measures_rheology() && n_steps_done > 0)
      rheology.add(rheology_sample());
  }



  bool
  FrontTrackingSimulation::measures_rheology() const
  {
    return parameters.fluid.imposed_flow == ImposedFlow::simple_shear;
  }



  RheologySeries::Sample
  FrontTrackingSimulation::rheology_sample() const
  {
    const FluidParameters &f      = parameters.fluid;
    const double           volume = f.extent[0] * f.extent[1] * f.extent[2];
    const double           scale  = f.viscosity * f.shear_rate;
    const Eigen::Matrix3d  moment = coupling.stress_moment();
    const Eigen::Matrix3d  stress =
      0.5 * (moment + moment.transpose()) / (volume * scale);
    RheologySeries::Sample s;
    s.time                     = fluid_solver->time();
    s.viscosity_from_stress    = 1. + stress(0, 1);
    s.viscosity_from_walls     = fluid_solver->wall_shear_rate() / f.shear_rate;
    s.first_normal_difference  = stress(0, 0) - stress(1, 1);
    s.second_normal_difference = stress(1, 1) - stress(2, 2);
    return s;
  }



  void
  FrontTrackingSimulation::write_csv() const
  {
    if (!root)
      return;
    series.write_csv(parameters.output_folder + "/capsule.csv");
    if (!capsule_series.empty())
      CapsuleSeries::write_csv(parameters.output_folder + "/capsules.csv",
                               capsule_series);
    if (!rheology.empty())
      rheology.write_csv(parameters.output_folder + "/rheology.csv");
  }



  void
  FrontTrackingSimulation::write_membrane()
  {
    if (!root || parameters.front_tracking.vtu_interval <= 0)
      return;
    coupling.elastic_force().element_states(mesh.current_positions, states);
    membrane_writer.write(fluid_solver->time(), mesh, states);
  }



  void
  FrontTrackingSimulation::write_fluid()
  {
    if (parameters.front_tracking.fluid_output_interval <= 0.)
      return;
    // The indicator exists with fluid output (FrontTrackingCoupling).
    coupling.compute_indicator();
    fluid_output->write();
  }



  void
  FrontTrackingSimulation::save(Checkpoint &checkpoint) const
  {
    checkpoint.set_text("run.parameters", entries_text(parameters.entries));
    checkpoint.set_scalar("run.steps", n_steps_done);
    checkpoint.set_scalar("run.wall_time",
                          earlier_wall_time + clock.wall_time());
    checkpoint.set_scalar("run.segment_steps", n_steps_done - earlier_steps);
    const Eigen::Matrix3Xd &reference = mesh.reference_positions();
    checkpoint.set("membrane.reference", reference.data(), reference.size());
    checkpoint.set("membrane.positions",
                   mesh.current_positions.data(),
                   mesh.current_positions.size());
    for (const Resumable *part : stateful_parts)
      part->save(checkpoint);
  }



  void
  FrontTrackingSimulation::write_checkpoint()
  {
    // Collective: the fluid state spread over the ranks first, in files
    // that the root's checkpoint then names.
    const std::vector<std::string> superseded =
      fluid_solver->write_distributed_state(parameters.output_folder,
                                            n_steps_done);
    if (!root)
      return;
    Checkpoint checkpoint;
    save(checkpoint);
    checkpoint.write(parameters.output_folder + "/checkpoint.h5");
    std::error_code ec;
    for (const auto &file : superseded)
      std::filesystem::remove(std::filesystem::path(parameters.output_folder) /
                                file,
                              ec);
  }



  void
  FrontTrackingSimulation::resume(const Checkpoint &checkpoint)
  {
    // Settings first: a checkpoint of another case must not be half-loaded.
    if (!parameters.entries.empty())
      {
        std::map<std::string, std::string> written;
        std::istringstream lines(checkpoint.get_text("run.parameters"));
        std::string        line;
        while (std::getline(lines, line))
          {
            const auto eq = line.find(" = ");
            if (eq != std::string::npos)
              written[line.substr(0, eq)] = line.substr(eq + 3);
          }
        // A checkpoint of an earlier version may name a moved entry the
        // old way and lack a new one.
        const auto saved =
          ParameterReader::canonical_entries(written,
                                             parameters.fluid.moved_keys,
                                             parameters.default_entries);
        std::string differences;
        for (const auto &[key, value] : parameters.entries)
          {
            if (parameters.resumable_entries.count(key) > 0)
              continue;
            const auto        it = saved.find(key);
            const std::string old =
              it == saved.end() ? "(not set)" : it->second;
            if (old != value)
              differences += "\n  " + key + ": the checkpoint has <" + old +
                             ">, this file <" + value + ">";
          }
        if (!differences.empty())
          {
            std::string resumable;
            for (const std::string &key : parameters.resumable_entries)
              resumable += (resumable.empty() ? "" : ", ") + key;
            throw InputError("the checkpoint in <" + parameters.output_folder +
                             "> was written with other settings; only " +
                             resumable +
                             " may change on --resume:" + differences);
          }
      }
    const Eigen::Matrix3Xd &reference = mesh.reference_positions();
    const auto             &saved_reference =
      checkpoint.get("membrane.reference", reference.size());
    if (!Eigen::Map<const Eigen::Matrix3Xd>(saved_reference.data(),
                                            3,
                                            reference.cols())
           .isApprox(reference, 1e-12))
      throw InputError("the checkpoint's membrane reference shape differs "
                       "from the one this parameter file builds.");
    const auto &positions =
      checkpoint.get("membrane.positions", reference.size());
    mesh.current_positions =
      Eigen::Map<const Eigen::Matrix3Xd>(positions.data(), 3, reference.cols());
    n_steps_done =
      static_cast<unsigned int>(checkpoint.get_scalar("run.steps"));
    earlier_steps     = n_steps_done;
    earlier_wall_time = checkpoint.get_scalar("run.wall_time");
    // A segment that ended off the 'Log every' cadence (--steps, the end
    // time of the first segment) sampled its last step; the whole run
    // would not have: load() drops that row.
    for (Resumable *part : stateful_parts)
      part->load(checkpoint);
    const double      dt = parameters.fluid.time_step;
    const std::size_t n_steps_planned =
      static_cast<std::size_t>(std::ceil(parameters.fluid.end_time / dt)) + 2;
    tank_treading.reserve(n_steps_planned);
    series.reserve(n_steps_planned / parameters.log_every + 2);
    rheology.reserve(n_steps_planned / parameters.log_every + 2);
    for (CapsuleSeries &c : capsule_series)
      c.reserve(n_steps_planned / parameters.log_every + 2);
  }



  FrontTrackingSimulation::Outcome
  FrontTrackingSimulation::run(std::ostream &log)
  {
    const FluidParameters &f        = parameters.fluid;
    const MPI_Comm         comm     = fluid_solver->get_communicator();
    const bool             resuming = !series.empty();
    StopRequest            stop;
    log << (resuming ?
              "Resuming at step " + std::to_string(n_steps_done) +
                " (t = " + std::to_string(fluid_solver->time()) + "). " :
              std::string())
        << (mesh.n_components() > 1 ?
              std::to_string(mesh.n_components()) + " capsules (" +
                (parameters.capsules.capsule_list.empty() ?
                   "random placement, seed " +
                     std::to_string(parameters.capsules.placement_seed) :
                   "<" + parameters.capsules.capsule_list + ">") +
                ", volume fraction " + std::to_string(volume_fraction()) +
                "): " + std::to_string(mesh.n_nodes()) + " nodes in all" :
              "Capsule: " + std::to_string(mesh.n_nodes()) + " nodes")
        << laws_text(membranes);
    if (coupling.bending_force())
      {
        log << ", bending E_b " << parameters.membrane.bending_modulus << " ("
            << parameters.membrane.bending_model;
        if (parameters.membrane.preferred_curvature ==
            PreferredCurvature::reference_shape)
          log << ", c0 the reference shape's 2H)";
        else
          log << ", c0 R " << parameters.membrane.spontaneous_curvature << ")";
      }
    if (coupling.contact_force() && mesh.n_components() > 1)
      log << ", contact " << parameters.capsules.contact_strength
          << " G_s within " << parameters.capsules.contact_range << " h";
    log << ", viscosity ratio " << parameters.front_tracking.viscosity_ratio
        << ", density ratio " << parameters.front_tracking.density_ratio
        << "; fluid " << fluid_solver->mesh_summary() << " ("
        << f.grid_arrangement << "), " << f.imposed_flow << ", ";
    const std::string stokes_iterations = fluid_solver->stokes_iterations(
      parameters.front_tracking.viscosity_ratio != 1.);
    // The solve whose iterations the progress line counts.
    const std::string iteration_label =
      f.stokes() && !stokes_iterations.empty() ? stokes_iterations : "CG";
    if (f.stokes())
      {
        log << "Stokes flow (";
        if (stokes_iterations.empty())
          log << "direct solve";
        else
          log << stokes_iterations << ", tolerance " << f.stokes_tolerance;
        log << " per step), dt " << f.time_step;
      }
    else
      log << "Re " << f.reynolds_number << ", dt " << f.time_step
          << " (convective limit " << fluid_solver->convective_time_step_limit()
          << ", viscous number nu dt/h^2 " << f.viscous_number()
          << "), pressure " << f.pressure_solver << ", viscous "
          << f.viscous_solver
          << (f.viscous_solver == ViscousSolver::adi ?
                " (" + f.adi_form.name() + " form)" :
                "");
    log << ", kernel " << parameters.front_tracking.kernel << "\n";
    if (!f.stokes() && f.viscous_solver == ViscousSolver::adi &&
        f.adi_form == AdiForm::velocity && f.viscous_number() > 1.)
      log << "Warning: 'ADI form = velocity' (the paper's eq. 19) at nu dt/h^2 "
          << f.viscous_number()
          << " > 1: its steady splitting error grows with nu dt/h^2 and "
             "raised D_xy by 0.7% at 0.8 and 1.8% at 3.3 in the measurements "
             "of doc/validation_small_deformation.md; 'ADI form = increment' "
             "has none.\n";

    const unsigned int n_steps =
      static_cast<unsigned int>(std::ceil(f.end_time / f.time_step - 1e-9));
    // Steps between events of simulated-time cadence @p interval (0: none).
    const auto steps_between = [&](const double interval) -> unsigned int {
      return interval > 0 ? std::max(1u,
                                     static_cast<unsigned int>(
                                       std::lround(interval / f.time_step))) :
                            0;
    };
    const unsigned int vtu_every =
      steps_between(parameters.front_tracking.vtu_interval);
    const unsigned int fluid_every =
      steps_between(parameters.front_tracking.fluid_output_interval);
    const unsigned int checkpoint_every =
      steps_between(parameters.checkpoint_interval);
    const double checkpoint_wall = 60. * parameters.checkpoint_wall_interval;
    if (!resuming)
      {
        add_samples();
        write_membrane();
        write_fluid();
      }
    clock.restart();
    double                  last_checkpoint = 0;
    Outcome                 outcome         = Outcome::finished;
    FluidSolver::StepReport report{0, 0.};
    for (unsigned int n = n_steps_done + 1; n <= n_steps; ++n)
      {
        try
          {
            report = step();
            // Inside: its kernel update refuses a membrane at a wall.
            if (fluid_every > 0 && n % fluid_every == 0)
              write_fluid();
          }
        catch (const std::exception &e)
          {
            log << "The run stopped at step " << n
                << " (t = " << fluid_solver->time() << "): " << e.what()
                << "\n";
            if (dynamic_cast<const FluidSolver::StateLost *>(&e) == nullptr)
              {
                write_checkpoint();
                log << "The state before this step (step " << n_steps_done
                    << ") is in checkpoint.h5.";
              }
            log << " The output up to here is kept.\n";
            outcome = Outcome::failed;
            break;
          }
        if (n % parameters.log_every == 0 || n == n_steps)
          {
            const double previous = series.back().taylor_deformation;
            add_samples();
            const Sample &s = series.back();
            if (series.jumped(0.2))
              {
                log << "The run stopped at step " << n << ": D_xy jumped from "
                    << previous << " to " << s.taylor_deformation
                    << " within one log interval; the run is unstable "
                       "(try a smaller time step). The output up to here "
                       "is kept.\n";
                outcome = Outcome::failed;
                break;
              }
            const double per_step =
              clock.wall_time() / (n_steps_done - earlier_steps);
            char line[256];
            std::snprintf(line,
                          sizeof(line),
                          "step %7u  t %8.3f  D_xy %.4f  theta/pi %.4f  "
                          "V/V0 %.5f  %s %u (%.1e)  div %.1e  %.4f s/step  "
                          "%.0f s left\n",
                          n,
                          s.time,
                          s.taylor_deformation,
                          s.theta / M_PI,
                          s.volume_ratio,
                          iteration_label.c_str(),
                          report.pressure_iterations,
                          report.pressure_residual,
                          fluid_solver->max_divergence(),
                          per_step,
                          per_step * (n_steps - n));
            log << line << std::flush;
            write_csv();
          }
        if (vtu_every > 0 && n % vtu_every == 0)
          write_membrane();
        // One reduction decides for every rank: a signal on any of them
        // (the largest number names it everywhere), or the root's clock.
        int flags[2] = {StopRequest::signal(),
                        checkpoint_wall > 0 && root &&
                            clock.wall_time() - last_checkpoint >
                              checkpoint_wall ?
                          1 :
                          0};
        MPI_Allreduce(MPI_IN_PLACE, flags, 2, MPI_INT, MPI_MAX, comm);
        if (flags[0] != 0 || flags[1] != 0 ||
            (checkpoint_every > 0 && n % checkpoint_every == 0))
          {
            write_checkpoint();
            last_checkpoint = clock.wall_time();
          }
        if (flags[0] != 0)
          {
            log << "Stopped by " << StopRequest::name(flags[0])
                << " after step " << n << " (t = " << fluid_solver->time()
                << "); the state is in checkpoint.h5.\n";
            outcome = Outcome::interrupted;
            break;
          }
      }
    write_csv();
    if (outcome == Outcome::finished)
      write_checkpoint();
    write_summary(log);
    return outcome;
  }



  void
  FrontTrackingSimulation::write_summary(std::ostream &log)
  {
    // Steady values: averages over the last part of the run.
    const CapsuleSeries::Steady steady =
      series.steady(parameters.front_tracking.averaging_window);
    const auto small_deformation = small_deformation_estimate(parameters);
    std::ostringstream summary;
    summary << std::setprecision(6) << "steady D_xy            "
            << steady.taylor_deformation << "   (mean over t in ["
            << steady.from << ", " << steady.to << "], " << steady.n_samples
            << " samples)\n"
            << "steady theta/pi        " << steady.theta / M_PI << "\n"
            << "peak D_xy              " << steady.peak_deformation
            << "   (at t = " << steady.peak_time
            << "; the paper's 'stable deformation' at small epsilon is "
               "the plateau before a slow decrease)\n"
            << "small-deformation D_xy " << small_deformation.first << "   ("
            << small_deformation.second << "; valid for small epsilon)\n"
            << "tank-treading period   ";
    const TankTreadingTracker::Period tt = tank_treading.period();
    if (tt.available)
      summary << tt.period << "   ("
              << (tt.full_turn ? "the last full turn" :
                                 "twice the last half turn")
              << " of the tracked node, t in [" << tt.from << ", " << tt.to
              << "]; a rigid sphere: 4 pi = " << 4. * M_PI << ")\n";
    else
      summary << "not available (the tracked node has not made half a turn "
                 "about the centre; run longer)\n";
    if (!capsule_series.empty())
      {
        double mean = 0, low = std::numeric_limits<double>::max(), high = 0;
        for (const CapsuleSeries &c : capsule_series)
          {
            const double d =
              c.steady(parameters.front_tracking.averaging_window)
                .taylor_deformation;
            mean += d / capsule_series.size();
            low  = std::min(low, d);
            high = std::max(high, d);
          }
        summary << "capsules               " << capsule_series.size()
                << ", volume fraction " << volume_fraction()
                << "; steady D_xy mean " << mean << ", range [" << low << ", "
                << high << "] (per capsule in capsules.csv; the lines "
                << "above are capsule 1's)\n";
      }
    if (!rheology.empty())
      {
        const RheologySeries::Steady r =
          rheology.steady(parameters.front_tracking.averaging_window);
        const double phi = volume_fraction();
        summary << "relative viscosity     " << r.mean.viscosity_from_stress
                << " from the particle stress, " << r.mean.viscosity_from_walls
                << " from the wall shear stress (mean over t in [" << r.from
                << ", " << r.to << "]; intrinsic viscosity (mu_r - 1)/phi "
                << (r.mean.viscosity_from_stress - 1.) / phi << " at phi "
                << phi << ", rigid spheres: 5/2)\n"
                << "normal stress diff.    N1 "
                << r.mean.first_normal_difference << ", N2 "
                << r.mean.second_normal_difference
                << " (mu gamma_dot; rheology.csv)\n";
      }
    const unsigned int segment_steps = n_steps_done - earlier_steps;
    // The membrane's sampling against the grid: kernel coupling usually asks
    // for edges below about h, and stretched tips exceed it first.
    const Sampling edges = sampling(mesh, parameters.fluid);
    summary << "membrane edges / h     largest "
            << edges.largest_edge / edges.spacing << ", mean "
            << edges.mean_edge / edges.spacing
            << "   (final shape, h the finest spacing " << edges.spacing
            << ")\n";
    summary << "smallest radius / h    "
            << 1. / (SurfaceCurvature(mesh).largest(mesh.current_positions) *
                     edges.spacing)
            << "   (final shape, 1 / the largest principal curvature; the "
               "kernels spread over about 2h on each side)\n";
    summary << "volume drift V/V0 - 1  " << series.back().volume_ratio - 1.
            << "\ngrid                   " << parameters.fluid.grid_arrangement
            << ", max |div u| " << fluid_solver->max_divergence()
            << (parameters.fluid.stokes() ? " after the last Stokes solve" :
                                            " after the last projection")
            << "\nmesh                   " << fluid_solver->mesh_summary()
            << (parameters.fluid.stokes() ?
                  "\nflow regime            Stokes (the steady Stokes "
                  "velocity of each step's force; no viscous time-step "
                  "error)" :
                  "\nviscous number         " +
                    std::to_string(parameters.fluid.viscous_number()) +
                    (parameters.fluid.viscous_solver == ViscousSolver::adi ?
                       "   (nu dt / h^2; the ADI's time-step error grows "
                       "with it)" :
                       "   (nu dt / h^2 at the finest spacing)"))
            << "\nsteps                  " << n_steps_done
            << "\ntime per step          "
            << (earlier_wall_time + clock.wall_time()) /
                 std::max(1u, n_steps_done)
            << " s\n";
    if (earlier_steps > 0)
      summary << "resumed                at step " << earlier_steps
              << "; the breakdown covers the " << segment_steps
              << " steps since\n";
    write_breakdown(summary);
    log << "\n" << summary.str();
    if (root)
      {
        AtomicOutputFile file(parameters.output_folder + "/summary.txt");
        file.stream() << summary.str();
        file.commit();
      }
  }



  void
  FrontTrackingSimulation::write_breakdown(std::ostream &out)
  {
    const auto times =
      timer.get_summary_data(dealii::TimerOutput::total_wall_time);
    double total = 0;
    for (const auto &[section, seconds] : times)
      total += seconds;
    const double per_step = 1. / std::max(1u, n_steps_done - earlier_steps);
    std::ostringstream table;
    table << std::fixed << "breakdown (wall time per step, rank 0):\n";
    for (const auto &[section, seconds] : times)
      table << "  " << std::left << std::setw(30) << section << std::right
            << std::setw(9) << std::setprecision(4) << seconds * per_step
            << " s " << std::setw(6) << std::setprecision(1)
            << 100. * seconds / total << " %\n";
    out << table.str();
  }



  void
  FrontTrackingSimulation::record_tracked_node()
  {
    // The node mean stands for the centroid: equal for the symmetric
    // steady shape, and free of the surface integrals of a ShapeDiagnostics.
    const auto [begin, end] = mesh.component_nodes(0);
    tank_treading.add(
      fluid_solver->time(),
      mesh.current_positions.col(tracked_node[0]),
      mesh.current_positions.middleCols(begin, end - begin).rowwise().mean());
  }



  double
  FrontTrackingSimulation::volume_fraction() const
  {
    double volume = 0;
    for (const double v : reference_volume)
      volume += v;
    const auto &e = parameters.fluid.extent;
    return volume / (e[0] * e[1] * e[2]);
  }



  TankTreadingTracker::Period
  FrontTrackingSimulation::tank_treading_period() const
  {
    return tank_treading.period();
  }



  unsigned int
  FrontTrackingSimulation::n_steps() const
  {
    return n_steps_done;
  }



  FluidSolver &
  FrontTrackingSimulation::fluid()
  {
    return *fluid_solver;
  }



  const ShellMesh &
  FrontTrackingSimulation::membrane() const
  {
    return mesh;
  }
} // namespace Capsule
