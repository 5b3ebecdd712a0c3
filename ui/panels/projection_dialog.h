#pragma once

#include <QDialog>
#include <QString>

#include "core/io/geojson_format.h"

class QLabel;
class QLineEdit;
class QRadioButton;

namespace fm::ui {

// Asks how a GeoJSON outline's longitudes and latitudes become kilometres: equirectangular about
// the outline's centroid (the default), UTM in the centroid's zone, or UTM in a zone typed in
// ("33N", "19S", checked before the dialog closes). The last choice is remembered.
class ProjectionDialog : public QDialog {
  Q_OBJECT

 public:
  ProjectionDialog(const QString& fileName, QWidget* parent = nullptr);
  GeoJsonOptions options() const;
  void accept() override;

 private:
  QRadioButton* equirect_;
  QRadioButton* utm_;
  QRadioButton* utmZone_;
  QLineEdit* zone_;
  QLabel* problem_;
};

// The dialog, modal; false when the user cancels (options then unchanged).
bool askGeoJsonProjection(QWidget* parent, const QString& fileName, GeoJsonOptions& options);

}  // namespace fm::ui
