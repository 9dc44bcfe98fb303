#ifndef capsule_fluid_adi_viscous_step_h
#define capsule_fluid_adi_viscous_step_h

#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/tridiagonal_solver.h>

#include <vector>

namespace Capsule
{
  /**
   * The implicit part of the viscous predictor by alternating directions
   * (paper eq. 19): for velocity component c, three sweeps z, y, x, each
   *   (rho/dt - D_dd) u_new = (rho/dt) u_old,
   *   D_dd u = d/dx_d (a d u/dx_d),  a = mu (1 + delta_cd),
   * i.e. the "double derivative" terms of div[mu (grad u + grad u^T)]; the
   * mixed terms are explicit elsewhere. Each sweep is a tridiagonal solve
   * per grid line (cyclic on periodic lines) with face coefficients
   * a_{i+1/2} = (a_i + a_{i+1})/2. On wall lines the end points keep their
   * values (the wall velocity, eq. 20) and only the interior is solved.
   *
   * Fields are lattice arrays in the order of LatticeLayout. The line
   * buffers are allocated once: a sweep allocates nothing.
   */
  class AdiViscousStep
  {
  public:
    explicit AdiViscousStep(const LatticeLayout &layout);

    /** The three sweeps z, y, x for component @p component of @p u, all
     * lines (one rank). */
    void
    apply(unsigned int  component,
          double        dt,
          const double *rho,
          const double *mu,
          double       *u);

    /**
     * One sweep along @p direction, over the lines whose coordinate in
     * @p slab_direction (not @p direction) lies in [@p slab_begin,
     * @p slab_end): a rank's share under LatticeSlabs.
     */
    void
    sweep(unsigned int  direction,
          unsigned int  component,
          double        dt,
          const double *rho,
          const double *mu,
          double       *u,
          unsigned int  slab_direction,
          unsigned int  slab_begin,
          unsigned int  slab_end);

  private:
    const LatticeLayout &layout;
    TridiagonalSolver    solver;
    std::vector<double>  lower, diag, upper, line;
    /** Interleaved systems of one x-row of y or z lines. */
    std::vector<double> batch_lower, batch_diag, batch_upper, batch_x;
  };
} // namespace Capsule

#endif
