// Errors and input validation shared by every cairn component.
// One exception family: cairn::invalid_input derives from std::invalid_argument, and its message
// names the function, the argument and the offending value ("cairn::auc: scores[3] = nan: must be finite").
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace cairn {

/// Thrown for bad input at any public entry point. `function()` and `argument()` say where.
class invalid_input : public std::invalid_argument {
 public:
  invalid_input(std::string function, std::string argument, const std::string& message)
      : std::invalid_argument(message), function_(std::move(function)), argument_(std::move(argument)) {}
  [[nodiscard]] const std::string& function() const noexcept { return function_; }
  [[nodiscard]] const std::string& argument() const noexcept { return argument_; }

 private:
  std::string function_;
  std::string argument_;
};

namespace detail {

/// Formats a value for an error message: full precision for floating point, "nan"/"inf" spelled out.
template <class T>
std::string format_value(const T& value) {
  std::ostringstream out;
  if constexpr (std::is_floating_point_v<T>) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    out.precision(std::numeric_limits<T>::max_digits10);
    out << value;
  } else if constexpr (std::is_same_v<T, bool>) {
    out << (value ? "true" : "false");
  } else if constexpr (std::is_integral_v<T> && sizeof(T) == 1) {
    out << static_cast<int>(value);
  } else {
    out << value;
  }
  return out.str();
}

}  // namespace detail

/// Throws invalid_input with the message "<function>: <argument> = <value>: <problem>", the value formatted
/// as in every cairn message (floating point at full precision, "nan" and "inf" spelled out). For code that
/// validates its own input in cairn's style (the `cairn` tool does).
template <class T>
[[noreturn]] void throw_invalid_input(std::string_view function, std::string_view argument, const T& value,
                                      std::string_view problem) {
  std::string message;
  message.append(function).append(": ").append(argument).append(" = ").append(detail::format_value(value));
  message.append(": ").append(problem);
  throw invalid_input(std::string(function), std::string(argument), message);
}

/// Throws invalid_input with the message "<function>: <argument>: <problem>" (no single value to quote).
[[noreturn]] inline void throw_invalid_input(std::string_view function, std::string_view argument,
                                             std::string_view problem) {
  std::string message;
  message.append(function).append(": ").append(argument).append(": ").append(problem);
  throw invalid_input(std::string(function), std::string(argument), message);
}

namespace detail {

template <class T>
[[noreturn]] void throw_invalid(std::string_view function, std::string_view argument, const T& value,
                                std::string_view problem) {
  throw_invalid_input(function, argument, value, problem);
}

[[noreturn]] inline void throw_invalid(std::string_view function, std::string_view argument, std::string_view problem) {
  throw_invalid_input(function, argument, problem);
}

/// Throws unless `condition` holds.
template <class T>
void require(bool condition, std::string_view function, std::string_view argument, const T& value,
             std::string_view problem) {
  if (!condition) throw_invalid(function, argument, value, problem);
}

/// Throws unless the container size is non-zero.
inline void require_non_empty(std::string_view function, std::string_view argument, std::size_t size) {
  if (size == 0) throw_invalid(function, argument, "must not be empty");
}

/// Throws unless two sizes agree: "f: labels.size() = 3: must equal scores.size() = 4".
inline void require_same_size(std::string_view function, std::string_view argument, std::size_t size,
                              std::string_view reference_argument, std::size_t reference_size) {
  if (size != reference_size) {
    std::string argument_size = std::string(argument) + ".size()";
    std::string problem =
        "must equal " + std::string(reference_argument) + ".size() = " + std::to_string(reference_size);
    throw_invalid(function, argument_size, size, problem);
  }
}

/// Throws unless the scalar is finite.
template <class T>
void require_finite(std::string_view function, std::string_view argument, T value) {
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) throw_invalid(function, argument, value, "must be finite");
  }
}

/// Throws unless every element of the indexed sequence is finite, naming the first bad index.
template <class Sequence>
void require_all_finite(std::string_view function, std::string_view argument, const Sequence& values,
                        std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    const auto v = values[i];
    if constexpr (std::is_floating_point_v<std::remove_cvref_t<decltype(v)>>) {
      if (!std::isfinite(v)) {
        throw_invalid(function, std::string(argument) + "[" + std::to_string(i) + "]", v, "must be finite");
      }
    }
  }
}

}  // namespace detail
}  // namespace cairn
