// The projection step under MPI equals the serial one to solver tolerance:
// a perturbed shear flow run on all ranks and, for reference, on each rank
// alone.
#include <capsule/fluid/lattice/projection_stepper.h>

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

using namespace Capsule;

class ProjectionStepperMpi
  : public ::testing::TestWithParam<
      std::tuple<std::string, std::string, std::string>>
{};

TEST_P(ProjectionStepperMpi, ParallelEqualsSerial)
{
  FluidParameters p;
  p.pressure_solver         = std::get<0>(GetParam());
  p.viscous_solver          = std::get<1>(GetParam());
  p.pressure_preconditioner = std::get<2>(GetParam());
  p.extent             = {{2., 2., 1.}};
  p.n_cells            = {{16, 16, 8}};
  p.reynolds_number    = 1.;
  p.time_step          = 1e-3;
  p.pressure_tolerance = 1e-12;
  ProjectionStepper parallel(MPI_COMM_WORLD, p);
  ProjectionStepper serial(MPI_COMM_SELF, p);
  ASSERT_GT(parallel.grid().locally_owned_dofs().n_elements(), 0u);
  ASSERT_LT(parallel.grid().locally_owned_dofs().n_elements(),
            serial.grid().locally_owned_dofs().n_elements());
  // The imposed shear with a bump in v off the walls.
  const auto initial = [&](const std::array<double, 3> &x) {
    auto u = serial.imposed_velocity(x);
    if (std::abs(x[1]) < 1. - 1e-9)
      u[1] = 0.3 * std::sin(M_PI * x[0]) * std::cos(0.5 * M_PI * x[1]) *
             std::sin(2 * M_PI * x[2]);
    return u;
  };
  parallel.set_velocity(initial);
  serial.set_velocity(initial);
  for (unsigned int step = 0; step < 20; ++step)
    {
      parallel.step();
      serial.step();
    }
  const auto &u_parallel = parallel.velocity_field();
  const auto &u_serial   = serial.velocity_field();
  double      difference = 0, size = 0;
  for (unsigned int c = 0; c < 3; ++c)
    for (std::size_t n = 0; n < u_serial[c].size(); ++n)
      {
        difference = std::max(difference,
                              std::abs(u_parallel[c][n] - u_serial[c][n]));
        size       = std::max(size, std::abs(u_serial[c][n]));
      }
  EXPECT_LT(difference, 1e-9 * size);
  EXPECT_GT(size, 0.5);
}

INSTANTIATE_TEST_SUITE_P(
  AllSolvers,
  ProjectionStepperMpi,
  ::testing::Values(
    std::make_tuple("finite difference", "ADI", "AMG"),
    std::make_tuple("finite element", "ADI", "AMG"),
    std::make_tuple("finite element", "ADI", "FFT"),
    std::make_tuple("finite difference FFT", "ADI", "AMG"),
    std::make_tuple("finite difference", "implicit", "AMG"),
    std::make_tuple("finite element", "implicit", "AMG"),
    std::make_tuple("finite element", "implicit finite element", "AMG")));
