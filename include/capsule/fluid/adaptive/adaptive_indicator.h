#ifndef capsule_fluid_adaptive_adaptive_indicator_h
#define capsule_fluid_adaptive_adaptive_indicator_h

#include <capsule/fluid/adaptive/adaptive_coupling.h>
#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>
#include <capsule/membrane/shell_mesh.h>

#include <deal.II/base/index_set.h>

#include <Eigen/Core>

#include <array>

namespace Capsule
{
  /**
   * The indicator function I of the capsule interior on an adaptive mesh:
   * IndicatorFunction's construction in Q1 form. The area-weighted
   * normals are spread onto the finest vertices with the coupling's
   * weights, G = sum_j n_j A_j D(x - X_j); grad I = -G in weak form is
   * K I = sum_d B_d G_d with the projection's stiffness K and weak
   * derivatives B_d (the same operators, so no second matrix). The
   * solution, mean-free from the solve, is shifted so that its mean over
   * the box's boundary vertices (far from the capsule) vanishes, and
   * clamped to [0, 1].
   */
  class AdaptiveIndicator
  {
  public:
    using Vector = AdaptiveFluidSolver::Vector;

    /** For @p fluid, which must outlive this. */
    explicit AdaptiveIndicator(AdaptiveFluidSolver &fluid);

    /** I on the owned DoFs for @p mesh at the positions @p coupling was
     * last updated for (collective: one Poisson solve). */
    const Vector &
    compute(const ShellMesh &mesh, const AdaptiveCoupling &coupling);

  private:
    /** Vectors and boundary vertices of the fluid's current mesh. */
    void
    setup();

    AdaptiveFluidSolver &fluid;
    /** The fluid's mesh_changes() that setup() saw (none yet: -1). */
    long long mesh_seen = -1;
    /** Owned DoFs on the box boundary, for the far-field value. */
    dealii::IndexSet      boundary;
    std::array<Vector, 3> normals;
    /** The Poisson solution before the shift and clamp (the next solve's
     * start) and I. */
    Vector           rhs, solution, indicator;
    Eigen::Matrix3Xd node_normals;
  };
} // namespace Capsule

#endif
