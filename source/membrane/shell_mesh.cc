#include <capsule/membrane/shell_mesh.h>

#include <deal.II/grid/tria.h>

namespace Capsule
{
  ShellMesh::ShellMesh(
    std::unique_ptr<dealii::Triangulation<2, 3>> reference_triangulation)
    : triangulation(std::move(reference_triangulation))
  {
    const auto &vertices = triangulation->get_vertices();
    reference.resize(3, vertices.size());
    for (unsigned int i = 0; i < vertices.size(); ++i)
      for (unsigned int d = 0; d < 3; ++d)
        reference(d, i) = vertices[i][d];

    cells.reserve(triangulation->n_active_cells());
    for (const auto &cell : triangulation->active_cell_iterators())
      {
        Assert(cell->n_vertices() == 3,
               dealii::ExcMessage("The membrane mesh must be triangles."));
        cells.push_back({{cell->vertex_index(0),
                          cell->vertex_index(1),
                          cell->vertex_index(2)}});
      }
    current_positions = reference;
  }



  ShellMesh::~ShellMesh() = default;



  ShellMesh::ShellMesh(ShellMesh &&) noexcept = default;



  unsigned int
  ShellMesh::n_nodes() const
  {
    return reference.cols();
  }



  unsigned int
  ShellMesh::n_triangles() const
  {
    return cells.size();
  }



  const Eigen::Matrix3Xd &
  ShellMesh::reference_positions() const
  {
    return reference;
  }



  const std::vector<ShellMesh::Triangle> &
  ShellMesh::triangles() const
  {
    return cells;
  }



  const dealii::Triangulation<2, 3> &
  ShellMesh::reference_triangulation() const
  {
    return *triangulation;
  }
} // namespace Capsule
