// Element-wise activations over float arrays, written so the compiler vectorises them (no branches, no libm calls).
//
// libm's expf is scalar: the Playground policy's 896 sigmoids cost about 1 µs of its 13 through it. Here exp is
// evaluated in registers — Cody–Waite reduction x = n·ln2 + r with |r| ≤ ln2/2, Cephes' degree-6 polynomial for e^r
// (S. Moshier's coefficients) and 2^n assembled in the exponent bits — within 2 ulp of std::exp on [-87, 88]
// (tests/policies/vector_math_test.cc measures it). Outside that range the argument is clamped, which keeps sigmoid,
// tanh and ELU exact to float precision there (their results have saturated).
#pragma once

#include <cstdint>

namespace locobench::policies::neural {

void ExpArray(const float* x, std::int64_t n, float* y);
void SigmoidArray(const float* x, std::int64_t n, float* y);     // 1 / (1 + e^−x)
void TanhArray(const float* x, std::int64_t n, float* y);        // sign(x) (1 − 2 / (e^{2|x|} + 1))
void EluArray(const float* x, std::int64_t n, float alpha, float* y);  // x ≥ 0: x; else α (e^x − 1)

}  // namespace locobench::policies::neural
