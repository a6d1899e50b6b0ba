// Internal: the CSV parser behind parse_csv and read_csv, one pass over a buffer. The first row goes through a
// general, quote-aware path (it may be a header); data rows through a fast path that reads a number at each field
// start and looks at the field's extent only when something is wrong.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cairn/core/detail/huge_pages.hpp"
#include "cairn/io/csv_table.hpp"
#include "cairn/io/detail/csv_number.hpp"
#include "cairn/io/detail/csv_text.hpp"
#include "cairn/io/detail/errors.hpp"

namespace cairn::io::detail {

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
    // A second mark (files joined together, or encoded twice) would otherwise start the first name with U+FEFF.
    if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) {
      fail(1, 1, "a second UTF-8 byte-order mark; the file's encoding is broken (joined files?)");
    }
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
      resolve_kinds(table);
      if (options_.on_header) options_.on_header(table);
      if (p_ == end_) fail(line_, 1, "header row but no data rows");
    } else {
      for (std::size_t c = 0; c < table.cols; ++c) table.names.push_back(std::to_string(c));
      resolve_kinds(table);
      if (options_.on_header) options_.on_header(table);
      for (std::size_t c = 0; c < first.size(); ++c) {
        switch (table.kind(c)) {
          case CsvColumnKind::number:
            table.values.push_back(number_from_raw(first[c], c, table));
            break;
          case CsvColumnKind::text:
            table.values.push_back(std::nan(""));
            table.text[c].push_back(first[c].text);
            break;
          case CsvColumnKind::skipped:
            table.values.push_back(std::nan(""));
            break;
        }
      }
      table.rows = 1;
    }
    if (table.kinds.empty()) {
      read_data_rows(table);
    } else {
      read_selected_rows(table);
    }
    return table;
  }

 private:
  static bool is_number(const std::string& text) noexcept {
    double value = 0;
    const char* stop = nullptr;
    const char* last = text.data() + text.size();
    return scan_number(text.data(), last, value, stop) != number_status::not_a_number && stop == last;
  }

  /// The index of `name` (a header name, else a 0-based number below cols), or cols when it names no column.
  static std::size_t find_column(const CsvTable& table, const std::string& name) {
    for (std::size_t c = 0; c < table.names.size(); ++c) {
      if (table.names[c] == name) return c;
    }
    if (name.empty() || !std::all_of(name.begin(), name.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
      return table.cols;
    }
    std::size_t c = 0;
    for (const char ch : name) {
      c = c * 10 + static_cast<std::size_t>(ch - '0');
      if (c >= table.cols) return table.cols;
    }
    return c;
  }

  /// table.kinds and table.text from options_.used_columns / skipped_columns / text_columns (nothing when all
  /// three are empty: every column is numbers, the fast path).
  void resolve_kinds(CsvTable& table) const {
    if (options_.used_columns.empty() && options_.skipped_columns.empty() && options_.text_columns.empty()) return;
    const CsvColumnKind unnamed = options_.used_columns.empty() ? CsvColumnKind::number : CsvColumnKind::skipped;
    table.kinds.assign(table.cols, unnamed);
    for (const auto& name : options_.used_columns) {
      const std::size_t c = find_column(table, name);
      if (c < table.cols) table.kinds[c] = CsvColumnKind::number;
    }
    for (const auto& name : options_.skipped_columns) {
      const std::size_t c = find_column(table, name);
      if (c < table.cols) table.kinds[c] = CsvColumnKind::skipped;
    }
    for (const auto& name : options_.text_columns) {
      const std::size_t c = find_column(table, name);
      if (c < table.cols) table.kinds[c] = CsvColumnKind::text;
    }
    table.text.assign(table.cols, {});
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
        cairn::detail::advise_huge_pages(table.values.data() + table.values.size(),
                                         (capacity - table.values.size()) * sizeof(double));
      }
    }
  }

  /// A text or skipped field at p_: quoted (closed on its line, "" is a quote) or up to the delimiter or the row
  /// end, spaces around it trimmed. Leaves p_ on the delimiter or line break after it; appends the text to `out`
  /// when given.
  void read_text_field(std::string* out) {
    const char* p = p_;
    while (p != end_ && is_space(*p)) ++p;
    if (p != end_ && *p == '"') {
      const char* open = p;
      ++p;
      std::string text;
      while (true) {
        if (p == end_ || *p == '\n') fail(line_, column_of(open), "unterminated quoted field");
        if (*p == '"') {
          if (p + 1 != end_ && p[1] == '"') {
            text.push_back('"');
            p += 2;
            continue;
          }
          ++p;
          break;
        }
        text.push_back(*p++);
      }
      while (p != end_ && is_space(*p)) ++p;
      if (p != end_ && *p != options_.delimiter && !at_row_end(p)) {
        fail(line_, column_of(p), "unexpected character after a closing quote");
      }
      if (out != nullptr) *out = std::move(text);
      p_ = p;
      return;
    }
    const char* start = p;
    while (p != end_ && *p != options_.delimiter && *p != '\n' && !(*p == '\r' && at_row_end(p))) ++p;
    const char* stop = p;
    while (stop != start && is_space(stop[-1])) --stop;
    if (out != nullptr) out->assign(start, stop);
    p_ = p;
  }

  /// The data rows when some columns are text or skipped (CsvOptions::used_columns and friends): each field by
  /// its column's kind, the same row checks as read_data_rows.
  void read_selected_rows(CsvTable& table) {
    const std::size_t cols = table.cols;
    std::string text;
    while (p_ != end_) {
      {
        const char* q = p_;
        while (q != end_ && is_space(*q)) ++q;
        if (at_row_end(q)) {
          fail(line_, column_of(q),
               cols == 1 ? "blank line; expected a field" : "blank line; expected " + std::to_string(cols) + " fields");
        }
      }
      for (std::size_t c = 0; c < cols; ++c) {
        switch (table.kinds[c]) {
          case CsvColumnKind::number:
            table.values.push_back(read_field(c, table));
            break;
          case CsvColumnKind::text:
            read_text_field(&text);
            table.values.push_back(std::nan(""));
            table.text[c].push_back(std::move(text));
            text.clear();
            break;
          case CsvColumnKind::skipped:
            read_text_field(nullptr);
            table.values.push_back(std::nan(""));
            break;
        }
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

}  // namespace cairn::io::detail
