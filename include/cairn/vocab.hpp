// cairn vocab: the enhanced visual vocabulary of Rituerto et al. (2016) — tracked key-point sets, the
// altitude-aware set distance, classes of sets, per-class words, assignment of new features to words.
#pragma once

#include "cairn/vocab/altitude.hpp"
#include "cairn/vocab/assignment.hpp"
#include "cairn/vocab/classes.hpp"
#include "cairn/vocab/distance.hpp"
#include "cairn/vocab/features.hpp"
#include "cairn/vocab/measures.hpp"
#include "cairn/vocab/persistence.hpp"
#include "cairn/vocab/vocabulary.hpp"
