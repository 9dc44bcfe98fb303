#include <capsule/membrane/surface_curvature.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace Capsule
{
  SurfaceCurvature::SurfaceCurvature(const ShellMesh &mesh)
    : mesh(mesh)
  {
    std::vector<std::vector<unsigned int>> neighbours(mesh.n_nodes());
    for (const auto &t : mesh.triangles())
      for (unsigned int c = 0; c < 3; ++c)
        {
          neighbours[t[c]].push_back(t[(c + 1) % 3]);
          neighbours[t[c]].push_back(t[(c + 2) % 3]);
        }
    ring_start.push_back(0);
    for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
      {
        auto &n = neighbours[i];
        std::sort(n.begin(), n.end());
        n.erase(std::unique(n.begin(), n.end()), n.end());
        ring.insert(ring.end(), n.begin(), n.end());
        ring_start.push_back(ring.size());
      }
  }



  double
  SurfaceCurvature::largest(const Eigen::Matrix3Xd &x) const
  {
    Eigen::Matrix3Xd normal;
    mesh.volume_gradient(x, normal);
    double largest = 0;
    for (unsigned int i = 0; i + 1 < ring_start.size(); ++i)
      {
        const Eigen::Vector3d n  = normal.col(i).normalized();
        const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
        // Five coefficients where the ring has five nodes or more (every
        // node of the built-in meshes), else the Hessian alone about the
        // area-weighted normal.
        const unsigned int m = ring_start[i + 1] - ring_start[i];
        const unsigned int p = m >= 5 ? 5 : 3;
        Eigen::MatrixXd    A(m, p);
        Eigen::VectorXd    w(m);
        for (unsigned int k = 0; k < m; ++k)
          {
            const Eigen::Vector3d d = x.col(ring[ring_start[i] + k]) - x.col(i);
            const double          u = d.dot(t1), v = d.dot(t2);
            if (p == 5)
              A.row(k) << u * u, u * v, v * v, u, v;
            else
              A.row(k) << u * u, u * v, v * v;
            w(k) = d.dot(n);
          }
        const Eigen::VectorXd c = A.colPivHouseholderQr().solve(w);
        const double slope_u = p == 5 ? c(3) : 0., slope_v = p == 5 ? c(4) : 0.;
        // The graph w(u, v) at the node: first and second fundamental forms
        // from its slope and Hessian; the principal curvatures are the
        // eigenvalues of I^-1 II.
        const double g = std::sqrt(1. + slope_u * slope_u + slope_v * slope_v);
        Eigen::Matrix2d first, second;
        first << 1. + slope_u * slope_u, slope_u * slope_v, slope_u * slope_v,
          1. + slope_v * slope_v;
        second << 2. * c(0), c(1), c(1), 2. * c(2);
        const Eigen::Matrix2d  shape = first.inverse() * second / g;
        const Eigen::Vector2cd kappa = shape.eigenvalues();
        largest = std::max({largest, std::abs(kappa(0)), std::abs(kappa(1))});
      }
    return largest;
  }
} // namespace Capsule
