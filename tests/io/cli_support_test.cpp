// The `cairn` tool's helpers (examples/cli/cli_support.hpp): JSON numbers, numeric options, output files.
#include "../../examples/cli/cli_support.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "support/catch.hpp"

TEST_CASE("cli support: non-finite numbers become strings in JSON", "[io][cli]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(cairn::cli::json_number(inf).dump() == "\"inf\"");
  CHECK(cairn::cli::json_number(-inf).dump() == "\"-inf\"");
  CHECK(cairn::cli::json_number(std::nan("")).dump() == "\"nan\"");
  CHECK(cairn::cli::json_number(0.1).dump() == "0.1");
  const std::vector<double> values{1.5, inf};
  CHECK(cairn::cli::json_array(values).dump() == "[1.5,\"inf\"]");
}

TEST_CASE("cli support: numeric options accept inf", "[io][cli]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(cairn::cli::parse_double_or_inf("inf", "--max") == inf);
  CHECK(cairn::cli::parse_double_or_inf("+Inf", "--max") == inf);
  CHECK(cairn::cli::parse_double_or_inf("-infinity", "--max") == -inf);
  CHECK(cairn::cli::parse_double_or_inf(" 2.5 ", "--max") == 2.5);
  CHECK(cairn::cli::parse_double_or_inf("-1e3", "--max") == -1000);
  for (const char* bad : {"", "nan", "1x", "x", "1 2", "--1"}) {
    INFO(bad);
    CHECK_THROWS_AS(cairn::cli::parse_double_or_inf(bad, "--max"), cairn::invalid_input);
  }
  CHECK_THROWS_WITH(cairn::cli::parse_double_or_inf("abc", "--max"), "cairn: --max = \"abc\": must be a number or inf");
}

TEST_CASE("cli support: output files and tables", "[io][cli]") {
  CHECK_THROWS_AS(cairn::cli::open_output("/nonexistent-dir/out.csv"), cairn::invalid_input);
  const auto path = (std::filesystem::temp_directory_path() / "cairn_io_cli_support.csv").string();
  {
    auto out = cairn::cli::open_output(path);
    out << "a,b\n1,2\n3,4\n";
    CHECK_FALSE(std::filesystem::exists(path));  // visible only once complete
    out.commit();
  }
  const auto table = cairn::cli::load_table(path);
  // The file is now an input of this run: writing over it is refused, and it stays as it was.
  CHECK_THROWS_WITH(cairn::cli::open_output(path, "--plot"),
                    Catch::Contains("--plot") && Catch::Contains("is also an input of this command"));
  CHECK(cairn::cli::load_table(path).rows == 2);
  cairn::cli::input_paths().clear();
  CHECK(cairn::cli::column_by_name(table, "b") == std::vector<double>{2, 4});
  CHECK(cairn::cli::column_by_name(table, "0") == std::vector<double>{1, 3});
  CHECK_THROWS_AS(cairn::cli::column_by_name(table, "c"), cairn::invalid_input);
  std::filesystem::remove(path);
  CHECK_THROWS_AS(cairn::cli::load_table(path), cairn::io::csv_error);
}
