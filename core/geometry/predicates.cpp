#include "core/geometry/predicates.h"

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>

#include "core/geometry/big_int.h"
#include "core/geometry/expansion.h"

namespace fm {
namespace detail {
namespace {

// Shewchuk's bounds for the later adaptive stages.
constexpr double kResultBound = (3.0 + 8.0 * kEpsilon) * kEpsilon;
constexpr double kOrientBoundB = (2.0 + 12.0 * kEpsilon) * kEpsilon;
constexpr double kOrientBoundC = (9.0 + 64.0 * kEpsilon) * kEpsilon * kEpsilon;
constexpr double kIncircleBoundB = (4.0 + 48.0 * kEpsilon) * kEpsilon;
constexpr double kIncircleBoundC = (44.0 + 576.0 * kEpsilon) * kEpsilon * kEpsilon;

// 2^e, at compile time (std::ldexp is not constexpr); exact for normal powers of two.
constexpr double powerOfTwo(int e) {
  double result = 1.0;
  for (; e > 0; --e) result *= 2.0;
  for (; e < 0; ++e) result *= 0.5;
  return result;
}

// Where expansion arithmetic is exact. Let every input be a multiple of 2^granule and below
// 2^(top + 1) in magnitude, with granule >= minGranule and top <= maxTop. Then every intermediate
// of a degree-n stage is a multiple of 2^(n * granule) >= 2^-1016, so it is zero or a normal
// number, and below 2^1016 in magnitude, so nothing overflows. (orient2d has degree 2, incircle
// degree 4.)
struct ExponentWindow {
  int minGranule;
  int maxTop;
  int degree;
  // A quick sufficient test: a normal x with quickLow <= |x| < quickHigh has its top bit at most
  // at maxTop and no set bit below 2^(log2|x| - 52) >= 2^minGranule.
  double quickLow;
  double quickHigh;
};

constexpr ExponentWindow makeWindow(int minGranule, int maxTop, int degree) {
  return {minGranule, maxTop, degree, powerOfTwo(minGranule + 52), powerOfTwo(maxTop + 1)};
}

constexpr ExponentWindow kOrientWindow = makeWindow(-510, 505, 2);
constexpr ExponentWindow kIncircleWindow = makeWindow(-254, 250, 4);

template <std::size_t N>
using Coordinates = std::array<double, N>;

template <std::size_t N>
bool insideWindow(const Coordinates<N>& values, const ExponentWindow& window) {
  for (const double v : values) {
    const double m = std::abs(v);
    if (m != 0.0 && !(m >= window.quickLow && m < window.quickHigh)) return false;
  }
  return true;
}

struct ExponentRange {
  bool finite = true;
  int top = INT_MIN;      // largest floor(log2 |x|) over the nonzero inputs
  int granule = INT_MAX;  // smallest exponent of a lowest set bit over the nonzero inputs
  bool allZero() const { return top == INT_MIN; }
};

template <std::size_t N>
ExponentRange exponentRange(const Coordinates<N>& values) {
  ExponentRange range;
  for (const double v : values) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    const int biased = static_cast<int>((bits >> 52) & 0x7ff);
    std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
    if (biased == 0x7ff) {
      range.finite = false;
      return range;
    }
    if (biased == 0 && mantissa == 0) continue;
    int lowExponent = -1074;  // |v| == mantissa * 2^lowExponent
    if (biased != 0) {
      mantissa |= std::uint64_t{1} << 52;
      lowExponent = biased - 1075;
    }
    range.top = std::max(range.top, lowExponent + 63 - std::countl_zero(mantissa));
    range.granule = std::min(range.granule, lowExponent + std::countr_zero(mantissa));
  }
  return range;
}

// The power-of-two exponent k that moves the inputs into the window (0 if they are in it), or
// nothing if they span more exponents than the window holds.
std::optional<int> windowShift(const ExponentRange& range, ExponentWindow window) {
  const int lowest = window.minGranule - range.granule;
  const int highest = window.maxTop - range.top;
  if (lowest > highest) return std::nullopt;
  return std::clamp(0, lowest, highest);
}

// An approximation with the exact sign: nonzero values are kept off zero and infinity.
double withExactSign(double approximation, int exactSign) {
  if (exactSign == 0) return 0.0;
  const double magnitude =
      std::clamp(std::abs(approximation), std::numeric_limits<double>::denorm_min(),
                 std::numeric_limits<double>::max());
  return exactSign > 0 ? magnitude : -magnitude;
}

// Shewchuk's orient2dadapt: exact provided the inputs lie in kOrientWindow.
double orient2dAdaptive(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double acx = a.x() - c.x(), bcx = b.x() - c.x();
  const double acy = a.y() - c.y(), bcy = b.y() - c.y();
  double detLeft, detLeftTail, detRight, detRightTail;
  twoProduct(acx, bcy, detLeft, detLeftTail);
  twoProduct(acy, bcx, detRight, detRightTail);
  double detB[4];
  twoTwoDiff(detLeft, detLeftTail, detRight, detRightTail, detB);

  // Stage B: exact for the rounded differences.
  double det = estimate(4, detB);
  const double detSum = std::abs(detLeft) + std::abs(detRight);
  double errorBound = kOrientBoundB * detSum;
  if (det >= errorBound || -det >= errorBound) return det;

  const double acxTail = twoDiffTail(a.x(), c.x(), acx);
  const double bcxTail = twoDiffTail(b.x(), c.x(), bcx);
  const double acyTail = twoDiffTail(a.y(), c.y(), acy);
  const double bcyTail = twoDiffTail(b.y(), c.y(), bcy);
  if (acxTail == 0.0 && acyTail == 0.0 && bcxTail == 0.0 && bcyTail == 0.0) return det;

  // Stage C: first-order correction for the roundoff of the differences.
  errorBound = kOrientBoundC * detSum + kResultBound * std::abs(det);
  det += (acx * bcyTail + bcy * acxTail) - (acy * bcxTail + bcx * acyTail);
  if (det >= errorBound || -det >= errorBound) return det;

  // Stage D: everything, exactly.
  double u[4], c1[8], c2[12], full[16];
  twoTwoProductDiff(acxTail, bcy, acyTail, bcx, u);
  const int c1Length = expansionSum(4, detB, 4, u, c1);
  twoTwoProductDiff(acx, bcyTail, acy, bcxTail, u);
  const int c2Length = expansionSum(c1Length, c1, 4, u, c2);
  twoTwoProductDiff(acxTail, bcyTail, acyTail, bcxTail, u);
  const int fullLength = expansionSum(c2Length, c2, 4, u, full);
  return full[fullLength - 1];
}

// minor * (x^2 + y^2) as an expansion in out (room for 32); returns its length.
int liftedMinor(const double minor[4], double x, double y, double* out) {
  double xMinor[8], xxMinor[16], yMinor[8], yyMinor[16];
  const int xLength = scaleExpansion(4, minor, x, xMinor);
  const int xxLength = scaleExpansion(xLength, xMinor, x, xxMinor);
  const int yLength = scaleExpansion(4, minor, y, yMinor);
  const int yyLength = scaleExpansion(yLength, yMinor, y, yyMinor);
  return expansionSum(xxLength, xxMinor, yyLength, yyMinor, out);
}

// x^2 * e + y^2 * e with x and y each used twice, for e of up to 12 components: out needs 96.
int liftedTriple(int length, const double* e, double x, double y, double* out) {
  double x1[24], x2[48], y1[24], y2[48];
  const int x1Length = scaleExpansion(length, e, x, x1);
  const int x2Length = scaleExpansion(x1Length, x1, x, x2);
  const int y1Length = scaleExpansion(length, e, y, y1);
  const int y2Length = scaleExpansion(y1Length, y1, y, y2);
  return expansionSum(x2Length, x2, y2Length, y2, out);
}

// Shewchuk's incircleexact: the 4x4 lifted determinant on the raw coordinates, all exact.
// Exact provided the inputs lie in kIncircleWindow.
double incircleFullExpansion(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  double ab[4], bc[4], cd[4], da[4], ac[4], bd[4];
  twoTwoProductDiff(a.x(), b.y(), b.x(), a.y(), ab);
  twoTwoProductDiff(b.x(), c.y(), c.x(), b.y(), bc);
  twoTwoProductDiff(c.x(), d.y(), d.x(), c.y(), cd);
  twoTwoProductDiff(d.x(), a.y(), a.x(), d.y(), da);
  twoTwoProductDiff(a.x(), c.y(), c.x(), a.y(), ac);
  twoTwoProductDiff(b.x(), d.y(), d.x(), b.y(), bd);

  // The 3x3 minors orient(c,d,a), orient(d,a,b), orient(a,b,c), orient(b,c,d).
  double temp[8], cda[12], dab[12], abc[12], bcd[12];
  int tempLength = expansionSum(4, cd, 4, da, temp);
  const int cdaLength = expansionSum(tempLength, temp, 4, ac, cda);
  tempLength = expansionSum(4, da, 4, ab, temp);
  const int dabLength = expansionSum(tempLength, temp, 4, bd, dab);
  for (int i = 0; i < 4; ++i) {
    bd[i] = -bd[i];
    ac[i] = -ac[i];
  }
  tempLength = expansionSum(4, ab, 4, bc, temp);
  const int abcLength = expansionSum(tempLength, temp, 4, ac, abc);
  tempLength = expansionSum(4, bc, 4, cd, temp);
  const int bcdLength = expansionSum(tempLength, temp, 4, bd, bcd);

  // Expand along the lift column, with the cofactor signs + - + -.
  double aDet[96], bDet[96], cDet[96], dDet[96];
  const int aLength = liftedTriple(bcdLength, bcd, a.x(), a.y(), aDet);
  const int bLength = liftedTriple(cdaLength, cda, b.x(), b.y(), bDet);
  const int cLength = liftedTriple(dabLength, dab, c.x(), c.y(), cDet);
  const int dLength = liftedTriple(abcLength, abc, d.x(), d.y(), dDet);
  for (int i = 0; i < bLength; ++i) bDet[i] = -bDet[i];
  for (int i = 0; i < dLength; ++i) dDet[i] = -dDet[i];

  double abDet[192], cdDet[192], det[384];
  const int abLength = expansionSum(aLength, aDet, bLength, bDet, abDet);
  const int cdLength = expansionSum(cLength, cDet, dLength, dDet, cdDet);
  const int detLength = expansionSum(abLength, abDet, cdLength, cdDet, det);
  return det[detLength - 1];
}

// Shewchuk's incircleadapt, stages B and C, then the full expansion: exact provided the inputs lie
// in kIncircleWindow.
double incircleAdaptive(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x() - d.x(), bdx = b.x() - d.x(), cdx = c.x() - d.x();
  const double ady = a.y() - d.y(), bdy = b.y() - d.y(), cdy = c.y() - d.y();

  // Stage B: exact for the rounded differences.
  double bc[4], ca[4], ab[4];
  twoTwoProductDiff(bdx, cdy, cdx, bdy, bc);
  twoTwoProductDiff(cdx, ady, adx, cdy, ca);
  twoTwoProductDiff(adx, bdy, bdx, ady, ab);
  double aDet[32], bDet[32], cDet[32], abDet[64], detB[96];
  const int aLength = liftedMinor(bc, adx, ady, aDet);
  const int bLength = liftedMinor(ca, bdx, bdy, bDet);
  const int cLength = liftedMinor(ab, cdx, cdy, cDet);
  const int abLength = expansionSum(aLength, aDet, bLength, bDet, abDet);
  const int detBLength = expansionSum(abLength, abDet, cLength, cDet, detB);

  double det = estimate(detBLength, detB);
  const double aLift = adx * adx + ady * ady;
  const double bLift = bdx * bdx + bdy * bdy;
  const double cLift = cdx * cdx + cdy * cdy;
  const double permanent = (std::abs(bdx * cdy) + std::abs(cdx * bdy)) * aLift +
                           (std::abs(cdx * ady) + std::abs(adx * cdy)) * bLift +
                           (std::abs(adx * bdy) + std::abs(bdx * ady)) * cLift;
  double errorBound = kIncircleBoundB * permanent;
  if (det >= errorBound || -det >= errorBound) return det;

  const double adxTail = twoDiffTail(a.x(), d.x(), adx);
  const double adyTail = twoDiffTail(a.y(), d.y(), ady);
  const double bdxTail = twoDiffTail(b.x(), d.x(), bdx);
  const double bdyTail = twoDiffTail(b.y(), d.y(), bdy);
  const double cdxTail = twoDiffTail(c.x(), d.x(), cdx);
  const double cdyTail = twoDiffTail(c.y(), d.y(), cdy);
  if (adxTail == 0.0 && bdxTail == 0.0 && cdxTail == 0.0 && adyTail == 0.0 && bdyTail == 0.0 &&
      cdyTail == 0.0) {
    return det;
  }

  // Stage C: first-order correction for the roundoff of the differences.
  errorBound = kIncircleBoundC * permanent + kResultBound * std::abs(det);
  det += ((aLift * ((bdx * cdyTail + cdy * bdxTail) - (bdy * cdxTail + cdx * bdyTail)) +
           2.0 * (adx * adxTail + ady * adyTail) * (bdx * cdy - bdy * cdx)) +
          (bLift * ((cdx * adyTail + ady * cdxTail) - (cdy * adxTail + adx * cdyTail)) +
           2.0 * (bdx * bdxTail + bdy * bdyTail) * (cdx * ady - cdy * adx))) +
         (cLift * ((adx * bdyTail + bdy * adxTail) - (ady * bdxTail + bdx * adyTail)) +
          2.0 * (cdx * cdxTail + cdy * cdyTail) * (adx * bdy - ady * bdx));
  if (det >= errorBound || -det >= errorBound) return det;

  return incircleFullExpansion(a, b, c, d);
}

// The fallbacks for inputs too spread for any one window: every coordinate becomes the exact
// integer x / 2^granule.
double orient2dBigInt(const Vec2& a, const Vec2& b, const Vec2& c, int granule) {
  const auto integer = [granule](double v) { return BigInt::fromDouble(v, granule); };
  const BigInt acx = integer(a.x()) - integer(c.x()), bcx = integer(b.x()) - integer(c.x());
  const BigInt acy = integer(a.y()) - integer(c.y()), bcy = integer(b.y()) - integer(c.y());
  const BigInt det = acx * bcy - acy * bcx;
  return withExactSign(det.toDouble(2 * granule), det.sign());
}

double incircleBigInt(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int granule) {
  const auto integer = [granule](double v) { return BigInt::fromDouble(v, granule); };
  const BigInt adx = integer(a.x()) - integer(d.x()), ady = integer(a.y()) - integer(d.y());
  const BigInt bdx = integer(b.x()) - integer(d.x()), bdy = integer(b.y()) - integer(d.y());
  const BigInt cdx = integer(c.x()) - integer(d.x()), cdy = integer(c.y()) - integer(d.y());
  const BigInt det = (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) +
                     (bdx * bdx + bdy * bdy) * (cdx * ady - cdy * adx) +
                     (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
  return withExactSign(det.toDouble(4 * granule), det.sign());
}

}  // namespace

double orient2dExact(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Coordinates<6> values{a.x(), a.y(), b.x(), b.y(), c.x(), c.y()};
  if (insideWindow(values, kOrientWindow)) return orient2dAdaptive(a, b, c);
  const ExponentRange range = exponentRange(values);
  if (!range.finite) return std::numeric_limits<double>::quiet_NaN();
  if (range.allZero()) return 0.0;
  if (const std::optional<int> shift = windowShift(range, kOrientWindow)) {
    const double scale = std::ldexp(1.0, *shift);
    const double det = orient2dAdaptive(a * scale, b * scale, c * scale);
    return withExactSign(std::ldexp(det, -kOrientWindow.degree * *shift), sign(det));
  }
  return orient2dBigInt(a, b, c, range.granule);
}

double incircleExact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const Coordinates<8> values{a.x(), a.y(), b.x(), b.y(), c.x(), c.y(), d.x(), d.y()};
  if (insideWindow(values, kIncircleWindow)) return incircleAdaptive(a, b, c, d);
  const ExponentRange range = exponentRange(values);
  if (!range.finite) return std::numeric_limits<double>::quiet_NaN();
  if (range.allZero()) return 0.0;
  if (const std::optional<int> shift = windowShift(range, kIncircleWindow)) {
    const double scale = std::ldexp(1.0, *shift);
    const double det = incircleAdaptive(a * scale, b * scale, c * scale, d * scale);
    return withExactSign(std::ldexp(det, -kIncircleWindow.degree * *shift), sign(det));
  }
  return incircleBigInt(a, b, c, d, range.granule);
}

}  // namespace detail

bool pointOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  if (orient2dSign(a, b, p) != 0) return false;
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

namespace {

// ab and cd on one line, a != b, c != d: compare them along the line by the coordinate that
// varies on it (x unless the line is vertical). Coordinate comparisons are exact.
SegmentRelation classifyCollinear(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int axis = a.x() != b.x() ? 0 : 1;
  const auto [abLow, abHigh] = std::minmax(a[axis], b[axis]);
  const auto [cdLow, cdHigh] = std::minmax(c[axis], d[axis]);
  const double low = std::max(abLow, cdLow), high = std::min(abHigh, cdHigh);
  if (low > high) return SegmentRelation::Disjoint;
  return low == high ? SegmentRelation::Touch : SegmentRelation::CollinearOverlap;
}

}  // namespace

SegmentRelation classifySegments(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  // A zero-length segment is a point: its only point is an endpoint, so it can only touch.
  const bool abIsPoint = a == b, cdIsPoint = c == d;
  if (abIsPoint && cdIsPoint) return a == c ? SegmentRelation::Touch : SegmentRelation::Disjoint;
  if (abIsPoint)
    return pointOnSegment(c, d, a) ? SegmentRelation::Touch : SegmentRelation::Disjoint;
  if (cdIsPoint)
    return pointOnSegment(a, b, c) ? SegmentRelation::Touch : SegmentRelation::Disjoint;

  const int o1 = orient2dSign(a, b, c), o2 = orient2dSign(a, b, d);
  if (o1 == 0 && o2 == 0) return classifyCollinear(a, b, c, d);
  if (o1 * o2 > 0) return SegmentRelation::Disjoint;
  const int o3 = orient2dSign(c, d, a), o4 = orient2dSign(c, d, b);
  if (o3 * o4 > 0) return SegmentRelation::Disjoint;
  // The lines meet in one point; a zero orientation puts an endpoint there.
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) return SegmentRelation::Touch;
  return SegmentRelation::ProperCross;
}

TriangleLocation locateInTriangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  const int s = orient2dSign(a, b, c);
  if (s == 0) return TriangleLocation::Outside;
  const int o1 = s * orient2dSign(a, b, p), o2 = s * orient2dSign(b, c, p),
            o3 = s * orient2dSign(c, a, p);
  if (o1 < 0 || o2 < 0 || o3 < 0) return TriangleLocation::Outside;
  // On two edge lines at once means on their common vertex.
  const int zeros = (o1 == 0) + (o2 == 0) + (o3 == 0);
  if (zeros == 0) return TriangleLocation::Inside;
  return zeros == 1 ? TriangleLocation::OnEdge : TriangleLocation::OnVertex;
}

bool pointInTriangleStrict(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  return locateInTriangle(a, b, c, p) == TriangleLocation::Inside;
}

}  // namespace fm
