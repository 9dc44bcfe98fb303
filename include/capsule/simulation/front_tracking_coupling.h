#ifndef capsule_simulation_front_tracking_coupling_h
#define capsule_simulation_front_tracking_coupling_h

#include <capsule/base/checkpoint.h>
#include <capsule/base/resumable.h>
#include <capsule/coupling/capsule_indicator.h>
#include <capsule/coupling/kernel.h>
#include <capsule/coupling/node_coupling.h>
#include <capsule/fluid/fluid_output.h>
#include <capsule/fluid/fluid_solver.h>
#include <capsule/fluid/material_model.h>
#include <capsule/membrane/bending_force.h>
#include <capsule/membrane/constitutive_law.h>
#include <capsule/membrane/contact_force.h>
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/membrane_partition.h>
#include <capsule/membrane/node_advection.h>
#include <capsule/membrane/shell_mesh.h>
#include <capsule/simulation/run_parameters.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace Capsule
{
  /**
   * What couples the membrane to the fluid in one step (IBAMR's
   * IBStrategy): the elastic force, its spreading onto the fluid, the
   * material fields mu, rho from the indicator, the interpolation of the
   * fluid velocity and the advance of the nodes. FrontTrackingSimulation
   * calls these in the order of a step and times them; a new membrane
   * model or coupling (a different force, a divergence-free interpolation,
   * the cells an adaptive mesh refines) is a change here, not there.
   *
   * The kernel weights are computed once per step by spread_force() and
   * reused by update_material() and interpolate_velocity(): the nodes do
   * not move in between.
   */
  class FrontTrackingCoupling : public Resumable
  {
  public:
    /** Couples @p mesh to @p fluid with @p kernel; all three must outlive
     * this object. @p membranes holds the law of each component of @p mesh
     * (CapsuleLayout::membranes()). */
    FrontTrackingCoupling(const RunParameters                   &parameters,
                          const std::vector<MembraneParameters> &membranes,
                          const ShellMesh                       &mesh,
                          FluidSolver                           &fluid,
                          const Kernel                          &kernel);

    /** The elastic nodal forces of the current positions, with the bending
     * forces if the membrane bends and the contact forces; throws
     * std::runtime_error if they are not finite. */
    void
    compute_force();

    /** Kernel weights at the current positions (throws if a support
     * reaches a wall), then the forces spread onto the fluid's force.
     * @p for_material: update_material() follows in this step, so the
     * vertex weights are needed too (on the staggered grid they are not
     * otherwise). */
    void
    spread_force(bool for_material);

    /** Whether step @p step updates mu and rho: with a material contrast,
     * on the cadence of 'Indicator update interval'. */
    bool
    material_due(unsigned int step) const;

    /** The indicator of the current positions, then mu(I), rho(I) handed
     * to the fluid. */
    void
    update_material();

    /** The fluid velocity at the nodes, with the weights of this step;
     * false if it is not finite (the run has become unstable). */
    bool
    interpolate_velocity();

    /** Moves the nodes over @p time_step with the interpolated velocity. */
    void
    advance(Eigen::Matrix3Xd &positions, double time_step);

    /**
     * The membranes' contribution to the volume-integrated stress, from
     * the last step's forces and velocities at the positions they were
     * computed at (before advance()): sum over the capsules of -(x - x_c)
     * F^T over the nodes (F the force on the fluid, x_c the capsule's node
     * mean) plus 2 mu (lambda - 1) oint u n^T dA for the interior's extra
     * viscous stress. Its symmetric part over the box volume is the
     * particle stress Sigma^p, so that the wall shear stress of a shear
     * flow between walls is mu gamma_dot + Sigma^p_xy. Zero before the
     * first step.
     */
    Eigen::Matrix3d
    stress_moment() const;

    /** The fluid's output as @p folder/@p file_base.*, of the fluid's kind,
     * with the indicator function (there is one with fluid output): its
     * values are those of the last update_material() or
     * compute_indicator(). */
    std::unique_ptr<FluidOutput>
    make_output(const std::string &folder, const std::string &file_base) const;

    /** The indicator of the current positions, for output (collective:
     * its Poisson solve); there must be one (indicator()). */
    void
    compute_indicator();

    const ElasticForce &
    elastic_force() const;

    /** The bending scheme, or nullptr without bending. */
    const BendingForce *
    bending_force() const;

    /** The repulsion between the capsules and off the walls, or nullptr
     * with 'Contact strength = 0'. */
    const ContactForce *
    contact_force() const;

    /** The box the contact force and the capsule layout see: walls where
     * the fluid has them, each with the band the kernel support must keep
     * clear of it. */
    static ContactForce::Box
    contact_box(const RunParameters &parameters, const Kernel &kernel);

    /** The integrator's history as "advection.*" entries. */
    void
    save(Checkpoint &checkpoint) const override;

    void
    load(const Checkpoint &checkpoint) override;

  private:
    const RunParameters &parameters;
    const ShellMesh     &mesh;
    /** One per capsule. */
    const std::vector<std::unique_ptr<ConstitutiveLaw>> laws;
    ElasticForce                                        elastic;
    std::unique_ptr<BendingForce>                       bending;
    std::unique_ptr<ContactForce>                       contact;
    const MaterialModel                                 material;
    std::unique_ptr<NodeCoupling>                       coupling;
    NodeAdvection                                       advection;
    /** The capsules whose forces and nodes this rank computes. */
    const MembranePartition partition;
    /** With a material contrast or fluid output. */
    std::unique_ptr<CapsuleIndicator> indicator_function;
    Eigen::Matrix3Xd                  forces, node_velocity;
    /** The positions of the last forces and velocities. */
    Eigen::Matrix3Xd force_positions;
  };
} // namespace Capsule

#endif
