#include <capsule/fluid/finite_difference_projection.h>
#include <capsule/fluid/finite_element_projection.h>
#include <capsule/fluid/pressure_projection.h>

#include <cmath>
#include <stdexcept>

namespace Capsule
{
  std::unique_ptr<PressureProjection>
  PressureProjection::create(const Option<PressureSolver> &solver,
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
    throw std::logic_error("PressureProjection::create: no projection for <" +
                           solver.name() + ">.");
  }



  double
  PressureProjection::max_off_wall(const std::vector<double>        &values,
                                   const std::vector<unsigned char> &on_wall)
  {
    double max = 0;
    for (std::size_t p = 0; p < values.size(); ++p)
      if (!on_wall[p])
        max = std::max(max, std::abs(values[p]));
    return max;
  }
} // namespace Capsule
