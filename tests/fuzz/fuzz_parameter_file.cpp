// Fuzz target: any bytes as a parameter file. A valid one writes back through the tables'
// writer and must read again to the same values (the round trip the fits rely on).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "suffusion/common/config.hpp"
#include "suffusion/element_files/element_params_file.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suffusion;
  static const config::SchemaRegistry kind = {&config::element_params_schema()};
  ElementParamsFile read;
  try {
    read = make_element_params(config::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "p.toml", kind));
  } catch (const config::ConfigError&) {
    return 0;
  }
  const std::string written = "kind = \"element_params\"\nname = \"w\"\n[provenance]\nsource = \"w\"\n\n" +
                              erosion_tables(read.erosion) + "\n" + critical_state_table(read.soil);
  const ElementParamsFile again = make_element_params(config::parse_scene(written, "written.toml", kind));
  for (const ErosionParameterEntry& p : erosion_parameters) {
    if (std::memcmp(&(read.erosion.*p.member), &(again.erosion.*p.member), sizeof(double)) != 0) std::abort();
  }
  for (const CriticalStateParameterEntry& p : critical_state_parameters) {
    if (std::memcmp(&(read.soil.*p.member), &(again.soil.*p.member), sizeof(double)) != 0) std::abort();
  }
  return 0;
}
