// cairn ROC/AUC tools: curves, areas, uncertainty, thresholds and zones (the obstacle-detection evaluation of
// Bonin-Font, Ortiz & Oliver 2010, "A visual navigation strategy based on inverse perspective transformation").
// Contingency tables and entropy are in cairn/measure.hpp. See docs/roc.md.
#pragma once

#include "cairn/roc/area.hpp"
#include "cairn/roc/bootstrap.hpp"
#include "cairn/roc/curve.hpp"
#include "cairn/roc/input.hpp"
#include "cairn/roc/summary.hpp"
#include "cairn/roc/threshold.hpp"
#include "cairn/roc/uncertainty.hpp"
#include "cairn/roc/zones.hpp"
