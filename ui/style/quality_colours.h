#pragma once

#include <QString>
#include <utility>

#include "core/quality/triangle_quality.h"

class vtkLookupTable;

// How quality values look: one colour scale for the mesh view, the colour bar and the histogram.
namespace fm::ui {

// The value range the colour scale spans for a metric.
std::pair<double, double> metricRange(Metric metric);
// "Radius ratio ρ", "Min angle (°)", ...
QString metricLabel(Metric metric);
// Short forms for tight places (the colour bar): "ρ", "min angle °", ...
QString metricShortLabel(Metric metric);
// The metrics the editor offers, in menu order.
inline constexpr Metric kShownMetrics[] = {Metric::RadiusRatio, Metric::MinAngle, Metric::MaxAngle,
                                           Metric::AspectRatio};

// Fills `table` with the bad-to-good scale over the metric's range (good at the high end for
// metrics where higher is better); NaN maps to the highlight colour.
void fillQualityLookupTable(vtkLookupTable* table, Metric metric);

}  // namespace fm::ui
