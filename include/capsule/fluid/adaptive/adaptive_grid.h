#ifndef capsule_fluid_adaptive_adaptive_grid_h
#define capsule_fluid_adaptive_adaptive_grid_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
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
   * The box [-L/2, L/2]^3 as a distributed p4est mesh that follows the
   * membrane: coarse cells (level 0) away from it, the finest level
   * finest_level() in a band around it, graded 2:1 across faces, edges and
   * vertices between the two, with Q1 degrees of freedom and their
   * hanging-node and periodicity constraints.
   *
   * The band of a membrane node is its kernel stencil (2 half_width
   * finest-lattice vertices per direction, as MarkerCoupling places them)
   * widened by the margin on each side: the node may move margin finest
   * cells before needs_adapting() asks for a re-mesh, and until then every
   * stencil vertex is a vertex of finest cells only, so never a hanging
   * node. first_unresolved_node() checks exactly that.
   *
   * Finest-level vertices are indexed by their integer coordinates at the
   * finest spacing (wrapped onto [0, n) where periodic), rebuilt with every
   * re-mesh, so that the coupling needs no point search. Each rank indexes
   * only its locally relevant vertices: no rank holds a global field, and
   * p4est repartitions the cells after every re-mesh.
   */
  class AdaptiveGrid
  {
  public:
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    /** @p coarse_cells per direction (at least 2 where periodic) of size
     * extent / coarse_cells; the finest cells are 2^finest_level times
     * smaller. With @p multigrid_levels the mesh keeps its level hierarchy
     * and DoFs on every level, for geometric multigrid
     * (benchmarks/pressure_multigrid.cc). Throws std::invalid_argument for
     * inconsistent input. */
    AdaptiveGrid(MPI_Comm                           communicator,
                 const std::array<double, 3>       &extent,
                 const std::array<unsigned int, 3> &coarse_cells,
                 const std::array<bool, 3>         &periodic,
                 unsigned int                       finest_level,
                 unsigned int                       half_width,
                 unsigned int                       margin,
                 bool                               multigrid_levels = false);

    ~AdaptiveGrid();

    /**
     * Refines the band around @p positions to the finest level and
     * coarsens elsewhere (one level per pass, until nothing changes),
     * repartitions, and rebuilds the DoFs, constraints and finest-vertex
     * index. @p fields (ghosted vectors on the current DoFs) are carried
     * through every pass by SolutionTransfer and come back ghosted on the
     * new DoFs. Collective; @p positions must be the same on every rank.
     * Throws std::runtime_error naming the node if a kernel support is not
     * on the finest level afterwards (a node at a wall).
     */
    void
    adapt(const Eigen::Matrix3Xd      &positions,
          const std::vector<Vector *> &fields = {});

    /** Writes the mesh and @p fields (ghosted, on the current DoFs) to
     * @p filename and the files p4est puts beside it (@p filename
     * _fixed.data and .info); collective. */
    void
    save(const std::string                 &filename,
         const std::vector<const Vector *> &fields) const;

    /** Replaces the mesh by the one save() wrote to @p filename (the same
     * coarse cells; any number of ranks) and @p fields by its fields,
     * ghosted on the new DoFs; @p positions: those of the last adapt()
     * before the save. Collective; throws std::runtime_error if the mesh
     * does not resolve their kernel supports. */
    void
    load(const std::string           &filename,
         const Eigen::Matrix3Xd      &positions,
         const std::vector<Vector *> &fields);

    /** The positions of the last adapt() (or load()), from which
     * needs_adapting() measures. */
    const Eigen::Matrix3Xd &
    adapted_positions() const;

    /** Whether a node has moved more than the margin (in finest cells,
     * along any direction) since the last adapt(). */
    bool
    needs_adapting(const Eigen::Matrix3Xd &positions) const;

    /** The lowest index of a node whose kernel stencil touches a cell
     * coarser than the finest level or reaches a wall, or -1 if there is
     * none. Collective. */
    int
    first_unresolved_node(const Eigen::Matrix3Xd &positions) const;

    /** The DoF of the finest-lattice vertex @p index (wrapped where
     * periodic) if it is a locally relevant vertex of a finest-level cell,
     * numbers::invalid_dof_index otherwise. */
    dealii::types::global_dof_index
    finest_dof(std::array<int, 3> index) const;

    const dealii::parallel::distributed::Triangulation<3, 3> &
    triangulation() const;

    const dealii::DoFHandler<3, 3> &
    dof_handler() const;

    /** Hanging-node and periodicity constraints. */
    const dealii::AffineConstraints<double> &
    constraints() const;

    const dealii::IndexSet &
    locally_owned_dofs() const;

    const dealii::IndexSet &
    locally_relevant_dofs() const;

    /** A ghosted vector on the current DoFs. */
    void
    initialize(Vector &vector) const;

    unsigned int
    finest_level() const;

    /** The box's lower corner: finest-lattice vertex (0, 0, 0). */
    const std::array<double, 3> &
    lower_corner() const;

    /** Cell size at the finest level in direction @p d. */
    double
    finest_spacing(unsigned int d) const;

    /** "cells per rank: n0, n1, ..." (collective). */
    std::string
    partition_summary() const;

  private:
    /** Per node: the closed range of finest-lattice coordinates of its
     * stencil, widened by @p widen on each side. */
    void
    node_boxes(const Eigen::Matrix3Xd                         &positions,
               int                                             widen,
               std::vector<std::array<std::array<int, 2>, 3>> &boxes) const;

    /** For every locally owned active cell (by active_cell_index), the
     * lowest index of the @p boxes its closure meets, -1 if none. */
    std::vector<int>
    first_box_meeting(
      const std::vector<std::array<std::array<int, 2>, 3>> &boxes) const;

    /** The coarse cells and their periodicity on the empty #tria. */
    void
    make_coarse_mesh();

    /** DoFs, constraints and the finest-vertex index of the current mesh. */
    void
    setup_dofs();

    static std::uint64_t
    key(const std::array<int, 3> &index);

    MPI_Comm                    communicator;
    std::array<double, 3>       lower;
    std::array<unsigned int, 3> coarse;
    std::array<bool, 3>         periodic;
    /** Finest cells per direction, and the finest cells per coarse cell. */
    std::array<int, 3>    n_finest;
    const unsigned int    level;
    const int             cells_per_coarse;
    std::array<double, 3> h_finest;
    const int             half_width, margin;
    const bool            multigrid_levels;

    std::unique_ptr<dealii::parallel::distributed::Triangulation<3, 3>> tria;
    std::unique_ptr<dealii::DoFHandler<3, 3>>                           dofs;
    std::unique_ptr<dealii::AffineConstraints<double>> constraint_set;
    dealii::IndexSet                                   owned, relevant;
    std::unordered_map<std::uint64_t, dealii::types::global_dof_index>
                     finest_vertices;
    Eigen::Matrix3Xd reference_positions;
  };
} // namespace Capsule

#endif
