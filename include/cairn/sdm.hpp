// cairn sparse distributed memory: Kanerva's (1988) associative memory of N-bit words over M hard locations, used
// for view-sequence robot navigation as in Mendes, Crisóstomo & Coimbra (2008). See docs/sdm.md.
#pragma once

#include "cairn/sdm/arithmetic_memory.hpp"
#include "cairn/sdm/arithmetic_persistence.hpp"
#include "cairn/sdm/arithmetic_sequence.hpp"
#include "cairn/sdm/bits.hpp"
#include "cairn/sdm/encoders.hpp"
#include "cairn/sdm/memory.hpp"
#include "cairn/sdm/persistence.hpp"
#include "cairn/sdm/sequence.hpp"
#include "cairn/sdm/theory.hpp"
