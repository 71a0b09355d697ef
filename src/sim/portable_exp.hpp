#pragma once
// exp() from plain IEEE arithmetic, so traces are bit-identical on every x86-64 CPU: libm
// picks an FMA or a non-FMA kernel at run time, which may differ in the last bit.
#include <cstdint>
#include <cstring>

namespace stickslip {

/// e^x for x <= 0 (the Stribeck decay), within ~1 ulp.
inline double portable_exp_nonpositive(double x) {
    if (x < -708.0) return 0.0;  // below the normal range; negligible next to mu_cb
    constexpr double kLn2Hi = 6.93147180369123816490e-01;  // Cody-Waite split of ln 2
    constexpr double kLn2Lo = 1.90821492927058770002e-10;
    constexpr double kInvLn2 = 1.44269504088896338700e+00;
    // Round to nearest by the 1.5 * 2^52 trick (no libm call; exact in round-to-nearest mode).
    constexpr double kRound = 6755399441055744.0;
    const double n = (x * kInvLn2 + kRound) - kRound;
    const double r = (x - n * kLn2Hi) - n * kLn2Lo;  // |r| <= 0.35
    // Taylor series to r^13 / 13!: truncation below 1e-17 relative for |r| <= 0.35.
    double p = 1.0 / 6227020800.0;
    constexpr double kInverseFactorials[] = {1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0,
                                             1.0 / 362880.0,    1.0 / 40320.0,    1.0 / 5040.0,
                                             1.0 / 720.0,       1.0 / 120.0,      1.0 / 24.0,
                                             1.0 / 6.0,         0.5,              1.0,
                                             1.0};
    for (double c : kInverseFactorials) p = p * r + c;
    // Scale by 2^n, building the power of two from its exponent bits (n >= -1022 here).
    const std::uint64_t bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(n) + 1023) << 52;
    double scale;
    std::memcpy(&scale, &bits, sizeof scale);
    return p * scale;
}

}  // namespace stickslip
