#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/fluid/discretization.h>
#include <capsule/fluid/staggered/staggered_stepper.h>

namespace Capsule
{
  namespace
  {
    /** 'Grid arrangement = staggered': StaggeredStepper. */
    class StaggeredDiscretization : public Discretization
    {
    public:
      std::string
      name() const override
      {
        return "staggered";
      }

      std::string
      description() const override
      {
        return "the paper's marker-and-cell grid, u, v, w on the x-, y-, "
               "z-faces of the cells and p at their centres; the projection "
               "is exact (div u = 0 to round-off) and each force and "
               "velocity component is spread and interpolated on its own "
               "faces. It needs 'Viscous solver = ADI' and 'ADI form = "
               "increment'; its cell-centred Poisson equation is solved by "
               "'Pressure solver = finite difference FFT' (FFT and cosine "
               "transforms, direct) or 'finite difference' (CG with ML AMG). "
               "With 'Flow regime = Stokes' it solves the MAC Stokes "
               "equations directly per x-z mode (x and z periodic).";
      }

      void
      check(const FluidParameters &p) const override
      {
        const std::array<bool, 3> periodic = p.periodic();
        if (p.stokes() && (!periodic[0] || periodic[1] || !periodic[2]))
          throw InputError(ParameterReader::entry_error(
            "Fluid",
            "Flow regime",
            "is 'Stokes', whose direct solve on the staggered grid needs x "
            "and z periodic and walls in y ('Imposed flow = simple shear' "
            "or 'channel', 'Periodic directions = auto' or 'x, z'); "
            "'Grid arrangement = adaptive' takes any walls."));
        const char *collocated = " (the other choices are the collocated "
                                 "grid's, kept for comparison there).";
        if (p.viscous_solver != ViscousSolver::adi)
          refuse("Viscous solver", p.viscous_solver.name(), "ADI", collocated);
        if (p.adi_form != AdiForm::increment)
          refuse("ADI form", p.adi_form.name(), "increment", collocated);
        if (p.pressure_solver == PressureSolver::finite_element)
          throw InputError(ParameterReader::entry_error(
            "Fluid",
            "Pressure solver",
            "is 'finite element'; 'Grid arrangement = staggered' needs "
            "'finite difference FFT' (direct) or 'finite difference' (CG "
            "with ML AMG) for its cell-centred pressure."));
      }

      bool
      solves_stokes() const override
      {
        return true;
      }

      std::unique_ptr<FluidSolver>
      create(MPI_Comm               communicator,
             const FluidParameters &parameters,
             unsigned int,
             dealii::TimerOutput *timer) const override
      {
        return std::make_unique<StaggeredStepper>(communicator,
                                                  parameters,
                                                  timer);
      }
    };

    CAPSULE_REGISTER_DISCRETIZATION(StaggeredDiscretization)
  } // namespace
} // namespace Capsule
