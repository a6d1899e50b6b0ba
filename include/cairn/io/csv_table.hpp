// The CSV reader's public types: csv_error (a cairn::invalid_input located as FILE:LINE:COLUMN), the reading
// options and CsvTable, the numeric table a file reads into, with its column look-ups.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/io/detail/csv_text.hpp"
#include "cairn/io/detail/errors.hpp"

namespace cairn::io {

/// A CSV file that cannot be read: the message is "FILE:LINE:COLUMN: problem" (or "FILE: problem" when
/// there is no position, e.g. the file cannot be opened). Lines and columns are 1-based; columns count
/// bytes from the start of the line (after a UTF-8 byte-order mark on line 1).
class csv_error : public cairn::invalid_input {
 public:
  csv_error(std::string function, std::string file, std::size_t line, std::size_t column, std::string problem)
      : invalid_input(std::move(function), file, compose(file, line, column, problem)),
        file_(std::move(file)),
        line_(line),
        column_(column),
        problem_(std::move(problem)) {}

  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  /// 1-based line of the problem; 0 when the problem has no position.
  [[nodiscard]] std::size_t line() const noexcept { return line_; }
  /// 1-based byte column of the problem; 0 when the problem has no position.
  [[nodiscard]] std::size_t column() const noexcept { return column_; }
  /// The message without the "FILE:LINE:COLUMN: " prefix.
  [[nodiscard]] const std::string& problem() const noexcept { return problem_; }

 private:
  static std::string compose(const std::string& file, std::size_t line, std::size_t column,
                             const std::string& problem) {
    std::string message = file;
    if (line > 0) message.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
    return message.append(": ").append(problem);
  }

  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string problem_;
};

/// Whether the first row holds column names.
enum class CsvHeader {
  detect,   ///< a header when the first row has a quoted field or a non-empty field that is not a number
  present,  ///< the first row is always names
  absent,   ///< the first row is data
};

struct CsvTable;

struct CsvOptions {
  char delimiter = ',';  ///< field separator; must not be a quote, a line break, a digit, a letter, + - .
  CsvHeader header = CsvHeader::detect;
  bool allow_non_finite = false;  ///< accept nan / inf / infinity (any case, optional sign) in data fields
  /// The columns to read, by header name or 0-based number (names win, as in CsvTable::column); empty: every
  /// column. Any other column is skipped unread: its fields may hold any text (a quoted field must still be
  /// closed on its line), and the table holds NaN there. Names that match no column are ignored here: the
  /// caller's own look-up (CsvTable::column) reports them.
  std::vector<std::string> used_columns{};
  /// Columns skipped unread, as if left out of used_columns (an excluded text column, say).
  std::vector<std::string> skipped_columns{};
  /// Columns read as text into CsvTable::text (class labels as words, say), not parsed as numbers.
  std::vector<std::string> text_columns{};
  /// Called once the first row is read, before any data row, with the table so far (names, cols, has_header,
  /// source, kinds; no values yet): a caller can check its column names there and throw to stop reading, so
  /// that a misspelled name is reported before a column it meant to skip fails to parse.
  std::function<void(const CsvTable&)> on_header{};
};

/// How a column of a CsvTable was read.
enum class CsvColumnKind : unsigned char {
  number,   ///< parsed as numbers (the values)
  text,     ///< kept as text (CsvTable::text)
  skipped,  ///< not read (NaN in the values)
};

/// A numeric table: column names and row-major values.
struct CsvTable {
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  std::vector<std::string> names;  ///< column names (header row), or "0", "1", ... when there is none
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<double> values;  ///< row-major, rows * cols
  bool has_header = false;
  std::string source;  ///< file name used in messages
  /// How each column was read; empty when every column is numbers (no used/skipped/text columns were given).
  std::vector<CsvColumnKind> kinds;
  /// The fields of each text column (CsvOptions::text_columns), rows strings each; empty vectors for the other
  /// columns; empty when no column is text.
  std::vector<std::vector<std::string>> text;

  /// How column c was read (number when kinds is empty). Unchecked c.
  [[nodiscard]] CsvColumnKind kind(std::size_t c) const noexcept {
    return kinds.empty() ? CsvColumnKind::number : kinds[c];
  }

  /// Value at row r, column c (0-based, unchecked).
  double operator()(std::size_t r, std::size_t c) const noexcept { return values[r * cols + c]; }

  /// Index of a column given by header name, else by 0-based number ("2"). Names win: in a table whose
  /// header is "2,1,0", column("0") is the third column. O(cols).
  /// Throws cairn::invalid_input naming the column and listing the available names.
  [[nodiscard]] std::size_t column(std::string_view name_or_number) const;

  /// A copy of column c. O(rows). Throws cairn::invalid_input when c >= cols or column c was not read as numbers.
  [[nodiscard]] std::vector<double> column_values(std::size_t c) const;

  /// The values as a rows x cols row-major Eigen matrix, without copying (valid while the table lives).
  [[nodiscard]] Eigen::Map<const RowMajorMatrix> matrix() const noexcept {
    return Eigen::Map<const RowMajorMatrix>(values.data(), static_cast<Eigen::Index>(rows),
                                            static_cast<Eigen::Index>(cols));
  }

  /// The columns `selected`, in that order, as a new matrix (e.g. the feature columns). O(rows * selected).
  /// Throws cairn::invalid_input for an index >= cols, a column not read as numbers or an empty selection.
  [[nodiscard]] RowMajorMatrix columns(std::span<const std::size_t> selected) const;

  /// Every column except `excluded` (e.g. a label column), in file order. O(rows * cols).
  /// Throws cairn::invalid_input for an index >= cols or when nothing would be left.
  [[nodiscard]] RowMajorMatrix columns_except(std::span<const std::size_t> excluded) const;
};

namespace detail {

inline void check_column_index(const CsvTable& table, std::string_view function, std::size_t c) {
  if (c >= table.cols) {
    throw_invalid(function, "column", c,
                  "must be less than the number of columns (" + std::to_string(table.cols) + ") of " + table.source);
  }
}

inline void check_numeric_column(const CsvTable& table, std::string_view function, std::size_t c) {
  check_column_index(table, function, c);
  if (table.kind(c) != CsvColumnKind::number) {
    throw_invalid(function, "column", quote_for_message(table.names[c]),
                  table.kind(c) == CsvColumnKind::text ? "was read as text, not numbers"
                                                       : "was not read (not among the used columns)");
  }
}

}  // namespace detail

inline std::size_t CsvTable::column(std::string_view name_or_number) const {
  constexpr std::string_view function = "cairn::io::CsvTable::column";
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == name_or_number) return c;
  }
  const bool digits = !name_or_number.empty() && std::all_of(name_or_number.begin(), name_or_number.end(),
                                                             [](char ch) { return ch >= '0' && ch <= '9'; });
  if (digits) {
    std::size_t c = 0;
    const auto [ptr, ec] = std::from_chars(name_or_number.data(), name_or_number.data() + name_or_number.size(), c);
    if (ec == std::errc() && c < cols) return c;
  }
  std::string problem = "no such column in " + source + "; columns are " + detail::list_names(names);
  if (has_header) problem += " (or a 0-based number below " + std::to_string(cols) + ")";
  detail::throw_invalid(function, "column", detail::quote_for_message(name_or_number), problem);
}

inline std::vector<double> CsvTable::column_values(std::size_t c) const {
  detail::check_numeric_column(*this, "cairn::io::CsvTable::column_values", c);
  std::vector<double> out(rows);
  for (std::size_t r = 0; r < rows; ++r) out[r] = values[r * cols + c];
  return out;
}

inline CsvTable::RowMajorMatrix CsvTable::columns(std::span<const std::size_t> selected) const {
  constexpr std::string_view function = "cairn::io::CsvTable::columns";
  if (selected.empty()) detail::throw_invalid(function, "selected", "must name at least one column");
  for (const std::size_t c : selected) detail::check_numeric_column(*this, function, c);
  RowMajorMatrix out(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(selected.size()));
  double* dst = out.data();
  for (std::size_t r = 0; r < rows; ++r) {
    const double* src = values.data() + r * cols;
    for (const std::size_t c : selected) *dst++ = src[c];
  }
  return out;
}

inline CsvTable::RowMajorMatrix CsvTable::columns_except(std::span<const std::size_t> excluded) const {
  constexpr std::string_view function = "cairn::io::CsvTable::columns_except";
  std::vector<char> drop(cols, 0);
  for (const std::size_t c : excluded) {
    detail::check_column_index(*this, function, c);
    drop[c] = 1;
  }
  std::vector<std::size_t> keep;
  for (std::size_t c = 0; c < cols; ++c) {
    if (drop[c] == 0) keep.push_back(c);
  }
  if (keep.empty()) detail::throw_invalid(function, "excluded", "excludes every column of " + source);
  return columns(keep);
}

}  // namespace cairn::io
