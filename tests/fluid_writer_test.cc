// The fluid's XDMF/HDF5 output: datasets of the right shape hold the
// lattice fields on every grid vertex (periodic copies repeat the first
// point), the XDMF collection names each file and time, and no temporary
// file is left behind.
#include <capsule/fluid/lattice/fluid_writer.h>

#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scratch_folder.h"

using namespace Capsule;

namespace
{
  /** A dataset's dimensions and values. */
  std::pair<std::vector<hsize_t>, std::vector<double>>
  read(const std::string &filename, const std::string &name)
  {
    const hid_t file = H5Fopen(filename.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(file, 0) << filename;
    const hid_t          set   = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    const hid_t          space = H5Dget_space(set);
    std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    std::size_t n = 1;
    for (const hsize_t d : dims)
      n *= d;
    std::vector<double> data(n);
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
    H5Sclose(space);
    H5Dclose(set);
    H5Fclose(file);
    return {dims, data};
  }
} // namespace

TEST(FluidWriter, FieldsOnAllVerticesAndTheCollection)
{
  const std::string folder = CapsuleTest::scratch_folder("fluid_writer");
  // x, z periodic (4 and 2 cells: 4 and 2 points), y walls (3 cells, 4
  // points).
  const LatticeLayout layout({{4, 3, 2}}, {{true, false, true}}, {{1, 2, 3}});
  const auto value = [](unsigned int i, unsigned int j, unsigned int k) {
    return i + 10. * j + 100. * k;
  };
  std::array<std::vector<double>, 3> velocity;
  std::vector<double> pressure(layout.size()), viscosity(layout.size(), 2.);
  for (auto &v : velocity)
    v.resize(layout.size());
  for (unsigned int k = 0; k < 2; ++k)
    for (unsigned int j = 0; j < 4; ++j)
      for (unsigned int i = 0; i < 4; ++i)
        {
          const std::size_t q = layout.index(i, j, k);
          for (unsigned int d = 0; d < 3; ++d)
            velocity[d][q] = value(i, j, k) + 1000. * d;
          pressure[q] = -value(i, j, k);
        }
  FluidWriter writer(folder, "fluid", layout, {{-2., -3., -3.}});
  writer.write(0., velocity, pressure, viscosity, {});
  writer.write(0.5, velocity, pressure, viscosity, pressure);

  const auto [vdims, v] = read(folder + "/fluid_0001.h5", "velocity");
  EXPECT_EQ(vdims, (std::vector<hsize_t>{3, 4, 5, 3}));
  const auto [pdims, p] = read(folder + "/fluid_0001.h5", "pressure");
  EXPECT_EQ(pdims, (std::vector<hsize_t>{3, 4, 5}));
  const auto [idims, indicator] = read(folder + "/fluid_0001.h5", "indicator");
  EXPECT_EQ(indicator, p);
  for (unsigned int k = 0; k < 3; ++k)
    for (unsigned int j = 0; j < 4; ++j)
      for (unsigned int i = 0; i < 5; ++i)
        {
          const std::size_t vertex   = i + 5 * (j + 4 * k);
          const double      expected = value(i % 4, j, k % 2);
          EXPECT_EQ(p[vertex], -expected);
          for (unsigned int d = 0; d < 3; ++d)
            EXPECT_EQ(v[3 * vertex + d], expected + 1000. * d);
        }

  std::ifstream      xdmf(folder + "/fluid.xdmf");
  std::ostringstream text;
  text << xdmf.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("<Time Value=\"0.5\"/>"), std::string::npos);
  EXPECT_NE(s.find("Dimensions=\"3 4 5 3\""), std::string::npos);
  EXPECT_NE(s.find("fluid_0000.h5:/velocity"), std::string::npos);
  EXPECT_NE(s.find("fluid_0001.h5:/indicator"), std::string::npos);
  EXPECT_EQ(s.find("fluid_0000.h5:/indicator"), std::string::npos);
  EXPECT_NE(s.find("-3 -3 -2"), std::string::npos); // origin, z y x
  EXPECT_NE(s.find("3 2 1"), std::string::npos);    // spacing, z y x
  for (const auto &entry : std::filesystem::directory_iterator(folder))
    EXPECT_NE(entry.path().extension(), ".partial") << entry.path();
}

TEST(FluidWriter, CellFieldsOfTheStaggeredGridAsCellData)
{
  const std::string folder = CapsuleTest::scratch_folder("fluid_writer_cells");
  // 4 x 3 x 2 cells, y walls: 4 x 4 x 2 vertex points, 4 x 3 x 2 cells.
  const LatticeLayout layout({{4, 3, 2}}, {{true, false, true}}, {{1, 2, 3}});
  const LatticeLayout cells =
    LatticeLayout::with_points({{4, 3, 2}}, {{true, false, true}}, {{1, 2, 3}});
  std::array<std::vector<double>, 3> velocity;
  for (auto &v : velocity)
    v.assign(layout.size(), 1.);
  const std::vector<double> vertex(layout.size(), 0.);
  std::vector<double>       pressure(cells.size()), divergence(cells.size());
  for (std::size_t q = 0; q < cells.size(); ++q)
    {
      pressure[q]   = q;
      divergence[q] = -1e-3 * q;
    }
  FluidWriter writer(folder, "fluid", layout, {{0., 0., 0.}}, &cells);
  EXPECT_THROW(writer.write(0., velocity, vertex, vertex, {}),
               std::logic_error);
  writer.write(0., velocity, vertex, vertex, {}, &pressure, &divergence);

  const auto [pdims, p] = read(folder + "/fluid_0000.h5", "cell_pressure");
  EXPECT_EQ(pdims, (std::vector<hsize_t>{2, 3, 4}));
  EXPECT_EQ(p, pressure); // x fastest, as the lattice
  const auto [ddims, d] = read(folder + "/fluid_0000.h5", "divergence");
  EXPECT_EQ(d, divergence);

  std::ifstream      xdmf(folder + "/fluid.xdmf");
  std::ostringstream text;
  text << xdmf.rdbuf();
  const std::string s = text.str();
  // The mesh has 3 x 4 x 5 vertices (z y x), so 2 x 3 x 4 cells.
  EXPECT_NE(s.find("Dimensions=\"3 4 5\""), std::string::npos);
  EXPECT_NE(s.find("Center=\"Cell\">\n     <DataItem Dimensions=\"2 3 4\""),
            std::string::npos);
  EXPECT_NE(s.find("fluid_0000.h5:/divergence"), std::string::npos);
}
