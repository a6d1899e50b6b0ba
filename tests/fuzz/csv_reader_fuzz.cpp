// Fuzz target: cairn::io::parse_csv on any text, with the options chosen by the first byte (delimiter, header
// mode, allow_non_finite). Property: a csv_error (or, for a delimiter the reader refuses, cairn::invalid_input),
// or a table that is consistent and survives write_csv and a second parse bit for bit.
#include <cairn/io/csv.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"

namespace {

constexpr char delimiters[] = {',', ';', '\t', '|', ' ', ':'};

bool same_value(double a, double b) {
  return std::isnan(a) ? std::isnan(b) : std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// A delimiter the reader accepts (the rule of CsvParser::check_delimiter).
bool valid_delimiter(char d) {
  return !(d == '"' || d == '\n' || d == '\r' || d == '\0' || d == '+' || d == '-' || d == '.' ||
           (d >= '0' && d <= '9') || (d >= 'a' && d <= 'z') || (d >= 'A' && d <= 'Z'));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cairn::io;
  cairn_fuzz::Input in(data, size);
  const std::uint8_t choice = in.byte();
  CsvOptions options;
  const unsigned d = choice & 7u;
  options.delimiter = d < 6 ? delimiters[d] : static_cast<char>(in.byte());
  const unsigned header = (choice >> 3) & 3u;
  options.header = header == 1 ? CsvHeader::present : header == 2 ? CsvHeader::absent : CsvHeader::detect;
  options.allow_non_finite = (choice & 0x20u) != 0;
  const std::string text = in.rest();

  CsvTable table;
  bool parsed = false;
  if (valid_delimiter(options.delimiter)) {
    parsed = cairn_fuzz::documented<csv_error>([&] { table = parse_csv(text, "fuzz.csv", options); });
  } else {
    // A refused delimiter is an invalid_input that is not a csv_error (it is not a problem of the text).
    try {
      (void)parse_csv(text, "fuzz.csv", options);
      cairn_fuzz::fail("a refused delimiter was accepted");
    } catch (const csv_error& e) {
      cairn_fuzz::fail("a refused delimiter gave a csv_error", e.what());
    } catch (const cairn::invalid_input&) {
    }
    return 0;
  }
  if (!parsed) return 0;

  cairn_fuzz::check(table.rows >= 1 && table.cols >= 1, "an empty table was returned");
  cairn_fuzz::check(table.values.size() == table.rows * table.cols, "values.size() != rows * cols");
  cairn_fuzz::check(table.names.size() == table.cols, "names.size() != cols");
  if (!options.allow_non_finite) {
    for (const double v : table.values) cairn_fuzz::check(std::isfinite(v), "a non-finite value was accepted");
  }
  if (options.header == CsvHeader::present) cairn_fuzz::check(table.has_header, "forced header missing");
  if (options.header == CsvHeader::absent) cairn_fuzz::check(!table.has_header, "forbidden header read");

  // The round trip: what write_csv writes reads back as the same names and the same bits.
  std::ostringstream out;
  if (!cairn_fuzz::documented([&] { write_csv(out, table, options.delimiter); })) {
    cairn_fuzz::fail("write_csv refused a table the reader returned");
  }
  CsvOptions again_options = options;
  again_options.header = CsvHeader::present;
  again_options.allow_non_finite = true;
  CsvTable again;
  try {
    again = parse_csv(out.str(), "again.csv", again_options);
  } catch (const std::exception& e) {
    cairn_fuzz::fail("write_csv wrote a file the reader refuses", e.what());
  }
  cairn_fuzz::check(again.names == table.names, "round trip changed the names");
  cairn_fuzz::check(again.rows == table.rows && again.cols == table.cols, "round trip changed the shape");
  for (std::size_t i = 0; i < table.values.size(); ++i) {
    cairn_fuzz::check(same_value(again.values[i], table.values[i]), "round trip changed a value");
  }
  return 0;
}
