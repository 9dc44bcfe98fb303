#ifndef capsule_membrane_surface_curvature_h
#define capsule_membrane_surface_curvature_h

#include <capsule/membrane/shell_mesh.h>

#include <Eigen/Core>

#include <vector>

namespace Capsule
{
  /**
   * The principal curvatures of a closed, outward oriented triangle surface
   * at its nodes, from a quadric height function fitted by least squares to
   * each node's first ring over the tangent plane of the area-weighted
   * normal (with linear terms, so that the normal's own error does not tilt
   * the fit).
   *
   * Why: the kernels spread force and velocity over about two fluid
   * spacings on each side of the membrane, so where the smallest radius of
   * curvature approaches the spacing the fluid cannot follow the shape
   * (planar extension's tips, doc/validation.md); the run's summary reports
   * it against h. Built once (the rings), evaluated for any positions.
   */
  class SurfaceCurvature
  {
  public:
    explicit SurfaceCurvature(const ShellMesh &mesh);

    /** The largest |principal curvature| over the nodes of @p positions. */
    double
    largest(const Eigen::Matrix3Xd &positions) const;

  private:
    const ShellMesh &mesh;

    /** The first ring of node i: ring[ring_start[i]] to
     * ring[ring_start[i + 1]]. */
    std::vector<unsigned int> ring_start, ring;
  };
} // namespace Capsule

#endif
