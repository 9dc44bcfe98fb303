#include <capsule/base/input_error.h>
#include <capsule/fluid/cartesian_grid.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/affine_constraints.h>

#include <cmath>

namespace Capsule
{
  using namespace dealii;

  namespace
  {
    /**
     * The number of global refinements r such that every direction keeps at
     * least 2 coarse cells (periodicity between a cell and itself is not
     * supported) and n_d is divisible by 2^r.
     */
    unsigned int
    refinement_levels(const std::array<unsigned int, 3> &n)
    {
      unsigned int r = 0;
      while (true)
        {
          const unsigned int f  = 1u << (r + 1);
          bool               ok = true;
          for (const unsigned int nd : n)
            ok = ok && nd % f == 0 && nd / f >= 2;
          if (!ok)
            return r;
          ++r;
        }
    }
  } // namespace



  CartesianGrid::CartesianGrid(MPI_Comm                           communicator,
                               const std::array<double, 3>       &extent,
                               const std::array<unsigned int, 3> &n_cells,
                               const std::array<bool, 3>         &periodic)
    : communicator(communicator)
    , cells(n_cells)
    , periodic(periodic)
  {
    for (unsigned int d = 0; d < 3; ++d)
      {
        AssertThrow(extent[d] > 0,
                    ExcMessage("CartesianGrid: the box extent must be "
                               "positive in every direction."));
        AssertThrow(n_cells[d] >= 2,
                    ExcMessage("CartesianGrid: at least 2 cells per "
                               "direction."));
        lower[d] = -0.5 * extent[d];
        h[d]     = extent[d] / n_cells[d];
      }

    const unsigned int        r = refinement_levels(n_cells);
    std::vector<unsigned int> coarse(3);
    for (unsigned int d = 0; d < 3; ++d)
      coarse[d] = n_cells[d] >> r;

    tria =
      std::make_unique<parallel::distributed::Triangulation<3>>(communicator);
    GridGenerator::subdivided_hyper_rectangle(
      *tria,
      coarse,
      Point<3>(lower[0], lower[1], lower[2]),
      Point<3>(-lower[0], -lower[1], -lower[2]),
      /*colorize=*/true);
    std::vector<GridTools::PeriodicFacePair<
      typename parallel::distributed::Triangulation<3>::cell_iterator>>
      pairs;
    for (unsigned int d = 0; d < 3; ++d)
      if (periodic[d])
        GridTools::collect_periodic_faces(*tria, 2 * d, 2 * d + 1, d, pairs);
    if (!pairs.empty())
      tria->add_periodicity(pairs);
    tria->refine_global(r);

    static const FE_Q<3> fe(1);
    dofs = std::make_unique<DoFHandler<3>>(*tria);
    dofs->distribute_dofs(fe);
    owned = dofs->locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(*dofs, relevant);

    periodicity = std::make_unique<AffineConstraints<double>>();
    periodicity->reinit(relevant);
    DoFTools::make_hanging_node_constraints(*dofs, *periodicity);
    for (unsigned int d = 0; d < 3; ++d)
      if (periodic[d])
        DoFTools::make_periodicity_constraints(
          *dofs, 2 * d, 2 * d + 1, d, *periodicity);
    periodicity->close();

    // Lattice index of every locally relevant vertex DoF.
    index_of_relevant.assign(relevant.n_elements(), {{-1, -1, -1}});
    box_lower                    = {{std::numeric_limits<int>::max(),
                                     std::numeric_limits<int>::max(),
                                     std::numeric_limits<int>::max()}};
    std::array<int, 3> box_upper = {{std::numeric_limits<int>::min(),
                                     std::numeric_limits<int>::min(),
                                     std::numeric_limits<int>::min()}};
    for (const auto &cell : dofs->active_cell_iterators())
      if (!cell->is_artificial())
        for (const unsigned int v : cell->vertex_indices())
          {
            const types::global_dof_index dof = cell->vertex_dof_index(v, 0);
            std::array<int, 3>           &ijk =
              index_of_relevant[relevant.index_within_set(dof)];
            for (unsigned int d = 0; d < 3; ++d)
              {
                ijk[d] = static_cast<int>(
                  std::lround((cell->vertex(v)[d] - lower[d]) / h[d]));
                box_lower[d] = std::min(box_lower[d], ijk[d]);
                box_upper[d] = std::max(box_upper[d], ijk[d]);
              }
          }
    for (unsigned int d = 0; d < 3; ++d)
      box_size[d] = box_upper[d] - box_lower[d] + 1;
    dof_of_point.assign(static_cast<std::size_t>(box_size[0]) * box_size[1] *
                          box_size[2],
                        numbers::invalid_dof_index);
    for (unsigned int n = 0; n < index_of_relevant.size(); ++n)
      {
        const auto &ijk = index_of_relevant[n];
        if (ijk[0] < 0)
          continue; // relevant but on no locally relevant cell: cannot occur
        dof_of_point[(static_cast<std::size_t>(ijk[2] - box_lower[2]) *
                        box_size[1] +
                      (ijk[1] - box_lower[1])) *
                       box_size[0] +
                     (ijk[0] - box_lower[0])] = relevant.nth_index_in_set(n);
      }
  }



  CartesianGrid::~CartesianGrid() = default;



  const parallel::distributed::Triangulation<3> &
  CartesianGrid::triangulation() const
  {
    return *tria;
  }



  const DoFHandler<3> &
  CartesianGrid::dof_handler() const
  {
    return *dofs;
  }



  const AffineConstraints<double> &
  CartesianGrid::constraints() const
  {
    return *periodicity;
  }



  const IndexSet &
  CartesianGrid::locally_owned_dofs() const
  {
    return owned;
  }



  const IndexSet &
  CartesianGrid::locally_relevant_dofs() const
  {
    return relevant;
  }



  MPI_Comm
  CartesianGrid::get_communicator() const
  {
    return communicator;
  }



  double
  CartesianGrid::spacing(const unsigned int d) const
  {
    return h[d];
  }



  unsigned int
  CartesianGrid::n_cells(const unsigned int d) const
  {
    return cells[d];
  }



  const std::array<double, 3> &
  CartesianGrid::lower_corner() const
  {
    return lower;
  }



  bool
  CartesianGrid::is_periodic(const unsigned int d) const
  {
    return periodic[d];
  }



  std::array<int, 3>
  CartesianGrid::lattice_index(const types::global_dof_index dof) const
  {
    Assert(relevant.is_element(dof), ExcMessage("DoF is not locally relevant"));
    return index_of_relevant[relevant.index_within_set(dof)];
  }



  types::global_dof_index
  CartesianGrid::dof_at(std::array<int, 3> ijk) const
  {
    for (unsigned int d = 0; d < 3; ++d)
      {
        const int n = cells[d];
        if (periodic[d])
          ijk[d] = ((ijk[d] % n) + n) % n;
        else if (ijk[d] < 0 || ijk[d] > n)
          return numbers::invalid_dof_index;
      }
    // A periodic index 0 also exists as index n (the constrained copy);
    // either may be the one this rank holds.
    for (unsigned int copy = 0; copy < 8; ++copy)
      {
        std::array<int, 3> p     = ijk;
        bool               valid = true;
        for (unsigned int d = 0; d < 3; ++d)
          if (copy & (1u << d))
            {
              valid = valid && periodic[d] && p[d] == 0;
              p[d]  = cells[d];
            }
        if (!valid)
          continue;
        for (unsigned int d = 0; d < 3; ++d)
          {
            p[d] -= box_lower[d];
            valid = valid && p[d] >= 0 && p[d] < box_size[d];
          }
        if (!valid)
          continue;
        const types::global_dof_index dof =
          dof_of_point[(static_cast<std::size_t>(p[2]) * box_size[1] + p[1]) *
                         box_size[0] +
                       p[0]];
        if (dof != numbers::invalid_dof_index)
          return dof;
      }
    return numbers::invalid_dof_index;
  }
} // namespace Capsule
