// Internal: CSV text helpers shared by the reader and the writer: quoting a field for an error message, listing
// column names, and whether a header name must be quoted when written.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cairn/io/detail/csv_number.hpp"

namespace cairn::io::detail {

/// `"text"` for a message: at most 40 bytes shown, control bytes escaped (\t \n \r \0, others \xNN) so that a
/// field never reaches a terminal raw nor cuts a C-string message at a NUL.
inline std::string quote_for_message(std::string_view text) {
  constexpr std::size_t max_shown = 40;
  constexpr char hex[] = "0123456789abcdef";
  std::string out = "\"";
  for (const char ch : text.substr(0, max_shown)) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\t') {
      out.append("\\t");
    } else if (ch == '\n') {
      out.append("\\n");
    } else if (ch == '\r') {
      out.append("\\r");
    } else if (ch == '\0') {
      out.append("\\0");
    } else if (byte < 0x20 || byte == 0x7f) {
      out.append("\\x").push_back(hex[byte >> 4]);
      out.push_back(hex[byte & 0xf]);
    } else {
      out.push_back(ch);
    }
  }
  if (text.size() > max_shown) out.append("...");
  return out.append("\"");
}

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

/// True when a name must be quoted: it holds the delimiter, a quote or a line break, has surrounding
/// spaces, is empty, starts with U+FEFF (which the reader would skip as a byte-order mark at the start of a file),
/// or reads as a number (quoting keeps header detection working on the written file).
inline bool needs_quotes(std::string_view name, char delimiter) noexcept {
  if (name.empty() || name.front() == ' ' || name.front() == '\t' || name.back() == ' ' || name.back() == '\t' ||
      name.starts_with("\xEF\xBB\xBF")) {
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

}  // namespace cairn::io::detail
