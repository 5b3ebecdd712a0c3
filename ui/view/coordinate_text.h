#pragma once

#include <QRegularExpression>
#include <QString>
#include <algorithm>
#include <cmath>

namespace fm::ui {

// Coordinates as the view's scale needs them: enough decimals to tell neighbouring pixels apart
// (worldPerPixel: the view's), not the 17 digits that round-trip a double (those stay in the
// command line's --json).
inline int coordinateDecimals(double worldPerPixel) {
  if (!(worldPerPixel > 0) || !std::isfinite(worldPerPixel)) return 6;
  return std::clamp(static_cast<int>(std::ceil(-std::log10(worldPerPixel))), 0, 12);
}

// Fixed decimals (a readout that does not jump about as the cursor moves).
inline QString formatCoordinate(double value, double worldPerPixel) {
  return QString::number(value, 'f', coordinateDecimals(worldPerPixel));
}

// A message's points "(x, y)" with their numbers rounded to the view's scale, trailing zeros
// dropped; everything else as it was.
inline QString roundCoordinates(const QString& text, double worldPerPixel) {
  static const QRegularExpression point(QStringLiteral(
      R"(\((-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?), (-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)\))"));
  const int decimals = coordinateDecimals(worldPerPixel);
  auto rounded = [decimals](const QString& number) {
    bool ok = false;
    const double v = number.toDouble(&ok);
    if (!ok) return number;
    QString r = QString::number(v, 'f', decimals);
    if (r.contains('.')) {
      while (r.endsWith('0')) r.chop(1);
      if (r.endsWith('.')) r.chop(1);
    }
    if (r == QLatin1String("-0")) r = QStringLiteral("0");
    return r;
  };
  QString out;
  qsizetype last = 0;
  auto it = point.globalMatch(text);
  while (it.hasNext()) {
    const QRegularExpressionMatch m = it.next();
    out += text.mid(last, m.capturedStart() - last);
    out += QStringLiteral("(%1, %2)").arg(rounded(m.captured(1)), rounded(m.captured(2)));
    last = m.capturedEnd();
  }
  out += text.mid(last);
  return out;
}

}  // namespace fm::ui
