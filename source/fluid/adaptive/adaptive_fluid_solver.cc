#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>
#include <capsule/fluid/adaptive/adaptive_node_coupling.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace Capsule
{
  namespace
  {
    /** The files AdaptiveGrid::save() may write for @p base. */
    std::vector<std::string>
    mesh_files(const std::string &base)
    {
      return {base,
              base + ".info",
              base + "_fixed.data",
              base + "_variable.data"};
    }
  } // namespace



  AdaptiveFluidSolver::AdaptiveFluidSolver(MPI_Comm               communicator,
                                           const FluidParameters &parameters,
                                           const unsigned int   kernel_support,
                                           dealii::TimerOutput *timer)
    : FluidSolver(communicator, timer)
    , parameters(checked_time_step(parameters))
    , mesh(communicator,
           parameters.extent,
           parameters.n_cells,
           parameters.periodic(),
           parameters.finest_level,
           kernel_support,
           parameters.band_margin)
    , adaptive_stepper(mesh, this->parameters, &timer_output)
    , kernel_support(kernel_support)
  {}



  std::unique_ptr<NodeCoupling>
  AdaptiveFluidSolver::make_coupling(const Kernel &kernel)
  {
    if (kernel.support() > kernel_support)
      throw std::logic_error(
        "AdaptiveFluidSolver::make_coupling: the kernel's support " +
        std::to_string(kernel.support()) + " is wider than the band's " +
        std::to_string(kernel_support) + " it was built for");
    return std::make_unique<AdaptiveNodeCoupling>(*this, kernel);
  }



  FluidSolver::StepReport
  AdaptiveFluidSolver::step()
  {
    // The step updates the fields in place: a failure leaves no whole
    // step to write a checkpoint of.
    SolveReport report;
    try
      {
        report = adaptive_stepper.step();
      }
    catch (const std::exception &e)
      {
        throw StateLost(e.what());
      }
    double norm = 0;
    for (const Vector &u : adaptive_stepper.velocity_field())
      norm += u.l2_norm();
    if (!std::isfinite(norm))
      throw StateLost("the fluid velocity is not finite (t = " +
                      std::to_string(adaptive_stepper.time()) +
                      "); try a smaller time step.");
    return {report.iterations, report.residual};
  }



  void
  AdaptiveFluidSolver::refine(const Eigen::Matrix3Xd &positions)
  {
    dealii::TimerOutput::Scope scope(timer_output, "re-mesh");
    bool                       adapted = false;
    try
      {
        adapted = adaptive_stepper.refine(positions);
      }
    catch (const std::exception &e)
      {
        throw StateLost(e.what());
      }
    if (adapted)
      {
        ++changes;
        if (refined)
          ++remeshes;
      }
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



  std::string
  AdaptiveFluidSolver::stokes_iterations(bool) const
  {
    return "GMRES";
  }



  MPI_Comm
  AdaptiveFluidSolver::get_communicator() const
  {
    return mesh.triangulation().get_communicator();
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
        for (const Vector &u : adaptive_stepper.velocity_field())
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



  double
  AdaptiveFluidSolver::wall_shear_rate() const
  {
    return adaptive_stepper.wall_shear_rate();
  }



  std::vector<std::string>
  AdaptiveFluidSolver::write_distributed_state(const std::string &folder,
                                               const unsigned int step)
  {
    const std::string name = "checkpoint_mesh_" + std::to_string(step);
    // The same step's state is on disk already (a final checkpoint at a
    // step of the cadence): rewriting it would put at risk the files the
    // current checkpoint names.
    if (name == saved_mesh)
      return {};
    const std::filesystem::path base = std::filesystem::path(folder) / name;
    const MPI_Comm              comm = get_communicator();
    const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    // Left by a write that was killed (no checkpoint names it): MPI-IO
    // would write over it without truncating.
    std::error_code ec;
    if (root)
      for (const auto &file : mesh_files(base.string()))
        std::filesystem::remove(file, ec);
    MPI_Barrier(comm);
    adaptive_stepper.save(base.string());
    // The root's sizes, of files it has closed (it writes the .info file
    // alone), for the root's save().
    saved_bytes.clear();
    if (root)
      for (const auto &file : mesh_files(base.string()))
        {
          const auto size = std::filesystem::file_size(file, ec);
          saved_bytes.push_back(ec ? -1. : double(size));
        }
    std::vector<std::string> superseded;
    if (!saved_mesh.empty())
      superseded = mesh_files(saved_mesh);
    saved_mesh = name;
    return superseded;
  }



  void
  AdaptiveFluidSolver::save(Checkpoint &checkpoint) const
  {
    if (saved_mesh.empty())
      throw std::logic_error("AdaptiveFluidSolver::save() needs the files of "
                             "write_distributed_state() first.");
    checkpoint.set_text("fluid.mesh", saved_mesh);
    checkpoint.set("fluid.mesh_bytes", saved_bytes);
    const Eigen::Matrix3Xd &positions = mesh.adapted_positions();
    checkpoint.set("fluid.mesh_positions", positions.data(), positions.size());
    checkpoint.set_scalar("fluid.remeshes", remeshes);
    checkpoint.set_scalar("fluid.time", adaptive_stepper.time());
  }



  void
  AdaptiveFluidSolver::load(const Checkpoint &checkpoint)
  {
    const std::string           name = checkpoint.get_text("fluid.mesh");
    const std::filesystem::path base =
      std::filesystem::path(checkpoint.folder()) / name;
    const std::vector<std::string> files = mesh_files(base.string());
    const auto &bytes = checkpoint.get("fluid.mesh_bytes", files.size());
    for (std::size_t f = 0; f < files.size(); ++f)
      if (bytes[f] >= 0)
        {
          std::error_code ec;
          const auto      size = std::filesystem::file_size(files[f], ec);
          if (ec || double(size) != bytes[f])
            throw std::runtime_error(
              "the checkpoint's mesh file <" + files[f] + "> is " +
              (ec ? std::string("missing") :
                    "of " + std::to_string(size) + " bytes, not " +
                      std::to_string(std::llround(bytes[f]))) +
              ": it cannot be resumed.");
        }
    const auto &positions = checkpoint.get("fluid.mesh_positions");
    adaptive_stepper.load(base.string(),
                          Eigen::Map<const Eigen::Matrix3Xd>(
                            positions.data(), 3, positions.size() / 3),
                          checkpoint.get_scalar("fluid.time"));
    remeshes =
      static_cast<unsigned int>(checkpoint.get_scalar("fluid.remeshes"));
    refined     = true;
    saved_mesh  = name;
    saved_bytes = bytes;
    ++changes;
    // Mesh files no checkpoint names, left by a run killed between writing
    // its checkpoint and removing the superseded mesh: nothing will read
    // them, and no later checkpoint would remove them.
    if (dealii::Utilities::MPI::this_mpi_process(get_communicator()) == 0)
      {
        const std::regex stale(
          "(checkpoint_mesh_[0-9]+)(|\\.info|_fixed\\.data|_variable\\.data)");
        std::error_code                    ec;
        std::smatch                        match;
        std::vector<std::filesystem::path> garbage;
        for (const auto &entry :
             std::filesystem::directory_iterator(checkpoint.folder(), ec))
          {
            const std::string file = entry.path().filename().string();
            if (std::regex_match(file, match, stale) && match[1] != name)
              garbage.push_back(entry.path());
          }
        for (const auto &file : garbage)
          std::filesystem::remove(file, ec);
      }
  }



  std::array<AdaptiveFluidSolver::Vector, 3> &
  AdaptiveFluidSolver::reset_force()
  {
    return adaptive_stepper.reset_force(parameters.body_force);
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



  unsigned int
  AdaptiveFluidSolver::mesh_changes() const
  {
    return changes;
  }
} // namespace Capsule
