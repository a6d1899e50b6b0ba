// cairn ROC/AUC tools: curves, areas, uncertainty, thresholds, zones (seed 001 part a), contingency tables and
// normalized entropy (seed 003 eq. 11). See docs/roc.md.
#pragma once

#include "cairn/roc/area.hpp"
#include "cairn/roc/bootstrap.hpp"
#include "cairn/roc/contingency.hpp"
#include "cairn/roc/curve.hpp"
#include "cairn/roc/input.hpp"
#include "cairn/roc/threshold.hpp"
#include "cairn/roc/uncertainty.hpp"
#include "cairn/roc/zones.hpp"
