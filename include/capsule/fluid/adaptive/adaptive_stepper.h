#ifndef capsule_fluid_adaptive_adaptive_stepper_h
#define capsule_fluid_adaptive_adaptive_stepper_h

#include <capsule/fluid/adaptive/adaptive_grid.h>
#include <capsule/fluid/constraint_distributor.h>
#include <capsule/fluid/fluid_parameters.h>
#include <capsule/fluid/pressure_projection.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace Capsule
{
  class AdaptiveStokesSolver;
  class FiniteElementPressure;
  class FiniteElementViscousStep;

  /**
   * The projection step with Q1 velocity and pressure on an AdaptiveGrid,
   * whose hanging nodes the lattice steppers cannot take:
   * 1. predictor, explicit: u**** = u^n + (dt/rho) { M_L^-1 [ -(phi_i,
   *    rho u.grad u_c) - sum_{d != c} (d_d phi_i, mu d_c u_d) - B_c p^n ]
   *    + f_c }, the mixed viscous derivatives of div(mu (grad u +
   *    grad u^T)) in weak form, f the nodal force density, M_L the lumped
   *    mass. Not the consistent mass M: its inverse amplifies oscillatory
   *    modes (up to 27-fold in 3D), and the explicit terms with it grew
   *    the divergence a membrane force seeds by about 10% per step at
   *    nu dt/h^2 = 0.4-0.8 (doc/adaptive.md);
   * 2. the rest of the viscous term implicit and unsplit
   *    (FiniteElementViscousStep: (1 + delta_cd) weights, wall values
   *    kept);
   * 3. projection: K phi = -(rho/dt) sum_d B_d u_d (FiniteElementPressure,
   *    CG + ML AMG), u_d -= (dt/rho) M_L^-1 B_d phi, p += phi.
   * The matrices are built by setup(), after every re-mesh, and the
   * viscous one again by set_viscosity(), not per step. mu is a DoF field
   * (mu(I) of a capsule with lambda != 1), carried through re-meshes with
   * u and p; rho is uniform.
   *
   * With 'Flow regime = Stokes' a step is instead the steady Stokes solve
   * of AdaptiveStokesSolver for the force, warm started from the last
   * step's u and p, then stokes_projection_passes passes of step 3's
   * projection on u alone; the solve's matrices are built by setup() and
   * set_viscosity().
   */
  class AdaptiveStepper
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /** The velocity starts as the imposed flow; @p grid must outlive this
     * (refine() re-meshes it). The sections of a step are timed into
     * @p timer when it is given. */
    AdaptiveStepper(AdaptiveGrid          &grid,
                    const FluidParameters &parameters,
                    dealii::TimerOutput   *timer = nullptr);

    ~AdaptiveStepper();

    /** Operators, wall values and vectors for the grid's current mesh;
     * @p carried: the velocity and pressure already transferred to it (the
     * state restarts from the imposed flow otherwise). */
    void
    setup(bool carried = false);

    /** If a node of @p positions has moved more than the grid's margin
     * since the last re-mesh: re-meshes around them, carries the velocity,
     * pressure and viscosity over (SolutionTransfer) and rebuilds the
     * operators.
     * Returns whether it did. The force must be spread again after it. */
    bool
    refine(const Eigen::Matrix3Xd &positions);

    /** Writes the mesh with the state (velocity, pressure, viscosity and
     * the warm starts of the solves, so that a resumed run repeats the
     * uninterrupted one's solves) to @p filename (AdaptiveGrid::save());
     * collective. */
    void
    save(const std::string &filename) const;

    /** Replaces the mesh and state by what save() wrote to @p filename at
     * time @p time, @p positions those of that mesh's last re-mesh, and
     * rebuilds the operators; collective. */
    void
    load(const std::string      &filename,
         const Eigen::Matrix3Xd &positions,
         double                  time);

    /** One step of the parameters' time step under #force; returns what
     * the pressure solve did. */
    SolveReport
    step();

    /** max over the DoFs off the walls of |sum_d B_d u_d| / M_i: the weak
     * divergence per volume (the projection is approximate: K is not
     * B M^-1 B^T, so this is small, not zero). */
    double
    max_divergence() const;

    double
    time() const;

    /**
     * The mean of du_x/dy over the two walls normal to y (NaN without
     * them): each wall's consistent reaction R = a(u, psi e_x) - (p, d_x
     * psi) - (f_x, psi)_h, psi the sum of the wall DoFs' basis functions,
     * the x force the wall exerts on the fluid in the momentum equations'
     * own weak form; sigma_xy = +-R / A on the top and bottom walls. With
     * 'Flow regime = Stokes' it is that of the last solve's u and p,
     * before the projection passes, whose balance makes it the particle
     * stress's mu gamma_dot - (1/V) sum y F_x to the solve's tolerance; in
     * the projection step it omits the wall layer's inertia (a layer one
     * cell thick). Collective.
     */
    double
    wall_shear_rate() const;

    /** The viscosity at the owned DoFs; re-assembles the viscous
     * operator. */
    void
    set_viscosity(const Vector &mu);

    /** The projection's Q1 operators on the current mesh, which the
     * indicator's Poisson equation shares. */
    FiniteElementPressure &
    operators();

    /** Velocity components at the owned DoFs. */
    const std::array<Vector, 3> &
    velocity_field() const;

    /** The pressure at the owned DoFs. */
    const Vector &
    pressure_field() const;

    /** Replaces the velocity by @p u at the DoFs (the vertices), hanging
     * and periodic copies made conforming: a state other than the imposed
     * flow, which setup() sets. */
    void
    set_velocity(
      const std::function<std::array<double, 3>(const dealii::Point<3> &)> &u);

    /** The force density per volume of the next step on the DoFs, reset to
     * @p body_force: the coupling adds the membrane's force to it. */
    std::array<Vector, 3> &
    reset_force(const std::array<double, 3> &body_force);

  private:
    std::array<Vector, 3> velocity;
    Vector                pressure;
    std::array<Vector, 3> force;

    /** The viscous CG's tolerance, relative to the residual of no change:
     * the solve is for one step's change, so its error is 1e-6 of that
     * change; D_xy moved by 2e-7 of itself from 1e-10 over 1000 steps of
     * the adaptive quick start, with 37% fewer iterations
     * (doc/adaptive.md). */
    static constexpr double viscous_tolerance = 1e-6;

    /** Above this viscous number (nu dt / h^2, finest spacing) the viscous
     * CG takes ML AMG rather than Jacobi: at 7.4 the two cost the same,
     * at 29.5 AMG is faster, its set-up per re-mesh included
     * (doc/adaptive.md). */
    static constexpr double multigrid_viscous_number = 10.;

    /** Passes of the projection (FiniteElementPressure::project()) after
     * each Stokes solve. The stabilization leaves a weak divergence
     * B u = C p where the membrane's pressure jump is, a mass source that
     * the projection step (whose defect is of the pressure's increment)
     * does not have: in the adaptive quick start at 'Flow regime =
     * Stokes', gamma_dot dt = 1e-2, V/V0 - 1 at gamma_dot t = 2 was
     * -1.2e-2 with no pass, -1.3e-3, -6.4e-4 and -4.8e-4 with 1, 2 and 3
     * (the projection step at Re 0.1: -5.3e-4), D_xy 0.3971 with none and
     * 0.3923-0.3930 with 1-3; a pass is one Poisson CG, 5% of the Stokes
     * solve (doc/adaptive.md). */
    static constexpr unsigned int stokes_projection_passes = 3;

    /** The fields save() writes: carried_fields(), phi, the three warm
     * starts of the viscous solve (phi again in the Stokes regime, whose
     * warm start is u and p). */
    static constexpr unsigned int n_saved = 9;

    /** The state a re-mesh carries to the new mesh: u, v, w, p and mu
     * (of @p self, const or not, for save() and refine()/load()). */
    template <typename Stepper>
    static auto
    carried_fields(Stepper &self)
    {
      return std::array<decltype(&self.pressure), 5>{{&self.velocity[0],
                                                      &self.velocity[1],
                                                      &self.velocity[2],
                                                      &self.pressure,
                                                      &self.viscosity}};
    }

    void
    predictor();

    /** The test functions, weights and cells of wall_shear_rate() on the
     * current mesh. */
    void
    setup_wall_reaction();

    /** wall_shear_rate() of the current u and p (collective). */
    double
    wall_reaction_rate() const;

    /** target += scale increment, the increment zeroed first on the
     * walls (which keep the imposed flow). */
    void
    add_off_walls(double scale, Vector &increment, Vector &target) const;

    struct Scratch;

    AdaptiveGrid         &grid;
    const FluidParameters parameters;
    dealii::TimerOutput  *timer;
    const double          density;
    double                current_time = 0;
    /** wall_reaction_rate() after the last Stokes solve (NaN before one:
     * a resumed run's first sample follows a step). */
    double solve_wall_shear_rate = std::numeric_limits<double>::quiet_NaN();

    std::unique_ptr<FiniteElementPressure> pressure_operators;
    /** The projection's viscous step, or with 'Flow regime = Stokes' the
     * Stokes solve (the other one null). */
    std::unique_ptr<FiniteElementViscousStep> viscous;
    std::unique_ptr<AdaptiveStokesSolver>     stokes;
    /** The DoFs on the walls (velocity fixed). */
    dealii::IndexSet      wall_dofs;
    std::array<Vector, 3> ghosted_velocity, rhs;
    Vector                phi, acceleration, divergence_rhs;
    /** mu at the DoFs, and with ghosts for the predictor. */
    Vector viscosity, ghosted_viscosity;
    /** The grid's constraints with the wall DoFs fixed (also those of the
     * Stokes solve's velocity). */
    dealii::AffineConstraints<double> predictor_constraints;
    /** distribute() of the grid's constraints. */
    ConstraintDistributor    distributor;
    std::unique_ptr<Scratch> scratch;
  };
} // namespace Capsule

#endif
