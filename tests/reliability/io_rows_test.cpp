// Rows of docs/reliability.md for the library's io: the CSV reader (parse_csv, read_csv), the writer and SvgPlot.
// Each TEST_CASE is named by its row id and asserts the documented outcome. (The tool's CSV rows are in the tool
// section; these are the library calls.)
#include <cairn/io.hpp>

#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

using cairn::testing::outcome;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

std::string parse_outcome(const std::string& text) {
  return outcome([&] { (void)cairn::io::parse_csv(text, "t.csv"); });
}

}  // namespace

// input: an empty text
TEST_CASE("lib.io.parse_csv.empty: parsing an empty text throws", "[reliability][io]") {
  CHECK(parse_outcome("") == "invalid_input: t.csv:1:1: empty file: no header and no data rows");
}

// input: a header line only
TEST_CASE("lib.io.parse_csv.header_only: a header without data throws", "[reliability][io]") {
  CHECK(parse_outcome("a,b\n") == "invalid_input: t.csv:2:1: header row but no data rows");
}

// input: a row of 3 fields under a header of 2
TEST_CASE("lib.io.parse_csv.ragged: a ragged row throws", "[reliability][io]") {
  CHECK(parse_outcome("a,b\n1,2\n3,4,5\n") == "invalid_input: t.csv:3:5: row has 3 fields, expected 2");
}

// input: the field "x" in a data row
TEST_CASE("lib.io.parse_csv.non_numeric: a non-numeric data field throws", "[reliability][io]") {
  CHECK(parse_outcome("a,b\n1,2\n3,x\n") == "invalid_input: t.csv:3:3: field 2 (column \"b\") = \"x\": not a number");
}

// input: the field "nan"
TEST_CASE("lib.io.parse_csv.nan: a NaN data field throws", "[reliability][io]") {
  CHECK(parse_outcome("a,b\n1,nan\n") ==
        "invalid_input: t.csv:2:3: field 2 (column \"b\") = \"nan\": NaN and infinite values are rejected (allow them "
        "with allow_non_finite)");
}

// input: one row, one column, no header
// outcome: a 1 × 1 table, column named "0"
TEST_CASE("lib.io.parse_csv.one_value: a single number is a 1 x 1 table", "[reliability][io]") {
  const auto table = cairn::io::parse_csv("7\n");
  CHECK(table.rows == 1);
  CHECK(table.cols == 1);
  CHECK(table.names == std::vector<std::string>{"0"});
  CHECK(table.values == std::vector<double>{7.0});
}

// input: CRLF line endings, a UTF-8 byte-order mark, no final newline
// outcome: the same table as plain LF text (the mark and the CRs are not data)
TEST_CASE("lib.io.parse_csv.crlf_bom: CRLF, a byte-order mark and no final newline read as plain text",
          "[reliability][io]") {
  const auto plain = cairn::io::parse_csv("a,b\n1,2\n3,4\n");
  const auto windows = cairn::io::parse_csv(
      "\xEF\xBB\xBF"
      "a,b\r\n1,2\r\n3,4");
  CHECK(windows.names == plain.names);
  CHECK(windows.values == plain.values);
}

// input: text of 5 rows × 2 columns under a memory limit of 64 bytes
TEST_CASE("lib.io.parse_csv.over_memory_limit: a table past the memory limit throws limit_exceeded",
          "[reliability][io]") {
  const cairn::testing::MemoryLimit limit(64);
  CHECK(parse_outcome("a,b\n1,2\n3,4\n5,6\n7,8\n9,10\n") ==
        "limit_exceeded: cairn::io::parse_csv: CSV table of 112 bytes exceeds the memory limit of 64 bytes");
}

// input: a path that does not exist
TEST_CASE("lib.io.read_csv.missing: reading a missing file throws", "[reliability][io]") {
  CHECK(outcome([] { (void)cairn::io::read_csv("/nonexistent/cairn-reliability.csv"); }) ==
        "invalid_input: /nonexistent/cairn-reliability.csv: no such file");
}

// input: a directory (".")
TEST_CASE("lib.io.read_csv.directory: reading a directory throws", "[reliability][io]") {
  CHECK(outcome([] { (void)cairn::io::read_csv("."); }) == "invalid_input: .: cannot read: is a directory");
}

// input: a file of 40 bytes under a memory limit of 10 bytes
TEST_CASE("lib.io.read_csv.over_memory_limit: a file past the memory limit throws limit_exceeded",
          "[reliability][io]") {
  const auto path = std::filesystem::temp_directory_path() / "cairn-reliability-limit.csv";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    REQUIRE(f != nullptr);
    std::fputs("a,b\n1,2\n3,4\n5,6\n7,8\n9,10\n11,12\n13,14\n", f);
    std::fclose(f);
  }
  const cairn::testing::MemoryLimit limit(10);
  const std::string result = outcome([&] { (void)cairn::io::read_csv(path); });
  std::filesystem::remove(path);
  CHECK(result == "limit_exceeded: cairn::io::read_csv: file text of 37 bytes exceeds the memory limit of 10 bytes");
}

// input: no column names
TEST_CASE("lib.io.write_csv.no_names: writing without column names throws", "[reliability][io]") {
  std::ostringstream out;
  CHECK(outcome([&] { cairn::io::write_csv(out, {}, std::vector<double>{1.0}); }) ==
        "invalid_input: cairn::io::write_csv: names: must not be empty");
}

// input: 3 values for 2 columns
TEST_CASE("lib.io.write_csv.ragged: values that are not whole rows throw", "[reliability][io]") {
  std::ostringstream out;
  CHECK(outcome([&] {
          cairn::io::write_csv(out, {"a", "b"}, std::vector<double>{1.0, 2.0, 3.0});
        }) == "invalid_input: cairn::io::write_csv: values.size() = 3: must be a multiple of names.size() = 2");
}

// input: ±∞ and the largest doubles
// outcome: written as `inf`, `-inf` and 17 significant digits; read back bit for bit with allow_non_finite
TEST_CASE("lib.io.write_csv.extremes: extreme values round-trip", "[reliability][io]") {
  const std::vector<double> values{infinity, -infinity, std::numeric_limits<double>::max(),
                                   std::numeric_limits<double>::denorm_min()};
  std::ostringstream out;
  cairn::io::write_csv(out, {"v"}, values);
  cairn::io::CsvOptions options;
  options.allow_non_finite = true;
  CHECK(cairn::io::parse_csv(out.str(), "t.csv", options).values == values);
}

// entry: `SvgPlot` (constructor)
// input: width 50
TEST_CASE("lib.io.SvgPlot.narrow: a plot narrower than 100 pixels throws", "[reliability][io]") {
  cairn::io::SvgPlot::Options options;
  options.width = 50;
  CHECK(outcome([&] { cairn::io::SvgPlot plot(options); }) ==
        "invalid_input: cairn::io::SvgPlot: options.width = 50: must be finite and >= 100");
}

// entry: `SvgPlot::line`
// input: 3 x values, 2 y values
TEST_CASE("lib.io.SvgPlot.size_mismatch: x and y of different lengths throw", "[reliability][io]") {
  cairn::io::SvgPlot plot({});
  CHECK(outcome([&] {
          (void)plot.line(std::vector<double>{1, 2, 3}, std::vector<double>{1, 2});
        }) == "invalid_input: cairn::io::SvgPlot::line: y.size() = 2: must equal x.size() = 3");
}

// entry: `SvgPlot::scatter`
// input: an infinite y
TEST_CASE("lib.io.SvgPlot.inf: an infinite coordinate throws", "[reliability][io]") {
  cairn::io::SvgPlot plot({});
  CHECK(outcome([&] {
          (void)plot.scatter(std::vector<double>{1, 2}, std::vector<double>{1, infinity});
        }) == "invalid_input: cairn::io::SvgPlot::scatter: y[1] = inf: must be finite");
}

// entry: `SvgPlot::line`
// input: no points
TEST_CASE("lib.io.SvgPlot.empty_series: an empty series throws", "[reliability][io]") {
  cairn::io::SvgPlot plot({});
  CHECK(outcome([&] { (void)plot.line(std::vector<double>{}, std::vector<double>{}); }) ==
        "invalid_input: cairn::io::SvgPlot::line: x: must not be empty");
}

// entry: `SvgPlot::scatter`, `SvgPlot::str`
// input: y values −1.7e308 and 1.7e308 (a span that overflows double)
// outcome: an SVG document with finite coordinates and ticks (the ticks stop at ±1.5e308)
TEST_CASE("lib.io.SvgPlot.huge_span: data whose span overflows double still render", "[reliability][io]") {
  cairn::io::SvgPlot plot({});
  plot.scatter(std::vector<double>{0, 1}, std::vector<double>{-1.7e308, 1.7e308});
  const std::string svg = plot.str();
  CHECK(svg.find("nan") == std::string::npos);
  CHECK(svg.find("inf") == std::string::npos);
  const auto ranges = plot.ranges();
  CHECK(ranges.second.first <= -1.7e308);
  CHECK(ranges.second.second >= 1.7e308);
}

// entry: `SvgPlot::str`
// input: one point (a zero span)
// outcome: an SVG document (the range widened around the point)
TEST_CASE("lib.io.SvgPlot.one_point: one point renders", "[reliability][io]") {
  cairn::io::SvgPlot plot({});
  (void)plot.scatter(std::vector<double>{2.0}, std::vector<double>{3.0});
  const std::string svg = plot.str();
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("</svg>") != std::string::npos);
}
