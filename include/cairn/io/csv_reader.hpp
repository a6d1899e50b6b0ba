// The strict numeric CSV reader: parse_csv (text) and read_csv (a file), into a CsvTable (cairn/io/csv_table.hpp).
// An optional header row, every data field a number, errors located as FILE:LINE:COLUMN.
#pragma once

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <ios>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>

#include "cairn/core/detail/huge_pages.hpp"
#include "cairn/core/limits.hpp"
#include "cairn/io/csv_table.hpp"
#include "cairn/io/detail/csv_parser.hpp"

namespace cairn::io {

namespace detail {

/// Checks the table `text` would parse into against the memory limit (cairn/core/limits.hpp) before parsing: its
/// values are at most one per two bytes of text, and when that bound exceeds the limit the estimate is made
/// exact for a rectangular table — the lines times the fields of the first line (one pass counting line breaks).
/// Throws cairn::limit_exceeded: "cairn::io::read_csv: CSV table of 8.0 GB exceeds the memory limit of 4.0 GB".
inline void require_table_memory(std::string_view function, std::string_view text, char delimiter) {
  const std::size_t limit = cairn::memory_limit();
  const std::size_t upper_values = text.size() / 2 + 1;
  if (upper_values <= limit / sizeof(double)) return;
  const std::size_t first_line_end = std::min(text.find('\n'), text.size());
  const auto fields = static_cast<std::size_t>(std::count(
                          text.begin(), text.begin() + static_cast<std::ptrdiff_t>(first_line_end), delimiter)) +
                      1;
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  cairn::detail::require_memory_of(function, "CSV table", {lines, fields, sizeof(double)});
}

}  // namespace detail

/// Parses CSV text (see docs/cli.md for the rules): an optional header row, then rows of numbers with the
/// same number of fields. `source` names the text in error messages. O(text.size()), one pass.
/// Throws csv_error ("SOURCE:LINE:COLUMN: problem") for an empty text, a header without data, a field that is
/// not a number, a ragged row, a NaN or infinite value (unless options.allow_non_finite), a duplicate column
/// name; cairn::invalid_input for a bad options.delimiter.
inline CsvTable parse_csv(std::string_view text, std::string_view source = "<string>", const CsvOptions& options = {}) {
  detail::require_table_memory("cairn::io::parse_csv", text, options.delimiter);
  return detail::CsvParser(text, source, options, "cairn::io::parse_csv").parse();
}

/// Reads the whole file and parses it like parse_csv; messages name the file as given.
/// Throws csv_error when the file cannot be opened or read, or for any problem parse_csv reports.
inline CsvTable read_csv(const std::filesystem::path& file, const CsvOptions& options = {}) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw csv_error("cairn::io::read_csv", name, 0, 0, "cannot read: is a directory");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const bool exists = std::filesystem::exists(file, ec);
    throw csv_error("cairn::io::read_csv", name, 0, 0, exists ? "cannot open for reading" : "no such file");
  }
  std::string text;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > 0) {
    cairn::detail::require_memory("cairn::io::read_csv", "file text", static_cast<std::size_t>(size));
    text.reserve(static_cast<std::size_t>(size));
    cairn::detail::advise_huge_pages(text.data(), text.capacity());
    text.resize(static_cast<std::size_t>(size));
    in.seekg(0, std::ios::beg);
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.gcount() != static_cast<std::streamsize>(size))
      throw csv_error("cairn::io::read_csv", name, 0, 0, "read error");
  } else {
    // Not seekable (a pipe): read it as a stream.
    in.clear();
    in.seekg(0, std::ios::beg);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  detail::require_table_memory("cairn::io::read_csv", text, options.delimiter);
  return detail::CsvParser(text, name, options, "cairn::io::read_csv").parse();
}

}  // namespace cairn::io
