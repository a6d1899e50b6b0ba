// cairn I/O helpers shared by the tool and the examples: a strict numeric CSV reader and writer, and an SVG
// plot writer. Standard library (and Eigen for CsvTable::matrix) only.
#pragma once

#include "cairn/io/csv.hpp"
#include "cairn/io/svg_plot.hpp"
