#include "ui/stepper/step_text_box.h"

#include <QLabel>
#include <QResizeEvent>

namespace fm::ui {

StepTextBox::StepTextBox(int lines, QWidget* parent)
    : QWidget(parent), label_(new QLabel(this)), lines_(lines) {
  // The label is not in a layout: its geometry requests stop at this box, which has none.
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
}

void StepTextBox::setText(const QString& text) {
  if (text != label_->text()) label_->setText(text);
}

QString StepTextBox::text() const {
  return label_->text();
}

QSize StepTextBox::sizeHint() const {
  return minimumSizeHint();
}

QSize StepTextBox::minimumSizeHint() const {
  const QMargins m = label_->contentsMargins();
  return {label_->fontMetrics().averageCharWidth() * 20 + m.left() + m.right(),
          label_->fontMetrics().lineSpacing() * lines_ + m.top() + m.bottom()};
}

void StepTextBox::resizeEvent(QResizeEvent* event) {
  label_->setGeometry(QRect(QPoint(0, 0), event->size()));
}

}  // namespace fm::ui
