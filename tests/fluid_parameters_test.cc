// Bad fluid input is refused with a message naming the entry and the
// allowed range, before anything is built.
#include <capsule/base/input_error.h>
#include <capsule/fluid/discretization.h>
#include <capsule/fluid/fluid_parameters.h>

#include <gtest/gtest.h>

#include <string>

using namespace Capsule;

namespace
{
  /** The error message of parsing @p body in subsection Fluid, or "". */
  std::string
  error_of(const std::string &body)
  {
    dealii::ParameterHandler prm;
    FluidParameters          p;
    p.add_parameters(prm);
    try
      {
        prm.parse_input_from_string("subsection Fluid\n" + body + "\nend\n");
        p.check();
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    catch (const dealii::ExceptionBase &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(FluidParameters, DefaultsAreValid)
{
  EXPECT_EQ(error_of(""), "");
}

TEST(FluidParameters, NonPositiveValuesAreRefused)
{
  for (const std::string entry :
       {"Viscosity", "Reynolds number", "Time step", "End time", "Shear rate"})
    {
      const std::string message = error_of("set " + entry + " = 0");
      EXPECT_NE(message.find(entry), std::string::npos) << message;
      EXPECT_NE(message.find("must be positive"), std::string::npos) << message;
    }
  const std::string negative = error_of("set Viscosity = -1");
  EXPECT_NE(negative.find("Viscosity"), std::string::npos) << negative;
}

TEST(FluidParameters, TooFewCellsAreRefused)
{
  const std::string message = error_of("set Cells = 96, 4, 48");
  EXPECT_NE(message.find("Cells"), std::string::npos) << message;
  EXPECT_NE(message.find("Integer range 8"), std::string::npos) << message;
}

TEST(FluidParameters, PeriodicityFollowsTheFlow)
{
  FluidParameters p;
  p.imposed_flow = "simple shear";
  EXPECT_EQ(p.periodic(), (std::array<bool, 3>{{true, false, true}}));
  p.imposed_flow = "planar extension";
  EXPECT_EQ(p.periodic(), (std::array<bool, 3>{{false, false, true}}));
  p.imposed_flow = "periodic box";
  EXPECT_EQ(p.periodic(), (std::array<bool, 3>{{true, true, true}}));
  p.reynolds_number = 0.1;
  p.viscosity       = 2.;
  p.shear_rate      = 4.;
  EXPECT_DOUBLE_EQ(p.density(), 0.05);
}

TEST(FluidParameters, PeriodicDirectionsFromTheFile)
{
  FluidParameters p;
  p.periodic_directions = "x";
  EXPECT_EQ(p.periodic(), (std::array<bool, 3>{{true, false, false}}));
  p.periodic_directions = "z, x";
  EXPECT_EQ(p.periodic(), (std::array<bool, 3>{{true, false, true}}));
  p.periodic_directions = "none";
  EXPECT_EQ(p.periodic(), (std::array<bool, 3>{{false, false, false}}));

  // y periodic contradicts the shear walls; a wrong name; FFT with walls
  // in z.
  std::string message = error_of("set Periodic directions = x, y, z");
  EXPECT_NE(message.find("Periodic directions"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot make y periodic"), std::string::npos)
    << message;
  message = error_of("set Periodic directions = x, w");
  EXPECT_NE(message.find("allowed: auto, none, or a list of x, y, z"),
            std::string::npos)
    << message;
  message = error_of("set Periodic directions = x\n"
                     "set Pressure solver = finite difference FFT");
  EXPECT_NE(message.find("Pressure solver"), std::string::npos) << message;
  EXPECT_NE(message.find("needs z periodic"), std::string::npos) << message;
  // Walls in x are served by cosine modes.
  EXPECT_EQ(error_of("set Imposed flow = planar extension\n"
                     "set Pressure solver = finite difference FFT"),
            "");
}

TEST(FluidParameters, FftPreconditionerOnlyForPeriodicFiniteElement)
{
  std::string message = error_of("set Pressure preconditioner = FFT");
  EXPECT_NE(message.find("Pressure preconditioner"), std::string::npos)
    << message;
  EXPECT_NE(message.find("serves 'Pressure solver = finite element'"),
            std::string::npos)
    << message;
  message = error_of("set Periodic directions = x\n"
                     "set Pressure solver = finite element\n"
                     "set Pressure preconditioner = FFT");
  EXPECT_NE(message.find("Pressure preconditioner"), std::string::npos)
    << message;
  EXPECT_NE(message.find("needs z periodic"), std::string::npos) << message;
  EXPECT_EQ(error_of("set Pressure solver = finite element\n"
                     "set Pressure preconditioner = FFT"),
            "");
}

TEST(FluidParameters, OptionsAreEnumsReadOnceFromTheirNames)
{
  // Every name of the pattern reads back to its own value, and a file's
  // entry arrives as the enum.
  for (const auto &[value, name] : option_names(PressureSolver{}))
    {
      const Option<PressureSolver> option(name);
      EXPECT_EQ(static_cast<PressureSolver>(option), value) << name;
      EXPECT_EQ(option.name(), name);
    }
  EXPECT_EQ(Option<PressureSolver>::selection(),
            "finite difference|finite difference FFT|finite element");

  dealii::ParameterHandler prm;
  FluidParameters          p;
  p.add_parameters(prm);
  prm.parse_input_from_string("subsection Fluid\n"
                              "  set Grid arrangement = staggered\n"
                              "  set Pressure solver = finite difference FFT\n"
                              "  set Imposed flow = planar extension\n"
                              "end\n");
  EXPECT_EQ(p.grid_arrangement, "staggered");
  EXPECT_EQ(p.pressure_solver, PressureSolver::finite_difference_fft);
  EXPECT_EQ(p.imposed_flow, ImposedFlow::planar_extension);
  EXPECT_EQ(p.viscous_solver, ViscousSolver::adi); // the default

  // A name set in code is checked as a file's would be.
  try
    {
      p.viscous_solver = "Crank-Nicolson";
      ADD_FAILURE() << "an unknown name was accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find(
                  "<Crank-Nicolson> is not one of: ADI|implicit|implicit "
                  "finite element"),
                std::string::npos)
        << e.what();
    }
  EXPECT_EQ(p.viscous_solver, ViscousSolver::adi);
}


TEST(FluidParameters, ArrangementsComeFromTheRegistry)
{
  EXPECT_EQ(Discretization::selection(), "adaptive|collocated|staggered");
  EXPECT_EQ(Discretization::named("staggered").name(), "staggered");
  EXPECT_TRUE(Discretization::named("staggered").solves_stokes());
  EXPECT_TRUE(Discretization::named("adaptive").solves_stokes());
  EXPECT_FALSE(Discretization::named("collocated").solves_stokes());
  EXPECT_TRUE(Discretization::named("adaptive").follows_membrane());
  try
    {
      Discretization::named("octree");
      ADD_FAILURE() << "an unregistered arrangement was accepted";
    }
  catch (const InputError &e)
    {
      const std::string text = e.what();
      EXPECT_NE(text.find("Grid arrangement"), std::string::npos) << text;
      EXPECT_NE(text.find("adaptive|collocated|staggered"), std::string::npos)
        << text;
    }
  // Each arrangement checks its own entries.
  EXPECT_NE(error_of("set Grid arrangement = staggered\n"
                     "set Viscous solver = implicit")
              .find("'Grid arrangement = staggered' needs 'ADI'"),
            std::string::npos);
  EXPECT_NE(error_of("set Grid arrangement = adaptive")
              .find("'Grid arrangement = adaptive' needs 'implicit finite "
                    "element'"),
            std::string::npos);
  EXPECT_NE(error_of("set Flow regime = Stokes\nset Grid arrangement = "
                     "collocated")
              .find("solved on 'Grid arrangement = adaptive' or 'staggered'"),
            std::string::npos);
  // Stokes on the adaptive mesh takes any walls, not the projection's
  // solver entries, and needs one wall.
  EXPECT_EQ(error_of("set Flow regime = Stokes\nset Grid arrangement = "
                     "adaptive\nset Imposed flow = planar extension"),
            "");
  EXPECT_NE(error_of("set Flow regime = Stokes\nset Grid arrangement = "
                     "adaptive\nset Imposed flow = periodic box")
              .find("needs a wall"),
            std::string::npos);
}

TEST(FluidParameters, AdaptiveEntriesInTheirSubsectionAndTheOldPlace)
{
  const auto read = [](const std::string &body) {
    dealii::ParameterHandler prm;
    FluidParameters          p;
    p.add_parameters(prm);
    prm.parse_input_from_string("subsection Fluid\n"
                                "  set Grid arrangement = adaptive\n" +
                                body + "end\n");
    return p;
  };
  const FluidParameters moved =
    read("  subsection Adaptive mesh\n    set Finest level = 3\n"
         "    set Band margin = 4\n  end\n");
  EXPECT_EQ(moved.finest_level, 3u);
  EXPECT_EQ(moved.band_margin, 4u);
  EXPECT_TRUE(moved.moved_entries.empty());
  EXPECT_EQ(moved.finest_cells()[0], 32u * 8u);

  const FluidParameters old =
    read("  set Finest level = 3\n  set Band margin = 4\n");
  EXPECT_EQ(old.finest_level, 3u);
  EXPECT_EQ(old.band_margin, 4u);
  ASSERT_EQ(old.moved_entries.size(), 2u);
  EXPECT_NE(old.moved_entries[0].find("'Fluid/Adaptive mesh/Finest level'"),
            std::string::npos)
    << old.moved_entries[0];
}
