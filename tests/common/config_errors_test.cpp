// Every class of scene-file error, with the content of its message: file, line, key, the
// value given and what is accepted.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "suffusion/common/config.hpp"
#include "suffusion/dem/dem_scene.hpp"
#include "suffusion/element_files/element_scene.hpp"
#include "scene_diagnostics.hpp"

namespace suffusion::config {
namespace {

// The config engine over two of the product's scene kinds.
const SchemaRegistry kinds = {&element_schema(), &dem_schema()};

constexpr const char* base = R"(kind = "element"
name = "t1"
)";

// The joined diagnostics of `text`, or "" when it validates.
std::string errors_of(const std::string& text) {
  try {
    parse_scene(text, "scene.toml", kinds);
    return "";
  } catch (const ConfigError& error) {
    return error.what();
  }
}

std::vector<Diagnostic> diagnostics_of(const std::string& text) { return testing::diagnostics_of(text, kinds); }

TEST(ConfigErrors, TheFidelityMultipliesTheCoarseGrains) {
  const std::string dem = "kind = \"dem\"\nname = \"d\"\n[sample]\ncoarse_grains = 40\n";
  const DemScene scaled = make_dem_scene(parse_scene(dem, "d.toml", kinds));
  EXPECT_EQ(scaled.fidelity, 1);
  EXPECT_EQ(scaled.coarse_grains, 40);
  const DemScene doubled = make_dem_scene(parse_scene(dem + "fidelity = 2\n", "d.toml", kinds));
  EXPECT_EQ(doubled.coarse_grains, 80);
  EXPECT_EQ(at_fidelity(doubled, 3).coarse_grains, 120);
  EXPECT_EQ(at_fidelity(doubled, 3).fidelity, 3);
  EXPECT_THROW(at_fidelity(scaled, 0), std::invalid_argument);
  EXPECT_NE(errors_of(dem + "fidelity = 0\n").find("sample.fidelity"), std::string::npos);
}

TEST(ConfigErrors, MinimalSceneIsValidAndConvertedToSI) {
  const SceneTable table = parse_scene(std::string(base) + "[stress]\nconfining = 50\n", "s.toml", kinds);
  const ElementScene scene = make_element_scene(table);
  EXPECT_DOUBLE_EQ(scene.element.confining_stress_Pa, 50.0e3);  // kPa in the file
  EXPECT_DOUBLE_EQ(scene.output_interval_s, 60.0);      // 1 min default
  EXPECT_DOUBLE_EQ(scene.element.initial_fines_content, 0.35);         // default
  EXPECT_TRUE(table.given("stress.confining"));
  EXPECT_FALSE(table.given("stress.deviatoric"));
  EXPECT_EQ(scene.run_file, "runs/t1.h5");
}

// k_ref is the coefficient of Eq 6.16 as printed: the initial conductivity is k_ref times
// [1 - f_c0 (1 - phi_0)]^(3 m_k), here 7.5e-5 (1 - 0.35 (1 - 0.53/1.53))^12 = 3.3216e-6 m/s.
TEST(ConfigErrors, PrintedPermeabilityCoefficientGivesTheInitialConductivity) {
  const ElementScene scene = make_element_scene(
      parse_scene(std::string(base) + "[permeability]\nk_ref = 7.5e-5\nm_k = 4\n", "s.toml", kinds));
  const double phi0 = 0.53 / 1.53;
  EXPECT_NEAR(scene.element.permeability.initial_m_s, 7.5e-5 * std::pow(1.0 - 0.35 * (1.0 - phi0), 12.0), 1e-18);
  EXPECT_NEAR(scene.element.permeability.initial_m_s, 3.3216e-6, 1e-10);
  const std::string e = errors_of(std::string(base) + "[permeability]\nk0 = 1e-5\nk_ref = 7.5e-5\n");
  EXPECT_NE(e.find("keys 'permeability.k0' and 'permeability.k_ref' both set"), std::string::npos) << e;
}

TEST(ConfigErrors, SyntaxErrorNamesLineAndColumn) {
  const std::string e = errors_of(std::string(base) + "[stress]\nconfining = = 5\n");
  EXPECT_NE(e.find("scene.toml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
}

TEST(ConfigErrors, UnknownKeySuggestsTheClosestAndListsAccepted) {
  const std::string e = errors_of(std::string(base) + "[stress]\nconfinning = 50\n");
  EXPECT_NE(e.find("scene.toml:4:1: unknown key 'stress.confinning'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'stress.confining'?"), std::string::npos) << e;
  EXPECT_NE(e.find("accepted in [stress]: confining deviatoric"), std::string::npos) << e;
}

TEST(ConfigErrors, UnknownTable) {
  const std::string e = errors_of(std::string(base) + "[stres]\nconfining = 50\n");
  EXPECT_EQ(e, "scene.toml:3:2: unknown table [stres]; did you mean [stress]? accepted tables: "
               "[events] [failure] [loading] [output] [permeability] [sample] [stress]");
}

TEST(ConfigErrors, WrongTypeNamesExpectedAndGiven) {
  const std::string e = errors_of(std::string(base) + "[sample]\nvoid_ratio = \"0.5\"\n");
  EXPECT_EQ(e, "scene.toml:4:1: key 'sample.void_ratio' = \"0.5\": expected a real number, "
               "got a string");
}

TEST(ConfigErrors, IntegerKeyRejectsReal) {
  const std::string e = errors_of(std::string(base) + "seed = 1.5\n");
  EXPECT_EQ(e, "scene.toml:3:1: key 'seed' = 1.5: expected an integer, got a real number");
}

TEST(ConfigErrors, TableWhereValueExpected) {
  const std::string e = errors_of(std::string(base) + "stress = 5\n");
  EXPECT_EQ(e, "scene.toml:3:1: 'stress' = 5: expected a table [stress], got an integer");
}

TEST(ConfigErrors, OutOfRangeGivesValueUnitAndAcceptedRange) {
  const std::string e = errors_of(std::string(base) + "[stress]\nconfining = -5\n");
  EXPECT_EQ(e, "scene.toml:4:1: key 'stress.confining' = -5 kPa: out of range; accepted: "
               "0 < stress.confining <= 10000 kPa");
}

TEST(ConfigErrors, FinesContentOfOneIsRejected) {
  const std::string e = errors_of(std::string(base) + "[sample]\nfines_content = 1.0\n");
  EXPECT_EQ(e, "scene.toml:4:1: key 'sample.fines_content' = 1: out of range; accepted: "
               "0 < sample.fines_content < 1");
}

TEST(ConfigErrors, NotANumberIsRejected) {
  const std::string e = errors_of(std::string(base) + "[sample]\nvoid_ratio = nan\n");
  EXPECT_NE(e.find("key 'sample.void_ratio' = nan: not a finite number"), std::string::npos) << e;
}

TEST(ConfigErrors, ListElementOutOfRangeNamesIndex) {
  const std::string e = errors_of(std::string(base) +
                                  "[loading]\nschedule = \"steps\"\ntimes = [0, -3]\n"
                                  "gradients = [1, 2]\n");
  EXPECT_NE(e.find("scene.toml:5:13: key 'loading.times[1]' = -3 min: out of range; accepted: "
                   "loading.times[k] >= 0 min"),
            std::string::npos) << e;
}

TEST(ConfigErrors, ListElementOfWrongType) {
  const std::string e = errors_of(std::string(base) +
                                  "[loading]\nschedule = \"steps\"\ntimes = [0, \"x\"]\n"
                                  "gradients = [1, 2]\n");
  EXPECT_NE(e.find("key 'loading.times[1]' = \"x\": expected a real number in min, got a string"),
            std::string::npos) << e;
}

TEST(ConfigErrors, ChoiceListsAcceptedValues) {
  const std::string e = errors_of(std::string(base) + "[loading]\nschedule = \"ramp\"\n");
  EXPECT_EQ(e, "scene.toml:4:1: key 'loading.schedule' = \"ramp\": not an accepted value; "
               "accepted: \"chang-zhang\", \"steps\", \"constant\"");
}

TEST(ConfigErrors, MissingRequiredKey) {
  const std::string e = errors_of("kind = \"element\"\n");
  EXPECT_EQ(e, "scene.toml: missing required key 'name' (string): scene name, written into run "
               "files");
}

// The kinds accepted are those of the registry the file is read with.
TEST(ConfigErrors, MissingOrUnknownKind) {
  EXPECT_EQ(errors_of("name = \"x\"\n"), "scene.toml:1:1: missing required key 'kind'; accepted: \"element\", \"dem\"");
  EXPECT_EQ(errors_of("kind = \"dam\"\nname = \"x\"\n"),
            "scene.toml:1:8: key 'kind' = \"dam\": unknown scene kind; accepted: \"element\", \"dem\"");
  EXPECT_NE(errors_of("kind = \"element_params\"\nname = \"x\"\n").find("unknown scene kind"), std::string::npos);
}

TEST(ConfigErrors, ARegistryRefusesASecondSchemaOfOneKind) {
  SchemaRegistry registry = {&element_schema()};
  EXPECT_EQ(registry.find("element"), &element_schema());
  EXPECT_EQ(registry.find("dem"), nullptr);
  EXPECT_THROW(registry.add(element_schema()), std::logic_error);
  EXPECT_EQ(registry.schemas().size(), 1u);
}

TEST(ConfigErrors, ScheduleTimesMustIncrease) {
  const std::string e = errors_of(std::string(base) +
                                  "[loading]\nschedule = \"steps\"\ntimes = [0, 30, 20]\n"
                                  "gradients = [1, 2, 3]\n");
  EXPECT_EQ(e, "scene.toml:5:1: key 'loading.times[2] = 20 min' does not come after the stage "
               "before it (30 min); times must increase strictly");
}

TEST(ConfigErrors, StagesShorterThanTheirRamp) {
  const std::string e = errors_of(std::string(base) +
                                  "[loading]\nschedule = \"steps\"\ntimes = [0, 1]\n"
                                  "gradients = [1, 2]\nramp_duration = 2\n");
  EXPECT_NE(e.find("key 'loading.times[1] = 1 min' starts before the ramp of the stage at 0 min "
                   "ends; stages must be longer than loading.ramp_duration = 2 min"),
            std::string::npos) << e;
}

TEST(ConfigErrors, ScheduleListsOfDifferentLength) {
  const std::string e = errors_of(std::string(base) +
                                  "[loading]\nschedule = \"steps\"\ntimes = [0, 30]\n"
                                  "gradients = [1]\n");
  EXPECT_EQ(e, "scene.toml:6:1: key 'loading.gradients' has 1 values but 'loading.times' has 2; "
               "give one gradient per time");
}

TEST(ConfigErrors, KeyOfAnotherChoiceIsInconsistent) {
  const std::string e = errors_of(std::string(base) + "[permeability]\nk1 = 3\n");
  EXPECT_EQ(e, "scene.toml:4:1: key 'permeability.k1' applies only when permeability.law = "
               "\"porosity\"; here permeability.law = \"fines_content\"");
}

TEST(ConfigErrors, KeyRequiredByAChoice) {
  const std::string e = errors_of(std::string(base) + "[loading]\nschedule = \"constant\"\n");
  EXPECT_EQ(e, "scene.toml:4:1: key 'loading.gradient' is required when loading.schedule = "
               "\"constant\"");
}

TEST(ConfigErrors, OutputIntervalLongerThanRun) {
  const std::string e = errors_of(std::string(base) + "[output]\nend_time = 5\ninterval = 10\n");
  EXPECT_EQ(e, "scene.toml:5:1: key 'output.interval' = 10 min is longer than output.end_time = "
               "5 min; accepted: output.interval <= output.end_time");
}

TEST(ConfigErrors, EveryProblemIsReportedAtOnce) {
  const auto d = diagnostics_of(std::string(base) +
                                "bogus = 1\n[stress]\nconfining = -1\n[sample]\nvoid_ratio = \"x\"\n");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].key, "bogus");
  EXPECT_EQ(d[0].where.line, 3u);
  EXPECT_EQ(d[1].key, "stress.confining");
  EXPECT_EQ(d[1].where.line, 5u);
  EXPECT_EQ(d[2].key, "sample.void_ratio");
  EXPECT_EQ(d[2].where.line, 7u);
}

TEST(ConfigErrors, UnreadableFile) {
  try {
    load_scene("no/such/scene.toml", kinds);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(), "no/such/scene.toml: no such file");
  }
}

TEST(ConfigErrors, SceneNameMustBeUsableAsAFileName) {
  const std::string e = errors_of("kind = \"element\"\nname = \"a/b\"\n");
  EXPECT_EQ(e, "scene.toml:2:1: key 'name' = \"a/b\": use 1 to 64 letters, digits, '.', '_' and '-' "
               "(the name becomes a file name)");
  for (const char* escape : {"..", ".", "", "../../x", "a b", "x\\\\y"}) {
    EXPECT_NE(errors_of(std::string("kind = \"dem\"\nname = \"") + escape + "\"\n").find("key 'name'"), std::string::npos)
        << escape;
  }
  EXPECT_NE(errors_of("kind = \"dem\"\nname = \"" + std::string(65, 'a') + "\"\n").find("1 to 64"), std::string::npos);
  EXPECT_EQ(errors_of("kind = \"dem\"\nname = \"" + std::string(64, 'a') + "\"\n"), "");
}

}  // namespace
}  // namespace suffusion::config
