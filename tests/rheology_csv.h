// The last row of a run's rheology.csv, which the rheology tests of every
// fluid discretization compare.
#ifndef capsule_tests_rheology_csv_h
#define capsule_tests_rheology_csv_h

#include <array>
#include <fstream>
#include <sstream>
#include <string>

namespace CapsuleTest
{
  /** t, the relative viscosity from the particle stress and from the
   * walls, N1, N2 of the last row of rheology.csv in @p folder. */
  inline std::array<double, 5>
  last_rheology_row(const std::string &folder)
  {
    std::ifstream in(folder + "/rheology.csv");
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
