#ifndef capsule_fluid_pressure_projection_h
#define capsule_fluid_pressure_projection_h

#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/fluid_parameters.h>
#include <capsule/fluid/lattice_layout.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace Capsule
{
  /**
   * The pressure half of the projection step (paper eqs. 16-17): from the
   * predicted velocity u*, solve -div grad phi = -(rho/dt) div u* and set
   * u = u* - (dt/rho) grad phi at the points off the walls. The
   * discretizations of div, grad and the Laplacian differ between the
   * implementations; velocity and pressure share the grid vertices, so each
   * is an approximate projection and max_divergence() measures what is left
   * in its own discrete divergence.
   */
  /** What an iterative solve did: CG steps and the final residual norm
   * (0 and 0 for a direct solve). */
  struct SolveReport
  {
    unsigned int iterations = 0;
    double       residual   = 0.;
  };

  class PressureProjection
  {
  public:
    virtual ~PressureProjection() = default;

    /**
     * Projects @p u (lattice arrays; in: u*, out: corrected) and writes phi
     * into @p pressure. @p on_wall marks the Dirichlet points.
     */
    virtual SolveReport
    project(double                              dt,
            double                              density,
            const std::vector<unsigned char>   &on_wall,
            std::array<std::vector<double>, 3> &u,
            std::vector<double>                &pressure) = 0;

    /**
     * u -= factor * weight * grad p at the points off the walls, with this
     * discretization's gradient (the one the projection corrects with);
     * @p weight per lattice point, or nullptr for 1. The incremental
     * pressure form uses it for the old pressure in the predictor.
     */
    virtual void
    subtract_gradient(const std::vector<double>          &pressure,
                      double                              factor,
                      const double                       *weight,
                      const std::vector<unsigned char>   &on_wall,
                      std::array<std::vector<double>, 3> &u) = 0;

    /** Max |div u| over the points off the walls. */
    virtual double
    max_divergence(const std::array<std::vector<double>, 3> &u,
                   const std::vector<unsigned char>         &on_wall) = 0;

  protected:
    /** max |values| over the points off the walls. */
    static double
    max_off_wall(const std::vector<double>        &values,
                 const std::vector<unsigned char> &on_wall);
  };
} // namespace Capsule

#endif
