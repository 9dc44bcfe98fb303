#ifndef capsule_fluid_tridiagonal_factors_h
#define capsule_fluid_tridiagonal_factors_h

#include <cstddef>
#include <vector>

namespace Capsule
{
  /**
   * The LU factors of a set of tridiagonal line systems, cyclic ones
   * (periodic grid lines) with the Sherman-Morrison correction, computed
   * once and applied many times. The implicit viscous systems of the ADI
   * sweeps depend only on rho, mu and dt, so both lattices factorize them
   * after a change of material and a sweep is then a forward and a back
   * substitution without divisions; with variable rho and mu the
   * staggered sweep factorizes each block's systems as it goes, and the
   * spectral pressure solves (SpectralLines) their y systems once. No
   * pivoting: the systems are diagonally dominant.
   *
   * The lines are interleaved, row r of line b at r n_lines + b, so that
   * the inner loops run over the lines, contiguous in memory. A cyclic
   * matrix is T + u v^T with u = (gamma, 0, .., alpha), v = (1, 0, ..,
   * beta / gamma), gamma = -d_0: T is factorized and T^-1 u kept.
   */
  class TridiagonalFactors
  {
  public:
    /** Storage for @p n_lines systems of @p n_rows rows; solve() takes up
     * to @p max_systems systems at once (one line's factors for all of
     * them when @p n_lines is 1). */
    void
    reinit(unsigned int n_rows,
           std::size_t  n_lines,
           bool         periodic,
           std::size_t  max_systems);

    /** Room for up to @p max_entries rows times lines and @p max_lines
     * lines (or systems of a solve), so that reinit() within it allocates
     * nothing. */
    void
    reserve(std::size_t max_entries, std::size_t max_lines);

    /** The matrix entries, to be set before factorize(): row r of line b
     * at r n_lines + b; in a cyclic line lower row 0 multiplies x_(m-1)
     * and upper row m-1 multiplies x_0. lower() keeps its values;
     * diagonal() and upper() are overwritten by the factors. */
    double *
    lower();

    double *
    diagonal();

    double *
    upper();

    void
    factorize();

    /**
     * x = A^-1 x for @p count systems, row r of system b at
     * x[r stride + b]: system b with line b's factors (@p count is then
     * n_lines), or with line 0's if there is one line.
     */
    void
    solve(double *x, std::size_t stride, std::size_t count) const;

  private:
    /** x = T^-1 x with the factors of line b (@p shared false) or of line
     * 0 (true), then, if @p cyclic, the Sherman-Morrison correction. */
    template <bool shared>
    void
    substitute(double     *x,
               std::size_t stride,
               std::size_t count,
               bool        cyclic) const;

    unsigned int m        = 0;
    std::size_t  nb       = 0;
    bool         periodic = false;
    /** Lower entries, inverse pivots and c' = upper / pivot, per row and
     * line; T^-1 u of a cyclic line. */
    std::vector<double> lower_entries, pivot, c_prime, correction;
    /** Per line: beta / gamma and 1 / (1 + v . T^-1 u). */
    std::vector<double> ratio, inverse_denominator;
    /** Per system: the Sherman-Morrison factor of the current solve. */
    mutable std::vector<double> factor;
  };
} // namespace Capsule

#endif
