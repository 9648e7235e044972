// A loop's function compiled twice, for AVX2 and for the baseline x86-64 (SSE2), the one
// the processor runs chosen when the program loads (GCC's and Clang's target_clones):
// the build stays one binary for every x86-64 machine. The same bits on both: the
// clones vectorise element-wise sums and products in the order the source states
// (neither compiler reassociates floating point without -ffast-math), and AVX2 alone
// brings no fused multiply-add to contract them into. Elsewhere than x86-64, and under
// ThreadSanitizer (its instrumented clone resolver runs as the program is loaded, before
// the sanitizer has started, and crashes), one plain function.
#pragma once

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SKYROUTE_THREAD_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define SKYROUTE_THREAD_SANITIZER 1
#endif

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(SKYROUTE_THREAD_SANITIZER)
#define SKYROUTE_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SKYROUTE_VECTOR_CLONES
#endif
