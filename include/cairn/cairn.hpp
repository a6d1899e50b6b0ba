// The umbrella header: every cairn component.
#pragma once

#include "cairn/core.hpp"
