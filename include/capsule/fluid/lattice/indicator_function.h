#ifndef capsule_fluid_lattice_indicator_function_h
#define capsule_fluid_lattice_indicator_function_h

#include <capsule/coupling/marker_coupling.h>
#include <capsule/fluid/cartesian_grid.h>
#include <capsule/fluid/fft_pressure.h>
#include <capsule/fluid/finite_difference_pressure.h>
#include <capsule/fluid/lattice_transfer.h>
#include <capsule/membrane/shell_mesh.h>

#include <array>
#include <memory>
#include <vector>

namespace Capsule
{
  /**
   * The indicator function I(x) of the capsule interior (1 inside, 0
   * outside, smoothed over the kernel width), for the viscosity field
   * mu = mu_c + (mu_d - mu_c) I. Tryggvason's construction, as in the
   * paper: spread the area-weighted outward normals G = sum_j n_j A_j D(x -
   * X_j) with the coupling's kernel weights; then grad I = -G and so
   * Lap I = -div G, solved with the finite-difference pressure operator
   * (FFT when z is periodic, else CG + AMG), shifted to vanish far
   * from the capsule and clamped to [0, 1].
   */
  class IndicatorFunction
  {
  public:
    IndicatorFunction(const CartesianGrid &grid, const LatticeLayout &layout);

    /** I on the lattice for the membrane @p mesh at its current positions;
     * @p coupling must have been updated for those positions. */
    void
    compute(const ShellMesh      &mesh,
            const MarkerCoupling &coupling,
            std::vector<double>  &indicator);

  private:
    const LatticeLayout                      &layout;
    std::unique_ptr<FftPressure>              fft;
    std::unique_ptr<FiniteDifferencePressure> cg;
    std::unique_ptr<LatticeTransfer>          transfer;
    std::array<std::vector<double>, 3>        normals;
    std::vector<double>                       source;
    Eigen::Matrix3Xd                          node_normals;
    dealii::TrilinosWrappers::MPI::Vector     rhs, solution;
  };
} // namespace Capsule

#endif
