#include <capsule/base/atomic_output_file.h>
#include <capsule/membrane/constitutive_law.h>
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>
#include <capsule/simulation/membrane_demo.h>
#include <capsule/simulation/membrane_writer.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <iomanip>

namespace Capsule
{
  namespace
  {
    /** The linear map of subsection "Prescribed deformation". */
    Eigen::Matrix3d
    deformation_map(const DeformationMap map, const double a)
    {
      Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
      switch (map)
        {
          case DeformationMap::simple_shear:
            A(0, 1) = a;
            break;
          case DeformationMap::planar_extension:
            A(0, 0) = std::exp(a);
            A(1, 1) = std::exp(-a);
            break;
          case DeformationMap::uniaxial:
            A(0, 0) = 1. + a;
            break;
        }
      return A;
    }
  } // namespace



  MembraneDemo::MembraneDemo(const RunParameters &parameters)
    : parameters(parameters)
  {}



  RunOutcome
  MembraneDemo::run(std::ostream &log)
  {
    const bool writer_rank =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    ShellMesh    mesh = ShellMeshFactory::create(parameters.membrane);
    const auto   law  = ConstitutiveLaw::create(parameters.membrane);
    ElasticForce force(mesh, *law);
    const double modulus = law->modulus();

    const ShapeDiagnostics reference(mesh, mesh.reference_positions());
    log << "Membrane: " << mesh.n_nodes() << " nodes, " << mesh.n_triangles()
        << " triangles, law " << law->name() << ", modulus " << modulus
        << "\nReference: volume " << reference.volume << ", area "
        << reference.area << "\n";

    MembraneWriter writer(parameters.output_folder, "membrane");
    std::vector<ElasticForce::ElementState> states;
    Eigen::Matrix3Xd                        forces;
    rows.clear();
    for (const double a : parameters.deformation.amplitudes)
      {
        const Eigen::Matrix3d A =
          deformation_map(parameters.deformation.map, a);
        const Eigen::Vector3d c = reference.centroid;
        mesh.current_positions =
          (A * (mesh.reference_positions().colwise() - c)).colwise() + c;

        const double energy = force.compute(mesh.current_positions, forces);
        const ShapeDiagnostics shape(mesh, mesh.current_positions);
        force.element_states(mesh.current_positions, states);

        Row row;
        row.amplitude          = a;
        row.taylor_deformation = shape.taylor_deformation();
        row.theta_over_pi      = shape.theta / M_PI;
        row.L                  = shape.L;
        row.B                  = shape.B;
        row.W                  = shape.W;
        row.volume_ratio       = shape.volume / reference.volume;
        row.area_ratio         = shape.area / reference.area;
        row.ellipsoid_area_ratio =
          shape.ellipsoid_area_estimate() / reference.area;
        row.tau_min             = std::numeric_limits<double>::max();
        row.tau_max             = -std::numeric_limits<double>::max();
        double compressive_area = 0;
        double total_area       = 0;
        for (const auto &s : states)
          {
            row.tau_min = std::min({row.tau_min, s.tau_1, s.tau_2});
            row.tau_max = std::max({row.tau_max, s.tau_1, s.tau_2});
            total_area += s.reference_area;
            if (s.compressive)
              compressive_area += s.reference_area;
          }
        row.tau_min /= modulus;
        row.tau_max /= modulus;
        row.compressive_area_fraction = compressive_area / total_area;
        row.energy = energy / (modulus * parameters.membrane.radius *
                               parameters.membrane.radius);
        rows.push_back(row);

        if (writer_rank && parameters.write_vtu)
          writer.write(a, mesh, states);
      }

    if (writer_rank)
      {
        AtomicOutputFile csv(parameters.output_folder + "/deformation.csv");
        std::ostream    &out = csv.stream();
        out << "amplitude,D_xy,theta/pi,L/R,B/R,W/R,V/V0,A/A0,A_eq24/A0,"
               "tau_min/G_s,tau_max/G_s,compressive_area_fraction,"
               "energy/(G_s R^2)\n"
            << std::setprecision(10);
        for (const Row &r : rows)
          out << r.amplitude << ',' << r.taylor_deformation << ','
              << r.theta_over_pi << ',' << r.L << ',' << r.B << ',' << r.W
              << ',' << r.volume_ratio << ',' << r.area_ratio << ','
              << r.ellipsoid_area_ratio << ',' << r.tau_min << ',' << r.tau_max
              << ',' << r.compressive_area_fraction << ',' << r.energy << '\n';
        csv.commit();
      }

    log << "\n"
        << parameters.deformation.map << " of the capsule:\n"
        << " amplitude     D_xy  theta/pi   V/V0     A/A0   tau_min/G  "
           "tau_max/G  compressive\n";
    for (const Row &r : rows)
      {
        char line[160];
        std::snprintf(line,
                      sizeof(line),
                      "%10.4f %8.5f %9.5f %8.6f %8.5f %10.5f %10.5f %11.3f\n",
                      r.amplitude,
                      r.taylor_deformation,
                      r.theta_over_pi,
                      r.volume_ratio,
                      r.area_ratio,
                      r.tau_min,
                      r.tau_max,
                      r.compressive_area_fraction);
        log << line;
      }
    return RunOutcome::finished;
  }



  const std::vector<MembraneDemo::Row> &
  MembraneDemo::results() const
  {
    return rows;
  }
} // namespace Capsule
