#include <capsule/fluid/adaptive_fluid_solver.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace Capsule
{
  namespace
  {
    /** The largest kernel support (cosine, Peskin, B-spline): the band
     * serves every kernel. */
    constexpr unsigned int band_half_width = 2;
  } // namespace



  AdaptiveFluidSolver::AdaptiveFluidSolver(MPI_Comm               communicator,
                                           const FluidParameters &parameters,
                                           dealii::TimerOutput   *timer)
    : FluidSolver(communicator, timer)
    , parameters(checked_time_step(parameters))
    , mesh(communicator,
           parameters.extent,
           parameters.n_cells,
           parameters.periodic(),
           parameters.finest_level,
           band_half_width,
           parameters.band_margin)
    , adaptive_stepper(mesh, this->parameters, &timer_output)
  {}



  FluidSolver::StepReport
  AdaptiveFluidSolver::step()
  {
    const SolveReport report = adaptive_stepper.step();
    double            norm   = 0;
    for (const Vector &u : adaptive_stepper.velocity)
      norm += u.l2_norm();
    if (!std::isfinite(norm))
      throw std::runtime_error("the fluid velocity is not finite (t = " +
                               std::to_string(adaptive_stepper.time()) +
                               "); try a smaller time step.");
    return {report.iterations, report.residual};
  }



  void
  AdaptiveFluidSolver::refine(const Eigen::Matrix3Xd &positions)
  {
    dealii::TimerOutput::Scope scope(timer_output, "re-mesh");
    if (adaptive_stepper.refine(positions) && refined)
      ++remeshes;
    refined = true;
  }



  std::string
  AdaptiveFluidSolver::mesh_summary() const
  {
    std::ostringstream out;
    out << mesh.triangulation().n_global_active_cells() << " cells, "
        << mesh.dof_handler().n_dofs() << " vertices per component, levels 0-"
        << mesh.finest_level() << " (finest h " << mesh.finest_spacing(0)
        << "), " << remeshes << " re-meshes, " << mesh.partition_summary();
    return out.str();
  }



  MPI_Comm
  AdaptiveFluidSolver::get_communicator() const
  {
    return mesh.triangulation().get_communicator();
  }



  bool
  AdaptiveFluidSolver::supports_checkpoints() const
  {
    return false;
  }



  double
  AdaptiveFluidSolver::time() const
  {
    return adaptive_stepper.time();
  }



  double
  AdaptiveFluidSolver::convective_time_step_limit() const
  {
    double u2 = 0;
    for (const auto dof : mesh.locally_owned_dofs())
      {
        double s = 0;
        for (const Vector &u : adaptive_stepper.velocity)
          s += u[dof] * u[dof];
        u2 = std::max(u2, s);
      }
    u2           = dealii::Utilities::MPI::max(u2, get_communicator());
    double h_min = mesh.finest_spacing(0);
    for (unsigned int d = 1; d < 3; ++d)
      h_min = std::min(h_min, mesh.finest_spacing(d));
    return convective_limit(h_min,
                            std::sqrt(u2),
                            parameters.viscosity,
                            parameters.density());
  }



  double
  AdaptiveFluidSolver::max_divergence()
  {
    return adaptive_stepper.max_divergence();
  }



  void
  AdaptiveFluidSolver::save(Checkpoint &) const
  {
    throw std::logic_error("checkpoints of the adaptive mesh are not "
                           "implemented ('Grid arrangement = adaptive').");
  }



  void
  AdaptiveFluidSolver::load(const Checkpoint &)
  {
    throw std::logic_error("checkpoints of the adaptive mesh are not "
                           "implemented ('Grid arrangement = adaptive').");
  }



  std::array<AdaptiveFluidSolver::Vector, 3> &
  AdaptiveFluidSolver::reset_force()
  {
    for (unsigned int c = 0; c < 3; ++c)
      adaptive_stepper.force[c] = parameters.body_force[c];
    return adaptive_stepper.force;
  }



  const AdaptiveStepper &
  AdaptiveFluidSolver::stepper() const
  {
    return adaptive_stepper;
  }



  FiniteElementPressure &
  AdaptiveFluidSolver::pressure_operators()
  {
    return adaptive_stepper.operators();
  }



  void
  AdaptiveFluidSolver::set_material(const MaterialModel &material,
                                    const Vector        &indicator)
  {
    viscosity.reinit(indicator, true);
    for (const auto dof : mesh.locally_owned_dofs())
      viscosity[dof] = material.viscosity(indicator[dof]);
    viscosity.compress(dealii::VectorOperation::insert);
    adaptive_stepper.set_viscosity(viscosity);
  }



  const AdaptiveGrid &
  AdaptiveFluidSolver::grid() const
  {
    return mesh;
  }



  unsigned int
  AdaptiveFluidSolver::n_remeshes() const
  {
    return remeshes;
  }
} // namespace Capsule
