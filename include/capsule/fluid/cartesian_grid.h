#ifndef capsule_fluid_cartesian_grid_h
#define capsule_fluid_cartesian_grid_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <array>
#include <memory>
#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class DoFHandler;
  template <typename number>
  class AffineConstraints;
  namespace parallel
  {
    namespace distributed
    {
      template <int dim, int spacedim>
      class Triangulation;
    }
  } // namespace parallel
} // namespace dealii

namespace Capsule
{
  /**
   * The Eulerian grid: a box [-L/2, L/2]^3 (per direction) as a
   * parallel::distributed::Triangulation<3>, built as a small coarse mesh
   * with periodicity added and then refined globally (building the fine
   * mesh directly and adding periodicity costs tens of seconds at
   * 96x96x48), with Q1 degrees of freedom on the vertices.
   *
   * The lattice index maps each locally relevant vertex DoF to integer
   * (i, j, k) with x = lower + (i, j, k) h and back. Line sweeps, stencils
   * and the kernel use it instead of point searches. On a periodic
   * direction the vertices i = 0 and i = n are distinct DoFs tied by the
   * periodicity constraints; dof_at() wraps indices onto [0, n) and
   * returns whichever of the two copies this rank holds, the unconstrained
   * one (index 0) first.
   *
   * Boundary ids: 0/1 the lower/upper x faces, 2/3 y, 4/5 z.
   */
  class CartesianGrid
  {
  public:
    CartesianGrid(MPI_Comm                           communicator,
                  const std::array<double, 3>       &extent,
                  const std::array<unsigned int, 3> &n_cells,
                  const std::array<bool, 3>         &periodic);

    ~CartesianGrid();

    const dealii::parallel::distributed::Triangulation<3, 3> &
    triangulation() const;

    const dealii::DoFHandler<3, 3> &
    dof_handler() const;

    /** Periodicity (and hanging-node) constraints of the velocity and
     * pressure space. */
    const dealii::AffineConstraints<double> &
    constraints() const;

    const dealii::IndexSet &
    locally_owned_dofs() const;

    const dealii::IndexSet &
    locally_relevant_dofs() const;

    MPI_Comm
    get_communicator() const;

    /** Grid spacing in direction @p d. */
    double
    spacing(unsigned int d) const;

    /** Number of cells in direction @p d. */
    unsigned int
    n_cells(unsigned int d) const;

    /** The lower corner of the box. */
    const std::array<double, 3> &
    lower_corner() const;

    bool
    is_periodic(unsigned int d) const;

    /** Lattice index (i, j, k) of a locally relevant DoF. */
    std::array<int, 3>
    lattice_index(dealii::types::global_dof_index dof) const;

    /**
     * The DoF at lattice point (i, j, k), periodic directions wrapped onto
     * [0, n); numbers::invalid_dof_index if the point is outside the box or
     * not locally relevant on this rank.
     */
    dealii::types::global_dof_index
    dof_at(std::array<int, 3> index) const;

  private:
    MPI_Comm                    communicator;
    std::array<double, 3>       lower;
    std::array<double, 3>       h;
    std::array<unsigned int, 3> cells;
    std::array<bool, 3>         periodic;

    std::unique_ptr<dealii::parallel::distributed::Triangulation<3, 3>> tria;
    std::unique_ptr<dealii::DoFHandler<3, 3>>                           dofs;
    std::unique_ptr<dealii::AffineConstraints<double>> periodicity;
    dealii::IndexSet                                   owned, relevant;

    /** (i, j, k) of every locally relevant DoF, by its index in
     * @p relevant. */
    std::vector<std::array<int, 3>> index_of_relevant;
    /** Dense map over the bounding box of the relevant lattice points. */
    std::array<int, 3>                           box_lower, box_size;
    std::vector<dealii::types::global_dof_index> dof_of_point;
  };
} // namespace Capsule

#endif
