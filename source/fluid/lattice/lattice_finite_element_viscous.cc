#include <capsule/fluid/lattice/lattice_finite_element_viscous.h>

#include <set>

namespace Capsule
{
  namespace
  {
    /** The boundary ids of the walls: both faces of each direction that
     * is not periodic. */
    std::set<dealii::types::boundary_id>
    walls(const CartesianGrid &grid)
    {
      std::set<dealii::types::boundary_id> ids;
      for (unsigned int d = 0; d < 3; ++d)
        if (!grid.is_periodic(d))
          ids.insert({dealii::types::boundary_id(2 * d),
                      dealii::types::boundary_id(2 * d + 1)});
      return ids;
    }
  } // namespace



  LatticeFiniteElementViscous::LatticeFiniteElementViscous(
    const CartesianGrid &grid,
    const LatticeLayout &layout)
    : step(grid.dof_handler(),
           grid.constraints(),
           walls(grid),
           grid.get_communicator())
    , transfer(grid, layout)
  {
    for (auto *v : {&dof_rho, &dof_mu, &dof_u})
      v->reinit(grid.locally_owned_dofs(), grid.get_communicator());
  }



  void
  LatticeFiniteElementViscous::set_material(const double  dt,
                                            const double *rho,
                                            const double *mu)
  {
    transfer.to_dofs(rho, dof_rho);
    transfer.to_dofs(mu, dof_mu);
    step.assemble(dt, dof_rho, dof_mu);
  }



  void
  LatticeFiniteElementViscous::apply(std::array<std::vector<double>, 3> &u_star,
                                     const std::array<std::vector<double>, 3> &)
  {
    for (unsigned int c = 0; c < 3; ++c)
      {
        transfer.to_dofs(u_star[c].data(), dof_u);
        step.apply(c, dof_u);
        transfer.to_lattice(dof_u, u_star[c].data());
      }
  }
} // namespace Capsule
