#include "ui/view/colour_bar.h"

#include <vtkActor2D.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

#include "ui/view/vtk_helpers.h"

namespace fm::ui {

namespace {
// Logical pixels.
constexpr double kPadding = 8.0;
constexpr double kTitleGap = 6.0;
constexpr double kBarWidth = 14.0;
constexpr double kTickLength = 4.0;
constexpr double kLabelGap = 3.0;
// Labels at least this many label heights apart.
constexpr double kLabelSpacing = 1.6;
constexpr int kLabelFontSize = 12;
constexpr int kTitleFontSize = 13;
const QColor kBacking{0xff, 0xff, 0xff, 0xe0};
const QColor kOutline{0x5a, 0x66, 0x73};

}  // namespace

ColourBar::ColourBar() {
  styleLegendText(titleActor_->GetTextProperty(), true, kTitleFontSize);
  titleActor_->GetTextProperty()->SetJustificationToCentered();
}

ColourBar::~ColourBar() = default;

void ColourBar::addTo(vtkRenderer* renderer) {
  renderer_ = renderer;
  renderer->AddActor2D(rectangles_.actor());
  renderer->AddActor2D(titleActor_);
  for (const auto& t : labelActors_) renderer->AddActor2D(t);
}

void ColourBar::removeFrom(vtkRenderer* renderer) {
  renderer->RemoveActor2D(rectangles_.actor());
  renderer->RemoveActor2D(titleActor_);
  for (const auto& t : labelActors_) renderer->RemoveActor2D(t);
  renderer_ = nullptr;
}

void ColourBar::setScale(vtkScalarsToColors* table, double low, double high, int decimals,
                         const QString& title) {
  table_ = table;
  low_ = low;
  high_ = high;
  decimals_ = decimals;
  title_ = title;
  titleActor_->SetInput(title.toUtf8().constData());
  rebuild();
}

void ColourBar::layOut(double viewWidth, double viewHeight, double devicePixelRatio) {
  // Called on every pan and zoom: only a new size lays it out again.
  if (viewWidth == viewWidth_ && viewHeight == viewHeight_ && devicePixelRatio == dpr_) return;
  viewWidth_ = viewWidth;
  viewHeight_ = viewHeight;
  dpr_ = devicePixelRatio;
  rebuild();
}

void ColourBar::setVisible(bool visible) {
  visible_ = visible;
  const bool shown = isShown();
  rectangles_.actor()->SetVisibility(shown);
  titleActor_->SetVisibility(shown);
  for (const auto& t : labelActors_) t->SetVisibility(shown);
}

void ColourBar::rebuild() {
  vtkNew<vtkTextProperty> labelStyle;
  styleLegendText(labelStyle, false, kLabelFontSize);
  auto label = [&](double value) { return QString::number(value, 'f', decimals_); };
  // The widest label is one of the ends' (or the middle's, for a range across zero).
  double labelWidth = 0.0;
  const double labelHeight = textSize(labelStyle, QStringLiteral("0"), dpr_).height();
  for (double v : {low_, high_, 0.5 * (low_ + high_)})
    labelWidth = std::max(labelWidth, textSize(labelStyle, label(v), dpr_).width());
  const QSizeF title =
      title_.isEmpty() ? QSizeF() : textSize(titleActor_->GetTextProperty(), title_, dpr_);
  const double titleRoom = title_.isEmpty() ? 0.0 : title.height() + kTitleGap;

  // The length: a share of the view's height within bounds, less in a view too low for it.
  const double around = 2 * kPadding + titleRoom + labelHeight;  // above and below the bar
  const double length = std::min(std::clamp(kShareOfHeight * viewHeight_, kMinLength, kMaxLength),
                                 viewHeight_ - 2 * kMargin - around);
  const double width =
      std::ceil(std::max(2 * kPadding + kBarWidth + kTickLength + kLabelGap + labelWidth,
                         2 * kPadding + title.width()));
  fits_ = length >= kLeastLength && width + 2 * kMargin <= kMostOfWidth * viewWidth_;
  const double height = std::ceil(around + std::max(length, 0.0));
  box_ = QRectF(viewWidth_ - kMargin - width, kMargin, width, height);
  // Ticks at even steps, as many as keep their labels apart: 0, 0.2, ... 1 or fewer.
  int steps = 1;
  for (int candidate : {5, 2})
    if (length / candidate >= kLabelSpacing * labelHeight) {
      steps = candidate;
      break;
    }
  const double barLeft = box_.left() + kPadding;
  const double barTop = box_.top() + kPadding + titleRoom + 0.5 * labelHeight;
  bar_ = QRectF(barLeft, barTop, kBarWidth, std::max(length, 0.0));

  // Geometry in device pixels, y up, whole pixels so the edges stay sharp.
  const double s = dpr_;
  auto X = [&](double x) { return std::round(x * s); };
  auto Y = [&](double y) { return std::round((viewHeight_ - y) * s); };
  rectangles_.clear();
  rectangles_.add(X(box_.left()), Y(box_.bottom()), X(box_.right()), Y(box_.top()), kBacking);
  const double x0 = X(bar_.left());
  const double x1 = X(bar_.right());
  const double bottom = Y(bar_.bottom());
  const double top = Y(bar_.top());
  // One slice per device pixel row, up to a smooth enough number.
  const int slices = std::clamp(static_cast<int>(top - bottom), 1, 256);
  if (table_)
    for (int i = 0; i < slices; ++i) {
      double colour[3] = {0, 0, 0};
      table_->GetColor(low_ + (high_ - low_) * (i + 0.5) / slices, colour);
      rectangles_.add(x0, bottom + (top - bottom) * i / slices, x1,
                      bottom + (top - bottom) * (i + 1) / slices,
                      QColor(static_cast<int>(std::lround(255 * colour[0])),
                             static_cast<int>(std::lround(255 * colour[1])),
                             static_cast<int>(std::lround(255 * colour[2]))));
    }
  // A one-pixel outline, and the ticks.
  const double px = std::max(1.0, std::round(s));
  rectangles_.add(x0 - px, bottom - px, x1 + px, bottom, kOutline);
  rectangles_.add(x0 - px, top, x1 + px, top + px, kOutline);
  rectangles_.add(x0 - px, bottom, x0, top, kOutline);
  rectangles_.add(x1, bottom, x1 + px, top, kOutline);

  if (renderer_)
    for (const auto& t : labelActors_) renderer_->RemoveActor2D(t);
  labelActors_.clear();
  labelTexts_.clear();
  for (int i = 0; i <= steps; ++i) {
    const double value = low_ + (high_ - low_) * i / steps;
    const double y = std::round(bottom + (top - bottom) * i / steps);
    rectangles_.add(x1, y - std::floor(px / 2), x1 + std::round(kTickLength * s),
                    y - std::floor(px / 2) + px, kOutline);
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->GetTextProperty()->ShallowCopy(labelStyle);
    text->GetTextProperty()->SetJustificationToLeft();
    labelTexts_.push_back(label(value));
    text->SetInput(labelTexts_.back().toUtf8().constData());
    text->SetDisplayPosition(static_cast<int>(x1 + std::round((kTickLength + kLabelGap) * s)),
                             static_cast<int>(y));
    labelActors_.push_back(text);
    if (renderer_) renderer_->AddActor2D(text);
  }
  titleActor_->SetDisplayPosition(
      static_cast<int>(X(box_.center().x())),
      static_cast<int>(Y(box_.top() + kPadding + 0.5 * title.height())));
  rectangles_.commit();
  setVisible(visible_);
}

}  // namespace fm::ui
