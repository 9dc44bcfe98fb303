#ifndef capsule_fluid_adi_viscous_step_h
#define capsule_fluid_adi_viscous_step_h

#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/tridiagonal_factors.h>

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

    /** The line systems of one direction for the components along it
     * (own = true, coefficient 2 mu) or across it: the factors of each
     * block, and per line the wall rows' entries outside the unknowns. */
    struct Factors
    {
      std::vector<TridiagonalFactors> blocks;
      std::vector<double>             lower_first, upper_last;
      std::vector<unsigned char>      ready;
    };

    void
    factorize(unsigned int d, bool own, const Block &block);

    void
    solve(unsigned int d, bool own, const Block &block, double *u);

    const LatticeLayout &layout;
    /** rho and mu constant: all lines of a direction share one block's
     * factors, which stay in cache. */
    bool          uniform = false;
    double        inv_dt  = 0;
    const double *density = nullptr, *viscosity = nullptr;
    /** By 2 d + own. */
    std::array<Factors, 6> factors;
    /** Right-hand sides of one block. */
    std::vector<double> block_x;
  };
} // namespace Capsule

#endif
