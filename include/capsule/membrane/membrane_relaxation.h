#ifndef capsule_membrane_membrane_relaxation_h
#define capsule_membrane_membrane_relaxation_h

#include <capsule/membrane/bending_force.h>
#include <capsule/membrane/contact_force.h>
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/shell_mesh.h>

#include <Eigen/Core>

#include <vector>

namespace Capsule
{
  /**
   * The membrane's equilibrium without a fluid, by overdamped relaxation:
   * x += step (f_elastic + f_bending + loads), optionally at constant
   * enclosed volume (the force projected off the volume's gradient, the
   * volume restored along it: the Lagrange multiplier is the inner
   * pressure). Constant nodal loads enter the energy as -loads . x, so the
   * total energy it reports falls at every step for a small enough step;
   * the forces are exact gradients, so there is no other source of work
   * (except with `Bending model = fitted`, whose force is not a gradient:
   * there the reported energy need not fall).
   * minimize() reaches the same equilibrium by FIRE (Bitzek et al. 2006,
   * damped inertial descent), in about the square root of the steps:
   * soft shapes such as a red cell at low bending stiffness are out of
   * reach of the overdamped iteration.
   */
  class MembraneRelaxation
  {
  public:
    struct Result
    {
      unsigned int        steps;
      double              residual; ///< max nodal |force| at the end
      std::vector<double> energy;   ///< total energy before each step
      double              pressure; ///< the multiplier (0 without the volume)
    };

    /** @p bending may be null; all references must outlive this. */
    MembraneRelaxation(const ShellMesh    &mesh,
                       const ElasticForce &elastic,
                       BendingForce       *bending);

    /**
     * Relaxes @p positions under the constant nodal @p loads (3 x n) with
     * the step @p step (a mobility per node, units length/force/time times
     * time) until the largest nodal force (projected, with the volume kept)
     * is below @p tolerance or @p max_steps are done.
     */
    Result
    relax(Eigen::Matrix3Xd       &positions,
          const Eigen::Matrix3Xd &loads,
          double                  step,
          bool                    keep_volume,
          double                  tolerance,
          unsigned int            max_steps);

    /**
     * The equilibrium by FIRE with unit nodal masses and the time step at
     * most @p max_step (stable below 2/sqrt(largest_stiffness())): the
     * same arguments and stopping rule as relax(). The energy may rise
     * between steps; FIRE stops the motion when the power turns negative.
     */
    Result
    minimize(Eigen::Matrix3Xd       &positions,
             const Eigen::Matrix3Xd &loads,
             double                  max_step,
             bool                    keep_volume,
             double                  tolerance,
             unsigned int            max_steps);

    /**
     * An estimate of the largest eigenvalue of the energy's Hessian at
     * @p positions (elastic and bending, loads and volume aside), by power
     * iteration on central differences of the force: it bounds the stable
     * steps of both iterations.
     */
    double
    largest_stiffness(const Eigen::Matrix3Xd &positions,
                      unsigned int            iterations = 40);

    /**
     * Makes each of @p groups (node lists) move as one rigid translation:
     * the force on a group's nodes, and the volume gradient there, are
     * replaced by their group mean, so that a patch bonded to a bead keeps
     * its shape while the bead carries the group's total force.
     */
    void
    set_rigid_groups(const std::vector<std::vector<unsigned int>> &groups);

    /** Adds the contact between the components of the mesh (several
     * capsules pressed together) to the forces and the energy; @p contact
     * must outlive this. The volume constraint is the whole mesh's, so
     * several components relax without it. */
    void
    set_contact(ContactForce *contact);

    /** Elastic, bending and contact energy minus the loads' work from the
     * origin. */
    double
    energy(const Eigen::Matrix3Xd &positions, const Eigen::Matrix3Xd &loads);

  private:
    /** Fills force with the total nodal force at @p positions (projected
     * off the volume gradient with @p keep_volume, the multiplier into
     * @p result.pressure), appends the energy and sets the residual. */
    void
    total_force(const Eigen::Matrix3Xd &positions,
                const Eigen::Matrix3Xd &loads,
                bool                    keep_volume,
                Result                 &result);

    /** Replaces the columns of @p field in each rigid group by their mean. */
    void
    average_over_groups(Eigen::Matrix3Xd &field) const;

    /** Moves @p positions along the volume gradient back to @p target. */
    void
    restore_volume(Eigen::Matrix3Xd &positions, double target);

    const ShellMesh    &mesh;
    const ElasticForce &elastic;
    BendingForce       *bending;
    ContactForce       *contact = nullptr;
    Eigen::Matrix3Xd    force, bending_force, volume_gradient, velocity, probe;
    std::vector<std::vector<unsigned int>> rigid_groups;
  };
} // namespace Capsule

#endif
