// The umbrella header: every cairn component.
#pragma once

#include "cairn/cluster.hpp"
#include "cairn/core.hpp"
#include "cairn/io.hpp"
#include "cairn/roc.hpp"
