// Helpers shared by the rows of docs/reliability.md (tests/reliability/*_rows_test.cpp): what an expression does,
// as one string a row can compare exactly.
#pragma once

#include <exception>
#include <string>
#include <typeinfo>

#include <cairn/core/error.hpp>
#include <cairn/core/limits.hpp>

namespace cairn::testing {

/// "invalid_input: <message>", "limit_exceeded: <message>", "no exception", or, for any other exception, its
/// type and message ("other exception (std::bad_alloc): ...") so that a row documents an undocumented throw
/// instead of crashing the test.
template <class F>
std::string outcome(F&& f) {
  try {
    f();
  } catch (const cairn::limit_exceeded& e) {
    return std::string("limit_exceeded: ") + e.what();
  } catch (const cairn::invalid_input& e) {
    return std::string("invalid_input: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("other exception (") + typeid(e).name() + "): " + e.what();
  }
  return "no exception";
}

/// Sets the memory limit for one row and restores the default when the row ends.
struct MemoryLimit {
  explicit MemoryLimit(std::size_t bytes) { cairn::set_memory_limit(bytes); }
  ~MemoryLimit() { cairn::set_memory_limit(0); }
  MemoryLimit(const MemoryLimit&) = delete;
  MemoryLimit& operator=(const MemoryLimit&) = delete;
};

}  // namespace cairn::testing
