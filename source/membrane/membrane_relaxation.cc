#include <capsule/membrane/membrane_relaxation.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace Capsule
{
  MembraneRelaxation::MembraneRelaxation(const ShellMesh    &mesh,
                                         const ElasticForce &elastic,
                                         BendingForce       *bending)
    : mesh(mesh)
    , elastic(elastic)
    , bending(bending)
    , force(3, mesh.n_nodes())
    , bending_force(3, mesh.n_nodes())
    , volume_gradient(3, mesh.n_nodes())
  {}



  double
  MembraneRelaxation::energy(const Eigen::Matrix3Xd &x,
                             const Eigen::Matrix3Xd &loads)
  {
    double e = elastic.energy(x) - (loads.array() * x.array()).sum();
    if (bending)
      e += bending->energy(x);
    if (contact)
      e += contact->energy(x);
    return e;
  }



  void
  MembraneRelaxation::set_rigid_groups(
    const std::vector<std::vector<unsigned int>> &groups)
  {
    rigid_groups = groups;
  }



  void
  MembraneRelaxation::set_contact(ContactForce *c)
  {
    contact = c;
  }



  void
  MembraneRelaxation::average_over_groups(Eigen::Matrix3Xd &field) const
  {
    for (const auto &group : rigid_groups)
      {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const unsigned int n : group)
          mean += field.col(n);
        mean /= group.size();
        for (const unsigned int n : group)
          field.col(n) = mean;
      }
  }



  void
  MembraneRelaxation::total_force(const Eigen::Matrix3Xd &x,
                                  const Eigen::Matrix3Xd &loads,
                                  const bool              keep_volume,
                                  Result                 &result)
  {
    double e = elastic.compute(x, force);
    if (bending)
      {
        bending_force.setZero();
        e += bending->add_force(x, bending_force);
        force += bending_force;
      }
    if (contact)
      e += contact->add_force(x, force);
    force += loads;
    average_over_groups(force);
    result.energy.push_back(e - (loads.array() * x.array()).sum());
    if (keep_volume)
      {
        mesh.volume_gradient(x, volume_gradient);
        average_over_groups(volume_gradient);
        result.pressure = -(force.array() * volume_gradient.array()).sum() /
                          volume_gradient.squaredNorm();
        force += result.pressure * volume_gradient;
      }
    result.residual = force.colwise().norm().maxCoeff();
  }



  void
  MembraneRelaxation::restore_volume(Eigen::Matrix3Xd &x, const double target)
  {
    // One Newton step along the gradient restores V to second order; the
    // averaged gradient moves the rigid groups rigidly and is still a
    // descent direction for (V - target)^2.
    const double v = mesh.volume_gradient(x, volume_gradient);
    average_over_groups(volume_gradient);
    x += (target - v) / volume_gradient.squaredNorm() * volume_gradient;
  }



  MembraneRelaxation::Result
  MembraneRelaxation::relax(Eigen::Matrix3Xd       &x,
                            const Eigen::Matrix3Xd &loads,
                            const double            step,
                            const bool              keep_volume,
                            const double            tolerance,
                            const unsigned int      max_steps)
  {
    Result       result{0, 0., {}, 0.};
    const double target = mesh.volume_gradient(x, volume_gradient);
    for (; result.steps < max_steps; ++result.steps)
      {
        total_force(x, loads, keep_volume, result);
        if (result.residual < tolerance)
          break;
        x += step * force;
        if (keep_volume)
          restore_volume(x, target);
      }
    return result;
  }



  MembraneRelaxation::Result
  MembraneRelaxation::minimize(Eigen::Matrix3Xd       &x,
                               const Eigen::Matrix3Xd &loads,
                               const double            max_step,
                               const bool              keep_volume,
                               const double            tolerance,
                               const unsigned int      max_steps)
  {
    // Bitzek et al. (2006), Phys. Rev. Lett. 97, 170201, with their
    // constants: N_min 5, f_inc 1.1, f_dec 0.5, alpha 0.1, f_alpha 0.99.
    Result       result{0, 0., {}, 0.};
    const double target = mesh.volume_gradient(x, volume_gradient);
    velocity.setZero(3, x.cols());
    double       dt = 0.1 * max_step, alpha = 0.1;
    unsigned int downhill = 0;
    for (; result.steps < max_steps; ++result.steps)
      {
        total_force(x, loads, keep_volume, result);
        if (result.residual < tolerance)
          break;
        if (keep_volume)
          velocity -= (velocity.array() * volume_gradient.array()).sum() /
                      volume_gradient.squaredNorm() * volume_gradient;
        const double power = (force.array() * velocity.array()).sum();
        if (power > 0)
          {
            velocity = (1 - alpha) * velocity +
                       alpha * velocity.norm() / force.norm() * force;
            if (++downhill > 5)
              {
                dt = std::min(1.1 * dt, max_step);
                alpha *= 0.99;
              }
          }
        else
          {
            velocity.setZero();
            dt *= 0.5;
            alpha    = 0.1;
            downhill = 0;
          }
        velocity += dt * force;
        x += dt * velocity;
        if (keep_volume)
          restore_volume(x, target);
      }
    return result;
  }



  double
  MembraneRelaxation::largest_stiffness(const Eigen::Matrix3Xd &x,
                                        const unsigned int      iterations)
  {
    // H v = -(f(x + e v) - f(x - e v)) / (2 e); v starts on a fixed
    // pattern that excites every node in every direction.
    probe.resize(3, x.cols());
    for (int i = 0; i < x.cols(); ++i)
      for (int d = 0; d < 3; ++d)
        probe(d, i) = std::sin(1. + 3. * i + 7. * d);
    probe.normalize();
    const double e =
      1e-6 * (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).maxCoeff();
    const Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, x.cols());
    Result                 scratch{0, 0., {}, 0.};
    double                 lambda = 0;
    for (unsigned int n = 0; n < iterations; ++n)
      {
        total_force(x + e * probe, zero, false, scratch);
        velocity = force;
        total_force(x - e * probe, zero, false, scratch);
        velocity = (force - velocity) / (2 * e);
        lambda   = probe.cwiseProduct(velocity).sum();
        probe    = velocity.normalized();
      }
    return lambda;
  }
} // namespace Capsule
