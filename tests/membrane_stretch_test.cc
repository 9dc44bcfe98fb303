// The tweezers stretch end to end on a NH sphere with bending at fixed
// volume: the stretch grows and the waist
// narrows with the force, the volume holds, the sphere stays symmetric
// about the load axis, and a relaxation cut short fails keeping the rows
// before it.
#include <capsule/simulation/membrane_stretch.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scratch_folder.h"

using namespace Capsule;

namespace
{
  RunParameters
  stretch_parameters(const std::string &folder)
  {
    RunParameters p;
    p.problem                   = ProblemType::membrane_stretch;
    p.output_folder             = CapsuleTest::scratch_folder(folder);
    p.membrane.icosphere_level  = 3;
    p.membrane.capillary_number = 0.5; // G_s = 2: the results must not care
    p.stretch.forces            = {0., 0.5, 1.5};
    // Without bending the squeezed waist wrinkles at the mesh scale (the
    // shape loses its symmetry about the load axis by 3% at F = 1.5).
    p.membrane.bending_modulus = 0.01;
    p.membrane.bending_model   = "juelicher";
    return p;
  }

  unsigned int
  lines(const std::string &file)
  {
    std::ifstream in(file);
    std::string   line;
    unsigned int  n = 0;
    while (std::getline(in, line))
      ++n;
    return n;
  }
} // namespace

TEST(MembraneStretch, SphereStretchesAtFixedVolume)
{
  const RunParameters p = stretch_parameters("stretch_sphere");
  MembraneStretch     stretch(p);
  std::ostringstream  log;
  ASSERT_EQ(stretch.run(log), RunOutcome::finished) << log.str();
  const auto &rows = stretch.results();
  ASSERT_EQ(rows.size(), 3u);
  // The discrete sphere is nearly a bending equilibrium.
  EXPECT_NEAR(rows[0].axial, 2., 1e-3);
  for (unsigned int n = 0; n < rows.size(); ++n)
    {
      EXPECT_LT(rows[n].residual, p.stretch.tolerance);
      EXPECT_NEAR(rows[n].volume_ratio, 1., 1e-10);
      // The icosphere is symmetric about the x axis up to its mesh: the
      // waist in y and z agree to 5e-4 (measured).
      EXPECT_NEAR(rows[n].transverse / rows[n].thickness, 1., 2e-3);
      if (n > 0)
        {
          EXPECT_GT(rows[n].axial, rows[n - 1].axial + 0.05);
          EXPECT_LT(rows[n].transverse, rows[n - 1].transverse - 0.02);
          EXPECT_GT(rows[n].area_ratio, rows[n - 1].area_ratio);
        }
    }
  EXPECT_EQ(lines(p.output_folder + "/stretch.csv"), 4u);
  EXPECT_TRUE(std::filesystem::exists(p.output_folder + "/stretch.pvd"));
  EXPECT_TRUE(std::filesystem::exists(p.output_folder + "/stretch_0002.vtu"));
}

TEST(MembraneStretch, ModulusOnlyScalesTheForce)
{
  // Forces are in units of G_s R: two capillary numbers, the same shapes.
  RunParameters a             = stretch_parameters("stretch_ca_a");
  RunParameters b             = stretch_parameters("stretch_ca_b");
  b.membrane.capillary_number = 0.1;
  a.write_vtu = b.write_vtu = false;
  MembraneStretch    sa(a), sb(b);
  std::ostringstream log;
  ASSERT_EQ(sa.run(log), RunOutcome::finished);
  ASSERT_EQ(sb.run(log), RunOutcome::finished);
  for (unsigned int n = 0; n < 3; ++n)
    EXPECT_NEAR(sa.results()[n].axial, sb.results()[n].axial, 1e-5);
}

TEST(MembraneStretch, RelaxationCutShortFailsAndKeepsTheRowsBefore)
{
  RunParameters p          = stretch_parameters("stretch_short");
  p.stretch.max_iterations = 20;
  p.write_vtu              = false;
  MembraneStretch    stretch(p);
  std::ostringstream log;
  EXPECT_EQ(stretch.run(log), RunOutcome::failed);
  EXPECT_NE(log.str().find("'Maximum iterations' = 20"), std::string::npos)
    << log.str();
  EXPECT_TRUE(stretch.results().empty()) << log.str();
  EXPECT_EQ(lines(p.output_folder + "/stretch.csv"), 1u); // the header
}
