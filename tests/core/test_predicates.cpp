#include <gmpxx.h>

#include <QTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "core/geometry/big_int.h"
#include "core/geometry/predicates.h"

using namespace fm;

namespace {

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kTiniest = std::numeric_limits<double>::denorm_min();

// Portable random numbers: mt19937_64 is fully specified, the distributions of <random> are not.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }  // [0, 1)
  double symmetric() { return 2.0 * unit() - 1.0; }                         // [-1, 1)
  std::int64_t integer(std::int64_t low, std::int64_t high) {
    return low + static_cast<std::int64_t>(engine_() % static_cast<std::uint64_t>(high - low + 1));
  }
  int index(std::size_t size) { return static_cast<int>(engine_() % size); }
  bool oneIn(int n) { return engine_() % static_cast<std::uint64_t>(n) == 0; }

 private:
  std::mt19937_64 engine_;
};

mpq_class rational(double v) {
  return mpq_class(v);  // exact for every finite double, subnormals included
}

mpq_class exactCross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (rational(a.x()) - rational(c.x())) * (rational(b.y()) - rational(c.y())) -
         (rational(a.y()) - rational(c.y())) * (rational(b.x()) - rational(c.x()));
}

int exactOrient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return sgn(exactCross(a, b, c));
}

int exactIncircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const mpq_class adx = rational(a.x()) - rational(d.x()), ady = rational(a.y()) - rational(d.y());
  const mpq_class bdx = rational(b.x()) - rational(d.x()), bdy = rational(b.y()) - rational(d.y());
  const mpq_class cdx = rational(c.x()) - rational(d.x()), cdy = rational(c.y()) - rational(d.y());
  const mpq_class det = (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) +
                        (bdx * bdx + bdy * bdy) * (cdx * ady - cdy * adx) +
                        (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
  return sgn(det);
}

// The plain floating-point determinants, to show how often they get the sign wrong.
double plainIncircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  return (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) +
         (bdx * bdx + bdy * bdy) * (cdx * ady - cdy * adx) +
         (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
}

// Shewchuk's first-stage filters without the underflow guard: what the guard protects against.
// Returns 2 when the filter would pass the call on to the exact stage.
int unguardedOrientFilter(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  const double bound = detail::kOrientBoundA * (std::abs(left) + std::abs(right));
  return det > bound || -det > bound ? sign(det) : 2;
}

int unguardedIncircleFilter(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double aLift = adx * adx + ady * ady, bLift = bdx * bdx + bdy * bdy;
  const double cLift = cdx * cdx + cdy * cdy;
  const double det = plainIncircle(a, b, c, d);
  const double permanent = (std::abs(bdx * cdy) + std::abs(cdx * bdy)) * aLift +
                           (std::abs(cdx * ady) + std::abs(adx * cdy)) * bLift +
                           (std::abs(adx * bdy) + std::abs(bdx * ady)) * cLift;
  const double bound = detail::kIncircleBoundA * permanent;
  return det > bound || -det > bound ? sign(det) : 2;
}

QString hex(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%a", v);  // QString::asprintf has no %a
  return QString::fromLatin1(text);
}

QString describe(std::initializer_list<Vec2> points) {
  QStringList parts;
  for (const Vec2& p : points) parts << QString("(%1, %2)").arg(hex(p.x()), hex(p.y()));
  return "[" + parts.join(", ") + "]";
}

// v moved by |ulps| steps of one ulp, up for ulps > 0 and down for ulps < 0.
double nudge(double v, int ulps) {
  for (int i = 0; i < std::abs(ulps); ++i) v = std::nextafter(v, ulps > 0 ? kMax : -kMax);
  return v;
}

// Counts the cases of one test and keeps the first mismatch for the failure message.
struct Tally {
  explicit Tally(const char* testName) : name(testName) {}

  const char* name;
  long cases = 0;
  long degenerate = 0;  // cases whose exact answer is 0 / on the boundary
  long plainWrong = 0;  // cases where plain floating point gives a wrong sign
  bool comparedWithPlain = false;
  long failures = 0;
  QString firstFailure;

  void fail(const QString& what) {
    if (failures++ == 0) firstFailure = what;
  }
  bool ok() const { return failures == 0; }
  QString message() const {
    return QString("%1 of %2 cases wrong; first: %3").arg(failures).arg(cases).arg(firstFailure);
  }
  void report() const {
    if (comparedWithPlain) {
      qInfo(
          "%s: %ld cases checked against GMP rationals (%ld exactly degenerate; plain floating "
          "point gets %ld signs wrong)",
          name, cases, degenerate, plainWrong);
    } else {
      qInfo("%s: %ld cases checked against GMP rationals (%ld on a boundary)", name, cases,
            degenerate);
    }
  }
};

bool allFinite(std::initializer_list<Vec2> points) {
  return std::all_of(points.begin(), points.end(), [](const Vec2& p) { return p.allFinite(); });
}

void checkOrient(Tally& tally, const Vec2& a, const Vec2& b, const Vec2& c) {
  if (!allFinite({a, b, c}))
    return tally.fail("test generated a non-finite input " + describe({a, b, c}));
  const double value = orient2d(a, b, c);
  const int expected = exactOrient(a, b, c);
  ++tally.cases;
  tally.comparedWithPlain = true;
  if (expected == 0) ++tally.degenerate;
  if (sign(cross(a, b, c)) != expected) ++tally.plainWrong;
  if (sign(value) != expected || !std::isfinite(value) || orient2dSign(a, b, c) != expected) {
    tally.fail(QString("orient2d%1 = %2, exact sign %3")
                   .arg(describe({a, b, c}), hex(value))
                   .arg(expected));
  }
}

void checkIncircle(Tally& tally, const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (!allFinite({a, b, c, d}))
    return tally.fail("test generated a non-finite input " + describe({a, b, c, d}));
  const double value = incircle(a, b, c, d);
  const int expected = exactIncircle(a, b, c, d);
  ++tally.cases;
  tally.comparedWithPlain = true;
  if (expected == 0) ++tally.degenerate;
  if (sign(plainIncircle(a, b, c, d)) != expected) ++tally.plainWrong;
  if (sign(value) != expected || !std::isfinite(value) || incircleSign(a, b, c, d) != expected) {
    tally.fail(QString("incircle%1 = %2, exact sign %3")
                   .arg(describe({a, b, c, d}), hex(value))
                   .arg(expected));
  }
}

// Powers of two from below 1e-300 to above 1e300, including both of those.
std::vector<int> randomTestScales() {
  std::vector<int> scales;
  for (int k = -1060; k <= 1000; k += 20) scales.push_back(k);
  scales.push_back(-997);  // 2^-997 ~ 1e-300
  scales.push_back(996);   // 2^996 ~ 1e300
  return scales;
}

// Translations for points of size 2^scale: none, and offsets 2^1, 2^26 and 2^52 times larger.
std::vector<double> translations(Random& random, int scale) {
  std::vector<double> offsets{0.0};
  for (const int shift : {1, 26, 52}) {
    if (scale + shift > 1015) continue;
    const double sign = random.oneIn(2) ? 1.0 : -1.0;
    offsets.push_back(sign * std::ldexp(1.0 + random.unit(), scale + shift));
  }
  return offsets;
}

// Scales for the constructed degenerate cases: subnormal, the underflow edges of the products,
// 1e-300, ordinary, 1e300 and the overflow edge.
const std::array<int, 23> kConstructionScales{-1074, -1066, -1040, -1000, -997, -800, -560, -540,
                                              -520,  -500,  -300,  -100,  -20,  0,    20,   100,
                                              300,   500,   520,   540,   800,  960,  980};

// Integer lattice points on the circle x^2 + y^2 = r^2.
std::vector<std::array<std::int64_t, 2>> latticeCircle(std::int64_t r) {
  std::vector<std::array<std::int64_t, 2>> points;
  for (std::int64_t x = -r; x <= r; ++x) {
    const std::int64_t y2 = r * r - x * x;
    const auto y = static_cast<std::int64_t>(std::llround(std::sqrt(static_cast<double>(y2))));
    if (y * y != y2) continue;
    points.push_back({x, y});
    if (y != 0) points.push_back({x, -y});
  }
  return points;
}

// --- Independent rational oracles for the derived predicates ---------------------------------

struct RationalPoint {
  mpq_class x, y;
  explicit RationalPoint(const Vec2& p) : x(rational(p.x())), y(rational(p.y())) {}
  bool operator==(const RationalPoint& o) const { return x == o.x && y == o.y; }
};

mpq_class crossOf(const mpq_class& ux, const mpq_class& uy, const mpq_class& vx,
                  const mpq_class& vy) {
  return ux * vy - uy * vx;
}

// p on the closed segment ab by the projection: collinear and 0 <= (p-a).(b-a) <= |b-a|^2.
bool exactPointOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const RationalPoint A(a), B(b), P(p);
  if (A == B) return P == A;
  const mpq_class rx = B.x - A.x, ry = B.y - A.y, px = P.x - A.x, py = P.y - A.y;
  if (crossOf(rx, ry, px, py) != 0) return false;
  const mpq_class t = px * rx + py * ry;
  return t >= 0 && t <= rx * rx + ry * ry;
}

// The relation by solving a + t (b - a) = c + u (d - c) in rationals.
SegmentRelation exactRelation(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const RationalPoint A(a), B(b), C(c), D(d);
  if (A == B && C == D) return A == C ? SegmentRelation::Touch : SegmentRelation::Disjoint;
  if (A == B)
    return exactPointOnSegment(c, d, a) ? SegmentRelation::Touch : SegmentRelation::Disjoint;
  if (C == D)
    return exactPointOnSegment(a, b, c) ? SegmentRelation::Touch : SegmentRelation::Disjoint;
  const mpq_class rx = B.x - A.x, ry = B.y - A.y, sx = D.x - C.x, sy = D.y - C.y;
  const mpq_class qx = C.x - A.x, qy = C.y - A.y;
  const mpq_class denominator = crossOf(rx, ry, sx, sy);
  if (denominator != 0) {
    const mpq_class t = crossOf(qx, qy, sx, sy) / denominator;
    const mpq_class u = crossOf(qx, qy, rx, ry) / denominator;
    if (t < 0 || t > 1 || u < 0 || u > 1) return SegmentRelation::Disjoint;
    if (t > 0 && t < 1 && u > 0 && u < 1) return SegmentRelation::ProperCross;
    return SegmentRelation::Touch;
  }
  if (crossOf(qx, qy, rx, ry) != 0) return SegmentRelation::Disjoint;  // parallel lines
  const mpq_class length2 = rx * rx + ry * ry;
  mpq_class t0 = (qx * rx + qy * ry) / length2;
  mpq_class t1 = ((D.x - A.x) * rx + (D.y - A.y) * ry) / length2;
  if (t0 > t1) std::swap(t0, t1);
  const mpq_class low = t0 > 0 ? t0 : mpq_class(0), high = t1 < 1 ? t1 : mpq_class(1);
  if (low > high) return SegmentRelation::Disjoint;
  return low == high ? SegmentRelation::Touch : SegmentRelation::CollinearOverlap;
}

// Where p lies by its barycentric coordinates, solved in rationals.
TriangleLocation exactLocation(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  const RationalPoint A(a), B(b), C(c), P(p);
  const mpq_class bx = B.x - A.x, by = B.y - A.y, cx = C.x - A.x, cy = C.y - A.y;
  const mpq_class px = P.x - A.x, py = P.y - A.y;
  const mpq_class area = crossOf(bx, by, cx, cy);
  if (area == 0) return TriangleLocation::Outside;
  const mpq_class u = crossOf(px, py, cx, cy) / area;  // weight of b
  const mpq_class v = crossOf(bx, by, px, py) / area;  // weight of c
  const mpq_class w = 1 - u - v;                       // weight of a
  if (u < 0 || v < 0 || w < 0) return TriangleLocation::Outside;
  const int zeros = (u == 0) + (v == 0) + (w == 0);
  if (zeros == 0) return TriangleLocation::Inside;
  return zeros == 1 ? TriangleLocation::OnEdge : TriangleLocation::OnVertex;
}

const char* relationName(SegmentRelation r) {
  switch (r) {
    case SegmentRelation::Disjoint:
      return "Disjoint";
    case SegmentRelation::ProperCross:
      return "ProperCross";
    case SegmentRelation::Touch:
      return "Touch";
    case SegmentRelation::CollinearOverlap:
      return "CollinearOverlap";
  }
  return "?";
}

const char* locationName(TriangleLocation l) {
  switch (l) {
    case TriangleLocation::Outside:
      return "Outside";
    case TriangleLocation::Inside:
      return "Inside";
    case TriangleLocation::OnEdge:
      return "OnEdge";
    case TriangleLocation::OnVertex:
      return "OnVertex";
  }
  return "?";
}

// The relation must not depend on the order of the segments or of their endpoints.
void checkSegments(Tally& tally, const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (!allFinite({a, b, c, d}))
    return tally.fail("test generated a non-finite input " + describe({a, b, c, d}));
  const SegmentRelation expected = exactRelation(a, b, c, d);
  ++tally.cases;
  if (expected == SegmentRelation::Touch || expected == SegmentRelation::CollinearOverlap)
    ++tally.degenerate;
  const std::array<SegmentRelation, 4> got{
      classifySegments(a, b, c, d), classifySegments(b, a, c, d), classifySegments(c, d, a, b),
      classifySegments(d, c, b, a)};
  for (const SegmentRelation r : got) {
    if (r != expected) {
      tally.fail(QString("classifySegments%1 = %2, exact %3")
                     .arg(describe({a, b, c, d}), relationName(r), relationName(expected)));
      return;
    }
  }
  if (segmentsCrossProperly(a, b, c, d) != (expected == SegmentRelation::ProperCross))
    tally.fail("segmentsCrossProperly disagrees on " + describe({a, b, c, d}));
}

void checkLocation(Tally& tally, const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  if (!allFinite({a, b, c, p}))
    return tally.fail("test generated a non-finite input " + describe({a, b, c, p}));
  const TriangleLocation expected = exactLocation(a, b, c, p);
  ++tally.cases;
  if (expected == TriangleLocation::OnEdge || expected == TriangleLocation::OnVertex)
    ++tally.degenerate;
  // Every orientation and rotation of the triangle gives the same answer.
  const std::array<TriangleLocation, 3> got{
      locateInTriangle(a, b, c, p), locateInTriangle(c, b, a, p), locateInTriangle(b, c, a, p)};
  for (const TriangleLocation l : got) {
    if (l != expected) {
      tally.fail(QString("locateInTriangle%1 = %2, exact %3")
                     .arg(describe({a, b, c, p}), locationName(l), locationName(expected)));
      return;
    }
  }
  if (pointInTriangleStrict(a, b, c, p) != (expected == TriangleLocation::Inside))
    tally.fail("pointInTriangleStrict disagrees on " + describe({a, b, c, p}));
}

// A random point of size ~2^scale around offset.
Vec2 randomPoint(Random& random, double offset, int scale) {
  return {offset + std::ldexp(random.symmetric(), scale),
          offset + std::ldexp(random.symmetric(), scale)};
}

// A point on the grid offset + (i/8) 2^scale, |i| <= 8: many exact collinear and cocircular sets.
Vec2 gridPoint(Random& random, double offset, int scale) {
  return {offset + std::ldexp(static_cast<double>(random.integer(-8, 8)) / 8.0, scale),
          offset + std::ldexp(static_cast<double>(random.integer(-8, 8)) / 8.0, scale)};
}

Vec2 nudged(Random& random, const Vec2& p, int maxUlps) {
  return {nudge(p.x(), static_cast<int>(random.integer(-maxUlps, maxUlps))),
          nudge(p.y(), static_cast<int>(random.integer(-maxUlps, maxUlps)))};
}

// A double of random sign and mantissa at a random exponent over the whole range, subnormals
// included; sometimes zero.
double anyMagnitude(Random& random) {
  if (random.oneIn(10)) return 0.0;
  const double v = std::ldexp(1.0 + random.unit(), static_cast<int>(random.integer(-1074, 1022)));
  return random.oneIn(2) ? v : -v;
}

// The same points with each coordinate moved one ulp up and one ulp down, one at a time.
template <typename Check, std::size_t N>
void checkOneUlpOff(std::array<Vec2, N> points, const Check& check) {
  for (std::size_t i = 0; i < N; ++i) {
    for (int axis = 0; axis < 2; ++axis) {
      for (const int direction : {1, -1}) {
        std::array<Vec2, N> moved = points;
        moved[i][axis] = nudge(points[i][axis], direction);
        check(moved);
      }
    }
  }
}

}  // namespace

Q_DECLARE_METATYPE(SegmentRelation)
Q_DECLARE_METATYPE(TriangleLocation)

class TestPredicates : public QObject {
  Q_OBJECT

 private slots:
  void oracleIsExactOnSubnormalsAndExtremes() {
    mpz_class twoTo1074 = 1;
    mpz_mul_2exp(twoTo1074.get_mpz_t(), twoTo1074.get_mpz_t(), 1074);
    QVERIFY(rational(kTiniest) == mpq_class(mpz_class(1), twoTo1074));
    QVERIFY(rational(3 * kTiniest) == mpq_class(mpz_class(3), twoTo1074));
    mpz_class twoTo971 = 1;
    mpz_mul_2exp(twoTo971.get_mpz_t(), twoTo971.get_mpz_t(), 971);
    QVERIFY(rational(kMax) == mpq_class((mpz_class(1) << 53) - 1) * twoTo971);
  }

  void bigIntMatchesGmp() {
    Random random(11);
    long cases = 0;
    for (int i = 0; i < 2000; ++i) {
      // Integers x / 2^granule from doubles of wildly different sizes.
      const int granule = -1074;
      std::array<double, 4> v;
      for (double& x : v) x = anyMagnitude(random);
      std::array<detail::BigInt, 4> big;
      std::array<mpz_class, 4> exact;
      for (std::size_t k = 0; k < 4; ++k) {
        big[k] = detail::BigInt::fromDouble(v[k], granule);
        mpq_class q = rational(v[k]);
        mpz_class shift = 1;
        mpz_mul_2exp(shift.get_mpz_t(), shift.get_mpz_t(), 1074);
        q *= shift;
        QCOMPARE(q.get_den(), mpz_class(1));
        exact[k] = q.get_num();
      }
      const detail::BigInt bigValue = (big[0] - big[1]) * (big[2] + big[3]) - big[1] * big[3];
      const mpz_class exactValue =
          (exact[0] - exact[1]) * (exact[2] + exact[3]) - exact[1] * exact[3];
      QCOMPARE(bigValue.sign(), sgn(exactValue));
      // Rounded to a double (with the 2^-2148 scale folded in), both agree to within rounding.
      const double approx = bigValue.toDouble(2 * granule);
      mpq_class scaled(exactValue);
      mpz_class unscale = 1;
      mpz_mul_2exp(unscale.get_mpz_t(), unscale.get_mpz_t(), 2148);
      scaled /= unscale;
      const double reference = scaled.get_d();
      if (std::isnormal(reference) && std::abs(reference) < kMax / 2) {
        QVERIFY2(std::abs(approx - reference) <= 0x1p-50 * std::abs(reference),
                 qPrintable(QString("%1 vs %2").arg(hex(approx), hex(reference))));
      }
      // Identities that must cancel exactly.
      QCOMPARE((big[0] * big[1] - big[1] * big[0]).sign(), 0);
      QCOMPARE(((big[0] + big[1]) * (big[0] - big[1]) - (big[0] * big[0] - big[1] * big[1])).sign(),
               0);
      cases += 3;
    }
    qInfo("bigIntMatchesGmp: %ld cases", cases);
  }

  void orient2dRandomAtAllScales() {
    Random random(1);
    Tally tally{"orient2dRandomAtAllScales"};
    for (const int scale : randomTestScales()) {
      for (const double offset : translations(random, scale)) {
        for (int i = 0; i < 300; ++i) {
          Vec2 a = randomPoint(random, offset, scale), b = randomPoint(random, offset, scale);
          Vec2 c = randomPoint(random, offset, scale);
          switch (i % 5) {
            case 0:
              break;  // generic
            case 1:   // near the segment ab: c is a rounded point of it, nudged
              c = nudged(random, a + random.unit() * (b - a), 2);
              break;
            case 2:  // near the line ab, beyond the segment too
              c = nudged(random, a + (7.0 * random.unit() - 3.0) * (b - a), 1);
              break;
            case 3:  // lattice points: exact collinear triples are common
              a = gridPoint(random, offset, scale), b = gridPoint(random, offset, scale);
              c = gridPoint(random, offset, scale);
              break;
            case 4:  // a tight cluster far from the origin
              b = a + Vec2(std::ldexp(random.symmetric(), scale - 40),
                           std::ldexp(random.symmetric(), scale - 40));
              c = a + random.unit() * (b - a);
              break;
          }
          checkOrient(tally, a, b, c);
        }
      }
    }
    tally.report();
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
    QVERIFY(tally.cases >= 100000);
    QVERIFY(tally.plainWrong > 0);  // the inputs do reach past what plain floating point decides
  }

  void incircleRandomAtAllScales() {
    Random random(2);
    Tally tally{"incircleRandomAtAllScales"};
    for (const int scale : randomTestScales()) {
      for (const double offset : translations(random, scale)) {
        for (int i = 0; i < 300; ++i) {
          std::array<Vec2, 4> p;
          for (Vec2& q : p) q = randomPoint(random, offset, scale);
          switch (i % 5) {
            case 0:
              break;  // generic
            case 1:   // rounded points of one circle, d nudged
            case 2: {
              const Vec2 centre = randomPoint(random, offset, scale);
              const double radius = std::ldexp(0.25 + random.unit(), scale);
              for (Vec2& q : p) {
                const double angle = 6.283185307179586 * random.unit();
                q = centre + radius * Vec2(std::cos(angle), std::sin(angle));
              }
              if (i % 5 == 2) p[3] = nudged(random, p[3], 3);
              break;
            }
            case 3:  // lattice points: exact cocircular quadruples are common
              for (Vec2& q : p) q = gridPoint(random, offset, scale);
              break;
            case 4:  // d one ulp away from a vertex
              p[3] = nudged(random, p[0], 1);
              break;
          }
          checkIncircle(tally, p[0], p[1], p[2], p[3]);
        }
      }
    }
    tally.report();
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
    QVERIFY(tally.cases >= 100000);
    QVERIFY(tally.plainWrong > 0);
  }

  void orient2dExactlyCollinearAndOneUlpOff() {
    // Lattice points (X + t p, Y + t q) 2^s are exact doubles and exactly collinear. Slopes q/p
    // with p a power of two are dyadic; the others are not.
    Random random(3);
    Tally tally{"orient2dExactlyCollinearAndOneUlpOff"};
    const std::array<std::int64_t, 10> steps{1, 2, 4, 8, 16, 32, 3, 5, 7, 11};
    long zerosChecked = 0;
    for (const int scale : kConstructionScales) {
      for (int trial = 0; trial < 250; ++trial) {
        const std::int64_t span = scale >= 960 ? (std::int64_t{1} << 20) : (std::int64_t{1} << 40);
        const std::int64_t reach = trial % 2 == 0 ? span : 1024;
        const std::int64_t x0 = random.integer(-reach, reach), y0 = random.integer(-reach, reach);
        const std::int64_t p = steps[random.index(steps.size())] * (random.oneIn(2) ? 1 : -1);
        const std::int64_t q = random.integer(-9, 9);
        std::array<Vec2, 3> points;
        for (int k = 0; k < 3; ++k) {
          const std::int64_t t = random.integer(-1024, 1024);
          points[k] = Vec2(std::ldexp(static_cast<double>(x0 + t * p), scale),
                           std::ldexp(static_cast<double>(y0 + t * q), scale));
        }
        const auto& [a, b, c] = points;
        for (const auto& [u, v, w] :
             {std::array{a, b, c}, std::array{b, c, a}, std::array{c, a, b}, std::array{b, a, c},
              std::array{a, c, b}, std::array{c, b, a}}) {
          QCOMPARE(orient2d(u, v, w), 0.0);
          checkOrient(tally, u, v, w);
          ++zerosChecked;
        }
        checkOneUlpOff(points,
                       [&](const std::array<Vec2, 3>& m) { checkOrient(tally, m[0], m[1], m[2]); });
      }
    }
    // Points m (p, q) 2^e on a line through the origin at very different distances e: exactly
    // collinear, but their differences round, so the exact stage's tail terms decide.
    for (const int scale : {-1000, -500, -100, 0, 100, 500, 900}) {
      for (int trial = 0; trial < 400; ++trial) {
        const std::int64_t p = random.integer(1, 99), q = random.integer(-99, 99);
        std::array<Vec2, 3> points;
        for (Vec2& point : points) {
          const auto m = static_cast<double>(random.integer(1, std::int64_t{1} << 44));
          const int e = scale + static_cast<int>(random.integer(-60, 60));
          point = Vec2(std::ldexp(m * static_cast<double>(p), e),
                       std::ldexp(m * static_cast<double>(q), e));
        }
        QCOMPARE(orient2d(points[0], points[1], points[2]), 0.0);
        checkOrient(tally, points[0], points[1], points[2]);
        ++zerosChecked;
        checkOneUlpOff(points,
                       [&](const std::array<Vec2, 3>& m) { checkOrient(tally, m[0], m[1], m[2]); });
      }
    }
    tally.report();
    qInfo("  of which %ld exactly collinear permutations", zerosChecked);
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
  }

  void incircleExactlyCocircularAndOneUlpOff() {
    // Integer points on x^2 + y^2 = r^2 around an integer centre, times 2^s: exact and cocircular.
    Random random(4);
    Tally tally{"incircleExactlyCocircularAndOneUlpOff"};
    std::vector<std::vector<std::array<std::int64_t, 2>>> circles;
    for (const std::int64_t r : {5, 25, 65, 325, 1105, 5525}) circles.push_back(latticeCircle(r));
    QCOMPARE(circles[0].size(), std::size_t{12});  // (0, ±5), (±5, 0), (±3, ±4), (±4, ±3)
    long zerosChecked = 0;
    for (const int scale : kConstructionScales) {
      for (int trial = 0; trial < 150; ++trial) {
        const auto& circle = circles[random.index(circles.size())];
        const std::int64_t span = scale >= 960 ? (std::int64_t{1} << 20) : (std::int64_t{1} << 40);
        const std::int64_t reach = trial % 2 == 0 ? span : 64;
        const std::int64_t cx = random.integer(-reach, reach), cy = random.integer(-reach, reach);
        std::array<int, 4> picks{};
        for (int k = 0; k < 4; ++k) {
          bool repeated = true;
          while (repeated) {
            picks[k] = random.index(circle.size());
            repeated = std::find(picks.begin(), picks.begin() + k, picks[k]) != picks.begin() + k;
          }
        }
        std::array<Vec2, 4> points;
        for (int k = 0; k < 4; ++k) {
          points[k] = Vec2(std::ldexp(static_cast<double>(cx + circle[picks[k]][0]), scale),
                           std::ldexp(static_cast<double>(cy + circle[picks[k]][1]), scale));
        }
        const auto& [a, b, c, d] = points;
        for (const auto& p : {std::array{a, b, c, d}, std::array{b, a, c, d},
                              std::array{d, c, b, a}, std::array{c, d, a, b}}) {
          QCOMPARE(incircle(p[0], p[1], p[2], p[3]), 0.0);
          checkIncircle(tally, p[0], p[1], p[2], p[3]);
          ++zerosChecked;
        }
        checkOneUlpOff(points, [&](const std::array<Vec2, 4>& m) {
          checkIncircle(tally, m[0], m[1], m[2], m[3]);
        });
      }
    }
    tally.report();
    qInfo("  of which %ld exactly cocircular quadruples", zerosChecked);
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
  }

  void mixedMagnitudesInOneCall() {
    Random random(5);
    Tally orientTally{"mixedMagnitudesInOneCall (orient2d)"};
    Tally incircleTally{"mixedMagnitudesInOneCall (incircle)"};

    // Every combination of 0, ±1e-300 and ±1e300 for the six coordinates of orient2d.
    const std::array<double, 5> extremes{0.0, 1e-300, -1e-300, 1e300, -1e300};
    for (int code = 0; code < 15625; ++code) {
      std::array<double, 6> v;
      for (int k = 0, rest = code; k < 6; ++k, rest /= 5) v[k] = extremes[rest % 5];
      checkOrient(orientTally, {v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]});
    }
    // Random draws from a wider set of extremes for incircle's eight.
    const std::array<double, 11> moreExtremes{0.0,  1e-300,   -1e-300,   1e300, -1e300, 1.0,
                                              -1.0, kTiniest, -kTiniest, kMax,  -kMax};
    for (int i = 0; i < 10000; ++i) {
      std::array<Vec2, 4> p;
      for (Vec2& q : p)
        q = Vec2(moreExtremes[random.index(moreExtremes.size())],
                 moreExtremes[random.index(moreExtremes.size())]);
      checkIncircle(incircleTally, p[0], p[1], p[2], p[3]);
    }
    // Coordinates at independent random exponents over the whole range.
    for (int i = 0; i < 20000; ++i) {
      std::array<Vec2, 4> p;
      for (Vec2& q : p) q = Vec2(anyMagnitude(random), anyMagnitude(random));
      if (random.oneIn(4)) {  // near-degenerate, without an overflowing difference
        const double t = random.unit();
        p[2] = (1.0 - t) * p[0] + t * p[1];
      }
      checkOrient(orientTally, p[0], p[1], p[2]);
      checkIncircle(incircleTally, p[0], p[1], p[2], p[3]);
    }
    // Exactly collinear through the origin, 1e-300 next to 1e300: c = 0, b tiny, a = 2^j b huge;
    // then one ulp off. The one-ulp moves of 0 are to the smallest subnormal.
    for (int i = 0; i < 1000; ++i) {
      const Vec2 b(std::ldexp(random.symmetric(), static_cast<int>(random.integer(-1040, -900))),
                   std::ldexp(random.symmetric(), static_cast<int>(random.integer(-1040, -900))));
      const int j = static_cast<int>(random.integer(1200, 1900));
      const Vec2 a(std::ldexp(b.x(), j), std::ldexp(b.y(), j));
      if (!std::isfinite(a.x()) || !std::isfinite(a.y())) continue;
      const std::array<Vec2, 3> points{a, b, Vec2(0.0, 0.0)};
      QCOMPARE(orient2d(a, b, points[2]), 0.0);
      checkOrient(orientTally, a, b, points[2]);
      checkOneUlpOff(points, [&](const std::array<Vec2, 3>& m) {
        checkOrient(orientTally, m[0], m[1], m[2]);
      });
    }
    // A huge triangle with a tiny one near the query point, and the reverse.
    for (int i = 0; i < 5000; ++i) {
      const Vec2 d = randomPoint(random, 0.0, static_cast<int>(random.integer(-1000, -400)));
      const int small = static_cast<int>(random.integer(-1074, -500));
      const int large = static_cast<int>(random.integer(100, 1000));
      const Vec2 a = randomPoint(random, 0.0, large);
      const Vec2 b =
          d + Vec2(std::ldexp(random.symmetric(), small), std::ldexp(random.symmetric(), small));
      const Vec2 c = random.oneIn(2) ? randomPoint(random, 0.0, large)
                                     : d + Vec2(std::ldexp(random.symmetric(), small), 0.0);
      checkIncircle(incircleTally, a, b, c, d);
      checkOrient(orientTally, a, b, d);
      checkOrient(orientTally, b, c, d);
    }
    orientTally.report();
    incircleTally.report();
    QVERIFY2(orientTally.ok(), qPrintable(orientTally.message()));
    QVERIFY2(incircleTally.ok(), qPrintable(incircleTally.message()));
  }

  void nearOverflow() {
    Random random(6);
    Tally orientTally{"nearOverflow (orient2d)"};
    Tally incircleTally{"nearOverflow (incircle)"};
    // Differences, products and lifts all overflow in the filter.
    const auto huge = [&] {
      const double v = std::min(
          kMax, std::ldexp(1.0 + random.unit(), static_cast<int>(random.integer(1010, 1023))));
      return random.oneIn(2) ? v : -v;
    };
    for (int i = 0; i < 10000; ++i) {
      std::array<Vec2, 4> p;
      for (Vec2& q : p) q = Vec2(huge(), huge());
      if (i % 3 == 1) {  // on the segment, without forming the overflowing difference
        const double t = random.unit();
        p[2] = (1.0 - t) * p[0] + t * p[1];
      }
      if (i % 3 == 2) p[3] = nudged(random, p[0], 2);
      checkOrient(orientTally, p[0], p[1], p[2]);
      checkIncircle(incircleTally, p[0], p[1], p[2], p[3]);
    }
    // Exactly collinear and cocircular at the very top of the range, then one ulp off.
    const std::array<Vec2, 3> diagonal{Vec2(kMax, kMax), Vec2(-kMax, -kMax), Vec2(0.0, 0.0)};
    QCOMPARE(orient2d(diagonal[0], diagonal[1], diagonal[2]), 0.0);
    checkOneUlpOff(diagonal, [&](const std::array<Vec2, 3>& m) {
      checkOrient(orientTally, m[0], m[1], m[2]);
    });
    const std::array<Vec2, 3> edge{Vec2(kMax, -kMax), Vec2(-kMax, kMax), Vec2(kMax / 2, -kMax / 2)};
    QCOMPARE(orient2d(edge[0], edge[1], edge[2]), 0.0);
    checkOneUlpOff(
        edge, [&](const std::array<Vec2, 3>& m) { checkOrient(orientTally, m[0], m[1], m[2]); });
    const double r = std::ldexp(1.0, 1023);
    const std::array<Vec2, 4> square{Vec2(r, 0), Vec2(0, r), Vec2(-r, 0), Vec2(0, -r)};
    QCOMPARE(incircle(square[0], square[1], square[2], square[3]), 0.0);
    checkOneUlpOff(square, [&](const std::array<Vec2, 4>& m) {
      checkIncircle(incircleTally, m[0], m[1], m[2], m[3]);
    });
    const std::array<Vec2, 4> corners{Vec2(kMax, kMax), Vec2(-kMax, kMax), Vec2(-kMax, -kMax),
                                      Vec2(kMax, -kMax)};
    QCOMPARE(incircle(corners[0], corners[1], corners[2], corners[3]), 0.0);
    checkOneUlpOff(corners, [&](const std::array<Vec2, 4>& m) {
      checkIncircle(incircleTally, m[0], m[1], m[2], m[3]);
    });
    orientTally.report();
    incircleTally.report();
    QVERIFY2(orientTally.ok(), qPrintable(orientTally.message()));
    QVERIFY2(incircleTally.ok(), qPrintable(incircleTally.message()));
  }

  void nearUnderflow() {
    Random random(7);
    Tally orientTally{"nearUnderflow (orient2d)"};
    Tally incircleTally{"nearUnderflow (incircle)"};
    // Subnormal coordinates, and the smallest normals next to them.
    const auto tiny = [&] {
      if (random.oneIn(2))
        return static_cast<double>(random.integer(-(1 << 20), 1 << 20)) * kTiniest;
      return std::ldexp(random.symmetric(), static_cast<int>(random.integer(-1022, -990)));
    };
    for (int i = 0; i < 10000; ++i) {
      std::array<Vec2, 4> p;
      for (Vec2& q : p) q = Vec2(tiny(), tiny());
      if (i % 3 == 1) p[2] = p[0] + random.unit() * (p[1] - p[0]);
      if (i % 3 == 2) p[3] = nudged(random, p[0], 2);
      checkOrient(orientTally, p[0], p[1], p[2]);
      checkIncircle(incircleTally, p[0], p[1], p[2], p[3]);
    }
    orientTally.report();
    incircleTally.report();
    QVERIFY2(orientTally.ok(), qPrintable(orientTally.message()));
    QVERIFY2(incircleTally.ok(), qPrintable(incircleTally.message()));
  }

  void filterFallsThroughWhenProductsUnderflow() {
    // Calls whose products land in the subnormal range. Shewchuk's filter without the underflow
    // guard decides some of them with the wrong sign (its bound underflows to zero while the
    // determinant is a rounding artefact of one subnormal ulp); the guarded filter must not.
    struct OrientWitness {
      Vec2 a, b, c;
      int sign;
    };
    const std::array<OrientWitness, 3> orientWitnesses{{
        {{-0x1.ed695996914fp-515, 0x1.d36865d7b9d1p-514},
         {-0x1.59c37b29ddecep-514, 0x1.478a8c4da722p-513},
         {-0x1.59fba9ac216d8p-560, 0x1.4a903fe228cbep-559},
         -1},
        {{-0x1.7091ceb6a9accp-514, -0x1.02de7661dce2cp-513},
         {-0x1.3885a30bc4a9ap-513, -0x1.b701b9bbb134dp-513},
         {-0x1.464f258991cacp-559, -0x1.c7b917707e4ap-559},
         -1},
        {{0x1.f8f0785007ceap-513, 0x1.4ee8eee474b8cp-514},
         {0x1.e846446b5fb91p-512, 0x1.43db4c980836dp-513},
         {0x1.8bded5fc11068p-558, 0x1.056faa9e28668p-559},
         -1},
    }};
    for (const auto& w : orientWitnesses) {
      QCOMPARE(exactOrient(w.a, w.b, w.c), w.sign);
      QCOMPARE(unguardedOrientFilter(w.a, w.b, w.c), -w.sign);
      QCOMPARE(orient2dSign(w.a, w.b, w.c), w.sign);
    }
    struct IncircleWitness {
      Vec2 a, b, c, d;
      int sign;
    };
    const std::array<IncircleWitness, 2> incircleWitnesses{{
        {{0x1.6fd72eb8daacep-262, -0x1.c8be992e84e9dp-263},
         {0x1.7c097f206a6eap-263, 0x1.aff86a28ad4dp-267},
         {0x1.cba6db432c50bp-264, -0x1.e641715b44566p-262},
         {0x1.f2b3c58a799eap-308, 0x1.2cb3083c5c8b2p-308},
         -1},
        {{-0x1.7de4b7135dc83p-260, 0x1.0a6452b97790cp-260},
         {-0x1.2a243f328259cp-260, 0x1.b70b8d44b69e8p-264},
         {-0x1.e424497b00c98p-262, 0x1.dc5adf5674954p-260},
         {-0x1.08966b496d22cp-307, 0x1.82f27d706da3ap-306},
         1},
    }};
    for (const auto& w : incircleWitnesses) {
      QCOMPARE(exactIncircle(w.a, w.b, w.c, w.d), w.sign);
      QCOMPARE(unguardedIncircleFilter(w.a, w.b, w.c, w.d), -w.sign);
      QCOMPARE(incircleSign(w.a, w.b, w.c, w.d), w.sign);
    }

    // The same hazard at random: points near a line or circle through a point close to the
    // origin, at the scales where the products straddle 2^-1022.
    Random random(8);
    Tally orientTally{"filterFallsThroughWhenProductsUnderflow (orient2d)"};
    Tally incircleTally{"filterFallsThroughWhenProductsUnderflow (incircle)"};
    long orientUnguardedWrong = 0, incircleUnguardedWrong = 0;
    for (int i = 0; i < 30000; ++i) {
      const int scale = static_cast<int>(random.integer(-516, -508));
      const Vec2 a(std::ldexp(random.symmetric(), scale), std::ldexp(random.symmetric(), scale));
      const Vec2 b = (0.5 + 1.5 * random.unit()) * a;
      const Vec2 c(std::ldexp(random.symmetric(), scale - 45),
                   std::ldexp(random.symmetric(), scale - 45));
      checkOrient(orientTally, a, b, c);
      const int unguarded = unguardedOrientFilter(a, b, c);
      if (unguarded != 2 && unguarded != exactOrient(a, b, c)) ++orientUnguardedWrong;
    }
    for (int i = 0; i < 30000; ++i) {
      const int scale = static_cast<int>(random.integer(-262, -254));
      const double angle = 6.283185307179586 * random.unit();
      const Vec2 centre(std::ldexp(std::cos(angle), scale), std::ldexp(std::sin(angle), scale));
      const double radius = centre.norm();  // the circle passes near the origin
      std::array<Vec2, 3> p;
      for (Vec2& q : p) {
        const double t = 6.283185307179586 * random.unit();
        q = centre + radius * Vec2(std::cos(t), std::sin(t));
      }
      const Vec2 d(std::ldexp(random.symmetric(), scale - 45),
                   std::ldexp(random.symmetric(), scale - 45));
      checkIncircle(incircleTally, p[0], p[1], p[2], d);
      const int unguarded = unguardedIncircleFilter(p[0], p[1], p[2], d);
      if (unguarded != 2 && unguarded != exactIncircle(p[0], p[1], p[2], d))
        ++incircleUnguardedWrong;
    }
    orientTally.report();
    incircleTally.report();
    qInfo("  the unguarded filter would have decided %ld orient2d and %ld incircle of them wrongly",
          orientUnguardedWrong, incircleUnguardedWrong);
    QVERIFY2(orientTally.ok(), qPrintable(orientTally.message()));
    QVERIFY2(incircleTally.ok(), qPrintable(incircleTally.message()));
    QVERIFY(incircleUnguardedWrong > 0);
  }

  void nonFiniteInputGivesNaN() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QVERIFY(std::isnan(orient2d({0, 0}, {1, 0}, {nan, 1})));
    QVERIFY(std::isnan(orient2d({0, 0}, {inf, 0}, {0, 1})));
    QVERIFY(std::isnan(incircle({0, 0}, {1, 0}, {0, 1}, {-inf, 0})));
    QCOMPARE(orient2dSign({0, 0}, {1, 0}, {nan, 1}), 0);
    QCOMPARE(incircleSign({nan, 0}, {1, 0}, {0, 1}, {0.5, 0.5}), 0);
  }

  void classifySegmentsByHand_data() {
    QTest::addColumn<QPointF>("a");
    QTest::addColumn<QPointF>("b");
    QTest::addColumn<QPointF>("c");
    QTest::addColumn<QPointF>("d");
    QTest::addColumn<SegmentRelation>("expected");
    using R = SegmentRelation;
    const double up = std::nextafter(0.0, 1.0);
    const double halfUp = std::nextafter(0.5, 1.0);
    const auto row = [](const char* name, QPointF a, QPointF b, QPointF c, QPointF d, R r) {
      QTest::newRow(name) << a << b << c << d << r;
    };
    row("X crossing", {0, 0}, {2, 2}, {0, 2}, {2, 0}, R::ProperCross);
    row("crossing at an inexact point", {0, 0}, {3, 1}, {0, 1}, {3, 0}, R::ProperCross);
    row("T junction", {0, 0}, {2, 0}, {1, 0}, {1, 1}, R::Touch);
    row("T junction from below", {0, 0}, {2, 0}, {1, -1}, {1, 0}, R::Touch);
    row("shared endpoint at an angle", {0, 0}, {1, 0}, {1, 0}, {1, 1}, R::Touch);
    row("shared endpoint, collinear, opposite ways", {0, 0}, {1, 0}, {1, 0}, {2, 0}, R::Touch);
    row("shared endpoint, collinear, same way", {0, 0}, {2, 0}, {0, 0}, {1, 0},
        R::CollinearOverlap);
    row("collinear, apart", {0, 0}, {1, 0}, {2, 0}, {3, 0}, R::Disjoint);
    row("collinear on a slant, apart", {0, 0}, {1, 1}, {2, 2}, {3, 3}, R::Disjoint);
    row("collinear on a slant, end to end", {0, 0}, {1, 1}, {1, 1}, {3, 3}, R::Touch);
    row("collinear, partial overlap", {0, 0}, {2, 0}, {1, 0}, {3, 0}, R::CollinearOverlap);
    row("collinear, one inside the other", {0, 0}, {3, 3}, {1, 1}, {2, 2}, R::CollinearOverlap);
    row("identical", {0, 0}, {1, 2}, {0, 0}, {1, 2}, R::CollinearOverlap);
    row("identical, reversed", {0, 0}, {1, 2}, {1, 2}, {0, 0}, R::CollinearOverlap);
    row("vertical, overlapping", {0, 0}, {0, 2}, {0, 1}, {0, 3}, R::CollinearOverlap);
    row("vertical, end to end", {0, 0}, {0, 1}, {0, 1}, {0, 3}, R::Touch);
    row("vertical, apart", {0, 0}, {0, 1}, {0, 2}, {0, 3}, R::Disjoint);
    row("parallel", {0, 0}, {1, 0}, {0, 1}, {1, 1}, R::Disjoint);
    row("lines meet outside both", {0, 0}, {1, 0}, {2, 1}, {2, 2}, R::Disjoint);
    row("lines meet inside one only", {0, 0}, {4, 0}, {1, 1}, {1, 3}, R::Disjoint);
    row("point in the interior", {1, 1}, {1, 1}, {0, 0}, {2, 2}, R::Touch);
    row("point at an endpoint", {0, 0}, {0, 0}, {0, 0}, {1, 0}, R::Touch);
    row("point on the line, beyond", {3, 3}, {3, 3}, {0, 0}, {2, 2}, R::Disjoint);
    row("point off the line", {1, 2}, {1, 2}, {0, 0}, {2, 2}, R::Disjoint);
    row("two equal points", {1, 1}, {1, 1}, {1, 1}, {1, 1}, R::Touch);
    row("two different points", {1, 1}, {1, 1}, {1, 2}, {1, 2}, R::Disjoint);
    row("point one ulp off the interior", {0.5, halfUp}, {0.5, halfUp}, {0, 0}, {1, 1},
        R::Disjoint);
    row("endpoint one ulp short", {0, 0}, {2, 0}, {1, up}, {1, 1}, R::Disjoint);
    row("endpoint one ulp through", {0, 0}, {2, 0}, {1, -up}, {1, 1}, R::ProperCross);
    row("tiny X crossing", {0, 0}, {2e-300, 2e-300}, {0, 2e-300}, {2e-300, 0}, R::ProperCross);
    row("huge T junction", {0, 0}, {2e300, 0}, {1e300, 0}, {1e300, 1e300}, R::Touch);
    row("tiny point on a huge segment", {-1e300, -1e300}, {1e300, 1e300}, {1e-300, 1e-300},
        {1e-300, 1e-300}, R::Touch);
    row("tiny point off a huge segment", {-1e300, -1e300}, {1e300, 1e300}, {1e-300, 2e-300},
        {1e-300, 2e-300}, R::Disjoint);
    row("huge and tiny collinear overlap", {-1e300, 0}, {1e300, 0}, {1e-300, 0}, {1, 0},
        R::CollinearOverlap);
    row("huge segment just missing a tiny one", {-1e300, -1e300}, {1e300, 1e300}, {2e-300, 0},
        {1e-300, 0.9e-300}, R::Disjoint);
  }

  void classifySegmentsByHand() {
    QFETCH(QPointF, a);
    QFETCH(QPointF, b);
    QFETCH(QPointF, c);
    QFETCH(QPointF, d);
    QFETCH(SegmentRelation, expected);
    const Vec2 va(a.x(), a.y()), vb(b.x(), b.y()), vc(c.x(), c.y()), vd(d.x(), d.y());
    QCOMPARE(exactRelation(va, vb, vc, vd), expected);  // the oracle agrees with the table
    Tally tally{"classifySegmentsByHand"};
    checkSegments(tally, va, vb, vc, vd);
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
  }

  void classifySegmentsNearDegenerate() {
    Random random(9);
    Tally tally{"classifySegmentsNearDegenerate"};
    for (const int scale : {-1074, -1000, -540, -300, -20, 0, 30, 300, 540, 1000}) {
      const double offset =
          random.oneIn(2) ? 0.0 : std::ldexp(1.0 + random.unit(), std::min(scale + 20, 1010));
      for (int i = 0; i < 2000; ++i) {
        Vec2 a = randomPoint(random, offset, scale), b = randomPoint(random, offset, scale);
        Vec2 c = randomPoint(random, offset, scale), d = randomPoint(random, offset, scale);
        switch (i % 6) {
          case 0:
            break;  // generic
          case 1:   // lattice: shared endpoints, collinear runs, zero length
            a = gridPoint(random, offset, scale), b = gridPoint(random, offset, scale);
            c = gridPoint(random, offset, scale), d = gridPoint(random, offset, scale);
            break;
          case 2:  // an endpoint on (or one ulp off) the other segment
            c = nudged(random, a + random.unit() * (b - a), 1);
            break;
          case 3:  // both endpoints near the line ab: collinear overlaps and near misses
            c = nudged(random, a + (3.0 * random.unit() - 1.0) * (b - a), 1);
            d = nudged(random, a + (3.0 * random.unit() - 1.0) * (b - a), 1);
            break;
          case 4:  // a shared endpoint
            c = random.oneIn(2) ? a : b;
            if (random.oneIn(2)) d = nudged(random, a + (3.0 * random.unit() - 1.0) * (b - a), 1);
            break;
          case 5:  // zero-length segments on, near or off the other one
            d = c = random.oneIn(2) ? nudged(random, a + random.unit() * (b - a), 1) : c;
            if (random.oneIn(3)) b = a;
            break;
        }
        checkSegments(tally, a, b, c, d);
      }
    }
    tally.report();
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
  }

  void pointOnSegmentCases() {
    QVERIFY(pointOnSegment({0, 0}, {2, 2}, {1, 1}));
    QVERIFY(pointOnSegment({0, 0}, {2, 2}, {0, 0}));
    QVERIFY(pointOnSegment({0, 0}, {2, 2}, {2, 2}));
    QVERIFY(!pointOnSegment({0, 0}, {2, 2}, {3, 3}));
    QVERIFY(!pointOnSegment({0, 0}, {2, 2}, {1, std::nextafter(1.0, 2.0)}));
    QVERIFY(pointOnSegment({1, 1}, {1, 1}, {1, 1}));
    QVERIFY(!pointOnSegment({1, 1}, {1, 1}, {1, std::nextafter(1.0, 2.0)}));
    QVERIFY(pointOnSegment({0, 0}, {0, 5}, {0, 3}));
    QVERIFY(pointOnSegment({-1e300, -1e300}, {1e300, 1e300}, {1e-300, 1e-300}));
    QVERIFY(
        !pointOnSegment({-1e300, -1e300}, {1e300, 1e300}, {1e-300, std::nextafter(1e-300, 1.0)}));

    Random random(10);
    Tally tally{"pointOnSegmentNearDegenerate"};
    for (const int scale : {-1074, -1000, -540, -20, 0, 30, 540, 1000}) {
      for (int i = 0; i < 2000; ++i) {
        const Vec2 a = i % 3 == 0 ? gridPoint(random, 0.0, scale) : randomPoint(random, 0.0, scale);
        const Vec2 b = i % 7 == 0 ? a
                                  : (i % 3 == 0 ? gridPoint(random, 0.0, scale)
                                                : randomPoint(random, 0.0, scale));
        const Vec2 p = i % 3 == 0 ? gridPoint(random, 0.0, scale)
                                  : nudged(random, a + (1.4 * random.unit() - 0.2) * (b - a), 1);
        const bool expected = exactPointOnSegment(a, b, p);
        ++tally.cases;
        if (expected) ++tally.degenerate;
        if (pointOnSegment(a, b, p) != expected || pointOnSegment(b, a, p) != expected)
          tally.fail("pointOnSegment" + describe({a, b, p}));
      }
    }
    tally.report();
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
    QVERIFY(tally.degenerate > 400);  // the generator does reach the boundary
  }

  void locateInTriangleByHand_data() {
    QTest::addColumn<QPointF>("a");
    QTest::addColumn<QPointF>("b");
    QTest::addColumn<QPointF>("c");
    QTest::addColumn<QPointF>("p");
    QTest::addColumn<TriangleLocation>("expected");
    using L = TriangleLocation;
    const double up = std::nextafter(0.0, 1.0);
    const auto row = [](const char* name, QPointF a, QPointF b, QPointF c, QPointF p, L l) {
      QTest::newRow(name) << a << b << c << p << l;
    };
    row("inside", {0, 0}, {4, 0}, {0, 4}, {1, 1}, L::Inside);
    row("inside, clockwise triangle", {0, 0}, {0, 4}, {4, 0}, {1, 1}, L::Inside);
    row("outside", {0, 0}, {4, 0}, {0, 4}, {3, 3}, L::Outside);
    row("on the bottom edge", {0, 0}, {4, 0}, {0, 4}, {2, 0}, L::OnEdge);
    row("on the hypotenuse", {0, 0}, {4, 0}, {0, 4}, {2, 2}, L::OnEdge);
    row("on the left edge", {0, 0}, {4, 0}, {0, 4}, {0, 1}, L::OnEdge);
    row("at a vertex", {0, 0}, {4, 0}, {0, 4}, {4, 0}, L::OnVertex);
    row("one ulp below an edge", {0, 0}, {4, 0}, {0, 4}, {2, -up}, L::Outside);
    row("one ulp above an edge", {0, 0}, {4, 0}, {0, 4}, {2, up}, L::Inside);
    row("on an edge's line, beyond", {0, 0}, {4, 0}, {0, 4}, {5, 0}, L::Outside);
    row("degenerate triangle, point on it", {0, 0}, {1, 1}, {2, 2}, {1, 1}, L::Outside);
    row("degenerate triangle, point off it", {0, 0}, {1, 1}, {2, 2}, {1, 0}, L::Outside);
    row("all corners equal", {1, 1}, {1, 1}, {1, 1}, {1, 1}, L::Outside);
    row("tiny triangle, inside", {0, 0}, {4e-300, 0}, {0, 4e-300}, {1e-300, 1e-300}, L::Inside);
    row("huge triangle, tiny point on an edge", {-1e300, 0}, {1e300, 0}, {0, 1e300}, {1e-300, 0},
        L::OnEdge);
    row("huge triangle, tiny point just below an edge", {-1e300, 0}, {1e300, 0}, {0, 1e300},
        {1e-300, -up}, L::Outside);
  }

  void locateInTriangleByHand() {
    QFETCH(QPointF, a);
    QFETCH(QPointF, b);
    QFETCH(QPointF, c);
    QFETCH(QPointF, p);
    QFETCH(TriangleLocation, expected);
    const Vec2 va(a.x(), a.y()), vb(b.x(), b.y()), vc(c.x(), c.y()), vp(p.x(), p.y());
    QCOMPARE(exactLocation(va, vb, vc, vp), expected);
    Tally tally{"locateInTriangleByHand"};
    checkLocation(tally, va, vb, vc, vp);
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
  }

  void locateInTriangleNearDegenerate() {
    Random random(12);
    Tally tally{"locateInTriangleNearDegenerate"};
    for (const int scale : {-1074, -1000, -540, -300, -20, 0, 30, 300, 540, 1000}) {
      const double offset =
          random.oneIn(2) ? 0.0 : std::ldexp(1.0 + random.unit(), std::min(scale + 20, 1010));
      for (int i = 0; i < 2000; ++i) {
        Vec2 a = randomPoint(random, offset, scale), b = randomPoint(random, offset, scale);
        Vec2 c = randomPoint(random, offset, scale), p = randomPoint(random, offset, scale);
        switch (i % 5) {
          case 0:
            break;  // generic
          case 1:   // lattice: points on edges and vertices, degenerate triangles
            a = gridPoint(random, offset, scale), b = gridPoint(random, offset, scale);
            c = gridPoint(random, offset, scale), p = gridPoint(random, offset, scale);
            break;
          case 2:  // p on or one ulp off an edge
            p = nudged(random, a + random.unit() * (b - a), 1);
            break;
          case 3:  // p at or one ulp off a vertex
            p = nudged(random, c, 1);
            break;
          case 4:  // a nearly degenerate triangle
            c = nudged(random, a + (3.0 * random.unit() - 1.0) * (b - a), 1);
            p = random.oneIn(2) ? nudged(random, a + random.unit() * (b - a), 1) : p;
            break;
        }
        checkLocation(tally, a, b, c, p);
      }
    }
    tally.report();
    QVERIFY2(tally.ok(), qPrintable(tally.message()));
  }
};

QTEST_APPLESS_MAIN(TestPredicates)
#include "test_predicates.moc"
