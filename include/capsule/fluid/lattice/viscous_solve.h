#ifndef capsule_fluid_lattice_viscous_solve_h
#define capsule_fluid_lattice_viscous_solve_h

#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/fluid_parameters.h>
#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/lattice_slabs.h>

#include <array>
#include <memory>
#include <vector>

namespace Capsule
{
  /**
   * The implicit half of the viscous term in the lattice projection step
   * (ProjectionStepper, paper eq. 19): from the predicted velocity u****
   * to u*. One implementation per `Viscous solver`, chosen once by
   * create(), so the step has no branch on the option. A failed solve
   * throws dealii::ExceptionBase.
   */
  class ViscousSolve
  {
  public:
    virtual ~ViscousSolve() = default;

    /** The solver of `Viscous solver` (and `ADI form`) in @p parameters. */
    static std::unique_ptr<ViscousSolve>
    create(const FluidParameters &parameters,
           const CartesianGrid   &grid,
           const LatticeLayout   &layout,
           LatticeSlabs          &slabs);

    /** Rebuilds what depends on the time step and on the lattice fields
     * @p rho and @p mu (kept by pointer until the next call). */
    virtual void
    set_material(double dt, const double *rho, const double *mu) = 0;

    /** Whether the predictor must also evaluate the double derivatives at
     * t^n (the ADI's delta form sweeps the increment u* - u^n). */
    virtual bool
    needs_explicit_double_derivatives() const;

    /** u_star: in u****, out u*; @p old is u^n. Lattice arrays, whole on
     * every rank before and after. */
    virtual void
    apply(std::array<std::vector<double>, 3>       &u_star,
          const std::array<std::vector<double>, 3> &old) = 0;
  };
} // namespace Capsule

#endif
