// A strict numeric CSV reader (optional header row, every data field a number, errors located as
// FILE:LINE:COLUMN) and a full-precision CSV writer, shared by the `cairn` tool and the examples.
// One pass over a buffer with std::from_chars; header-only, standard library and Eigen only.
// Parts: cairn/io/csv_table.hpp (csv_error, CsvOptions, CsvTable), cairn/io/csv_reader.hpp (parse_csv, read_csv),
// cairn/io/csv_writer.hpp (CsvWriter, write_csv, write_csv_columns); internals in cairn/io/detail/csv_*.hpp.
#pragma once

#include "cairn/io/csv_reader.hpp"
#include "cairn/io/csv_table.hpp"
#include "cairn/io/csv_writer.hpp"
