#ifndef capsule_fluid_lattice_layout_h
#define capsule_fluid_lattice_layout_h

#include <array>
#include <cstddef>
#include <vector>

namespace Capsule
{
  /**
   * The storage order of a field held as a dense array over the grid
   * vertices, for the structured loops (ADI line sweeps, stencils): point
   * (i, j, k) sits at i + n_0 (j + n_1 k). A periodic direction stores its
   * n cells' n distinct points (the copy at i = n is the point i = 0); a
   * wall direction stores n + 1 points, the walls included.
   */
  class LatticeLayout
  {
  public:
    LatticeLayout(const std::array<unsigned int, 3> &n_cells,
                  const std::array<bool, 3>         &periodic,
                  const std::array<double, 3>       &spacing);

    /** A lattice of @p points per direction: the staggered grid's velocity
     * components and cells, whose counts differ from the vertices'. The
     * end points of a non-periodic direction count as on_wall() (Dirichlet
     * or ghost points: no stencil is centred there). */
    static LatticeLayout
    with_points(const std::array<unsigned int, 3> &points,
                const std::array<bool, 3>         &periodic,
                const std::array<double, 3>       &spacing);

    /** Points stored in direction @p d. */
    unsigned int
    n_points(unsigned int d) const
    {
      return points[d];
    }

    /** All points stored. */
    std::size_t
    size() const
    {
      return std::size_t(points[0]) * points[1] * points[2];
    }

    std::size_t
    index(const unsigned int i,
          const unsigned int j,
          const unsigned int k) const
    {
      return i + std::size_t(points[0]) * (j + std::size_t(points[1]) * k);
    }

    /** Whether coordinate @p i along @p d lies on a wall (a non-periodic
     * end of the lattice). */
    bool
    on_wall(const unsigned int d, const unsigned int i) const
    {
      return !periodic[d] && (i == 0 || i + 1 == points[d]);
    }

    /** Whether point (i, j, k) lies on any wall (a Dirichlet point). */
    bool
    on_wall(const std::array<unsigned int, 3> &ijk) const
    {
      return on_wall(0, ijk[0]) || on_wall(1, ijk[1]) || on_wall(2, ijk[2]);
    }

    /** The stored point of a grid lattice index (CartesianGrid): the copy
     * at i = n of a periodic direction is point 0. */
    std::array<unsigned int, 3>
    point(const std::array<int, 3> &lattice_index) const
    {
      std::array<unsigned int, 3> p;
      for (unsigned int d = 0; d < 3; ++d)
        p[d] = periodic[d] && unsigned(lattice_index[d]) == points[d] ?
                 0 :
                 unsigned(lattice_index[d]);
      return p;
    }

    /** Index of the point @p step points from (i, j, k) along direction
     * @p d, wrapped on periodic directions (the caller keeps wall
     * directions in range). */
    std::size_t
    neighbour(std::array<unsigned int, 3> ijk,
              const unsigned int          d,
              const int                   step) const
    {
      const int n = points[d];
      ijk[d]      = static_cast<unsigned int>((int(ijk[d]) + step + n) % n);
      return index(ijk[0], ijk[1], ijk[2]);
    }

    /**
     * The share of the odd-even ("checkerboard") mode (-1)^(i+j+k) in a
     * field: |sum (-1)^(i+j+k) f| / sum |f|. A pressure that decouples on
     * the collocated grid shows it as a value of order 1; a smooth field
     * gives almost 0.
     */
    double
    checkerboard(const double *field) const;

    /** Index offset from a point with coordinate @p i along @p d to its
     * neighbour at +1, wrapped on periodic directions; 0 past a wall (the
     * callers never step through a wall). A table: no modulo in the loops.
     */
    long
    plus_offset(const unsigned int d, const unsigned int i) const
    {
      return plus[d][i];
    }

    /** The same towards -1. */
    long
    minus_offset(const unsigned int d, const unsigned int i) const
    {
      return minus[d][i];
    }

    /** Distance between neighbouring entries along direction @p d. */
    std::size_t
    stride(const unsigned int d) const
    {
      return d == 0 ? 1 :
             d == 1 ? points[0] :
                      std::size_t(points[0]) * points[1];
    }

    bool
    is_periodic(const unsigned int d) const
    {
      return periodic[d];
    }

    double
    spacing(const unsigned int d) const
    {
      return h[d];
    }

  private:
    LatticeLayout() = default;

    /** The neighbour offset tables of the points. */
    void
    build_offsets();

    std::array<unsigned int, 3>      points;
    std::array<bool, 3>              periodic;
    std::array<double, 3>            h;
    std::array<std::vector<long>, 3> plus, minus;
  };
} // namespace Capsule

#endif
