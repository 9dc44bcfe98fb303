#include <capsule/membrane/cotangent_bending.h>
#include <capsule/membrane/stencil_gradient.h>

#include <Eigen/Geometry>

#include <cmath>

namespace Capsule
{
  namespace
  {
    /** What one triangle adds to its corners' K, N and A. */
    template <typename T>
    struct TriangleTerms
    {
      std::array<Eigen::Matrix<T, 3, 1>, 3> laplacian;
      Eigen::Matrix<T, 3, 1>                normal;
      std::array<T, 3>                      area;
    };

    template <typename T>
    TriangleTerms<T>
    triangle_terms(const StencilPoints<T, 3> &x)
    {
      using std::sqrt;
      using Vector = Eigen::Matrix<T, 3, 1>;
      TriangleTerms<T> terms;
      const Vector     n       = (x[1] - x[0]).cross(x[2] - x[0]);
      const T          twice_a = sqrt(n.squaredNorm());
      terms.normal             = 0.5 * n;
      std::array<T, 3> cot;
      std::array<T, 3> dot;
      for (unsigned int c = 0; c < 3; ++c)
        {
          const Vector p = x[(c + 1) % 3] - x[c], q = x[(c + 2) % 3] - x[c];
          dot[c] = p.dot(q);
          cot[c] = dot[c] / twice_a;
        }
      for (unsigned int c = 0; c < 3; ++c)
        {
          // The edges at corner c: to c+1 (opposite c+2), to c+2 (opposite
          // c+1).
          const Vector to_next = x[c] - x[(c + 1) % 3];
          const Vector to_prev = x[c] - x[(c + 2) % 3];
          terms.laplacian[c] =
            cot[(c + 2) % 3] * to_next + cot[(c + 1) % 3] * to_prev;
          terms.area[c] = (cot[(c + 2) % 3] * to_next.squaredNorm() +
                           cot[(c + 1) % 3] * to_prev.squaredNorm()) /
                          8.;
        }
      // Meyer et al.'s mixed area where the triangle is obtuse.
      for (unsigned int c = 0; c < 3; ++c)
        if (dot[c] < 0.)
          for (unsigned int d = 0; d < 3; ++d)
            terms.area[d] = twice_a / (d == c ? 4. : 8.);
      return terms;
    }

    /** The adjoints of K, N and A at a triangle's three corners. */
    struct CornerAdjoints
    {
      std::array<Eigen::Vector3d, 3> laplacian, normal;
      std::array<double, 3>          area;
    };

    /** sum over the corners of the adjoints times the triangle's terms. */
    template <typename T>
    T
    adjoint_sum(const StencilPoints<T, 3> &x, const CornerAdjoints &adjoints)
    {
      const TriangleTerms<T> terms = triangle_terms(x);
      T                      phi(0.);
      for (unsigned int c = 0; c < 3; ++c)
        phi += adjoints.area[c] * terms.area[c] +
               terms.laplacian[c].dot(adjoints.laplacian[c].cast<T>()) +
               terms.normal.dot(adjoints.normal[c].cast<T>());
      return phi;
    }
  } // namespace



  CotangentBending::CotangentBending(const ShellMesh &mesh,
                                     const double     kappa,
                                     const double     c0)
    : BendingForce(mesh, kappa, c0)
    , laplacian(3, mesh.n_nodes())
    , normal(3, mesh.n_nodes())
  {}



  void
  CotangentBending::accumulate(const Eigen::Matrix3Xd &x)
  {
    laplacian.setZero();
    normal.setZero();
    for (const auto &t : mesh.triangles())
      {
        const TriangleTerms<double> terms =
          triangle_terms<double>({{x.col(t[0]), x.col(t[1]), x.col(t[2])}});
        for (unsigned int c = 0; c < 3; ++c)
          {
            laplacian.col(t[c]) += terms.laplacian[c];
            normal.col(t[c]) += terms.normal;
            area[t[c]] += terms.area[c];
          }
      }
    for (unsigned int n = 0; n < area.size(); ++n)
      integrated[n] = laplacian.col(n).dot(normal.col(n).normalized());
  }



  void
  CotangentBending::add_nodal_force(const Eigen::Matrix3Xd &x,
                                    Eigen::Matrix3Xd       &forces) const
  {
    // Q = K . N / |N|: dQ/dK = N/|N|, dQ/dN = (K - Q N/|N|) / |N|.
    CornerAdjoints adjoints;
    const auto term = [&](const auto &y) { return adjoint_sum(y, adjoints); };
    std::array<Eigen::Vector3d, 3> g;
    for (const auto &t : mesh.triangles())
      {
        for (unsigned int c = 0; c < 3; ++c)
          {
            const unsigned int    n    = t[c];
            const double          norm = normal.col(n).norm();
            const Eigen::Vector3d unit = normal.col(n) / norm;
            adjoints.laplacian[c]      = dQ[n] * unit;
            adjoints.normal[c] =
              dQ[n] * (laplacian.col(n) - integrated[n] * unit) / norm;
            adjoints.area[c] = dA[n];
          }
        stencil_gradient<3>(term, {{x.col(t[0]), x.col(t[1]), x.col(t[2])}}, g);
        for (unsigned int c = 0; c < 3; ++c)
          forces.col(t[c]) -= g[c];
      }
  }
} // namespace Capsule
