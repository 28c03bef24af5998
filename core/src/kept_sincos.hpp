#pragma once
// sin and cos of an angle, kept while the angle stays the same bit for bit:
// on the ground the thrust axis and the path hold their angles for whole
// segments, and each evaluation would take both again.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace milstol::detail {

class KeptSinCos {
 public:
  void at(double angle_rad) {
    const uint64_t bits = std::bit_cast<uint64_t>(angle_rad);
    if (bits == angle_bits_) return;
    angle_bits_ = bits;
    sin_ = std::sin(angle_rad);
    cos_ = std::cos(angle_rad);
  }
  double sin() const { return sin_; }
  double cos() const { return cos_; }

 private:
  // Starts as a NaN angle with its NaN sine and cosine, which is what any
  // NaN angle gives: no state is ever wrong.
  uint64_t angle_bits_ = std::bit_cast<uint64_t>(std::numeric_limits<double>::quiet_NaN());
  double sin_ = std::numeric_limits<double>::quiet_NaN();
  double cos_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace milstol::detail
