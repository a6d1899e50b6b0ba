// Test helper: the message of the cairn::invalid_input an expression throws, to compare with the exact text.
#pragma once

#include <string>

#include <cairn/core/error.hpp>

namespace cairn::testing {

/// e.what() of the cairn::invalid_input that f() throws, or "no exception" when it returns normally (another
/// exception type propagates, so the test fails on it).
template <class F>
std::string invalid_input_message(F&& f) {
  try {
    f();
  } catch (const cairn::invalid_input& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace cairn::testing
