#include <capsule/membrane/fitted_bending.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace Capsule
{
  namespace
  {
    /** The exponents (p, q) of the fit's monomials x^p y^q, degrees 1 to 4
     * (the height is 0 at the node). */
    constexpr unsigned int n_coefficients = 14;
    constexpr std::array<std::array<unsigned int, 2>, n_coefficients>
      exponents = {{{{1, 0}},
                    {{0, 1}},
                    {{2, 0}},
                    {{1, 1}},
                    {{0, 2}},
                    {{3, 0}},
                    {{2, 1}},
                    {{1, 2}},
                    {{0, 3}},
                    {{4, 0}},
                    {{3, 1}},
                    {{2, 2}},
                    {{1, 3}},
                    {{0, 4}}}};

    using Coefficients = Eigen::Matrix<double, n_coefficients, 1>;

    /**
     * A function's Taylor polynomial of degree 2 at the node, the
     * coefficients of 1, x, y, x^2, xy, y^2: enough to take H's first and
     * second derivatives there from the fit's first to fourth.
     */
    using Jet = std::array<double, 6>;

    constexpr std::array<std::array<unsigned int, 2>, 6> jet_exponents = {
      {{{0, 0}}, {{1, 0}}, {{0, 1}}, {{2, 0}}, {{1, 1}}, {{0, 2}}}};

    Jet
    operator*(const Jet &a, const Jet &b)
    {
      return {{a[0] * b[0],
               a[0] * b[1] + a[1] * b[0],
               a[0] * b[2] + a[2] * b[0],
               a[0] * b[3] + a[1] * b[1] + a[3] * b[0],
               a[0] * b[4] + a[1] * b[2] + a[2] * b[1] + a[4] * b[0],
               a[0] * b[5] + a[2] * b[2] + a[5] * b[0]}};
    }

    Jet
    operator+(const Jet &a, const Jet &b)
    {
      Jet c;
      for (unsigned int k = 0; k < 6; ++k)
        c[k] = a[k] + b[k];
      return c;
    }

    Jet
    operator*(const double s, const Jet &a)
    {
      Jet c;
      for (unsigned int k = 0; k < 6; ++k)
        c[k] = s * a[k];
      return c;
    }

    Jet
    constant(const double value)
    {
      return {{value, 0, 0, 0, 0, 0}};
    }

    /** a^p by the function's Taylor series about a's value. */
    Jet
    power(const Jet &a, const double p)
    {
      const double u = a[0];
      Jet          d = a;
      d[0]           = 0;
      return constant(std::pow(u, p)) + p * std::pow(u, p - 1) * d +
             (0.5 * p * (p - 1) * std::pow(u, p - 2)) * (d * d);
    }

    /** The jet of the derivative d^dx/dx^dx d^dy/dy^dy of the fit. */
    Jet
    derivative(const Coefficients &c,
               const unsigned int  dx,
               const unsigned int  dy)
    {
      const auto falling = [](unsigned int n, unsigned int k) {
        double f = 1;
        for (unsigned int m = 0; m < k; ++m)
          f *= n - m;
        return f;
      };
      Jet j = constant(0.);
      for (unsigned int k = 0; k < n_coefficients; ++k)
        {
          const unsigned int p = exponents[k][0], q = exponents[k][1];
          if (p < dx || q < dy || p - dx + q - dy > 2)
            continue;
          for (unsigned int m = 0; m < 6; ++m)
            if (jet_exponents[m][0] == p - dx && jet_exponents[m][1] == q - dy)
              j[m] += c[k] * falling(p, dx) * falling(q, dy);
        }
      return j;
    }

    /** H (> 0 where the surface bends away from +z), K and the surface
     * Laplacian of H at the node of the height function z = sum c x^p y^q,
     * and its unit normal there (towards +z). */
    struct LocalGeometry
    {
      double          mean, gauss, laplacian_of_mean;
      Eigen::Vector3d normal;
    };

    LocalGeometry
    geometry(const Coefficients &c)
    {
      const std::array<Jet, 2> f = {{derivative(c, 1, 0), derivative(c, 0, 1)}};
      const Jet fxx = derivative(c, 2, 0), fxy = derivative(c, 1, 1),
                fyy = derivative(c, 0, 2);
      const Jet g   = constant(1.) + f[0] * f[0] + f[1] * f[1];
      const Jet mean =
        (-0.5) *
        ((constant(1.) + f[1] * f[1]) * fxx + (-2.) * (f[0] * f[1] * fxy) +
         (constant(1.) + f[0] * f[0]) * fyy) *
        power(g, -1.5);
      // Laplace-Beltrami: (1/sqrt g) d_i (sqrt g g^ij d_j H), with the
      // inverse metric g^ij = delta_ij - f_i f_j / g.
      const Jet                                  root = power(g, 0.5);
      const Jet                                  m    = root * power(g, -1.);
      const std::array<double, 2>                dH   = {{mean[1], mean[2]}};
      const std::array<std::array<double, 2>, 2> ddH  = {
         {{{2 * mean[3], mean[4]}}, {{mean[4], 2 * mean[5]}}}};
      double laplacian = 0;
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          {
            Jet metric = (-1.) * (m * (f[i] * f[j]));
            if (i == j)
              metric = metric + root;
            laplacian += metric[1 + i] * dH[j] + metric[0] * ddH[i][j];
          }
      return {mean[0],
              (fxx[0] * fyy[0] - fxy[0] * fxy[0]) / (g[0] * g[0]),
              laplacian / root[0],
              Eigen::Vector3d(-f[0][0], -f[1][0], 1.) / root[0]};
    }
  } // namespace



  FittedBending::FittedBending(const ShellMesh &mesh,
                               const double     kappa,
                               const double     c0)
    : BendingForce(mesh, kappa, c0)
    , normal(3, mesh.n_nodes())
    , gauss(mesh.n_nodes())
    , laplacian_of_mean(mesh.n_nodes())
  {
    std::vector<std::set<unsigned int>> first(mesh.n_nodes());
    for (const Edge &e : edges)
      {
        first[e.i].insert(e.j);
        first[e.j].insert(e.i);
      }
    ring_start.push_back(0);
    for (unsigned int n = 0; n < mesh.n_nodes(); ++n)
      {
        std::set<unsigned int> second;
        for (const unsigned int j : first[n])
          for (const unsigned int k : first[j])
            if (k != n && first[n].count(k) == 0)
              second.insert(k);
        ring.insert(ring.end(), first[n].begin(), first[n].end());
        ring.insert(ring.end(), second.begin(), second.end());
        n_first.push_back(first[n].size());
        ring_start.push_back(ring.size());
        if (ring_start[n + 1] - ring_start[n] < n_coefficients)
          throw std::invalid_argument(
            "node " + std::to_string(n) + " has " +
            std::to_string(ring_start[n + 1] - ring_start[n]) +
            " nodes within two edges; the quartic fit needs at least " +
            std::to_string(n_coefficients) +
            ". Refine the mesh (an icosphere of level 1 or more has "
            "enough).");
      }
  }



  void
  FittedBending::accumulate(const Eigen::Matrix3Xd &x)
  {
    // A third of each triangle's area, and the area-weighted normal as the
    // fit's first tangent plane.
    normal.setZero();
    for (const auto &t : mesh.triangles())
      {
        const Eigen::Vector3d n =
          (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0]));
        for (const unsigned int v : t)
          {
            normal.col(v) += n;
            area[v] += n.norm() / 6.;
          }
      }
    for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
      {
        double h = 0;
        for (unsigned int r = ring_start[i]; r < ring_start[i] + n_first[i];
             ++r)
          h += (x.col(ring[r]) - x.col(i)).norm();
        h /= n_first[i];
        Eigen::Vector3d n = normal.col(i).normalized();
        LocalGeometry   local{};
        for (unsigned int pass = 0; pass < 2; ++pass)
          {
            const Eigen::Vector3d t1 =
              n.cross(std::abs(n[0]) < 0.9 ? Eigen::Vector3d::UnitX() :
                                             Eigen::Vector3d::UnitY())
                .normalized();
            const Eigen::Vector3d t2 = n.cross(t1);
            Eigen::Matrix<double, n_coefficients, n_coefficients>
              normal_matrix =
                Eigen::Matrix<double, n_coefficients, n_coefficients>::Zero();
            Coefficients rhs = Coefficients::Zero();
            for (unsigned int r = ring_start[i]; r < ring_start[i + 1]; ++r)
              {
                // Coordinates in units of h keep the normal equations'
                // condition number near that of the monomials on [-2, 2].
                const Eigen::Vector3d       d = (x.col(ring[r]) - x.col(i)) / h;
                const double                u = d.dot(t1), v = d.dot(t2);
                const std::array<double, 5> up = {
                  {1, u, u * u, u * u * u, u * u * u * u}};
                const std::array<double, 5> vp = {
                  {1, v, v * v, v * v * v, v * v * v * v}};
                Coefficients phi;
                for (unsigned int k = 0; k < n_coefficients; ++k)
                  phi[k] = up[exponents[k][0]] * vp[exponents[k][1]];
                normal_matrix.noalias() += phi * phi.transpose();
                rhs += phi * d.dot(n);
              }
            const Eigen::LDLT<decltype(normal_matrix)> ldlt(normal_matrix);
            if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
                ldlt.vectorD().minCoeff() <= 1e-12 * ldlt.vectorD().maxCoeff())
              throw std::runtime_error(
                "FittedBending: the nodes around node " + std::to_string(i) +
                " do not determine a quartic surface: the membrane is "
                "folded or tangled there (a time step above the bending "
                "limit does this, doc/bending.md).");
            local = geometry(ldlt.solve(rhs));
            n     = (local.normal[0] * t1 + local.normal[1] * t2 +
                 local.normal[2] * n)
                  .normalized();
          }
        integrated[i]        = 4. * area[i] * local.mean / h;
        gauss[i]             = local.gauss / (h * h);
        laplacian_of_mean[i] = local.laplacian_of_mean / (h * h * h);
        normal.col(i)        = n;
      }
  }



  void
  FittedBending::prefer_curvature_of(const Eigen::Matrix3Xd &)
  {
    throw std::logic_error(
      "FittedBending: the shape equation holds for a uniform c0 only; bend "
      "about a reference shape with the juelicher or cotangent scheme.");
  }



  void
  FittedBending::add_nodal_force(const Eigen::Matrix3Xd &,
                                 Eigen::Matrix3Xd &forces) const
  {
    for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
      {
        const double H = integrated[i] / (4. * area[i]);
        forces.col(i) +=
          kappa *
          (2. * laplacian_of_mean[i] +
           (2. * H - c0[i]) * (2. * H * H - 2. * gauss[i] + c0[i] * H)) *
          area[i] * normal.col(i);
      }
  }
} // namespace Capsule
