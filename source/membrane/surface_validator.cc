#include <capsule/base/input_error.h>
#include <capsule/membrane/surface_validator.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <string>

namespace Capsule
{



  void
  SurfaceValidator::check(
    const Eigen::Matrix3Xd                         &vertices,
    const std::vector<std::array<unsigned int, 3>> &triangles,
    const std::string                              &source,
    const std::vector<long>                        &node_ids,
    const std::vector<long>                        &triangle_ids)
  {
    // Name nodes and triangles as the user's file does, if we know how.
    const auto node = [&node_ids](const unsigned int v) {
      return std::to_string(node_ids.empty() ? long(v) : node_ids[v]);
    };
    const auto triangle_label = [&triangle_ids](const unsigned int t) {
      return std::to_string(triangle_ids.empty() ? long(t) : triangle_ids[t]);
    };
    const auto triangle_name = [&](const unsigned int t) {
      const auto &tri = triangles[t];
      return "triangle " + triangle_label(t) + " (nodes " + node(tri[0]) +
             ", " + node(tri[1]) + ", " + node(tri[2]) + ")";
    };
    const std::string where = "membrane mesh <" + source + ">: ";
    if (triangles.size() < 4)
      throw InputError(where + "has " + std::to_string(triangles.size()) +
                       " triangles; a closed surface needs at least 4.");

    const unsigned int n_vertices = vertices.cols();
    double             mean_edge2 = 0;
    for (unsigned int t = 0; t < triangles.size(); ++t)
      {
        for (const unsigned int v : triangles[t])
          if (v >= n_vertices)
            throw InputError(where + triangle_name(t) +
                             " refers to a node that does not exist.");
        mean_edge2 +=
          (vertices.col(triangles[t][1]) - vertices.col(triangles[t][0]))
            .squaredNorm();
      }
    mean_edge2 /= triangles.size();

    // Degenerate triangles: repeated nodes or (numerically) zero area.
    for (unsigned int t = 0; t < triangles.size(); ++t)
      {
        const auto &tri = triangles[t];
        const bool  repeated =
          tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
        const Eigen::Vector3d a = vertices.col(tri[0]);
        const double          twice_area =
          (vertices.col(tri[1]) - a).cross(vertices.col(tri[2]) - a).norm();
        if (repeated || twice_area <= 1e-10 * mean_edge2)
          throw InputError(where + triangle_name(t) +
                           " is degenerate (zero area).");
      }

    // Duplicate triangles: the same three nodes in any order.
    {
      std::map<std::array<unsigned int, 3>, unsigned int> seen;
      for (unsigned int t = 0; t < triangles.size(); ++t)
        {
          auto key = triangles[t];
          std::sort(key.begin(), key.end());
          const auto [it, inserted] = seen.emplace(key, t);
          if (!inserted)
            throw InputError(where + triangle_name(t) +
                             " duplicates triangle " +
                             triangle_label(it->second) + ".");
        }
    }

    // Edges: each undirected edge must be shared by exactly two triangles
    // that traverse it in opposite directions.
    struct EdgeUse
    {
      unsigned int triangle;
      bool         forward;
    };
    std::map<std::pair<unsigned int, unsigned int>, std::vector<EdgeUse>> edges;
    for (unsigned int t = 0; t < triangles.size(); ++t)
      for (unsigned int k = 0; k < 3; ++k)
        {
          const unsigned int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
          edges[{std::min(a, b), std::max(a, b)}].push_back({t, a < b});
        }

    const auto edge_name = [&](const std::pair<unsigned int, unsigned int> &e) {
      return "the edge between nodes " + node(e.first) + " and " +
             node(e.second);
    };
    for (const auto &[edge, uses] : edges)
      if (uses.size() > 2)
        throw InputError(where + "is not a manifold: " + edge_name(edge) +
                         " is shared by " + std::to_string(uses.size()) +
                         " triangles (" + triangle_name(uses[0].triangle) +
                         ", " + triangle_name(uses[1].triangle) + ", " +
                         triangle_name(uses[2].triangle) +
                         (uses.size() > 3 ? ", ...)." : ")."));
    for (const auto &[edge, uses] : edges)
      if (uses.size() == 1)
        throw InputError(where + "is not closed: " + edge_name(edge) +
                         " belongs only to " + triangle_name(uses[0].triangle) +
                         ". The membrane must enclose a volume.");

    std::vector<unsigned int> inconsistent(triangles.size(), 0);
    bool                      any_inconsistent = false;
    for (const auto &entry : edges)
      {
        const auto &uses = entry.second;
        if (uses[0].forward == uses[1].forward)
          {
            ++inconsistent[uses[0].triangle];
            ++inconsistent[uses[1].triangle];
            any_inconsistent = true;
          }
      }
    if (any_inconsistent)
      {
        const unsigned int worst =
          std::max_element(inconsistent.begin(), inconsistent.end()) -
          inconsistent.begin();
        throw InputError(
          where + "is not consistently oriented: " + triangle_name(worst) +
          " is inverted with respect to its neighbours (swap "
          "two of its nodes).");
      }

    // Connectivity: one surface, found by a flood fill over shared edges.
    {
      std::vector<unsigned int> parent(triangles.size());
      std::iota(parent.begin(), parent.end(), 0u);
      const auto find = [&parent](unsigned int i) {
        while (parent[i] != i)
          i = parent[i] = parent[parent[i]];
        return i;
      };
      for (const auto &entry : edges)
        parent[find(entry.second[0].triangle)] = find(entry.second[1].triangle);
      std::set<unsigned int> roots;
      for (unsigned int t = 0; t < triangles.size(); ++t)
        roots.insert(find(t));
      if (roots.size() != 1)
        throw InputError(where + "consists of " + std::to_string(roots.size()) +
                         " separate surfaces; one capsule is one closed "
                         "surface.");
    }

    // Outward orientation: the enclosed volume must come out positive.
    double volume = 0;
    for (const auto &tri : triangles)
      volume += vertices.col(tri[0]).dot(
                  vertices.col(tri[1]).cross(vertices.col(tri[2]))) /
                6.;
    if (volume <= 0)
      throw InputError(where +
                       "is oriented inward (its enclosed volume comes out "
                       "negative); reverse the node order of every "
                       "triangle.");
  }
} // namespace Capsule
