// The umbrella header: every cairn module but the opt-in I/O (cairn/io.hpp).
#pragma once

#include "cairn/cluster.hpp"
#include "cairn/core.hpp"
#include "cairn/datasets.hpp"
#include "cairn/measure.hpp"
#include "cairn/reduce.hpp"
#include "cairn/reinforce.hpp"
#include "cairn/roc.hpp"
#include "cairn/sdm.hpp"
#include "cairn/surprise.hpp"
#include "cairn/vocab.hpp"
