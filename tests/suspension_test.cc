// Many capsules: the membranes as components of one mesh, their layout
// (list, random placement, overlap checks) and the contact force between
// them and off the walls.
#include <capsule/base/input_error.h>
#include <capsule/membrane/constitutive_law.h>
#include <capsule/membrane/contact_force.h>
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/membrane_parameters.h>
#include <capsule/membrane/membrane_relaxation.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>
#include <capsule/simulation/capsule_layout.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "scratch_folder.h"
#include "test_helpers.h"

using namespace Capsule;

namespace
{
  /** A 10 x 10 x 5 box, periodic in x and z, walls in y. */
  ContactForce::Box
  shear_box(const double clearance = 0.3)
  {
    ContactForce::Box box;
    box.lower          = {{-5., -5., -2.5}};
    box.extent         = {{10., 10., 5.}};
    box.periodic       = {{true, false, true}};
    box.wall_clearance = {{clearance, clearance, clearance}};
    return box;
  }

  ShellMesh
  capsules(const std::vector<CapsulePlacement> &placements,
           const unsigned int                   level = 3)
  {
    MembraneParameters m;
    m.icosphere_level = level;
    return ShellMeshFactory::create(m, placements);
  }

  /** The smallest distance between nodes of different components, periodic
   * images included, by brute force. */
  double
  closest_approach(const ShellMesh &mesh, const ContactForce::Box &box)
  {
    double closest = std::numeric_limits<double>::max();
    for (unsigned int a = 0; a < mesh.n_components(); ++a)
      for (unsigned int b = a + 1; b < mesh.n_components(); ++b)
        for (unsigned int i = mesh.component_nodes(a).first;
             i < mesh.component_nodes(a).second;
             ++i)
          for (unsigned int j = mesh.component_nodes(b).first;
               j < mesh.component_nodes(b).second;
               ++j)
            {
              Eigen::Vector3d r =
                mesh.current_positions.col(i) - mesh.current_positions.col(j);
              for (unsigned int d = 0; d < 3; ++d)
                if (box.periodic[d])
                  r[d] -= box.extent[d] * std::round(r[d] / box.extent[d]);
              closest = std::min(closest, r.norm());
            }
    return closest;
  }
  /** Two spheres 0.08 apart across the periodic boundary in x, and a
   * third 0.15 into the band off the wall at y = -5 (shear_box()); the
   * nodes moved by up to 0.01 at random. */
  ShellMesh
  three_in_contact()
  {
    const std::array<double, 3> none = {{0., 0., 0.}};
    ShellMesh                   mesh = capsules({{{{3.96, 0., 0.}}, 1., none},
                                                 {{{-3.96, 0.05, 0.02}}, 1., none},
                                                 {{{0., -3.55, 0.}}, 1., none}},
                              2);
    mesh.current_positions +=
      0.01 *
      CapsuleTest::random_deformation(0. * mesh.current_positions, 1., 3);
    return mesh;
  }
} // namespace

TEST(Suspension, ComponentsAreContiguousClosedSurfaces)
{
  const ShellMesh mesh = capsules({{{{-2., 0., 0.}}, 1., {{0., 0., 0.}}},
                                   {{{2., 1., 0.}}, 0.5, {{0., 0., 0.}}},
                                   {{{0., -2., 1.}}, 0.8, {{10., 20., 30.}}}});
  ASSERT_EQ(mesh.n_components(), 3u);
  EXPECT_EQ(mesh.n_nodes(), 3u * 642u);
  EXPECT_EQ(mesh.n_triangles(), 3u * 1280u);
  const std::array<double, 3> radius = {{1., 0.5, 0.8}};
  for (unsigned int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(mesh.component_nodes(k).first, 642u * k);
      EXPECT_EQ(mesh.component_triangles(k).second, 1280u * (k + 1));
      const ShapeDiagnostics shape(mesh, mesh.current_positions, k);
      // The level-3 icosphere holds 0.99 of its sphere's volume.
      EXPECT_NEAR(shape.volume / (4. / 3. * M_PI * std::pow(radius[k], 3)),
                  1.,
                  0.015)
        << k;
      EXPECT_LT(shape.taylor_deformation(), 1e-3) << k;
    }
  EXPECT_NEAR(ShapeDiagnostics(mesh, mesh.current_positions, 1).centroid[1],
              1.,
              1e-12);
}

TEST(Suspension, ListIsReadWithHeaderCommentsAndRotations)
{
  const std::string folder = CapsuleTest::scratch_folder("suspension_list");
  {
    std::ofstream csv(folder + "/list.csv");
    csv << "x,y,z,radius,rx,ry,rz\n# two capsules\n1,2,3,0.5\n"
           "-1, -2, -3, 0.75, 10, 20, 30 # turned\n\n";
  }
  const auto list = CapsuleLayout::read_csv(folder + "/list.csv");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].center[2], 3.);
  EXPECT_EQ(list[0].radius, 0.5);
  EXPECT_EQ(list[0].rotation[1], 0.);
  EXPECT_EQ(list[1].radius, 0.75);
  EXPECT_EQ(list[1].rotation[2], 30.);

  {
    std::ofstream csv(folder + "/bad.csv");
    csv << "1,2,3,0.5\n1,2,x,0.5\n";
  }
  try
    {
      CapsuleLayout::read_csv(folder + "/bad.csv");
      FAIL() << "a row with a word in it was read";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos)
        << e.what();
    }
  {
    std::ofstream csv(folder + "/negative.csv");
    csv << "1,2,3,-0.5\n";
  }
  EXPECT_THROW(CapsuleLayout::read_csv(folder + "/negative.csv"), InputError);
  EXPECT_THROW(CapsuleLayout::read_csv(folder + "/missing.csv"), InputError);
}

TEST(Suspension, ListGivesCapsulesTheirOwnLawAndCapillaryNumber)
{
  const std::string folder = CapsuleTest::scratch_folder("suspension_laws");
  {
    std::ofstream csv(folder + "/laws.csv");
    csv << "X, y, z, Radius, capillary number, law, rx, ry, rz\n"
           "0,0,0,1,0.15,skalak\n"
           "3,0,0,1,,neo-hookean,0,0,90\n"
           "-3,0,0,1\n";
  }
  const auto list = CapsuleLayout::read_csv(folder + "/laws.csv");
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(*list[0].capillary_number, 0.15);
  EXPECT_EQ(*list[0].law, "skalak");
  EXPECT_FALSE(list[1].capillary_number.has_value());
  EXPECT_EQ(*list[1].law, "neo-hookean");
  EXPECT_EQ(list[1].rotation[2], 90.);
  EXPECT_FALSE(list[2].law.has_value());
  EXPECT_FALSE(list[2].capillary_number.has_value());

  MembraneParameters membrane;
  membrane.law              = "drop";
  membrane.capillary_number = 0.4;
  const auto each = CapsuleLayout::membranes(membrane, list, "the list");
  ASSERT_EQ(each.size(), 3u);
  EXPECT_EQ(each[0].law, LawType::skalak);
  EXPECT_EQ(each[0].capillary_number, 0.15);
  EXPECT_EQ(each[1].law, LawType::neo_hookean);
  EXPECT_EQ(each[1].capillary_number, 0.4);
  EXPECT_EQ(each[2].law, LawType::drop);
  EXPECT_EQ(each[2].capillary_number, 0.4);
  // Bending has one modulus for all capsules.
  membrane.bending_modulus = 0.01;
  EXPECT_THROW(CapsuleLayout::membranes(membrane, list, "the list"),
               InputError);
  // A capsule without its own values takes bending.
  EXPECT_NO_THROW(CapsuleLayout::membranes(membrane, {list[2]}, "the list"));

  const auto refused = [&folder](const std::string &text,
                                 const std::string &expected) {
    {
      std::ofstream csv(folder + "/bad.csv");
      csv << text;
    }
    try
      {
        CapsuleLayout::read_csv(folder + "/bad.csv");
        ADD_FAILURE() << "not refused: " << text;
      }
    catch (const InputError &e)
      {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << e.what();
      }
  };
  refused("x,y,z,radius,stiffness\n0,0,0,1,2\n", "the column <stiffness>");
  refused("x,y,radius\n0,0,1\n", "no column <z>");
  refused("x,y,z,radius,rx\n0,0,0,1,5\n", "1 of the three rotation");
  refused("x,y,z,radius,x\n0,0,0,1,0\n", "names <x> twice");
  refused("x,y,z,radius,law\n0,0,0,1,hookean\n", "line 2: the law <hookean>");
  refused("x,y,z,radius,capillary number\n0,0,0,1,0\n",
          "line 2: the capillary number must be at least");
  refused("x,y,z,radius,capillary number\n0,0,0,1,0.1,7\n", "at most 5");
  refused("x,y,z,radius\n0,0,0\n", "x, y, z and radius are required");
  refused("x,y,z,radius,rx,ry,rz\n0,0,0,1,5\n", "1 of the three rotations");
}

TEST(Suspension, EachCapsuleTakesItsOwnLawsForces)
{
  // Two capsules, NH and Skalak, deformed at random: the forces of the
  // force with a law per capsule are on each capsule those of its law
  // alone, to the last bit, and the energies add up.
  ShellMesh mesh = capsules({{{{-2., 0., 0.}}, 1., {{0., 0., 0.}}},
                             {{{2., 0., 0.}}, 1., {{0., 0., 0.}}}},
                            2);
  mesh.current_positions +=
    0.05 * CapsuleTest::random_deformation(0. * mesh.current_positions, 1., 5);
  MembraneParameters a, b;
  a.capillary_number       = 0.3;
  b.law                    = "skalak";
  b.skalak_c               = 3.;
  b.capillary_number       = 0.1;
  const auto         law_a = ConstitutiveLaw::create(a);
  const auto         law_b = ConstitutiveLaw::create(b);
  const ElasticForce both(mesh, {law_a.get(), law_b.get()});
  const ElasticForce only_a(mesh, *law_a), only_b(mesh, *law_b);
  Eigen::Matrix3Xd   f, f_a, f_b;
  const double       e   = both.compute(mesh.current_positions, f);
  const auto         one = mesh.component_triangles(0);
  const auto         two = mesh.component_triangles(1);
  const double       e_a = only_a.compute(mesh.current_positions, f_a, one);
  const double       e_b = only_b.compute(mesh.current_positions, f_b, two);
  const auto [n0, n1]    = mesh.component_nodes(0);
  const auto [m0, m1]    = mesh.component_nodes(1);
  EXPECT_TRUE(f.middleCols(n0, n1 - n0) == f_a.middleCols(n0, n1 - n0));
  EXPECT_TRUE(f.middleCols(m0, m1 - m0) == f_b.middleCols(m0, m1 - m0));
  EXPECT_GT(f_b.middleCols(m0, m1 - m0).cwiseAbs().maxCoeff(), 0.);
  EXPECT_NEAR(e, e_a + e_b, 1e-12 * e);
  EXPECT_NEAR(both.energy(mesh.current_positions), e, 1e-12 * e);
  EXPECT_THROW(ElasticForce(mesh, {law_a.get()}), std::invalid_argument);
}

TEST(Suspension, RandomPlacementKeepsGapsImagesAndWalls)
{
  const ContactForce::Box box = shear_box();
  const double            gap = 0.15;
  // 20 capsules of R 1 in 500: volume fraction 0.17, 0.28 of the centres'
  // room between the walls.
  const auto a = CapsuleLayout::random(20, 1., 1., box, gap, 7);
  const auto b = CapsuleLayout::random(20, 1., 1., box, gap, 7);
  const auto c = CapsuleLayout::random(20, 1., 1., box, gap, 8);
  ASSERT_EQ(a.size(), 20u);
  bool differs = false;
  for (unsigned int k = 0; k < a.size(); ++k)
    {
      EXPECT_EQ(a[k].center, b[k].center) << "the same seed, capsule " << k;
      differs = differs || a[k].center != c[k].center;
      // Walls in y, with the clearance and the gap.
      EXPECT_GE(a[k].center[1] - 1., -5. + 0.3 + gap - 1e-12);
      EXPECT_LE(a[k].center[1] + 1., 5. - 0.3 - gap + 1e-12);
      for (unsigned int l = 0; l < k; ++l)
        {
          Eigen::Vector3d r;
          for (unsigned int d = 0; d < 3; ++d)
            {
              r[d] = a[k].center[d] - a[l].center[d];
              if (box.periodic[d])
                r[d] -= box.extent[d] * std::round(r[d] / box.extent[d]);
            }
          EXPECT_GE(r.norm(), 2. + gap) << k << ", " << l;
        }
    }
  EXPECT_TRUE(differs) << "another seed gave the same packing";
  // Some capsule crosses a periodic boundary, so images were exercised.
  bool crossing = false;
  for (const auto &p : a)
    crossing =
      crossing || std::abs(p.center[0]) > 4. || std::abs(p.center[2]) > 1.5;
  EXPECT_TRUE(crossing);
  // The meshes built there pass the layout check.
  EXPECT_NO_THROW(CapsuleLayout::check(capsules(a, 2), box, gap, "random"));
  // A box too full for random sequential addition is refused.
  EXPECT_THROW(CapsuleLayout::random(80, 1., 1., box, gap, 7), InputError);
}

TEST(Suspension, OverlapsImagesAndWallsAreRefusedByName)
{
  const ContactForce::Box box     = shear_box();
  const auto              refused = [&](const std::vector<CapsulePlacement> &p,
                           const std::string                   &expected) {
    try
      {
        CapsuleLayout::check(capsules(p), box, 0.15, "<list.csv>");
        ADD_FAILURE() << "not refused: " << expected;
      }
    catch (const InputError &e)
      {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << e.what();
      }
  };
  const std::array<double, 3> none = {{0., 0., 0.}};
  // Overlapping spheres.
  refused({{{{0., 0., 0.}}, 1., none}, {{{1.5, 0., 0.}}, 1., none}},
          "capsule 1 of <list.csv>");
  // One inside another: no nodes close, but inside.
  refused({{{{0., 0., 0.}}, 1., none}, {{{0.1, 0., 0.}}, 0.3, none}},
          "overlap");
  // Across the periodic boundary in x: 4.2 and -4.2 are 1.6 apart.
  refused({{{{4.2, 0., 0.}}, 1., none}, {{{-4.2, 0., 0.}}, 1., none}},
          "capsule 2 of <list.csv>");
  // Touching within the contact range.
  refused({{{{0., 0., 0.}}, 1., none}, {{{2.1, 0., 0.}}, 1., none}},
          "less than the contact range");
  // Too near the wall at y = 5.
  refused({{{{0., 3.7, 0.}}, 1., none}}, "wall normal to y");
  // Apart: accepted.
  EXPECT_NO_THROW(CapsuleLayout::check(capsules({{{{0., 0., 0.}}, 1., none},
                                                 {{{2.3, 0., 0.}}, 1., none}}),
                                       box,
                                       0.15,
                                       "<list.csv>"));
}

TEST(Suspension, ContactForceIsTheGradientOfItsEnergyAndKeepsMomentum)
{
  const ContactForce::Box box   = shear_box();
  ShellMesh               mesh  = three_in_contact();
  const double            range = 0.3;
  ContactForce            contact(mesh, 2., range, box);
  Eigen::Matrix3Xd        forces = Eigen::Matrix3Xd::Zero(3, mesh.n_nodes());
  const double energy = contact.add_force(mesh.current_positions, forces);
  EXPECT_GT(energy, 0.);
  EXPECT_GT(contact.n_pairs(), 3u);
  const Eigen::Matrix3Xd expected =
    CapsuleTest::negative_gradient_by_differences(
      [&](const Eigen::Matrix3Xd &y) { return contact.energy(y); },
      mesh.current_positions);
  EXPECT_LT((forces - expected).cwiseAbs().maxCoeff(),
            1e-6 * forces.cwiseAbs().maxCoeff());
  // The pair forces cancel; only the wall pushes the third capsule.
  const auto total = [&](const unsigned int k) {
    const auto [b, e] = mesh.component_nodes(k);
    return Eigen::Vector3d(forces.middleCols(b, e - b).rowwise().sum());
  };
  EXPECT_GT(total(0).norm(), 1e-3);
  EXPECT_LT((total(0) + total(1)).norm(), 1e-13 * total(0).norm());
  EXPECT_GT(total(2)[1], 0.);
  EXPECT_LT(std::abs(total(2)[0]) + std::abs(total(2)[2]), 1e-14);
  // Capsule 1 (x = 3.96) meets the image of capsule 2 at x = 6.04: it is
  // pushed to -x.
  EXPECT_LT(total(0)[0], 0.);
}

TEST(Suspension, ContactForceSplitByCapsuleAddsUpToTheWhole)
{
  // The same three capsules in contact as above, split as two ranks would
  // split them (capsule 1 | capsules 2 and 3, and at other boundaries):
  // each part's forces on its own nodes are the whole's, its energies sum
  // to the whole's.
  ShellMesh        mesh = three_in_contact();
  ContactForce     contact(mesh, 2., 0.3, shear_box());
  Eigen::Matrix3Xd whole  = Eigen::Matrix3Xd::Zero(3, mesh.n_nodes());
  const double     energy = contact.add_force(mesh.current_positions, whole);
  ASSERT_GT(contact.n_pairs(), 3u);
  for (const unsigned int split : {1u, 2u})
    {
      const unsigned int middle = mesh.component_nodes(split).first;
      double             sum    = 0;
      Eigen::Matrix3Xd   parts  = Eigen::Matrix3Xd::Zero(3, mesh.n_nodes());
      for (const std::pair<unsigned int, unsigned int> &nodes :
           {std::make_pair(0u, middle), std::make_pair(middle, mesh.n_nodes())})
        {
          Eigen::Matrix3Xd part = Eigen::Matrix3Xd::Zero(3, mesh.n_nodes());
          sum += contact.add_force(mesh.current_positions, part, nodes);
          const Eigen::Index n = nodes.second - nodes.first;
          // Nothing outside the part.
          EXPECT_EQ(
            part.leftCols(nodes.first).cwiseAbs().sum() +
              part.rightCols(mesh.n_nodes() - nodes.second).cwiseAbs().sum(),
            0.);
          parts.middleCols(nodes.first, n) = part.middleCols(nodes.first, n);
        }
      EXPECT_LT((parts - whole).cwiseAbs().maxCoeff(),
                1e-14 * whole.cwiseAbs().maxCoeff())
        << "split at capsule " << split + 1;
      EXPECT_NEAR(sum, energy, 1e-14 * energy);
    }
}

TEST(Suspension, CapsulesPressedTogetherNeverOverlap)
{
  // Two spherical membranes (642 nodes each, edges about 0.12) 0.18
  // apart, each moving as one rigid body (MembraneRelaxation's rigid
  // groups: the overdamped mobility of a deformable sheet per node makes
  // its shape relax far more slowly than a fluid would), pushed against
  // each other by opposite uniform loads of total F = 0.5, with contact
  // springs of stiffness k = 10 and range d = 0.2. The overdamped steps are
  // a gradient flow of the contact and load energy: it falls at every
  // step. The pair's contact forces cancel at every step; at rest they
  // carry the load. Each pair pushes along the line of the loads and their
  // sum does not overshoot the load on the way to rest, so no pair carries
  // more than F: no two nodes come closer than d - F/k = 0.15, and no node
  // gets inside the other membrane.
  const ContactForce::Box     box  = shear_box();
  const std::array<double, 3> none = {{0., 0., 0.}};
  ShellMesh                   mesh =
    capsules({{{{-1.09, 0., 0.}}, 1., none}, {{{1.09, 0., 0.}}, 1., none}});
  MembraneParameters m;
  m.capillary_number     = 1.;
  const auto         law = ConstitutiveLaw::create(m);
  ElasticForce       elastic(mesh, *law);
  const double       range = 0.2, k = 10. * law->modulus(), F = 0.5;
  ContactForce       contact(mesh, k, range, box);
  MembraneRelaxation relaxation(mesh, elastic, nullptr);
  relaxation.set_contact(&contact);
  const unsigned int                     n = 642;
  std::vector<std::vector<unsigned int>> bodies(2);
  for (unsigned int i = 0; i < 2 * n; ++i)
    bodies[i / n].push_back(i);
  relaxation.set_rigid_groups(bodies);
  Eigen::Matrix3Xd loads = Eigen::Matrix3Xd::Zero(3, mesh.n_nodes());
  loads.row(0).head(n).array() += F / n;
  loads.row(0).tail(n).array() -= F / n;
  Eigen::Matrix3Xd f_contact(3, mesh.n_nodes());
  double           closest = std::numeric_limits<double>::max(), carried = 0;
  double           last_energy = std::numeric_limits<double>::max();
  for (unsigned int chunk = 0; chunk < 40; ++chunk)
    {
      const auto result =
        relaxation.relax(mesh.current_positions, loads, 0.02, false, 0., 100);
      for (const double e : result.energy)
        {
          ASSERT_LE(e, last_energy + 1e-14) << "chunk " << chunk;
          last_energy = e;
        }
      closest = std::min(closest, closest_approach(mesh, box));
      f_contact.setZero();
      contact.add_force(mesh.current_positions, f_contact);
      EXPECT_LT(f_contact.rowwise().sum().norm(), 1e-14) << chunk;
      carried = -f_contact.row(0).head(n).sum();
      EXPECT_LE(carried, F) << chunk;
    }
  // The contact carries the load at rest ...
  EXPECT_NEAR(carried, F, 1e-6 * F);
  // ... without any pair closer than the bound, or a node inside the
  // other capsule.
  EXPECT_GT(closest, range - F / k);
  EXPECT_NO_THROW(CapsuleLayout::check(mesh, box, 0., "the pressed pair"));
  std::cout << "closest approach " << closest << " (range " << range
            << ", bound " << range - F / k << "), " << contact.n_pairs()
            << " pairs in contact carry " << carried << " of the load " << F
            << std::endl;
}
