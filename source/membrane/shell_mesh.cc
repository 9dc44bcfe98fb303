#include <capsule/membrane/shell_mesh.h>

#include <deal.II/grid/tria.h>

#include <Eigen/Geometry>

#include <algorithm>

namespace Capsule
{
  ShellMesh::ShellMesh(
    std::unique_ptr<dealii::Triangulation<2, 3>> reference_triangulation,
    const std::vector<unsigned int>             &component_nodes)
    : triangulation(std::move(reference_triangulation))
    , node_begin(component_nodes)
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

    if (node_begin.empty())
      node_begin = {0u, n_nodes()};
    AssertThrow(node_begin.front() == 0 && node_begin.back() == n_nodes() &&
                  std::is_sorted(node_begin.begin(), node_begin.end()),
                dealii::ExcMessage("The component offsets do not cover the "
                                   "nodes."));
    // Each component's triangles follow the previous one's.
    triangle_begin.assign(1, 0u);
    for (unsigned int k = 1; k + 1 < node_begin.size(); ++k)
      {
        unsigned int t = triangle_begin.back();
        while (t < cells.size() && cells[t][0] < node_begin[k])
          ++t;
        triangle_begin.push_back(t);
      }
    triangle_begin.push_back(n_triangles());
    for (unsigned int k = 0; k + 1 < node_begin.size(); ++k)
      for (unsigned int t = triangle_begin[k]; t < triangle_begin[k + 1]; ++t)
        for (const unsigned int i : cells[t])
          AssertThrow(i >= node_begin[k] && i < node_begin[k + 1],
                      dealii::ExcMessage("A triangle joins two components."));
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



  unsigned int
  ShellMesh::n_components() const
  {
    return node_begin.size() - 1;
  }



  std::pair<unsigned int, unsigned int>
  ShellMesh::component_nodes(const unsigned int k) const
  {
    AssertIndexRange(k, n_components());
    return {node_begin[k], node_begin[k + 1]};
  }



  std::pair<unsigned int, unsigned int>
  ShellMesh::component_triangles(const unsigned int k) const
  {
    AssertIndexRange(k, n_components());
    return {triangle_begin[k], triangle_begin[k + 1]};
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



  double
  ShellMesh::volume_gradient(const Eigen::Matrix3Xd &x,
                             Eigen::Matrix3Xd       &gradient) const
  {
    // V = (1/6) sum_t x_0 . ((x_1 - x_0) x (x_2 - x_0)); the gradient from
    // the edges' area vectors, not the positions' cross products, so that
    // it does not lose digits far from the origin.
    gradient.setZero(3, x.cols());
    double volume = 0;
    for (const auto &t : cells)
      {
        const Eigen::Vector3d a =
          (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0])) / 6.;
        volume += x.col(t[0]).dot(a);
        for (const unsigned int v : t)
          gradient.col(v) += a;
      }
    return volume;
  }



  const dealii::Triangulation<2, 3> &
  ShellMesh::reference_triangulation() const
  {
    return *triangulation;
  }
} // namespace Capsule
