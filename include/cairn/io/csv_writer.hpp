// The full-precision CSV writer: CsvWriter (row by row, buffered), write_csv of a table, values or an Eigen matrix,
// and write_csv_columns of side-by-side columns. Every number reads back bit for bit through the reader.
#pragma once

#include <charconv>
#include <concepts>
#include <cstddef>
#include <initializer_list>
#include <ostream>
#include <ranges>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "cairn/io/csv_table.hpp"
#include "cairn/io/detail/csv_number.hpp"
#include "cairn/io/detail/csv_text.hpp"
#include "cairn/io/detail/errors.hpp"

namespace cairn::io {

/// Writes CSV row by row into a buffer flushed to the stream every 64 KiB, at flush() and on destruction.
/// Numbers use detail::format_number (bit-exact round trip through parse_csv; integers without decimals),
/// so a column of labels or counts held as doubles prints as 0, 1, 2. Not thread-safe.
class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out, char delimiter = ',') : out_(out), delimiter_(delimiter) {
    buffer_.reserve(flush_size + 256);
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter() {
    try {
      flush();
    } catch (...) {  // a destructor must not throw; call flush() to see stream errors
    }
  }

  /// The header row: names quoted when needed (see detail::needs_quotes).
  CsvWriter& header(std::span<const std::string> names) {
    for (const auto& name : names) field(std::string_view(name));
    return end_row();
  }
  CsvWriter& header(std::initializer_list<std::string_view> names) {
    for (const auto name : names) field(name);
    return end_row();
  }

  CsvWriter& field(double value) {
    separate();
    char text[detail::number_buffer_size];
    buffer_.append(text, detail::format_number(text, value));
    return *this;
  }
  template <std::integral I>
  requires(!std::same_as<I, bool> && !std::same_as<I, char>) CsvWriter& field(I value) {
    separate();
    char text[detail::number_buffer_size];
    buffer_.append(text, std::to_chars(text, text + sizeof text, value).ptr);
    return *this;
  }
  /// A text field, quoted when needed (RFC 4180).
  CsvWriter& field(std::string_view text) {
    separate();
    if (!detail::needs_quotes(text, delimiter_)) {
      buffer_.append(text);
      return *this;
    }
    buffer_.push_back('"');
    for (const char ch : text) {
      if (ch == '"') buffer_.push_back('"');
      buffer_.push_back(ch);
    }
    buffer_.push_back('"');
    return *this;
  }
  CsvWriter& field(const char* text) { return field(std::string_view(text)); }
  CsvWriter& field(const std::string& text) { return field(std::string_view(text)); }

  /// Ends the current row with '\n'.
  CsvWriter& end_row() {
    buffer_.push_back('\n');
    row_open_ = false;
    if (buffer_.size() >= flush_size) flush();
    return *this;
  }

  /// A whole row of mixed fields: `writer.row(threshold, tpr, fpr, count)`.
  template <class... Fields>
  CsvWriter& row(const Fields&... fields) {
    (field(fields), ...);
    return end_row();
  }
  /// A whole row of doubles.
  CsvWriter& row_values(std::span<const double> values) {
    for (const double v : values) field(v);
    return end_row();
  }

  void flush() {
    if (!buffer_.empty()) out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

 private:
  static constexpr std::size_t flush_size = 1 << 16;

  void separate() {
    if (row_open_) buffer_.push_back(delimiter_);
    row_open_ = true;
  }

  std::ostream& out_;
  char delimiter_;
  std::string buffer_;
  bool row_open_ = false;
};

/// A column to write: a non-owning view of contiguous numbers of any arithmetic type (std::vector,
/// std::span, std::array, an Eigen vector). Floating-point values print as by CsvWriter::field(double),
/// integers as integers. Keep the data alive while the column is used.
class CsvColumn {
 public:
  template <std::ranges::contiguous_range R>
  requires std::is_arithmetic_v<std::ranges::range_value_t<const R>> CsvColumn(
      const R& values)  // NOLINT(google-explicit-constructor): implicit, for braced lists of columns
      : data_(std::ranges::data(values)),
        size_(std::ranges::size(values)),
        write_(&write_as<std::ranges::range_value_t<const R>>) {}

  template <class Scalar, int R, int C, int O, int MR, int MC>
  requires std::is_arithmetic_v<Scalar> CsvColumn(
      const Eigen::Matrix<Scalar, R, C, O, MR, MC>& vector)  // NOLINT(google-explicit-constructor)
      : data_(vector.data()), size_(static_cast<std::size_t>(vector.size())), write_(&write_as<Scalar>) {}

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  void write(CsvWriter& writer, std::size_t i) const { write_(writer, data_, i); }

 private:
  template <class T>
  static void write_as(CsvWriter& writer, const void* data, std::size_t i) {
    const T value = static_cast<const T*>(data)[i];
    if constexpr (std::is_floating_point_v<T> || std::is_same_v<T, bool> || std::is_same_v<T, char>) {
      writer.field(static_cast<double>(value));
    } else {
      writer.field(value);
    }
  }

  const void* data_;
  std::size_t size_;
  void (*write_)(CsvWriter&, const void*, std::size_t);
};

/// Writes a header row `names` and the row-major `values` (names.size() columns). O(values.size()).
/// Throws cairn::invalid_input when names is empty or values.size() is not a multiple of names.size().
inline void write_csv(std::ostream& out, const std::vector<std::string>& names, std::span<const double> values,
                      char delimiter = ',') {
  constexpr std::string_view function = "cairn::io::write_csv";
  detail::require_non_empty(function, "names", names.size());
  if (values.size() % names.size() != 0) {
    detail::throw_invalid(function, "values.size()", values.size(),
                          "must be a multiple of names.size() = " + std::to_string(names.size()));
  }
  CsvWriter writer(out, delimiter);
  writer.header(names);
  for (std::size_t start = 0; start < values.size(); start += names.size()) {
    writer.row_values(values.subspan(start, names.size()));
  }
  writer.flush();
}

/// Writes a header row and the rows of an Eigen matrix (any storage order or expression).
/// Throws cairn::invalid_input when matrix.cols() != names.size() or names is empty.
template <class Derived>
void write_csv(std::ostream& out, const std::vector<std::string>& names, const Eigen::DenseBase<Derived>& matrix,
               char delimiter = ',') {
  constexpr std::string_view function = "cairn::io::write_csv";
  detail::require_non_empty(function, "names", names.size());
  if (static_cast<std::size_t>(matrix.cols()) != names.size()) {
    detail::throw_invalid(function, "matrix.cols()", matrix.cols(),
                          "must equal names.size() = " + std::to_string(names.size()));
  }
  CsvWriter writer(out, delimiter);
  writer.header(names);
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) writer.field(static_cast<double>(matrix.derived().coeff(r, c)));
    writer.end_row();
  }
  writer.flush();
}

/// Writes a table back (its names, then its values).
inline void write_csv(std::ostream& out, const CsvTable& table, char delimiter = ',') {
  write_csv(out, table.names, std::span<const double>(table.values), delimiter);
}

/// Writes columns side by side: `write_csv_columns(out, {"threshold", "tpr", "count"}, {thresholds, tpr, counts})`.
/// Throws cairn::invalid_input when the numbers of names and columns differ, or the columns' lengths differ.
inline void write_csv_columns(std::ostream& out, const std::vector<std::string>& names,
                              std::span<const CsvColumn> columns, char delimiter = ',') {
  constexpr std::string_view function = "cairn::io::write_csv_columns";
  detail::require_non_empty(function, "names", names.size());
  detail::require_same_size(function, "columns", columns.size(), "names", names.size());
  for (std::size_t c = 1; c < columns.size(); ++c) {
    if (columns[c].size() != columns[0].size()) {
      detail::throw_invalid(function, "columns[" + std::to_string(c) + "].size()", columns[c].size(),
                            "must equal columns[0].size() = " + std::to_string(columns[0].size()));
    }
  }
  CsvWriter writer(out, delimiter);
  writer.header(names);
  for (std::size_t r = 0; r < columns[0].size(); ++r) {
    for (const auto& column : columns) column.write(writer, r);
    writer.end_row();
  }
  writer.flush();
}
inline void write_csv_columns(std::ostream& out, const std::vector<std::string>& names,
                              std::initializer_list<CsvColumn> columns, char delimiter = ',') {
  write_csv_columns(out, names, std::span<const CsvColumn>(columns.begin(), columns.size()), delimiter);
}

}  // namespace cairn::io
