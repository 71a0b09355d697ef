#pragma once
// exp() from plain IEEE arithmetic, so traces are bit-identical on every x86-64 CPU: libm
// picks an FMA or a non-FMA kernel at run time, which may differ in the last bit.
#include <cstdint>
#include <cstring>

namespace stickslip {

namespace portable_exp_detail {
inline constexpr double kLn2Hi = 6.93147180369123816490e-01;  // Cody-Waite split of ln 2
inline constexpr double kLn2Lo = 1.90821492927058770002e-10;
inline constexpr double kInvLn2 = 1.44269504088896338700e+00;
// Round to nearest by the 1.5 * 2^52 trick (no libm call; exact in round-to-nearest mode).
inline constexpr double kRound = 6755399441055744.0;
inline constexpr double kLowest = -708.0;  // below it the result is 0 (below the normal range)
// Taylor series to r^13 / 13!: truncation below 1e-17 relative for |r| <= 0.35.
inline constexpr double kTaylor[14] = {1.0,           1.0,            0.5,             1.0 / 6.0,       1.0 / 24.0,
                                       1.0 / 120.0,   1.0 / 720.0,    1.0 / 5040.0,    1.0 / 40320.0,   1.0 / 362880.0,
                                       1.0 / 3628800.0, 1.0 / 39916800.0, 1.0 / 479001600.0, 1.0 / 6227020800.0};
}  // namespace portable_exp_detail

/// e^x for x <= 0 (the Stribeck decay), within ~1 ulp. The lane kernel (sim/batch/lane_kernel.cpp)
/// does the same operations on vectors: a change here is a change there.
inline double portable_exp_nonpositive(double x) {
    using namespace portable_exp_detail;
    if (x < kLowest) return 0.0;  // below the normal range; negligible next to mu_cb
    const double n = (x * kInvLn2 + kRound) - kRound;
    const double r = (x - n * kLn2Hi) - n * kLn2Lo;  // |r| <= 0.35
    // The series summed by Estrin's scheme: 5 dependent multiply-add levels instead of
    // Horner's 13 (the integrator's RK4 stages wait for this value, so its latency is the
    // inner loop's).
    const double* c = kTaylor;
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double a0 = c[0] + c[1] * r, a1 = c[2] + c[3] * r, a2 = c[4] + c[5] * r, a3 = c[6] + c[7] * r;
    const double a4 = c[8] + c[9] * r, a5 = c[10] + c[11] * r, a6 = c[12] + c[13] * r;
    const double b0 = a0 + a1 * r2, b1 = a2 + a3 * r2, b2 = a4 + a5 * r2;
    const double p = (b0 + b1 * r4) + (b2 + a6 * r4) * r8;
    // Scale by 2^n, building the power of two from its exponent bits (n >= -1022 here).
    const std::uint64_t bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(n) + 1023) << 52;
    double scale;
    std::memcpy(&scale, &bits, sizeof scale);
    return p * scale;
}

}  // namespace stickslip
