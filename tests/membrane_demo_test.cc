// The membrane demonstration end to end: a linear map takes the sphere to a
// known ellipsoid, so its shape numbers are checked against exact values,
// and its files must be complete.
#include <capsule/simulation/membrane_demo.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scratch_folder.h"

using namespace Capsule;

namespace
{
  RunParameters
  demo_parameters(const std::string &map, const std::string &folder)
  {
    RunParameters p;
    p.output_folder             = CapsuleTest::scratch_folder(folder);
    p.membrane.icosphere_level  = 4;
    p.membrane.capillary_number = 0.5;
    p.deformation.map           = map;
    p.deformation.amplitudes    = {0., 0.2, 0.8};
    return p;
  }
} // namespace

TEST(MembraneDemo, SimpleShearGivesTheExactEllipsoid)
{
  const RunParameters p = demo_parameters("simple shear", "demo_shear");
  MembraneDemo        demo(p);
  std::ostringstream  log;
  demo.run(log);
  ASSERT_EQ(demo.results().size(), 3u);
  double last_energy = -1;
  for (const auto &row : demo.results())
    {
      const double a = row.amplitude;
      // Singular values of [[1, a], [0, 1]] and the left singular vector.
      const double s1 = std::sqrt((2 + a * a + a * std::sqrt(a * a + 4)) / 2);
      const double s2 = 1. / s1;
      EXPECT_NEAR(row.taylor_deformation, (s1 - s2) / (s1 + s2), 1e-3);
      if (a > 0)
        {
          EXPECT_NEAR(row.theta_over_pi, 0.5 * std::atan2(2., a) / M_PI, 1e-3);
        }
      EXPECT_NEAR(row.L / row.W, s1, 1e-3);
      EXPECT_NEAR(row.volume_ratio, 1., 1e-12); // det = 1, flat triangles
      EXPECT_GT(row.energy, last_energy);
      last_energy = row.energy;
    }
  EXPECT_NEAR(demo.results()[0].energy, 0., 1e-14);
  EXPECT_NEAR(demo.results()[0].tau_max, 0., 1e-10);
  // A sheared Neo-Hookean capsule is in tension along L, compression along B.
  EXPECT_GT(demo.results()[2].tau_max, 0.);
  EXPECT_LT(demo.results()[2].tau_min, 0.);
  EXPECT_EQ(demo.results()[0].compressive_area_fraction, 0.);

  std::ifstream csv(p.output_folder + "/deformation.csv");
  std::string   line;
  unsigned int  n_lines = 0;
  while (std::getline(csv, line))
    ++n_lines;
  EXPECT_EQ(n_lines, 4u);
  std::ifstream      pvd(p.output_folder + "/membrane.pvd");
  std::ostringstream collection;
  collection << pvd.rdbuf();
  for (const char *f : {"membrane_0000.vtu", "membrane_0002.vtu"})
    {
      EXPECT_NE(collection.str().find(f), std::string::npos);
      EXPECT_TRUE(std::filesystem::exists(p.output_folder + "/" + f));
    }
  for (const auto &entry : std::filesystem::directory_iterator(p.output_folder))
    EXPECT_NE(entry.path().extension(), ".partial") << entry.path();
}

TEST(MembraneDemo, PlanarExtensionGivesTanh)
{
  const RunParameters p = demo_parameters("planar extension", "demo_extension");
  MembraneDemo        demo(p);
  std::ostringstream  log;
  demo.run(log);
  for (const auto &row : demo.results())
    {
      EXPECT_NEAR(row.taylor_deformation, std::tanh(row.amplitude), 1e-3);
      if (row.amplitude > 0)
        {
          EXPECT_NEAR(row.theta_over_pi, 0., 1e-6);
        }
      EXPECT_NEAR(row.volume_ratio, 1., 1e-12);
    }
}
