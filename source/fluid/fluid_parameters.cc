#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/fluid/discretization.h>
#include <capsule/fluid/fluid_parameters.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>

namespace Capsule
{
  using namespace dealii;

  void
  FluidParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Fluid");
    prm.add_parameter("Box extent",
                      extent,
                      "Lengths of the box in x, y, z, in units of R; the box "
                      "is centred on the origin. The paper uses 10, 10, 5.",
                      Patterns::List(Patterns::Double(0.), 3, 3));
    prm.add_parameter("Cells",
                      n_cells,
                      "Cells per direction (at least 8 each); the paper's "
                      "reference grid is 96, 96, 48.",
                      Patterns::List(Patterns::Integer(8, 4096), 3, 3));
    prm.add_parameter("Imposed flow",
                      imposed_flow,
                      "simple shear: u = (gamma_dot y, 0, 0), walls at y = "
                      "+-L_y/2 moving with it, x and z periodic (eq. 21). "
                      "planar extension: u = gamma_dot (x, -y, 0) prescribed "
                      "on the x and y faces, z periodic. channel: walls at "
                      "rest at y = +-L_y/2, x and z periodic, driven by "
                      "'Body force'. periodic box: periodic in every "
                      "direction, no walls, fluid at rest unless driven. The "
                      "initial velocity is the imposed flow (zero for the "
                      "channel and the periodic box).");
    prm.add_parameter("Periodic directions",
                      periodic_directions,
                      "auto: as the imposed flow implies (simple shear and "
                      "channel: x, z; planar extension: z; periodic box: x, "
                      "y, z). Otherwise a list of the periodic directions "
                      "(e.g. 'x' or 'x, z' or 'none'); the others are walls "
                      "carrying the imposed flow. y must be a wall for "
                      "simple shear and the channel, x and y for planar "
                      "extension.",
                      Patterns::Anything());
    prm.add_parameter("Shear rate",
                      shear_rate,
                      "gamma_dot of the imposed flow, in 1/time units (the "
                      "paper's unit is 1); for the channel only the rate in "
                      "the Reynolds number.",
                      Patterns::Double(0.));
    prm.add_parameter("Body force",
                      body_force,
                      "Force per unit volume on the fluid, in mu_c gamma_dot "
                      "/ R units.",
                      Patterns::List(Patterns::Double(), 3, 3));
    prm.add_parameter("Flow regime",
                      flow_regime,
                      "Navier-Stokes: the paper's projection method at "
                      "'Reynolds number', advancing the fluid by one time "
                      "step per step. Stokes: no inertia; every step solves "
                      "the steady Stokes equations for the current membrane "
                      "force. On 'Grid arrangement = staggered' directly "
                      "(FFT in x and z, a banded solve in y per mode: "
                      "StaggeredStokesSolver) for a uniform viscosity, by "
                      "GMRES preconditioned with that solve to 'Stokes "
                      "tolerance' for a viscosity ratio != 1; it needs "
                      "walls in y with x and z periodic (simple shear or "
                      "channel). On 'adaptive' Q1-Q1 with the local "
                      "pressure projection, by GMRES with a block "
                      "preconditioner to 'Stokes tolerance', any walls "
                      "(planar extension too). There is no Reynolds "
                      "number, no convective limit and no lag of the "
                      "velocity behind the force; the time step only "
                      "serves the membrane.");
    prm.add_parameter("Reynolds number",
                      reynolds_number,
                      "Re = rho R^2 gamma_dot / mu_c; the density follows "
                      "from it. The paper uses 0.1 to approximate Stokes "
                      "flow. Not used with 'Flow regime = Stokes'.",
                      Patterns::Double(0.));
    prm.add_parameter("Viscosity",
                      viscosity,
                      "Viscosity mu_c of the outer fluid (the unit of "
                      "viscosity).",
                      Patterns::Double(0.));
    prm.add_parameter("Time step",
                      time_step,
                      "Delta t in units of 1/gamma_dot; the paper uses "
                      "gamma_dot Delta t = 5e-4. Checked against the "
                      "convective limits before the run.",
                      Patterns::Double(0.));
    prm.add_parameter("End time",
                      end_time,
                      "Simulated time at which the run stops, in units of "
                      "1/gamma_dot." +
                        ParameterReader::resumable_note,
                      Patterns::Double(0.));
    {
      std::string arrangements;
      for (const Discretization *d : Discretization::all())
        arrangements += " " + d->name() + ": " + d->description();
      prm.add_parameter("Grid arrangement",
                        grid_arrangement,
                        "Where the unknowns live." + arrangements,
                        Patterns::Selection(Discretization::selection()));
    }
    prm.add_parameter("Viscous solver",
                      viscous_solver,
                      "Implicit part of the viscous term: ADI (three "
                      "tridiagonal line sweeps z, y, x, paper eq. 19), "
                      "implicit (the same 7-point operator unsplit, one CG "
                      "solve per component on an assembled matrix), or "
                      "implicit finite element (its Q1 weak form, 27-point "
                      "here, the one that also serves meshes with hanging "
                      "nodes).");
    prm.add_parameter("ADI form",
                      adi_form,
                      "What the ADI sweeps solve for. increment: the "
                      "predictor evaluates the whole viscous term at t^n "
                      "explicitly and the sweeps solve for the change "
                      "u* - u^n (approximate factorization in delta form): "
                      "a steady state satisfies the unsplit discrete "
                      "equations exactly, whatever nu dt / h^2. velocity: "
                      "the paper's eq. 19, the sweeps solve for u* itself; "
                      "its steady state carries a splitting error of order "
                      "nu dt / h^2 (measured in "
                      "doc/validation_small_deformation.md), kept for "
                      "comparison.");
    prm.add_parameter("Pressure solver",
                      pressure_solver,
                      "Discretization of the pressure projection, on the grid "
                      "vertices: finite difference (7-point Laplacian, "
                      "central divergence and gradient; uniform grids; CG "
                      "with ML AMG), finite difference FFT (the same operator "
                      "solved directly by FFT in z and FFT or cosine "
                      "transform in x; needs z periodic; the fast path), or "
                      "finite element (Q1 stiffness, weak divergence, "
                      "lumped-mass gradient; CG with ML AMG or the FFT "
                      "inverse, see Pressure preconditioner). On the "
                      "staggered grid ('Grid arrangement') the first two "
                      "solve its cell-centred 7-point operator, by CG with "
                      "ML AMG or directly by FFT and cosine transforms (any "
                      "periodicity).");
    prm.add_parameter("Pressure form",
                      pressure_form,
                      "non-incremental: the projection solves for the whole "
                      "pressure each step (Chorin, as the paper's eqs. 16-17); "
                      "its pressure is the physical one smoothed over "
                      "sqrt(nu dt). incremental: the predictor carries -grad "
                      "p^n / rho(x) and the projection solves for the "
                      "increment (van Kan), so the steady state has the exact "
                      "pressure and is discretely divergence-free, and the "
                      "density field enters the pressure term.");
    prm.add_parameter("Pressure preconditioner",
                      pressure_preconditioner,
                      "Preconditioner of the finite element pressure CG: AMG "
                      "(Trilinos ML, any mesh) or FFT (the exact inverse of "
                      "the Q1 operator on the uniform lattice by FFT in z and "
                      "FFT or cosine transform in x: 3-6 CG steps instead of "
                      "10-20 AMG steps; needs z periodic). The finite "
                      "difference CG uses AMG.");
    prm.add_parameter("Pressure tolerance",
                      pressure_tolerance,
                      "Relative residual reduction of the pressure CG solve "
                      "(dimensionless).",
                      Patterns::Double(1e-14, 1e-2));
    prm.add_parameter("Stokes tolerance",
                      stokes_tolerance,
                      "'Flow regime = Stokes': the residual of the GMRES "
                      "solve relative to the force's norm (dimensionless), "
                      "on the staggered grid with a viscosity ratio != 1 "
                      "(1e-6 takes 12 iterations at lambda = 5 and leaves "
                      "a velocity error far below the grid's) and always "
                      "on the adaptive mesh.",
                      Patterns::Double(1e-14, 1e-2));
    for (const Discretization *d : Discretization::all())
      d->add_parameters(prm, *this);
    prm.leave_subsection();
  }



  void
  FluidParameters::check() const
  {
    const auto positive = [](const char *entry, const double value) {
      if (!(value > 0))
        throw InputError(ParameterReader::entry_error("Fluid",
                                                      entry,
                                                      "must be positive, not " +
                                                        std::to_string(value) +
                                                        "."));
    };
    for (const double l : extent)
      positive("Box extent", l);
    if (!stokes() && !(reynolds_number > 0))
      throw InputError(ParameterReader::entry_error(
        "Fluid",
        "Reynolds number",
        "must be positive with 'Flow regime = Navier-Stokes', not " +
          std::to_string(reynolds_number) +
          "; for flow without inertia set 'Flow regime = Stokes'."));
    positive("Viscosity", viscosity);
    positive("Time step", time_step);
    positive("End time", end_time);
    positive("Shear rate", shear_rate);

    const std::array<bool, 3> p = periodic(); // throws on a bad list
    const auto wall_needed      = [&](const unsigned int d, const char *why) {
      if (p[d])
        throw InputError(
          ParameterReader::entry_error("Fluid",
                                       "Periodic directions",
                                       std::string("cannot make ") + "xyz"[d] +
                                         " periodic: " + why + "."));
    };
    if (imposed_flow == ImposedFlow::simple_shear ||
        imposed_flow == ImposedFlow::channel)
      wall_needed(1,
                  "the walls of the shear flow and the channel are at "
                  "y = +-L_y/2");
    if (imposed_flow == ImposedFlow::planar_extension)
      {
        wall_needed(0, "planar extension prescribes u on the x faces");
        wall_needed(1, "planar extension prescribes u on the y faces");
      }
    const Discretization &arrangement = Discretization::named(grid_arrangement);
    if (stokes())
      {
        if (!arrangement.solves_stokes())
          {
            std::string solving;
            for (const Discretization *d : Discretization::all())
              if (d->solves_stokes())
                solving += (solving.empty() ? "" : "' or '") + d->name();
            throw InputError(ParameterReader::entry_error(
              "Fluid",
              "Flow regime",
              "is 'Stokes', which is solved on 'Grid arrangement = " + solving +
                "', not '" + grid_arrangement + "'."));
          }
      }
    if (pressure_preconditioner == PressurePreconditioner::fft &&
        pressure_solver != PressureSolver::finite_element)
      throw InputError(ParameterReader::entry_error(
        "Fluid",
        "Pressure preconditioner",
        "FFT serves 'Pressure solver = finite element'; for the finite "
        "difference operator choose 'finite difference FFT', its direct "
        "solve."));
    if (pressure_preconditioner == PressurePreconditioner::fft && !p[2])
      throw InputError(ParameterReader::entry_error(
        "Fluid",
        "Pressure preconditioner",
        "FFT needs z periodic ('Periodic directions'); use AMG."));
    arrangement.check(*this);
  }



  std::array<bool, 3>
  FluidParameters::periodic() const
  {
    if (periodic_directions != "auto")
      {
        std::array<bool, 3> p = {{false, false, false}};
        if (periodic_directions == "none")
          return p;
        for (const std::string &entry :
             dealii::Utilities::split_string_list(periodic_directions))
          {
            if (entry.size() != 1 || entry.find_first_of("xyz") != 0)
              throw InputError(ParameterReader::entry_error(
                "Fluid",
                "Periodic directions",
                "has <" + entry +
                  ">; allowed: auto, none, or a list of x, y, z."));
            p[entry[0] - 'x'] = true;
          }
        return p;
      }
    switch (imposed_flow)
      {
        case ImposedFlow::planar_extension:
          return {{false, false, true}};
        case ImposedFlow::periodic_box:
          return {{true, true, true}};
        case ImposedFlow::simple_shear:
        case ImposedFlow::channel:
          break;
      }
    return {{true, false, true}};
  }



  double
  FluidParameters::density() const
  {
    return reynolds_number * viscosity / shear_rate;
  }



  std::array<double, 3>
  FluidParameters::imposed_velocity(const std::array<double, 3> &x) const
  {
    const double g = shear_rate;
    switch (imposed_flow)
      {
        case ImposedFlow::simple_shear:
          return {{g * x[1], 0., 0.}};
        case ImposedFlow::planar_extension:
          return {{g * x[0], -g * x[1], 0.}};
        case ImposedFlow::channel:
        case ImposedFlow::periodic_box:
          break;
      }
    return {{0., 0., 0.}};
  }



  double
  FluidParameters::viscous_number() const
  {
    const auto   h     = spacing();
    const double h_min = std::min({h[0], h[1], h[2]});
    return viscosity / density() * time_step / (h_min * h_min);
  }



  std::array<unsigned int, 3>
  FluidParameters::finest_cells() const
  {
    return Discretization::named(grid_arrangement).finest_cells(*this);
  }



  std::array<double, 3>
  FluidParameters::spacing() const
  {
    const auto n = finest_cells();
    return {{extent[0] / n[0], extent[1] / n[1], extent[2] / n[2]}};
  }



  double
  FluidParameters::imposed_speed_limit() const
  {
    const auto u = imposed_velocity({{0.5 * extent[0], 0.5 * extent[1], 0.}});
    return std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  }
} // namespace Capsule
