#ifndef capsule_membrane_stencil_gradient_h
#define capsule_membrane_stencil_gradient_h

#include <Eigen/Core>

#include <array>
#include <cmath>

#include <unsupported/Eigen/AutoDiff>

namespace Capsule
{
  /** The node positions of a local stencil, in scalar type T. */
  template <typename T, int n_nodes>
  using StencilPoints = std::array<Eigen::Matrix<T, 3, 1>, n_nodes>;

  /** atan2 for the stencils: Eigen's AutoDiff version returns a dynamic
   * derivative vector (a heap allocation per call); this one keeps the
   * fixed size. */
  inline double
  stencil_atan2(const double y, const double x)
  {
    return std::atan2(y, x);
  }

  template <typename Derivatives>
  Eigen::AutoDiffScalar<Derivatives>
  stencil_atan2(const Eigen::AutoDiffScalar<Derivatives> &y,
                const Eigen::AutoDiffScalar<Derivatives> &x)
  {
    const double r2 = y.value() * y.value() + x.value() * x.value();
    return Eigen::AutoDiffScalar<Derivatives>(
      std::atan2(y.value(), x.value()),
      (x.value() * y.derivatives() - y.value() * x.derivatives()) / r2);
  }

  /**
   * The gradient of the scalar @p f of a stencil's node positions @p x by
   * forward automatic differentiation with a fixed-size derivative vector
   * (no allocation): exact to round-off, so a discrete energy written once
   * as a generic lambda gives its force without a hand-derived formula.
   * Returns f and writes df/dx_a into @p gradient.
   */
  template <int n_nodes, typename Function>
  double
  stencil_gradient(const Function                       &f,
                   const StencilPoints<double, n_nodes> &x,
                   std::array<Eigen::Vector3d, n_nodes> &gradient)
  {
    using Scalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 3 * n_nodes, 1>>;
    StencilPoints<Scalar, n_nodes> y;
    for (int a = 0; a < n_nodes; ++a)
      for (int d = 0; d < 3; ++d)
        y[a][d] = Scalar(x[a][d], 3 * n_nodes, 3 * a + d);
    const Scalar value = f(y);
    for (int a = 0; a < n_nodes; ++a)
      gradient[a] = value.derivatives().template segment<3>(3 * a);
    return value.value();
  }
} // namespace Capsule

#endif
