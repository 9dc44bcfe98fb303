#ifndef capsule_fluid_lattice_adi_viscous_solve_h
#define capsule_fluid_lattice_adi_viscous_solve_h

#include <capsule/fluid/adi_viscous_step.h>
#include <capsule/fluid/lattice_slabs.h>
#include <capsule/fluid/lattice/viscous_solve.h>

namespace Capsule
{
  /**
   * `Viscous solver = ADI`: the sweeps z, y, x of AdiViscousStep, each rank
   * on its slabs of whole grid lines (z lines by j-slabs, then y and x lines
   * by k-slabs: both lie in a k-plane, so one exchange serves them). In the
   * delta form (the default) the sweeps act on u* - u^n, which vanishes on
   * the walls and in a steady state, so the steady state has no splitting
   * error; the velocity form is the paper's eq. 19.
   */
  class AdiViscousSolve : public ViscousSolve
  {
  public:
    AdiViscousSolve(const LatticeLayout &layout,
                    LatticeSlabs        &slabs,
                    bool                 delta_form);

    void
    set_material(double dt, const double *rho, const double *mu) override;

    bool
    needs_explicit_double_derivatives() const override;

    void
    apply(std::array<std::vector<double>, 3>       &u_star,
          const std::array<std::vector<double>, 3> &old) override;

  private:
    AdiViscousStep adi;
    LatticeSlabs  &slabs;
    const bool     delta_form;
  };
} // namespace Capsule

#endif
