#pragma once
// How closely two line images agree: the share of each one's line pixels that lie within
// `radius` pixels (Chebyshev) of a line pixel of the other.
#include <cstdint>
#include <span>

namespace s2d::testing {

struct LineAgreement {
    size_t a_pixels = 0, b_pixels = 0;
    double a_near_b = 1.0;  // share of a's line pixels near one of b's
    double b_near_a = 1.0;
    double worst() const { return a_near_b < b_near_a ? a_near_b : b_near_a; }
};

LineAgreement line_agreement(std::span<const uint8_t> a, std::span<const uint8_t> b, int size, int radius = 1);

}  // namespace s2d::testing
