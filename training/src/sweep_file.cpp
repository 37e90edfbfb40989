#include "suffusion/training/sweep_file.hpp"

namespace suffusion {

namespace config {

const SceneSchema& sweep_schema() {
  using K = ValueKind;
  const Range counts{1.0, 1000.0, true, true};
  static const SceneSchema schema{
      "sweep",
      "Reference runs for training: every `dem` scene the pattern matches, seeds 1..N, at one fidelity.",
      {
          {"kind", K::text, "-", 1.0, {}, true, {}, {"sweep"}, "file kind"},
          {"name", K::name, "-", 1.0, {}, true, {}, {}, "sweep name; its catalogue is OUT_DIR/NAME.csv"},
          {"scenes", K::text, "-", 1.0, {}, true, {}, {},
           "dem scene files: a path whose file name may hold one '*', e.g. configs/scenes/rve/hk-table6-2-*.toml"},
          {"seeds", K::integer, "-", 1.0, std::int64_t{1}, false, counts, {}, "runs per scene, seeds 1..N"},
          {"fidelity", K::integer, "-", 1.0, std::int64_t{1}, false, counts, {}, "times each scene's coarse grains"},
          {"out_dir", K::text, "-", 1.0, {}, true, {}, {}, "folder of the run files and the catalogue"},
          {"processes", K::integer, "-", 1.0, std::int64_t{2}, false, Range{1.0, 256.0, true, true}, {},
           "runs at a time (one core each)"},
      },
      {}};
  return schema;
}

}  // namespace config

SweepFile make_sweep(const config::SceneTable& t) {
  return {t.text("name"), t.text("scenes"), t.integer("seeds"), t.integer("fidelity"), t.text("out_dir"),
          t.integer("processes")};
}

}  // namespace suffusion
