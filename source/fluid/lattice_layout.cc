#include <capsule/fluid/lattice_layout.h>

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
  }
} // namespace Capsule
