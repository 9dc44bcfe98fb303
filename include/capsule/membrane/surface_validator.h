#ifndef capsule_membrane_surface_validator_h
#define capsule_membrane_surface_validator_h

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace Capsule
{
  /**
   * Checks that a triangle list describes what the membrane mechanics
   * needs: a closed, connected 2-manifold, consistently and outward
   * oriented, with no degenerate or duplicate triangles. The checks run on
   * the raw arrays, before deal.II sees the mesh, so that every defect gets a
   * message naming it and the triangle and nodes: by their numbers in the
   * user's file when @p node_ids and @p triangle_ids give them, else by
   * their indices in the arrays.
   */
  class SurfaceValidator
  {
  public:
    /** Throws InputError naming @p source and the first defect found. */
    static void
    check(const Eigen::Matrix3Xd                         &vertices,
          const std::vector<std::array<unsigned int, 3>> &triangles,
          const std::string                              &source,
          const std::vector<long>                        &node_ids     = {},
          const std::vector<long>                        &triangle_ids = {});
  };
} // namespace Capsule

#endif
