#include <capsule/fluid/lattice/indicator_function.h>

#include <Eigen/Geometry>

#include <algorithm>

namespace Capsule
{
  IndicatorFunction::IndicatorFunction(const CartesianGrid &grid,
                                       const LatticeLayout &layout)
    : layout(layout)
    , source(layout.size())
  {
    if (layout.is_periodic(2))
      fft = std::make_unique<FftPressure>(layout);
    else
      {
        cg       = std::make_unique<FiniteDifferencePressure>(grid);
        transfer = std::make_unique<LatticeTransfer>(grid, layout);
        rhs.reinit(grid.locally_owned_dofs(), grid.get_communicator());
        solution.reinit(rhs);
      }
    for (auto &n : normals)
      n.assign(layout.size(), 0.);
  }



  void
  IndicatorFunction::compute(const ShellMesh      &mesh,
                             const MarkerCoupling &coupling,
                             std::vector<double>  &indicator)
  {
    mesh.volume_gradient(mesh.current_positions, node_normals);
    for (auto &n : normals)
      std::fill(n.begin(), n.end(), 0.);
    coupling.spread(node_normals, normals);

    // grad I = -G, so -Lap I = div G (central differences; G vanishes
    // near the walls, which the kernel support never reaches).
    for (unsigned int k = 0; k < layout.n_points(2); ++k)
      for (unsigned int j = 0; j < layout.n_points(1); ++j)
        for (unsigned int i = 0; i < layout.n_points(0); ++i)
          {
            const std::array<unsigned int, 3> ijk = {{i, j, k}};
            double                            div = 0;
            for (unsigned int d = 0; d < 3; ++d)
              {
                if (!layout.on_wall(d, ijk[d]))
                  div += (normals[d][layout.neighbour(ijk, d, 1)] -
                          normals[d][layout.neighbour(ijk, d, -1)]) /
                         (2. * layout.spacing(d));
              }
            source[layout.index(i, j, k)] = div;
          }
    indicator.resize(layout.size());
    if (fft)
      fft->solve(source.data(), indicator.data());
    else
      {
        transfer->to_dofs(source.data(), rhs);
        cg->solve(rhs, solution, 1e-10);
        transfer->to_lattice(solution, indicator.data());
      }
    // Zero outside: the lattice corner is far from the capsule.
    const double outside = indicator[0];
    for (double &v : indicator)
      v = std::clamp(v - outside, 0., 1.);
  }
} // namespace Capsule
