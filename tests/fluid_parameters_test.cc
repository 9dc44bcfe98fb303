// Bad fluid input is refused with a message naming the entry and the
// allowed range, before anything is built.
#include <capsule/base/input_error.h>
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
  EXPECT_EQ(p.grid_arrangement, GridArrangement::staggered);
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
