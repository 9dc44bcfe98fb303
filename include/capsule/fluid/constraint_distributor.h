#ifndef capsule_fluid_constraint_distributor_h
#define capsule_fluid_constraint_distributor_h

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <vector>

class Epetra_Import;
class Epetra_Vector;

namespace Capsule
{
  /**
   * AffineConstraints::distribute() for Trilinos vectors of one layout,
   * with what it needs made once per mesh: the owned constrained rows, the
   * local indices of their entries and the import of the few entries
   * another rank owns. deal.II 9.4's distribute() builds a ghosted vector,
   * its Epetra map, directory and import on every call: on two ranks at
   * a/Delta = 19.2 that was a fifth of the time step (doc/adaptive.md).
   */
  class ConstraintDistributor
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    ConstraintDistributor();

    ~ConstraintDistributor();

    /** For vectors laid out as @p layout (owned elements, no ghosts);
     * @p constraints must be closed and hold the lines of the owned DoFs.
     * Collective. */
    void
    reinit(const dealii::AffineConstraints<double> &constraints,
           const Vector                            &layout);

    /** Sets the owned constrained entries of @p vector from its
     * unconstrained ones, as AffineConstraints::distribute(). Collective
     * (one ghost import). */
    void
    distribute(Vector &vector) const;

  private:
    /** Per owned constrained row: its local index and inhomogeneity, and
     * its entries in [row_start[r], row_start[r + 1]). An entry's column
     * below n_owned is a local index of the vector, above it one of
     * ghosts (column - n_owned). */
    std::vector<int>          rows;
    std::vector<double>       inhomogeneities;
    std::vector<unsigned int> row_start;
    std::vector<unsigned int> columns;
    std::vector<double>       weights;
    unsigned int              n_owned = 0;
    /** The entries other ranks own, and their import. */
    std::unique_ptr<Epetra_Vector> ghosts;
    std::unique_ptr<Epetra_Import> import;
  };
} // namespace Capsule

#endif
