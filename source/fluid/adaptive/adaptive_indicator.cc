#include <capsule/fluid/adaptive/adaptive_indicator.h>
#include <capsule/fluid/finite_element_pressure.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>

#include <algorithm>

namespace Capsule
{
  using namespace dealii;

  AdaptiveIndicator::AdaptiveIndicator(AdaptiveFluidSolver &fluid)
    : fluid(fluid)
  {}



  void
  AdaptiveIndicator::setup()
  {
    const AdaptiveGrid &grid  = fluid.grid();
    const IndexSet     &owned = grid.locally_owned_dofs();
    const MPI_Comm      comm  = fluid.get_communicator();
    for (auto &n : normals)
      n.reinit(owned, comm);
    rhs.reinit(owned, comm);
    indicator.reinit(owned, comm);
    solution.reinit(owned, comm);
    // Periodic faces count as boundary faces too: all lie far from the
    // capsule, whose kernel support never reaches the box's faces.
    boundary = IndexSet(grid.dof_handler().n_dofs());
    for (const auto &cell : grid.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            for (unsigned int v = 0; v < cell->face(f)->n_vertices(); ++v)
              {
                const auto dof = cell->face(f)->vertex_dof_index(v, 0);
                if (owned.is_element(dof) &&
                    !grid.constraints().is_constrained(dof))
                  boundary.add_index(dof);
              }
    boundary.compress();
    mesh_seen = fluid.mesh_changes();
  }



  const AdaptiveIndicator::Vector &
  AdaptiveIndicator::compute(const ShellMesh        &mesh,
                             const AdaptiveCoupling &coupling)
  {
    if (mesh_seen != fluid.mesh_changes())
      setup();
    mesh.volume_gradient(mesh.current_positions, node_normals);
    for (auto &n : normals)
      n = 0;
    coupling.spread(node_normals, normals);

    FiniteElementPressure &operators = fluid.pressure_operators();
    operators.weak_divergence({{&normals[0], &normals[1], &normals[2]}}, rhs);
    // Warm started from the last solution (zero on a new mesh).
    operators.solve(rhs, solution, 1e-10);

    double far = 0;
    for (const auto dof : boundary)
      far += solution[dof];
    const MPI_Comm comm = fluid.get_communicator();
    far                 = Utilities::MPI::sum(far, comm) /
          Utilities::MPI::sum(double(boundary.n_elements()), comm);
    for (const auto dof : fluid.grid().locally_owned_dofs())
      indicator[dof] = std::clamp(solution[dof] - far, 0., 1.);
    indicator.compress(VectorOperation::insert);
    return indicator;
  }
} // namespace Capsule
