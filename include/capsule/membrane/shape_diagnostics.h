#ifndef capsule_membrane_shape_diagnostics_h
#define capsule_membrane_shape_diagnostics_h

#include <capsule/membrane/shell_mesh.h>

#include <Eigen/Core>

namespace Capsule
{
  /**
   * Shape measures of a closed, outward oriented triangle surface (paper
   * section 4.1). Volume, centroid and the inertia tensor of the enclosed
   * body (eq. 23, unit density) come from the divergence theorem, summed as
   * signed tetrahedra against a point near the surface's centre, which is
   * exact for flat triangles. L >= B are the semi-axes, in the x-y plane, of
   * the ellipsoid with the same inertia tensor, W the one along z; theta is
   * the angle of the L axis from the x axis, in (-pi/2, pi/2].
   */
  class ShapeDiagnostics
  {
  public:
    /** Computes every measure for @p positions on the triangles of
     * component @p component of @p mesh. */
    ShapeDiagnostics(const ShellMesh        &mesh,
                     const Eigen::Matrix3Xd &positions,
                     unsigned int            component);

    /** The same for a single capsule; throws std::logic_error for a mesh
     * of several, whose capsule must be named. */
    ShapeDiagnostics(const ShellMesh &mesh, const Eigen::Matrix3Xd &positions);

    double          volume;
    double          area;
    Eigen::Vector3d centroid;
    /** Inertia tensor about the centroid, int (r^2 I - x x) dV. */
    Eigen::Matrix3d inertia;
    /** Semi-axes of the equivalent ellipsoid. */
    double L, B, W;
    /** Direction of the L axis (unit). */
    Eigen::Vector3d long_axis;
    /** Inclination of the L axis from the x axis, in (-pi/2, pi/2]. */
    double theta;
    /**
     * The deformation of the cross-section in the shear plane through the
     * centroid (z = const), (r_max - r_min) / (r_max + r_min) with r the
     * distance from the centroid: the profile measure of experiments and of
     * some boundary-integral papers, a check on the inertia-tensor D_xy.
     * Equal to it for an ellipsoid.
     */
    double profile_deformation;

    /** Taylor deformation (L - B) / (L + B) (eq. 22). */
    double
    taylor_deformation() const;

    /** Ellipsoid surface area from L, B, W by the approximation of eq. 24
     * (p = 1.6075, relative error below 1.061%). */
    double
    ellipsoid_area_estimate() const;
  };
} // namespace Capsule

#endif
