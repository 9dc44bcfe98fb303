// Helpers of the staggered-grid tests: a field sampled on the faces, the
// error against an exact field, the two-layer Couette flow.
#ifndef capsule_tests_staggered_helpers_h
#define capsule_tests_staggered_helpers_h

#include <capsule/fluid/material_model.h>
#include <capsule/fluid/staggered/staggered_stepper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CapsuleTest
{
  /** Max over the faces off the walls of |u_c - exact_c(x)|. */
  template <typename Exact>
  double
  max_error(const Capsule::StaggeredStepper &fluid, const Exact &exact)
  {
    double error = 0;
    for (unsigned int c = 0; c < 3; ++c)
      {
        const auto &l = fluid.velocity_layout(c);
        for (unsigned int k = 0; k < l.n_points(2); ++k)
          for (unsigned int j = 0; j < l.n_points(1); ++j)
            for (unsigned int i = 0; i < l.n_points(0); ++i)
              if (!l.on_wall({{i, j, k}}))
                error =
                  std::max(error,
                           std::abs(fluid.velocity_field()[c][l.index(i, j, k)] -
                                    exact(fluid.position(c, {{i, j, k}}))[c]));
      }
    return error;
  }

  /** Sets every face value of @p target (ghosts included) to @p field at
   * its position. */
  template <typename Field>
  void
  sample(const Capsule::StaggeredStepper    &fluid,
         std::array<std::vector<double>, 3> &target,
         const Field                        &field)
  {
    for (unsigned int c = 0; c < 3; ++c)
      {
        const auto &l = fluid.velocity_layout(c);
        for (unsigned int k = 0; k < l.n_points(2); ++k)
          for (unsigned int j = 0; j < l.n_points(1); ++j)
            for (unsigned int i = 0; i < l.n_points(0); ++i)
              target[c][l.index(i, j, k)] =
                field(fluid.position(c, {{i, j, k}}))[c];
      }
  }

  /**
   * Viscosity mu1 below y = 0 and mu2 above between shear walls at y = -+1
   * moving at -+1: the steady profile is piecewise linear with
   * mu1 u'_1 = mu2 u'_2.
   */
  struct TwoLayerCouette
  {
    double mu1 = 1., mu2 = 4.;

    /** The indicator 1 below y = 0 (1/2 on it) of a grid with @p n cells
     * in y, lambda = mu1 / mu2 inside, mu2 outside. */
    void
    set_material(Capsule::StaggeredStepper &fluid,
                 const unsigned int         n,
                 const double               density) const
    {
      const auto         &v = fluid.layout();
      std::vector<double> indicator(v.size());
      for (unsigned int k = 0; k < v.n_points(2); ++k)
        for (unsigned int j = 0; j < v.n_points(1); ++j)
          for (unsigned int i = 0; i < v.n_points(0); ++i)
            indicator[v.index(i, j, k)] = 2 * j < n  ? 1. :
                                          2 * j == n ? 0.5 :
                                                       0.;
      fluid.set_material(Capsule::MaterialModel(mu2, density, mu1 / mu2, 1.),
                         indicator);
    }

    std::array<double, 3>
    operator()(const std::array<double, 3> &x) const
    {
      const double slope1 = 2. / (1. + mu1 / mu2), slope2 = slope1 * mu1 / mu2;
      const double y = x[1];
      return {
        {y < 0 ? -1. + slope1 * (y + 1.) : 1. - slope2 * (1. - y), 0., 0.}};
    }
  };
} // namespace CapsuleTest

#endif
