// Checkpoint and restart of the DEM engine (system_checkpoint.hpp): a run interrupted by a
// checkpoint and continued from it in a fresh system is bit-identical to the uninterrupted
// run, directly and through a run file, for one thread and for two; a checkpoint of another
// set-up is refused with a message naming what differs. And the ParaView output
// (vtk_output.hpp), read back by an independent XML parser (read_vtp.py, Python's
// xml.etree): well-formed, the right counts, every value exact.
//
// The scene: 32 coarse grains (radius 0.9-1 mm) resting on a sieve (1 mm openings, 1.1 mm
// pitch) and 256 fines (radius 0.15 mm) thrown down and sideways among them, periodic
// sideways, under gravity and a stress-servoed lid: fines pass and are removed in both halves
// of the run, grains collide and slide on each other and on the bars, the lid moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "python_check.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/dem/system_checkpoint.hpp"
#include "suffusion/dem/vtk_output.hpp"
#include "temp_dir.hpp"

namespace suffusion::dem {
namespace {

constexpr double density = 2650.0;
constexpr double pitch = 1.1e-3;
constexpr double box = 8 * pitch;  // periodic in x and y
constexpr std::size_t spheres = 288;
constexpr double time_step = 5e-7;  // s

Material material() {
  Material m;
  m.restitution = 0.5;
  return m;
}

// sort_min_spheres 0: the spheres are reordered along a space-filling curve at the builds.
DemSystem scene(int threads, std::size_t sort_min_spheres = DemSettings{}.sort_min_spheres) {
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Particles p;
  // Coarse: 2 layers of 4 x 4, the lower one touching the sieve, the upper one staggered.
  for (int k = 0; k < 32; ++k) {
    const double r = 0.95e-3 + 0.05e-3 * unit(random);
    const double shift = k < 16 ? 0.0 : box / 8;
    p.add(
        {(k % 4 + 0.5) * box / 4 + shift, (k / 4 % 4 + 0.5) * box / 4 + shift, k < 16 ? r : 2.3e-3},
        r, density, Grain::coarse);
  }
  // Fines: at random where there is room, thrown down and sideways.
  while (p.size() < spheres) {
    const Eigen::Vector3d x(0.5 * box * (1 + unit(random)), 0.5 * box * (1 + unit(random)),
                            2.4e-3 + 2.2e-3 * unit(random));
    bool room = true;
    for (std::size_t j = 0; j < p.size() && room; ++j) {
      Eigen::Vector3d d = x - p.position_m[j];
      for (int a = 0; a < 2; ++a) d[a] -= box * std::round(d[a] / box);
      room = d.norm() > p.radius_m[j] + 0.17e-3;
    }
    if (room) {
      p.add(x, 0.15e-3, density, Grain::fine,
            {0.3 * unit(random), 0.3 * unit(random), -0.6 + 0.3 * unit(random)});
    }
  }
  double top = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j)
    top = std::max(top, p.position_m[j].z() + p.radius_m[j]);
  PlaneWall sieve;
  sieve.sieve = SieveOpenings{1.0e-3, pitch};
  PlaneWall lid;
  lid.normal = -Eigen::Vector3d::UnitZ();
  lid.point_m = {0.0, 0.0, top + 0.05e-3};
  lid.servo = StressServo{200.0, box * box, 1e-3, 0.2};
  DemSettings s;
  s.time_step_s = time_step;
  s.threads = threads;
  s.sort_min_spheres = sort_min_spheres;
  s.gravity_m_s2 = {0, 0, -9.81};
  s.periodic.upper_m = {box, box, 0.0};
  s.periodic.periodic = {true, true, false};
  return DemSystem(p, {sieve, lid}, material(), material(), s);
}

// Every array of two checkpoints equal bit for bit; names the first difference.
void expect_bit_identical(const Checkpoint& a, const Checkpoint& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(std::memcmp(&a.time_s, &b.time_s, sizeof a.time_s), 0);
  const auto compare = [](const auto& x, const auto& y, const char* kind) {
    ASSERT_EQ(x.size(), y.size()) << kind << " arrays";
    for (const auto& [name, values] : x) {
      const auto it = y.find(name);
      ASSERT_NE(it, y.end()) << name;
      ASSERT_EQ(values.size(), it->second.size()) << name;
      for (std::size_t k = 0; k < values.size(); ++k) {
        ASSERT_EQ(std::memcmp(&values[k], &it->second[k], sizeof values[k]), 0)
            << name << "[" << k << "]: " << values[k] << " vs " << it->second[k];
      }
    }
  };
  compare(a.reals, b.reals, "real");
  compare(a.integers, b.integers, "integer");
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// The public state of two systems equal bit for bit.
void expect_same_state(const DemSystem& a, const DemSystem& b) {
  const Particles& p = a.particles();
  const Particles& q = b.particles();
  EXPECT_TRUE(same_bits(p.position_m, q.position_m));
  EXPECT_TRUE(same_bits(p.velocity_m_s, q.velocity_m_s));
  EXPECT_TRUE(same_bits(p.angular_velocity_rad_s, q.angular_velocity_rad_s));
  EXPECT_TRUE(same_bits(p.force_N, q.force_N));
  EXPECT_TRUE(same_bits(p.torque_Nm, q.torque_Nm));
  EXPECT_TRUE(same_bits(p.radius_m, q.radius_m));
  EXPECT_TRUE(same_bits(p.mass_kg, q.mass_kg));
  EXPECT_TRUE(same_bits(p.inertia_kg_m2, q.inertia_kg_m2));
  EXPECT_TRUE(same_bits(p.grain, q.grain));
  EXPECT_EQ(p.id, q.id);
  ASSERT_EQ(a.passed().size(), b.passed().size());
  for (std::size_t k = 0; k < a.passed().size(); ++k) {
    EXPECT_EQ(a.passed()[k].time_s, b.passed()[k].time_s);
    EXPECT_EQ(a.passed()[k].mass_kg, b.passed()[k].mass_kg);
    EXPECT_EQ(a.passed()[k].wall, b.passed()[k].wall);
    EXPECT_EQ(a.passed()[k].id, b.passed()[k].id);
  }
  for (std::size_t w = 0; w < a.walls().size(); ++w) {
    EXPECT_EQ(a.walls()[w].point_m, b.walls()[w].point_m);
    EXPECT_EQ(a.walls()[w].force_on_wall_N, b.walls()[w].force_on_wall_N);
  }
  EXPECT_EQ(a.time_s(), b.time_s());
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.neighbors().builds(), b.neighbors().builds());
  expect_bit_identical(checkpoint(a), checkpoint(b));
}

bool any_nonzero(const std::vector<double>& values) {
  for (double v : values) {
    if (v != 0.0) return true;
  }
  return false;
}

// From `start`, m steps, checkpoint, m more (A); a fresh system restored from the checkpoint,
// m steps (B): A and B bit-identical.
void continued_is_bit_identical(const Checkpoint& start, int threads, long m,
                                std::size_t sort_min_spheres = DemSettings{}.sort_min_spheres) {
  DemSystem a = scene(threads, sort_min_spheres);
  restore(a, start);
  a.run(m);
  const Checkpoint saved = checkpoint(a);
  a.run(m);
  DemSystem b = scene(threads, sort_min_spheres);
  restore(b, saved);
  expect_bit_identical(checkpoint(b), saved);
  b.run(m);
  expect_same_state(a, b);
}

TEST(DemRestart, ContinuedFromACheckpointIsBitIdentical) {
  DemSystem a = scene(1);
  a.run(4000);
  const Checkpoint saved = checkpoint(a);
  // The state is not trivial: grains passed and removed, contacts with tangential and
  // rolling history between spheres and with the sieve, a moving servo lid, list rebuilds.
  EXPECT_GT(a.passed().size(), 0u);
  EXPECT_LT(a.particles().size(), spheres);
  EXPECT_GT(a.contacts(), 0u);
  EXPECT_TRUE(any_nonzero(saved.reals.at("neighbors.history")));
  EXPECT_TRUE(any_nonzero(saved.reals.at("walls.history")));
  EXPECT_NE(a.walls()[1].velocity_m_s.z(), 0.0);
  EXPECT_GT(a.neighbors().builds(), 2);
  const std::size_t passed_at_checkpoint = a.passed().size();
  a.run(4000);
  EXPECT_GT(a.passed().size(), passed_at_checkpoint) << "no grain passed after the checkpoint";

  DemSystem b = scene(1);
  restore(b, saved);
  expect_bit_identical(checkpoint(b), saved);
  b.run(4000);
  expect_same_state(a, b);
}

// Two threads, from a state with contacts reached on one thread (a checkpoint restores on any
// thread count).
TEST(DemRestart, ContinuedFromACheckpointIsBitIdenticalWithTwoThreads) {
  DemSystem a = scene(1);
  a.run(4000);
  continued_is_bit_identical(checkpoint(a), 2, 300);
}

// Sorted at the builds: a checkpoint stores the current order, and the sorting is a function
// of the state, so the continuation is the same; the ids of the spheres and of the passed
// grains stay a permutation of those set up.
TEST(DemRestart, ContinuedFromACheckpointIsBitIdenticalWhenSorted) {
  DemSystem a = scene(1, 0);
  a.run(4000);
  std::vector<std::size_t> ids = a.particles().id;
  for (const PassedGrain& g : a.passed()) ids.push_back(g.id);
  std::sort(ids.begin(), ids.end());
  for (std::size_t k = 0; k < spheres; ++k) ASSERT_EQ(ids[k], k);
  EXPECT_FALSE(std::is_sorted(a.particles().id.begin(), a.particles().id.end())) << "not reordered";
  continued_is_bit_identical(checkpoint(a), 1, 1500, 0);
  continued_is_bit_identical(checkpoint(a), 2, 300, 0);
}

TEST(DemRestart, ContinuedFromARunFileIsBitIdentical) {
  testing::TempDir dir;
  const auto file = dir / "dem.h5";
  DemSystem a = scene(1);
  a.run(3000);
  {
    RunWriter writer(file, {"dem_ref", "test", "dem_restart_test", "", 17, 1},
                     {{"passed", "-", "grains passed so far"}});
    writer.append(a.time_s(), std::vector<double>{static_cast<double>(a.passed().size())});
    writer.commit(checkpoint(a));
    writer.close();
  }
  a.run(3000);

  const std::optional<Checkpoint> read = RunReader(file).checkpoint();
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->series_rows, 1u);
  DemSystem b = scene(1);
  restore(b, *read);
  b.run(3000);
  expect_same_state(a, b);
}

std::string restore_error(DemSystem& system, const Checkpoint& c) {
  try {
    restore(system, c);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DemRestart, AMismatchingCheckpointIsRefusedByName) {
  DemSystem source = scene(1);
  source.run(10);
  const Checkpoint good = checkpoint(source);
  DemSystem target = scene(1);
  const Checkpoint untouched = checkpoint(target);
  const auto contains = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };

  // Another sphere count: a system of one sphere less.
  Particles fewer = target.particles();
  for (auto* v : {&fewer.position_m, &fewer.velocity_m_s, &fewer.angular_velocity_rad_s,
                  &fewer.force_N, &fewer.torque_Nm}) {
    v->pop_back();
  }
  fewer.radius_m.pop_back();
  fewer.mass_kg.pop_back();
  fewer.inertia_kg_m2.pop_back();
  fewer.grain.pop_back();
  const Material m = material();
  DemSettings s;
  s.time_step_s = time_step;
  s.periodic = target.box();
  DemSystem smaller(fewer, target.walls(), m, m, s);
  std::string message = restore_error(smaller, good);
  EXPECT_TRUE(contains(message, "288 spheres")) << message;
  EXPECT_TRUE(contains(message, "set up with 287 spheres")) << message;

  // Another wall count.
  DemSystem one_wall(target.particles(), {target.walls()[0]}, m, m, s);
  message = restore_error(one_wall, good);
  EXPECT_TRUE(contains(message, "2 walls, this system has 1")) << message;

  // Another time step.
  s.time_step_s = 0.5 * time_step;
  DemSystem other_step(target.particles(), target.walls(), m, m, s);
  message = restore_error(other_step, good);
  EXPECT_TRUE(contains(message, "time step")) << message;

  // Another material.
  Material rougher = m;
  rougher.friction = 0.6;
  s.time_step_s = time_step;
  DemSystem other_material(target.particles(), target.walls(), rougher, m, s);
  message = restore_error(other_material, good);
  EXPECT_TRUE(contains(message, "sphere contacts' friction is 0.5")) << message;

  // A missing array, and an array of the wrong size.
  Checkpoint missing = good;
  missing.integers.erase("neighbors.partner");
  message = restore_error(target, missing);
  EXPECT_TRUE(contains(message, "missing integer array 'neighbors.partner'")) << message;
  Checkpoint short_array = good;
  short_array.reals.at("particles.velocity_m_s").pop_back();
  message = restore_error(target, short_array);
  EXPECT_TRUE(contains(message, "'particles.velocity_m_s' has 863 values, expected 864"))
      << message;
  Checkpoint bad_partner = good;
  if (!bad_partner.integers.at("neighbors.partner").empty()) {
    bad_partner.integers.at("neighbors.partner")[0] = 100000;
    message = restore_error(target, bad_partner);
    EXPECT_TRUE(contains(message, "neighbour 100000 of 288 spheres")) << message;
  }

  // The refused restores left the system as it was.
  expect_bit_identical(checkpoint(target), untouched);
}

// --- ParaView output ---

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// read_vtp.py's output: "array FILE SECTION NAME COMPONENTS VALUE..." -> (FILE NAME) -> values.
struct ParsedSeries {
  std::vector<std::string> datasets;  // "TIME PART FILE"
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, std::string> pieces;  // FILE -> "POINTS VERTS POLYS"
};

ParsedSeries parse_with_python(const std::filesystem::path& pvd) {
  ParsedSeries out;
  const std::string command =
      std::string(testing::python) + " " + SUFFUSION_VTP_SCRIPT + " " + pvd.string();
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string text;
  char buffer[4096];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    text.append(buffer, got);
  const int status = ::pclose(pipe);
  EXPECT_EQ(status, 0) << command;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string kind, file;
    words >> kind;
    if (kind == "dataset") {
      out.datasets.push_back(line.substr(8));
    } else if (kind == "piece") {
      words >> file;
      std::string rest;
      std::getline(words, rest);
      out.pieces[file] = rest.substr(1);
    } else if (kind == "array") {
      std::string section, name;
      int components = 0;
      words >> file >> section >> name >> components;
      std::vector<double>& values = out.arrays[file + " " + name];
      for (std::string word; words >> word;) {
        double v = 0.0;
        std::from_chars(word.data(), word.data() + word.size(), v);
        values.push_back(v);
      }
    }
  }
  return out;
}

std::vector<double> flat(const std::vector<Eigen::Vector3d>& v) {
  std::vector<double> out;
  for (const auto& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

TEST(DemParaView, SnapshotsAndCollectionReadBackExactly) {
  testing::TempDir dir;
  DemSystem system = scene(1);
  system.run(2500);  // some fines have passed: ids are the indices of the survivors
  ParaViewSeries series(dir.path(), "bed", 5e-3);
  series.add(system);
  const Particles first = system.particles();
  const std::size_t n = first.size();
  const double first_time = system.time_s();
  const PlaneWall first_lid = system.walls()[1];
  system.run(100);
  series.add(system);
  ASSERT_EQ(series.snapshots().size(), 4u);  // spheres and walls, twice

  // Our own check, without Python: the counts in the file.
  const std::string text = read_text(dir / "bed_2500.vtp");
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"", 0), 0u);
  EXPECT_NE(text.find("<Piece NumberOfPoints=\"" + std::to_string(n) + "\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "bed_walls_2600.vtp"));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }

  ASSERT_TRUE(testing::python_imports("xml.etree.ElementTree", "python3"));
  const ParsedSeries parsed = parse_with_python(series.collection_file());
  ASSERT_EQ(parsed.datasets.size(), 4u);
  EXPECT_EQ(parsed.datasets[0].substr(parsed.datasets[0].find(' ')), " 0 bed_2500.vtp");
  EXPECT_EQ(parsed.datasets[1].substr(parsed.datasets[1].find(' ')), " 1 bed_walls_2500.vtp");
  EXPECT_EQ(parsed.datasets[2].substr(parsed.datasets[2].find(' ')), " 0 bed_2600.vtp");
  double time = 0.0;
  std::from_chars(parsed.datasets[0].data(),
                  parsed.datasets[0].data() + parsed.datasets[0].find(' '), time);
  EXPECT_EQ(time, first_time);
  EXPECT_EQ(parsed.pieces.at("bed_2500.vtp"), std::to_string(n) + " " + std::to_string(n) + " 0");
  EXPECT_EQ(parsed.pieces.at("bed_walls_2500.vtp"), "8 0 2");

  const auto array = [&](const std::string& name) {
    return parsed.arrays.at("bed_2500.vtp " + name);
  };
  EXPECT_EQ(array("position_m"), flat(first.position_m));
  EXPECT_EQ(array("velocity_m_s"), flat(first.velocity_m_s));
  EXPECT_EQ(array("angular_velocity_rad_s"), flat(first.angular_velocity_rad_s));
  EXPECT_EQ(array("force_N"), flat(first.force_N));
  EXPECT_EQ(array("radius_m"), first.radius_m);
  std::vector<double> diameter, grain, id;
  for (std::size_t i = 0; i < n; ++i) {
    diameter.push_back(2.0 * first.radius_m[i]);
    grain.push_back(static_cast<double>(first.grain[i]));
    id.push_back(static_cast<double>(first.id[i]));
  }
  EXPECT_EQ(array("diameter_m"), diameter);
  EXPECT_EQ(array("grain"), grain);
  EXPECT_EQ(array("id"), id);
  const std::vector<double> lid_force = parsed.arrays.at("bed_walls_2500.vtp normal_force_N");
  ASSERT_EQ(lid_force.size(), 2u);
  EXPECT_EQ(lid_force[1], first_lid.normal_force_N);
  EXPECT_EQ(parsed.arrays.at("bed_walls_2500.vtp sieve"), (std::vector<double>{1, 0}));
  EXPECT_EQ(parsed.arrays.at("bed_walls_2500.vtp servo"), (std::vector<double>{0, 1}));
  // The lid quad lies in the lid's plane.
  const std::vector<double> corners = parsed.arrays.at("bed_walls_2500.vtp position_m");
  for (std::size_t k = 4; k < 8; ++k) EXPECT_NEAR(corners[3 * k + 2], first_lid.point_m.z(), 1e-15);
}

// A series resumed after a restart keeps the earlier snapshots and replaces those at or
// after the restart's time.
TEST(DemParaView, AResumedSeriesReplacesWhatFollowedTheRestart) {
  testing::TempDir dir;
  DemSystem system = scene(1);
  Checkpoint saved;
  {
    ParaViewSeries series(dir.path());
    for (int k = 0; k < 3; ++k) {
      system.run(10);
      series.add(system);
      if (k == 0) saved = checkpoint(system);
    }
  }
  DemSystem restarted = scene(1);
  restore(restarted, saved);
  ParaViewSeries series(dir.path());
  ASSERT_EQ(series.snapshots().size(), 3u);
  EXPECT_EQ(series.snapshots()[2].file, "spheres_30.vtp");
  restarted.run(10);
  series.add(restarted);
  ASSERT_EQ(series.snapshots().size(), 2u);
  EXPECT_EQ(series.snapshots()[0].file, "spheres_10.vtp");
  EXPECT_EQ(series.snapshots()[1].file, "spheres_20.vtp");
  EXPECT_EQ(series.snapshots()[1].time_s, restarted.time_s());
  const ParaViewSeries reread(dir.path());
  ASSERT_EQ(reread.snapshots().size(), 2u);
  EXPECT_EQ(reread.snapshots()[1].time_s, restarted.time_s());
}

}  // namespace
}  // namespace suffusion::dem
