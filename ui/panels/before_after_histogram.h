#pragma once

#include <optional>

#include "core/quality/quality_stats.h"
#include "ui/panels/overlaid_histogram.h"

namespace fm::ui {

// Two histograms of the same bins drawn over each other: the mesh before an improvement run
// (grey) and after it (blue, translucent, so the grey shows where the run emptied a bin). With no
// "before" it shows the current mesh alone. A dashed line marks the poor-quality threshold. Bar
// heights are proportional to the square root of the counts.
class BeforeAfterHistogram : public OverlaidHistogram {
  Q_OBJECT

 public:
  explicit BeforeAfterHistogram(QWidget* parent = nullptr);

  void setBefore(std::optional<QualityHistogram> before);
  void setAfter(QualityHistogram after);
  const std::optional<QualityHistogram>& before() const { return before_; }
  const QualityHistogram& after() const { return after_; }

 private:
  void updateSeries();

  std::optional<QualityHistogram> before_;
  QualityHistogram after_;
};

}  // namespace fm::ui
