// cairn datasets: generators of synthetic data for tests, benchmarks and training (scenes of objects, as in the
// evaluation of Mundhenk et al. 2004; routes through places, as in Ranganathan & Dellaert's landmark detection;
// ceiling-camera sequences of tracked key-points, as in Rituerto et al. 2016).
#pragma once

#include "cairn/datasets/ceiling_camera.hpp"
#include "cairn/datasets/routes.hpp"
#include "cairn/datasets/synthetic_scenes.hpp"
