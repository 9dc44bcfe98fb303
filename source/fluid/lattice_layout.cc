#include <capsule/fluid/lattice_layout.h>

#include <cmath>

namespace Capsule
{
  LatticeLayout::LatticeLayout(const std::array<unsigned int, 3> &n_cells,
                               const std::array<bool, 3>         &periodic,
                               const std::array<double, 3>       &spacing)
    : periodic(periodic)
    , h(spacing)
  {
    for (unsigned int d = 0; d < 3; ++d)
      points[d] = periodic[d] ? n_cells[d] : n_cells[d] + 1;
    build_offsets();
  }



  LatticeLayout
  LatticeLayout::with_points(const std::array<unsigned int, 3> &points,
                             const std::array<bool, 3>         &periodic,
                             const std::array<double, 3>       &spacing)
  {
    LatticeLayout layout;
    layout.points   = points;
    layout.periodic = periodic;
    layout.h        = spacing;
    layout.build_offsets();
    return layout;
  }



  void
  LatticeLayout::build_offsets()
  {
    for (unsigned int d = 0; d < 3; ++d)
      {
        const long         s  = stride(d);
        const unsigned int nd = points[d];
        plus[d].assign(nd, s);
        minus[d].assign(nd, -s);
        plus[d][nd - 1] = periodic[d] ? -long(nd - 1) * s : 0;
        minus[d][0]     = periodic[d] ? long(nd - 1) * s : 0;
      }
  }



  double
  LatticeLayout::checkerboard(const double *field) const
  {
    double alternating = 0, total = 0;
    for (unsigned int k = 0; k < points[2]; ++k)
      for (unsigned int j = 0; j < points[1]; ++j)
        for (unsigned int i = 0; i < points[0]; ++i)
          {
            const double f = field[index(i, j, k)];
            alternating += ((i + j + k) % 2 ? -f : f);
            total += std::abs(f);
          }
    return total > 0 ? std::abs(alternating) / total : 0.;
  }
} // namespace Capsule
