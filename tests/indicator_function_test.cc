// The indicator function of a static sphere: 1 inside and 0 outside away
// from the interface, and its integral is the enclosed volume. Its Poisson
// solve by FFT (x periodic), by FFT with cosine modes (walls in x) and by
// CG (walls in z too).
#include <capsule/fluid/lattice/indicator_function.h>
#include <capsule/membrane/membrane_parameters.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace Capsule;

TEST(IndicatorFunction, StaticSphere)
{
  for (const std::array<bool, 3> periodic :
       {std::array<bool, 3>{{true, false, true}},
        std::array<bool, 3>{{false, false, true}},
        std::array<bool, 3>{{false, false, false}}})
    {
      const std::array<unsigned int, 3> cells = {{32, 32, 32}};
      const CartesianGrid grid(MPI_COMM_WORLD, {{5., 5., 5.}}, cells, periodic);
      const LatticeLayout layout(cells,
                                 periodic,
                                 {{5. / 32, 5. / 32, 5. / 32}});
      const auto          kernel = Kernel::create("cosine");
      MarkerCoupling      coupling(layout, grid.lower_corner(), *kernel);
      const ShellMesh     mesh = ShellMeshFactory::icosphere(4, 1.);
      coupling.update(mesh.current_positions);
      IndicatorFunction   indicator(grid, layout);
      std::vector<double> I;
      indicator.compute(mesh, coupling, I);

      const double h        = 5. / 32;
      double       integral = 0, worst_inside = 0, worst_outside = 0;
      for (unsigned int k = 0; k < layout.n_points(2); ++k)
        for (unsigned int j = 0; j < layout.n_points(1); ++j)
          for (unsigned int i = 0; i < layout.n_points(0); ++i)
            {
              const double x = -2.5 + i * h, y = -2.5 + j * h, z = -2.5 + k * h;
              const double r = std::sqrt(x * x + y * y + z * z);
              const double v = I[layout.index(i, j, k)];
              const double w = (layout.on_wall(0, i) ? 0.5 : 1.) *
                               (layout.on_wall(1, j) ? 0.5 : 1.) *
                               (layout.on_wall(2, k) ? 0.5 : 1.);
              integral += w * v * h * h * h;
              if (r < 1. - 2.5 * h)
                worst_inside = std::max(worst_inside, std::abs(v - 1.));
              if (r > 1. + 2.5 * h)
                worst_outside = std::max(worst_outside, std::abs(v));
            }
      const double volume =
        ShapeDiagnostics(mesh, mesh.current_positions).volume;
      std::cout << "periodic " << periodic[0] << periodic[1] << periodic[2]
                << ": inside " << worst_inside << ", outside " << worst_outside
                << ", integral / volume " << integral / volume << std::endl;
      EXPECT_LT(worst_inside, 0.02);
      EXPECT_LT(worst_outside, 0.02);
      EXPECT_NEAR(integral / volume, 1., 0.01);
    }
}

TEST(IndicatorFunction, SeveralCapsulesOneThroughThePeriodicBoundary)
{
  // A suspension's membrane: three spheres of radii 0.8, 0.6 and 0.5, the
  // second across the periodic boundary in x. The indicator is 1 in each
  // (through the boundary too) and 0 between them, and its integral is
  // the sum of their volumes.
  const std::array<bool, 3>         periodic = {{true, false, true}};
  const std::array<unsigned int, 3> cells    = {{48, 48, 48}};
  const double                      h        = 5. / 48;
  const CartesianGrid grid(MPI_COMM_WORLD, {{5., 5., 5.}}, cells, periodic);
  const LatticeLayout layout(cells, periodic, {{h, h, h}});
  const auto          kernel = Kernel::create("cosine");
  MarkerCoupling      coupling(layout, grid.lower_corner(), *kernel);
  const std::vector<CapsulePlacement> placements = {
    {{{0., -1., 0.}}, 0.8, {{0., 0., 0.}}},
    {{{2.2, 1., 0.5}}, 0.6, {{0., 0., 0.}}},
    {{{-1.2, 1., -1.5}}, 0.5, {{0., 0., 0.}}}};
  MembraneParameters m;
  m.icosphere_level    = 4;
  const ShellMesh mesh = ShellMeshFactory::create(m, placements);
  coupling.update(mesh.current_positions);
  IndicatorFunction   indicator(grid, layout);
  std::vector<double> I;
  indicator.compute(mesh, coupling, I);

  double integral = 0, worst_inside = 0, worst_outside = 0;
  for (unsigned int k = 0; k < layout.n_points(2); ++k)
    for (unsigned int j = 0; j < layout.n_points(1); ++j)
      for (unsigned int i = 0; i < layout.n_points(0); ++i)
        {
          const Eigen::Vector3d x(-2.5 + i * h, -2.5 + j * h, -2.5 + k * h);
          bool                  inside = false, outside = true;
          for (const CapsulePlacement &p : placements)
            {
              Eigen::Vector3d r =
                x - Eigen::Vector3d(p.center[0], p.center[1], p.center[2]);
              for (const unsigned int d : {0u, 2u})
                r[d] -= 5. * std::round(r[d] / 5.);
              inside  = inside || r.norm() < p.radius - 2.5 * h;
              outside = outside && r.norm() > p.radius + 2.5 * h;
            }
          const double v = I[layout.index(i, j, k)];
          integral += (layout.on_wall(1, j) ? 0.5 : 1.) * v * h * h * h;
          if (inside)
            worst_inside = std::max(worst_inside, std::abs(v - 1.));
          if (outside)
            worst_outside = std::max(worst_outside, std::abs(v));
        }
  double volume = 0;
  for (unsigned int c = 0; c < mesh.n_components(); ++c)
    volume += ShapeDiagnostics(mesh, mesh.current_positions, c).volume;
  std::cout << "three capsules: inside " << worst_inside << ", outside "
            << worst_outside << ", integral / volume " << integral / volume
            << std::endl;
  EXPECT_LT(worst_inside, 0.02);
  EXPECT_LT(worst_outside, 0.02);
  EXPECT_NEAR(integral / volume, 1., 0.01);
}
