// Helpers shared by the `cairn` subcommands: loading CSV input, JSON on stdout (JSON has no infinity, so
// non-finite numbers become the strings "inf", "-inf", "nan"), output files, numeric options that accept "inf".
#pragma once

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <cairn/core/error.hpp>
#include <cairn/io.hpp>

namespace cairn::cli {

/// Reads a CSV file for a subcommand (header detected, NaN/Inf rejected); "-" reads standard input (named
/// "<stdin>" in messages). Errors are csv_error ("FILE:LINE:COLUMN: problem"), which main turns into one
/// line on stderr and exit code 2.
/// Every file a subcommand has read (load_table records its CSV inputs; note_input records others), so that
/// open_output can refuse to overwrite one of them.
inline std::vector<std::filesystem::path>& input_paths() {
  static std::vector<std::filesystem::path> paths;
  return paths;
}

/// Records `path` as an input of this run (see input_paths); "-" (standard input) is not recorded.
inline void note_input(const std::string& path) {
  if (path != "-") input_paths().emplace_back(path);
}

inline io::CsvTable load_table(const std::string& path, const io::CsvOptions& options = {}) {
  note_input(path);
  if (path == "-") {
    const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    return io::parse_csv(text, "<stdin>", options);
  }
  return io::read_csv(path, options);
}

/// A column of `table` named by header name or 0-based number, as a vector (invalid_input when unknown).
inline std::vector<double> column_by_name(const io::CsvTable& table, std::string_view name_or_number) {
  return table.column_values(table.column(name_or_number));
}

/// A number for JSON: finite values as they are, non-finite as the strings "inf", "-inf", "nan".
inline nlohmann::json json_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

/// An array of numbers for JSON, through json_number.
inline nlohmann::json json_array(std::span<const double> values) {
  nlohmann::json out = nlohmann::json::array();
  for (const double v : values) out.push_back(json_number(v));
  return out;
}

/// Prints `value` to stdout, pretty with a 2-space indent, then a newline, and flushes; throws io::output_error
/// when standard output cannot be written (a full disk behind a redirection).
inline void print_json(const nlohmann::json& value) {
  std::cout << value.dump(2) << '\n';
  std::cout.flush();
  if (!std::cout) throw io::output_error("cairn: standard output could not be written");
}

/// Throws cairn::invalid_input naming `what` when `path` cannot be an output of this run: it is one of the inputs
/// (input_paths), a directory, or in a folder that does not exist. Call it for every output right after reading the
/// inputs, so that nothing is computed or written before the refusal. Empty or "-": no-op.
inline void check_output_path(const std::string& path, const std::string& what) {
  if (path.empty() || path == "-") return;
  std::error_code ec;
  for (const auto& input : input_paths()) {
    if (std::filesystem::equivalent(input, path, ec)) {
      throw_invalid_input("cairn", what, "\"" + path + "\"",
                          "is also an input of this command; refusing to overwrite it");
    }
  }
  const std::filesystem::path p(path);
  if (std::filesystem::is_directory(p, ec)) throw_invalid_input("cairn", what, "\"" + path + "\"", "is a directory");
  if (!p.parent_path().empty() && !std::filesystem::is_directory(p.parent_path(), ec)) {
    throw_invalid_input("cairn", what, "\"" + path + "\"", "its folder does not exist");
  }
}

/// An output file for `path` ("-" is standard output) that replaces the file only on commit(): write, then call
/// `file.commit()`; without it (an error on the way) the previous file stays as it was. `what` names the option in
/// messages ("--output", "--plot"). Throws cairn::invalid_input when check_output_path refuses the path or the file
/// cannot be created; commit() throws io::output_error when writing failed.
inline io::OutputFile open_output(const std::string& path, const std::string& what = "--output") {
  check_output_path(path, what);
  return io::OutputFile(path, "cairn", what);
}

/// Writes a file through `write(stream)` (a library's save to a stream, say) with open_output: never over an
/// input, replaced only when complete.
template <class Write>
void write_output(const std::string& path, Write&& write, const std::string& what = "--output") {
  auto out = open_output(path, what);
  write(static_cast<std::ostream&>(out));
  out.commit();
}

/// Writes `plot` to `path` like open_output does (never over an input, replaced only when complete).
inline void write_plot(const io::SvgPlot& plot, const std::string& path, const std::string& what = "--plot") {
  auto out = open_output(path, what);
  const std::string text = plot.str();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.commit();
}

/// Parses an option value as a double: a decimal number, or "inf" / "+inf" / "-inf" / "infinity" (any case).
/// Throws cairn::invalid_input naming the option for anything else (trailing characters, empty, nan).
inline double parse_double_or_inf(std::string_view text, const char* option) {
  std::string_view t = text;
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || std::isnan(value)) {
    throw_invalid_input("cairn", option, "\"" + std::string(text) + "\"", "must be a number or inf");
  }
  return value;
}

/// The file `name` inside the demo's output folder, as a string for messages.
inline std::string output_path(const std::filesystem::path& folder, std::string_view name) {
  return (folder / name).string();
}

}  // namespace cairn::cli
