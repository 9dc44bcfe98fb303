#include <capsule/coupling/marker_coupling.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace Capsule
{
  MarkerCoupling::MarkerCoupling(const LatticeLayout         &layout,
                                 const std::array<double, 3> &lower,
                                 const Kernel                &kernel)
    : MarkerCoupling(layout, lower, {{&kernel, &kernel, &kernel}})
  {}



  MarkerCoupling::MarkerCoupling(const LatticeLayout                 &layout,
                                 const std::array<double, 3>         &lower,
                                 const std::array<const Kernel *, 3> &kernels)
    : layout(layout)
    , lower(lower)
    , kernels(kernels)
    , half_width(std::max(
        {kernels[0]->support(), kernels[1]->support(), kernels[2]->support()}))
    , width(2 * half_width)
  {}



  void
  MarkerCoupling::update(const Eigen::Matrix3Xd &x)
  {
    const unsigned int n = x.cols();
    first.resize(n);
    weights.resize(std::size_t(n) * 3 * width);
    const int half = half_width;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int d = 0; d < 3; ++d)
        {
          const double s  = (x(d, j) - lower[d]) / layout.spacing(d);
          const int    i0 = int(std::floor(s)) - (half - 1);
          if (!std::isfinite(s) ||
              (!layout.is_periodic(d) &&
               (i0 < 1 || i0 + int(width) - 1 > int(layout.n_points(d)) - 2)))
            {
              std::ostringstream message;
              message << "membrane node " << j << " at (" << x(0, j) << ", "
                      << x(1, j) << ", " << x(2, j)
                      << ") is so close to the wall normal to direction " << d
                      << " (or outside the box) that its kernel support "
                         "would reach the wall.";
              throw std::runtime_error(message.str());
            }
          first[j][d] = i0;
          for (unsigned int m = 0; m < width; ++m)
            weights[(std::size_t(j) * 3 + d) * width + m] =
              kernels[d]->weight(s - (i0 + int(m)));
        }
  }



  void
  MarkerCoupling::spread(const Eigen::Matrix3Xd             &forces,
                         std::array<std::vector<double>, 3> &density,
                         const IndexRange                   &layers) const
  {
    spread_components(
      forces,
      {{density[0].data(), density[1].data(), density[2].data()}},
      0,
      3,
      layers);
  }



  void
  MarkerCoupling::spread(const Eigen::Matrix3Xd &forces,
                         std::vector<double>    &density,
                         const unsigned int      c,
                         const IndexRange       &layers) const
  {
    std::array<double *, 3> target = {{nullptr, nullptr, nullptr}};
    target[c]                      = density.data();
    spread_components(forces, target, c, c + 1, layers);
  }



  void
  MarkerCoupling::interpolate(const std::array<std::vector<double>, 3> &u,
                              Eigen::Matrix3Xd &velocities,
                              const IndexRange &nodes) const
  {
    velocities.resize(3, first.size());
    interpolate_components(
      {{u[0].data(), u[1].data(), u[2].data()}}, velocities, 0, 3, nodes);
  }



  void
  MarkerCoupling::interpolate(const std::vector<double> &u,
                              Eigen::Matrix3Xd          &velocities,
                              const unsigned int         c,
                              const IndexRange          &nodes) const
  {
    AssertDimension(velocities.cols(), first.size());
    std::array<const double *, 3> source = {{nullptr, nullptr, nullptr}};
    source[c]                            = u.data();
    interpolate_components(source, velocities, c, c + 1, nodes);
  }



  void
  MarkerCoupling::spread_components(const Eigen::Matrix3Xd        &forces,
                                    const std::array<double *, 3> &density,
                                    const unsigned int             c_begin,
                                    const unsigned int             c_end,
                                    const IndexRange              &layers) const
  {
    const double inv_volume =
      1. / (layout.spacing(0) * layout.spacing(1) * layout.spacing(2));
    const auto wrap = [this](const unsigned int d, const int i) {
      const int n = layout.n_points(d);
      return static_cast<unsigned int>(((i % n) + n) % n);
    };
    for (unsigned int j = 0; j < first.size(); ++j)
      {
        const double *w = &weights[std::size_t(j) * 3 * width];
        for (unsigned int c = 0; c < width; ++c)
          {
            const unsigned int k = wrap(2, first[j][2] + int(c));
            if (k < layers.first || k >= layers.second)
              continue;
            for (unsigned int b = 0; b < width; ++b)
              {
                const unsigned int i_y = wrap(1, first[j][1] + int(b));
                const double wyz = w[width + b] * w[2 * width + c] * inv_volume;
                for (unsigned int a = 0; a < width; ++a)
                  {
                    const std::size_t q =
                      layout.index(wrap(0, first[j][0] + int(a)), i_y, k);
                    const double weight = w[a] * wyz;
                    for (unsigned int d = c_begin; d < c_end; ++d)
                      density[d][q] += forces(d, j) * weight;
                  }
              }
          }
      }
  }



  void
  MarkerCoupling::interpolate_components(const std::array<const double *, 3> &u,
                                         Eigen::Matrix3Xd  &velocities,
                                         const unsigned int c_begin,
                                         const unsigned int c_end,
                                         const IndexRange  &nodes) const
  {
    const auto wrap = [this](const unsigned int d, const int i) {
      const int n = layout.n_points(d);
      return static_cast<unsigned int>(((i % n) + n) % n);
    };
    const unsigned int end = std::min<std::size_t>(nodes.second, first.size());
    for (unsigned int j = nodes.first; j < end; ++j)
      {
        const double   *w   = &weights[std::size_t(j) * 3 * width];
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (unsigned int c = 0; c < width; ++c)
          {
            const unsigned int k = wrap(2, first[j][2] + int(c));
            for (unsigned int b = 0; b < width; ++b)
              {
                const unsigned int i_y = wrap(1, first[j][1] + int(b));
                const double       wyz = w[width + b] * w[2 * width + c];
                for (unsigned int a = 0; a < width; ++a)
                  {
                    const std::size_t q =
                      layout.index(wrap(0, first[j][0] + int(a)), i_y, k);
                    const double weight = w[a] * wyz;
                    for (unsigned int d = c_begin; d < c_end; ++d)
                      sum[d] += u[d][q] * weight;
                  }
              }
          }
        for (unsigned int d = c_begin; d < c_end; ++d)
          velocities(d, j) = sum[d];
      }
  }
} // namespace Capsule
