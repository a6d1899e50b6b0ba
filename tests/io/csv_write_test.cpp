// The CSV writer (bit-exact round trip through the reader, integers without decimals, quoting) and read_csv on
// real files.
#include <cairn/core/random.hpp>
#include <cairn/io/csv.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"

namespace {

/// Random finite doubles over every exponent (random bit patterns), plus the awkward ones.
std::vector<double> awkward_doubles(std::uint64_t seed, std::size_t n) {
  using limits = std::numeric_limits<double>;
  std::vector<double> values{0.0,
                             -0.0,
                             0.1,
                             1e6,
                             9007199254740992.0,
                             9007199254740994.0,
                             -9007199254740991.0,
                             limits::max(),
                             limits::lowest(),
                             limits::min(),
                             limits::denorm_min(),
                             1.0 / 3.0,
                             123456789.0,
                             -1e-300};
  cairn::Rng rng(seed);
  while (values.size() < n) {
    const double v = std::bit_cast<double>(rng());
    if (std::isfinite(v)) values.push_back(v);
  }
  return values;
}

/// A fresh path in the temporary folder (removed by the caller).
std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("cairn_io_test_" + name);
}

}  // namespace

TEST_CASE("csv write: parse(write(x)) == x bit for bit", "[io][csv]") {
  constexpr std::uint64_t seed = 20240611;
  INFO("seed " << seed);
  const std::vector<double> values = awkward_doubles(seed, 4000);
  const std::vector<std::string> names{"a", "b", "c", "d"};
  std::ostringstream out;
  cairn::io::write_csv(out, names, values);
  const cairn::io::CsvTable t = cairn::io::parse_csv(out.str());
  CHECK(t.names == names);
  REQUIRE(t.values.size() == values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    INFO("value " << i << " written as " << cairn::detail::format_value(values[i]));
    REQUIRE(std::bit_cast<std::uint64_t>(t.values[i]) == std::bit_cast<std::uint64_t>(values[i]));
  }
}

TEST_CASE("csv write: integers print without decimals, others in the shortest exact form", "[io][csv]") {
  std::ostringstream out;
  cairn::io::write_csv(out, {"x", "y"}, std::vector<double>{1e6, 0.1, -3, 2.5, -0.0, 1e20, 9007199254740992.0, 1e-7});
  CHECK(out.str() == "x,y\n1000000,0.1\n-3,2.5\n-0,1e+20\n9007199254740992,1e-07\n");

  std::ostringstream nonfinite;
  const double inf = std::numeric_limits<double>::infinity();
  cairn::io::write_csv(nonfinite, {"v"}, std::vector<double>{std::nan(""), inf, -inf});
  CHECK(nonfinite.str() == "v\nnan\ninf\n-inf\n");
  cairn::io::CsvOptions allow;
  allow.allow_non_finite = true;
  const auto t = cairn::io::parse_csv(nonfinite.str(), "<s>", allow);
  CHECK(std::isnan(t.values[0]));
  CHECK(t.values[1] == inf);
  CHECK(t.values[2] == -inf);
}

TEST_CASE("csv write: columns of mixed types side by side", "[io][csv]") {
  const std::vector<double> threshold{0.75, 0.5};
  const std::vector<std::size_t> count{3, 10};
  const std::vector<int> label{-1, 1};
  const std::vector<float> score{0.5f, 0.25f};
  std::ostringstream out;
  cairn::io::write_csv_columns(out, {"threshold", "count", "label", "score"}, {threshold, count, label, score});
  CHECK(out.str() == "threshold,count,label,score\n0.75,3,-1,0.5\n0.5,10,1,0.25\n");

  const std::vector<double> short_column{1};
  std::ostringstream ignored;
  CHECK_THROWS_AS(cairn::io::write_csv_columns(ignored, {"a", "b"}, {threshold, short_column}), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::io::write_csv_columns(ignored, {"a"}, {threshold, count}), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::io::write_csv(ignored, {"a", "b"}, std::vector<double>{1, 2, 3}), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::io::write_csv(ignored, {}, std::vector<double>{}), cairn::invalid_input);
}

TEST_CASE("csv write: an Eigen matrix and a table", "[io][csv]") {
  Eigen::MatrixXd m(2, 3);  // column-major
  m << 1, 2, 3, 4, 5, 6.5;
  std::ostringstream out;
  cairn::io::write_csv(out, {"a", "b", "c"}, m);
  CHECK(out.str() == "a,b,c\n1,2,3\n4,5,6.5\n");
  CHECK_THROWS_AS(cairn::io::write_csv(out, {"a", "b"}, m), cairn::invalid_input);

  const auto t = cairn::io::parse_csv(out.str());
  std::ostringstream again;
  cairn::io::write_csv(again, t);
  CHECK(again.str() == out.str());
}

TEST_CASE("csv write: names are quoted when needed, and read back the same", "[io][csv]") {
  const std::vector<std::string> names{"plain", "with,comma", "say \"hi\"", " padded", "1", "nan", "two\nlines"};
  std::ostringstream out;
  cairn::io::write_csv(out, names, std::vector<double>(names.size(), 1.0));
  CHECK(out.str() ==
        "plain,\"with,comma\",\"say \"\"hi\"\"\",\" padded\",\"1\",\"nan\",\"two\nlines\"\n1,1,1,1,1,1,1\n");
  const auto t = cairn::io::parse_csv(out.str());
  CHECK(t.has_header);
  CHECK(t.names == names);
  CHECK(t.rows == 1);
}

TEST_CASE("csv write: CsvWriter rows of mixed fields", "[io][csv]") {
  std::ostringstream out;
  {
    cairn::io::CsvWriter writer(out, ';');
    writer.header({"name", "n", "x"});
    writer.row("a;b", std::size_t{7}, 0.125);
    writer.field(std::int64_t{-2}).field(3.0).field(std::string("z")).end_row();
  }  // flushed on destruction
  CHECK(out.str() == "name;n;x\n\"a;b\";7;0.125\n-2;3;z\n");
}

TEST_CASE("csv read_csv: files, and files that cannot be read", "[io][csv]") {
  const auto path = temp_file("read.csv");
  {
    std::ofstream file(path, std::ios::binary);
    file << "\xEF\xBB\xBFx,y\r\n1,2\r\n3,oops\r\n";
  }
  try {
    (void)cairn::io::read_csv(path);
    FAIL("no exception");
  } catch (const cairn::io::csv_error& e) {
    CHECK(std::string(e.what()) == path.string() + ":3:3: field 2 (column \"y\") = \"oops\": not a number");
  }
  {
    std::ofstream file(path, std::ios::binary);
    file << "x,y\n1,2\n3,4\n";
  }
  const auto t = cairn::io::read_csv(path);
  CHECK(t.source == path.string());
  CHECK(t.values == std::vector<double>{1, 2, 3, 4});
  std::filesystem::remove(path);

  try {
    (void)cairn::io::read_csv(path);
    FAIL("no exception");
  } catch (const cairn::io::csv_error& e) {
    CHECK(std::string(e.what()) == path.string() + ": no such file");
    CHECK(e.line() == 0);
  }
  CHECK_THROWS_WITH(cairn::io::read_csv(std::filesystem::temp_directory_path()),
                    Catch::Matchers::EndsWith(": cannot read: is a directory"));
}
