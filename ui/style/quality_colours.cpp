#include "ui/style/quality_colours.h"

#include <vtkColorTransferFunction.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>

#include <QObject>
#include <cmath>

#include "ui/style/colours.h"

namespace fm::ui {

namespace {
constexpr int kTableSize = 256;
}

std::pair<double, double> metricRange(Metric metric) {
  switch (metric) {
    case Metric::RadiusRatio:
      return {0.0, 1.0};
    case Metric::MinAngle:
      return {0.0, 60.0};
    case Metric::MaxAngle:
      return {60.0, 180.0};
    case Metric::AspectRatio:
      return {2.0 / std::sqrt(3.0), 4.0};
    case Metric::SizeRatio:
      return {0.0, 2.0};
  }
  return {0.0, 1.0};
}

QString metricLabel(Metric metric) {
  switch (metric) {
    case Metric::RadiusRatio:
      return QObject::tr("Radius ratio \u03c1");
    case Metric::MinAngle:
      return QObject::tr("Min angle (\u00b0)");
    case Metric::MaxAngle:
      return QObject::tr("Max angle (\u00b0)");
    case Metric::AspectRatio:
      return QObject::tr("Aspect ratio");
    case Metric::SizeRatio:
      return QObject::tr("Size ratio");
  }
  return {};
}

QString metricShortLabel(Metric metric) {
  switch (metric) {
    case Metric::RadiusRatio:
      return QStringLiteral("\u03c1");
    case Metric::MinAngle:
      return QObject::tr("min \u2220");
    case Metric::MaxAngle:
      return QObject::tr("max \u2220");
    case Metric::AspectRatio:
      return QObject::tr("aspect");
    case Metric::SizeRatio:
      return QObject::tr("size");
  }
  return {};
}

void fillQualityLookupTable(vtkLookupTable* table, Metric metric) {
  const auto [low, high] = metricRange(metric);
  vtkNew<vtkColorTransferFunction> ramp;
  ramp->SetColorSpaceToLab();
  for (const colours::ColourStop& stop : colours::kQualityScale) {
    const double f = stop.at;
    const double x = higherIsBetter(metric) ? low + f * (high - low) : high - f * (high - low);
    ramp->AddRGBPoint(x, stop.colour.redF(), stop.colour.greenF(), stop.colour.blueF());
  }
  table->SetNumberOfTableValues(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    double rgb[3];
    ramp->GetColor(low + (high - low) * i / (kTableSize - 1), rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->SetTableRange(low, high);
  table->SetBelowRangeColor(table->GetTableValue(0));
  table->SetAboveRangeColor(table->GetTableValue(kTableSize - 1));
  table->UseBelowRangeColorOn();
  table->UseAboveRangeColorOn();
  const QColor& h = colours::kHighlight;
  table->SetNanColor(h.redF(), h.greenF(), h.blueF(), 1.0);
}

}  // namespace fm::ui
