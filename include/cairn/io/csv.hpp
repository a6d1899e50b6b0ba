// A strict numeric CSV reader (optional header row, every data field a number, errors located as
// FILE:LINE:COLUMN) and a full-precision CSV writer, shared by the `cairn` tool and the examples.
// One pass over a buffer with std::from_chars; header-only, standard library and Eigen only.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <ranges>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "cairn/core/error.hpp"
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

struct CsvOptions {
  char delimiter = ',';  ///< field separator; must not be a quote, a line break, a digit, a letter, + - .
  CsvHeader header = CsvHeader::detect;
  bool allow_non_finite = false;  ///< accept nan / inf / infinity (any case, optional sign) in data fields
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

  /// Value at row r, column c (0-based, unchecked).
  double operator()(std::size_t r, std::size_t c) const noexcept { return values[r * cols + c]; }

  /// Index of a column given by header name, else by 0-based number ("2"). Names win: in a table whose
  /// header is "2,1,0", column("0") is the third column. O(cols).
  /// Throws cairn::invalid_input naming the column and listing the available names.
  [[nodiscard]] std::size_t column(std::string_view name_or_number) const;

  /// A copy of column c. O(rows). Throws cairn::invalid_input when c >= cols.
  [[nodiscard]] std::vector<double> column_values(std::size_t c) const;

  /// The values as a rows x cols row-major Eigen matrix, without copying (valid while the table lives).
  [[nodiscard]] Eigen::Map<const RowMajorMatrix> matrix() const noexcept {
    return Eigen::Map<const RowMajorMatrix>(values.data(), static_cast<Eigen::Index>(rows),
                                            static_cast<Eigen::Index>(cols));
  }

  /// The columns `selected`, in that order, as a new matrix (e.g. the feature columns). O(rows * selected).
  /// Throws cairn::invalid_input for an index >= cols or an empty selection.
  [[nodiscard]] RowMajorMatrix columns(std::span<const std::size_t> selected) const;

  /// Every column except `excluded` (e.g. a label column), in file order. O(rows * cols).
  /// Throws cairn::invalid_input for an index >= cols or when nothing would be left.
  [[nodiscard]] RowMajorMatrix columns_except(std::span<const std::size_t> excluded) const;
};

namespace detail {

inline constexpr std::size_t max_listed_columns = 24;

/// `"a", "b", "c"` (at most max_listed_columns names, then "... and N more").
inline std::string list_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < max_listed_columns; ++i) {
    if (i > 0) out.append(", ");
    out.append("\"").append(names[i]).append("\"");
  }
  if (names.size() > max_listed_columns) {
    out.append(", ... and ").append(std::to_string(names.size() - max_listed_columns)).append(" more");
  }
  return out;
}

inline void check_column_index(const CsvTable& table, std::string_view function, std::size_t c) {
  if (c >= table.cols) {
    throw_invalid(function, "column", c,
                  "must be less than the number of columns (" + std::to_string(table.cols) + ") of " + table.source);
  }
}

enum class number_status { ok, not_a_number, overflow };

/// Decimal exponent of the leading non-zero digit of a decimal literal (2 for "123.4", -3 for "0.00123",
/// 398 for "1e398"); only used to tell overflow from underflow when from_chars says out of range.
inline long long leading_exponent(const char* first, const char* last) noexcept {
  const char* p = first;
  if (p != last && (*p == '-' || *p == '+')) ++p;
  long long integer_digits = 0;  // significant digits before the point
  long long leading_zeros = 0;   // zeros after the point before the first non-zero digit (no integer part)
  bool seen_nonzero = false;
  for (; p != last && *p >= '0' && *p <= '9'; ++p) {
    seen_nonzero = seen_nonzero || *p != '0';
    if (seen_nonzero) ++integer_digits;
  }
  if (p != last && *p == '.') {
    for (++p; p != last && *p >= '0' && *p <= '9'; ++p) {
      if (!seen_nonzero && *p == '0') ++leading_zeros;
      seen_nonzero = seen_nonzero || *p != '0';
    }
  }
  long long leading = integer_digits > 0 ? integer_digits - 1 : -leading_zeros - 1;
  if (p != last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative = false;
    if (p != last && (*p == '-' || *p == '+')) negative = *p++ == '-';
    long long exponent = 0;
    for (; p != last && *p >= '0' && *p <= '9'; ++p) exponent = std::min(exponent * 10 + (*p - '0'), 1LL << 40);
    leading += negative ? -exponent : exponent;
  }
  return leading;
}

/// Parses a number at the start of [first, last): an optional '+' or '-', then what std::from_chars accepts
/// in general format (digits with optional point and exponent, nan, inf, infinity). `stop` is set past it.
/// Underflow gives a signed zero; overflow is reported.
inline number_status scan_number(const char* first, const char* last, double& value, const char*& stop) noexcept {
  const char* start = first;
  if (start != last && *start == '+' && start + 1 != last && start[1] != '-' && start[1] != '+') ++start;
  const auto [ptr, ec] = std::from_chars(start, last, value);
  stop = ptr;
  if (ec == std::errc()) return number_status::ok;
  if (ec == std::errc::result_out_of_range) {
    if (leading_exponent(start, ptr) > 0) return number_status::overflow;
    value = (*start == '-') ? -0.0 : 0.0;
    return number_status::ok;
  }
  return number_status::not_a_number;
}

inline constexpr std::array<double, 23> exact_powers_of_ten{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// Clinger's fast path (Clinger 1990, "How to read floating point numbers accurately"): a plain decimal
/// [sign] digits [. digits] [e [sign] digits] whose integer mantissa m <= 2^53 and decimal exponent |e| <= 22
/// is exactly m * 10^e rounded once, because m and 10^|e| are both exact doubles. That covers most data
/// written with up to 15 significant digits. Returns false for anything else (the caller then uses
/// from_chars, which gives the same value wherever both apply).
inline bool fast_decimal(const char* p, const char* last, double& value, const char*& stop) noexcept {
  const auto digit = [](char ch) { return static_cast<unsigned>(ch - '0') < 10u; };
  bool negative = false;
  if (p != last && (*p == '-' || *p == '+')) negative = *p++ == '-';
  std::uint64_t mantissa = 0;
  long digits = 0;
  const char* start = p;
  for (; p != last && digit(*p); ++p) mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
  digits = p - start;
  long exponent = 0;
  if (p != last && *p == '.') {
    const char* fraction = ++p;
    for (; p != last && digit(*p); ++p) mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
    exponent = -(p - fraction);
    digits += p - fraction;
  }
  if (digits == 0 || digits > 19) return false;  // 19 digits cannot overflow 64 bits
  if (p != last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative_exponent = false;
    if (p != last && (*p == '-' || *p == '+')) negative_exponent = *p++ == '-';
    if (p == last || !digit(*p)) return false;
    long written = 0;
    for (; p != last && digit(*p); ++p) written = std::min(written * 10 + (*p - '0'), 100000L);
    exponent += negative_exponent ? -written : written;
  }
  if (mantissa > (std::uint64_t{1} << 53) || exponent < -22 || exponent > 22) return false;
  const double m = static_cast<double>(mantissa);
  const double v = exponent < 0 ? m / exact_powers_of_ten[static_cast<std::size_t>(-exponent)]
                                : m * exact_powers_of_ten[static_cast<std::size_t>(exponent)];
  value = negative ? -v : v;
  stop = p;
  return true;
}

inline std::string quote_for_message(std::string_view text) {
  constexpr std::size_t max_shown = 40;
  std::string out = "\"";
  out.append(text.substr(0, max_shown));
  if (text.size() > max_shown) out.append("...");
  return out.append("\"");
}

/// Asks the kernel to back a large fresh buffer with huge pages (Linux, transparent huge pages in "madvise"
/// mode). Only a hint: it changes no value, only how many page faults filling the buffer costs, which on
/// some virtual machines is most of the time spent reading a big file. No-op elsewhere and for small buffers.
inline void advise_huge_pages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t huge_page = std::size_t{2} << 20;
  if (bytes < 4 * huge_page) return;
  const auto first = (reinterpret_cast<std::uintptr_t>(data) + huge_page - 1) & ~(huge_page - 1);
  const auto last = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge_page - 1);
  if (last > first) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

/// One field of the first row as read by the general (quote-aware) path.
struct RawField {
  std::string text;
  bool quoted = false;
  std::size_t line = 0;
  std::size_t column = 0;
};

/// The parser: one pass over the buffer. Data rows after the first go through a fast path that calls
/// from_chars directly at each field start and only looks at the field's extent when something is wrong.
class CsvParser {
 public:
  CsvParser(std::string_view text, std::string_view source, const CsvOptions& options, std::string_view function)
      : end_(text.data() + text.size()),
        p_(text.data()),
        line_start_(text.data()),
        options_(options),
        source_(source),
        function_(function) {}

  CsvTable parse() {
    check_delimiter();
    if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
    line_start_ = p_;
    trim_trailing_blank_lines();
    CsvTable table;
    table.source = std::string(source_);
    if (p_ == end_) fail(1, 1, "empty file: no header and no data rows");

    std::vector<RawField> first = read_raw_row();
    bool header = options_.header == CsvHeader::present;
    if (options_.header == CsvHeader::detect) {
      header = std::any_of(first.begin(), first.end(),
                           [](const RawField& f) { return f.quoted || (!f.text.empty() && !is_number(f.text)); });
    }
    table.cols = first.size();
    table.has_header = header;
    if (header) {
      table.names = header_names(first);
      if (p_ == end_) fail(line_, 1, "header row but no data rows");
    } else {
      for (std::size_t c = 0; c < table.cols; ++c) table.names.push_back(std::to_string(c));
      for (std::size_t c = 0; c < first.size(); ++c) {
        table.values.push_back(number_from_raw(first[c], c, table));
      }
      table.rows = 1;
    }
    read_data_rows(table);
    return table;
  }

 private:
  static bool is_number(const std::string& text) noexcept {
    double value = 0;
    const char* stop = nullptr;
    const char* last = text.data() + text.size();
    return scan_number(text.data(), last, value, stop) != number_status::not_a_number && stop == last;
  }

  [[noreturn]] void fail(std::size_t line, std::size_t column, std::string problem) const {
    throw csv_error(std::string(function_), std::string(source_), line, column, std::move(problem));
  }

  [[nodiscard]] std::size_t column_of(const char* p) const noexcept {
    return static_cast<std::size_t>(p - line_start_) + 1;
  }

  [[nodiscard]] bool is_space(char c) const noexcept { return (c == ' ' || c == '\t') && c != options_.delimiter; }

  void check_delimiter() const {
    const char d = options_.delimiter;
    const bool bad = d == '"' || d == '\n' || d == '\r' || d == '\0' || d == '+' || d == '-' || d == '.' ||
                     (d >= '0' && d <= '9') || (d >= 'a' && d <= 'z') || (d >= 'A' && d <= 'Z');
    if (bad) {
      throw_invalid(function_, "options.delimiter", std::string("'") + d + "'",
                    "must not be a quote, a line break, a digit, a letter, '+', '-' or '.'");
    }
  }

  /// Drops blank lines (and trailing spaces) at the end, so a final newline or blank line is fine.
  void trim_trailing_blank_lines() noexcept {
    while (end_ != p_ && (end_[-1] == '\n' || end_[-1] == '\r' || is_space(end_[-1]))) --end_;
  }

  [[nodiscard]] bool at_row_end(const char* p) const noexcept {
    return p == end_ || *p == '\n' || (*p == '\r' && (p + 1 == end_ || p[1] == '\n'));
  }

  /// Steps over the line break at p (p at_row_end) and starts the next line.
  void next_line(const char* p) noexcept {
    if (p != end_ && *p == '\r') ++p;
    if (p != end_) ++p;
    p_ = p;
    line_start_ = p;
    ++line_;
  }

  /// The first row, quote-aware (RFC 4180: "" inside quotes is a quote; a quoted name may span lines).
  std::vector<RawField> read_raw_row() {
    std::vector<RawField> fields;
    const char* p = p_;
    while (true) {
      RawField field;
      while (p != end_ && is_space(*p)) ++p;
      field.line = line_;
      field.column = column_of(p);
      if (p != end_ && *p == '"') {
        field.quoted = true;
        ++p;
        while (true) {
          if (p == end_) fail(field.line, field.column, "unterminated quoted field");
          if (*p == '"') {
            if (p + 1 != end_ && p[1] == '"') {
              field.text.push_back('"');
              p += 2;
              continue;
            }
            ++p;
            break;
          }
          if (*p == '\n') {
            ++line_;
            line_start_ = p + 1;
          }
          field.text.push_back(*p++);
        }
        while (p != end_ && is_space(*p)) ++p;
        if (p != end_ && *p != options_.delimiter && !at_row_end(p)) {
          fail(line_, column_of(p), "unexpected character after a closing quote");
        }
      } else {
        const char* start = p;
        while (p != end_ && *p != options_.delimiter && *p != '\n' && !(*p == '\r' && at_row_end(p))) {
          if (*p == '"') fail(line_, column_of(p), "quote inside an unquoted field");
          if (*p == '\r') fail(line_, column_of(p), "carriage return not followed by a line feed");
          ++p;
        }
        const char* stop = p;
        while (stop != start && is_space(stop[-1])) --stop;
        field.text.assign(start, stop);
      }
      fields.push_back(std::move(field));
      if (p != end_ && *p == options_.delimiter) {
        ++p;
        continue;
      }
      next_line(p);
      return fields;
    }
  }

  std::vector<std::string> header_names(const std::vector<RawField>& fields) const {
    std::vector<std::string> names;
    names.reserve(fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c) {
      std::string name = fields[c].text.empty() && !fields[c].quoted ? std::to_string(c) : fields[c].text;
      for (std::size_t k = 0; k < names.size(); ++k) {
        if (names[k] == name) {
          fail(fields[c].line, fields[c].column,
               "duplicate column name " + quote_for_message(name) + " (also column " + std::to_string(k) + ")");
        }
      }
      names.push_back(std::move(name));
    }
    return names;
  }

  /// "field 2 (column "b")" with a header, "field 2" without (fields count from 1 like lines and columns).
  static std::string field_name(std::size_t c, const CsvTable& table) {
    std::string out = "field " + std::to_string(c + 1);
    if (table.has_header) out += " (column " + quote_for_message(table.names[c]) + ")";
    return out;
  }

  [[noreturn]] void fail_field(std::size_t line, std::size_t column, std::size_t c, const CsvTable& table,
                               std::string_view text, number_status status) const {
    const std::string where = field_name(c, table);
    if (text.empty()) fail(line, column, "empty " + where + "; every data field must be a number");
    if (status == number_status::overflow) {
      fail(line, column, where + " = " + quote_for_message(text) + ": out of the range of double");
    }
    fail(line, column, where + " = " + quote_for_message(text) + ": not a number");
  }

  void check_finite(double value, std::size_t line, std::size_t column, std::size_t c, const CsvTable& table,
                    std::string_view text) const {
    if (!options_.allow_non_finite && !std::isfinite(value)) {
      fail(line, column,
           field_name(c, table) + " = " + quote_for_message(text) +
               ": NaN and infinite values are rejected (allow them with allow_non_finite)");
    }
  }

  double number_from_raw(const RawField& field, std::size_t c, const CsvTable& table) const {
    double value = 0;
    const char* stop = nullptr;
    const char* last = field.text.data() + field.text.size();
    const number_status status = scan_number(field.text.data(), last, value, stop);
    if (field.text.empty() || status != number_status::ok || stop != last) {
      fail_field(field.line, field.column, c, table, field.text,
                 status == number_status::ok ? number_status::not_a_number : status);
    }
    check_finite(value, field.line, field.column, c, table, field.text);
    return value;
  }

  /// Extent of the (unquoted) field starting at p, for messages.
  [[nodiscard]] std::string_view field_text(const char* p) const noexcept {
    const char* stop = p;
    while (stop != end_ && *stop != options_.delimiter && *stop != '\n' && *stop != '\r') ++stop;
    while (stop != p && is_space(stop[-1])) --stop;
    return {p, static_cast<std::size_t>(stop - p)};
  }

  /// Clinger's fast path pays off for short decimals; on full-precision text (17 significant digits) it
  /// always misses and the wasted scan costs almost as much as from_chars, so it pays only when it reads
  /// nearly every field: it is kept after the first `probe_fields` fields only if it read 90% of them.
  /// Either way the values are the same.
  static constexpr std::size_t probe_fields = 1024;
  number_status read_number(const char* p, double& value, const char*& stop) noexcept {
    if (probed_ < probe_fields) {
      ++probed_;
      const bool hit = fast_decimal(p, end_, value, stop);
      hits_ += hit ? 1 : 0;
      if (probed_ == probe_fields) use_fast_path_ = hits_ * 10 >= probe_fields * 9;
      if (hit) return number_status::ok;
    } else if (use_fast_path_ && fast_decimal(p, end_, value, stop)) {
      return number_status::ok;
    }
    return scan_number(p, end_, value, stop);
  }

  /// One data field at p_ (the fast path); leaves p_ on the delimiter or line break after it.
  double read_field(std::size_t c, const CsvTable& table) {
    const char* p = p_;
    while (p != end_ && is_space(*p)) ++p;
    if (p != end_ && *p == '"') return read_quoted_field(p, c, table);
    double value = 0;
    const char* stop = nullptr;
    const number_status status = read_number(p, value, stop);
    if (status == number_status::ok) {
      const char* q = stop;
      while (q != end_ && is_space(*q)) ++q;
      if (q == end_ || *q == options_.delimiter || *q == '\n' || (*q == '\r' && at_row_end(q))) {
        check_finite(value, line_, column_of(p), c, table, std::string_view(p, static_cast<std::size_t>(stop - p)));
        p_ = q;
        return value;
      }
      if (*q == '\r') fail(line_, column_of(q), "carriage return not followed by a line feed");
    }
    fail_field(line_, column_of(p), c, table, field_text(p),
               status == number_status::ok ? number_status::not_a_number : status);
  }

  /// A quoted data field: the text between the quotes must be a number (a data field never spans lines).
  double read_quoted_field(const char* p, std::size_t c, const CsvTable& table) {
    const char* open = p;
    const char* q = p + 1;
    while (q != end_ && *q != '"' && *q != '\n') ++q;
    if (q == end_ || *q != '"') fail(line_, column_of(open), "unterminated quoted field");
    RawField field{std::string(open + 1, q), true, line_, column_of(open)};
    const char* first = field.text.data();
    const char* last = first + field.text.size();
    while (first != last && is_space(*first)) ++first;
    while (last != first && is_space(last[-1])) --last;
    field.text = std::string(first, last);
    const double value = number_from_raw(field, c, table);
    ++q;
    while (q != end_ && is_space(*q)) ++q;
    if (q != end_ && *q != options_.delimiter && !at_row_end(q)) {
      fail(line_, column_of(q), "unexpected character after a closing quote");
    }
    p_ = q;
    return value;
  }

  [[noreturn]] void fail_too_many(const CsvTable& table) const {
    std::size_t fields = table.cols;
    const char* extra = p_ + 1;
    for (const char* p = p_; p != end_ && *p != '\n'; ++p) fields += *p == options_.delimiter ? 1 : 0;
    fail(line_, column_of(extra),
         "row has " + std::to_string(fields) + " fields, expected " + std::to_string(table.cols));
  }

  void read_data_rows(CsvTable& table) {
    const std::size_t cols = table.cols;
    bool reserved = false;
    std::size_t capacity = table.values.capacity();
    while (p_ != end_) {
      const char* row_start = p_;
      for (std::size_t c = 0; c < cols; ++c) {
        if (c == 0) {
          const char* q = p_;
          while (q != end_ && is_space(*q)) ++q;
          if (at_row_end(q)) {
            fail(line_, column_of(q),
                 cols == 1 ? "blank line; expected a number"
                           : "blank line; expected " + std::to_string(cols) + " fields");
          }
        }
        table.values.push_back(read_field(c, table));
        if (c + 1 < cols) {
          if (p_ != end_ && *p_ == options_.delimiter) {
            ++p_;
          } else {
            fail(line_, column_of(p_),
                 "row has " + std::to_string(c + 1) + (c == 0 ? " field" : " fields") + ", expected " +
                     std::to_string(cols));
          }
        }
      }
      if (p_ != end_ && *p_ == options_.delimiter) fail_too_many(table);
      next_line(p_);
      ++table.rows;
      if (!reserved) {
        // Estimate the row count from the first data row read here, so push_back rarely reallocates.
        reserved = true;
        const auto row_bytes = static_cast<std::size_t>(p_ - row_start);
        const auto remaining = static_cast<std::size_t>(end_ - p_);
        if (row_bytes > 0) {
          const std::size_t estimate = remaining / row_bytes + remaining / row_bytes / 8 + 2;
          table.values.reserve(table.values.size() + std::min(estimate * cols, remaining / 2 + cols));
        }
      }
      if (table.values.capacity() != capacity) {
        capacity = table.values.capacity();
        advise_huge_pages(table.values.data() + table.values.size(), (capacity - table.values.size()) * sizeof(double));
      }
    }
  }

  const char* end_;
  const char* p_;
  const char* line_start_;
  std::size_t line_ = 1;
  std::size_t probed_ = 0;
  std::size_t hits_ = 0;
  bool use_fast_path_ = true;
  CsvOptions options_;
  std::string_view source_;
  std::string_view function_;
};

}  // namespace detail

/// Parses CSV text (see docs/cli.md for the rules): an optional header row, then rows of numbers with the
/// same number of fields. `source` names the text in error messages. O(text.size()), one pass.
/// Throws csv_error ("SOURCE:LINE:COLUMN: problem") for an empty text, a header without data, a field that is
/// not a number, a ragged row, a NaN or infinite value (unless options.allow_non_finite), a duplicate column
/// name; cairn::invalid_input for a bad options.delimiter.
inline CsvTable parse_csv(std::string_view text, std::string_view source = "<string>", const CsvOptions& options = {}) {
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
    text.reserve(static_cast<std::size_t>(size));
    detail::advise_huge_pages(text.data(), text.capacity());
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
  return detail::CsvParser(text, name, options, "cairn::io::read_csv").parse();
}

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
  detail::check_column_index(*this, "cairn::io::CsvTable::column_values", c);
  std::vector<double> out(rows);
  for (std::size_t r = 0; r < rows; ++r) out[r] = values[r * cols + c];
  return out;
}

inline CsvTable::RowMajorMatrix CsvTable::columns(std::span<const std::size_t> selected) const {
  constexpr std::string_view function = "cairn::io::CsvTable::columns";
  if (selected.empty()) detail::throw_invalid(function, "selected", "must name at least one column");
  for (const std::size_t c : selected) detail::check_column_index(*this, function, c);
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

// ---------------------------------------------------------------------------------------------------------
// Writing

namespace detail {

inline constexpr std::size_t number_buffer_size = 32;

/// Shortest text that reads back as exactly `value`: integers (|v| < 2^53) without a decimal point or
/// exponent, other values in the shortest round-trip form of std::to_chars, "nan", "inf", "-inf", "-0".
inline char* format_number(char* out, double value) noexcept {
  if (std::isnan(value)) return std::copy_n("nan", 3, out);
  if (std::isinf(value)) return value > 0 ? std::copy_n("inf", 3, out) : std::copy_n("-inf", 4, out);
  constexpr double exact_integer_limit = 9007199254740992.0;  // 2^53
  if (value == std::trunc(value) && std::fabs(value) < exact_integer_limit) {
    if (value == 0 && std::signbit(value)) return std::copy_n("-0", 2, out);
    return std::to_chars(out, out + number_buffer_size, static_cast<std::int64_t>(value)).ptr;
  }
  return std::to_chars(out, out + number_buffer_size, value).ptr;
}

/// True when a name must be quoted: it holds the delimiter, a quote or a line break, has surrounding
/// spaces, is empty, or reads as a number (quoting keeps header detection working on the written file).
inline bool needs_quotes(std::string_view name, char delimiter) noexcept {
  if (name.empty() || name.front() == ' ' || name.front() == '\t' || name.back() == ' ' || name.back() == '\t') {
    return true;
  }
  for (const char ch : name) {
    if (ch == delimiter || ch == '"' || ch == '\n' || ch == '\r') return true;
  }
  double value = 0;
  const char* stop = nullptr;
  return scan_number(name.data(), name.data() + name.size(), value, stop) != number_status::not_a_number &&
         stop == name.data() + name.size();
}

}  // namespace detail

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
