#ifndef capsule_fluid_tridiagonal_solver_h
#define capsule_fluid_tridiagonal_solver_h

#include <vector>

namespace Capsule
{
  /**
   * Line solves of the ADI sweeps (paper eq. 19): tridiagonal systems by the
   * Thomas algorithm, and cyclic ones (periodic grid lines) by the
   * Sherman-Morrison correction of a Thomas solve. The work arrays are
   * allocated once, for the longest line, so the sweeps allocate nothing.
   * Both need diagonally dominant systems (no pivoting), which the implicit
   * viscous operator rho/dt - d/dx mu d/dx always is.
   */
  class TridiagonalSolver
  {
  public:
    /** Work space for lines of up to @p max_size unknowns (or batches of
     * up to @p max_size unknowns in all). */
    explicit TridiagonalSolver(std::size_t max_size);

    /**
     * Solves row i: lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = rhs[i]
     * for i = 0..n-1 (lower[0] and upper[n-1] are ignored). @p x holds the
     * right-hand side on entry and the solution on exit.
     */
    void
    solve(const double *lower,
          const double *diag,
          const double *upper,
          double       *x,
          unsigned int  n);

    /**
     * The same with periodic wrap-around: lower[0] multiplies x[n-1] in row
     * 0 and upper[n-1] multiplies x[0] in row n-1. Needs n >= 3.
     */
    void
    solve_periodic(const double *lower,
                   const double *diag,
                   const double *upper,
                   double       *x,
                   unsigned int  n);

    /**
     * @p batch independent systems of @p n unknowns at once, stored
     * interleaved: entry r of system b at r * batch + b. The inner loops run
     * over the systems, contiguous in memory, which is what makes sweeps
     * across strided grid lines fast. Needs work space for n * batch.
     */
    void
    solve_batch(const double *lower,
                const double *diag,
                const double *upper,
                double       *x,
                unsigned int  n,
                unsigned int  batch);

    /** The periodic counterpart of solve_batch(); modifies nothing but
     * @p x. Needs n >= 3. */
    void
    solve_periodic_batch(const double *lower,
                         const double *diag,
                         const double *upper,
                         double       *x,
                         unsigned int  n,
                         unsigned int  batch);

  private:
    std::vector<double> c_prime, modified_diag, correction;
  };
} // namespace Capsule

#endif
