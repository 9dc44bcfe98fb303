#include <capsule/membrane/shape_diagnostics.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace Capsule
{
  namespace
  {
    /** @p mesh's only component. */
    unsigned int
    only_component(const ShellMesh &mesh)
    {
      if (mesh.n_components() != 1)
        throw std::logic_error("ShapeDiagnostics of a mesh of " +
                               std::to_string(mesh.n_components()) +
                               " capsules needs the capsule's number.");
      return 0;
    }
  } // namespace



  ShapeDiagnostics::ShapeDiagnostics(const ShellMesh        &mesh,
                                     const Eigen::Matrix3Xd &x)
    : ShapeDiagnostics(mesh, x, only_component(mesh))
  {}



  ShapeDiagnostics::ShapeDiagnostics(const ShellMesh        &mesh,
                                     const Eigen::Matrix3Xd &x,
                                     const unsigned int      component)
  {
    const auto [node_0, node_1]         = mesh.component_nodes(component);
    const auto [triangle_0, triangle_1] = mesh.component_triangles(component);
    const auto &triangles               = mesh.triangles();
    // Sum tetrahedra (o, x0, x1, x2) with o near the body to limit round-off.
    const Eigen::Vector3d o =
      x.middleCols(node_0, node_1 - node_0).rowwise().mean();
    volume                 = 0;
    area                   = 0;
    Eigen::Vector3d first  = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for (unsigned int t = triangle_0; t < triangle_1; ++t)
      {
        const auto           &tri = triangles[t];
        const Eigen::Vector3d a = x.col(tri[0]) - o, b = x.col(tri[1]) - o,
                              c     = x.col(tri[2]) - o;
        const Eigen::Vector3d cross = (b - a).cross(c - a);
        area += 0.5 * cross.norm();
        const double v = a.dot(b.cross(c)) / 6.;
        volume += v;
        const Eigen::Vector3d s = a + b + c;
        first += v / 4. * s;
        // Exact int x x^T over a tetrahedron with one vertex at the origin.
        second += v / 20. *
                  (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                   s * s.transpose());
      }
    const Eigen::Vector3d c_rel = first / volume;
    centroid                    = o + c_rel;
    const Eigen::Matrix3d M     = second - volume * c_rel * c_rel.transpose();
    inertia                     = M.trace() * Eigen::Matrix3d::Identity() - M;

    // For an ellipsoid of semi-axis a, int x^2 dV = V a^2 / 5 along it.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
    unsigned int                                         k_w = 0;
    for (unsigned int k = 1; k < 3; ++k)
      if (std::abs(eig.eigenvectors()(2, k)) >
          std::abs(eig.eigenvectors()(2, k_w)))
        k_w = k;
    const auto semi_axis = [&](const unsigned int k) {
      return std::sqrt(5. * std::max(eig.eigenvalues()[k], 0.) / volume);
    };
    const unsigned int k_a = (k_w + 1) % 3, k_b = (k_w + 2) % 3;
    const unsigned int k_l =
      eig.eigenvalues()[k_a] >= eig.eigenvalues()[k_b] ? k_a : k_b;
    const unsigned int k_s = k_l == k_a ? k_b : k_a;
    L                      = semi_axis(k_l);
    B                      = semi_axis(k_s);
    W                      = semi_axis(k_w);
    long_axis              = eig.eigenvectors().col(k_l);
    theta                  = std::atan2(long_axis[1], long_axis[0]);
    if (theta > M_PI / 2)
      theta -= M_PI;
    else if (theta <= -M_PI / 2)
      theta += M_PI;

    // The section is a polygon of segments, one per triangle that the plane
    // cuts; r is largest at a segment end and smallest at the segment's
    // point closest to the centroid.
    double       r_min = std::numeric_limits<double>::max(), r_max = 0;
    const double z = centroid[2];
    for (unsigned int t = triangle_0; t < triangle_1; ++t)
      {
        const auto     &tri = triangles[t];
        Eigen::Vector2d ends[2];
        unsigned int    n_ends = 0;
        for (unsigned int e = 0; e < 3 && n_ends < 2; ++e)
          {
            const Eigen::Vector3d &a = x.col(tri[e]);
            const Eigen::Vector3d &b = x.col(tri[(e + 1) % 3]);
            if ((a[2] < z) == (b[2] < z))
              continue;
            const double s = (z - a[2]) / (b[2] - a[2]);
            ends[n_ends++] = (a + s * (b - a) - centroid).head<2>();
          }
        if (n_ends < 2)
          continue;
        const Eigen::Vector2d d  = ends[1] - ends[0];
        const double          dd = d.squaredNorm();
        const double s = dd > 0 ? std::clamp(-ends[0].dot(d) / dd, 0., 1.) : 0.;
        r_min          = std::min(r_min, (ends[0] + s * d).norm());
        r_max          = std::max({r_max, ends[0].norm(), ends[1].norm()});
      }
    profile_deformation = (r_max - r_min) / (r_max + r_min);
  }



  double
  ShapeDiagnostics::taylor_deformation() const
  {
    return (L - B) / (L + B);
  }



  double
  ShapeDiagnostics::ellipsoid_area_estimate() const
  {
    const double p  = 1.6075;
    const double lp = std::pow(L, p), bp = std::pow(B, p), wp = std::pow(W, p);
    return 4. * M_PI * std::pow((lp * bp + lp * wp + wp * bp) / 3., 1. / p);
  }
} // namespace Capsule
