#include <capsule/base/atomic_output_file.h>
#include <capsule/fluid/adaptive/adaptive_writer.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/numerics/data_out.h>


namespace Capsule
{
  using namespace dealii;

  AdaptiveWriter::AdaptiveWriter(const std::string &folder,
                                 const std::string &file_base)
    : folder(folder)
    , file_base(file_base)
  {}



  std::string
  AdaptiveWriter::write(const AdaptiveStepper         &fluid,
                        const AdaptiveGrid            &grid,
                        const AdaptiveStepper::Vector *indicator)
  {
    const auto                            &tria = grid.triangulation();
    const MPI_Comm                         comm = tria.get_communicator();
    std::array<AdaptiveStepper::Vector, 5> ghosted;
    const std::array<const AdaptiveStepper::Vector *, 5> fields = {
      {&fluid.velocity_field()[0],
       &fluid.velocity_field()[1],
       &fluid.velocity_field()[2],
       &fluid.pressure_field(),
       indicator}};
    // DataOut takes a vector only from a vector-valued element: the
    // components go as the scalars u, v, w.
    const std::array<const char *, 5> names = {
      {"u", "v", "w", "pressure", "indicator"}};
    DataOut<3> data_out;
    data_out.attach_dof_handler(grid.dof_handler());
    for (unsigned int f = 0; f < fields.size(); ++f)
      if (fields[f] != nullptr)
        {
          ghosted[f].reinit(grid.locally_owned_dofs(),
                            grid.locally_relevant_dofs(),
                            comm);
          ghosted[f] = *fields[f];
          data_out.add_data_vector(ghosted[f], names[f]);
        }
    dealii::Vector<float> level(tria.n_active_cells()),
      rank(tria.n_active_cells());
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          level[cell->active_cell_index()] = cell->level();
          rank[cell->active_cell_index()]  = cell->subdomain_id();
        }
    data_out.add_data_vector(level, "level");
    data_out.add_data_vector(rank, "rank");
    data_out.build_patches();
    const std::string record = data_out.write_vtu_with_pvtu_record(
      folder + "/", file_base, written.size(), comm, 4, 0);
    written.emplace_back(fluid.time(), record);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      write_collection();
    return record;
  }



  void
  AdaptiveWriter::write_collection() const
  {
    AtomicOutputFile pvd(folder + "/" + file_base + ".pvd");
    DataOutBase::write_pvd_record(pvd.stream(), written);
    pvd.commit();
  }



  void
  AdaptiveWriter::save(Checkpoint &checkpoint) const
  {
    std::vector<double> times;
    for (const auto &[time, name] : written)
      times.push_back(time);
    checkpoint.set("fluid_writer.times", times);
  }



  void
  AdaptiveWriter::load(const Checkpoint &checkpoint, const MPI_Comm comm)
  {
    const auto &times = checkpoint.get("fluid_writer.times");
    written.clear();
    // write_vtu_with_pvtu_record()'s names: FILE_BASE_NNNN.pvtu.
    for (std::size_t n = 0; n < times.size(); ++n)
      written.emplace_back(times[n],
                           file_base + "_" + Utilities::int_to_string(n, 4) +
                             ".pvtu");
    if (!written.empty() && Utilities::MPI::this_mpi_process(comm) == 0)
      write_collection();
  }
} // namespace Capsule
