// Cost of crash safety in run files: one commit of RunWriter (rewrite the whole file, fsync,
// rename) against the baseline it replaced, appending the same new rows in place to an open
// HDF5 file and calling H5Fflush (not crash-safe, see run_file.hpp). Both add 100 rows to 20
// series holding `rows` rows in all.
//
// Run: build/release/tests/run_file_bench   (build the release preset first)
#include <benchmark/benchmark.h>
#include <hdf5.h>

#include <string>
#include <vector>

#include "suffusion/common/run_file.hpp"
#include "temp_dir.hpp"

namespace {

constexpr int series_count = 20;
constexpr int rows_per_commit = 100;
constexpr hsize_t chunk_rows = 1024;

std::vector<suffusion::SeriesSpec> specs() {
  std::vector<suffusion::SeriesSpec> s;
  for (int k = 0; k < series_count; ++k) s.push_back({"s" + std::to_string(k), "-", "bench"});
  return s;
}

void BM_RunWriterCommit(benchmark::State& state) {
  const auto rows = static_cast<int>(state.range(0));
  suffusion::testing::TempDir dir;
  suffusion::RunWriter writer(dir / "run.h5", {"bench", "1", "bench", "", 0, 1}, specs());
  std::vector<double> values(series_count, 1.0);
  for (int r = 0; r < rows - rows_per_commit; ++r) writer.append(r, values);
  for (auto _ : state) {
    state.PauseTiming();
    for (int r = 0; r < rows_per_commit; ++r) writer.append(static_cast<double>(writer.rows()), values);
    state.ResumeTiming();
    writer.commit({});
  }
  state.counters["rows"] = static_cast<double>(rows);
}

void BM_InPlaceAppendFlush(benchmark::State& state) {
  const auto rows = static_cast<hsize_t>(state.range(0));
  suffusion::testing::TempDir dir;
  const std::string path = (dir / "inplace.h5").string();
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t zero = 0;
  const hsize_t unlimited = H5S_UNLIMITED;
  const hid_t space = H5Screate_simple(1, &zero, &unlimited);
  const hid_t create = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(create, 1, &chunk_rows);
  std::vector<hid_t> datasets;
  for (int k = 0; k < series_count; ++k) {
    datasets.push_back(H5Dcreate2(file, ("s" + std::to_string(k)).c_str(), H5T_NATIVE_DOUBLE,
                                  space, H5P_DEFAULT, create, H5P_DEFAULT));
  }
  hsize_t size = 0;
  auto append = [&](hsize_t count) {
    const std::vector<double> values(count, 1.0);
    const hsize_t extent = size + count;
    const hid_t memory = H5Screate_simple(1, &count, nullptr);
    for (hid_t d : datasets) {
      H5Dset_extent(d, &extent);
      const hid_t file_space = H5Dget_space(d);
      H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &size, nullptr, &count, nullptr);
      H5Dwrite(d, H5T_NATIVE_DOUBLE, memory, file_space, H5P_DEFAULT, values.data());
      H5Sclose(file_space);
    }
    H5Sclose(memory);
    size = extent;
  };
  append(rows - rows_per_commit);
  for (auto _ : state) {
    append(rows_per_commit);
    H5Fflush(file, H5F_SCOPE_GLOBAL);
  }
  for (hid_t d : datasets) H5Dclose(d);
  H5Pclose(create);
  H5Sclose(space);
  H5Fclose(file);
  state.counters["rows"] = static_cast<double>(rows);
}

BENCHMARK(BM_RunWriterCommit)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InPlaceAppendFlush)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
