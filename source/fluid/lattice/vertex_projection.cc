#include <capsule/fluid/lattice/finite_difference_projection.h>
#include <capsule/fluid/lattice/finite_element_projection.h>
#include <capsule/fluid/lattice/vertex_projection.h>

#include <stdexcept>

namespace Capsule
{
  std::unique_ptr<PressureProjection>
  make_vertex_projection(const Option<PressureSolver> &solver,
                         const CartesianGrid          &grid,
                         const LatticeLayout          &layout,
                         const double                  relative_tolerance,
                         const bool                    fft_preconditioner)
  {
    switch (solver)
      {
        case PressureSolver::finite_difference:
        case PressureSolver::finite_difference_fft:
          return std::make_unique<FiniteDifferenceProjection>(
            grid,
            layout,
            relative_tolerance,
            solver == PressureSolver::finite_difference_fft);
        case PressureSolver::finite_element:
          return std::make_unique<FiniteElementProjection>(grid,
                                                           layout,
                                                           relative_tolerance,
                                                           fft_preconditioner);
      }
    throw std::logic_error("make_vertex_projection: no projection for <" +
                           solver.name() + ">.");
  }
} // namespace Capsule
