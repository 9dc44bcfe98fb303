// The membrane mesh: icosphere counts and geometry, the Gmsh reader, and
// the validator's messages for each defect.
#include <capsule/base/input_error.h>
#include <capsule/membrane/membrane_parameters.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>

#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "scratch_folder.h"

using namespace Capsule;
using Triangles = std::vector<std::array<unsigned int, 3>>;

namespace
{
  /** Writes @p vertices and @p triangles as a Gmsh MSH 2.2 ASCII file,
   * with a stray geometry point first, as Gmsh writes them. */
  std::string
  write_msh(const std::string      &name,
            const Eigen::Matrix3Xd &vertices,
            const Triangles        &triangles)
  {
    static const std::string folder = CapsuleTest::scratch_folder("shell_mesh");
    const std::string        filename = folder + "/" + name;
    std::ofstream            out(filename);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n"
        << vertices.cols() + 1 << "\n";
    out << "1 100 100 100\n";
    for (int i = 0; i < vertices.cols(); ++i)
      out << i + 2 << ' ' << vertices(0, i) << ' ' << vertices(1, i) << ' '
          << vertices(2, i) << "\n";
    out << "$EndNodes\n$Elements\n" << triangles.size() + 1 << "\n";
    out << "1 15 2 0 1 1\n";
    for (unsigned int t = 0; t < triangles.size(); ++t)
      out << t + 2 << " 2 2 0 1 " << triangles[t][0] + 2 << ' '
          << triangles[t][1] + 2 << ' ' << triangles[t][2] + 2 << "\n";
    out << "$EndElements\n";
    return filename;
  }

  /** The InputError message of reading the arrays written as a Gmsh file,
   * or "". The file numbers nodes from 2 and elements from 2 (the stray
   * point and its element come first), so messages name index + 2. */
  std::string
  error_of(const Eigen::Matrix3Xd &vertices, const Triangles &triangles)
  {
    const std::string file =
      write_msh("capsule_defect.msh", vertices, triangles);
    std::string message;
    try
      {
        ShellMeshFactory::read_gmsh(file);
      }
    catch (const InputError &e)
      {
        message = e.what();
      }
    std::filesystem::remove(file);
    return message;
  }
} // namespace

TEST(ShellMesh, IcosphereCountsAndGeometry)
{
  for (unsigned int n = 0; n <= 6; ++n)
    {
      const double       R      = 2.;
      const ShellMesh    mesh   = ShellMeshFactory::icosphere(n, R);
      const unsigned int four_n = 1u << (2 * n);
      EXPECT_EQ(mesh.n_nodes(), 10 * four_n + 2);
      EXPECT_EQ(mesh.n_triangles(), 20 * four_n);
      EXPECT_EQ(mesh.reference_triangulation().n_active_cells(),
                mesh.n_triangles());
      EXPECT_LT((mesh.reference_positions().colwise().norm().array() - R)
                  .abs()
                  .maxCoeff(),
                1e-14);
      EXPECT_TRUE(mesh.current_positions == mesh.reference_positions());
    }
  // The flat arrays follow the triangulation's cells, outward oriented.
  const ShellMesh mesh = ShellMeshFactory::icosphere(3, 1.);
  unsigned int    e    = 0;
  for (const auto &cell :
       mesh.reference_triangulation().active_cell_iterators())
    {
      for (unsigned int v = 0; v < 3; ++v)
        EXPECT_EQ(cell->vertex_index(v), mesh.triangles()[e][v]);
      ++e;
    }
  EXPECT_GT(ShapeDiagnostics(mesh, mesh.reference_positions()).volume, 0.);
}

TEST(ShellMesh, VolumeGradientIsTheVolumesDerivative)
{
  // A perturbed spheroid far from the origin: the volume is the divergence
  // theorem's (ShapeDiagnostics) and the same at the origin, the gradient
  // the volume's central differences, its sum zero (translation) and its
  // moment x . grad V three times the volume (V is cubic in x).
  const ShellMesh  mesh = ShellMeshFactory::icosphere(2, 1.);
  Eigen::Matrix3Xd x    = mesh.reference_positions();
  x.row(2) *= 1.3;
  for (unsigned int i = 0; i < x.cols(); ++i)
    x.col(i) *= 1. + 0.05 * std::sin(3. * i);
  const Eigen::Vector3d shift(100., -50., 30.);
  Eigen::Matrix3Xd      far = x.colwise() + shift, gradient, at_origin;
  const double          v   = mesh.volume_gradient(far, gradient);
  EXPECT_NEAR(v / ShapeDiagnostics(mesh, x).volume, 1., 1e-12);
  EXPECT_NEAR(mesh.volume_gradient(x, at_origin) / v, 1., 1e-12);
  EXPECT_LT((gradient - at_origin).norm(), 1e-12 * gradient.norm());
  EXPECT_LT(gradient.rowwise().sum().norm(), 1e-12 * gradient.norm());
  EXPECT_NEAR((x.array() * at_origin.array()).sum() / (3. * v), 1., 1e-12);
  // V is linear in each node's position: central differences are exact
  // but for round-off.
  const double     step = 1e-3;
  Eigen::Matrix3Xd ignored;
  double           worst = 0;
  for (unsigned int i = 0; i < x.cols(); i += 7)
    for (unsigned int c = 0; c < 3; ++c)
      {
        Eigen::Matrix3Xd plus = x, minus = x;
        plus(c, i) += step;
        minus(c, i) -= step;
        const double difference = (mesh.volume_gradient(plus, ignored) -
                                   mesh.volume_gradient(minus, ignored)) /
                                  (2. * step);
        worst = std::max(worst, std::abs(difference - at_origin(c, i)));
      }
  EXPECT_LT(worst, 1e-8 * gradient.colwise().norm().maxCoeff());
}

TEST(ShellMesh, CreateTranslatesToCentre)
{
  MembraneParameters parameters;
  parameters.icosphere_level = 2;
  parameters.radius          = 0.5;
  parameters.center          = {{1., -2., 3.}};
  const ShellMesh       mesh = ShellMeshFactory::create(parameters);
  const Eigen::Vector3d mean = mesh.reference_positions().rowwise().mean();
  EXPECT_LT((mean - Eigen::Vector3d(1., -2., 3.)).norm(), 1e-14);
}

TEST(ShellMesh, CreateRotatesAboutTheCentre)
{
  // 90 degrees about x takes the red cell's axis z to -y: its thickness is
  // then the extent in y, the disc spans x and z; the reference turns with
  // it, so the cell is stress-free in its new orientation.
  MembraneParameters parameters;
  parameters.icosphere_level = 3;
  parameters.mesh_source     = "biconcave";
  parameters.center          = {{0.5, 0., -1.}};
  const ShellMesh upright    = ShellMeshFactory::create(parameters);
  parameters.rotation        = {{90., 0., 0.}};
  const ShellMesh turned     = ShellMeshFactory::create(parameters);
  const auto      extent     = [](const ShellMesh &m, const int d) {
    return m.reference_positions().row(d).maxCoeff() -
           m.reference_positions().row(d).minCoeff();
  };
  EXPECT_NEAR(extent(turned, 1), extent(upright, 2), 1e-12);
  EXPECT_NEAR(extent(turned, 2), extent(upright, 1), 1e-12);
  EXPECT_NEAR(extent(turned, 0), extent(upright, 0), 1e-12);
  const Eigen::Vector3d mean = turned.reference_positions().rowwise().mean();
  EXPECT_LT((mean - Eigen::Vector3d(0.5, 0., -1.)).norm(), 1e-14);
  EXPECT_LT((turned.current_positions - turned.reference_positions())
              .cwiseAbs()
              .maxCoeff(),
            1e-14);
  // Three rotations keep every node's distance from the centre.
  parameters.rotation   = {{30., -45., 120.}};
  const ShellMesh any   = ShellMeshFactory::create(parameters);
  const auto      radii = [](const ShellMesh &m) {
    const Eigen::Matrix3Xd &x = m.reference_positions();
    return Eigen::VectorXd((x.colwise() - x.rowwise().mean()).colwise().norm());
  };
  EXPECT_LT((radii(any) - radii(upright)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ShellMesh, GmshRoundTrip)
{
  const ShellMesh   sphere = ShellMeshFactory::icosphere(2, 1.);
  const std::string file   = write_msh("capsule_roundtrip.msh",
                                     sphere.reference_positions(),
                                     sphere.triangles());
  const ShellMesh   read   = ShellMeshFactory::read_gmsh(file);
  EXPECT_EQ(read.n_nodes(), sphere.n_nodes()); // the stray point is dropped
  EXPECT_EQ(read.n_triangles(), sphere.n_triangles());
  EXPECT_NEAR(ShapeDiagnostics(read, read.reference_positions()).volume,
              ShapeDiagnostics(sphere, sphere.reference_positions()).volume,
              1e-5);
  std::filesystem::remove(file);
}

TEST(ShellMesh, ReaderRejectsDefectsWithTheirNames)
{
  const ShellMesh sphere = ShellMeshFactory::icosphere(1, 1.);
  const auto     &X      = sphere.reference_positions();

  Triangles open = sphere.triangles();
  open.pop_back();
  const std::string open_file = write_msh("capsule_open.msh", X, open);
  try
    {
      ShellMeshFactory::read_gmsh(open_file);
      ADD_FAILURE() << "open mesh accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("is not closed"), std::string::npos)
        << e.what();
      EXPECT_NE(std::string(e.what()).find(open_file), std::string::npos);
    }
  std::filesystem::remove(open_file);

  Triangles inverted = sphere.triangles();
  std::swap(inverted[17][1], inverted[17][2]);
  const std::string message = error_of(X, inverted);
  EXPECT_NE(message.find("not consistently oriented"), std::string::npos)
    << message;
  EXPECT_NE(message.find("triangle 19 "), std::string::npos) << message;

  Triangles all_inverted = sphere.triangles();
  for (auto &t : all_inverted)
    std::swap(t[1], t[2]);
  EXPECT_NE(error_of(X, all_inverted).find("oriented inward"),
            std::string::npos);

  // Two tetrahedra sharing the edge (0, 1).
  Eigen::Matrix3Xd tets(3, 6);
  tets << 0, 1, 0, 0, 0.5, 0.5, 0, 0, 1, 0, -1, 0, 0, 0, 0, 1, 0, -1;
  const Triangles   non_manifold = {{{0, 2, 1}},
                                    {{0, 1, 3}},
                                    {{0, 3, 2}},
                                    {{1, 2, 3}},
                                    {{0, 1, 4}},
                                    {{0, 5, 1}},
                                    {{0, 4, 5}},
                                    {{1, 5, 4}}};
  const std::string nm           = error_of(tets, non_manifold);
  EXPECT_NE(nm.find("is not a manifold"), std::string::npos) << nm;
  EXPECT_NE(nm.find("nodes 2 and 3"), std::string::npos) << nm;

  Triangles duplicate = sphere.triangles();
  duplicate.push_back({{duplicate[3][1], duplicate[3][2], duplicate[3][0]}});
  EXPECT_NE(error_of(X, duplicate).find("duplicates triangle 5"),
            std::string::npos);

  Eigen::Matrix3Xd flat       = X;
  Triangles        degenerate = sphere.triangles();
  degenerate[5][2]            = degenerate[5][1];
  EXPECT_NE(error_of(flat, degenerate).find("triangle 7 "), std::string::npos);
  EXPECT_NE(error_of(flat, degenerate).find("degenerate"), std::string::npos);

  // Two separate spheres.
  Eigen::Matrix3Xd two(3, 2 * X.cols());
  two << X, (X.colwise() + Eigen::Vector3d(5., 0., 0.));
  Triangles both = sphere.triangles();
  for (auto t : sphere.triangles())
    both.push_back({{t[0] + (unsigned)X.cols(),
                     t[1] + (unsigned)X.cols(),
                     t[2] + (unsigned)X.cols()}});
  EXPECT_NE(error_of(two, both).find("2 separate surfaces"), std::string::npos);
}

TEST(ShellMesh, ReaderRejectsOtherFormats)
{
  const std::string file =
    CapsuleTest::scratch_folder("shell_mesh_v4") + "/capsule_v4.msh";
  std::ofstream(file) << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  try
    {
      ShellMeshFactory::read_gmsh(file);
      ADD_FAILURE() << "MSH 4 accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("msh22"), std::string::npos);
    }
  std::filesystem::remove(file);
  EXPECT_THROW(ShellMeshFactory::read_gmsh("/nonexistent/mesh.msh"),
               InputError);
}
