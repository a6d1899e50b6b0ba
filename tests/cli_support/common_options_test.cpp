// The tool's shared pieces: the CSV reader's column selection (CsvOptions used/skipped/text columns, on_header)
// that the subcommands use to read only the columns in use; edit distance and "did you mean"; strict whole numbers;
// sizes for --max-memory; label columns that may be words.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "common_options.hpp"
#include "support/catch.hpp"

namespace {

using cairn::io::CsvColumnKind;
using cairn::io::CsvOptions;
using cairn::io::parse_csv;

}  // namespace

TEST_CASE("CSV reader: only the used columns are parsed; the others may hold text", "[cli_support][csv]") {
  CsvOptions options;
  options.used_columns = {"score", "2"};
  const auto table = parse_csv("id,score,label,note\nx1,0.5,1,\"free, text\"\nx2,0.25,0,more text\n", "t", options);
  REQUIRE(table.rows == 2);
  REQUIRE(table.cols == 4);
  CHECK(table.kind(0) == CsvColumnKind::skipped);
  CHECK(table.kind(1) == CsvColumnKind::number);
  CHECK(table.kind(2) == CsvColumnKind::number);
  CHECK(table.kind(3) == CsvColumnKind::skipped);
  CHECK(table.column_values(1) == std::vector<double>{0.5, 0.25});
  CHECK(table.column_values(2) == std::vector<double>{1.0, 0.0});
  CHECK_THROWS_AS(table.column_values(0), cairn::invalid_input);  // not read
  const std::vector<std::size_t> both{1, 2};
  CHECK(table.columns(both).rows() == 2);
  const std::vector<std::size_t> skipped{0, 3};
  CHECK(table.columns_except(skipped).cols() == 2);
}

TEST_CASE("CSV reader: skipped and text columns", "[cli_support][csv]") {
  CsvOptions options;
  options.skipped_columns = {"name"};
  options.text_columns = {"diagnosis"};
  const auto table = parse_csv("name,radius,diagnosis\nann,1.5,benign\n\"bob, jr\",2.5,\"malignant\"\n", "t", options);
  CHECK(table.kind(0) == CsvColumnKind::skipped);
  CHECK(table.kind(1) == CsvColumnKind::number);
  CHECK(table.kind(2) == CsvColumnKind::text);
  CHECK(table.text[2] == std::vector<std::string>{"benign", "malignant"});
  CHECK(table.column_values(1) == std::vector<double>{1.5, 2.5});
  // A text column in a used position is still checked for the row shape.
  CHECK_THROWS_WITH(parse_csv("name,radius,diagnosis\nann,1.5\n", "t", options),
                    Catch::Contains("t:2:8: row has 2 fields, expected 3"));
  // A non-number in a numeric column is still an error with its line and column.
  CHECK_THROWS_WITH(parse_csv("name,radius,diagnosis\nann,wide,benign\n", "t", options),
                    Catch::Contains("t:2:5: field 2 (column \"radius\") = \"wide\": not a number"));
  // Without a selection, the same file is an error at the first text field.
  CHECK_THROWS_WITH(parse_csv("name,radius\nann,1.5\n", "t"), Catch::Contains("field 1 (column \"name\")"));
}

TEST_CASE("CSV reader: on_header sees the names before any row is parsed", "[cli_support][csv]") {
  CsvOptions options;
  std::vector<std::string> seen;
  options.on_header = [&seen](const cairn::io::CsvTable& t) {
    seen = t.names;
    if (t.names.size() > 1 && t.names[1] == "stop") throw cairn::invalid_input("test", "header", "stopped");
  };
  (void)parse_csv("a,b\n1,2\n", "t", options);
  CHECK(seen == std::vector<std::string>{"a", "b"});
  // Thrown before the bad row is reached.
  CHECK_THROWS_WITH(parse_csv("a,stop\nx,y\n", "t", options), "stopped");
}

TEST_CASE("CSV messages escape control bytes and NUL", "[cli_support][csv]") {
  const std::string text("a\n1\nx\0y\x1b", 8);
  CHECK_THROWS_WITH(parse_csv(text, "t"), Catch::Contains("\"x\\0y\\x1b\": not a number"));
}

TEST_CASE("edit distance and did you mean", "[cli_support]") {
  CHECK(cairn::cli::edit_distance("input", "inptu") == 2);  // Levenshtein: a swap of neighbours is two edits
  CHECK(cairn::cli::edit_distance("biild", "build") == 1);
  CHECK(cairn::cli::edit_distance("", "abc") == 3);
  CHECK(cairn::cli::edit_distance("Label", "label") == 0);
  CHECK(cairn::cli::edit_distance("kitten", "sitting") == 3);
  CHECK(cairn::cli::did_you_mean("--inptu", {"--input", "--output"}) == "; did you mean \"--input\"?");
  CHECK(cairn::cli::did_you_mean("zzz", {"--input", "--output"}).empty());
}

TEST_CASE("whole numbers: digits only, in range, never a wrap", "[cli_support]") {
  using cairn::cli::parse_count;
  CHECK(parse_count("0", "--k", 0, 10) == 0);
  CHECK(parse_count("10", "--k", 0, 10) == 10);
  CHECK(parse_count("18446744073709551615", "--seed", 0, std::numeric_limits<unsigned long long>::max()) ==
        std::numeric_limits<unsigned long long>::max());
  CHECK_THROWS_WITH(parse_count("-1", "--seed", 0, std::numeric_limits<unsigned long long>::max()),
                    Catch::Contains("--seed = \"-1\": must be a whole number >= 0"));
  CHECK_THROWS_WITH(parse_count("11", "--k", 1, 10), Catch::Contains("must be a whole number from 1 to 10"));
  CHECK_THROWS_WITH(parse_count("0x10", "--k", 0, 100), Catch::Contains("must be a whole number from 0 to 100"));
  CHECK_THROWS_WITH(parse_count("18446744073709551616", "--seed", 0, std::numeric_limits<unsigned long long>::max()),
                    Catch::Contains("is too large"));
}

TEST_CASE("sizes for --max-memory", "[cli_support]") {
  using cairn::cli::parse_bytes;
  CHECK(parse_bytes("1000") == 1000);
  CHECK(parse_bytes("4G") == 4000000000ULL);
  CHECK(parse_bytes("500M") == 500000000ULL);
  CHECK(parse_bytes("64k") == 64000);
  CHECK(parse_bytes("1.5GB") == 1500000000ULL);
  CHECK(parse_bytes("2KiB") == 2048);
  CHECK_THROWS_AS(parse_bytes("lots"), cairn::invalid_input);
  CHECK_THROWS_AS(parse_bytes("0"), cairn::invalid_input);
  CHECK_THROWS_AS(parse_bytes("5X"), cairn::invalid_input);
}

TEST_CASE("labels: 0/1, -1/+1, or a named positive class that may be a word", "[cli_support]") {
  CsvOptions options;
  options.text_columns = {"y"};
  const auto words = parse_csv("s,y\n1,benign\n2,malignant\n3,malignant\n", "t", options);
  CHECK(cairn::cli::binary_labels_of(words, 1, "--label", std::string("malignant")) ==
        std::vector<double>{0.0, 1.0, 1.0});
  CHECK_THROWS_WITH(cairn::cli::binary_labels_of(words, 1, "--label", std::nullopt),
                    Catch::Contains("labels are text; name the positive class with --positive VALUE"));
  CHECK_THROWS_WITH(cairn::cli::binary_labels_of(words, 1, "--label", std::string("7")),
                    Catch::Contains("--positive = \"7\": never occurs in the --label column \"y\""));
  const auto numbers = parse_csv("s,y\n1,-1\n2,1.0\n3,1\n", "t", options);
  CHECK(cairn::cli::binary_labels_of(numbers, 1, "--label", std::nullopt) == std::vector<double>{0.0, 1.0, 1.0});
  CHECK(cairn::cli::binary_labels_of(numbers, 1, "--label", std::string("1")) == std::vector<double>{0.0, 1.0, 1.0});
  const auto mixed = parse_csv("s,y\n1,-1\n2,0\n3,1\n", "t", options);
  CHECK_THROWS_WITH(cairn::cli::binary_labels_of(mixed, 1, "--label", std::nullopt),
                    Catch::Contains("holds -1, 0 and 1"));
  CHECK(cairn::cli::label_codes(words, 1) == std::vector<std::size_t>{0, 1, 1});
}
