#include "suffusion/dem/vtk_output.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "suffusion/common/atomic_file.hpp"

namespace suffusion::dem {

namespace {

// Writes `content` through common's replace_atomically: a killed run leaves the old file or
// the new one, complete.
void write_atomically(const std::filesystem::path& target, const std::string& content) {
  replace_atomically(target, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  });
}

// The shortest text that reads back as exactly x.
void put(std::string& out, double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, result.ptr);
}

void put(std::string& out, std::int64_t x) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, result.ptr);
}

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string unescaped(const std::string& text) {
  std::string out = text;
  for (const auto& [from, to] :
       {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}}) {
    for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + 1)) {
      out.replace(at, std::strlen(from), to);
    }
  }
  return out;
}

// One <DataArray> of `components` values per entry, `count` entries, value(k) the k-th number.
template <class Value>
void data_array(std::string& out, const char* type, const char* name, int components,
                std::size_t count, const Value& value) {
  out += "        <DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\" NumberOfComponents=\"";
  put(out, static_cast<std::int64_t>(components));
  out += "\" format=\"ascii\">\n";
  const std::size_t values = count * static_cast<std::size_t>(components);
  for (std::size_t k = 0; k < values; ++k) {
    out += (k % 12 == 0) ? "          " : " ";
    put(out, value(k));
    if (k % 12 == 11 || k + 1 == values) out += '\n';
  }
  out += "        </DataArray>\n";
}

void vectors(std::string& out, const char* name, const std::vector<Eigen::Vector3d>& v) {
  data_array(out, "Float64", name, 3, v.size(),
             [&](std::size_t k) { return v[k / 3][static_cast<Eigen::Index>(k % 3)]; });
}

const char* header = "<?xml version=\"1.0\"?>\n";

}  // namespace

void write_spheres_vtp(const std::filesystem::path& file, const DemSystem& system) {
  const Particles& p = system.particles();
  const std::size_t n = p.size();
  std::string out = header;
  out +=
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  out += "  <PolyData>\n    <Piece NumberOfPoints=\"";
  put(out, static_cast<std::int64_t>(n));
  out += "\" NumberOfVerts=\"";
  put(out, static_cast<std::int64_t>(n));
  out += "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out += "      <PointData Scalars=\"radius_m\" Vectors=\"velocity_m_s\">\n";
  data_array(out, "Float64", "radius_m", 1, n, [&](std::size_t k) { return p.radius_m[k]; });
  data_array(out, "Float64", "diameter_m", 1, n,
             [&](std::size_t k) { return 2.0 * p.radius_m[k]; });
  vectors(out, "velocity_m_s", p.velocity_m_s);
  vectors(out, "angular_velocity_rad_s", p.angular_velocity_rad_s);
  vectors(out, "force_N", p.force_N);
  data_array(out, "UInt8", "grain", 1, n,
             [&](std::size_t k) { return static_cast<std::int64_t>(p.grain[k]); });
  data_array(out, "Int64", "id", 1, n, [&](std::size_t k) { return static_cast<std::int64_t>(p.id[k]); });
  out += "      </PointData>\n      <Points>\n";
  vectors(out, "position_m", p.position_m);
  out += "      </Points>\n      <Verts>\n";
  data_array(out, "Int64", "connectivity", 1, n,
             [&](std::size_t k) { return static_cast<std::int64_t>(k); });
  data_array(out, "Int64", "offsets", 1, n,
             [&](std::size_t k) { return static_cast<std::int64_t>(k + 1); });
  out += "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_atomically(file, out);
}

void write_walls_vtp(const std::filesystem::path& file, const DemSystem& system,
                     double half_side_m) {
  const std::vector<PlaneWall>& walls = system.walls();
  const Particles& p = system.particles();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : p.position_m) centroid += x;
  if (p.size() > 0) centroid /= static_cast<double>(p.size());
  std::vector<Eigen::Vector3d> corners;
  for (const PlaneWall& wall : walls) {
    const auto [u, v] = wall.in_plane_axes();
    const Eigen::Vector3d c = centroid - wall.distance(centroid) * wall.normal;
    for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      corners.push_back(c + half_side_m * (a * u + b * v));
    }
  }
  const std::size_t w = walls.size();
  std::string out = header;
  out +=
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  out += "  <PolyData>\n    <Piece NumberOfPoints=\"";
  put(out, static_cast<std::int64_t>(4 * w));
  out += "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"";
  put(out, static_cast<std::int64_t>(w));
  out += "\">\n      <CellData Scalars=\"normal_force_N\">\n";
  data_array(out, "Float64", "normal_force_N", 1, w,
             [&](std::size_t k) { return walls[k].normal_force_N; });
  data_array(out, "UInt8", "servo", 1, w,
             [&](std::size_t k) { return static_cast<std::int64_t>(walls[k].servo.has_value()); });
  data_array(out, "UInt8", "sieve", 1, w,
             [&](std::size_t k) { return static_cast<std::int64_t>(walls[k].sieve.has_value()); });
  data_array(out, "Float64", "velocity_m_s", 3, w, [&](std::size_t k) {
    return walls[k / 3].velocity_m_s[static_cast<Eigen::Index>(k % 3)];
  });
  out += "      </CellData>\n      <Points>\n";
  vectors(out, "position_m", corners);
  out += "      </Points>\n      <Polys>\n";
  data_array(out, "Int64", "connectivity", 1, 4 * w,
             [&](std::size_t k) { return static_cast<std::int64_t>(k); });
  data_array(out, "Int64", "offsets", 1, w,
             [&](std::size_t k) { return static_cast<std::int64_t>(4 * (k + 1)); });
  out += "      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_atomically(file, out);
}

ParaViewSeries::ParaViewSeries(std::filesystem::path directory, std::string name,
                               double wall_half_side_m)
    : directory_(std::move(directory)),
      name_(std::move(name)),
      wall_half_side_m_(wall_half_side_m) {
  if (name_.empty()) throw std::invalid_argument("ParaView series: empty name");
  if (!(wall_half_side_m_ >= 0.0))
    throw std::invalid_argument("ParaView series: wall half side must be >= 0 m");
  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error)
    throw std::runtime_error("cannot create " + directory_.string() + ": " + error.message());
  // Resume: the entries of our own collection file, one <DataSet .../> per line.
  std::ifstream in(collection_file());
  const auto attribute = [](const std::string& line, const std::string& key) {
    const std::size_t at = line.find(" " + key + "=\"");
    if (at == std::string::npos) return std::string();
    const std::size_t from = at + key.size() + 3;
    return unescaped(line.substr(from, line.find('"', from) - from));
  };
  for (std::string line; std::getline(in, line);) {
    if (line.find("<DataSet") == std::string::npos) continue;
    const std::string time = attribute(line, "timestep"), part = attribute(line, "part"),
                      file = attribute(line, "file");
    if (time.empty() || file.empty()) {
      throw std::runtime_error("cannot resume " + collection_file().string() +
                               ": unreadable entry: " + line);
    }
    double time_s = 0.0;
    int part_index = 0;
    const bool read_time =
        std::from_chars(time.data(), time.data() + time.size(), time_s).ec == std::errc{};
    const bool read_part =
        part.empty() ||
        std::from_chars(part.data(), part.data() + part.size(), part_index).ec == std::errc{};
    if (!read_time || !read_part) {
      throw std::runtime_error("cannot resume " + collection_file().string() +
                               ": unreadable entry: " + line);
    }
    snapshots_.push_back({time_s, part_index, file});
  }
}

void ParaViewSeries::add(const DemSystem& system) {
  const double t = system.time_s();
  std::erase_if(snapshots_, [t](const ParaViewSnapshot& s) { return s.time_s >= t; });
  const std::string step = std::to_string(system.steps());
  const std::string spheres = name_ + "_" + step + ".vtp";
  write_spheres_vtp(directory_ / spheres, system);
  snapshots_.push_back({t, 0, spheres});
  if (wall_half_side_m_ > 0.0 && !system.walls().empty()) {
    const std::string walls = name_ + "_walls_" + step + ".vtp";
    write_walls_vtp(directory_ / walls, system, wall_half_side_m_);
    snapshots_.push_back({t, 1, walls});
  }
  write_collection();
}

void ParaViewSeries::write_collection() const {
  std::string out = header;
  out +=
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const ParaViewSnapshot& s : snapshots_) {
    out += "    <DataSet timestep=\"";
    put(out, s.time_s);
    out += "\" group=\"\" part=\"";
    put(out, static_cast<std::int64_t>(s.part));
    out += "\" file=\"" + escaped(s.file) + "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  write_atomically(collection_file(), out);
}

}  // namespace suffusion::dem
