#ifndef capsule_fluid_fluid_solver_h
#define capsule_fluid_fluid_solver_h

#include <capsule/base/checkpoint.h>
#include <capsule/base/resumable.h>
#include <capsule/fluid/fluid_parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace Capsule
{
  class Kernel;
  class NodeCoupling;

  /**
   * The fluid as the front-tracking simulation sees it: a discretization
   * of the incompressible Navier-Stokes equations in the box of
   * FluidParameters that advances by one time step under the Eulerian
   * force the coupling spread onto it. The registered Discretization that
   * 'Grid arrangement' names builds it; the simulation does not change.
   * Where the force and velocity live is the implementation's:
   * LatticeFluidSolver (the collocated and staggered grids) or
   * AdaptiveFluidSolver (a p4est mesh around the membrane), and so is the
   * NodeCoupling that spreads and interpolates there (make_coupling()).
   * What the imposed flow means (walls, periodicity, boundary and initial
   * values, body force) is the implementation's business too.
   */
  class FluidSolver : public Resumable
  {
  public:
    /** What one step's pressure solve did. */
    struct StepReport
    {
      unsigned int pressure_iterations;
      /** Final residual norm of the pressure CG (0 for a direct solve). */
      double pressure_residual;
    };

    /** A failure after which the state no longer is that of a whole step
     * (a step that cannot restore the previous one, a membrane that left
     * the mesh): no checkpoint may be written of it. */
    struct StateLost : std::runtime_error
    {
      using std::runtime_error::runtime_error;
    };

    /** Kinetic energy and largest speed of the velocity. */
    struct FlowStatistics
    {
      double kinetic_energy;
      double max_speed;
    };

    virtual ~FluidSolver() = default;

    /** The coupling of this discretization's kind with @p kernel: the
     * only way to one, so that fluid and coupling always match. This
     * solver and @p kernel must outlive it. */
    virtual std::unique_ptr<NodeCoupling>
    make_coupling(const Kernel &kernel) = 0;

    /** The explicit-convection limit min(h / |u|, 2 mu / (rho |u|^2)) for
     * a speed @p u_max; unlimited for fluid at rest. */
    static double
    convective_limit(double h_min, double u_max, double mu, double rho);

    /** @p parameters, after checking the time step against the convective
     * limit of the imposed flow (throws InputError naming 'Time step'):
     * every implementation checks before it builds anything. */
    static const FluidParameters &
    checked_time_step(const FluidParameters &parameters);

    /** Advances by the parameters' time step under the force the coupling
     * spread. Throws std::runtime_error, with the state of the
     * previous step unchanged, if a solve fails or the state is not
     * finite (StateLost where the implementation cannot keep it). */
    virtual StepReport
    step() = 0;

    /** Adapts the mesh to the membrane nodes @p positions (the force must
     * be spread again after it); fixed grids do nothing. */
    virtual void
    refine(const Eigen::Matrix3Xd &positions);

    /** The mesh for the log: cells (and cells per rank where it changes). */
    virtual std::string
    mesh_summary() const = 0;

    /** With 'Flow regime = Stokes': the iterative solve whose iterations
     * StepReport counts ("GMRES"), or empty where a step's Stokes problem
     * is solved directly; @p viscosity_contrast: a viscosity ratio != 1.
     * For the log. */
    virtual std::string
    stokes_iterations(bool viscosity_contrast) const;

    virtual MPI_Comm
    get_communicator() const = 0;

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

    /** For a run of @p parameters without a capsule (uniform density): the
     * kinetic energy and largest speed of the velocity. Offered by the
     * fixed lattices; a Discretization that follows_membrane() never runs
     * without one (RunParameters::check()), and this throws there. */
    virtual FlowStatistics
    flow_statistics(const FluidParameters &parameters) const;

    /** For a run without a capsule: y, u_x, u_y, u_z along the grid line
     * nearest x = z = 0 (as flow_statistics()). */
    virtual std::vector<std::array<double, 4>>
    centre_line_profile() const;

    /** The mean of du_x/dy over the two walls normal to y, in the
     * discretization's own wall flux; NaN where it does not offer one
     * (no walls in y). */
    virtual double
    wall_shear_rate() const;

    /** The fluid state as "fluid.*" entries of @p checkpoint. */
    void
    save(Checkpoint &checkpoint) const override = 0;

    /** Restores what save() stored; throws if the discretization differs.
     * Collective. */
    void
    load(const Checkpoint &checkpoint) override = 0;

    /** The state spread over the ranks, which the root's save() cannot
     * hold: written collectively to files in @p folder for the checkpoint
     * of step @p step, before save(), which names them. Returns the files
     * of the previous checkpoint that these supersede, for the root to
     * remove once the new checkpoint is complete (so that a killed write
     * leaves the previous one whole). A lattice keeps its whole state in
     * save() and writes nothing. */
    virtual std::vector<std::string>
    write_distributed_state(const std::string &folder, unsigned int step);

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
