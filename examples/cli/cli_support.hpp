// Helpers shared by the `cairn` subcommands: loading CSV input, JSON on stdout (JSON has no infinity, so
// non-finite numbers become the strings "inf", "-inf", "nan"), output files, numeric options that accept "inf".
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <system_error>
#include <string>
#include <string_view>
#include <vector>

#include <cairn/core/error.hpp>
#include <cairn/io.hpp>
#include <cairn/version.hpp>

#include "common_options.hpp"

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

std::size_t column_index(const io::CsvTable& table, std::string_view name_or_number, std::string_view flag);

/// A column name as an option gave it (`--truth group`), checked against the header before any row is read.
struct NamedColumn {
  std::string name;
  std::string flag;
};

/// The columns `names` of one option (an --exclude list), as NamedColumn.
inline std::vector<NamedColumn> named_columns(const std::vector<std::string>& names, const std::string& flag) {
  std::vector<NamedColumn> out;
  for (const auto& n : names) out.push_back({n, flag});
  return out;
}

/// The run's --delimiter applies to every CSV file a subcommand reads (unless `options` names another than ',').
/// The `named` columns are looked up (column_index) as soon as the header is read, so that a misspelled name is
/// reported as such, with its flag, before the rows are parsed.
inline io::CsvTable load_table(const std::string& path, const io::CsvOptions& options = {},
                               const std::vector<NamedColumn>& named = {}) {
  note_input(path);
  io::CsvOptions o = options;
  if (o.delimiter == ',') o.delimiter = run_state().delimiter;
  if (!named.empty()) {
    o.on_header = [named, previous = o.on_header](const io::CsvTable& table) {
      for (const auto& n : named) {
        if (!n.name.empty()) (void)column_index(table, n.name, n.flag);
      }
      if (previous) previous(table);
    };
  }
  std::error_code ec;
  if (path != "-" && std::filesystem::is_regular_file(path, ec)) {
    // The text and the table of numbers: about twice the file's size at most (8-byte values for fields of at
    // least 2 bytes with their delimiters), checked before anything is read.
    const auto bytes = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
    if (!ec) {
      cairn::detail::require_memory(command(), "memory to read " + path,
                                    bytes > std::numeric_limits<std::size_t>::max() / 5 ? bytes : bytes * 5 / 2);
    }
  }
  if (path == "-") {
    const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    return io::parse_csv(text, "<stdin>", o);
  }
  return io::read_csv(path, o);
}

/// The index of the column that option `flag` names (header name, else 0-based number). Throws invalid_input
/// in the user's words: "cairn roc: --label = \"diagnosys\": no such column in data.csv; did you mean
/// \"diagnosis\"? (columns: …)".
inline std::size_t column_index(const io::CsvTable& table, std::string_view name_or_number, std::string_view flag) {
  for (std::size_t c = 0; c < table.names.size(); ++c) {
    if (table.names[c] == name_or_number) return c;
  }
  try {
    return table.column(name_or_number);
  } catch (const invalid_input&) {
    std::string columns;
    for (std::size_t c = 0; c < table.names.size() && c < 24; ++c) {
      columns += (c ? ", " : "") + escape_for_message(table.names[c]);
    }
    if (table.names.size() > 24) columns += ", ... (" + std::to_string(table.names.size()) + " in all)";
    throw_invalid_input(command(), flag, "\"" + escape_for_message(name_or_number) + "\"",
                        "no such column in " + table.source + did_you_mean(name_or_number, table.names) +
                            " (columns: " + columns + ")");
  }
}

/// A column of `table` named by header name or 0-based number, as a vector (invalid_input when unknown).
inline std::vector<double> column_by_name(const io::CsvTable& table, std::string_view name_or_number,
                                          std::string_view flag = "column") {
  return table.column_values(column_index(table, name_or_number, flag));
}

/// The indices of the columns `names` (an --exclude list), each looked up with column_index.
inline std::vector<std::size_t> column_indices(const io::CsvTable& table, const std::vector<std::string>& names,
                                               std::string_view flag) {
  std::vector<std::size_t> out;
  for (const auto& n : names) out.push_back(column_index(table, n, flag));
  return out;
}

/// The fields of column c as text: a text column as read, a numeric one formatted back (17 significant digits).
inline std::vector<std::string> column_text(const io::CsvTable& table, std::size_t c) {
  if (table.kind(c) == io::CsvColumnKind::text) return table.text[c];
  std::vector<std::string> out;
  out.reserve(table.rows);
  for (const double v : table.column_values(c)) out.push_back(detail::format_value(v));
  return out;
}

/// A field as a number when the whole (trimmed) text is one, for comparing "1" with "1.0".
inline std::optional<double> as_number(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

/// The distinct values of `text` in first-appearance order, at most `limit`, for messages: "\"a\", \"b\"".
inline std::string distinct_values(const std::vector<std::string>& text, std::size_t limit = 10) {
  std::vector<std::string> seen;
  bool more = false;
  for (const auto& t : text) {
    if (std::find(seen.begin(), seen.end(), t) != seen.end()) continue;
    if (seen.size() == limit) {
      more = true;
      break;
    }
    seen.push_back(t);
  }
  std::string out;
  for (const auto& t : seen) out += (out.empty() ? "\"" : ", \"") + escape_for_message(t) + "\"";
  return more ? out + ", ..." : out;
}

/// "row 3 (line 4)": data row r (0-based here) and its line in the file.
inline std::string row_and_line(const io::CsvTable& table, std::size_t r) {
  return "row " + std::to_string(r + 1) + " (line " + std::to_string(r + 1 + (table.has_header ? 1 : 0)) + ")";
}

/// Class labels as 0/1 for the library, from a label column `c` read as text (option `flag`, "--label").
/// With `positive` (the --positive VALUE): 1 where the field equals it, numerically when both are numbers
/// ("1.0" is "1"), else as text; a value that never occurs is an error saying so. Without: the fields must be
/// numbers, all in {0, 1} or all in {-1, 1} (a column mixing -1, 0 and 1 is an error), else an error asking for
/// --positive and listing the values.
inline std::vector<double> binary_labels_of(const io::CsvTable& table, std::size_t c, std::string_view flag,
                                            const std::optional<std::string>& positive) {
  const std::vector<std::string> text = column_text(table, c);
  const std::string column = "column \"" + escape_for_message(table.names[c]) + "\"";
  std::vector<double> out(text.size());
  if (positive) {
    const auto positive_number = as_number(*positive);
    std::size_t hits = 0;
    for (std::size_t r = 0; r < text.size(); ++r) {
      const auto v = positive_number ? as_number(text[r]) : std::nullopt;
      const bool is_positive = v ? *v == *positive_number : text[r] == *positive;
      out[r] = is_positive ? 1.0 : 0.0;
      hits += is_positive ? 1 : 0;
    }
    if (hits == 0 && !text.empty()) {
      throw_invalid_input(command(), "--positive", "\"" + escape_for_message(*positive) + "\"",
                          "never occurs in the " + std::string(flag) + " " + column + " of " + table.source +
                              did_you_mean(*positive, text) + " (values: " + distinct_values(text) + ")");
    }
    return out;
  }
  bool zero = false, minus_one = false;
  for (std::size_t r = 0; r < text.size(); ++r) {
    const auto v = as_number(text[r]);
    if (!v || (*v != 0.0 && *v != 1.0 && *v != -1.0)) {
      throw_invalid_input(command(), std::string(flag) + " " + column + " " + row_and_line(table, r),
                          "\"" + escape_for_message(text[r]) + "\"",
                          std::string(v ? "labels must be 0/1 or -1/+1" : "labels are text") +
                              "; name the positive class with --positive VALUE (values: " + distinct_values(text) +
                              ")");
    }
    zero = zero || *v == 0.0;
    minus_one = minus_one || *v == -1.0;
    out[r] = *v == 1.0 ? 1.0 : 0.0;
  }
  if (zero && minus_one) {
    throw_invalid_input(command(), std::string(flag) + " " + column,
                        "holds -1, 0 and 1; labels must be 0/1 or -1/+1 (or name the positive class with --positive "
                        "VALUE)");
  }
  return out;
}

/// Codes 0, 1, … of the distinct values of column c (numbers or text, first-appearance order): a ground-truth
/// partition for the adjusted Rand index.
inline std::vector<std::size_t> label_codes(const io::CsvTable& table, std::size_t c) {
  const std::vector<std::string> text = column_text(table, c);
  std::vector<std::string> seen;
  std::vector<std::size_t> out(text.size());
  for (std::size_t r = 0; r < text.size(); ++r) {
    auto it = std::find(seen.begin(), seen.end(), text[r]);
    if (it == seen.end()) it = seen.insert(seen.end(), text[r]);
    out[r] = static_cast<std::size_t>(it - seen.begin());
  }
  return out;
}

/// Seconds rounded to the microsecond, for JSON summaries.
inline double seconds_json(double seconds) { return std::round(seconds * 1e6) / 1e6; }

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
/// An object gets "cairn_version" (the tool's version) when it has none.
inline void print_json(nlohmann::json value) {
  if (value.is_object() && !value.contains("cairn_version")) value["cairn_version"] = cairn::version;
  std::cout << value.dump(2) << '\n';
  std::cout.flush();
  if (!std::cout) throw io::output_error("cairn: standard output could not be written");
}

/// A summary: on stdout (print_json), or on stderr when stdout carries the subcommand's CSV (`to_stderr`).
inline void print_summary(nlohmann::json value, bool to_stderr) {
  if (!to_stderr) {
    print_json(std::move(value));
    return;
  }
  if (value.is_object() && !value.contains("cairn_version")) value["cairn_version"] = cairn::version;
  std::cerr << value.dump(2) << '\n';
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
