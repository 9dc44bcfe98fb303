#ifndef capsule_fluid_fluid_solver_h
#define capsule_fluid_fluid_solver_h

#include <capsule/base/checkpoint.h>
#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/fluid_parameters.h>
#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/material_model.h>

#include <deal.II/base/timer.h>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace Capsule
{
  /**
   * The fluid as the front-tracking simulation sees it: a discretization
   * of the incompressible Navier-Stokes equations in the box of
   * FluidParameters that advances by one time step under the Eulerian
   * force the coupling spread onto it. A new discretization (the staggered
   * grid, an adaptive mesh) is a new implementation of this class and one
   * line in create(); the simulation does not change.
   *
   * The coupling spreads into the arrays of reset_force() and interpolates
   * velocity_field() on the points of velocity_layout(c) from
   * velocity_origin(c), one lattice per component (the vertex lattice for
   * all three on the collocated grid, the faces on the staggered one). What the
   * imposed flow means (walls, periodicity, boundary and initial values, body
   * force) is the implementation's business.
   */
  class FluidSolver
  {
  public:
    /** What one step's pressure solve did. */
    struct StepReport
    {
      unsigned int pressure_iterations;
      /** Final residual norm of the pressure CG (0 for a direct solve). */
      double pressure_residual;
    };

    /** Output fields on the points of layout(). */
    struct OutputFields
    {
      const std::array<std::vector<double>, 3> &velocity;
      const std::vector<double>                &pressure;
      const std::vector<double>                &viscosity;
      /** On the points of cell_layout() when it exists: the pressure where
       * it is computed and the discrete divergence (net face flux per
       * volume), so that the output shows the unknowns, not averages. */
      const std::vector<double> *cell_pressure   = nullptr;
      const std::vector<double> *cell_divergence = nullptr;
    };

    virtual ~FluidSolver() = default;

    /** The discretization the parameters name ('Grid arrangement':
     * collocated ProjectionStepper or StaggeredStepper), timing its
     * sections into @p timer (see the constructor); throws InputError for
     * a time step above the imposed flow's convective limit. */
    static std::unique_ptr<FluidSolver>
    create(MPI_Comm               communicator,
           const FluidParameters &parameters,
           dealii::TimerOutput   *timer = nullptr);

    /** The explicit-convection limit min(h / |u|, 2 mu / (rho |u|^2)) for
     * a speed @p u_max; unlimited for fluid at rest. */
    static double
    convective_limit(double h_min, double u_max, double mu, double rho);

    /** @p parameters, after checking the time step against the convective
     * limit of the imposed flow (throws InputError naming 'Time step'):
     * every implementation checks before it builds anything. */
    static const FluidParameters &
    checked_time_step(const FluidParameters &parameters);

    /** The box and its deal.II mesh (the indicator's Poisson solve). */
    virtual const CartesianGrid &
    grid() const = 0;

    /** The grid vertices: the indicator, the material and the output live
     * there. */
    virtual const LatticeLayout &
    layout() const = 0;

    /** The cell centres where the pressure lives, or null if it lives on
     * layout() (the collocated grid). */
    virtual const LatticeLayout *
    cell_layout() const;

    /** The points of velocity (and force) component @p c: layout() on a
     * collocated grid, the faces normal to e_c on the staggered one. */
    virtual const LatticeLayout &
    velocity_layout(unsigned int c) const;

    /** Position of point (0, 0, 0) of velocity_layout(@p c). */
    virtual std::array<double, 3>
    velocity_origin(unsigned int c) const;

    /** The Eulerian force per volume of the next step, component c on the
     * points of velocity_layout(c), reset to the imposed body force: the
     * coupling adds the membrane's force to it. */
    virtual std::array<std::vector<double>, 3> &
    reset_force() = 0;

    /** Sets mu and rho from @p indicator on the points of layout(); the
     * operators that depend on them are rebuilt here, not in step(). */
    virtual void
    set_material(const MaterialModel       &material,
                 const std::vector<double> &indicator) = 0;

    /** Advances by the parameters' time step under the force of
     * reset_force(). Throws std::runtime_error, with the state of the
     * previous step unchanged, if a solve fails or the state is not
     * finite. */
    virtual StepReport
    step() = 0;

    /** The velocity, component c on the points of velocity_layout(c). */
    virtual const std::array<std::vector<double>, 3> &
    velocity_field() const = 0;

    virtual OutputFields
    output_fields() const = 0;

    /** Adapts the mesh to the membrane nodes @p positions; fixed grids do
     * nothing. */
    virtual void
    refine(const Eigen::Matrix3Xd &positions);

    virtual double
    time() const = 0;

    /** The largest stable time step of the explicit convection for the
     * current velocity. */
    virtual double
    convective_time_step_limit() const = 0;

    /** Max |div u| after the last projection, in the discretization's own
     * divergence (a pass over the mesh: call it when it is logged). */
    virtual double
    max_divergence() = 0;

    /** The fluid state as "fluid.*" entries of @p checkpoint. */
    virtual void
    save(Checkpoint &checkpoint) const = 0;

    /** Restores what save() stored; throws if the discretization differs. */
    virtual void
    load(const Checkpoint &checkpoint) = 0;

    /** Where the sections of a step are timed. */
    dealii::TimerOutput &
    timer();

  protected:
    /** Sections of a step are timed into @p timer, the caller's (the
     * simulation's, so that one breakdown covers the whole step), or into
     * a TimerOutput of its own that never prints when it is null. */
    FluidSolver(MPI_Comm communicator, dealii::TimerOutput *timer);

  private:
    std::unique_ptr<dealii::TimerOutput> own_timer;

  protected:
    dealii::TimerOutput &timer_output;
  };
} // namespace Capsule

#endif
