// A capsule run in shear to its end and the last row of its rheology.csv,
// which the rheology tests of every fluid discretization compare.
#ifndef capsule_tests_rheology_run_h
#define capsule_tests_rheology_run_h

#include <capsule/simulation/front_tracking_simulation.h>

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace CapsuleTest
{
  /** Runs @p p (without VTU or fluid output) to its end time and returns
   * t, the relative viscosity from the particle stress and from the
   * walls, N1 and N2 of the last row of its rheology.csv. */
  inline std::array<double, 5>
  last_rheology_row(Capsule::RunParameters p)
  {
    std::filesystem::create_directories(p.output_folder);
    p.front_tracking.vtu_interval          = 0;
    p.front_tracking.fluid_output_interval = 0;
    Capsule::FrontTrackingSimulation simulation(p);
    std::ostringstream               log;
    EXPECT_EQ(simulation.run(log),
              Capsule::FrontTrackingSimulation::Outcome::finished)
      << log.str();
    std::ifstream in(p.output_folder + "/rheology.csv");
    std::string   line, last;
    while (std::getline(in, line))
      last = line;
    std::istringstream    fields(last);
    std::array<double, 5> v;
    for (double &x : v)
      {
        std::string field;
        std::getline(fields, field, ',');
        x = std::stod(field);
      }
    return v;
  }
} // namespace CapsuleTest

#endif
