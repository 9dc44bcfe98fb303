#ifndef capsule_fluid_spectral_lines_h
#define capsule_fluid_spectral_lines_h

#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/tridiagonal_factors.h>

#include <array>
#include <complex>
#include <functional>
#include <vector>

namespace Capsule
{
  /**
   * The direct solve shared by the pressure operators of both lattices
   * (FftPressure on the vertices, CellCentredFftPoisson on the cells) on a
   * box periodic in z: their 7-point (or Q1) operators are diagonal in the
   * Fourier modes of a periodic direction and in the cosine modes of a
   * direction between walls, so real FFTs in z and x, or a cosine
   * transform in x between walls (DCT-I on the node-centred points, whose
   * Neumann eigenvectors are cos(pi k i / (n - 1)); DCT-II on the
   * cell-centred ones, cos(pi k (i + 1/2) / n)), leave one tridiagonal
   * system along y per mode (cyclic when y is periodic). The operator
   * gives the rows of those systems once; they are factorized then
   * (TridiagonalFactors), so a solve is two transforms and one batched
   * substitution, O(N log N), no divisions.
   *
   * The spectrum is stored per y plane, modes (kz, kx) with kx fastest,
   * real and imaginary parts as separate systems with the same matrix: as
   * doubles, entry 2 (kz n_x + kx) + part of plane j at j 2 n_modes.
   * Plans use FFTW_ESTIMATE: FFTW_MEASURE picks plans by timing, so ranks
   * could differ at round-off, and the replicated fields must stay
   * identical on every rank.
   */
  class SpectralLines
  {
  public:
    /** Where the lattice's points sit: the wall points are lattice points
     * (vertices) or half a spacing inside (cells). */
    enum class Centring
    {
      vertices,
      cells
    };

    /** Row j of mode (kx, kz): lower, diagonal and upper entry (a wall
     * row's missing neighbour is ignored; in a cyclic line row 0's lower
     * and row n-1's upper entry wrap). */
    using Row = std::function<
      std::array<double, 3>(unsigned int kx, unsigned int kz, unsigned int j)>;

    /** Plans the transforms and factorizes the rows of @p row. @p layout
     * must be periodic in z. */
    SpectralLines(const LatticeLayout &layout,
                  Centring             centring,
                  const Row           &row);

    ~SpectralLines();

    SpectralLines(const SpectralLines &) = delete;
    SpectralLines &
    operator=(const SpectralLines &) = delete;

    /** Modes in x (d = 0) or z (d = 2). */
    unsigned int
    n_modes(unsigned int d) const;

    /** The angle of mode @p k in direction @p d (0 or 2) of a lattice of
     * @p layout and @p centring: 2 pi k / n if periodic, pi k / (n - 1)
     * between walls on vertices, pi k / n on cells. */
    static double
    angle(const LatticeLayout &layout,
          Centring             centring,
          unsigned int         d,
          unsigned int         k);

    /** The real lattice array forward() reads and backward() writes. */
    std::vector<double> &
    field();

    /** field() into the spectrum. */
    void
    forward();

    /** The spectrum as doubles (see the class documentation); the stride
     * of one y plane is 2 n_modes(0) n_modes(2). */
    double *
    modes();

    /** The y systems of every mode, in place in the spectrum. */
    void
    solve_lines();

    /** The spectrum back into field(), scaled so that backward() after
     * forward() is the identity. */
    void
    backward();

  private:
    const LatticeLayout &layout;
    /** x between walls: cosine modes instead of Fourier modes. */
    const bool         x_walls;
    const unsigned int nx, ny, nz, nkx, nkz;
    /** 1 / (the length of the transforms' identity). */
    double                            scale;
    std::vector<double>               real_buffer;
    std::vector<std::complex<double>> spectrum;
    TridiagonalFactors                lines;
    void *forward_plan = nullptr, *backward_plan = nullptr;
    void *cosine_forward = nullptr, *cosine_backward = nullptr;
  };
} // namespace Capsule

#endif
