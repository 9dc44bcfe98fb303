#ifndef capsule_fluid_lattice_transfer_h
#define capsule_fluid_lattice_transfer_h

#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/lattice_layout.h>

#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace Capsule
{
  /**
   * Moves fields between lattice arrays (the whole grid, on every rank) and
   * distributed Trilinos vectors on the grid's DoFs. The maps are built
   * once; to_lattice() is one MPI_Allgatherv of the owned, unconstrained
   * values, so every rank ends with the full field.
   */
  class LatticeTransfer
  {
  public:
    LatticeTransfer(const CartesianGrid &grid, const LatticeLayout &layout);

    /** Owned entries of @p vector from the lattice (periodic copies take
     * the value of point 0). */
    void
    to_dofs(const double                          *lattice,
            dealii::TrilinosWrappers::MPI::Vector &vector) const;

    /** The lattice from the owned, unconstrained entries of every rank. */
    void
    to_lattice(const dealii::TrilinosWrappers::MPI::Vector &vector,
               double                                      *lattice);

  private:
    MPI_Comm communicator;
    /** Lattice index of every owned DoF, in the order of the owned set. */
    std::vector<std::size_t> owned_point;
    /** Owned DoFs that are not periodic copies, and where every rank's such
     * values land in the lattice, in gather order. */
    std::vector<dealii::types::global_dof_index> owned_unconstrained;
    std::vector<std::size_t>                     gathered_point;
    std::vector<int>                             counts, offsets;
    std::vector<double>                          send, receive;
  };
} // namespace Capsule

#endif
