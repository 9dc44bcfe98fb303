// Times the fluid step on the paper's box (10 x 10 x 5, simple shear,
// Re = 0.1, dt = 5e-4) with a steady radial body force on a shell r ~ 1,
// which stands in for an inflated capsule so that every pressure solve has
// work to do. Prints one line per run: grid, solvers, ranks, set-up time,
// wall time per step with its breakdown, mean pressure CG iterations.
//
//   fluid_benchmark NX NY NZ "finite difference|finite element" ADI|implicit
//   STEPS
#include <capsule/fluid/lattice/projection_stepper.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <iomanip>
#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 7 && argc != 8)
    {
      std::cerr << "usage: fluid_benchmark NX NY NZ PRESSURE VISCOUS STEPS "
                   "[PRECONDITIONER]\n";
      return 2;
    }
  Capsule::FluidParameters p;
  p.n_cells                 = {{unsigned(std::stoi(argv[1])),
                                unsigned(std::stoi(argv[2])),
                                unsigned(std::stoi(argv[3]))}};
  p.pressure_solver         = argv[4];
  p.viscous_solver          = argv[5];
  const unsigned int steps  = std::stoi(argv[6]);
  p.pressure_preconditioner = argc == 8 ? argv[7] : "AMG";
  p.reynolds_number         = 0.1;
  p.time_step               = 5e-4;

  dealii::Timer              setup;
  Capsule::ProjectionStepper fluid(MPI_COMM_WORLD, p);
  const auto                &l     = fluid.layout();
  auto                      &force = fluid.reset_force();
  for (unsigned int k = 0; k < l.n_points(2); ++k)
    for (unsigned int j = 0; j < l.n_points(1); ++j)
      for (unsigned int i = 0; i < l.n_points(0); ++i)
        {
          const auto   x = fluid.position(i, j, k);
          const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
          const double g =
            r > 0 ? 10. * std::exp(-std::pow((r - 1.) / 0.2, 2)) / r : 0.;
          for (unsigned int c = 0; c < 3; ++c)
            force[c][l.index(i, j, k)] = -g * x[c];
        }
  setup.stop();
  fluid.step(); // warm-up: first solves, caches
  fluid.timer().reset();

  dealii::Timer timer;
  unsigned int  iterations = 0;
  for (unsigned int s = 0; s < steps; ++s)
    iterations += fluid.step().pressure_iterations;
  timer.stop();

  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      const auto n_ranks =
        dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      const auto times =
        fluid.timer().get_summary_data(dealii::TimerOutput::total_wall_time);
      std::cout << std::fixed << std::setprecision(4) << "| " << argv[1] << "x"
                << argv[2] << "x" << argv[3] << " | " << argv[4]
                << (p.pressure_preconditioner ==
                        Capsule::PressurePreconditioner::fft ?
                      " (FFT precond.)" :
                      "")
                << " | " << argv[5] << " | " << n_ranks << " | "
                << setup.wall_time() << " | " << timer.wall_time() / steps;
      for (const char *section : {"predictor (explicit terms)",
                                  "viscous (implicit part)",
                                  "pressure and correction"})
        std::cout << " | " << times.at(section) / steps;
      std::cout << " | " << std::setprecision(1) << double(iterations) / steps
                << " |" << std::endl;
    }
  return 0;
}
