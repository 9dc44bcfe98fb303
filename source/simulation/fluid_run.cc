#include <capsule/base/atomic_output_file.h>
#include <capsule/fluid/discretization.h>
#include <capsule/fluid/fluid_solver.h>
#include <capsule/simulation/fluid_run.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace Capsule
{
  FluidRun::FluidRun(const RunParameters &parameters)
    : parameters(parameters)
  {}



  RunOutcome
  FluidRun::run(std::ostream &log)
  {
    const FluidParameters &p = parameters.fluid;
    const bool             root =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    dealii::Timer setup;
    // RunParameters::check() leaves only the fixed lattices to a run
    // without a capsule (no kernel: no band to resolve).
    const std::unique_ptr<FluidSolver> solver =
      Discretization::named(p.grid_arrangement)
        .create(MPI_COMM_WORLD, p, 0, nullptr);
    FluidSolver &fluid = *solver;
    log << "Fluid: " << p.n_cells[0] << " x " << p.n_cells[1] << " x "
        << p.n_cells[2] << " cells (" << p.grid_arrangement << "), "
        << p.imposed_flow << ", ";
    if (p.stokes())
      {
        const std::string iterations = fluid.stokes_iterations(false);
        log << "Stokes flow ("
            << (iterations.empty() ? "direct solve" : iterations.c_str())
            << " per step), dt " << p.time_step;
      }
    else
      log << "Re " << p.reynolds_number << ", rho " << p.density() << ", dt "
          << p.time_step << " (convective limit "
          << fluid.convective_time_step_limit() << "), pressure "
          << p.pressure_solver << " (tolerance " << p.pressure_tolerance
          << "), viscous " << p.viscous_solver;
    log << "; set-up " << setup.wall_time() << " s\n";

    const unsigned int n_steps =
      static_cast<unsigned int>(std::ceil(p.end_time / p.time_step - 1e-9));
    std::ostringstream csv;
    csv << "step,t,pressure_iterations,pressure_residual,max_divergence,"
           "kinetic_energy,max_speed\n"
        << std::setprecision(10);

    const auto write_csv = [&]() {
      if (!root)
        return;
      AtomicOutputFile file(parameters.output_folder + "/fluid.csv");
      file.stream() << csv.str();
      file.commit();
    };

    dealii::Timer clock;
    RunOutcome    outcome = RunOutcome::finished;
    for (unsigned int step = 1; step <= n_steps; ++step)
      {
        const auto report          = fluid.step();
        const auto [energy, speed] = fluid.flow_statistics(p);
        const bool blown_up        = !std::isfinite(energy) ||
                              speed > 1e3 * (1. + p.shear_rate * p.extent[1]);
        if (step % parameters.log_every == 0 || step == n_steps || blown_up)
          {
            const double divergence = fluid.max_divergence();
            csv << step << ',' << fluid.time() << ','
                << report.pressure_iterations << ',' << report.pressure_residual
                << ',' << divergence << ',' << energy << ',' << speed << '\n';
            const double per_step = clock.wall_time() / step;
            char         line[200];
            std::snprintf(line,
                          sizeof(line),
                          "step %6u  t %9.4f  CG %3u  residual %.2e  "
                          "div %.2e  |u|max %.4f  %.4f s/step  %.0f s left\n",
                          step,
                          fluid.time(),
                          report.pressure_iterations,
                          report.pressure_residual,
                          divergence,
                          speed,
                          per_step,
                          per_step * (n_steps - step));
            log << line << std::flush;
          }
        if (blown_up)
          {
            log << "The run blew up at step " << step
                << " (t = " << fluid.time() << "): max speed " << speed
                << ". Try a smaller time step. Output so far is in "
                << parameters.output_folder << "/.\n";
            outcome = RunOutcome::failed;
            break;
          }
      }
    write_csv();

    if (root)
      {
        // u(y) on the grid line nearest x = z = 0.
        AtomicOutputFile file(parameters.output_folder + "/profile.csv");
        file.stream() << "y,u_x,u_y,u_z\n" << std::setprecision(10);
        for (const auto &row : fluid.centre_line_profile())
          file.stream() << row[0] << ',' << row[1] << ',' << row[2] << ','
                        << row[3] << '\n';
        file.commit();
      }
    fluid.timer().print_summary();
    return outcome;
  }
} // namespace Capsule
