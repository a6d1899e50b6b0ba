// cairn measures: contingency tables, pair counting (Rand, adjusted Rand), normalized entropy, segmentation
// outcomes. Used by the clusterers, the ROC tools and every component that scores a labelling.
#pragma once

#include "cairn/measure/contingency.hpp"
#include "cairn/measure/entropy.hpp"
#include "cairn/measure/pair_counting.hpp"
#include "cairn/measure/segmentation.hpp"
