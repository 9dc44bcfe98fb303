#ifndef capsule_simulation_front_tracking_simulation_h
#define capsule_simulation_front_tracking_simulation_h

#include <capsule/base/checkpoint.h>
#include <capsule/coupling/kernel.h>
#include <capsule/fluid/fluid_output.h>
#include <capsule/fluid/fluid_solver.h>
#include <capsule/membrane/capsule_placement.h>
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/membrane_parameters.h>
#include <capsule/membrane/shell_mesh.h>
#include <capsule/simulation/capsule_series.h>
#include <capsule/simulation/front_tracking_coupling.h>
#include <capsule/simulation/membrane_writer.h>
#include <capsule/simulation/rheology_series.h>
#include <capsule/simulation/run_outcome.h>
#include <capsule/simulation/run_parameters.h>
#include <capsule/simulation/tank_treading_tracker.h>

#include <deal.II/base/timer.h>

#include <memory>
#include <ostream>
#include <vector>

namespace Capsule
{
  /**
   * The front-tracking simulation (paper §3–4): a capsule in the imposed
   * flow. One step, in the order of doc/architecture.md, each part timed
   * in the simulation's TimerOutput (the fluid times its own sections
   * into the same one):
   * 1. membrane: elastic nodal forces from the current positions;
   * 2. coupling: kernel weights once, spread the forces onto the grid;
   *    material: with a viscosity or density ratio, the indicator
   *    function I and mu = mu_c (1 + (lambda - 1) I), rho = rho_c (1 +
   *    (rho_d / rho_c - 1) I) on its cadence;
   * 3. fluid: one step of the FluidSolver with that body force;
   * 4. coupling: interpolate the new velocity with the same weights;
   * 5. membrane: advance the nodes (forward Euler, as the paper, or
   *    Adams-Bashforth 2) and record the tracked node's turn;
   * 6. diagnostics and output on their own cadence.
   * Steps 1, 2, 4 and 5 are FrontTrackingCoupling's; the time series is
   * a CapsuleSeries; this class orders them, samples, writes and
   * checkpoints.
   */
  class FrontTrackingSimulation
  {
  public:
    using Sample = CapsuleSeries::Sample;

    /** The fluid is distributed over @p communicator; every rank holds the
     * whole membrane and computes the forces and moves the nodes of its
     * own capsules (MembranePartition). */
    FrontTrackingSimulation(const RunParameters &parameters,
                            MPI_Comm             communicator = MPI_COMM_WORLD);

    /** How run() ended. */
    using Outcome = RunOutcome;

    /**
     * Runs from the current state to the end time with progress lines on
     * @p log; writes capsule.csv, summary.txt, the membrane and fluid
     * series, and checkpoints on the cadence of the parameters, at a
     * SIGINT/SIGTERM (after the step in progress) and at the end. A failed
     * solve or a NaN stops the run with a message naming the step and the
     * quantity and checkpoints the last good state; the output so far is
     * kept.
     */
    Outcome
    run(std::ostream &log);

    /**
     * Continues the run saved in @p checkpoint: restores the fluid, the
     * membrane, the integrator's history, the tank-treading record, the
     * time series and the output series. Throws InputError naming the
     * entries if the checkpoint was written with other settings (grid,
     * membrane, law, discretization, ...; the end time, output cadences
     * and checkpoint cadences may change).
     */
    void
    resume(const Checkpoint &checkpoint);

    /** The whole state, as resume() needs it. */
    void
    save(Checkpoint &checkpoint) const;

    /** Writes the checkpoint of the output folder: collectively the fluid's
     * distributed state, then checkpoint.h5 on the root, which removes the
     * files of the previous one afterwards. */
    void
    write_checkpoint();

    /** Advances one step and returns the fluid's report; throws
     * std::runtime_error if the membrane reaches a wall, a solve fails or
     * the velocity is not finite, with the state of the previous step
     * unchanged (so it can be checkpointed). */
    FluidSolver::StepReport
    step();

    /** Diagnostics of the current state of capsule @p capsule (from 0). */
    Sample
    sample(unsigned int capsule = 0) const;

    /** The fluid, e.g. to set an initial velocity field. */
    FluidSolver &
    fluid();

    const ShellMesh &
    membrane() const;

    /** The tank-treading period from the tracked node so far. */
    TankTreadingTracker::Period
    tank_treading_period() const;

    /** Time steps taken since the start (including before a resume). */
    unsigned int
    n_steps() const;

  private:
    /** The sample of capsule @p capsule with the triangles' states
     * @p element of the current positions. */
    Sample
    sample(unsigned int                                   capsule,
           const std::vector<ElasticForce::ElementState> &element) const;

    /** The steps' wall time by section (TimerOutput), per step. */
    void
    write_breakdown(std::ostream &out);

    /** The capsules' reference volume over the box's. */
    double
    volume_fraction() const;

    /** Feeds the tank-treading tracker with the current state. */
    void
    record_tracked_node();

    /** Adds the current state to the time series: capsule 1's, and with
     * several capsules every capsule's. */
    void
    add_samples();

    /** The rheology of the last step (RheologySeries): in simple shear,
     * after the first step. */
    RheologySeries::Sample
    rheology_sample() const;

    /** Whether the run samples its rheology: simple shear. */
    bool
    measures_rheology() const;

    /** capsule.csv from the time series, capsules.csv with several
     * capsules and rheology.csv in simple shear (root rank). */
    void
    write_csv() const;

    /** The membrane VTU of the current state (root rank). */
    void
    write_membrane();

    /** The fluid output of the current state (collective). */
    void
    write_fluid();

    /** summary.txt and its copy on @p log. */
    void
    write_summary(std::ostream &log);

    const RunParameters &parameters;
    const bool           root;
    /** The coupling's kernel: the fit check's and the coupling's. */
    const std::unique_ptr<Kernel> kernel;
    /** Where each capsule starts, with its own law where the list gives
     * one. */
    const std::vector<CapsulePlacement> placements;
    /** Subsection Membrane's parameters with each capsule's own law and
     * capillary number. */
    const std::vector<MembraneParameters> membranes;
    /** Built and checked before the timer exists, so that a refused case
     * stops without the timer's note on an exception. */
    ShellMesh mesh;
    /** The whole step's breakdown: the coupling's sections and the
     * fluid's. */
    dealii::TimerOutput          timer;
    std::unique_ptr<FluidSolver> fluid_solver;
    FrontTrackingCoupling        coupling;
    TankTreadingTracker          tank_treading;
    MembraneWriter               membrane_writer;
    /** XDMF on a lattice, PVTU on an adaptive mesh. */
    std::unique_ptr<FluidOutput> fluid_output;
    unsigned int                 n_steps_done = 0;
    /** Per capsule. */
    std::vector<double> reference_volume, reference_area;
    /** Per capsule: the node initially at its top (largest y). */
    std::vector<unsigned int>               tracked_node;
    std::vector<ElasticForce::ElementState> states;
    /** Capsule 1's series (capsule.csv). */
    CapsuleSeries series;
    /** With several capsules, every capsule's (capsules.csv). */
    std::vector<CapsuleSeries> capsule_series;
    /** In simple shear: the relative viscosity and normal stress
     * differences (rheology.csv). */
    RheologySeries rheology;
    /** Every part whose state a checkpoint holds besides the membrane and
     * the run's counters, in the order they are saved and loaded. */
    std::vector<Resumable *> stateful_parts;
    /** Wall time and steps of the run's segments before a resume. */
    double       earlier_wall_time = 0;
    unsigned int earlier_steps     = 0;
    /** Wall time of this segment of the run. */
    dealii::Timer clock;
  };
} // namespace Capsule

#endif
