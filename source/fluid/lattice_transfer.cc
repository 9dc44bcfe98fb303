#include <capsule/fluid/lattice_transfer.h>

#include <deal.II/lac/affine_constraints.h>

namespace Capsule
{
  using namespace dealii;

  LatticeTransfer::LatticeTransfer(const CartesianGrid &grid,
                                   const LatticeLayout &layout)
    : communicator(grid.get_communicator())
  {
    std::vector<std::size_t> my_points;
    for (const auto dof : grid.locally_owned_dofs())
      {
        const auto ijk = layout.point(grid.lattice_index(dof));
        owned_point.push_back(layout.index(ijk[0], ijk[1], ijk[2]));
        if (!grid.constraints().is_constrained(dof))
          {
            owned_unconstrained.push_back(dof);
            my_points.push_back(owned_point.back());
          }
      }
    for (const auto &points :
         Utilities::MPI::all_gather(communicator, my_points))
      {
        offsets.push_back(gathered_point.size());
        counts.push_back(points.size());
        gathered_point.insert(gathered_point.end(),
                              points.begin(),
                              points.end());
      }
    send.resize(my_points.size());
    receive.resize(gathered_point.size());
  }



  void
  LatticeTransfer::to_dofs(const double                  *lattice,
                           TrilinosWrappers::MPI::Vector &vector) const
  {
    unsigned int n = 0;
    for (const auto dof : vector.locally_owned_elements())
      vector[dof] = lattice[owned_point[n++]];
    vector.compress(VectorOperation::insert);
  }



  void
  LatticeTransfer::to_lattice(const TrilinosWrappers::MPI::Vector &vector,
                              double                              *lattice)
  {
    for (unsigned int m = 0; m < owned_unconstrained.size(); ++m)
      send[m] = vector[owned_unconstrained[m]];
    MPI_Allgatherv(send.data(),
                   send.size(),
                   MPI_DOUBLE,
                   receive.data(),
                   counts.data(),
                   offsets.data(),
                   MPI_DOUBLE,
                   communicator);
    for (std::size_t m = 0; m < gathered_point.size(); ++m)
      lattice[gathered_point[m]] = receive[m];
  }
} // namespace Capsule
