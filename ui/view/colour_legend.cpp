#include "ui/view/colour_legend.h"

#include <vtkActor2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

#include "ui/view/vtk_helpers.h"

namespace fm::ui {

namespace {
// Logical pixels.
constexpr int kPadding = 8;
constexpr int kRowHeight = 20;
constexpr int kTitleHeight = 22;
constexpr int kSwatchWidth = 30;
constexpr int kSwatchHeight = 13;
constexpr int kSwatchGap = 8;
constexpr int kTitleFontSize = 13;
constexpr int kRowFontSize = 12;
const QColor kBacking{0xff, 0xff, 0xff, 0xe0};

}  // namespace

ColourLegend::ColourLegend() = default;

ColourLegend::~ColourLegend() = default;

void ColourLegend::addTo(vtkRenderer* renderer) {
  renderer_ = renderer;
  renderer->AddActor2D(rectangles_.actor());
  for (const auto& t : texts_) renderer->AddActor2D(t);
}

void ColourLegend::removeFrom(vtkRenderer* renderer) {
  renderer->RemoveActor2D(rectangles_.actor());
  for (const auto& t : texts_) renderer->RemoveActor2D(t);
  renderer_ = nullptr;
}

void ColourLegend::setContent(const QString& title, std::vector<Row> rows) {
  if (title == title_ && rows.size() == rows_.size()) {
    bool same = true;
    for (size_t i = 0; i < rows.size() && same; ++i)
      same = rows[i].text == rows_[i].text && rows[i].swatch == rows_[i].swatch;
    if (same) return;
  }
  title_ = title;
  rows_ = std::move(rows);
  if (renderer_)
    for (const auto& t : texts_) renderer_->RemoveActor2D(t);
  texts_.clear();
  for (size_t i = 0; i <= rows_.size(); ++i) {
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->SetInput((i == 0 ? title_ : rows_[i - 1].text).toUtf8().constData());
    styleLegendText(text->GetTextProperty(), i == 0, i == 0 ? kTitleFontSize : kRowFontSize);
    text->GetTextProperty()->SetJustificationToLeft();
    texts_.push_back(text);
    if (renderer_) renderer_->AddActor2D(text);
  }
  rebuild();
}

void ColourLegend::layOut(double viewWidth, double viewHeight, double devicePixelRatio) {
  // Called on every pan and zoom: only a new size lays it out again.
  if (viewWidth == viewWidth_ && viewHeight == viewHeight_ && devicePixelRatio == dpr_) return;
  viewWidth_ = viewWidth;
  viewHeight_ = viewHeight;
  dpr_ = devicePixelRatio;
  rebuild();
}

void ColourLegend::setVisible(bool visible) {
  visible_ = visible;
  rectangles_.actor()->SetVisibility(visible);
  for (const auto& t : texts_) t->SetVisibility(visible);
}

void ColourLegend::rebuild() {
  double textWidth = 0.0;
  for (size_t i = 0; i < texts_.size(); ++i) {
    const double w =
        textSize(texts_[i]->GetTextProperty(), i == 0 ? title_ : rows_[i - 1].text, dpr_).width();
    textWidth = std::max(textWidth, i == 0 ? w : kSwatchWidth + kSwatchGap + w);
  }
  const double width = std::ceil(2 * kPadding + textWidth);
  const double height = 2 * kPadding + kTitleHeight + kRowHeight * static_cast<int>(rows_.size());
  box_ = QRectF(viewWidth_ - kMargin - width, kMargin, width, height);
  const double s = dpr_;
  const double left = std::round(box_.left() * s);
  const double right = std::round(box_.right() * s);
  const double top = std::round((viewHeight_ - box_.top()) * s);
  rectangles_.clear();
  rectangles_.add(left, top - std::round(height * s), right, top, kBacking);
  if (!texts_.empty())
    texts_[0]->SetDisplayPosition(static_cast<int>(left + kPadding * s),
                                  static_cast<int>(top - (kPadding + kTitleHeight / 2.0) * s));
  for (size_t i = 0; i < rows_.size(); ++i) {
    const double middle =
        top - (kPadding + kTitleHeight + kRowHeight * (static_cast<double>(i) + 0.5)) * s;
    const double x0 = left + kPadding * s;
    const std::vector<QColor>& swatch = rows_[i].swatch;
    const double step = kSwatchWidth * s / static_cast<double>(std::max<size_t>(1, swatch.size()));
    for (size_t k = 0; k < swatch.size(); ++k)
      rectangles_.add(x0 + step * static_cast<double>(k), middle - kSwatchHeight * s / 2,
                      x0 + step * static_cast<double>(k + 1), middle + kSwatchHeight * s / 2,
                      swatch[k]);
    texts_[i + 1]->SetDisplayPosition(static_cast<int>(x0 + (kSwatchWidth + kSwatchGap) * s),
                                      static_cast<int>(middle));
  }
  rectangles_.commit();
}

}  // namespace fm::ui
