#ifndef capsule_fluid_lattice_lattice_finite_element_viscous_h
#define capsule_fluid_lattice_lattice_finite_element_viscous_h

#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/finite_element_viscous_step.h>
#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/lattice_transfer.h>
#include <capsule/fluid/lattice/viscous_solve.h>

#include <deal.II/lac/trilinos_vector.h>

namespace Capsule
{
  /**
   * `Viscous solver = implicit finite element`: the Q1 operator of
   * FiniteElementViscousStep (the one meant for meshes with hanging nodes)
   * on the box's DoFs, fed from and back to the lattice arrays.
   */
  class LatticeFiniteElementViscous : public ViscousSolve
  {
  public:
    LatticeFiniteElementViscous(const CartesianGrid &grid,
                                const LatticeLayout &layout);

    void
    set_material(double dt, const double *rho, const double *mu) override;

    void
    apply(std::array<std::vector<double>, 3>       &u_star,
          const std::array<std::vector<double>, 3> &old) override;

  private:
    FiniteElementViscousStep              step;
    LatticeTransfer                       transfer;
    dealii::TrilinosWrappers::MPI::Vector dof_rho, dof_mu, dof_u;
  };
} // namespace Capsule

#endif
