#ifndef capsule_fluid_adi_viscous_step_h
#define capsule_fluid_adi_viscous_step_h

#include <capsule/fluid/lattice_layout.h>

#include <array>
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
   * systems depend only on rho, mu and dt, so they are factorized (LU, and
   * the Sherman-Morrison correction of cyclic lines) once per line after
   * set_material() and reused: a sweep is then a forward and a back
   * substitution without divisions; with constant rho and mu all lines
   * share one set. Buffers are allocated once; a sweep allocates nothing.
   */
  class AdiViscousStep
  {
  public:
    explicit AdiViscousStep(const LatticeLayout &layout);

    /** The fields the line systems are built from (kept by pointer); call
     * again whenever they or dt change. */
    void
    set_material(double dt, const double *rho, const double *mu);

    /** The three sweeps z, y, x for component @p component of @p u, all
     * lines (one rank). */
    void
    apply(unsigned int component, double *u);

    /**
     * One sweep along @p direction, over the lines whose coordinate in
     * @p slab_direction (not @p direction, and not x unless @p direction is
     * x) lies in [@p slab_begin, @p slab_end): a rank's share under
     * LatticeSlabs.
     */
    void
    sweep(unsigned int direction,
          unsigned int component,
          double      *u,
          unsigned int slab_direction,
          unsigned int slab_begin,
          unsigned int slab_end);

  private:
    /** A set of lines along one direction solved together: x lines one at a
     * time; y or z lines a whole x-row at once, interleaved, so that the
     * inner loops run along contiguous x. */
    struct Block
    {
      /** Lattice index of the first line's point 0. */
      std::size_t base;
      /** Index of the block in its factor set. */
      std::size_t id;
    };

    /** LU factors of the line systems of one direction for the components
     * along it (own = true, coefficient 2 mu) or across it. Per block,
     * m x nb values (row r of line b at r nb + b). */
    struct Factors
    {
      std::vector<double> lower, inverse_diagonal, c_prime, correction;
      /** Per line: the wall row's upper entry; the Sherman-Morrison
       * beta/gamma and 1 / (1 + v . z). */
      std::vector<double>        upper_last, ratio, inverse_denominator;
      std::vector<unsigned char> ready;
    };

    void
    factorize(unsigned int d, bool own, const Block &block);

    void
    solve(unsigned int d, bool own, const Block &block, double *u);

    /** x = (LU)^-1 x for nb interleaved systems of m rows, from the
     * factors (lower entries, inverse pivots, c'). */
    static void
    substitute(const double *lower,
               const double *pivot,
               const double *c_prime,
               unsigned int  m,
               std::size_t   nb,
               double       *x);

    const LatticeLayout &layout;
    /** rho and mu constant: all lines of a direction share one block's
     * factors, which stay in cache. */
    bool          uniform = false;
    double        inv_dt  = 0;
    const double *density = nullptr, *viscosity = nullptr;
    /** By 2 d + own. */
    std::array<Factors, 6> factors;
    /** Right-hand sides and correction factors of one block. */
    std::vector<double> block_x, block_c;
  };
} // namespace Capsule

#endif
