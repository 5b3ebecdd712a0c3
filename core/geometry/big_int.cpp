#include "core/geometry/big_int.h"

#include <bit>
#include <cassert>
#include <cmath>

namespace fm::detail {
namespace {

using Limbs = std::vector<std::uint32_t>;

void trim(Limbs& limbs) {
  while (!limbs.empty() && limbs.back() == 0) limbs.pop_back();
}

int compareMagnitude(const Limbs& a, const Limbs& b) {
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  for (std::size_t i = a.size(); i-- > 0;) {
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  }
  return 0;
}

Limbs addMagnitudes(const Limbs& a, const Limbs& b) {
  const Limbs& longer = a.size() >= b.size() ? a : b;
  const Limbs& shorter = a.size() >= b.size() ? b : a;
  Limbs sum(longer.size() + 1);
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < longer.size(); ++i) {
    carry += longer[i];
    if (i < shorter.size()) carry += shorter[i];
    sum[i] = static_cast<std::uint32_t>(carry);
    carry >>= 32;
  }
  sum[longer.size()] = static_cast<std::uint32_t>(carry);
  trim(sum);
  return sum;
}

// a - b for |a| >= |b|.
Limbs subtractMagnitudes(const Limbs& a, const Limbs& b) {
  Limbs difference(a.size());
  std::int64_t borrow = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::int64_t d = static_cast<std::int64_t>(a[i]) - borrow;
    if (i < b.size()) d -= b[i];
    borrow = d < 0 ? 1 : 0;
    difference[i] = static_cast<std::uint32_t>(d + (borrow << 32));
  }
  trim(difference);
  return difference;
}

}  // namespace

BigInt BigInt::fromDouble(double x, int exponent) {
  assert(std::isfinite(x) && "BigInt::fromDouble needs a finite value");
  BigInt result;
  if (x == 0.0) return result;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  int lowExponent = -1074;  // x == mantissa * 2^lowExponent
  if (biased != 0) {
    mantissa |= std::uint64_t{1} << 52;
    lowExponent = biased - 1075;
  }
  const int trailingZeros = std::countr_zero(mantissa);
  mantissa >>= trailingZeros;
  lowExponent += trailingZeros;
  const int shift = lowExponent - exponent;
  assert(shift >= 0 && "BigInt::fromDouble: x is not a multiple of 2^exponent");
  const auto limbShift = static_cast<std::size_t>(shift / 32);
  const int bitShift = shift % 32;
  result.magnitude_.assign(limbShift + 3, 0);
  // mantissa < 2^53, so mantissa << bitShift fits in 85 bits: three limbs.
  const std::uint64_t low = mantissa << bitShift;
  const std::uint64_t high = bitShift == 0 ? 0 : mantissa >> (64 - bitShift);
  result.magnitude_[limbShift] = static_cast<std::uint32_t>(low);
  result.magnitude_[limbShift + 1] = static_cast<std::uint32_t>(low >> 32);
  result.magnitude_[limbShift + 2] = static_cast<std::uint32_t>(high);
  trim(result.magnitude_);
  result.negative_ = x < 0;
  return result;
}

double BigInt::toDouble(int exponent) const {
  if (magnitude_.empty()) return 0.0;
  // The top 64 bits carry far more than a double's 53; the rest only affects rounding.
  const std::size_t n = magnitude_.size();
  std::uint64_t top = magnitude_[n - 1];
  int dropped = static_cast<int>(32 * (n - 1));
  if (n >= 2) {
    top = (top << 32) | magnitude_[n - 2];
    dropped -= 32;
  }
  const int spare = std::countl_zero(top);
  if (spare > 0 && n >= 3) {
    top = (top << spare) | (static_cast<std::uint64_t>(magnitude_[n - 3]) >> (32 - spare));
    dropped -= spare;
  }
  const double value = std::ldexp(static_cast<double>(top), dropped + exponent);
  return negative_ ? -value : value;
}

BigInt BigInt::addSigned(const BigInt& a, const BigInt& b, bool negateB) {
  const bool bNegative = b.negative_ != negateB;
  BigInt result;
  if (a.negative_ == bNegative) {
    result.magnitude_ = addMagnitudes(a.magnitude_, b.magnitude_);
    result.negative_ = a.negative_;
  } else if (compareMagnitude(a.magnitude_, b.magnitude_) >= 0) {
    result.magnitude_ = subtractMagnitudes(a.magnitude_, b.magnitude_);
    result.negative_ = a.negative_;
  } else {
    result.magnitude_ = subtractMagnitudes(b.magnitude_, a.magnitude_);
    result.negative_ = bNegative;
  }
  if (result.magnitude_.empty()) result.negative_ = false;
  return result;
}

BigInt operator+(const BigInt& a, const BigInt& b) {
  return BigInt::addSigned(a, b, false);
}

BigInt operator-(const BigInt& a, const BigInt& b) {
  return BigInt::addSigned(a, b, true);
}

BigInt operator*(const BigInt& a, const BigInt& b) {
  BigInt result;
  if (a.magnitude_.empty() || b.magnitude_.empty()) return result;
  result.magnitude_.assign(a.magnitude_.size() + b.magnitude_.size(), 0);
  for (std::size_t i = 0; i < a.magnitude_.size(); ++i) {
    std::uint64_t carry = 0;
    const std::uint64_t ai = a.magnitude_[i];
    for (std::size_t j = 0; j < b.magnitude_.size(); ++j) {
      // ai * bj + limb + carry < 2^64: (2^32-1)^2 + 2 (2^32-1) = 2^64 - 1.
      carry += ai * b.magnitude_[j] + result.magnitude_[i + j];
      result.magnitude_[i + j] = static_cast<std::uint32_t>(carry);
      carry >>= 32;
    }
    result.magnitude_[i + b.magnitude_.size()] = static_cast<std::uint32_t>(carry);
  }
  trim(result.magnitude_);
  result.negative_ = a.negative_ != b.negative_;
  return result;
}

}  // namespace fm::detail
