#ifndef capsule_fluid_fluid_parameters_h
#define capsule_fluid_fluid_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>

namespace Capsule
{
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
    std::array<unsigned int, 3> n_cells = {{32, 32, 16}};
    /** "simple shear", "planar extension", "channel" or "periodic box". */
    std::string imposed_flow = "simple shear";
    double      shear_rate   = 1.;
    /** Body force per volume (the "channel" drive). */
    std::array<double, 3> body_force      = {{0., 0., 0.}};
    double                reynolds_number = 0.1;
    double                viscosity       = 1.;
    double                time_step       = 5e-4;
    double                end_time        = 1.;
    /** "collocated" (every unknown on the vertices) or "staggered" (the
     * paper's MAC grid). */
    std::string grid_arrangement = "collocated";
    /** "ADI", "implicit" or "implicit finite element". */
    std::string viscous_solver = "ADI";
    /** "increment" (delta form, exact steady state) or "velocity" (the
     * paper's eq. 19). */
    std::string adi_form = "increment";
    /** "finite difference", "finite difference FFT" or "finite element". */
    std::string pressure_solver = "finite difference";
    /** "AMG" or "FFT" (finite element only). */
    std::string pressure_preconditioner = "AMG";
    /** "non-incremental" or "incremental" (doc/fluid.md). */
    std::string pressure_form = "incremental";
    /** Relative tolerance of the pressure CG solve. */
    double pressure_tolerance = 1e-8;

    /** "auto" (from the imposed flow) or a list of x, y, z. */
    std::string periodic_directions = "auto";

    /** Periodic directions: from 'Periodic directions', or by default
     * those of the imposed flow. */
    std::array<bool, 3>
    periodic() const;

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

    /** Cell size per direction. */
    std::array<double, 3>
    spacing() const;

    /** The largest speed of the imposed flow in the box (at its corner). */
    double
    imposed_speed_limit() const;
  };
} // namespace Capsule

#endif
