#include "suffusion/fem/gmsh_reader.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace suffusion::fem {

namespace {

constexpr int line3_type = 8;    // gmsh: 3-node second-order line
constexpr int quad8_type = 16;   // gmsh: 8-node second-order (serendipity) quadrangle

// Reads the file line by line, keeping the line number for the messages.
class Lines {
 public:
  Lines(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  // The next non-empty line; throws at the end of the file.
  std::string next(const std::string& expecting) {
    std::string line;
    while (std::getline(in_, line)) {
      ++number_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") != std::string::npos) return line;
    }
    fail("the file ends where " + expecting + " was expected");
  }
  bool more(std::string& line) {
    while (std::getline(in_, line)) {
      ++number_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") != std::string::npos) return true;
    }
    return false;
  }
  // Whitespace-separated numbers of the next line, at least `count` of them.
  std::vector<double> numbers(std::size_t count, const std::string& what) {
    std::istringstream fields(next(what));
    std::vector<double> values;
    double v;
    while (fields >> v) values.push_back(v);
    if (values.size() < count || !fields.eof()) {
      fail(what + ": expected " + std::to_string(count) + " numbers");
    }
    return values;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(source_ + ":" + std::to_string(number_) + ": " + what);
  }

 private:
  std::istream& in_;
  std::string source_;
  int number_ = 0;
};

long integer(Lines& lines, double v, const std::string& what) {
  if (v != static_cast<double>(static_cast<long>(v))) lines.fail(what + " must be an integer");
  return static_cast<long>(v);
}

struct EntityKey {
  int dim;
  long tag;
  bool operator<(const EntityKey& o) const { return dim != o.dim ? dim < o.dim : tag < o.tag; }
};

}  // namespace

Mesh read_gmsh(std::istream& in, const std::string& source) {
  Lines lines(in, source);
  std::map<std::pair<int, long>, std::string> physical_names;   // (dim, tag) -> name
  std::map<EntityKey, std::vector<long>> entity_physicals;      // entity -> physical tags
  std::map<long, int> node_index;                               // gmsh tag -> our index
  Mesh mesh;
  struct Line3 {
    std::array<int, 3> nodes;
    EntityKey entity;
  };
  std::vector<Line3> boundary_lines;
  std::vector<EntityKey> element_entity;
  bool format_seen = false, nodes_seen = false, elements_seen = false;

  std::string line;
  while (lines.more(line)) {
    if (line == "$MeshFormat") {
      const std::vector<double> f = lines.numbers(3, "the format line (version, file type, data size)");
      if (f[0] < 4.1 || f[0] >= 5.0) lines.fail("MSH version " + std::to_string(f[0]) + "; accepted: 4.1 (gmsh -format msh41)");
      if (f[1] != 0.0) lines.fail("a binary MSH file; accepted: ASCII (gmsh -format msh41 without -bin)");
      format_seen = true;
    } else if (line == "$PhysicalNames") {
      const long count = integer(lines, lines.numbers(1, "the number of physical names")[0], "the count");
      for (long k = 0; k < count; ++k) {
        std::istringstream fields(lines.next("a physical name"));
        int dim;
        long tag;
        std::string name;
        if (!(fields >> dim >> tag) || !std::getline(fields >> std::ws, name) || name.size() < 2 || name.front() != '"' ||
            name.back() != '"') {
          lines.fail("a physical name line: expected `dim tag \"name\"`");
        }
        physical_names[{dim, tag}] = name.substr(1, name.size() - 2);
      }
    } else if (line == "$Entities") {
      const std::vector<double> counts = lines.numbers(4, "the entity counts (points, curves, surfaces, volumes)");
      for (int dim = 0; dim < 4; ++dim) {
        for (long k = 0; k < integer(lines, counts[static_cast<std::size_t>(dim)], "an entity count"); ++k) {
          const std::vector<double> e = lines.numbers(dim == 0 ? 5 : 8, "an entity");
          const std::size_t at = dim == 0 ? 4 : 7;  // the number of physical tags
          const long physicals = integer(lines, e[at], "the number of physical tags");
          if (e.size() < at + 1 + static_cast<std::size_t>(physicals)) lines.fail("an entity lists fewer physical tags than it says");
          auto& tags = entity_physicals[{dim, integer(lines, e[0], "an entity tag")}];
          for (long p = 0; p < physicals; ++p) tags.push_back(std::abs(integer(lines, e[at + 1 + static_cast<std::size_t>(p)], "a physical tag")));
        }
      }
    } else if (line == "$Nodes") {
      const std::vector<double> header = lines.numbers(4, "the node header (blocks, nodes, min tag, max tag)");
      for (long b = 0; b < integer(lines, header[0], "the block count"); ++b) {
        const std::vector<double> block = lines.numbers(4, "a node block header (dim, entity, parametric, count)");
        if (block[2] != 0.0) lines.fail("parametric node coordinates; accepted: none (the default of gmsh)");
        const long count = integer(lines, block[3], "the node count");
        std::vector<long> tags;
        for (long k = 0; k < count; ++k) tags.push_back(integer(lines, lines.numbers(1, "a node tag")[0], "a node tag"));
        for (const long tag : tags) {
          const std::vector<double> x = lines.numbers(3, "node coordinates (x, y, z)");
          if (!node_index.emplace(tag, static_cast<int>(mesh.nodes_m.size())).second) {
            lines.fail("node " + std::to_string(tag) + " appears twice");
          }
          mesh.nodes_m.emplace_back(x[0], x[1]);
        }
      }
      nodes_seen = true;
    } else if (line == "$Elements") {
      if (!nodes_seen) lines.fail("$Elements before $Nodes");
      const std::vector<double> header = lines.numbers(4, "the element header (blocks, elements, min tag, max tag)");
      for (long b = 0; b < integer(lines, header[0], "the block count"); ++b) {
        const std::vector<double> block = lines.numbers(4, "an element block header (dim, entity, type, count)");
        const int dim = static_cast<int>(integer(lines, block[0], "the dimension"));
        const EntityKey entity{dim, integer(lines, block[1], "the entity tag")};
        const int type = static_cast<int>(integer(lines, block[2], "the element type"));
        const long count = integer(lines, block[3], "the element count");
        if (dim >= 2 && type != quad8_type) {
          lines.fail("element type " + std::to_string(type) + " in a " + std::to_string(dim) +
                     "-D block; accepted: 16, the 8-node quadrangle (Mesh.ElementOrder = 2, "
                     "Mesh.SecondOrderIncomplete = 1, quadrangles recombined)");
        }
        for (long k = 0; k < count; ++k) {
          const std::vector<double> e = lines.numbers(1, "an element");
          const auto node = [&](std::size_t i) {
            const auto found = node_index.find(integer(lines, e.at(i), "a node tag"));
            if (found == node_index.end()) lines.fail("element " + std::to_string(static_cast<long>(e[0])) + " names node " + std::to_string(static_cast<long>(e[i])) + ", not in $Nodes");
            return found->second;
          };
          if (type == quad8_type) {
            if (e.size() != 9) lines.fail("an 8-node quadrangle lists " + std::to_string(e.size() - 1) + " nodes");
            std::array<int, 8> element;
            for (std::size_t a = 0; a < 8; ++a) element[a] = node(a + 1);
            mesh.elements.push_back(element);
            element_entity.push_back(entity);
          } else if (type == line3_type) {
            if (e.size() != 4) lines.fail("a 3-node line lists " + std::to_string(e.size() - 1) + " nodes");
            boundary_lines.push_back({{node(1), node(2), node(3)}, entity});
          }
        }
      }
      elements_seen = true;
    } else if (line.size() > 1 && line[0] == '$' && line.rfind("$End", 0) != 0) {
      // A section we do not use ($Periodic, $NodeData, ...): skip to its end.
      const std::string end = "$End" + line.substr(1);
      std::string skipped;
      while (skipped != end) skipped = lines.next(end);
    }
  }
  if (!format_seen) lines.fail("no $MeshFormat section: not a gmsh MSH file");
  if (!elements_seen || mesh.elements.empty()) lines.fail("no 8-node quadrangles ($Elements of type 16)");

  const auto names_of = [&](const EntityKey& entity) {
    std::vector<std::string> names;
    const auto found = entity_physicals.find(entity);
    if (found == entity_physicals.end()) return names;
    for (const long tag : found->second) {
      const auto name = physical_names.find({entity.dim, tag});
      names.push_back(name != physical_names.end() ? name->second : "physical " + std::to_string(tag));
    }
    return names;
  };
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    for (const std::string& name : names_of(element_entity[e])) {
      auto& group = mesh.node_groups[name];
      group.insert(group.end(), mesh.elements[e].begin(), mesh.elements[e].end());
    }
  }
  // Element sides by their corner nodes, to find the sides the boundary lines lie on.
  std::map<std::pair<int, int>, Edge> sides;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    for (int side = 0; side < 4; ++side) {
      const int a = mesh.elements[e][static_cast<std::size_t>(side)], b = mesh.elements[e][static_cast<std::size_t>((side + 1) % 4)];
      sides[{std::min(a, b), std::max(a, b)}] = {static_cast<int>(e), side};
    }
  }
  for (const Line3& l : boundary_lines) {
    const std::vector<std::string> names = names_of(l.entity);
    if (names.empty()) continue;
    const auto side = sides.find({std::min(l.nodes[0], l.nodes[1]), std::max(l.nodes[0], l.nodes[1])});
    for (const std::string& name : names) {
      auto& group = mesh.node_groups[name];
      group.insert(group.end(), l.nodes.begin(), l.nodes.end());
      if (side == sides.end()) {
        throw std::invalid_argument(source + ": a line of physical group '" + name +
                                    "' lies on no element side (is it on the mesh's boundary?)");
      }
      mesh.edge_groups[name].push_back(side->second);
    }
  }
  for (auto& [name, nodes] : mesh.node_groups) {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
  try {
    check_mesh(mesh);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(source + ": " + error.what());
  }
  return mesh;
}

Mesh read_gmsh(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open the mesh file");
  return read_gmsh(in, file.string());
}

}  // namespace suffusion::fem
