#include "suffusion/common/run_file.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <stdexcept>

#include "h5_util.hpp"
#include "suffusion/git_describe.hpp"

namespace suffusion {

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

void write_labels(hid_t object, const std::string& units, const std::string& description) {
  h5::write_attribute(object, "units", units);
  h5::write_attribute(object, "description", description);
}

// An empty, extendible, chunked 1-D dataset of doubles with a chunk cache that holds a chunk.
h5::Handle create_series(hid_t group, const std::string& name, std::size_t chunk_rows) {
  const hsize_t initial = 0;
  const hsize_t unlimited = H5S_UNLIMITED;
  const hsize_t chunk = chunk_rows;
  h5::Handle space(h5::check(H5Screate_simple(1, &initial, &unlimited), "dataspace"), H5Sclose);
  h5::Handle create(h5::check(H5Pcreate(H5P_DATASET_CREATE), "dataset property list"), H5Pclose);
  h5::check_status(H5Pset_chunk(create.get(), 1, &chunk), "chunk size");
  h5::Handle access(h5::check(H5Pcreate(H5P_DATASET_ACCESS), "dataset access list"), H5Pclose);
  const std::size_t chunk_bytes = chunk_rows * sizeof(double);
  h5::check_status(H5Pset_chunk_cache(access.get(), 101, 2 * chunk_bytes, 1.0), "chunk cache");
  return {h5::check(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                               create.get(), access.get()),
                    "creating series " + name),
          H5Dclose};
}

void append_to(hid_t dataset, hsize_t offset, const std::vector<double>& values) {
  const hsize_t count = values.size();
  const hsize_t extent = offset + count;
  h5::check_status(H5Dset_extent(dataset, &extent), "extending series");
  h5::Handle file_space(h5::check(H5Dget_space(dataset), "dataspace"), H5Sclose);
  h5::check_status(
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &offset, nullptr, &count, nullptr),
      "selecting rows");
  h5::Handle memory_space(h5::check(H5Screate_simple(1, &count, nullptr), "dataspace"), H5Sclose);
  h5::check_status(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                            H5P_DEFAULT, values.data()),
                   "writing series rows");
}

}  // namespace

struct RunWriter::Impl {
  std::filesystem::path path;
  RunWriterOptions options;
  std::vector<SeriesSpec> specs;
  h5::Handle file;
  h5::Handle summary;
  std::vector<h5::Handle> datasets;          // t first, then one per spec
  std::vector<std::vector<double>> pending;  // buffered rows, column by column
  std::uint64_t rows_on_disk = 0;
  double last_time = -std::numeric_limits<double>::infinity();
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

  void write_pending() {
    if (pending[0].empty()) return;
    for (std::size_t c = 0; c < datasets.size(); ++c) {
      append_to(datasets[c].get(), rows_on_disk, pending[c]);
    }
    rows_on_disk += pending[0].size();
    for (auto& column : pending) column.clear();
  }

  double wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
};

RunWriter::RunWriter(const std::filesystem::path& file, const RunInfo& info,
                     std::vector<SeriesSpec> series, RunWriterOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.path = file;
  s.options = options;
  s.specs = std::move(series);
  if (options.chunk_rows == 0) throw std::invalid_argument("RunWriter: chunk_rows must be > 0");
  for (const SeriesSpec& spec : s.specs) {
    if (spec.name.empty() || spec.name == "t" || spec.name.find('/') != std::string::npos) {
      throw std::invalid_argument("RunWriter: invalid series name '" + spec.name +
                                  "' (not empty, not 't', no '/')");
    }
  }
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());

  s.file = h5::create_file(file.string(), options.overwrite);
  const hid_t root = s.file.get();
  h5::write_attribute(root, "schema_version", run_file_schema_version);
  h5::write_attribute(root, "solver", info.solver);
  h5::write_attribute(root, "solver_version", info.solver_version);
  h5::write_attribute(root, "git_describe", std::string(SUFFUSION_GIT_DESCRIBE));
  h5::write_attribute(root, "scene", info.scene);
  h5::write_attribute(root, "scene_toml", info.scene_toml);
  h5::write_attribute(root, "seed", info.seed);
  h5::write_attribute(root, "threads", info.threads);
  h5::write_attribute(root, "created_utc", utc_now());
  h5::write_attribute(root, "wall_seconds", 0.0);

  h5::Handle group = h5::create_group(root, "series");
  s.datasets.push_back(create_series(group.get(), "t", options.chunk_rows));
  write_labels(s.datasets.back().get(), "s", "time");
  for (const SeriesSpec& spec : s.specs) {
    s.datasets.push_back(create_series(group.get(), spec.name, options.chunk_rows));
    write_labels(s.datasets.back().get(), spec.units, spec.description);
  }
  s.pending.assign(s.datasets.size(), {});
  for (auto& column : s.pending) column.reserve(options.chunk_rows);
  s.summary = h5::create_group(root, "summary");

  const std::string checkpoint_name = checkpoint_path_for(file).filename().string();
  h5::check_status(H5Lcreate_external(checkpoint_name.c_str(), "/checkpoint", root, "checkpoint",
                                      H5P_DEFAULT, H5P_DEFAULT),
                   "linking /checkpoint");
  h5::check_status(H5Fflush(root, H5F_SCOPE_GLOBAL), "flushing " + file.string());
}

RunWriter::~RunWriter() {
  try {
    close();
  } catch (...) {
    // Destructors must not throw; close() explicitly to see the error.
  }
}

void RunWriter::append(double time_s, std::span<const double> values) {
  Impl& s = *impl_;
  if (!s.file.valid()) throw std::logic_error("RunWriter::append after close()");
  if (values.size() != s.specs.size()) {
    throw std::invalid_argument("RunWriter::append: " + std::to_string(values.size()) +
                                " values given, the run file has " +
                                std::to_string(s.specs.size()) + " series");
  }
  if (!std::isfinite(time_s) || time_s < s.last_time) {
    throw std::invalid_argument("RunWriter::append: time " + std::to_string(time_s) +
                                " s is not finite or earlier than the previous row");
  }
  s.last_time = time_s;
  s.pending[0].push_back(time_s);
  for (std::size_t c = 0; c < values.size(); ++c) s.pending[c + 1].push_back(values[c]);
  if (s.pending[0].size() == s.options.chunk_rows) s.write_pending();
}

void RunWriter::write_summary(const std::string& name, double value, const std::string& units,
                              const std::string& description) {
  Impl& s = *impl_;
  if (name.empty() || name.find('/') != std::string::npos) {
    throw std::invalid_argument("RunWriter: invalid summary name '" + name + "'");
  }
  const hid_t group = s.summary.get();
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) > 0) {
    h5::check_status(H5Ldelete(group, name.c_str(), H5P_DEFAULT), "replacing summary " + name);
  }
  h5::Handle space(h5::check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  h5::Handle dataset(h5::check(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.get(),
                                          H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                               "creating summary " + name),
                     H5Dclose);
  h5::check_status(
      H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value),
      "writing summary " + name);
  write_labels(dataset.get(), units, description);
}

void RunWriter::flush() {
  Impl& s = *impl_;
  if (!s.file.valid()) return;
  s.write_pending();
  h5::write_attribute(s.file.get(), "wall_seconds", s.wall_seconds());
  h5::check_status(H5Fflush(s.file.get(), H5F_SCOPE_GLOBAL), "flushing " + s.path.string());
}

void RunWriter::commit(Checkpoint checkpoint) {
  flush();
  checkpoint.series_rows = impl_->rows_on_disk;
  write_checkpoint(checkpoint_path_for(impl_->path), checkpoint);
}

void RunWriter::close() {
  Impl& s = *impl_;
  if (!s.file.valid()) return;
  flush();
  s.datasets.clear();
  s.summary.reset();
  const hid_t id = s.file.release();
  h5::check_status(H5Fclose(id), "closing " + s.path.string());
}

std::uint64_t RunWriter::rows() const { return impl_->rows_on_disk + impl_->pending[0].size(); }

const std::filesystem::path& RunWriter::path() const { return impl_->path; }

struct RunReader::Impl {
  std::filesystem::path path;
  h5::Handle file;
};

RunReader::RunReader(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  impl_->path = file;
  if (!std::filesystem::exists(file)) {
    throw std::runtime_error("run file " + file.string() + " does not exist");
  }
  impl_->file = h5::open_file(file.string(), false);
  const hid_t root = impl_->file.get();
  if (!h5::has_attribute(root, "schema_version")) {
    throw std::runtime_error(file.string() + " is not a suffusion run file (no schema_version)");
  }
  const std::int64_t version = h5::read_integer_attribute(root, "schema_version");
  if (version < 1 || version > run_file_schema_version) {
    throw std::runtime_error(file.string() + " has run-file schema version " +
                             std::to_string(version) + "; this build reads versions 1 to " +
                             std::to_string(run_file_schema_version));
  }
}

RunReader::~RunReader() = default;

std::string RunReader::text_attribute(const std::string& name) const {
  return h5::read_text_attribute(impl_->file.get(), name);
}

std::int64_t RunReader::integer_attribute(const std::string& name) const {
  return h5::read_integer_attribute(impl_->file.get(), name);
}

double RunReader::real_attribute(const std::string& name) const {
  return h5::read_real_attribute(impl_->file.get(), name);
}

std::vector<std::string> RunReader::series_names() const {
  h5::Handle group = h5::open_group(impl_->file.get(), "series");
  return h5::link_names(group.get());
}

SeriesData RunReader::series(const std::string& name) const {
  h5::Handle group = h5::open_group(impl_->file.get(), "series");
  if (H5Lexists(group.get(), name.c_str(), H5P_DEFAULT) <= 0) {
    std::string known;
    for (const std::string& n : h5::link_names(group.get())) known += " " + n;
    throw std::runtime_error("run file " + impl_->path.string() + " has no series '" + name +
                             "'; it has:" + known);
  }
  h5::Handle dataset = h5::open_dataset(group.get(), name);
  h5::Handle space(h5::check(H5Dget_space(dataset.get()), "dataspace"), H5Sclose);
  SeriesData data{name, h5::read_text_attribute(dataset.get(), "units"),
                  h5::read_text_attribute(dataset.get(), "description"), {}};
  data.values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  if (!data.values.empty()) {
    h5::check_status(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                             data.values.data()),
                     "reading series " + name);
  }
  return data;
}

std::vector<SummaryValue> RunReader::summary() const {
  h5::Handle group = h5::open_group(impl_->file.get(), "summary");
  std::vector<SummaryValue> values;
  for (const std::string& name : h5::link_names(group.get())) {
    h5::Handle dataset = h5::open_dataset(group.get(), name);
    SummaryValue entry{name, 0.0, h5::read_text_attribute(dataset.get(), "units"),
                       h5::read_text_attribute(dataset.get(), "description")};
    h5::check_status(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                             &entry.value),
                     "reading summary " + name);
    values.push_back(std::move(entry));
  }
  return values;
}

std::optional<Checkpoint> RunReader::checkpoint() const {
  return read_checkpoint(checkpoint_path_for(impl_->path));
}

const std::filesystem::path& RunReader::path() const { return impl_->path; }

}  // namespace suffusion
