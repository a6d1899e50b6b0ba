// io::OutputFile: the target is replaced only on commit(), an abandoned write leaves the previous file and no
// temporary, write errors surface at commit() as io::output_error, bad paths are invalid_input naming the path.
#include <cairn/io/output_file.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "support/catch.hpp"

namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder for one test case.
fs::path scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("cairn_output_file_test_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

std::size_t entries(const fs::path& folder) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}

}  // namespace

TEST_CASE("OutputFile replaces the target only on commit", "[io][output_file]") {
  const fs::path folder = scratch("commit");
  const fs::path target = folder / "result.csv";
  put(target, "OLD\n");
  {
    cairn::io::OutputFile out(target, "test");
    out << "a,b\n1,2\n";
    CHECK(contents(target) == "OLD\n");  // nothing visible before commit
    CHECK(entries(folder) == 2);         // the target and the temporary beside it
    out.commit();
  }
  CHECK(contents(target) == "a,b\n1,2\n");
  CHECK(entries(folder) == 1);
}

TEST_CASE("OutputFile without commit leaves the previous file and no temporary", "[io][output_file]") {
  const fs::path folder = scratch("abandon");
  const fs::path target = folder / "result.csv";
  put(target, "OLD\n");
  try {
    cairn::io::OutputFile out(target, "test");
    out << "half a file";
    throw std::runtime_error("failure on the way");
  } catch (const std::runtime_error&) {
  }
  CHECK(contents(target) == "OLD\n");
  CHECK(entries(folder) == 1);

  const fs::path fresh = folder / "new.csv";
  { cairn::io::OutputFile out(fresh, "test"); }
  CHECK_FALSE(fs::exists(fresh));
  CHECK(entries(folder) == 1);
}

TEST_CASE("OutputFile creates a file that did not exist, with a relative path", "[io][output_file]") {
  const fs::path folder = scratch("relative");
  const fs::path previous = fs::current_path();
  fs::current_path(folder);
  {
    cairn::io::OutputFile out("plain.txt", "test");
    out << "x";
    out.commit();
    out.commit();  // a second commit does nothing
  }
  CHECK(contents(folder / "plain.txt") == "x");
  fs::current_path(previous);
}

TEST_CASE("OutputFile rejects a missing folder and a directory, naming the path", "[io][output_file]") {
  const fs::path folder = scratch("bad_paths");
  CHECK_THROWS_WITH(cairn::io::OutputFile(folder / "missing" / "x.csv", "cairn tree", "--output"),
                    Catch::Contains("cairn tree") && Catch::Contains("--output") && Catch::Contains("missing/x.csv") &&
                        Catch::Contains("folder does not exist"));
  CHECK_THROWS_AS(cairn::io::OutputFile(folder, "cairn tree", "--output"), std::invalid_argument);
  CHECK_THROWS_WITH(cairn::io::OutputFile(folder, "cairn tree", "--output"), Catch::Contains("is a directory"));
  CHECK(entries(folder) == 0);
}

TEST_CASE("OutputFile reports a write error at commit", "[io][output_file]") {
  if (!fs::exists("/dev/full")) {
    WARN("no /dev/full on this system");
    return;
  }
  cairn::io::OutputFile out("/dev/full", "cairn tree", "--output");
  out << std::string(1 << 16, 'x');
  CHECK_THROWS_AS(out.commit(), cairn::io::output_error);
}

TEST_CASE("OutputFile writes special files directly", "[io][output_file]") {
  if (!fs::exists("/dev/null")) {
    WARN("no /dev/null on this system");
    return;
  }
  cairn::io::OutputFile out("/dev/null", "test");
  out << "discarded";
  CHECK_NOTHROW(out.commit());
  CHECK(fs::exists("/dev/null"));
  CHECK_FALSE(fs::is_regular_file("/dev/null"));
}
