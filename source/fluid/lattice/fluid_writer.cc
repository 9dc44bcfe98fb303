#include <capsule/base/atomic_output_file.h>
#include <capsule/fluid/lattice/fluid_writer.h>

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <stdexcept>

namespace Capsule
{
  namespace
  {
    /** Adds one dataset of doubles to an open HDF5 file. */
    void
    write_dataset(const hid_t                 file,
                  const std::string          &filename,
                  const std::string          &name,
                  const std::vector<hsize_t> &dimensions,
                  const std::vector<double>  &data)
    {
      const hid_t space =
        H5Screate_simple(dimensions.size(), dimensions.data(), nullptr);
      const hid_t  set = H5Dcreate2(file,
                                   name.c_str(),
                                   H5T_NATIVE_DOUBLE,
                                   space,
                                   H5P_DEFAULT,
                                   H5P_DEFAULT,
                                   H5P_DEFAULT);
      const herr_t status =
        set < 0 ?
          -1 :
          H5Dwrite(
            set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
      if (set >= 0)
        H5Dclose(set);
      H5Sclose(space);
      if (status < 0)
        throw std::runtime_error("cannot write the dataset '" + name + "' to " +
                                 filename + ".");
    }
  } // namespace



  FluidWriter::FluidWriter(const std::string           &folder,
                           const std::string           &basename,
                           const LatticeLayout         &layout,
                           const std::array<double, 3> &lower_corner,
                           const LatticeLayout         *cells)
    : folder(folder)
    , basename(basename)
    , layout(layout)
    , cells(cells)
    , origin(lower_corner)
  {
    std::size_t n = 1;
    for (unsigned int d = 0; d < 3; ++d)
      {
        n_vertices[d] = layout.n_points(d) + (layout.is_periodic(d) ? 1 : 0);
        n *= n_vertices[d];
      }
    vector_buffer.resize(3 * n);
    scalar_buffer.resize(n);
  }



  void
  FluidWriter::expand(const std::vector<double> &field,
                      const unsigned int         components,
                      const unsigned int         component,
                      std::vector<double>       &out) const
  {
    std::size_t v = 0;
    for (unsigned int k = 0; k < n_vertices[2]; ++k)
      for (unsigned int j = 0; j < n_vertices[1]; ++j)
        for (unsigned int i = 0; i < n_vertices[0]; ++i, ++v)
          out[components * v + component] =
            field[layout.index(i % layout.n_points(0),
                               j % layout.n_points(1),
                               k % layout.n_points(2))];
  }



  void
  FluidWriter::write(const double                              time,
                     const std::array<std::vector<double>, 3> &velocity,
                     const std::vector<double>                &pressure,
                     const std::vector<double>                &viscosity,
                     const std::vector<double>                &indicator,
                     const std::vector<double> *const          cell_pressure,
                     const std::vector<double> *const          cell_divergence)
  {
    if (cells != nullptr &&
        (cell_pressure == nullptr || cell_pressure->size() != cells->size() ||
         cell_divergence == nullptr ||
         cell_divergence->size() != cells->size()))
      throw std::logic_error(
        "FluidWriter::write: the cell fields do not fit the cell lattice.");
    const std::string name      = file_name(written.size());
    const std::string filename  = folder + "/" + name;
    const std::string temporary = filename + ".partial";

    const hid_t file =
      H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0)
      throw std::runtime_error("cannot create the HDF5 file " + temporary +
                               ".");
    const std::vector<hsize_t> scalar{n_vertices[2],
                                      n_vertices[1],
                                      n_vertices[0]};
    const std::vector<hsize_t> vector{n_vertices[2],
                                      n_vertices[1],
                                      n_vertices[0],
                                      3};
    try
      {
        for (unsigned int d = 0; d < 3; ++d)
          expand(velocity[d], 3, d, vector_buffer);
        write_dataset(file, filename, "velocity", vector, vector_buffer);
        expand(pressure, 1, 0, scalar_buffer);
        write_dataset(file, filename, "pressure", scalar, scalar_buffer);
        expand(viscosity, 1, 0, scalar_buffer);
        write_dataset(file, filename, "viscosity", scalar, scalar_buffer);
        if (!indicator.empty())
          {
            expand(indicator, 1, 0, scalar_buffer);
            write_dataset(file, filename, "indicator", scalar, scalar_buffer);
          }
        if (cells != nullptr)
          {
            // The lattice order (x fastest) is the dataset's: no copy.
            const std::vector<hsize_t> cell{cells->n_points(2),
                                            cells->n_points(1),
                                            cells->n_points(0)};
            write_dataset(
              file, filename, "cell_pressure", cell, *cell_pressure);
            write_dataset(file, filename, "divergence", cell, *cell_divergence);
          }
      }
    catch (...)
      {
        H5Fclose(file);
        std::filesystem::remove(temporary);
        throw;
      }
    if (H5Fclose(file) < 0)
      throw std::runtime_error("cannot close the HDF5 file " + temporary + ".");
    std::filesystem::rename(temporary, filename);
    written.emplace_back(time, name, !indicator.empty());
    write_collection();
  }



  void
  FluidWriter::write_collection() const
  {
    AtomicOutputFile  file(folder + "/" + basename + ".xdmf");
    std::ostream     &out  = file.stream();
    const std::string dims = std::to_string(n_vertices[2]) + " " +
                             std::to_string(n_vertices[1]) + " " +
                             std::to_string(n_vertices[0]);
    const std::string cell_dims = std::to_string(n_vertices[2] - 1) + " " +
                                  std::to_string(n_vertices[1] - 1) + " " +
                                  std::to_string(n_vertices[0] - 1);
    out << std::setprecision(12)
        << "<?xml version=\"1.0\" ?>\n"
           "<Xdmf Version=\"2.0\">\n <Domain>\n"
           "  <Grid Name=\"fluid\" GridType=\"Collection\" "
           "CollectionType=\"Temporal\">\n";
    for (const auto &[time, name, has_indicator] : written)
      {
        out << "   <Grid Name=\"fluid\" GridType=\"Uniform\">\n"
            << "    <Time Value=\"" << time << "\"/>\n"
            << "    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\""
            << dims << "\"/>\n"
            << "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
            << "     <DataItem Dimensions=\"3\" NumberType=\"Float\" "
               "Precision=\"8\" Format=\"XML\">"
            << origin[2] << ' ' << origin[1] << ' ' << origin[0]
            << "</DataItem>\n"
            << "     <DataItem Dimensions=\"3\" NumberType=\"Float\" "
               "Precision=\"8\" Format=\"XML\">"
            << layout.spacing(2) << ' ' << layout.spacing(1) << ' '
            << layout.spacing(0) << "</DataItem>\n"
            << "    </Geometry>\n";
        const auto attribute = [&](const std::string &field,
                                   const bool         vec,
                                   const bool         on_cells = false) {
          out << "    <Attribute Name=\"" << field << "\" AttributeType=\""
              << (vec ? "Vector" : "Scalar") << "\" Center=\""
              << (on_cells ? "Cell" : "Node") << "\">\n"
              << "     <DataItem Dimensions=\"" << (on_cells ? cell_dims : dims)
              << (vec ? " 3" : "")
              << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
              << name << ":/" << field << "</DataItem>\n    </Attribute>\n";
        };
        attribute("velocity", true);
        attribute("pressure", false);
        attribute("viscosity", false);
        if (has_indicator)
          attribute("indicator", false);
        if (cells != nullptr)
          {
            attribute("cell_pressure", false, true);
            attribute("divergence", false, true);
          }
        out << "   </Grid>\n";
      }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
    file.commit();
  }



  std::string
  FluidWriter::file_name(const std::size_t n) const
  {
    char name[64];
    std::snprintf(name, sizeof(name), "%s_%04zu.h5", basename.c_str(), n);
    return name;
  }



  void
  FluidWriter::save(Checkpoint &checkpoint) const
  {
    std::vector<double> times, indicator;
    for (const auto &[time, name, has_indicator] : written)
      {
        times.push_back(time);
        indicator.push_back(has_indicator ? 1. : 0.);
      }
    checkpoint.set("fluid_writer.times", times);
    checkpoint.set("fluid_writer.indicator", indicator);
  }



  void
  FluidWriter::load(const Checkpoint &checkpoint)
  {
    const auto &times = checkpoint.get("fluid_writer.times");
    const auto &indicator =
      checkpoint.get("fluid_writer.indicator", times.size());
    written.clear();
    for (std::size_t n = 0; n < times.size(); ++n)
      written.emplace_back(times[n], file_name(n), indicator[n] != 0.);
    if (!written.empty())
      write_collection();
  }
} // namespace Capsule
