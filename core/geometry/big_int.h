#pragma once

#include <cstdint>
#include <vector>

namespace fm::detail {

// A signed integer of any size: the exact fallback of the predicates when their inputs span more
// exponents than expansion arithmetic can hold without overflow or underflow (1e-300 next to
// 1e300). Only what a determinant needs: construction from a double, +, -, *, sign, rounding to a
// double.
class BigInt {
 public:
  BigInt() = default;

  // The integer x / 2^exponent. Requires x finite and a multiple of 2^exponent.
  static BigInt fromDouble(double x, int exponent);

  int sign() const { return magnitude_.empty() ? 0 : (negative_ ? -1 : 1); }

  // This value times 2^exponent, rounded to a double (so it may round to zero or infinity).
  double toDouble(int exponent) const;

  friend BigInt operator+(const BigInt& a, const BigInt& b);
  friend BigInt operator-(const BigInt& a, const BigInt& b);
  friend BigInt operator*(const BigInt& a, const BigInt& b);

 private:
  using Limbs = std::vector<std::uint32_t>;  // least significant first, no leading zero limbs

  static BigInt addSigned(const BigInt& a, const BigInt& b, bool negateB);

  Limbs magnitude_;
  bool negative_ = false;
};

}  // namespace fm::detail
