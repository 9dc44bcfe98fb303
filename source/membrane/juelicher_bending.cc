#include <capsule/membrane/juelicher_bending.h>
#include <capsule/membrane/stencil_gradient.h>

#include <Eigen/Geometry>

#include <cmath>

namespace Capsule
{
  namespace
  {
    /** l theta of the edge x0 -> x1 between the triangles (x0, x1, x2) and
     * (x1, x0, x3). */
    template <typename T>
    T
    length_times_angle(const StencilPoints<T, 4> &x)
    {
      using std::sqrt;
      const Eigen::Matrix<T, 3, 1> e  = x[1] - x[0];
      const Eigen::Matrix<T, 3, 1> n1 = e.cross(x[2] - x[0]);
      const Eigen::Matrix<T, 3, 1> n2 = (x[0] - x[1]).cross(x[3] - x[1]);
      const T                      l  = sqrt(e.squaredNorm());
      const T                      s  = n1.cross(n2).dot(e) / l;
      const T                      c  = n1.dot(n2);
      return l * stencil_atan2(s, c);
    }

    template <typename T>
    T
    triangle_area(const StencilPoints<T, 3> &x)
    {
      using std::sqrt;
      return 0.5 * sqrt((x[1] - x[0]).cross(x[2] - x[0]).squaredNorm());
    }
  } // namespace



  JuelicherBending::JuelicherBending(const ShellMesh &mesh,
                                     const double     kappa,
                                     const double     c0)
    : BendingForce(mesh, kappa, c0)
  {}



  void
  JuelicherBending::accumulate(const Eigen::Matrix3Xd &x)
  {
    for (const Edge &e : edges)
      {
        const double q = length_times_angle<double>(
          {{x.col(e.i), x.col(e.j), x.col(e.k), x.col(e.l)}});
        integrated[e.i] += q;
        integrated[e.j] += q;
      }
    for (const auto &t : mesh.triangles())
      {
        const double third =
          triangle_area<double>({{x.col(t[0]), x.col(t[1]), x.col(t[2])}}) / 3.;
        for (const unsigned int n : t)
          area[n] += third;
      }
  }



  void
  JuelicherBending::add_nodal_force(const Eigen::Matrix3Xd &x,
                                    Eigen::Matrix3Xd       &forces) const
  {
    const auto edge_term = [](const auto &y) { return length_times_angle(y); };
    const auto area_term = [](const auto &y) { return triangle_area(y); };
    std::array<Eigen::Vector3d, 4> g4;
    for (const Edge &e : edges)
      {
        const double weight = dQ[e.i] + dQ[e.j];
        stencil_gradient<4>(edge_term,
                            {{x.col(e.i), x.col(e.j), x.col(e.k), x.col(e.l)}},
                            g4);
        const std::array<unsigned int, 4> nodes = {{e.i, e.j, e.k, e.l}};
        for (unsigned int a = 0; a < 4; ++a)
          forces.col(nodes[a]) -= weight * g4[a];
      }
    std::array<Eigen::Vector3d, 3> g3;
    for (const auto &t : mesh.triangles())
      {
        const double weight = (dA[t[0]] + dA[t[1]] + dA[t[2]]) / 3.;
        stencil_gradient<3>(area_term,
                            {{x.col(t[0]), x.col(t[1]), x.col(t[2])}},
                            g3);
        for (unsigned int a = 0; a < 3; ++a)
          forces.col(t[a]) -= weight * g3[a];
      }
  }
} // namespace Capsule
