// cairn I/O helpers shared by the tool and the examples: a strict numeric CSV reader and writer, an SVG
// plot writer, and output files that are replaced only when complete. Standard library (and Eigen for CsvTable::matrix)
// only.
#pragma once

#include "cairn/io/csv.hpp"
#include "cairn/io/output_file.hpp"
#include "cairn/io/svg_plot.hpp"
