#include "suffusion/common/run_file.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <stdexcept>

#include "suffusion/common/atomic_file.hpp"
#include "checkpoint_io.hpp"
#include "h5_util.hpp"
#include "run_file_seal.hpp"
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

// An extendible, chunked 1-D dataset of doubles holding `values`, written in one call.
void write_series(hid_t group, const std::string& name, const std::vector<double>& values,
                  std::size_t chunk_rows, const std::string& units,
                  const std::string& description) {
  const hsize_t rows = values.size();
  const hsize_t unlimited = H5S_UNLIMITED;
  const hsize_t chunk = chunk_rows;
  h5::Handle space(h5::check(H5Screate_simple(1, &rows, &unlimited), "dataspace"), H5Sclose);
  h5::Handle create(h5::check(H5Pcreate(H5P_DATASET_CREATE), "dataset property list"), H5Pclose);
  h5::check_status(H5Pset_chunk(create.get(), 1, &chunk), "chunk size");
  h5::Handle access(h5::check(H5Pcreate(H5P_DATASET_ACCESS), "dataset access list"), H5Pclose);
  // A cache that holds one chunk and its neighbour, for readers that walk the series.
  h5::check_status(H5Pset_chunk_cache(access.get(), 101, 2 * chunk_rows * sizeof(double), 1.0),
                   "chunk cache");
  h5::Handle dataset(h5::check(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.get(),
                                          H5P_DEFAULT, create.get(), access.get()),
                               "creating series " + name),
                     H5Dclose);
  if (rows > 0) {
    h5::check_status(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                              values.data()),
                     "writing series " + name);
  }
  write_labels(dataset.get(), units, description);
}

void write_scalar(hid_t group, const SummaryValue& entry) {
  h5::Handle space(h5::check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  h5::Handle dataset(h5::check(H5Dcreate2(group, entry.name.c_str(), H5T_NATIVE_DOUBLE,
                                          space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                               "creating summary " + entry.name),
                     H5Dclose);
  h5::check_status(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                            &entry.value),
                   "writing summary " + entry.name);
  write_labels(dataset.get(), entry.units, entry.description);
}

}  // namespace

struct RunWriter::Impl {
  std::filesystem::path path;
  RunInfo info;
  RunWriterOptions options;
  std::string created_utc = utc_now();
  std::vector<SeriesSpec> specs;
  std::vector<std::vector<double>> columns;  // t first, then one per spec
  std::vector<SummaryValue> summary;
  std::optional<Checkpoint> checkpoint;
  bool closed = false;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  double earlier_wall_seconds = 0.0;  // of the runs this one resumes

  double wall_seconds() const {
    return earlier_wall_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }

  void write_file(bool complete) const {
    replace_atomically(path, [&](const std::filesystem::path& temporary) {
      write_hdf5(temporary, complete);
      run_file_seal::seal(temporary);  // once every handle is closed and HDF5 wrote its last byte
    });
  }

  void write_hdf5(const std::filesystem::path& temporary, bool complete) const {
    h5::Handle file = h5::create_file(temporary.string(), true, run_file_seal::header_bytes);
    const hid_t root = file.get();
    h5::write_attribute(root, "schema_version", run_file_schema_version);
    h5::write_attribute(root, "solver", info.solver);
    h5::write_attribute(root, "solver_version", info.solver_version);
    h5::write_attribute(root, "git_describe", std::string(SUFFUSION_GIT_DESCRIBE));
    h5::write_attribute(root, "scene", info.scene);
    h5::write_attribute(root, "scene_toml", info.scene_toml);
    h5::write_attribute(root, "seed", info.seed);
    h5::write_attribute(root, "threads", info.threads);
    h5::write_attribute(root, "created_utc", created_utc);
    h5::write_attribute(root, "wall_seconds", wall_seconds());
    h5::write_attribute(root, "complete", std::int64_t{complete ? 1 : 0});

    h5::Handle series = h5::create_group(root, "series");
    write_series(series.get(), "t", columns[0], options.chunk_rows, "s", "time");
    for (std::size_t c = 0; c < specs.size(); ++c) {
      write_series(series.get(), specs[c].name, columns[c + 1], options.chunk_rows,
                   specs[c].units, specs[c].description);
    }
    h5::Handle summary_group = h5::create_group(root, "summary");
    for (const SummaryValue& entry : summary) write_scalar(summary_group.get(), entry);
    if (checkpoint) h5::write_checkpoint_group(root, "checkpoint", *checkpoint);
    h5::check_status(H5Fclose(file.release()), "closing " + temporary.string());
  }
};

RunWriter::RunWriter(const std::filesystem::path& file, const RunInfo& info,
                     std::vector<SeriesSpec> series, RunWriterOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.path = file;
  s.info = info;
  s.options = options;
  s.specs = std::move(series);
  if (options.chunk_rows == 0) throw std::invalid_argument("RunWriter: chunk_rows must be > 0");
  for (const SeriesSpec& spec : s.specs) {
    if (spec.name.empty() || spec.name == "t" || spec.name.find('/') != std::string::npos) {
      throw std::invalid_argument("RunWriter: invalid series name '" + spec.name +
                                  "' (not empty, not 't', no '/')");
    }
  }
  if (!options.overwrite && std::filesystem::exists(file)) {
    throw std::runtime_error("run file " + file.string() +
                             " exists already; remove it or choose another name");
  }
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  s.columns.assign(s.specs.size() + 1, {});
  s.write_file(false);
}

RunWriter::RunWriter(const std::filesystem::path& file, const RunInfo& info, std::vector<SeriesSpec> series,
                     ResumeAtCheckpoint)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const RunReader reader(file);
  if (reader.complete()) throw std::runtime_error("run file " + file.string() + " is complete; nothing to resume");
  s.checkpoint = reader.checkpoint();
  if (!s.checkpoint) throw std::runtime_error("run file " + file.string() + " has no checkpoint to resume from");
  std::vector<std::string> names{"t"};
  for (const SeriesSpec& spec : series) names.push_back(spec.name);
  if (reader.series_names() != names) {
    throw std::runtime_error("run file " + file.string() + " holds other series than this run writes");
  }
  s.path = file;
  s.info = info;
  s.specs = std::move(series);
  s.created_utc = reader.text_attribute("created_utc");
  s.earlier_wall_seconds = reader.real_attribute("wall_seconds");
  for (const std::string& name : names) {
    std::vector<double> values = reader.series(name).values;
    if (values.size() < s.checkpoint->series_rows) {
      throw std::runtime_error("run file " + file.string() + ": series " + name + " is shorter than its checkpoint");
    }
    values.resize(s.checkpoint->series_rows);
    s.columns.push_back(std::move(values));
  }
  s.summary = reader.summary();
}

const std::optional<Checkpoint>& RunWriter::checkpoint() const { return impl_->checkpoint; }

RunWriter::~RunWriter() {
  if (impl_->closed) return;
  try {
    impl_->write_file(false);
  } catch (...) {
    // Destructors must not throw; close() explicitly to see the error.
  }
}

void RunWriter::append(double time_s, std::span<const double> values) {
  Impl& s = *impl_;
  if (s.closed) throw std::logic_error("RunWriter::append after close()");
  if (values.size() != s.specs.size()) {
    throw std::invalid_argument("RunWriter::append: " + std::to_string(values.size()) +
                                " values given, the run file has " +
                                std::to_string(s.specs.size()) + " series");
  }
  const std::vector<double>& t = s.columns[0];
  if (t.size() >= max_series_rows) {
    throw std::length_error("run file " + s.path.string() + ": more than " + std::to_string(max_series_rows) +
                            " rows; the scene's output settings should have been refused");
  }
  if (!std::isfinite(time_s) || (!t.empty() && time_s < t.back())) {
    throw std::invalid_argument("RunWriter::append: time " + std::to_string(time_s) +
                                " s is not finite or earlier than the previous row");
  }
  s.columns[0].push_back(time_s);
  for (std::size_t c = 0; c < values.size(); ++c) s.columns[c + 1].push_back(values[c]);
}

void RunWriter::write_summary(const std::string& name, double value, const std::string& units,
                              const std::string& description) {
  if (name.empty() || name.find('/') != std::string::npos) {
    throw std::invalid_argument("RunWriter: invalid summary name '" + name + "'");
  }
  for (SummaryValue& entry : impl_->summary) {
    if (entry.name == name) {
      entry = {name, value, units, description};
      return;
    }
  }
  impl_->summary.push_back({name, value, units, description});
}

void RunWriter::flush() {
  if (impl_->closed) throw std::logic_error("RunWriter::flush after close()");
  impl_->write_file(false);
}

void RunWriter::commit(Checkpoint checkpoint) {
  if (impl_->closed) throw std::logic_error("RunWriter::commit after close()");
  checkpoint.series_rows = rows();
  impl_->checkpoint = std::move(checkpoint);
  impl_->write_file(false);
}

void RunWriter::close() {
  if (impl_->closed) return;
  impl_->write_file(true);
  impl_->closed = true;
}

std::uint64_t RunWriter::rows() const { return impl_->columns[0].size(); }

const std::vector<double>& RunWriter::values(const std::string& name) const {
  if (name == "t") return impl_->columns[0];
  for (std::size_t k = 0; k < impl_->specs.size(); ++k) {
    if (impl_->specs[k].name == name) return impl_->columns[k + 1];
  }
  throw std::invalid_argument("RunWriter: no series '" + name + "'");
}

const std::filesystem::path& RunWriter::path() const { return impl_->path; }

struct RunReader::Impl {
  std::filesystem::path path;
  h5::Handle file;
};

namespace {

// The layout RunWriter writes, checked on open: root attributes of their types, /series of
// equal-length 1-D doubles with their labels, /summary of labelled scalar doubles.
void check_layout(hid_t root, const std::string& file) {
  auto require = [&](bool holds, const std::string& what) {
    if (!holds) throw RunFileError(file + " is not a run file of this layout: " + what);
  };
  require(h5::has_attribute_of_class(root, "schema_version", H5T_INTEGER), "no integer attribute 'schema_version'");
  const std::int64_t version = h5::read_integer_attribute(root, "schema_version");
  require(version == run_file_schema_version, "run-file schema version " + std::to_string(version) +
                                                  "; this build reads version " +
                                                  std::to_string(run_file_schema_version));
  for (const char* name : {"seed", "threads", "complete"}) {
    require(h5::has_attribute_of_class(root, name, H5T_INTEGER), std::string("no integer attribute '") + name + "'");
  }
  for (const char* name : {"solver", "solver_version", "scene", "scene_toml", "created_utc"}) {
    require(h5::has_attribute_of_class(root, name, H5T_STRING), std::string("no text attribute '") + name + "'");
  }
  auto check_dataset = [&](hid_t group, const std::string& path, const std::string& name, int rank) {
    h5::Handle dataset(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
    require(dataset.get() >= 0, path + " is not a dataset");
    h5::Handle type(H5Dget_type(dataset.get()), H5Tclose);
    h5::Handle space(H5Dget_space(dataset.get()), H5Sclose);
    require(type.get() >= 0 && H5Tget_class(type.get()) == H5T_FLOAT && H5Tget_size(type.get()) == 8,
            path + " does not hold doubles");
    require(space.get() >= 0 && H5Sget_simple_extent_ndims(space.get()) == rank,
            path + " is not " + (rank == 0 ? "a scalar" : "one-dimensional"));
    require(h5::has_attribute_of_class(dataset.get(), "units", H5T_STRING) &&
                h5::has_attribute_of_class(dataset.get(), "description", H5T_STRING),
            path + " has no text attributes 'units' and 'description'");
    return H5Sget_simple_extent_npoints(space.get());
  };
  for (const char* group_name : {"series", "summary"}) {
    require(H5Lexists(root, group_name, H5P_DEFAULT) > 0, std::string("no group /") + group_name);
  }
  h5::Handle series = h5::open_group(root, "series");
  require(H5Lexists(series.get(), "t", H5P_DEFAULT) > 0, "no series /series/t");
  const hssize_t rows = check_dataset(series.get(), "/series/t", "t", 1);
  for (const std::string& name : h5::link_names(series.get())) {
    require(check_dataset(series.get(), "/series/" + name, name, 1) == rows,
            "/series/" + name + " has another length than /series/t");
  }
  h5::Handle summary = h5::open_group(root, "summary");
  for (const std::string& name : h5::link_names(summary.get())) {
    check_dataset(summary.get(), "/summary/" + name, name, 0);
  }
}

}  // namespace

RunReader::RunReader(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  impl_->path = file;
  run_file_seal::verify(file);
  try {
    impl_->file = h5::open_file(file.string(), false);
    check_layout(impl_->file.get(), file.string());
  } catch (const RunFileError&) {
    throw;
  } catch (const std::runtime_error& error) {  // an HDF5 call refused the (sealed) file
    throw RunFileError(file.string() + " is not a readable run file: " + error.what());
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
    throw RunFileError("run file " + impl_->path.string() + " has no series '" + name + "'; it has:" + known);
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

bool RunReader::complete() const { return integer_attribute("complete") == 1; }

std::optional<Checkpoint> RunReader::checkpoint() const {
  try {
    return h5::read_checkpoint_group(impl_->file.get(), "checkpoint");
  } catch (const std::runtime_error& error) {
    throw std::runtime_error("run file " + impl_->path.string() + ": " + error.what());
  }
}

const std::filesystem::path& RunReader::path() const { return impl_->path; }

}  // namespace suffusion
