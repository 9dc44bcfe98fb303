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
   * message naming it and the triangle (numbered from 0 in file order).
   */
  class SurfaceValidator
  {
  public:
    /** Throws InputError naming @p source and the first defect found. */
    static void
    check(const Eigen::Matrix3Xd                         &vertices,
          const std::vector<std::array<unsigned int, 3>> &triangles,
          const std::string                              &source);
  };
} // namespace Capsule

#endif
