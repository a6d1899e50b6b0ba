// Which instruction set the SIMD kernels use, chosen at run time. The kernels are compiled once per instruction
// set, each copy in its own namespace (cairn::detail::avx512, avx2, sse2, neon, scalar) under a compiler target
// attribute, so a build without -march still has the AVX-512 copy; the first call into a kernel picks the widest
// copy this CPU runs (or the one the environment variable CAIRN_KERNEL_ISA names), once per process.
// The target attributes and the CPU check (__builtin_cpu_supports) are GCC and Clang extensions: other compilers
// get the copies their compile-time flags allow (SSE2 on x86-64) and the scalar one.
#pragma once

#include <array>
#include <atomic>
#include <cstdlib>
#include <string>
#include <string_view>

#include "cairn/core/error.hpp"

// ---- the copies compiled in this build ----------------------------------------------------------------
// CAIRN_DENSITY_SCALAR_KERNELS: only the portable scalar copy (to test a build without any SIMD code).
#if defined(CAIRN_DENSITY_SCALAR_KERNELS)
#elif (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define CAIRN_DETAIL_KERNEL_AVX512 1
#define CAIRN_DETAIL_KERNEL_AVX2 1
#if defined(__SSE2__)
#define CAIRN_DETAIL_KERNEL_SSE2 1
#endif
#elif defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2) || defined(__SSE2__)
#define CAIRN_DETAIL_KERNEL_SSE2 1
#elif defined(__ARM_NEON) && defined(__aarch64__)
#define CAIRN_DETAIL_KERNEL_NEON 1
#endif

// A copy whose features the build's own flags already enable (e.g. -march=native on an AVX-512 machine) is compiled
// without the attribute, exactly as the rest of the build.
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__) && defined(__AVX512DQ__) && \
    defined(__AVX2__) && defined(__FMA__) && defined(__BMI__) && defined(__BMI2__) && defined(__POPCNT__)
#define CAIRN_DETAIL_AVX512_IN_BASELINE 1
#endif
#if defined(__AVX2__) && defined(__FMA__) && defined(__BMI__) && defined(__BMI2__) && defined(__POPCNT__)
#define CAIRN_DETAIL_AVX2_IN_BASELINE 1
#endif

// Target strings (features the copy may use; the CPU check tests each of them).
#define CAIRN_DETAIL_TARGET_AVX512 "avx512f,avx512vl,avx512bw,avx512dq,avx2,avx,fma,bmi,bmi2,popcnt"
#define CAIRN_DETAIL_TARGET_AVX2 "avx2,avx,fma,bmi,bmi2,popcnt"

// CAIRN_DETAIL_TARGET_PUSH(features) … CAIRN_DETAIL_TARGET_POP: every function defined in between is compiled
// for `features`. Clang does not apply the attribute to lambdas: kernel code writes CAIRN_KERNEL_LAMBDA after a
// lambda's parameter list (empty for GCC, where the pragma covers lambdas).
#define CAIRN_DETAIL_PRAGMA(x) _Pragma(#x)
#if defined(__clang__)
#define CAIRN_DETAIL_TARGET_PUSH(features) \
  CAIRN_DETAIL_PRAGMA(clang attribute push(__attribute__((target(features))), apply_to = function))
#define CAIRN_DETAIL_TARGET_POP CAIRN_DETAIL_PRAGMA(clang attribute pop)
#define CAIRN_DETAIL_LAMBDA_TARGET(features) __attribute__((target(features)))
#elif defined(__GNUC__)
#define CAIRN_DETAIL_TARGET_PUSH(features) \
  CAIRN_DETAIL_PRAGMA(GCC push_options) CAIRN_DETAIL_PRAGMA(GCC target(features))
#define CAIRN_DETAIL_TARGET_POP CAIRN_DETAIL_PRAGMA(GCC pop_options)
#define CAIRN_DETAIL_LAMBDA_TARGET(features)
#else
#define CAIRN_DETAIL_TARGET_PUSH(features)
#define CAIRN_DETAIL_TARGET_POP
#define CAIRN_DETAIL_LAMBDA_TARGET(features)
#endif

// CAIRN_DETAIL_KERNEL_DISPATCH(isa, call): `return <isa>::call;` for the copy `isa` names (the scalar one for a
// copy this build does not have), e.g. CAIRN_DETAIL_KERNEL_DISPATCH(isa, kernel<T>(x, y)) in cairn::detail.
#define CAIRN_DETAIL_KERNEL_CASE(isa, ...) \
  case ::cairn::detail::kernel_isa::isa:   \
    return ::cairn::detail::isa::__VA_ARGS__;
#if defined(CAIRN_DETAIL_KERNEL_AVX512)
#define CAIRN_DETAIL_KERNEL_CASE_AVX512(...) CAIRN_DETAIL_KERNEL_CASE(avx512, __VA_ARGS__)
#else
#define CAIRN_DETAIL_KERNEL_CASE_AVX512(...)
#endif
#if defined(CAIRN_DETAIL_KERNEL_AVX2)
#define CAIRN_DETAIL_KERNEL_CASE_AVX2(...) CAIRN_DETAIL_KERNEL_CASE(avx2, __VA_ARGS__)
#else
#define CAIRN_DETAIL_KERNEL_CASE_AVX2(...)
#endif
#if defined(CAIRN_DETAIL_KERNEL_SSE2)
#define CAIRN_DETAIL_KERNEL_CASE_SSE2(...) CAIRN_DETAIL_KERNEL_CASE(sse2, __VA_ARGS__)
#else
#define CAIRN_DETAIL_KERNEL_CASE_SSE2(...)
#endif
#if defined(CAIRN_DETAIL_KERNEL_NEON)
#define CAIRN_DETAIL_KERNEL_CASE_NEON(...) CAIRN_DETAIL_KERNEL_CASE(neon, __VA_ARGS__)
#else
#define CAIRN_DETAIL_KERNEL_CASE_NEON(...)
#endif
#define CAIRN_DETAIL_KERNEL_DISPATCH(isa, ...)     \
  switch (isa) {                                   \
    CAIRN_DETAIL_KERNEL_CASE_AVX512(__VA_ARGS__)   \
    CAIRN_DETAIL_KERNEL_CASE_AVX2(__VA_ARGS__)     \
    CAIRN_DETAIL_KERNEL_CASE_SSE2(__VA_ARGS__)     \
    CAIRN_DETAIL_KERNEL_CASE_NEON(__VA_ARGS__)     \
    default:                                       \
      return ::cairn::detail::scalar::__VA_ARGS__; \
  }

namespace cairn::detail {

/// The instruction sets the kernels have a copy for, narrowest first.
enum class kernel_isa : int { scalar, sse2, neon, avx2, avx512 };

inline constexpr std::array<kernel_isa, 5> all_kernel_isas{kernel_isa::avx512, kernel_isa::avx2, kernel_isa::neon,
                                                           kernel_isa::sse2, kernel_isa::scalar};  // widest first

/// The name used by CAIRN_KERNEL_ISA and in messages: "scalar", "sse2", "neon", "avx2" (AVX2 with FMA), "avx512".
constexpr std::string_view kernel_isa_name(kernel_isa isa) noexcept {
  switch (isa) {
    case kernel_isa::scalar:
      return "scalar";
    case kernel_isa::sse2:
      return "sse2";
    case kernel_isa::neon:
      return "neon";
    case kernel_isa::avx2:
      return "avx2";
    case kernel_isa::avx512:
      return "avx512";
  }
  return "unknown";
}

/// Whether this build has a copy of the kernels for `isa`.
constexpr bool kernel_isa_compiled(kernel_isa isa) noexcept {
  switch (isa) {
    case kernel_isa::scalar:
      return true;
#if defined(CAIRN_DETAIL_KERNEL_SSE2)
    case kernel_isa::sse2:
      return true;
#endif
#if defined(CAIRN_DETAIL_KERNEL_NEON)
    case kernel_isa::neon:
      return true;
#endif
#if defined(CAIRN_DETAIL_KERNEL_AVX2)
    case kernel_isa::avx2:
      return true;
#endif
#if defined(CAIRN_DETAIL_KERNEL_AVX512)
    case kernel_isa::avx512:
      return true;
#endif
    default:
      return false;
  }
}

/// Whether this build has a copy for `isa` and this CPU (and operating system) can run it.
inline bool kernel_isa_supported(kernel_isa isa) noexcept {
  if (!kernel_isa_compiled(isa)) return false;
#if defined(CAIRN_DETAIL_KERNEL_AVX2) || defined(CAIRN_DETAIL_KERNEL_AVX512)
  if (isa == kernel_isa::avx2 || isa == kernel_isa::avx512) {
    __builtin_cpu_init();  // in case this runs before the constructors that initialise the CPU model
    const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx") &&
                      __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                      __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
    if (isa == kernel_isa::avx2) return avx2;
    return avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  }
#endif
  return true;  // scalar, and SSE2 / NEON: part of the compile-time baseline
}

/// The widest copy this CPU runs.
inline kernel_isa best_kernel_isa() noexcept {
  for (const kernel_isa isa : all_kernel_isas) {
    if (kernel_isa_supported(isa)) return isa;
  }
  return kernel_isa::scalar;
}

/// The copy named `name` ("avx512", "avx2", "sse2", "neon", "scalar"); throws cairn::invalid_input for any other.
inline kernel_isa parse_kernel_isa(std::string_view function, std::string_view argument, std::string_view name) {
  for (const kernel_isa isa : all_kernel_isas) {
    if (name == kernel_isa_name(isa)) return isa;
  }
  throw_invalid(function, argument, std::string(name), "must be one of avx512, avx2, neon, sse2, scalar");
}

/// Throws cairn::invalid_input unless this build has a copy for `isa` and the CPU runs it.
inline void require_kernel_isa_supported(std::string_view function, std::string_view argument, kernel_isa isa) {
  if (!kernel_isa_supported(isa)) {
    throw_invalid(function, argument, std::string(kernel_isa_name(isa)),
                  kernel_isa_compiled(isa) ? "this CPU does not support it" : "this build has no kernels for it");
  }
}

/// The process-wide choice: initialised on first use from CAIRN_KERNEL_ISA if set, else best_kernel_isa().
/// Throws cairn::invalid_input (on every call) when CAIRN_KERNEL_ISA names an unknown or unsupported copy.
inline std::atomic<kernel_isa>& kernel_isa_state() {
  static std::atomic<kernel_isa> state{[] {
    const char* requested = std::getenv("CAIRN_KERNEL_ISA");  // NOLINT(concurrency-mt-unsafe): read once
    if (requested == nullptr || *requested == '\0') return best_kernel_isa();
    const kernel_isa isa = parse_kernel_isa("cairn kernel selection", "environment CAIRN_KERNEL_ISA", requested);
    require_kernel_isa_supported("cairn kernel selection", "environment CAIRN_KERNEL_ISA", isa);
    return isa;
  }()};
  return state;
}

/// The copy the kernels use now. Thread-safe; each density tree reads it once, at the start of its build.
inline kernel_isa active_kernel_isa() { return kernel_isa_state().load(std::memory_order_relaxed); }

/// Makes every later kernel call in the process use `isa` (tests use it to run each copy). Thread-safe, but a
/// computation already running keeps the copy it started with. Throws cairn::invalid_input when the build has
/// no copy for `isa` or this CPU cannot run it.
inline void set_kernel_isa(kernel_isa isa) {
  require_kernel_isa_supported("cairn::detail::set_kernel_isa", "isa", isa);
  kernel_isa_state().store(isa, std::memory_order_relaxed);
}

}  // namespace cairn::detail
