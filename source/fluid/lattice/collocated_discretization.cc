#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/fluid/discretization.h>
#include <capsule/fluid/lattice/projection_stepper.h>

namespace Capsule
{
  namespace
  {
    /** 'Grid arrangement = collocated': ProjectionStepper. */
    class CollocatedDiscretization : public Discretization
    {
    public:
      std::string
      name() const override
      {
        return "collocated";
      }

      std::string
      description() const override
      {
        return "velocity and pressure on the grid vertices (an approximate "
               "projection: a small divergence remains, see max |div u| in "
               "the log); every viscous and pressure solver.";
      }

      void
      check(const FluidParameters &p) const override
      {
        if (p.pressure_solver == PressureSolver::finite_difference_fft &&
            !p.periodic()[2])
          throw InputError(ParameterReader::entry_error(
            "Fluid",
            "Pressure solver",
            "'finite difference FFT' needs z periodic ('Periodic "
            "directions'); use 'finite difference' or 'finite element'."));
      }

      std::unique_ptr<FluidSolver>
      create(MPI_Comm               communicator,
             const FluidParameters &parameters,
             unsigned int,
             dealii::TimerOutput *timer) const override
      {
        return std::make_unique<ProjectionStepper>(communicator,
                                                   parameters,
                                                   timer);
      }
    };

    CAPSULE_REGISTER_DISCRETIZATION(CollocatedDiscretization)
  } // namespace
} // namespace Capsule
