#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/simulation/capsule_layout.h>
#include <capsule/simulation/run_parameters.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <tuple>

namespace Capsule
{
  namespace
  {
    /** The separation of @p a from @p b, periodic directions by their
     * nearest image. */
    Eigen::Vector3d
    nearest_image(const Eigen::Vector3d   &a,
                  const Eigen::Vector3d   &b,
                  const ContactForce::Box &box)
    {
      Eigen::Vector3d d = a - b;
      for (unsigned int k = 0; k < 3; ++k)
        if (box.periodic[k])
          d[k] -= box.extent[k] * std::round(d[k] / box.extent[k]);
      return d;
    }

    /** The winding number of component @p k of @p mesh about @p y: 1
     * inside, 0 outside (Van Oosterom & Strackee's solid angles). */
    double
    winding_number(const ShellMesh       &mesh,
                   const unsigned int     k,
                   const Eigen::Vector3d &y)
    {
      const auto [t0, t1] = mesh.component_triangles(k);
      double angle        = 0;
      for (unsigned int t = t0; t < t1; ++t)
        {
          const auto           &tri = mesh.triangles()[t];
          const Eigen::Vector3d a   = mesh.current_positions.col(tri[0]) - y,
                                b   = mesh.current_positions.col(tri[1]) - y,
                                c   = mesh.current_positions.col(tri[2]) - y;
          const double la = a.norm(), lb = b.norm(), lc = c.norm();
          angle += 2. * std::atan2(a.dot(b.cross(c)),
                                   la * lb * lc + a.dot(b) * lc +
                                     b.dot(c) * la + c.dot(a) * lb);
        }
      return angle / (4. * M_PI);
    }

    /** The columns a capsule list may have. */
    enum class Column
    {
      x,
      y,
      z,
      radius,
      rotation_x,
      rotation_y,
      rotation_z,
      law,
      capillary_number
    };

    /** The header names of each column (the first is the documented). */
    const std::vector<std::pair<Column, std::vector<std::string>>> &
    column_names()
    {
      static const std::vector<std::pair<Column, std::vector<std::string>>>
        names = {{Column::x, {"x"}},
                 {Column::y, {"y"}},
                 {Column::z, {"z"}},
                 {Column::radius, {"radius"}},
                 {Column::rotation_x, {"rotation x", "rx"}},
                 {Column::rotation_y, {"rotation y", "ry"}},
                 {Column::rotation_z, {"rotation z", "rz"}},
                 {Column::law, {"law", "constitutive law"}},
                 {Column::capillary_number, {"capillary number"}}};
      return names;
    }

    std::string
    trimmed(const std::string &text)
    {
      const auto begin = text.find_first_not_of(" \t\r");
      if (begin == std::string::npos)
        return "";
      return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
    }

    std::vector<std::string>
    split_fields(const std::string &line)
    {
      std::vector<std::string> fields;
      std::istringstream       input(line);
      std::string              field;
      while (std::getline(input, field, ','))
        fields.push_back(trimmed(field));
      return fields;
    }

    /** @p field as a number, or none if it is not one. */
    std::optional<double>
    number(const std::string &field)
    {
      std::istringstream word(field);
      double             v;
      std::string        rest;
      if (!(word >> v) || (word >> rest))
        return std::nullopt;
      return v;
    }

    bool
    all_numbers(const std::vector<std::string> &fields)
    {
      return std::all_of(fields.begin(), fields.end(), [](const auto &f) {
        return number(f).has_value();
      });
    }

    /** The columns a header row names, refused if a name is unknown or
     * repeated, x, y, z or radius is missing, or the rotations are not
     * all three or none. */
    std::vector<Column>
    header_columns(const std::vector<std::string> &fields,
                   const std::string              &where)
    {
      std::string allowed;
      for (const auto &[column, names] : column_names())
        allowed += (allowed.empty() ? "" : ", ") + names[0];
      std::vector<Column> columns;
      for (const std::string &field : fields)
        {
          std::string name = field;
          std::transform(name.begin(), name.end(), name.begin(), [](char c) {
            return std::tolower(static_cast<unsigned char>(c));
          });
          const auto known = std::find_if(
            column_names().begin(), column_names().end(), [&](const auto &c) {
              return std::find(c.second.begin(), c.second.end(), name) !=
                     c.second.end();
            });
          if (known == column_names().end())
            throw InputError(where + "the header names the column <" + field +
                             ">; the columns are " + allowed +
                             " (x, y, z and radius required).");
          if (std::find(columns.begin(), columns.end(), known->first) !=
              columns.end())
            throw InputError(where + "the header names <" + field + "> twice.");
          columns.push_back(known->first);
        }
      const auto has = [&columns](const Column c) {
        return std::find(columns.begin(), columns.end(), c) != columns.end();
      };
      for (const Column c : {Column::x, Column::y, Column::z, Column::radius})
        if (!has(c))
          throw InputError(where + "the header has no column <" +
                           column_names()[static_cast<int>(c)].second[0] +
                           ">; the columns are " + allowed +
                           " (x, y, z and radius required).");
      const int rotations = has(Column::rotation_x) + has(Column::rotation_y) +
                            has(Column::rotation_z);
      if (rotations != 0 && rotations != 3)
        throw InputError(where + "the header names " +
                         std::to_string(rotations) +
                         " of the three rotation columns; give all or none.");
      return columns;
    }

    /** A row without a header: x,y,z,radius[,rx,ry,rz]. */
    CapsulePlacement
    positional_row(const std::vector<std::string> &fields,
                   const std::string              &where,
                   const std::string              &line)
    {
      if (!all_numbers(fields) || (fields.size() != 4 && fields.size() != 7))
        throw InputError(where +
                         "expected 4 or 7 numbers separated by commas "
                         "(x,y,z,radius[,rotation x,rotation y,rotation z])"
                         ", got <" +
                         line + ">.");
      CapsulePlacement p;
      p.center = {{*number(fields[0]), *number(fields[1]), *number(fields[2])}};
      p.radius = *number(fields[3]);
      if (fields.size() == 7)
        p.rotation = {
          {*number(fields[4]), *number(fields[5]), *number(fields[6])}};
      if (!(p.radius > 0.))
        throw InputError(where + "the radius must be positive, got " +
                         std::to_string(p.radius) + ".");
      return p;
    }

    /** A row under a header of @p columns: trailing columns may be left
     * off, and an empty law or capillary number is subsection Membrane's. */
    CapsulePlacement
    named_row(const std::vector<std::string> &fields,
              const std::vector<Column>      &columns,
              const std::string              &where,
              const std::string              &line)
    {
      if (fields.size() > columns.size())
        throw InputError(where + "expected at most " +
                         std::to_string(columns.size()) +
                         " fields (the header's), got <" + line + ">.");
      CapsulePlacement p;
      unsigned int     rotations = 0;
      bool             found[4]  = {false, false, false, false};
      for (unsigned int i = 0; i < fields.size(); ++i)
        {
          const Column       c = columns[i];
          const std::string &name =
            column_names()[static_cast<int>(c)].second[0];
          if (c == Column::law)
            {
              if (!fields[i].empty())
                try
                  {
                    p.law = Option<LawType>(fields[i]).name();
                  }
                catch (const InputError &e)
                  {
                    throw InputError(where + "the law " + e.what());
                  }
              continue;
            }
          if (c == Column::capillary_number && fields[i].empty())
            continue;
          const std::optional<double> v = number(fields[i]);
          if (!v)
            throw InputError(where + "the " + name + " <" + fields[i] +
                             "> is not a number, in <" + line + ">.");
          switch (c)
            {
              case Column::x:
              case Column::y:
              case Column::z:
                p.center[static_cast<int>(c)] = *v;
                found[static_cast<int>(c)]    = true;
                break;
              case Column::radius:
                if (!(*v > 0.))
                  throw InputError(where + "the radius must be positive, got " +
                                   fields[i] + ".");
                p.radius = *v;
                found[3] = true;
                break;
              case Column::rotation_x:
              case Column::rotation_y:
              case Column::rotation_z:
                p.rotation[static_cast<int>(c) -
                           static_cast<int>(Column::rotation_x)] = *v;
                ++rotations;
                break;
              case Column::capillary_number:
                if (!(*v >= 1e-8))
                  throw InputError(where +
                                   "the capillary number must be at least "
                                   "1e-8 (as 'Capillary number'), got " +
                                   fields[i] + ".");
                p.capillary_number = *v;
                break;
              case Column::law:
                break;
            }
        }
      if (!found[0] || !found[1] || !found[2] || !found[3])
        throw InputError(where + "x, y, z and radius are required, got <" +
                         line + ">.");
      if (rotations != 0 && rotations != 3)
        throw InputError(where + "gives " + std::to_string(rotations) +
                         " of the three rotations; give all or none.");
      return p;
    }



    std::string
    vector_text(const Eigen::Vector3d &x)
    {
      // Round-off about zero printed as zero.
      const auto clean = [](const double v) {
        return std::abs(v) < 1e-12 ? 0. : v;
      };
      std::ostringstream s;
      s << "(" << clean(x[0]) << ", " << clean(x[1]) << ", " << clean(x[2])
        << ")";
      return s.str();
    }
  } // namespace



  std::vector<CapsulePlacement>
  CapsuleLayout::placements(const RunParameters     &parameters,
                            const double             bounding_radius,
                            const ContactForce::Box &box,
                            const double             gap)
  {
    const SuspensionParameters &s = parameters.capsules;
    const MembraneParameters   &m = parameters.membrane;
    if (!s.capsule_list.empty())
      return read_csv(s.capsule_list);
    if (s.number_of_capsules == 1)
      return {CapsulePlacement(m.center, m.radius, m.rotation)};
    unsigned int n = s.number_of_capsules;
    if (n == 0)
      {
        const double box_volume = box.extent[0] * box.extent[1] * box.extent[2];
        n                       = static_cast<unsigned int>(
          std::lround(s.volume_fraction * box_volume /
                      (4. / 3. * M_PI * std::pow(m.radius, 3))));
        if (n == 0)
          throw InputError(ParameterReader::entry_error(
            "Capsules",
            "Volume fraction",
            "is " + std::to_string(s.volume_fraction) +
              ", less than half a capsule of 'Radius' in the box; raise it."));
      }
    return random(n, m.radius, bounding_radius, box, gap, s.placement_seed);
  }



  std::vector<CapsulePlacement>
  CapsuleLayout::read_csv(const std::string &filename)
  {
    std::ifstream input(filename);
    if (!input)
      throw InputError(ParameterReader::entry_error("Capsules",
                                                    "Capsule list",
                                                    "cannot open the file <" +
                                                      filename + ">."));
    // The columns by position: the header's, or x,y,z,radius,rx,ry,rz.
    std::vector<Column>           columns = {Column::x,
                                             Column::y,
                                             Column::z,
                                             Column::radius,
                                             Column::rotation_x,
                                             Column::rotation_y,
                                             Column::rotation_z};
    bool                          named   = false;
    std::vector<CapsulePlacement> result;
    std::string                   line;
    unsigned int                  row          = 0;
    bool                          seen_content = false;
    while (std::getline(input, line))
      {
        ++row;
        line = line.substr(0, line.find('#'));
        if (line.find_first_not_of(" \t\r,") == std::string::npos)
          continue;
        const std::string where =
          "<" + filename + ">, line " + std::to_string(row) + ": ";
        const std::vector<std::string> fields = split_fields(line);
        // A header: the first row with anything, if it is not numbers.
        const bool first = !seen_content;
        seen_content     = true;
        if (first && !all_numbers(fields))
          {
            columns = header_columns(fields, where);
            named   = true;
            continue;
          }
        result.push_back(named ? named_row(fields, columns, where, line) :
                                 positional_row(fields, where, line));
      }
    if (result.empty())
      throw InputError("<" + filename + "> lists no capsules.");
    return result;
  }



  std::vector<MembraneParameters>
  CapsuleLayout::membranes(const MembraneParameters            &membrane,
                           const std::vector<CapsulePlacement> &placements,
                           const std::string                   &source)
  {
    std::vector<MembraneParameters> result(placements.size(), membrane);
    bool                            own = false;
    for (unsigned int k = 0; k < placements.size(); ++k)
      {
        if (placements[k].law)
          result[k].law = *placements[k].law;
        if (placements[k].capillary_number)
          result[k].capillary_number = *placements[k].capillary_number;
        own = own || placements[k].law || placements[k].capillary_number;
      }
    if (own && membrane.bending_modulus > 0.)
      throw InputError(ParameterReader::entry_error(
        "Membrane",
        "Bending modulus",
        "is " + std::to_string(membrane.bending_modulus) + ", but " + source +
          " gives capsules their own law or capillary number: the bending "
          "modulus is one for all capsules; set it to 0 or remove the law "
          "and capillary number columns."));
    return result;
  }



  std::vector<CapsulePlacement>
  CapsuleLayout::random(const unsigned int       n,
                        const double             radius,
                        const double             bounding_radius,
                        const ContactForce::Box &box,
                        const double             gap,
                        const unsigned int       seed)
  {
    // A uniform double from the generator's bits, the same on every
    // machine (std::uniform_real_distribution is not specified bit-wise).
    std::mt19937_64 generator(seed);
    const auto      uniform = [&generator]() {
      return static_cast<double>(generator() >> 11) * 0x1.0p-53;
    };
    std::array<double, 3> low, width;
    for (unsigned int d = 0; d < 3; ++d)
      {
        if (box.periodic[d])
          {
            low[d]   = box.lower[d];
            width[d] = box.extent[d];
            if (2. * bounding_radius + gap >= box.extent[d])
              throw InputError(
                "a capsule of bounding radius " +
                std::to_string(bounding_radius) +
                " with the contact gap does not fit the period " +
                std::to_string(box.extent[d]) + " in " + "xyz"[d] +
                ": it would overlap its own image. Reduce 'Radius' or "
                "enlarge 'Box extent'.");
          }
        else
          {
            low[d] =
              box.lower[d] + box.wall_clearance[d] + gap + bounding_radius;
            width[d] = box.extent[d] - 2. * (low[d] - box.lower[d]);
            if (width[d] < 0.)
              throw InputError("a capsule of bounding radius " +
                               std::to_string(bounding_radius) +
                               " does not fit between the "
                               "walls normal to " +
                               "xyz"[d] + " with their clearance " +
                               std::to_string(box.wall_clearance[d] + gap) +
                               ". Reduce 'Radius' or enlarge 'Box extent'.");
          }
      }
    const unsigned int            max_attempts = 100000;
    std::vector<Eigen::Vector3d>  centres;
    std::vector<CapsulePlacement> result;
    centres.reserve(n);
    for (unsigned int k = 0; k < n; ++k)
      {
        bool placed = false;
        for (unsigned int attempt = 0; attempt < max_attempts && !placed;
             ++attempt)
          {
            Eigen::Vector3d x;
            for (unsigned int d = 0; d < 3; ++d)
              x[d] = low[d] + uniform() * width[d];
            placed = true;
            for (const Eigen::Vector3d &y : centres)
              if (nearest_image(x, y, box).norm() < 2. * bounding_radius + gap)
                {
                  placed = false;
                  break;
                }
            if (placed)
              centres.push_back(x);
          }
        if (!placed)
          throw InputError(
            "the random placement found no room for capsule " +
            std::to_string(k + 1) + " of " + std::to_string(n) + " in " +
            std::to_string(max_attempts) +
            " attempts (random sequential addition jams near a volume "
            "fraction of 0.38, and the walls' clearance lowers that). Fewer "
            "capsules, a smaller 'Radius' or a larger box would fit.");
        CapsulePlacement p;
        p.center = {{centres.back()[0], centres.back()[1], centres.back()[2]}};
        p.radius = radius;
        result.push_back(p);
      }
    return result;
  }



  void
  CapsuleLayout::check(const ShellMesh         &mesh,
                       const ContactForce::Box &box,
                       const double             gap,
                       const std::string       &source)
  {
    const Eigen::Matrix3Xd      &x = mesh.current_positions;
    const unsigned int           n = mesh.n_components();
    std::vector<Eigen::Vector3d> centre(n);
    std::vector<double>          reach(n);
    for (unsigned int k = 0; k < n; ++k)
      {
        const auto [begin, end] = mesh.component_nodes(k);
        const auto nodes        = x.middleCols(begin, end - begin);
        centre[k]               = nodes.rowwise().mean();
        reach[k] = (nodes.colwise() - centre[k]).colwise().norm().maxCoeff();
      }
    const auto name = [&](const unsigned int k) {
      return "capsule " + std::to_string(k + 1) + " of " + source +
             " (centre " + vector_text(centre[k]) + ", reach " +
             std::to_string(reach[k]) + ")";
    };
    for (unsigned int k = 0; k < n; ++k)
      for (unsigned int d = 0; d < 3; ++d)
        {
          const auto   row = x.row(d).segment(mesh.component_nodes(k).first,
                                            mesh.component_nodes(k).second -
                                              mesh.component_nodes(k).first);
          const double lo = row.minCoeff(), hi = row.maxCoeff();
          if (box.periodic[d])
            {
              if (hi - lo + gap >= box.extent[d])
                throw InputError(name(k) + " spans " + std::to_string(hi - lo) +
                                 " in " + "xyz"[d] +
                                 ", not less than the period " +
                                 std::to_string(box.extent[d]) +
                                 " less the contact range: it would touch its "
                                 "own periodic image.");
            }
          else if (lo < box.lower[d] + box.wall_clearance[d] + gap ||
                   hi >
                     box.lower[d] + box.extent[d] - box.wall_clearance[d] - gap)
            throw InputError(name(k) + " comes closer to the wall normal to " +
                             "xyz"[d] + " than " +
                             std::to_string(box.wall_clearance[d] + gap) +
                             " (the kernel support and the contact range). "
                             "Move or shrink it, or enlarge 'Box extent'.");
        }
    // The bounding spheres first; for the pairs they cannot tell apart
    // (a red cell's disc fits closer than its sphere), every node of each
    // against the other's nodes and inside it.
    for (unsigned int a = 0; a < n; ++a)
      for (unsigned int b = a + 1; b < n; ++b)
        {
          const Eigen::Vector3d separation =
            nearest_image(centre[a], centre[b], box);
          if (separation.norm() >= reach[a] + reach[b] + gap)
            continue;
          // Moves a's nodes to the image of a nearest to b.
          const Eigen::Vector3d shift   = separation - (centre[a] - centre[b]);
          double                closest = std::numeric_limits<double>::max();
          bool                  inside  = false;
          for (const auto &[p, q, sign] :
               {std::make_tuple(a, b, 1.), std::make_tuple(b, a, -1.)})
            {
              const auto [p0, p1] = mesh.component_nodes(p);
              const auto [q0, q1] = mesh.component_nodes(q);
              for (unsigned int i = p0; i < p1; ++i)
                {
                  const Eigen::Vector3d y = x.col(i) + sign * shift;
                  for (unsigned int j = q0; j < q1; ++j)
                    closest = std::min(closest, (y - x.col(j)).norm());
                  inside = inside || winding_number(mesh, q, y) > 0.5;
                }
            }
          if (inside || closest < gap)
            throw InputError(name(a) + " and " + name(b) +
                             (inside ?
                                " overlap" :
                                " come " + std::to_string(closest) +
                                  " close, less than the contact range " +
                                  std::to_string(gap)) +
                             " (periodic images included). Move them apart.");
        }
  }
} // namespace Capsule
