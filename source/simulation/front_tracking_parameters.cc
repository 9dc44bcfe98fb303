#include <capsule/simulation/front_tracking_parameters.h>

namespace Capsule
{
  using namespace dealii;

  void
  FrontTrackingParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Front tracking");
    prm.declare_entry("Kernel",
                      "cosine",
                      Patterns::Selection("cosine|peskin 4-point|linear"),
                      "Regularized delta function for spreading and "
                      "interpolation: cosine (paper eq. 9, support 4h), "
                      "peskin 4-point (support 4h), linear (support 2h).");
    prm.declare_entry("Node advection",
                      "forward Euler",
                      Patterns::Selection("forward Euler|Adams-Bashforth 2"),
                      "Time integration of the membrane nodes: forward Euler "
                      "(first order, as the paper) or Adams-Bashforth 2 "
                      "(second order, same cost: X += dt (3/2 U^n - 1/2 "
                      "U^(n-1))).");
    prm.declare_entry("Viscosity ratio",
                      "1",
                      Patterns::Double(1e-3, 1e3),
                      "lambda = mu_d / mu_c, inner over outer viscosity "
                      "(dimensionless). Not 1: the viscosity field follows "
                      "the capsule through the indicator function.");
    prm.declare_entry("Density ratio",
                      "1",
                      Patterns::Double(1e-3, 1e3),
                      "rho_d / rho_c, inner over outer density "
                      "(dimensionless; the paper's capsules: 1). Not 1: the "
                      "density field follows the capsule through the "
                      "indicator function; the incremental pressure form "
                      "carries it into the pressure term.");
    prm.declare_entry("Indicator update interval",
                      "1",
                      Patterns::Integer(1),
                      "Time steps between recomputations of the indicator "
                      "function and the viscosity and density fields "
                      "(viscosity or density ratio not 1).");
    prm.declare_entry("Membrane output interval",
                      "0.5",
                      Patterns::Double(0.),
                      "Simulated time (units of 1/gamma_dot) between "
                      "ParaView files of the membrane; 0 writes none.");
    prm.declare_entry("Fluid output interval",
                      "1",
                      Patterns::Double(0.),
                      "Simulated time between outputs of the fluid velocity, "
                      "pressure, viscosity and indicator function "
                      "(fluid.xdmf + fluid_NNNN.h5, for ParaView); 0 writes "
                      "none.");
    prm.declare_entry("Averaging window",
                      "0.25",
                      Patterns::Double(0.01, 1.),
                      "Fraction of the run, at its end, over which the "
                      "steady D_xy and theta of summary.txt are averaged.");
    prm.leave_subsection();
  }



  void
  FrontTrackingParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Front tracking");
    kernel                = prm.get("Kernel");
    node_advection        = prm.get("Node advection");
    viscosity_ratio       = prm.get_double("Viscosity ratio");
    indicator_interval    = prm.get_integer("Indicator update interval");
    vtu_interval          = prm.get_double("Membrane output interval");
    fluid_output_interval = prm.get_double("Fluid output interval");
    averaging_window      = prm.get_double("Averaging window");
    prm.leave_subsection();
  }
} // namespace Capsule
