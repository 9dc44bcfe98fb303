#include <capsule/membrane/elastic_force.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace Capsule
{
  ElasticForce::ElasticForce(const ShellMesh       &mesh,
                             const ConstitutiveLaw &law,
                             const ForceArea        force_area)
    : ElasticForce(mesh,
                   std::vector<const ConstitutiveLaw *>(mesh.n_components(),
                                                        &law),
                   force_area)
  {}



  ElasticForce::ElasticForce(const ShellMesh                            &mesh,
                             const std::vector<const ConstitutiveLaw *> &laws,
                             const ForceArea force_area)
    : mesh(mesh)
    , current_area(force_area == ForceArea::current)
    , reference(mesh.n_triangles())
    , law(mesh.n_triangles())
  {
    if (laws.size() != mesh.n_components())
      throw std::invalid_argument(
        "ElasticForce: " + std::to_string(laws.size()) + " laws for " +
        std::to_string(mesh.n_components()) + " components of the mesh.");
    for (unsigned int k = 0; k < mesh.n_components(); ++k)
      {
        const auto [first, last] = mesh.component_triangles(k);
        std::fill(law.begin() + first, law.begin() + last, laws[k]);
      }
    const Eigen::Matrix3Xd &X = mesh.reference_positions();
    for (unsigned int e = 0; e < mesh.n_triangles(); ++e)
      {
        const auto           &tri = mesh.triangles()[e];
        const Eigen::Vector3d e1  = X.col(tri[1]) - X.col(tri[0]);
        const Eigen::Vector3d e2  = X.col(tri[2]) - X.col(tri[0]);
        const Eigen::Vector3d n   = e1.cross(e2);
        // Local orthonormal frame in the triangle's plane: t1 along e1.
        const Eigen::Vector3d t1 = e1.normalized();
        const Eigen::Vector3d t2 = n.normalized().cross(t1);
        Eigen::Matrix2d       R;
        R << e1.dot(t1), e2.dot(t1), 0., e2.dot(t2);
        const Eigen::Matrix2d R_inv = R.inverse();
        reference[e].area           = 0.5 * n.norm();
        reference[e].grad_1         = R_inv.row(0).transpose();
        reference[e].grad_2         = R_inv.row(1).transpose();
      }
  }



  ElasticForce::Kinematics
  ElasticForce::kinematics(const Eigen::Matrix3Xd &x,
                           const unsigned int      e) const
  {
    const auto              &tri = mesh.triangles()[e];
    const ReferenceTriangle &ref = reference[e];
    Kinematics               k;
    k.F = (x.col(tri[1]) - x.col(tri[0])) * ref.grad_1.transpose() +
          (x.col(tri[2]) - x.col(tri[0])) * ref.grad_2.transpose();

    // Eigen-decomposition of the symmetric 2x2 C = F^T F in closed form;
    // v_2 is built perpendicular to v_1 so the pair stays orthonormal when
    // the stretches coincide.
    const double c11 = k.F.col(0).squaredNorm(), c22 = k.F.col(1).squaredNorm(),
                 c12  = k.F.col(0).dot(k.F.col(1));
    const double mean = 0.5 * (c11 + c22);
    const double disc = std::sqrt(0.25 * (c11 - c22) * (c11 - c22) + c12 * c12);
    const double mu_1 = mean + disc, mu_2 = std::max(mean - disc, 0.);
    if (disc > 1e-14 * mean)
      {
        // Of the two equivalent eigenvector formulas, take the better
        // conditioned one.
        k.v_1 = (c11 >= c22) ? Eigen::Vector2d(mu_1 - c22, c12) :
                               Eigen::Vector2d(c12, mu_1 - c11);
        k.v_1.normalize();
      }
    else
      k.v_1 = Eigen::Vector2d(1., 0.);
    k.v_2      = Eigen::Vector2d(-k.v_1[1], k.v_1[0]);
    k.lambda_1 = std::sqrt(mu_1);
    k.lambda_2 = std::sqrt(mu_2);
    return k;
  }



  double
  ElasticForce::compute(const Eigen::Matrix3Xd &x,
                        Eigen::Matrix3Xd       &forces) const
  {
    return compute(x,
                   forces,
                   {0u, static_cast<unsigned int>(reference.size())});
  }



  double
  ElasticForce::compute(
    const Eigen::Matrix3Xd                      &x,
    Eigen::Matrix3Xd                            &forces,
    const std::pair<unsigned int, unsigned int> &triangles) const
  {
    AssertIndexRange(triangles.second, reference.size() + 1);
    forces.resize(3, x.cols());
    forces.setZero();
    double total_energy = 0;
    for (unsigned int e = triangles.first; e < triangles.second; ++e)
      {
        const Kinematics k = kinematics(x, e);
        const auto       w = law[e]->energy_derivatives(k.lambda_1, k.lambda_2);
        total_energy +=
          reference[e].area * law[e]->energy_density(k.lambda_1, k.lambda_2);

        // dW/dF = F sum_i (w_i / lambda_i) v_i v_i^T: the chain rule through
        // C = F^T F, lambda_i^2 = eigenvalues of C. For lambda_1 = lambda_2,
        // w_1/lambda_1 = w_2/lambda_2 (W is symmetric) and the sum is
        // isotropic, so the choice of v_i does not matter.
        const Eigen::Matrix2d S =
          (w[0] / k.lambda_1) * k.v_1 * k.v_1.transpose() +
          (w[1] / k.lambda_2) * k.v_2 * k.v_2.transpose();
        const double area_ratio = current_area ? k.lambda_1 * k.lambda_2 : 1.;
        const Eigen::Matrix<double, 3, 2> P =
          area_ratio * reference[e].area * (k.F * S);
        const Eigen::Vector3d f_1 = -P * reference[e].grad_1;
        const Eigen::Vector3d f_2 = -P * reference[e].grad_2;
        const auto           &tri = mesh.triangles()[e];
        forces.col(tri[0]) -= f_1 + f_2;
        forces.col(tri[1]) += f_1;
        forces.col(tri[2]) += f_2;
      }
    return total_energy;
  }



  double
  ElasticForce::energy(const Eigen::Matrix3Xd &x) const
  {
    double total_energy = 0;
    for (unsigned int e = 0; e < reference.size(); ++e)
      {
        const Kinematics k = kinematics(x, e);
        total_energy +=
          reference[e].area * law[e]->energy_density(k.lambda_1, k.lambda_2);
      }
    return total_energy;
  }



  void
  ElasticForce::element_states(const Eigen::Matrix3Xd    &x,
                               std::vector<ElementState> &states) const
  {
    states.resize(reference.size());
    for (unsigned int e = 0; e < reference.size(); ++e)
      {
        const Kinematics k   = kinematics(x, e);
        const auto       tau = law[e]->tensions(k.lambda_1, k.lambda_2);
        ElementState    &s   = states[e];
        s.lambda_1           = k.lambda_1;
        s.lambda_2           = k.lambda_2;
        s.tau_1              = tau[0];
        s.tau_2              = tau[1];
        s.direction_1        = k.F * k.v_1 / k.lambda_1;
        s.direction_2        = k.F * k.v_2 / k.lambda_2;
        s.reference_area     = reference[e].area;
        s.compressive = std::min(tau[0], tau[1]) < -1e-10 * law[e]->modulus();
      }
  }
} // namespace Capsule
