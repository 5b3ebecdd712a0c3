#pragma once

#include <cmath>

// Floating-point expansion arithmetic (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and
// Fast Robust Geometric Predicates", 1997). An expansion is an array of doubles, smallest magnitude
// first, whose exact sum is the value it represents; its components do not overlap.
//
// Every operation here is exact under round-to-nearest-even provided nothing overflows and nothing
// underflows. The predicates guarantee that by scaling their inputs into a safe exponent range
// first.
namespace fm::detail {

// x + y == a + b exactly, x = fl(a + b). Requires |a| >= |b| (or a == 0).
inline void fastTwoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bVirtual = x - a;
  y = b - bVirtual;
}

// x + y == a + b exactly, x = fl(a + b).
inline void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bVirtual = x - a;
  const double aVirtual = x - bVirtual;
  const double bRoundoff = b - bVirtual;
  const double aRoundoff = a - aVirtual;
  y = aRoundoff + bRoundoff;
}

// The roundoff y of x = fl(a - b): x + y == a - b exactly.
inline double twoDiffTail(double a, double b, double x) {
  const double bVirtual = a - x;
  const double aVirtual = x + bVirtual;
  const double bRoundoff = bVirtual - b;
  const double aRoundoff = a - aVirtual;
  return aRoundoff + bRoundoff;
}

// x + y == a - b exactly, x = fl(a - b).
inline void twoDiff(double a, double b, double& x, double& y) {
  x = a - b;
  y = twoDiffTail(a, b, x);
}

#ifndef __FMA__
// a == hi + lo with hi and lo of at most 26 significant bits each (Veltkamp), so their products
// are exact.
inline void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  const double aBig = c - a;
  hi = c - aBig;
  lo = a - hi;
}
#endif

// x + y == a * b exactly, x = fl(a * b).
inline void twoProduct(double a, double b, double& x, double& y) {
  x = a * b;
#ifdef __FMA__
  // A hardware fused multiply-add gives the roundoff directly; it also keeps the compiler's
  // contraction of a * b - c from breaking Dekker's splitting below.
  y = std::fma(a, b, -x);
#else
  double aHi, aLo, bHi, bLo;
  split(a, aHi, aLo);
  split(b, bHi, bLo);
  const double err1 = x - aHi * bHi;
  const double err2 = err1 - aLo * bHi;
  const double err3 = err2 - aHi * bLo;
  y = aLo * bLo - err3;
#endif
}

// As twoProduct, with b already split into bHi + bLo (saves the split in scaleExpansion's loop).
inline void twoProductPresplit(double a, double b, [[maybe_unused]] double bHi,
                               [[maybe_unused]] double bLo, double& x, double& y) {
  x = a * b;
#ifdef __FMA__
  y = std::fma(a, b, -x);
#else
  double aHi, aLo;
  split(a, aHi, aLo);
  const double err1 = x - aHi * bHi;
  const double err2 = err1 - aLo * bHi;
  const double err3 = err2 - aHi * bLo;
  y = aLo * bLo - err3;
#endif
}

// (a1 + a0) - (b1 + b0) as the four-component expansion x[0..3].
inline void twoTwoDiff(double a1, double a0, double b1, double b0, double x[4]) {
  double i, j, k;
  twoDiff(a0, b0, i, x[0]);
  twoSum(a1, i, j, k);
  double l;
  twoDiff(k, b1, l, x[1]);
  twoSum(j, l, x[3], x[2]);
}

// a*b - c*d as the four-component expansion x[0..3].
inline void twoTwoProductDiff(double a, double b, double c, double d, double x[4]) {
  double ab1, ab0, cd1, cd0;
  twoProduct(a, b, ab1, ab0);
  twoProduct(c, d, cd1, cd0);
  twoTwoDiff(ab1, ab0, cd1, cd0, x);
}

// h = e + f with zero components removed; returns the length of h (at least 1). e and f must be
// strongly nonoverlapping and non-empty; h needs room for elen + flen components and must not
// alias e or f.
inline int expansionSum(int elen, const double* e, int flen, const double* f, double* h) {
  int ei = 0, fi = 0, hi = 0;
  // Take the component of smaller magnitude next.
  const auto eIsSmaller = [&] { return (f[fi] > e[ei]) == (f[fi] > -e[ei]); };
  double q = eIsSmaller() ? e[ei++] : f[fi++];
  double qNew, hh;
  if (ei < elen && fi < flen) {
    if (eIsSmaller()) {
      fastTwoSum(e[ei++], q, qNew, hh);
    } else {
      fastTwoSum(f[fi++], q, qNew, hh);
    }
    q = qNew;
    if (hh != 0.0) h[hi++] = hh;
    while (ei < elen && fi < flen) {
      if (eIsSmaller()) {
        twoSum(q, e[ei++], qNew, hh);
      } else {
        twoSum(q, f[fi++], qNew, hh);
      }
      q = qNew;
      if (hh != 0.0) h[hi++] = hh;
    }
  }
  while (ei < elen) {
    twoSum(q, e[ei++], qNew, hh);
    q = qNew;
    if (hh != 0.0) h[hi++] = hh;
  }
  while (fi < flen) {
    twoSum(q, f[fi++], qNew, hh);
    q = qNew;
    if (hh != 0.0) h[hi++] = hh;
  }
  if (q != 0.0 || hi == 0) h[hi++] = q;
  return hi;
}

// h = b * e with zero components removed; returns the length of h (at least 1). h needs room for
// 2 * elen components and must not alias e.
inline int scaleExpansion(int elen, const double* e, double b, double* h) {
  double bHi = 0.0, bLo = 0.0;
#ifndef __FMA__
  split(b, bHi, bLo);
#endif
  double q, hh;
  twoProductPresplit(e[0], b, bHi, bLo, q, hh);
  int hi = 0;
  if (hh != 0.0) h[hi++] = hh;
  for (int ei = 1; ei < elen; ++ei) {
    double product1, product0, sum;
    twoProductPresplit(e[ei], b, bHi, bLo, product1, product0);
    twoSum(q, product0, sum, hh);
    if (hh != 0.0) h[hi++] = hh;
    fastTwoSum(product1, sum, q, hh);
    if (hh != 0.0) h[hi++] = hh;
  }
  if (q != 0.0 || hi == 0) h[hi++] = q;
  return hi;
}

// A one-double approximation of the expansion's value, with its exact sign. The sign is that of
// the most significant nonzero component, which outweighs all the others together; the rounded
// sum could cancel to zero in the one case where they nearly balance it.
inline double estimate(int elen, const double* e) {
  double q = e[0];
  for (int i = 1; i < elen; ++i) q += e[i];
  int top = elen - 1;
  while (top > 0 && e[top] == 0.0) --top;
  if ((q > 0) != (e[top] > 0) || (q < 0) != (e[top] < 0)) return e[top];
  return q;
}

}  // namespace fm::detail
