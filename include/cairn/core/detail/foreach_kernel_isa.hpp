// Includes the header named by CAIRN_KERNEL_BODY once for every instruction set this build has kernels for
// (kernel_isa.hpp), with CAIRN_KERNEL_NS naming the copy's namespace (avx512, avx2, sse2, neon, scalar: the body
// opens cairn::detail::CAIRN_KERNEL_NS, whose `simd` is that instruction set's) and every function in between
// compiled for its target. CAIRN_KERNEL_LAMBDA goes after each lambda's parameter list in a body (Clang does not
// apply the target to lambdas). No include guard: included once per kernel header; undefines CAIRN_KERNEL_BODY.
#include "cairn/core/detail/kernel_isa.hpp"

#if defined(CAIRN_KERNEL_BODY)  // (included on its own, as the check that every header compiles does: nothing)

#if defined(CAIRN_DETAIL_KERNEL_AVX512)
#define CAIRN_KERNEL_NS avx512
#if defined(CAIRN_DETAIL_AVX512_IN_BASELINE)
#define CAIRN_KERNEL_LAMBDA
#else
#define CAIRN_KERNEL_LAMBDA CAIRN_DETAIL_LAMBDA_TARGET(CAIRN_DETAIL_TARGET_AVX512)
#endif
#if !defined(CAIRN_DETAIL_AVX512_IN_BASELINE)
CAIRN_DETAIL_TARGET_PUSH(CAIRN_DETAIL_TARGET_AVX512)
#endif
#include CAIRN_KERNEL_BODY
#if !defined(CAIRN_DETAIL_AVX512_IN_BASELINE)
CAIRN_DETAIL_TARGET_POP
#endif
#undef CAIRN_KERNEL_NS
#undef CAIRN_KERNEL_LAMBDA
#endif

#if defined(CAIRN_DETAIL_KERNEL_AVX2)
#define CAIRN_KERNEL_NS avx2
#if defined(CAIRN_DETAIL_AVX2_IN_BASELINE)
#define CAIRN_KERNEL_LAMBDA
#else
#define CAIRN_KERNEL_LAMBDA CAIRN_DETAIL_LAMBDA_TARGET(CAIRN_DETAIL_TARGET_AVX2)
#endif
#if !defined(CAIRN_DETAIL_AVX2_IN_BASELINE)
CAIRN_DETAIL_TARGET_PUSH(CAIRN_DETAIL_TARGET_AVX2)
#endif
#include CAIRN_KERNEL_BODY
#if !defined(CAIRN_DETAIL_AVX2_IN_BASELINE)
CAIRN_DETAIL_TARGET_POP
#endif
#undef CAIRN_KERNEL_NS
#undef CAIRN_KERNEL_LAMBDA
#endif

#if defined(CAIRN_DETAIL_KERNEL_SSE2)
#define CAIRN_KERNEL_NS sse2
#define CAIRN_KERNEL_LAMBDA
#include CAIRN_KERNEL_BODY
#undef CAIRN_KERNEL_NS
#undef CAIRN_KERNEL_LAMBDA
#endif

#if defined(CAIRN_DETAIL_KERNEL_NEON)
#define CAIRN_KERNEL_NS neon
#define CAIRN_KERNEL_LAMBDA
#include CAIRN_KERNEL_BODY
#undef CAIRN_KERNEL_NS
#undef CAIRN_KERNEL_LAMBDA
#endif

#define CAIRN_KERNEL_NS scalar
#define CAIRN_KERNEL_LAMBDA
#include CAIRN_KERNEL_BODY
#undef CAIRN_KERNEL_NS
#undef CAIRN_KERNEL_LAMBDA

#undef CAIRN_KERNEL_BODY
#endif
