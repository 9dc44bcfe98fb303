#ifndef capsule_fluid_fluid_parameters_h
#define capsule_fluid_fluid_parameters_h

#include <capsule/base/option.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace Capsule
{
  /** 'Imposed flow' (the entry's documentation says what each means). */
  enum class ImposedFlow
  {
    simple_shear,
    planar_extension,
    channel,
    periodic_box
  };

  inline const OptionNames<ImposedFlow> &
  option_names(ImposedFlow)
  {
    static const OptionNames<ImposedFlow> names = {
      {ImposedFlow::simple_shear, "simple shear"},
      {ImposedFlow::planar_extension, "planar extension"},
      {ImposedFlow::channel, "channel"},
      {ImposedFlow::periodic_box, "periodic box"}};
    return names;
  }

  /** 'Flow regime': the equations the fluid solves. */
  enum class FlowRegime
  {
    navier_stokes,
    stokes
  };

  inline const OptionNames<FlowRegime> &
  option_names(FlowRegime)
  {
    static const OptionNames<FlowRegime> names = {
      {FlowRegime::navier_stokes, "Navier-Stokes"},
      {FlowRegime::stokes, "Stokes"}};
    return names;
  }

  /** 'Viscous solver': the implicit part of the viscous term. */
  enum class ViscousSolver
  {
    adi,
    implicit,
    implicit_finite_element
  };

  inline const OptionNames<ViscousSolver> &
  option_names(ViscousSolver)
  {
    static const OptionNames<ViscousSolver> names = {
      {ViscousSolver::adi, "ADI"},
      {ViscousSolver::implicit, "implicit"},
      {ViscousSolver::implicit_finite_element, "implicit finite element"}};
    return names;
  }

  /** 'ADI form': what the sweeps solve for. */
  enum class AdiForm
  {
    increment,
    velocity
  };

  inline const OptionNames<AdiForm> &
  option_names(AdiForm)
  {
    static const OptionNames<AdiForm> names = {{AdiForm::increment,
                                                "increment"},
                                               {AdiForm::velocity, "velocity"}};
    return names;
  }

  /** 'Pressure solver': the projection's discretization and solve. */
  enum class PressureSolver
  {
    finite_difference,
    finite_difference_fft,
    finite_element
  };

  inline const OptionNames<PressureSolver> &
  option_names(PressureSolver)
  {
    static const OptionNames<PressureSolver> names = {
      {PressureSolver::finite_difference, "finite difference"},
      {PressureSolver::finite_difference_fft, "finite difference FFT"},
      {PressureSolver::finite_element, "finite element"}};
    return names;
  }

  /** 'Pressure preconditioner' of the finite element pressure CG. */
  enum class PressurePreconditioner
  {
    amg,
    fft
  };

  inline const OptionNames<PressurePreconditioner> &
  option_names(PressurePreconditioner)
  {
    static const OptionNames<PressurePreconditioner> names = {
      {PressurePreconditioner::amg, "AMG"},
      {PressurePreconditioner::fft, "FFT"}};
    return names;
  }

  /** 'Pressure form': whole pressure or its increment per step. */
  enum class PressureForm
  {
    non_incremental,
    incremental
  };

  inline const OptionNames<PressureForm> &
  option_names(PressureForm)
  {
    static const OptionNames<PressureForm> names = {
      {PressureForm::non_incremental, "non-incremental"},
      {PressureForm::incremental, "incremental"}};
    return names;
  }

  /**
   * Parameters of subsection "Fluid": the box, the imposed flow, the
   * material constants of the outer fluid and the time step. Units as in
   * the paper: lengths in R, times in 1/gamma_dot, viscosity in mu_c, so the
   * density follows from the Reynolds number, rho = Re mu_c / (R^2
   * gamma_dot).
   */
  struct FluidParameters
  {
    /** Declares the entries of the subsection, each bound to its member
     * (ParameterHandler::add_parameter): reading a file sets the members, so
     * no entry can be declared and then forgotten. The members' initial
     * values are the defaults. */
    void
    add_parameters(dealii::ParameterHandler &prm);

    /** Checks the conditions between entries after reading (throws
     * InputError naming the entry). */
    void
    check() const;

    /** Extent of the box [-L/2, L/2] per direction. */
    std::array<double, 3> extent = {{10., 10., 5.}};
    /** Cells per direction (at least 8). */
    std::array<unsigned int, 3> n_cells      = {{32, 32, 16}};
    Option<ImposedFlow>         imposed_flow = ImposedFlow::simple_shear;
    double                      shear_rate   = 1.;
    /** Body force per volume (the "channel" drive). */
    std::array<double, 3> body_force      = {{0., 0., 0.}};
    Option<FlowRegime>    flow_regime     = FlowRegime::navier_stokes;
    double                reynolds_number = 0.1;
    double                viscosity       = 1.;
    double                time_step       = 5e-4;
    double                end_time        = 1.;
    /** 'Grid arrangement': the name of a registered Discretization. */
    std::string            grid_arrangement = "collocated";
    Option<ViscousSolver>  viscous_solver   = ViscousSolver::adi;
    Option<AdiForm>        adi_form         = AdiForm::increment;
    Option<PressureSolver> pressure_solver  = PressureSolver::finite_difference;
    Option<PressurePreconditioner> pressure_preconditioner =
      PressurePreconditioner::amg;
    Option<PressureForm> pressure_form = PressureForm::incremental;
    /** Relative tolerance of the pressure CG solve. */
    double pressure_tolerance = 1e-8;
    /** 'Flow regime = Stokes': the GMRES residual against the force's
     * norm (staggered with a viscosity contrast; adaptive always). */
    double stokes_tolerance = 1e-6;

    /** 'Grid arrangement = adaptive' (its subsection 'Adaptive mesh'):
     * refinement levels above 'Cells' in the band around the membrane, and
     * the band's margin in finest cells beyond the kernel support (the
     * motion allowed before a re-mesh). */
    unsigned int finest_level = 2;
    unsigned int band_margin  = 2;

    /** A note per entry read from the place it had before it moved
     * (Discretization::add_parameters()), for the log. */
    std::vector<std::string> moved_entries;
    /** Old key -> new key ("Subsection/Entry", as
     * ParameterReader::entries()) of every entry that moved and is still
     * declared at its old place: a checkpoint of the earlier version names
     * it the old way. */
    std::map<std::string, std::string> moved_keys;

    /** "auto" (from the imposed flow) or a list of x, y, z. */
    std::string periodic_directions = "auto";

    /** Periodic directions: from 'Periodic directions', or by default
     * those of the imposed flow. */
    std::array<bool, 3>
    periodic() const;

    /** 'Flow regime = Stokes': no inertia, no time-step limit of the
     * fluid. */
    bool
    stokes() const
    {
      return flow_regime == FlowRegime::stokes;
    }

    /** rho = Re mu_c / (R^2 gamma_dot) with R = 1. */
    double
    density() const;

    /** The imposed flow at @p x: the wall and initial values of every
     * discretization. */
    std::array<double, 3>
    imposed_velocity(const std::array<double, 3> &x) const;

    /** nu dt / h_min^2 of the outer fluid: the ADI's time-step error grows
     * with it (doc/fluid.md). */
    double
    viscous_number() const;

    /** Cells per direction at the finest spacing, the lattice the kernel
     * sees (Discretization::finest_cells()). */
    std::array<unsigned int, 3>
    finest_cells() const;

    /** Cell size per direction (the finest one on the adaptive mesh). */
    std::array<double, 3>
    spacing() const;

    /** The largest speed of the imposed flow in the box (at its corner). */
    double
    imposed_speed_limit() const;
  };
} // namespace Capsule

#endif
