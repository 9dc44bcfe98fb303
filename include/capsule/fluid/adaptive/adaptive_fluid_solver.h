#ifndef capsule_fluid_adaptive_adaptive_fluid_solver_h
#define capsule_fluid_adaptive_adaptive_fluid_solver_h

#include <capsule/fluid/adaptive/adaptive_grid.h>
#include <capsule/fluid/adaptive/adaptive_stepper.h>
#include <capsule/fluid/fluid_solver.h>
#include <capsule/fluid/material_model.h>

#include <array>

namespace Capsule
{
  /**
   * 'Grid arrangement = adaptive': the FluidSolver of an AdaptiveStepper on
   * an AdaptiveGrid whose coarse cells are 'Cells', refined 'Finest level'
   * times in a band around the membrane ('Band margin' finest cells beyond
   * the largest kernel support, 2). The first refine() builds the band; later
   * ones re-mesh when a node has moved farther than the margin, carrying
   * u and p. AdaptiveNodeCoupling spreads into reset_force() and
   * interpolates the stepper's velocity on the finest vertices.
   *
   * A viscosity contrast comes through set_material() with the indicator
   * of AdaptiveIndicator. Not yet: a density contrast (RunParameters
   * refuses it).
   *
   * A checkpoint keeps the mesh and the fields in p4est's files
   * (write_distributed_state(): checkpoint_mesh_STEP and its companions,
   * each rank writing its own cells) and their name, sizes and the
   * positions of the last re-mesh in the root's Checkpoint; load() reads
   * them back on any number of ranks.
   */
  class AdaptiveFluidSolver : public FluidSolver
  {
  public:
    using Vector = AdaptiveStepper::Vector;

    /** The band resolves @p kernel_support finest cells (the coupling
     * kernel's half width) plus 'Band margin' around each node. @p timer:
     * see FluidSolver's constructor. Throws InputError for a time step
     * above the imposed flow's convective limit at the finest spacing. */
    AdaptiveFluidSolver(MPI_Comm               communicator,
                        const FluidParameters &parameters,
                        unsigned int           kernel_support,
                        dealii::TimerOutput   *timer = nullptr);

    /** An AdaptiveNodeCoupling; @p kernel must not be wider than the
     * kernel support this mesh was built for (throws std::logic_error). */
    std::unique_ptr<NodeCoupling>
    make_coupling(const Kernel &kernel) override;

    StepReport
    step() override;

    void
    refine(const Eigen::Matrix3Xd &positions) override;

    /** Cells, DoFs, re-meshes so far and the cells per rank. */
    std::string
    mesh_summary() const override;

    /** "GMRES": AdaptiveStokesSolver iterates with any viscosity. */
    std::string
    stokes_iterations(bool viscosity_contrast) const override;

    MPI_Comm
    get_communicator() const override;

    double
    time() const override;

    double
    convective_time_step_limit() const override;

    double
    max_divergence() override;

    /** The walls' consistent reaction (AdaptiveStepper::wall_shear_rate()). */
    double
    wall_shear_rate() const override;

    /** The time, the re-mesh count and the mesh files of the last
     * write_distributed_state() (throws std::logic_error without one). */
    void
    save(Checkpoint &checkpoint) const override;

    /** Reads the mesh and fields that @p checkpoint names; throws
     * std::runtime_error naming a file that is missing or has another
     * size than when it was written. */
    void
    load(const Checkpoint &checkpoint) override;

    std::vector<std::string>
    write_distributed_state(const std::string &folder,
                            unsigned int       step) override;

    /** The force density per volume on the DoFs, reset to the body force. */
    std::array<Vector, 3> &
    reset_force();

    /** The step and its fields (velocity, pressure) on the owned DoFs. */
    const AdaptiveStepper &
    stepper() const;

    /** The projection's operators, for the indicator's Poisson solve. */
    FiniteElementPressure &
    pressure_operators();

    /** mu(I) at the DoFs from the indicator @p indicator (owned entries);
     * the density must be uniform (RunParameters checks). */
    void
    set_material(const MaterialModel &material, const Vector &indicator);

    const AdaptiveGrid &
    grid() const;

    /** Re-meshes after the first refinement (for the log). */
    unsigned int
    n_remeshes() const;

    /** Changes whenever the mesh and its DoF numbering do (a re-mesh, a
     * load()): the coupling's weights and the indicator's vectors must be
     * rebuilt then. */
    unsigned int
    mesh_changes() const;

  private:
    const FluidParameters parameters;
    AdaptiveGrid          mesh;
    AdaptiveStepper       adaptive_stepper;
    /** The kernel half width the band resolves. */
    const unsigned int kernel_support;
    /** set_material()'s mu(I), kept for the time loop. */
    Vector       viscosity;
    bool         refined  = false;
    unsigned int remeshes = 0, changes = 0;
    /** The mesh files of the last write_distributed_state() or load(), and
     * their sizes (-1: not written). */
    std::string         saved_mesh;
    std::vector<double> saved_bytes;
  };
} // namespace Capsule

#endif
