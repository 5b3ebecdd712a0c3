#include "ui/panels/before_after_histogram.h"

namespace fm::ui {

namespace {

const QColor kBeforeFill{0xb8, 0xbf, 0xc7};
const QColor kBeforeEdge{0x6b, 0x75, 0x80};
const QColor kAfterFill{0x1f, 0x77, 0xb4, 150};
const QColor kAfterEdge{0x1f, 0x4e, 0x79};

}  // namespace

BeforeAfterHistogram::BeforeAfterHistogram(QWidget* parent) : OverlaidHistogram(parent) {
  updateSeries();
}

void BeforeAfterHistogram::setBefore(std::optional<QualityHistogram> before) {
  before_ = std::move(before);
  updateSeries();
}

void BeforeAfterHistogram::setAfter(QualityHistogram after) {
  after_ = std::move(after);
  updateSeries();
}

void BeforeAfterHistogram::updateSeries() {
  std::vector<Series> series;
  if (before_) {
    series.push_back({*before_, kBeforeFill, kBeforeEdge, tr("before")});
    series.push_back({after_, kAfterFill, kAfterEdge, tr("after")});
  } else {
    series.push_back({after_, kAfterFill, kAfterEdge, tr("current mesh")});
  }
  setSeries(std::move(series));
}

}  // namespace fm::ui
