#include <capsule/membrane/contact_force.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>

namespace Capsule
{
  ContactForce::ContactForce(const ShellMesh &mesh,
                             const double     stiffness,
                             const double     range,
                             const Box       &box)
    : mesh(mesh)
    , stiffness(stiffness)
    , range(range)
    , box(box)
    , component(mesh.n_nodes())
    , next(mesh.n_nodes())
  {
    for (unsigned int k = 0; k < mesh.n_components(); ++k)
      {
        const auto [begin, end] = mesh.component_nodes(k);
        std::fill(component.begin() + begin, component.begin() + end, k);
      }
    // Cells at least the range wide, and not more than about 2^21 of them
    // (a fine adaptive spacing would ask for far more than there are
    // nodes).
    double       width  = range;
    const double volume = box.extent[0] * box.extent[1] * box.extent[2];
    width               = std::max(width, std::cbrt(volume / double(1 << 21)));
    std::size_t total   = 1;
    for (unsigned int d = 0; d < 3; ++d)
      {
        n_cells[d]    = std::max(1, int(std::floor(box.extent[d] / width)));
        cell_width[d] = box.extent[d] / n_cells[d];
        total *= n_cells[d];
      }
    head.assign(total, -1);
    occupied.reserve(mesh.n_nodes());
  }



  int
  ContactForce::cell_of(const Eigen::Matrix3Xd &x,
                        const unsigned int      i,
                        const unsigned int      d) const
  {
    const int c = int(std::floor((x(d, i) - box.lower[d]) / cell_width[d]));
    if (box.periodic[d])
      return ((c % n_cells[d]) + n_cells[d]) % n_cells[d];
    return std::clamp(c, 0, n_cells[d] - 1);
  }



  void
  ContactForce::bin(const Eigen::Matrix3Xd &x)
  {
    // Only the cells the last call filled are reset: a fine box has far
    // more cells than nodes.
    for (const std::size_t c : occupied)
      head[c] = -1;
    occupied.clear();
    for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
      {
        const std::size_t c =
          (std::size_t(cell_of(x, i, 2)) * n_cells[1] + cell_of(x, i, 1)) *
            n_cells[0] +
          cell_of(x, i, 0);
        if (head[c] < 0)
          occupied.push_back(c);
        next[i] = head[c];
        head[c] = int(i);
      }
  }



  double
  ContactForce::evaluate(const Eigen::Matrix3Xd                      &x,
                         Eigen::Matrix3Xd                            *forces,
                         const std::pair<unsigned int, unsigned int> &nodes)
  {
    double energy = 0;
    pairs         = 0;
    if (stiffness == 0.)
      return energy;
    // Every node: each pair once, both nodes take its force. Some nodes:
    // each of theirs takes its side of every pair.
    const bool   all = nodes.first == 0 && nodes.second == mesh.n_nodes();
    const double pair_share = all ? 1. : 0.5;
    // The walls: a node within the range of the band it must keep clear.
    for (unsigned int d = 0; d < 3; ++d)
      if (!box.periodic[d])
        {
          const double low = box.lower[d] + box.wall_clearance[d] + range;
          const double high =
            box.lower[d] + box.extent[d] - box.wall_clearance[d] - range;
          for (unsigned int i = nodes.first; i < nodes.second; ++i)
            {
              const double s = x(d, i) < low  ? low - x(d, i) :
                               x(d, i) > high ? high - x(d, i) :
                                                0.;
              if (s == 0.)
                continue;
              energy += 0.5 * stiffness * s * s;
              if (forces)
                (*forces)(d, i) += stiffness * s;
            }
        }
    if (mesh.n_components() < 2)
      return energy;

    bin(x);
    const double range_2 = range * range;
    // Cell by cell: the neighbour cells are listed once per occupied cell,
    // each once (a direction of one or two cells would list a cell twice).
    for (const std::size_t cell : occupied)
      {
        const int c0 = int(cell % n_cells[0]),
                  c1 = int((cell / n_cells[0]) % n_cells[1]),
                  c2 = int(cell / (std::size_t(n_cells[0]) * n_cells[1]));
        std::array<std::size_t, 27> cells;
        unsigned int                n_neighbours = 0;
        for (int o2 = -1; o2 <= 1; ++o2)
          for (int o1 = -1; o1 <= 1; ++o1)
            for (int o0 = -1; o0 <= 1; ++o0)
              {
                std::array<int, 3> c       = {{c0 + o0, c1 + o1, c2 + o2}};
                bool               outside = false;
                for (unsigned int d = 0; d < 3; ++d)
                  if (box.periodic[d])
                    c[d] = ((c[d] % n_cells[d]) + n_cells[d]) % n_cells[d];
                  else
                    outside = outside || c[d] < 0 || c[d] >= n_cells[d];
                if (!outside)
                  cells[n_neighbours++] =
                    (std::size_t(c[2]) * n_cells[1] + c[1]) * n_cells[0] + c[0];
              }
        std::sort(cells.begin(), cells.begin() + n_neighbours);
        n_neighbours =
          std::unique(cells.begin(), cells.begin() + n_neighbours) -
          cells.begin();
        for (int i = head[cell]; i >= 0; i = next[i])
          {
            if (unsigned(i) < nodes.first || unsigned(i) >= nodes.second)
              continue;
            for (unsigned int n = 0; n < n_neighbours; ++n)
              for (int j = head[cells[n]]; j >= 0; j = next[j])
                {
                  if ((all && j <= i) || component[j] == component[i])
                    continue;
                  Eigen::Vector3d r = x.col(i) - x.col(j);
                  for (unsigned int d = 0; d < 3; ++d)
                    if (box.periodic[d])
                      r[d] -= box.extent[d] * std::round(r[d] / box.extent[d]);
                  const double r_2 = r.squaredNorm();
                  if (r_2 >= range_2 || r_2 == 0.)
                    continue;
                  const double distance = std::sqrt(r_2);
                  const double overlap  = range - distance;
                  energy += pair_share * 0.5 * stiffness * overlap * overlap;
                  ++pairs;
                  if (forces)
                    {
                      const Eigen::Vector3d f =
                        (stiffness * overlap / distance) * r;
                      forces->col(i) += f;
                      if (all)
                        forces->col(j) -= f;
                    }
                }
          }
      }
    return energy;
  }



  double
  ContactForce::add_force(const Eigen::Matrix3Xd &positions,
                          Eigen::Matrix3Xd       &forces)
  {
    return evaluate(positions, &forces, {0u, mesh.n_nodes()});
  }



  double
  ContactForce::add_force(const Eigen::Matrix3Xd &positions,
                          Eigen::Matrix3Xd       &forces,
                          const std::pair<unsigned int, unsigned int> &nodes)
  {
    AssertIndexRange(nodes.second, mesh.n_nodes() + 1);
    return evaluate(positions, &forces, nodes);
  }



  double
  ContactForce::energy(const Eigen::Matrix3Xd &positions)
  {
    return evaluate(positions, nullptr, {0u, mesh.n_nodes()});
  }



  unsigned int
  ContactForce::n_pairs() const
  {
    return pairs;
  }
} // namespace Capsule
