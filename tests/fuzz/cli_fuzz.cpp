// Fuzz target: the `cairn` tool's argument parsing and subcommand dispatch, in-process through cairn::cli::run
// (examples/cli/run.hpp), on small generated files. The input is text: lines up to the first "=== NAME" line are
// argv tokens (a token "@NAME" names the file NAME of a scratch folder); each "=== NAME" line starts the contents
// of that file (at most 4 KB each, 4 files). The run happens inside the scratch folder, emptied before each input,
// and tokens holding '/' are dropped, so outputs never land outside it; numbers above 100 and the slow
// subcommands (demo, train) are dropped so that each run stays fast. Property: no crash, no sanitizer report, an
// exit code of 0, 1 or 2, and never "internal error" (an exception the tool did not map to a message).
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "run.hpp"

namespace fs = std::filesystem;

namespace {

constexpr std::size_t max_tokens = 24, max_token = 64, max_files = 4, max_file = 4096;

/// The scratch folder (made and entered on first use, removed at exit); never destroyed, so the exit handler can
/// still use it.
const fs::path& scratch() {
  static const fs::path* const dir = [] {
    auto* d = new fs::path(fs::temp_directory_path() / ("cairn_fuzz_cli_" + std::to_string(::getpid())));
    fs::create_directories(*d);
    fs::current_path(*d);
    std::atexit([] {
      std::error_code ec;
      fs::current_path(fs::temp_directory_path(), ec);
      fs::remove_all(scratch(), ec);
    });
    // Nothing reads the terminal: `--input -` sees an empty standard input.
    if (std::freopen("/dev/null", "r", stdin) == nullptr) cairn_fuzz::fail("cannot reopen stdin");
    return d;
  }();
  return *dir;
}

bool big_number(std::string_view token) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  (void)ptr;
  return ec == std::errc() && !(std::fabs(v) <= 100.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > max_files * max_file + 1024) return 0;
  const fs::path& dir = scratch();
  for (const auto& entry : fs::directory_iterator(dir)) fs::remove_all(entry.path());

  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> tokens{"cairn"};
  std::size_t files = 0;
  std::ofstream file;
  std::size_t file_bytes = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    if (line.starts_with("=== ")) {
      const std::string name(line.substr(4));
      file.close();
      if (++files > max_files || name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
        return 0;
      file.open(dir / name, std::ios::binary | std::ios::trunc);
      file_bytes = 0;
      continue;
    }
    if (file.is_open()) {
      file_bytes += line.size() + 1;
      if (file_bytes > max_file) return 0;
      file << line << (end < text.size() ? "\n" : "");
      continue;
    }
    if (files > 0 || (line.empty() && end == text.size())) continue;  // (no token after a final line break)
    std::string token(line);
    if (token.starts_with("@")) token = token.substr(1);
    if (token.find('/') != std::string::npos || token.find('\0') != std::string::npos) continue;
    if (token.size() > max_token || big_number(token) || token == "demo" || token == "train") continue;
    if (tokens.size() < max_tokens + 1) tokens.push_back(token);
  }
  file.close();

  std::vector<char*> argv;
  for (auto& t : tokens) argv.push_back(t.data());
  argv.push_back(nullptr);

  std::ostringstream out, err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  int code = -1;
  try {
    code = cairn::cli::run(static_cast<int>(tokens.size()), argv.data());
  } catch (const std::exception& e) {
    std::cout.rdbuf(old_out);
    std::cerr.rdbuf(old_err);
    cairn_fuzz::fail("an exception escaped cairn::cli::run", e.what());
  }
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  std::cout.clear();
  std::cerr.clear();
  if (std::getenv("CAIRN_FUZZ_VERBOSE") != nullptr) {
    std::string line;
    for (const auto& t : tokens) line += t + " ";
    std::fprintf(stderr, "%s-> exit %d: %s\n", line.c_str(), code, err.str().c_str());
  }
  cairn_fuzz::check(code == 0 || code == 1 || code == 2, "exit code not 0, 1 or 2");
  const std::string message = err.str();
  cairn_fuzz::check(message.find("internal error") == std::string::npos, "the tool reported an internal error",
                    message);
  return 0;
}
