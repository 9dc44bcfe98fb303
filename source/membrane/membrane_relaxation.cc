#include <capsule/membrane/membrane_relaxation.h>

#include <Eigen/Geometry>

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
  MembraneRelaxation::volume(const Eigen::Matrix3Xd &x,
                             Eigen::Matrix3Xd       &gradient) const
  {
    // V = (1/6) sum_t x_a . (x_b x x_c) for the outward triangles (a, b, c).
    gradient.setZero(3, x.cols());
    double v = 0;
    for (const auto &t : mesh.triangles())
      {
        const Eigen::Vector3d a = x.col(t[0]), b = x.col(t[1]), c = x.col(t[2]);
        v += a.dot(b.cross(c)) / 6.;
        gradient.col(t[0]) += b.cross(c) / 6.;
        gradient.col(t[1]) += c.cross(a) / 6.;
        gradient.col(t[2]) += a.cross(b) / 6.;
      }
    return v;
  }



  double
  MembraneRelaxation::energy(const Eigen::Matrix3Xd &x,
                             const Eigen::Matrix3Xd &loads)
  {
    double e = elastic.energy(x) - (loads.array() * x.array()).sum();
    if (bending)
      e += bending->energy(x);
    return e;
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
    const double target = volume(x, volume_gradient);
    for (; result.steps < max_steps; ++result.steps)
      {
        double e = elastic.compute(x, force);
        if (bending)
          {
            bending_force.setZero();
            e += bending->add_force(x, bending_force);
            force += bending_force;
          }
        force += loads;
        result.energy.push_back(e - (loads.array() * x.array()).sum());
        if (keep_volume)
          {
            volume(x, volume_gradient);
            result.pressure = -(force.array() * volume_gradient.array()).sum() /
                              volume_gradient.squaredNorm();
            force += result.pressure * volume_gradient;
          }
        result.residual = force.colwise().norm().maxCoeff();
        if (result.residual < tolerance)
          break;
        x += step * force;
        if (keep_volume)
          {
            // One Newton step along the gradient restores V to second order.
            const double v = volume(x, volume_gradient);
            x += (target - v) / volume_gradient.squaredNorm() * volume_gradient;
          }
      }
    return result;
  }
} // namespace Capsule
