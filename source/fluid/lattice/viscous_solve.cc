#include <capsule/fluid/lattice/adi_viscous_solve.h>
#include <capsule/fluid/lattice/implicit_viscous_step.h>
#include <capsule/fluid/lattice/lattice_finite_element_viscous.h>
#include <capsule/fluid/lattice/viscous_solve.h>

#include <stdexcept>

namespace Capsule
{
  std::unique_ptr<ViscousSolve>
  ViscousSolve::create(const FluidParameters &parameters,
                       const CartesianGrid   &grid,
                       const LatticeLayout   &layout,
                       LatticeSlabs          &slabs)
  {
    switch (parameters.viscous_solver)
      {
        case ViscousSolver::adi:
          return std::make_unique<AdiViscousSolve>(
            layout, slabs, parameters.adi_form == AdiForm::increment);
        case ViscousSolver::implicit:
          return std::make_unique<ImplicitViscousStep>(grid, layout);
        case ViscousSolver::implicit_finite_element:
          return std::make_unique<LatticeFiniteElementViscous>(grid, layout);
      }
    throw std::logic_error("ViscousSolve::create: <" +
                           parameters.viscous_solver.name() +
                           "> is not a solver");
  }



  bool
  ViscousSolve::needs_explicit_double_derivatives() const
  {
    return false;
  }
} // namespace Capsule
