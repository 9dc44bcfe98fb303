#include <capsule/base/parameter_reader.h>
#include <capsule/simulation/front_tracking_parameters.h>

namespace Capsule
{
  using namespace dealii;

  void
  FrontTrackingParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Front tracking");
    prm.add_parameter("Kernel",
                      kernel,
                      "Regularized delta function for spreading and "
                      "interpolation: cosine (paper eq. 9, support 4h), "
                      "peskin 4-point (support 4h), linear (support 2h), cubic "
                      "B-spline (support 4h), divergence-conforming B-spline "
                      "(the cubic B-spline; on the staggered grid each "
                      "velocity component uses the quadratic one across its "
                      "direction, so the interpolated velocity is "
                      "divergence-free where the grid's is).");
    prm.add_parameter("Node advection",
                      node_advection,
                      "Time integration of the membrane nodes: forward Euler "
                      "(first order, as the paper) or Adams-Bashforth 2 "
                      "(second order, same cost: X += dt (3/2 U^n - 1/2 "
                      "U^(n-1))).");
    prm.add_parameter("Viscosity ratio",
                      viscosity_ratio,
                      "lambda = mu_d / mu_c, inner over outer viscosity "
                      "(dimensionless). Not 1: the viscosity field follows "
                      "the capsule through the indicator function.",
                      Patterns::Double(1e-3, 1e3));
    prm.add_parameter("Density ratio",
                      density_ratio,
                      "rho_d / rho_c, inner over outer density "
                      "(dimensionless; the paper's capsules: 1). Not 1: the "
                      "density field follows the capsule through the "
                      "indicator function; the incremental pressure form "
                      "carries it into the pressure term.",
                      Patterns::Double(1e-3, 1e3));
    prm.add_parameter("Indicator update interval",
                      indicator_interval,
                      "Time steps between recomputations of the indicator "
                      "function and the viscosity and density fields "
                      "(viscosity or density ratio not 1).",
                      Patterns::Integer(1));
    prm.add_parameter("Membrane output interval",
                      vtu_interval,
                      "Simulated time (units of 1/gamma_dot) between "
                      "ParaView files of the membrane; 0 writes none." +
                        ParameterReader::resumable_note,
                      Patterns::Double(0.));
    prm.add_parameter("Fluid output interval",
                      fluid_output_interval,
                      "Simulated time between outputs of the fluid velocity, "
                      "pressure, viscosity and indicator function "
                      "(fluid.xdmf + fluid_NNNN.h5, for ParaView); 0 writes "
                      "none." +
                        ParameterReader::resumable_note,
                      Patterns::Double(0.));
    prm.add_parameter("Averaging window",
                      averaging_window,
                      "Fraction of the run, at its end, over which the "
                      "steady D_xy and theta of summary.txt are averaged." +
                        ParameterReader::resumable_note,
                      Patterns::Double(0.01, 1.));
    prm.leave_subsection();
  }



} // namespace Capsule
