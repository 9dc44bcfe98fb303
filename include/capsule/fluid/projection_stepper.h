#ifndef capsule_fluid_projection_stepper_h
#define capsule_fluid_projection_stepper_h

#include <deal.II/base/timer.h>

#include <capsule/fluid/adi_viscous_step.h>
#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/finite_difference_pressure.h>
#include <capsule/fluid/fluid_parameters.h>
#include <capsule/fluid/lattice_layout.h>

#include <array>
#include <vector>

namespace Capsule
{
  /**
   * The fluid time step of the paper (eqs. 15-20) on the vertex lattice of
   * a uniform CartesianGrid, finite-difference form:
   * 1. predictor: rho u**** = rho u^n + dt [-div(rho u u) + f + D_mixed(u^n)]
   *    with conservative central convection and the mixed viscous
   *    derivatives, explicit;
   * 2. ADI sweeps z, y, x (AdiViscousStep) for the double derivatives;
   * 3. pressure Poisson -Lap phi = -(rho_c/dt) div u* (FiniteDifferencePressure,
   *    dual-cell divergence, walls Neumann);
   * 4. correction u = u* - (dt/rho_c) grad phi, central differences, at the
   *    points off the walls. phi is the full pressure (non-incremental).
   * Collocated velocity and pressure make this an approximate projection:
   * max_divergence() measures what is left.
   *
   * The fields are lattice arrays of the whole grid on every rank; only the
   * pressure solve is distributed (Trilinos on the p4est partition). The
   * viscosity and density arrays may vary in space; the pressure operator
   * uses the constant density rho_c (neutrally buoyant capsules, as in the
   * paper: a density ratio would need the operator re-assembled each step).
   */
  class ProjectionStepper
  {
  public:
    struct StepReport
    {
      unsigned int pressure_iterations;
      /** Max over the points off the walls of |div u^{n+1}|. */
      double divergence;
    };

    /** Builds grid and operators and sets the imposed flow as initial
     * state. Throws InputError, before building anything, if the time step
     * exceeds the explicit convective limits of the imposed flow. */
    ProjectionStepper(MPI_Comm communicator, const FluidParameters &parameters);

    /** Advances by the parameters' time step. */
    StepReport
    step();

    double
    time() const;

    const LatticeLayout &
    layout() const;

    const CartesianGrid &
    grid() const;

    /** Coordinates of lattice point (i, j, k). */
    std::array<double, 3>
    position(unsigned int i, unsigned int j, unsigned int k) const;

    /** The imposed flow at @p x (also the wall and initial values). */
    std::array<double, 3>
    imposed_velocity(const std::array<double, 3> &x) const;

    /** Max |div u| over the points off the walls, dual-cell divergence. */
    double
    max_divergence() const;

    /** The largest stable time step of the explicit convection for the
     * current velocity: min(h / |u|_max, 2 mu / (rho |u|_max^2)). */
    double
    convective_time_step_limit() const;

    /** Wall-time breakdown of the steps so far. */
    dealii::TimerOutput &
    timer();

    /** Velocity components, pressure, material fields and the body force
     * per volume, as lattice arrays. */
    std::array<std::vector<double>, 3> velocity;
    std::vector<double>                pressure;
    std::vector<double>                density;
    std::vector<double>                viscosity;
    std::array<std::vector<double>, 3> force;

  private:
    void
    predictor(double dt);

    void
    divergence(const std::array<std::vector<double>, 3> &u,
               std::vector<double>                      &div) const;

    /** Neighbour of point @p p (layout index, coordinates @p ijk) in
     * direction @p d by @p step, wrapping periodic directions. */
    std::size_t
    neighbour(const std::array<unsigned int, 3> &ijk,
              unsigned int                       d,
              int                                step) const;

    const FluidParameters parameters;
    const double          reference_density;
    CartesianGrid         cartesian_grid;
    LatticeLayout         lattice;
    AdiViscousStep        adi;
    FiniteDifferencePressure fd_pressure;
    dealii::TimerOutput   timer_output;
    double                current_time = 0;

    /** 1 on the wall (Dirichlet) points. */
    std::vector<unsigned char> on_wall;
    std::array<std::vector<double>, 3> u_star;
    std::vector<double>                point_values;

    /** Layout index of every owned DoF, and of every rank's owned
     * unconstrained DoFs in the order they are gathered. */
    std::vector<std::size_t>            owned_point;
    std::vector<dealii::types::global_dof_index> owned_unconstrained;
    std::vector<std::size_t>            gathered_point;
    std::vector<int>                    gather_counts, gather_offsets;
    std::vector<double>                 send_buffer, receive_buffer;
    dealii::TrilinosWrappers::MPI::Vector rhs, phi;
  };
} // namespace Capsule

#endif
