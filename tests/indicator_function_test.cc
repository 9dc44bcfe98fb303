// The indicator function of a static sphere: 1 inside and 0 outside away
// from the interface, and its integral is the enclosed volume. Its Poisson
// solve by FFT (x periodic), by FFT with cosine modes (walls in x) and by
// CG (walls in z too).
#include <capsule/fluid/lattice/indicator_function.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>

#include <gtest/gtest.h>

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
                << ": inside " << worst_inside
                << ", outside " << worst_outside << ", integral / volume "
                << integral / volume << std::endl;
      EXPECT_LT(worst_inside, 0.02);
      EXPECT_LT(worst_outside, 0.02);
      EXPECT_NEAR(integral / volume, 1., 0.01);
    }
}
