// Inputs found by fuzzing the CSV reader (tests/fuzz/csv_reader_fuzz.cpp), kept as regression cases: a file that
// starts with two UTF-8 byte-order marks, and trailing garbage after a number in the first row or inside quotes.
#include <cairn/io/csv.hpp>

#include <sstream>
#include <string>

#include "support/catch.hpp"

using cairn::io::CsvHeader;
using cairn::io::CsvOptions;
using cairn::io::parse_csv;

namespace {

cairn::io::csv_error csv_failure(const std::string& text, const CsvOptions& options = {}) {
  try {
    (void)parse_csv(text, "f.csv", options);
  } catch (const cairn::io::csv_error& e) {
    return e;
  }
  FAIL("no csv_error for: " << text);
  throw std::logic_error("unreachable");
}

}  // namespace

// input: a text starting with two UTF-8 byte-order marks
// entry: `parse_csv`, `read_csv`
// outcome: `csv_error` at 1:1: "a second UTF-8 byte-order mark; the file's encoding is broken (joined files?)"
TEST_CASE("lib.io.parse_csv.double_bom: a second byte-order mark is an error at line 1 column 1",
          "[reliability][io][csv][fuzz]") {
  const std::string text =
      "\xEF\xBB\xBF\xEF\xBB\xBF"
      "2\n3\n";
  const auto e = csv_failure(text);
  CHECK(e.line() == 1);
  CHECK(e.column() == 1);
  CHECK_THAT(e.problem(), Catch::Contains("second UTF-8 byte-order mark"));
  // One mark is still skipped.
  const auto one = parse_csv(
      "\xEF\xBB\xBF"
      "a\n3\n");
  CHECK(one.names == std::vector<std::string>{"a"});
}

TEST_CASE("csv fuzz: a name starting with U+FEFF survives write_csv and read back", "[io][csv][fuzz]") {
  // A quoted first name may hold U+FEFF; the writer must quote it, or the reader skips it as a byte-order mark.
  const std::string text =
      "\"\xEF\xBB\xBF"
      "2\",b\n3,4\n";
  const auto table = parse_csv(text);
  REQUIRE(table.names.size() == 2);
  CHECK(table.names[0] ==
        "\xEF\xBB\xBF"
        "2");
  std::ostringstream out;
  cairn::io::write_csv(out, table);
  const auto again = parse_csv(out.str());
  CHECK(again.names == table.names);
  CHECK(again.values == table.values);
}

TEST_CASE("csv fuzz: trailing garbage after a number is an error", "[io][csv][fuzz]") {
  const CsvOptions no_header{',', CsvHeader::absent};
  SECTION("in a header-less first row") {
    const auto e = csv_failure("1x,2\n3,4\n", no_header);
    CHECK(e.line() == 1);
    CHECK(e.column() == 1);
    CHECK_THAT(e.problem(), Catch::Contains("\"1x\": not a number"));
    CHECK_THAT(csv_failure("1,2x\n3,4\n", no_header).problem(), Catch::Contains("\"2x\": not a number"));
    CHECK_THAT(csv_failure("1,2e\n3,4\n", no_header).problem(), Catch::Contains("\"2e\": not a number"));
  }
  SECTION("in a quoted data field") {
    const auto e = csv_failure("a,b\n\"4x\",2\n");
    CHECK(e.line() == 2);
    CHECK(e.column() == 1);
    CHECK_THAT(e.problem(), Catch::Contains("\"4x\": not a number"));
    CHECK_THAT(csv_failure("a,b\n1,\" 4 x\"\n").problem(), Catch::Contains("not a number"));
    CHECK_THAT(csv_failure("\"4x\",2\n", no_header).problem(), Catch::Contains("\"4x\": not a number"));
    CHECK_THAT(csv_failure("a,b\n1,\"4\"x\n").problem(), Catch::Contains("after a closing quote"));
  }
  SECTION("in an unquoted data field, on both number paths") {
    CHECK_THAT(csv_failure("a,b\n4x,2\n").problem(), Catch::Contains("\"4x\": not a number"));
    CHECK_THAT(csv_failure("a,b\n1,2\n1.0000000000000000001x,2\n").problem(), Catch::Contains("not a number"));
  }
}
