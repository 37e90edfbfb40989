// The reading parser: CSV and JSON lines into SI values, every problem of a value, a line and a
// header named as such, and the other sensors' values kept beside a refused one.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "readings_test_layout.hpp"
#include "suffusion/monitor/reading_parser.hpp"

namespace {

using namespace suffusion::monitor;
using readings_test::day_s;
using readings_test::head;
using readings_test::piezometer_layout;
using readings_test::pore;
using readings_test::settlement;

constexpr const char* csv_header = "time_d,head_m,pore_kPa,settlement_mm";

std::string layout_error(ReadingLayout layout) {
  try {
    ReadingParser parser(std::move(layout));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

// A parser of the test layout that has read `header`.
ReadingParser csv_parser(const std::string& header = csv_header) {
  ReadingParser parser(piezometer_layout(InputFormat::csv));
  Reading r;
  EXPECT_EQ(parser.parse(header, r).kind, LineKind::header);
  return parser;
}

void expect_reading(const LineOutcome& outcome) {
  EXPECT_EQ(outcome.kind, LineKind::reading);
  EXPECT_EQ(outcome.problem, LineProblem::none) << describe(outcome.problem) << ": " << outcome.detail;
}

void expect_refused(const LineOutcome& outcome, LineProblem problem, std::string_view detail) {
  EXPECT_EQ(outcome.kind, LineKind::refused);
  EXPECT_EQ(outcome.problem, problem) << describe(outcome.problem) << ": " << outcome.detail;
  EXPECT_EQ(outcome.detail, detail);
}

// Every field but the one at `except` holds a valid value, as in each test's good row.
void expect_others_valid(const Reading& r, std::size_t except) {
  const double good_si[] = {3.25, 150e3, 2.5e-3};
  for (std::size_t k = 0; k < 3; ++k) {
    if (k == except) continue;
    EXPECT_EQ(r.problem[k], ValueProblem::none) << "sensor " << k;
    EXPECT_DOUBLE_EQ(r.value_si[k], good_si[k]) << "sensor " << k;
  }
}

void expect_all_valid(const Reading& r) { expect_others_valid(r, max_sensors); }

TEST(ReadingLayout, MoreThanSixtyFourSensorsAreRefusedByCount) {
  ReadingLayout layout = piezometer_layout(InputFormat::csv);
  layout.sensors.clear();
  for (std::size_t k = 0; k <= max_sensors; ++k) layout.sensors.push_back({"s" + std::to_string(k), 1.0, 0.0, 1.0});
  EXPECT_EQ(layout_error(layout), "ReadingLayout: 65 sensors; accepted at most 64");
  layout.sensors.pop_back();
  EXPECT_EQ(layout_error(layout), "accepted");
}

TEST(ReadingLayout, FieldNamesEmptyTwiceOrUnreadableAreRefusedNamingTheSensor) {
  ReadingLayout layout = piezometer_layout(InputFormat::csv);
  layout.sensors[pore].field = "";
  EXPECT_EQ(layout_error(layout),
            "ReadingLayout: sensor 1 field '' is empty; accepted: a CSV column name or JSON key of 1 to 128 bytes, "
            "without commas, double quotes, control characters or surrounding spaces");
  layout.sensors[pore].field = "head_m";
  EXPECT_EQ(layout_error(layout),
            "ReadingLayout: sensor 'head_m' is the field of sensors 0 and 1; accepted: one sensor per field");
  layout.sensors[pore].field = "time_d";
  EXPECT_EQ(layout_error(layout),
            "ReadingLayout: sensor 'time_d' is also the time_field; accepted: a field of its own");
  layout.sensors[pore].field = "a,b";
  EXPECT_NE(layout_error(layout).find("sensor 1 field 'a,b' holds ,"), std::string::npos) << layout_error(layout);
  layout.sensors[pore].field = " pore";
  EXPECT_NE(layout_error(layout).find("' pore' has surrounding spaces"), std::string::npos);
  layout.sensors[pore].field = std::string(129, 'p');
  EXPECT_NE(layout_error(layout).find("has 129 bytes"), std::string::npos);
  layout.sensors[pore].field = "pore_kPa";
  layout.time_field = "";
  EXPECT_NE(layout_error(layout).find("time_field '' is empty"), std::string::npos);
}

TEST(ReadingLayout, FactorsAndRangesAreCheckedWithTheirValues) {
  ReadingLayout layout = piezometer_layout(InputFormat::json_lines);
  layout.sensors[settlement].to_si = 0.0;
  EXPECT_EQ(layout_error(layout),
            "ReadingLayout: sensor 'settlement_mm' to_si = 0; accepted: a finite factor other than 0");
  layout.sensors[settlement].to_si = 1e-3;
  layout.sensors[settlement].min_si = 1.0;
  EXPECT_EQ(layout_error(layout),
            "ReadingLayout: sensor 'settlement_mm' range [1, 0.5]; accepted: min_si <= max_si, neither NaN");
  layout.sensors[settlement].min_si = NAN;
  EXPECT_NE(layout_error(layout).find("range [nan, 0.5]"), std::string::npos) << layout_error(layout);
  layout.sensors[settlement].min_si = -INFINITY;  // an unbounded side is accepted
  EXPECT_EQ(layout_error(layout), "accepted");
  layout.time_to_s = -1.0;
  EXPECT_EQ(layout_error(layout),
            "ReadingLayout: time_to_s = -1; accepted: a finite number of seconds per time unit above 0");
}

TEST(ReadingParserCsv, HeaderInAnyOrderThenRowsGiveSiValuesInLayoutOrder) {
  ReadingParser parser = csv_parser("settlement_mm,site,time_d,pore_kPa,head_m");
  Reading r;
  expect_reading(parser.parse("2.5,upstream toe,1.5,150,3.25", r));
  EXPECT_DOUBLE_EQ(r.time_s, 1.5 * day_s);
  EXPECT_DOUBLE_EQ(r.value_si[head], 3.25);
  EXPECT_DOUBLE_EQ(r.value_si[pore], 150e3);   // kPa -> Pa
  EXPECT_DOUBLE_EQ(r.value_si[settlement], 2.5e-3);  // mm -> m
  EXPECT_DOUBLE_EQ(r.raw[pore], 150.0);
  EXPECT_DOUBLE_EQ(r.raw[settlement], 2.5);
  EXPECT_EQ(parser.layout().sensors[pore].field, "pore_kPa");
}

TEST(ReadingParserCsv, ANanCellRefusesThatSensorAndKeepsTheOthers) {
  ReadingParser parser = csv_parser();
  Reading r;
  expect_reading(parser.parse("2,nan,150,2.5", r));
  EXPECT_EQ(r.problem[head], ValueProblem::not_finite);
  EXPECT_TRUE(std::isnan(r.raw[head]));
  EXPECT_TRUE(std::isnan(r.value_si[head]));
  expect_others_valid(r, head);
  EXPECT_DOUBLE_EQ(r.time_s, 2 * day_s);
}

TEST(ReadingParserCsv, EachValueProblemIsNamedForItsSensorAlone) {
  ReadingParser parser = csv_parser();
  Reading r;
  struct Case {
    std::string head_cell;
    ValueProblem problem;
    double raw;  // NaN: none
  };
  const Case cases[] = {
      {"", ValueProblem::empty, NAN},
      {"abc", ValueProblem::not_a_number, NAN},
      {"3.2.1", ValueProblem::not_a_number, NAN},
      {"0x10", ValueProblem::not_a_number, NAN},
      {"-inf", ValueProblem::not_finite, -INFINITY},
      {"Infinity", ValueProblem::not_finite, INFINITY},
      {"1e400", ValueProblem::out_of_range, NAN},  // beyond a double
      {"-1", ValueProblem::out_of_range, -1.0},
      {"2e5", ValueProblem::out_of_range, 2e5},  // 2e5, 2e8 and 200 m: outside [0, 100] m
      {"+3.25", ValueProblem::none, 3.25},
  };
  for (const Case& c : cases) {
    const std::string line = "1," + c.head_cell + ",150,2.5";
    expect_reading(parser.parse(line, r));
    EXPECT_EQ(r.problem[head], c.problem) << line << ": " << describe(r.problem[head]);
    if (std::isnan(c.raw)) {
      EXPECT_TRUE(std::isnan(r.raw[head])) << line;
    } else {
      EXPECT_EQ(r.raw[head], c.raw) << line;
    }
    expect_others_valid(r, head);
  }
}

TEST(ReadingParserCsv, AThousandFoldValueIsAUnitMistakeAnyOtherOutsideValueOutOfRange) {
  ReadingParser parser = csv_parser();
  Reading r;
  // Pa logged where kPa is configured: 150000 kPa = 1.5e8 Pa > 2e6 Pa, but 1.5e5 Pa inside.
  expect_reading(parser.parse("1,3.25,150000,2.5", r));
  EXPECT_EQ(r.problem[pore], ValueProblem::unit_mistake);
  EXPECT_EQ(r.raw[pore], 150000.0);
  expect_others_valid(r, pore);
  // 3e7 kPa: 3e10 Pa, and 3e7 Pa after dividing by 1000: outside either way.
  expect_reading(parser.parse("1,3.25,3e7,2.5", r));
  EXPECT_EQ(r.problem[pore], ValueProblem::out_of_range);
  // The head logged in mm: inside once divided by 1000.
  expect_reading(parser.parse("1,3250,150,2.5", r));
  EXPECT_EQ(r.problem[head], ValueProblem::unit_mistake);
  expect_others_valid(r, head);
  // Micrometres logged where mm is configured: 2.5 m outside [-0.5, 0.5] m, 2.5 mm inside.
  expect_reading(parser.parse("1,3.25,150,2500", r));
  EXPECT_EQ(r.problem[settlement], ValueProblem::unit_mistake);
  expect_reading(parser.parse("1,3.25,150,-900000", r));
  EXPECT_EQ(r.problem[settlement], ValueProblem::out_of_range);
}

TEST(ReadingParserCsv, CrlfQuotesAndSpacesAroundCellsAreTolerated) {
  ReadingParser parser(piezometer_layout(InputFormat::csv));
  Reading r;
  EXPECT_EQ(parser.parse(" \"time_d\" , head_m,\"note\", pore_kPa ,settlement_mm\r", r).kind, LineKind::header);
  expect_reading(parser.parse("\"1.5\", \" 3.25 \" ,\"a, quoted, comma\",150 , 2.5\r", r));
  EXPECT_DOUBLE_EQ(r.time_s, 1.5 * day_s);
  expect_all_valid(r);
  // A quote left open runs to the end of the line; a cell with text after its closing quote is
  // no number.
  expect_refused(parser.parse("2,\"3.25,x,150,2.5", r), LineProblem::wrong_field_count, "2 cells; the header has 5");
  expect_reading(parser.parse("2,\"3.25\"x,y,150,2.5", r));
  EXPECT_EQ(r.problem[head], ValueProblem::not_a_number);
  expect_others_valid(r, head);
}

TEST(ReadingParserCsv, AMissingOrExtraCellRefusesTheLineAsWrongFieldCount) {
  ReadingParser parser = csv_parser();
  Reading r;
  expect_refused(parser.parse("1,3.25,150", r), LineProblem::wrong_field_count, "3 cells; the header has 4");
  expect_refused(parser.parse("1,3.25,150,2.5,", r), LineProblem::wrong_field_count, "5 cells; the header has 4");
  expect_reading(parser.parse("1,3.25,150,2.5", r));
}

TEST(ReadingParserCsv, AHeaderLackingAFieldIsRefusedThenLinesAreNoHeaderUntilAGoodOne) {
  ReadingParser parser(piezometer_layout(InputFormat::csv));
  Reading r;
  expect_refused(parser.parse("time_d,head_m,settlement_mm", r), LineProblem::header_lacks_field, "pore_kPa");
  expect_refused(parser.parse("1,3.25,2.5", r), LineProblem::no_header, "");
  expect_refused(parser.parse("time,head_m,pore_kPa,settlement_mm", r), LineProblem::no_header, "");
  EXPECT_EQ(parser.parse(csv_header, r).kind, LineKind::header);
  expect_reading(parser.parse("1,3.25,150,2.5", r));
  expect_all_valid(r);
}

TEST(ReadingParserCsv, AConfiguredColumnTwiceIsRefusedAndOtherNamesMayRepeat) {
  ReadingParser parser(piezometer_layout(InputFormat::csv));
  Reading r;
  expect_refused(parser.parse("time_d,head_m,pore_kPa,head_m,settlement_mm", r), LineProblem::duplicate_column,
                 "head_m");
  EXPECT_EQ(parser.parse("note,time_d,head_m,note,pore_kPa,settlement_mm", r).kind, LineKind::header);
  expect_reading(parser.parse("a,1,3.25,b,150,2.5", r));
}

TEST(ReadingParserCsv, BlankAndCommentLinesAreSkippedBeforeAndAfterTheHeader) {
  ReadingParser parser(piezometer_layout(InputFormat::csv));
  Reading r;
  for (const char* line : {"", "   ", "\r", "# logger 12, firmware 3.1", "  # indented"}) {
    EXPECT_EQ(parser.parse(line, r).kind, LineKind::skipped) << line;
  }
  EXPECT_EQ(parser.parse(csv_header, r).kind, LineKind::header);
  EXPECT_EQ(parser.parse("#1,2,3", r).kind, LineKind::skipped);
  EXPECT_EQ(parser.parse("\t", r).kind, LineKind::skipped);
}

TEST(ReadingParserCsv, TimeEmptyTextNanOrBeyondSecondsIsRefusedNamingIt) {
  ReadingParser parser = csv_parser();
  Reading r;
  expect_refused(parser.parse(",3.25,150,2.5", r), LineProblem::time_missing, "time_d");
  expect_refused(parser.parse("yesterday,3.25,150,2.5", r), LineProblem::time_not_a_number, "yesterday");
  expect_refused(parser.parse("nan,3.25,150,2.5", r), LineProblem::time_not_a_number, "nan");
  expect_refused(parser.parse("1e306,3.25,150,2.5", r), LineProblem::time_not_a_number, "1e306");  // inf s
  expect_reading(parser.parse("-2,3.25,150,2.5", r));  // before the epoch is still a time
  EXPECT_DOUBLE_EQ(r.time_s, -2 * day_s);
}

TEST(ReadingParserCsv, AGoodHeaderAgainReplacesTheColumns) {
  ReadingParser parser = csv_parser();
  Reading r;
  expect_reading(parser.parse("1,3.25,150,2.5", r));
  // The logger's file rotated, its new file in another column order.
  EXPECT_EQ(parser.parse("pore_kPa,settlement_mm,head_m,time_d", r).kind, LineKind::header);
  expect_reading(parser.parse("150,2.5,3.25,2", r));
  EXPECT_DOUBLE_EQ(r.time_s, 2 * day_s);
  expect_all_valid(r);
}

TEST(ReadingParserCsv, AHeaderAgainThatIsRefusedLeavesNoColumnsUntilAGoodOne) {
  ReadingParser parser = csv_parser();
  Reading r;
  expect_reading(parser.parse("1,3.25,150,2.5", r));
  // As many columns as before, one of them unknown: the old columns would misread its rows.
  expect_refused(parser.parse("time_d,head_m,pore_kPa,settlement", r), LineProblem::header_lacks_field,
                 "settlement_mm");
  expect_refused(parser.parse("2,3.25,150,2.5", r), LineProblem::no_header, "");
  EXPECT_EQ(parser.parse(csv_header, r).kind, LineKind::header);
  expect_reading(parser.parse("3,3.25,150,2.5", r));
  // A text column holding the time's name in a good row is no header.
  ReadingParser noted = csv_parser("time_d,head_m,pore_kPa,settlement_mm,note");
  expect_reading(noted.parse("1,3.25,150,2.5,time_d", r));
  expect_all_valid(r);
}

TEST(ReadingParserCsv, ALineOver64KiBIsRefusedAndOneOfExactly64KiBIsRead) {
  ReadingParser parser = csv_parser();
  Reading r;
  std::string line = "1,3.25,150,2.5";
  line.resize(max_line_bytes, ' ');
  expect_reading(parser.parse(line, r));
  line.push_back(' ');
  expect_refused(parser.parse(line, r), LineProblem::line_too_long, "65537 bytes; accepted at most 65536");
}

TEST(ReadingParserJson, AFlatObjectGivesSiValuesAndUnknownKeysAreIgnored) {
  ReadingParser parser(piezometer_layout(InputFormat::json_lines));
  Reading r;
  expect_reading(parser.parse(
      R"({"site": "dam A", "time_d": 1.5, "head_m": 3.25, "pore_kPa": 150, "ok": true, )"
      R"("settlement_mm": 2.5e0, "x": null})",
      r));
  EXPECT_DOUBLE_EQ(r.time_s, 1.5 * day_s);
  expect_all_valid(r);
  EXPECT_DOUBLE_EQ(r.raw[pore], 150.0);
  expect_reading(parser.parse("\t{\"time_d\":2,\"head_m\":3.25,\"pore_kPa\":150,\"settlement_mm\":2.5}  \r", r));
  EXPECT_DOUBLE_EQ(r.time_s, 2 * day_s);
}

TEST(ReadingParserJson, NullOrAbsentIsMissingAndStringsOfNumbersAreNotNumbers) {
  ReadingParser parser(piezometer_layout(InputFormat::json_lines));
  Reading r;
  expect_reading(parser.parse(R"({"time_d": 1, "head_m": null, "pore_kPa": 150, "settlement_mm": 2.5})", r));
  EXPECT_EQ(r.problem[head], ValueProblem::missing);
  expect_others_valid(r, head);
  expect_reading(parser.parse(R"({"time_d": 1, "head_m": 3.25, "pore_kPa": 150})", r));
  EXPECT_EQ(r.problem[settlement], ValueProblem::missing);
  expect_others_valid(r, settlement);
  expect_reading(parser.parse(R"({"time_d": 1, "head_m": "3.25", "pore_kPa": 150, "settlement_mm": 2.5})", r));
  EXPECT_EQ(r.problem[head], ValueProblem::not_a_number);
  EXPECT_TRUE(std::isnan(r.raw[head]));
  expect_others_valid(r, head);
  expect_reading(parser.parse(R"({"time_d": 1, "head_m": 3.25, "pore_kPa": false, "settlement_mm": 2.5})", r));
  EXPECT_EQ(r.problem[pore], ValueProblem::not_a_number);
  expect_others_valid(r, pore);
}

TEST(ReadingParserJson, NanInfinityRangeAndUnitMistakeAsInCsv) {
  ReadingParser parser(piezometer_layout(InputFormat::json_lines));
  Reading r;
  expect_reading(parser.parse(R"({"time_d": 1, "head_m": NaN, "pore_kPa": 150, "settlement_mm": 2.5})", r));
  EXPECT_EQ(r.problem[head], ValueProblem::not_finite);
  expect_others_valid(r, head);
  expect_reading(parser.parse(R"({"time_d": 1, "head_m": 3.25, "pore_kPa": -Infinity, "settlement_mm": 2.5})", r));
  EXPECT_EQ(r.problem[pore], ValueProblem::not_finite);
  EXPECT_EQ(r.raw[pore], -INFINITY);
  expect_reading(parser.parse(R"({"time_d": 1, "head_m": 3.25, "pore_kPa": 150000, "settlement_mm": 1e999})", r));
  EXPECT_EQ(r.problem[pore], ValueProblem::unit_mistake);
  EXPECT_EQ(r.problem[settlement], ValueProblem::out_of_range);
  EXPECT_DOUBLE_EQ(r.value_si[head], 3.25);
}

TEST(ReadingParserJson, ANestedObjectOrArrayIsRefusedNamingItsKey) {
  ReadingParser parser(piezometer_layout(InputFormat::json_lines));
  Reading r;
  expect_refused(parser.parse(R"({"time_d": 1, "head_m": [3.25, 3.3]})", r), LineProblem::nested_json, "head_m");
  expect_refused(parser.parse(R"({"meta": {"logger": 12}, "time_d": 1})", r), LineProblem::nested_json, "meta");
}

TEST(ReadingParserJson, MalformedJsonIsRefusedWithItsBytePosition) {
  ReadingParser parser(piezometer_layout(InputFormat::json_lines));
  Reading r;
  expect_refused(parser.parse(R"({"time_d": 1, "head_m" 3})", r), LineProblem::bad_json, "byte 24: expected ':'");
  expect_refused(parser.parse(R"({"time_d": 1,})", r), LineProblem::bad_json,
                 "byte 14: expected a key in double quotes");
  expect_refused(parser.parse(R"([1, 2])", r), LineProblem::bad_json, "byte 1: expected '{'");
  expect_refused(parser.parse(R"({"time_d": 1} x)", r), LineProblem::bad_json, "byte 15: text after the object");
  expect_refused(parser.parse(R"({"time_d": 1 "head_m": 2})", r), LineProblem::bad_json,
                 "byte 14: expected ',' or '}'");
  for (const char* value : {"01", ".5", "1.", "+1", "1e", "--1", "nan", "True", "'a'", ""}) {
    const std::string line = std::string(R"({"time_d": 1, "head_m": )") + value + "}";
    expect_refused(parser.parse(line, r), LineProblem::bad_json,
                   "byte " + std::to_string(25 + std::string_view(value).size()) +
                       ": expected a number, string, true, false or null");
  }
  expect_refused(parser.parse(R"({"time_d": 1, "head_m": "3.2})", r), LineProblem::bad_json,
                 "byte 30: expected a number, string, true, false or null");  // unterminated string
  expect_refused(parser.parse("{\"time_d\": 1, \"he\tad\": 2}", r), LineProblem::bad_json,
                 "byte 18: expected a key in double quotes");  // a raw tab in a string
  expect_refused(parser.parse(R"({"time_d": 1, "h\q": 2})", r), LineProblem::bad_json,
                 "byte 17: expected a key in double quotes");  // \q is no escape
}

TEST(ReadingParserJson, TimeAbsentNullTextOrNanIsRefusedNamingIt) {
  ReadingParser parser(piezometer_layout(InputFormat::json_lines));
  Reading r;
  expect_refused(parser.parse(R"({"head_m": 3.25})", r), LineProblem::time_missing, "time_d");
  expect_refused(parser.parse(R"({"time_d": null, "head_m": 3.25})", r), LineProblem::time_missing, "time_d");
  expect_refused(parser.parse(R"({"time_d": "1.5"})", r), LineProblem::time_not_a_number, "1.5");
  expect_refused(parser.parse(R"({"time_d": NaN})", r), LineProblem::time_not_a_number, "NaN");
  expect_refused(parser.parse(R"({"time_d": 1e400})", r), LineProblem::time_not_a_number, "1e400");
  expect_reading(parser.parse(R"({"time_d": 0})", r));
  EXPECT_EQ(r.time_s, 0.0);
  EXPECT_EQ(r.problem[head], ValueProblem::missing);
  expect_refused(parser.parse("{}", r), LineProblem::time_missing, "time_d");
}

TEST(ReadingParserJson, AConfiguredKeyTwiceIsRefused) {
  ReadingParser parser(piezometer_layout(InputFormat::json_lines));
  Reading r;
  expect_refused(parser.parse(R"({"time_d": 1, "head_m": 3, "head_m": 4})", r), LineProblem::duplicate_column,
                 "head_m");
  expect_reading(parser.parse(R"({"time_d": 1, "note": 3, "note": 4})", r));
}

TEST(ReadingParserJson, EscapedKeysAreDecodedBeforeTheyAreMatched) {
  ReadingLayout layout = piezometer_layout(InputFormat::json_lines);
  layout.sensors[head].field = "\xce\x94h";  // "Δh", which Python's json writes as \u0394h
  layout.sensors[pore].field = "p\xf0\x9f\x92\xa7";  // a character beyond the BMP: a surrogate pair
  ReadingParser parser(layout);
  Reading r;
  expect_reading(
      parser.parse(R"({"time\u005fd": 1, "\u0394h": 3.25, "p\ud83d\udca7": 150, "settlement_mm": 2.5})", r));
  expect_all_valid(r);
}

TEST(ReadingProblems, EveryProblemHasItsOwnText) {
  std::set<std::string> texts;
  for (int p = 0; p <= static_cast<int>(ValueProblem::unit_mistake); ++p) {
    texts.insert(describe(static_cast<ValueProblem>(p)));
  }
  for (int p = 0; p <= static_cast<int>(LineProblem::line_too_long); ++p) {
    texts.insert(describe(static_cast<LineProblem>(p)));
  }
  EXPECT_EQ(texts.size(), 7u + 10u);
  EXPECT_STREQ(describe(ValueProblem::unit_mistake),
               "outside the sensor's range, and inside it if multiplied or divided by 1000: a value in the wrong "
               "unit (kPa for Pa, mm for m)?");
  EXPECT_STREQ(describe(LineProblem::line_too_long), "the line is longer than 64 KiB");
}

}  // namespace
