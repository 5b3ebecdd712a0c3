#pragma once

#include <QString>
#include <QWidget>

class QLabel;

namespace fm::ui {

// A word-wrapped label (rich text, selectable) in a box whose size does not follow its text:
// the Inspector's and the Teaching dock's step texts change with every step, and a label in a
// layout makes its dock lay out again on each change (every label's text shaped anew). The box
// asks for `lines` lines of its font and may grow taller; a text longer than the box is cut.
class StepTextBox : public QWidget {
 public:
  explicit StepTextBox(int lines, QWidget* parent = nullptr);

  // Sets the text when it differs from the one shown (only the label repaints).
  void setText(const QString& text);
  QString text() const;
  QLabel* label() const { return label_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  QLabel* label_;
  int lines_;
};

}  // namespace fm::ui
