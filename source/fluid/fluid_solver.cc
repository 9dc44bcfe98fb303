#include <capsule/fluid/fluid_solver.h>
#include <capsule/fluid/projection_stepper.h>

namespace Capsule
{
  std::unique_ptr<FluidSolver>
  FluidSolver::create(MPI_Comm communicator, const FluidParameters &parameters)
  {
    return std::make_unique<ProjectionStepper>(communicator, parameters);
  }



  void
  FluidSolver::refine(const Eigen::Matrix3Xd &)
  {}
} // namespace Capsule
