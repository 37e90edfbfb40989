// The parameter tables (suffusion/predictor/parameter_tables.hpp) declare each parameter once:
// every field of the C ABI's parameter structs and every member of the C++ ones has exactly one
// entry, so a field added without an entry fails here; and the entries are consistent (unique
// keys, defaults inside their ranges, calibration bounds inside the accepted range).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion {
namespace {

// Marks the bytes of `object` that `member` occupies in `covered`; false where they were marked.
template <class T, class M>
bool cover(std::vector<int>& covered, const T& object, const M& member) {
  const auto begin = reinterpret_cast<const char*>(&member) - reinterpret_cast<const char*>(&object);
  bool fresh = true;
  for (std::size_t k = 0; k < sizeof(M); ++k) fresh = fresh && covered[static_cast<std::size_t>(begin) + k]++ == 0;
  return fresh;
}

// Bytes of T that nothing covers, and whether any byte is covered twice.
template <class T, class Entry, std::size_t N, class Member>
std::vector<int> coverage(const T& object, const Entry (&table)[N], Member Entry::*which) {
  std::vector<int> covered(sizeof(T), 0);
  for (const Entry& p : table) EXPECT_TRUE(cover(covered, object, object.*(p.*which))) << p.key << " covered twice";
  return covered;
}

std::size_t uncovered(const std::vector<int>& covered) {
  std::size_t n = 0;
  for (const int c : covered) n += c == 0 ? 1 : 0;
  return n;
}

TEST(ParameterTables, EveryFieldOfTheErosionAndSoilStructsHasOneEntry) {
  const suffusion_erosion_params c_erosion{};
  EXPECT_EQ(uncovered(coverage(c_erosion, erosion_parameters, &ErosionParameterEntry::c_member)), 0u);
  const ThesisErosionParams erosion{};
  EXPECT_EQ(uncovered(coverage(erosion, erosion_parameters, &ErosionParameterEntry::member)), 0u);
  const suffusion_soil_params c_soil{};
  EXPECT_EQ(uncovered(coverage(c_soil, critical_state_parameters, &CriticalStateParameterEntry::c_member)), 0u);
  const CriticalStateParams soil{};
  EXPECT_EQ(uncovered(coverage(soil, critical_state_parameters, &CriticalStateParameterEntry::member)), 0u);
}

TEST(ParameterTables, EveryFieldOfTheElementStructsHasOneEntryOrIsASubStructOrTheLaw) {
  const suffusion_params c{};
  std::vector<int> covered = coverage(c, permeability_parameters, &PermeabilityParameterEntry::c_member);
  const std::vector<int> element = coverage(c, element_parameters, &ElementParameterEntry::c_member);
  for (std::size_t k = 0; k < covered.size(); ++k) covered[k] += element[k];
  EXPECT_TRUE(cover(covered, c, c.erosion));
  EXPECT_TRUE(cover(covered, c, c.soil));
  EXPECT_TRUE(cover(covered, c, c.permeability_law));
  for (const int n : covered) EXPECT_LE(n, 1);
  // Only the padding that aligns the double after the int law may stay uncovered.
  EXPECT_LE(uncovered(covered), alignof(double) - sizeof(int));

  const ElementParams cpp{};
  std::vector<int> members = coverage(cpp, element_parameters, &ElementParameterEntry::member);
  EXPECT_TRUE(cover(members, cpp, cpp.erosion));
  EXPECT_TRUE(cover(members, cpp, cpp.soil));
  EXPECT_TRUE(cover(members, cpp, cpp.permeability));
  EXPECT_EQ(uncovered(members), 0u);
  const PermeabilityParams permeability{};
  std::vector<int> laws = coverage(permeability, permeability_parameters, &PermeabilityParameterEntry::member);
  EXPECT_TRUE(cover(laws, permeability, permeability.law));
  EXPECT_LE(uncovered(laws), alignof(double) - sizeof(PermeabilityLaw));
}

template <class Entry, std::size_t N>
void expect_consistent(const Entry (&table)[N], std::set<std::string>& keys) {
  std::set<std::string> fields;
  for (const Entry& p : table) {
    EXPECT_TRUE(keys.insert(p.key).second) << p.key << " declared twice";
    EXPECT_TRUE(fields.insert(p.c_field).second) << p.c_field << " named twice";
    EXPECT_NE(std::strchr(p.key, '.'), nullptr) << p.key << ": a key names its table";
    EXPECT_GT(std::strlen(p.doc), 0u) << p.key;
    EXPECT_EQ(std::strncmp(p.equation, "thesis ", 7) == 0 || std::strcmp(p.equation, "not in the thesis") == 0, true)
        << p.key << ": " << p.equation;
    if (p.scale != FileScale::fixed) {
      // Only scale-free bounds can hold whatever the file's [units] are.
      for (const double bound : {p.accepted.min, p.accepted.max}) {
        EXPECT_TRUE(bound == 0.0 || std::isinf(bound)) << p.key;
      }
    }
    if (!p.required()) {
      EXPECT_TRUE(accepted_si(p).contains(p.default_si)) << p.key << " default " << p.default_si;
    }
    if (p.calibrated()) {
      // A fit must never propose a value the checks refuse (bounds in the written unit).
      const double f = p.scale == FileScale::fixed ? p.to_si : 1.0;
      for (const double bound : {p.fit.lower, p.fit.upper}) {
        EXPECT_TRUE(accepted_si(p).contains(bound * f)) << p.key << " fit bound " << bound;
      }
      if (p.fit.logarithmic) {
        EXPECT_GT(p.fit.lower, 0.0) << p.key;
      }
    }
  }
}

TEST(ParameterTables, KeysAreUniqueAndDefaultsAndFitBoundsLieInTheirRanges) {
  std::set<std::string> keys;
  expect_consistent(erosion_parameters, keys);
  expect_consistent(critical_state_parameters, keys);
  expect_consistent(permeability_parameters, keys);
  expect_consistent(element_parameters, keys);
  EXPECT_EQ(keys.size(), std::size(erosion_parameters) + std::size(critical_state_parameters) +
                             std::size(permeability_parameters) + std::size(element_parameters));
}

TEST(ParameterTables, ConversionsOfTheFileUnitsAreTheFitsUnits) {
  // lambda_e = 1 min^-1 (cm/s)^-0.87 (thesis Table 6.4) is 100^0.87 / 60 s^-1 (m/s)^-0.87.
  const FileUnits laboratory{units::minute, units::centimetre_per_second, 1.0};
  const ErosionParameterEntry& rate = *find_parameter(erosion_parameters, "erosion.lambda_e");
  EXPECT_DOUBLE_EQ(file_value_to_si(rate, 1.0, laboratory, 0.87), std::pow(100.0, 0.87) / 60.0);
  // v_fc = 4.2 cm/s is 0.042 m/s; s = 0.4 per cm/s is 40 s/m; m_0 = 18.7 % is 0.187.
  EXPECT_DOUBLE_EQ(file_value_to_si(*find_parameter(erosion_parameters, "erosion.v_fc"), 4.2, laboratory, 0.0), 0.042);
  EXPECT_DOUBLE_EQ(
      file_value_to_si(*find_parameter(erosion_parameters, "erosion.onset_steepness"), 0.4, laboratory, 0.0), 40.0);
  const FileUnits percent{1.0, 1.0, units::percent};
  EXPECT_DOUBLE_EQ(file_value_to_si(*find_parameter(erosion_parameters, "erosion.m_0"), 18.7, percent, 0.0), 0.187);
  EXPECT_EQ(find_parameter(erosion_parameters, "erosion.nothing"), nullptr);
}

TEST(ParameterTables, DefaultsAreTheThesisTable64Set) {
  const CriticalStateParams table = thesis_table_6_4_critical_state();
  EXPECT_EQ(table.bulk_modulus_ref_Pa, 50.0e6);
  EXPECT_EQ(table.shear_modulus_ref_Pa, 16.7e6);
  EXPECT_EQ(table.critical_friction_angle, 40.5 * std::numbers::pi / 180.0);
  EXPECT_EQ(table.coarse_critical_void_ratio, 0.776);
  EXPECT_EQ(table.size_ratio, 12.5);
}

}  // namespace
}  // namespace suffusion
