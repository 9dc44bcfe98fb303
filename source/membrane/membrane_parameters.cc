#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/membrane/membrane_parameters.h>

#include <filesystem>

namespace Capsule
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;



  void
  MembraneParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Membrane");
    prm.declare_entry("Mesh",
                      "icosphere",
                      Selection("icosphere|file"),
                      "Where the membrane mesh comes from: a generated "
                      "icosphere, or a closed triangle surface read from "
                      "'Mesh file'.");
    prm.declare_entry("Icosphere level",
                      "3",
                      Integer(0, 7),
                      "Subdivision level n of the icosphere: 10*4^n+2 nodes "
                      "(n = 3: 642, 4: 2562, 5: 10242, 6: 40962). The paper "
                      "uses n = 4 on the 96x96x48 grid.");
    prm.declare_entry("Radius",
                      "1",
                      Double(1e-6),
                      "Capsule radius R: the radius of the icosphere and the "
                      "length in the capillary number (the paper sets R = "
                      "1). A mesh read from a file keeps its own size.");
    prm.declare_entry("Mesh file",
                      "",
                      dealii::Patterns::FileName(),
                      "With Mesh = file: a closed, outward oriented triangle "
                      "surface in Gmsh MSH 2.2 ASCII format (gmsh -format "
                      "msh22). Its shape is the stress-free reference shape.");
    prm.declare_entry("Center",
                      "0, 0, 0",
                      List(Double(), 3, 3),
                      "Position of the capsule centre (the mesh is "
                      "translated so that its node mean sits here), in "
                      "units of R.");
    prm.declare_entry("Constitutive law",
                      "neo-hookean",
                      Selection("neo-hookean|skalak|drop"),
                      "Membrane law: neo-hookean (paper eq. 4), skalak (eq. "
                      "6, with area-dilatation parameter C), or drop (an "
                      "isotropic surface tension, for comparisons with a "
                      "drop, paper Fig. 4).");
    prm.declare_entry("Capillary number",
                      "0.3",
                      Double(1e-8),
                      "Capillary number epsilon = mu_c R gamma_dot / G_s "
                      "(dimensionless); for the drop law Ca = mu_c R "
                      "gamma_dot / sigma. With R = gamma_dot = mu_c = 1 the "
                      "modulus G_s (or sigma) is R / epsilon.");
    prm.declare_entry("Skalak C",
                      "1",
                      Double(0),
                      "Area-dilatation parameter C of the Skalak law "
                      "(dimensionless, >= 0); the small-strain area modulus "
                      "is (1 + 2C) G_s. Ignored by the other laws.");
    prm.declare_entry("Prestretch",
                      "1",
                      Double(1., 2.),
                      "Isotropic stretch lambda_0 of the initial shape "
                      "against the stress-free reference, which is the "
                      "initial mesh shrunk by 1/lambda_0 about its centre: "
                      "1 is an unstressed capsule, > 1 an inflated one with "
                      "the uniform tension tau(lambda_0, lambda_0) of its "
                      "law (e.g. the Laplace-law check). 'Radius' and 'Mesh "
                      "file' give the initial shape.");
    prm.leave_subsection();
  }



  void
  MembraneParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Membrane");
    mesh_source      = prm.get("Mesh");
    icosphere_level  = prm.get_integer("Icosphere level");
    radius           = prm.get_double("Radius");
    mesh_file        = prm.get("Mesh file");
    law              = prm.get("Constitutive law");
    capillary_number = prm.get_double("Capillary number");
    skalak_c         = prm.get_double("Skalak C");
    prestretch       = prm.get_double("Prestretch");
    const auto c     = ParameterReader::get_doubles(prm, "Center");
    for (unsigned int d = 0; d < 3; ++d)
      center[d] = c[d];
    prm.leave_subsection();

    if (mesh_source == "file")
      {
        if (mesh_file.empty())
          throw InputError(ParameterReader::entry_error(
            "Membrane", "Mesh file", "is empty, but Mesh = file needs it."));
        if (!std::filesystem::is_regular_file(mesh_file))
          throw InputError(ParameterReader::entry_error("Membrane",
                                                        "Mesh file",
                                                        "the file <" +
                                                          mesh_file +
                                                          "> does not exist."));
      }
  }



  double
  MembraneParameters::modulus() const
  {
    return radius / capillary_number;
  }
} // namespace Capsule
