// The Eulerian grid and its lattice index: positions, round trips, periodic
// copies and their constraints, serial and under MPI.
#include <capsule/fluid/cartesian_grid.h>

#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

#include <gtest/gtest.h>

using namespace Capsule;
using dealii::numbers::invalid_dof_index;

namespace
{
  void
  check_lattice(const CartesianGrid &grid)
  {
    const auto &dofs = grid.dof_handler();
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          {
            const auto dof = cell->vertex_dof_index(v, 0);
            const auto ijk = grid.lattice_index(dof);
            for (unsigned int d = 0; d < 3; ++d)
              EXPECT_NEAR(grid.lower_corner()[d] + ijk[d] * grid.spacing(d),
                          cell->vertex(v)[d],
                          1e-12);
            const auto found            = grid.dof_at(ijk);
            bool       on_periodic_copy = false;
            for (unsigned int d = 0; d < 3; ++d)
              on_periodic_copy =
                on_periodic_copy ||
                (grid.is_periodic(d) && ijk[d] == int(grid.n_cells(d)));
            if (!on_periodic_copy)
              EXPECT_EQ(found, dof);
            else
              {
                // The copy at index n is tied to the DoF at index 0.
                ASSERT_NE(found, invalid_dof_index);
                if (found != dof)
                  {
                    EXPECT_TRUE(grid.constraints().is_constrained(dof));
                    const auto *entries =
                      grid.constraints().get_constraint_entries(dof);
                    ASSERT_NE(entries, nullptr);
                    ASSERT_EQ(entries->size(), 1u);
                    EXPECT_EQ(grid.lattice_index((*entries)[0].first),
                              grid.lattice_index(found));
                  }
              }
          }
  }
} // namespace

TEST(CartesianGrid, ShearBoxLattice)
{
  // The paper's box at a coarse resolution: periodic x and z, walls in y.
  const CartesianGrid grid(MPI_COMM_WORLD,
                           {{10., 10., 5.}},
                           {{16, 16, 8}},
                           {{true, false, true}});
  EXPECT_EQ(grid.triangulation().n_global_active_cells(), 16u * 16u * 8u);
  EXPECT_EQ(grid.dof_handler().n_dofs(), 17u * 17u * 9u);
  EXPECT_DOUBLE_EQ(grid.spacing(0), 10. / 16.);
  EXPECT_DOUBLE_EQ(grid.lower_corner()[2], -2.5);
  check_lattice(grid);
  // Outside the walls there is nothing; across periodic faces there is.
  EXPECT_EQ(grid.dof_at({{0, -1, 0}}), invalid_dof_index);
  EXPECT_EQ(grid.dof_at({{0, 17, 0}}), invalid_dof_index);
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1)
    {
      EXPECT_EQ(grid.dof_at({{-1, 3, 2}}), grid.dof_at({{15, 3, 2}}));
      EXPECT_EQ(grid.dof_at({{18, 3, 9}}), grid.dof_at({{2, 3, 1}}));
      EXPECT_NE(grid.dof_at({{-1, 3, 2}}), invalid_dof_index);
    }
  // Periodicity constraints: exactly the copies at i = n or k = n.
  unsigned int n_constrained = 0;
  for (const auto dof : grid.locally_owned_dofs())
    n_constrained += grid.constraints().is_constrained(dof);
  const unsigned int total =
    dealii::Utilities::MPI::sum(n_constrained, MPI_COMM_WORLD);
  EXPECT_EQ(total, 17u * 17u * 9u - 16u * 17u * 8u);
}

TEST(CartesianGrid, OddCellCountsAndAllPeriodic)
{
  const CartesianGrid grid(MPI_COMM_WORLD,
                           {{3., 2., 1.}},
                           {{12, 10, 6}},
                           {{true, true, true}});
  EXPECT_EQ(grid.triangulation().n_global_active_cells(), 12u * 10u * 6u);
  check_lattice(grid);
}

TEST(CartesianGrid, ReferenceMeshBuildTime)
{
  // Measured, not asserted: the paper's 96x96x48 mesh with periodicity.
  dealii::Timer       timer;
  const CartesianGrid grid(MPI_COMM_WORLD,
                           {{10., 10., 5.}},
                           {{96, 96, 48}},
                           {{true, false, true}});
  timer.stop();
  EXPECT_EQ(grid.dof_handler().n_dofs(), 97u * 97u * 49u);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "96x96x48 grid with DoFs, constraints and lattice: "
              << timer.wall_time() << " s" << std::endl;
}
