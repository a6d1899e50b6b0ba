// cairn core: feature-type concepts and adaptors, metrics, seeded randomness, errors and validation, a
// deterministic parallel-for, and the shared mathematics (core/math). Every other module builds on these.
#pragma once

#include "cairn/core/error.hpp"
#include "cairn/core/limits.hpp"
#include "cairn/core/math/normal.hpp"
#include "cairn/core/math/quantile.hpp"
#include "cairn/core/math/special.hpp"
#include "cairn/core/math/sum.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/optimize/nelder_mead.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point.hpp"
#include "cairn/core/point_set.hpp"
#include "cairn/core/random.hpp"
#include "cairn/core/values.hpp"
#include "cairn/version.hpp"
