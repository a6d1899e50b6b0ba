// The strict numeric CSV reader and the writer: header detection, columns, line endings, located errors,
// the NaN policy, and a bit-exact round trip through write_csv.
#include <cairn/core/random.hpp>
#include <cairn/io/csv.hpp>

#include <bit>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"

using cairn::io::CsvHeader;
using cairn::io::CsvOptions;
using cairn::io::CsvTable;
using cairn::io::parse_csv;

namespace {

/// The csv_error thrown by parsing `text` as "f.csv" (fails the test when nothing is thrown).
cairn::io::csv_error parse_error(const std::string& text, const CsvOptions& options = {}) {
  try {
    (void)parse_csv(text, "f.csv", options);
  } catch (const cairn::io::csv_error& e) {
    return e;
  }
  FAIL("no csv_error for: " << text);
  throw std::logic_error("unreachable");
}

std::string error_message(const std::string& text, const CsvOptions& options = {}) {
  return parse_error(text, options).what();
}

}  // namespace

TEST_CASE("csv: a header row is detected from a non-numeric field", "[io][csv]") {
  const CsvTable t = parse_csv("x,y,label\n1,2,0\n3,4.5,1\n");
  CHECK(t.has_header);
  CHECK(t.names == std::vector<std::string>{"x", "y", "label"});
  REQUIRE(t.rows == 2);
  REQUIRE(t.cols == 3);
  CHECK(t.values == std::vector<double>{1, 2, 0, 3, 4.5, 1});
  CHECK(t(1, 1) == 4.5);
  CHECK(t.source == "<string>");

  SECTION("one non-numeric field is enough") {
    const CsvTable u = parse_csv("1,y\n1,2\n");
    CHECK(u.has_header);
    CHECK(u.names == std::vector<std::string>{"1", "y"});
    CHECK(u.rows == 1);
  }
  SECTION("a quoted field makes a header even when it reads as a number") {
    const CsvTable u = parse_csv("\"1\",\"2\"\n3,4\n");
    CHECK(u.has_header);
    CHECK(u.names == std::vector<std::string>{"1", "2"});
    CHECK(u.values == std::vector<double>{3, 4});
  }
  SECTION("an empty header name becomes the column number") {
    const CsvTable u = parse_csv(",a,b\n0,1,2\n");
    CHECK(u.has_header);
    CHECK(u.names == std::vector<std::string>{"0", "a", "b"});
  }
}

TEST_CASE("csv: without a header the columns are numbered", "[io][csv]") {
  const CsvTable t = parse_csv("1,2\n3,4\n5,6");
  CHECK_FALSE(t.has_header);
  CHECK(t.names == std::vector<std::string>{"0", "1"});
  CHECK(t.rows == 3);
  CHECK(t.values == std::vector<double>{1, 2, 3, 4, 5, 6});
}

TEST_CASE("csv: the header can be forced or forbidden", "[io][csv]") {
  CsvOptions present;
  present.header = CsvHeader::present;
  const CsvTable t = parse_csv("10,20\n3,4\n", "<s>", present);
  CHECK(t.has_header);
  CHECK(t.names == std::vector<std::string>{"10", "20"});
  CHECK(t.rows == 1);
  CHECK(t.column("20") == 1);

  CsvOptions absent;
  absent.header = CsvHeader::absent;
  const auto e = parse_error("x,y\n1,2\n", absent);
  CHECK(e.line() == 1);
  CHECK(e.column() == 1);
  CHECK(std::string(e.what()) == "f.csv:1:1: field 1 = \"x\": not a number");
}

TEST_CASE("csv: columns by name, else by 0-based number", "[io][csv]") {
  const CsvTable t = parse_csv("b,a,0\n1,2,3\n4,5,6\n", "data.csv");
  CHECK(t.column("b") == 0);
  CHECK(t.column("a") == 1);
  CHECK(t.column("0") == 2);  // the name wins over the number
  CHECK(t.column("1") == 1);  // no column is named "1": the number
  CHECK(t.column_values(2) == std::vector<double>{3, 6});

  SECTION("an unknown column names itself and lists the columns") {
    try {
      (void)t.column("c");
      FAIL("no exception");
    } catch (const cairn::invalid_input& e) {
      CHECK(std::string(e.what()) ==
            "cairn::io::CsvTable::column: column = \"c\": no such column in data.csv; columns are \"b\", \"a\", "
            "\"0\" (or a 0-based number below 3)");
    }
    CHECK_THROWS_AS(t.column("3"), cairn::invalid_input);
    CHECK_THROWS_AS(t.column(""), cairn::invalid_input);
    CHECK_THROWS_AS(t.column("-1"), cairn::invalid_input);
    CHECK_THROWS_AS(t.column_values(3), cairn::invalid_input);
  }
  SECTION("matrix views, selects and excludes columns") {
    const auto m = t.matrix();
    CHECK(m.rows() == 2);
    CHECK(m.cols() == 3);
    CHECK(m(1, 0) == 4);
    CHECK(m.data() == t.values.data());
    const std::vector<std::size_t> label{1};
    const auto features = t.columns_except(label);
    REQUIRE(features.cols() == 2);
    CHECK(features(0, 0) == 1);
    CHECK(features(0, 1) == 3);
    CHECK(features(1, 1) == 6);
    const std::vector<std::size_t> order{2, 0};
    const auto picked = t.columns(order);
    CHECK(picked(1, 0) == 6);
    CHECK(picked(1, 1) == 4);
    const std::vector<std::size_t> all{0, 1, 2}, bad{5};
    CHECK_THROWS_AS(t.columns_except(all), cairn::invalid_input);
    CHECK_THROWS_AS(t.columns_except(bad), cairn::invalid_input);
    CHECK_THROWS_AS(t.columns(std::span<const std::size_t>{}), cairn::invalid_input);
  }
}

TEST_CASE("csv: UTF-8 byte-order mark, CRLF, final newline optional, blank final lines", "[io][csv]") {
  const std::vector<double> expected{1, 2, 3, 4};
  for (const std::string text : {"a,b\n1,2\n3,4\n", "a,b\n1,2\n3,4",
                                 "\xEF\xBB\xBF"
                                 "a,b\r\n1,2\r\n3,4\r\n",
                                 "a,b\r\n1,2\r\n3,4", "a,b\n1,2\n3,4\n\n\n", "a,b\r\n1,2\r\n3,4\r\n\r\n  \r\n"}) {
    INFO(text);
    const CsvTable t = parse_csv(text);
    CHECK(t.names == std::vector<std::string>{"a", "b"});
    CHECK(t.values == expected);
  }
  // Columns count from after the byte-order mark, and a CR is not part of the field.
  CHECK(error_message("\xEF\xBB\xBF"
                      "1,2\r\n3,x\r\n") == "f.csv:2:3: field 2 = \"x\": not a number");
  CHECK(error_message("\xEF\xBB\xBF"
                      "a,b,c\r\n") == "f.csv:2:1: header row but no data rows");
  CHECK(error_message("a,b\r\n1,2\r\n3,y\r\n4,5\r\n") == "f.csv:3:3: field 2 (column \"b\") = \"y\": not a number");
  CHECK(error_message("1,2\r3,4\n") == "f.csv:1:4: carriage return not followed by a line feed");
  CHECK(error_message("a,b\n1,2\r3,4\n") == "f.csv:2:4: carriage return not followed by a line feed");
}

TEST_CASE("csv: whitespace around numbers and delimiters is allowed", "[io][csv]") {
  const CsvTable t = parse_csv(" a , b\t\n  1 ,\t2 \n3,4   \n");
  CHECK(t.names == std::vector<std::string>{"a", "b"});
  CHECK(t.values == std::vector<double>{1, 2, 3, 4});
  CHECK(error_message("a,b\n1,2 3\n") == "f.csv:2:3: field 2 (column \"b\") = \"2 3\": not a number");
}

TEST_CASE("csv: number syntax", "[io][csv]") {
  const CsvTable t = parse_csv("a,b,c,d,e,f,g,h,i\n+1,-2.5e-3,.5,5.,1E5,1e-400,-1e-400,4.9e-324,\"7\"\n", "<s>");
  REQUIRE(t.cols == 9);
  CHECK(t.values[0] == 1);
  CHECK(t.values[1] == -2.5e-3);
  CHECK(t.values[2] == 0.5);
  CHECK(t.values[3] == 5);
  CHECK(t.values[4] == 1e5);
  CHECK(t.values[5] == 0);  // underflow: zero of the right sign
  CHECK_FALSE(std::signbit(t.values[5]));
  CHECK(t.values[6] == 0);
  CHECK(std::signbit(t.values[6]));
  CHECK(t.values[7] == std::numeric_limits<double>::denorm_min());
  CHECK(t.values[8] == 7);  // a quoted number in a data row
  CHECK(parse_csv("+1,-2.5e-3,.5,5.,1E5\n").values == std::vector<double>{1, -2.5e-3, 0.5, 5, 1e5});

  for (const std::string bad : {"0x10", "1e", "1e+", "--1", "+-1", "++1", "1.2.3", "1,5x", "abc"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_csv("a,b\n1,2\n3," + bad + "\n"), cairn::io::csv_error);
  }
  CHECK(error_message("a\n1e999\n") == "f.csv:2:1: field 1 (column \"a\") = \"1e999\": out of the range of double");
  CHECK(error_message("a\n-1e999\n") == "f.csv:2:1: field 1 (column \"a\") = \"-1e999\": out of the range of double");
}

TEST_CASE("csv: ragged rows say how many fields they have", "[io][csv]") {
  CHECK(error_message("a,b,c,d\n1,2,3,4\n1,2,3\n") == "f.csv:3:6: row has 3 fields, expected 4");
  CHECK(error_message("a,b,c,d\n1,2,3,4\n1\n") == "f.csv:3:2: row has 1 field, expected 4");
  CHECK(error_message("a,b,c,d\n1,2,3,4\n1,2,3,4,5,6\n") == "f.csv:3:9: row has 6 fields, expected 4");
  CHECK(error_message("1,2\n3,4,\n") == "f.csv:2:5: row has 3 fields, expected 2");
  CHECK(error_message("1,2,3\n4,5\n") == "f.csv:2:4: row has 2 fields, expected 3");
  CHECK(error_message("a,b\n1,2\n\n3,4\n") == "f.csv:3:1: blank line; expected 2 fields");
}

TEST_CASE("csv: a bad field is located by file, line and column", "[io][csv]") {
  const auto e = parse_error("x,y\n1,2\n3, 4x\n");
  CHECK(e.file() == "f.csv");
  CHECK(e.line() == 3);
  CHECK(e.column() == 4);
  CHECK(e.problem() == "field 2 (column \"y\") = \"4x\": not a number");
  CHECK(std::string(e.what()) == "f.csv:3:4: field 2 (column \"y\") = \"4x\": not a number");
  CHECK(error_message("x,y\n1,,\n") == "f.csv:2:3: empty field 2 (column \"y\"); every data field must be a number");
  CHECK(error_message("x,y\n1,\"a\"\n") == "f.csv:2:3: field 2 (column \"y\") = \"a\": not a number");
  CHECK(error_message("1,2\n3,\"4\n") == "f.csv:2:3: unterminated quoted field");

  // The exception family: csv_error is a cairn::invalid_input is a std::invalid_argument.
  CHECK_THROWS_AS(parse_csv("1\nz\n"), cairn::invalid_input);
  CHECK_THROWS_AS(parse_csv("1\nz\n"), std::invalid_argument);
}

TEST_CASE("csv: NaN and infinity are rejected unless allowed", "[io][csv]") {
  for (const std::string bad : {"nan", "NaN", "-nan", "inf", "-Infinity", "+inf", "INF"}) {
    INFO(bad);
    const auto e = parse_error("a,b\n1," + bad + "\n");
    CHECK(e.line() == 2);
    CHECK(e.column() == 3);
    CHECK(e.problem().find("NaN and infinite values are rejected") != std::string::npos);
    CHECK(e.problem().find("allow_non_finite") != std::string::npos);
  }
  CsvOptions allow;
  allow.allow_non_finite = true;
  const CsvTable t = parse_csv("a,b,c\nnan,-inf,Infinity\n", "<s>", allow);
  CHECK(std::isnan(t.values[0]));
  CHECK(t.values[1] == -std::numeric_limits<double>::infinity());
  CHECK(t.values[2] == std::numeric_limits<double>::infinity());
  // A first row of nan/inf is data (they read as numbers), not a header.
  CHECK(error_message("nan,1\n2,3\n") ==
        "f.csv:1:1: field 1 = \"nan\": NaN and infinite values are rejected (allow "
        "them with allow_non_finite)");
}

TEST_CASE("csv: an empty file and a header-only file are errors", "[io][csv]") {
  for (const std::string empty : {"", "\n", "\r\n\r\n", "  \n\n", "\xEF\xBB\xBF"}) {
    INFO(empty);
    CHECK(error_message(empty) == "f.csv:1:1: empty file: no header and no data rows");
  }
  CHECK(error_message("a,b\n") == "f.csv:2:1: header row but no data rows");
  CHECK(error_message("a,b") == "f.csv:2:1: header row but no data rows");
  CHECK(error_message("a,b\r\n\r\n") == "f.csv:2:1: header row but no data rows");
}

TEST_CASE("csv: quoted header names", "[io][csv]") {
  const CsvTable t = parse_csv("\"a,b\", \"say \"\"hi\"\"\" ,\"two\nlines\"\n1,2,3\n4,5,6\n", "q.csv");
  CHECK(t.names == std::vector<std::string>{"a,b", "say \"hi\"", "two\nlines"});
  CHECK(t.column("a,b") == 0);
  // The header spans lines 1-2, so the bad field is on line 4.
  try {
    (void)parse_csv("\"a,b\", \"say \"\"hi\"\"\" ,\"two\nlines\"\n1,2,3\n4,5,x\n", "q.csv");
    FAIL("no exception");
  } catch (const cairn::io::csv_error& e) {
    CHECK(e.line() == 4);
    CHECK(e.column() == 5);
  }
  CHECK(error_message("\"a\"b,c\n1,2\n") == "f.csv:1:4: unexpected character after a closing quote");
  CHECK(error_message("a\"b,c\n1,2\n") == "f.csv:1:2: quote inside an unquoted field");
  CHECK(error_message("\"abc\n1\n") == "f.csv:1:1: unterminated quoted field");
  CHECK(error_message("a,b,a\n1,2,3\n") == "f.csv:1:5: duplicate column name \"a\" (also column 0)");
}

TEST_CASE("csv: other delimiters", "[io][csv]") {
  CsvOptions semicolon;
  semicolon.delimiter = ';';
  // "1,5" is not a number when the delimiter is ';'.
  CHECK_THROWS_AS(parse_csv("a;b\n1,5;2\n", "<s>", semicolon), cairn::io::csv_error);
  const CsvTable u = parse_csv("a;b\n1.5; 2\n", "<s>", semicolon);
  CHECK(u.values == std::vector<double>{1.5, 2});

  CsvOptions tab;
  tab.delimiter = '\t';
  const CsvTable v = parse_csv("a\tb\n1\t 2\n", "<s>", tab);
  CHECK(v.values == std::vector<double>{1, 2});
  CHECK_THROWS_AS(parse_csv("a\tb\n1\t\n", "<s>", tab), cairn::io::csv_error);  // a trailing tab: empty field

  for (const char bad : {'"', '\n', '1', 'e', '.', '-', '+'}) {
    CsvOptions options;
    options.delimiter = bad;
    CHECK_THROWS_AS(parse_csv("1\n", "<s>", options), cairn::invalid_input);
  }
}

TEST_CASE("csv: the fast decimal path gives exactly what from_chars gives", "[io][csv]") {
  constexpr std::uint64_t seed = 424242;
  INFO("seed " << seed);
  cairn::Rng rng(seed);
  std::size_t fast = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    // Random plain decimals: sign, 0-20 integer digits, optional point and 0-20 fraction digits, optional exponent.
    std::string text;
    if (cairn::uniform_index(rng, 3) == 0) text.push_back(cairn::uniform_index(rng, 2) == 0 ? '-' : '+');
    const std::size_t int_digits = cairn::uniform_index(rng, 12), frac_digits = cairn::uniform_index(rng, 12);
    for (std::size_t k = 0; k < int_digits; ++k) text.push_back(static_cast<char>('0' + cairn::uniform_index(rng, 10)));
    if (cairn::uniform_index(rng, 4) != 0) text.push_back('.');
    for (std::size_t k = 0; k < frac_digits; ++k)
      text.push_back(static_cast<char>('0' + cairn::uniform_index(rng, 10)));
    if (cairn::uniform_index(rng, 3) == 0) {
      text.push_back(cairn::uniform_index(rng, 2) == 0 ? 'e' : 'E');
      if (cairn::uniform_index(rng, 2) == 0) text.push_back(cairn::uniform_index(rng, 2) == 0 ? '-' : '+');
      text += std::to_string(cairn::uniform_index(rng, 40));
    }
    INFO(text);
    double value = 0, expected = 0;
    const char* stop = nullptr;
    const char* first = text.data();
    const char* last = first + text.size();
    if (cairn::io::detail::fast_decimal(first, last, value, stop)) {
      ++fast;
      const char* body = (*first == '+') ? first + 1 : first;
      const auto [ptr, ec] = std::from_chars(body, last, expected);
      REQUIRE(ec == std::errc());
      REQUIRE(ptr == stop);
      REQUIRE(std::bit_cast<std::uint64_t>(value) == std::bit_cast<std::uint64_t>(expected));
    }
  }
  CHECK(fast > 30000);  // the oracle was really exercised
}

TEST_CASE("csv: parse_csv agrees with from_chars on long and short decimals", "[io][csv]") {
  constexpr std::uint64_t seed = 99;
  INFO("seed " << seed);
  cairn::Rng rng(seed);
  for (const int digits : {6, 17}) {
    INFO("digits " << digits);
    std::string text = "a,b,c\n";
    std::vector<std::string> fields;
    for (int i = 0; i < 3000; ++i) {
      const double v = cairn::standard_normal(rng) * std::pow(10.0, cairn::uniform01(rng) * 40 - 20);
      char buffer[64];
      const int n = std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
      fields.emplace_back(buffer, static_cast<std::size_t>(n));
      text += fields.back();
      text.push_back(i % 3 == 2 ? '\n' : ',');
    }
    const CsvTable t = parse_csv(text);
    REQUIRE(t.values.size() == fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double expected = 0;
      std::from_chars(fields[i].data(), fields[i].data() + fields[i].size(), expected);
      INFO(fields[i]);
      REQUIRE(std::bit_cast<std::uint64_t>(t.values[i]) == std::bit_cast<std::uint64_t>(expected));
    }
  }
}
