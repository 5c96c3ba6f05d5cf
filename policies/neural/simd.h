// Shared by the evaluator's hot loops: a function marked LOCOBENCH_CPU_CLONES is compiled twice, for x86-64-v3 (AVX2,
// FMA) and for the baseline, and the dynamic loader picks one by the CPU it runs on. Release builds carry no -march flag,
// so this is how the ONNX evaluator gets AVX2 without making the binary unportable. Inline helpers called from such a
// function are compiled into each clone.
#pragma once

#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define LOCOBENCH_CPU_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define LOCOBENCH_CPU_CLONES
#endif

namespace locobench::policies::neural {

// GCC/Clang vector extension: 8 floats (or int32), lowered to one AVX register or two SSE registers by the clone.
// Pass them by reference or pointer: by value they would put the vector ABI, which differs between clones, in signatures.
typedef float Vec8 __attribute__((vector_size(32)));
typedef std::int32_t Vec8i __attribute__((vector_size(32)));
constexpr int kVec8Lanes = 8;

}  // namespace locobench::policies::neural
