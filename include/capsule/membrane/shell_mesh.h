#ifndef capsule_membrane_shell_mesh_h
#define capsule_membrane_shell_mesh_h

#include <Eigen/Core>

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
}

namespace Capsule
{
  /**
   * The membrane: a closed, outward oriented triangle surface. The deal.II
   * Triangulation<2,3> of the stress-free reference configuration is kept
   * for output and for readers; the force and diagnostics loops work on the
   * flat arrays below, extracted once, where node @p i is vertex @p i of the
   * triangulation and triangle @p e is active cell @p e.
   *
   * A suspension's membranes are one ShellMesh of several components, one
   * closed surface per capsule, each a contiguous range of nodes and of
   * triangles: forces, spreading and advection run over the union, the
   * diagnostics and the contact force per component.
   */
  class ShellMesh
  {
  public:
    using Triangle = std::array<unsigned int, 3>;

    /**
     * Takes over a triangulation of triangles whose vertices are all used
     * and whose cells are consistently ordered so that the normal
     * (x1-x0)x(x2-x0) points outward. The current configuration starts equal
     * to the reference one. @p component_nodes: the first node of each
     * component and, last, the number of nodes (empty: one component); the
     * triangles of a component must follow those of the one before.
     */
    explicit ShellMesh(
      std::unique_ptr<dealii::Triangulation<2, 3>> reference_triangulation,
      const std::vector<unsigned int>             &component_nodes = {});

    ~ShellMesh();

    ShellMesh(ShellMesh &&) noexcept;

    unsigned int
    n_nodes() const;

    unsigned int
    n_triangles() const;

    /** The number of closed surfaces (capsules). */
    unsigned int
    n_components() const;

    /** The nodes of component @p k: [first, second). */
    std::pair<unsigned int, unsigned int>
    component_nodes(unsigned int k) const;

    /** The triangles of component @p k: [first, second). */
    std::pair<unsigned int, unsigned int>
    component_triangles(unsigned int k) const;

    /** The stress-free configuration; column i is node i. */
    const Eigen::Matrix3Xd &
    reference_positions() const;

    /** The triangles as node indices, outward oriented. */
    const std::vector<Triangle> &
    triangles() const;

    /**
     * The volume that the surface encloses at @p positions (all components
     * together) and, in @p gradient, its gradient on a closed surface: a
     * third of the adjacent triangles' area vectors at each node, the
     * area-weighted outward normals. One place for what the indicators spread,
     * the membrane relaxation projects on and the curvature fit orients by.
     */
    double
    volume_gradient(const Eigen::Matrix3Xd &positions,
                    Eigen::Matrix3Xd       &gradient) const;

    /** The reference configuration as a deal.II triangulation. */
    const dealii::Triangulation<2, 3> &
    reference_triangulation() const;

    /** The current configuration; column i is node i. */
    Eigen::Matrix3Xd current_positions;

  private:
    std::unique_ptr<dealii::Triangulation<2, 3>> triangulation;
    Eigen::Matrix3Xd                             reference;
    std::vector<Triangle>                        cells;
    /** First node and first triangle of each component, then the totals. */
    std::vector<unsigned int> node_begin, triangle_begin;
  };
} // namespace Capsule

#endif
