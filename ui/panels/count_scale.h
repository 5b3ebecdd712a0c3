#pragma once

#include <QCoreApplication>
#include <QString>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace fm::ui {

// How a histogram's bar heights follow its counts. Linear hides a few hundred poor triangles
// beside tens of thousands of good ones; the square root (the default) and the logarithm keep
// them in sight.
enum class CountScale { Linear, SquareRoot, Log };

struct CountScaleText {
  Q_DECLARE_TR_FUNCTIONS(CountScaleText)
};

// The height a count is drawn at, in the scale's units (0 for no count).
inline double scaledCount(double count, CountScale scale) {
  count = std::max(0.0, count);
  switch (scale) {
    case CountScale::Linear:
      return count;
    case CountScale::SquareRoot:
      return std::sqrt(count);
    case CountScale::Log:
      return std::log10(1.0 + count);
  }
  return count;
}

// A bar's height as a share of the tallest's (top: the largest count).
inline double countShare(double count, double top, CountScale scale) {
  const double t = scaledCount(top, scale);
  return t > 0 ? scaledCount(count, scale) / t : 0.0;
}

// The name saved in the settings and its label in the editor.
inline QString countScaleName(CountScale scale) {
  switch (scale) {
    case CountScale::Linear:
      return QStringLiteral("linear");
    case CountScale::SquareRoot:
      return QStringLiteral("sqrt");
    case CountScale::Log:
      return QStringLiteral("log");
  }
  return {};
}

inline std::optional<CountScale> parseCountScale(const QString& name) {
  for (CountScale s : {CountScale::Linear, CountScale::SquareRoot, CountScale::Log})
    if (countScaleName(s) == name) return s;
  return std::nullopt;
}

inline QString countScaleLabel(CountScale scale) {
  switch (scale) {
    case CountScale::Linear:
      return CountScaleText::tr("Linear");
    case CountScale::SquareRoot:
      return CountScaleText::tr("\u221a count");
    case CountScale::Log:
      return CountScaleText::tr("Log");
  }
  return {};
}

// Round counts to label an axis of `scale` up to `top`: 0 and about four more, spread evenly in
// the scale (1, 2 or 5 times a power of ten), always including one near the top.
inline std::vector<double> countTicks(double top, CountScale scale) {
  std::vector<double> ticks{0.0};
  if (!(top >= 1)) return ticks;
  auto nice = [](double v) {
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    const double m = v / p;
    return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
  };
  const double t = scaledCount(top, scale);
  for (int i = 1; i <= 4; ++i) {
    const double s = t * i / 4.0;
    double count = 0;
    switch (scale) {
      case CountScale::Linear:
        count = s;
        break;
      case CountScale::SquareRoot:
        count = s * s;
        break;
      case CountScale::Log:
        count = std::pow(10.0, s) - 1.0;
        break;
    }
    if (count < 1) continue;
    count = std::min(nice(count), top);
    if (count > ticks.back()) ticks.push_back(count);
  }
  return ticks;
}

}  // namespace fm::ui
