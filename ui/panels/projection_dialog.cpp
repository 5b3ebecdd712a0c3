#include "ui/panels/projection_dialog.h"

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRadioButton>
#include <QSettings>
#include <QVBoxLayout>

namespace fm::ui {

namespace {

constexpr const char* kSettingsKey = "geojson/projection";  // equirect, utm or utm:ZONE

}  // namespace

ProjectionDialog::ProjectionDialog(const QString& fileName, QWidget* parent) : QDialog(parent) {
  setObjectName("projectionDialog");
  setWindowTitle(tr("Open GeoJSON"));
  setMinimumWidth(380);
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(
      tr("How should the longitudes and latitudes of %1 become kilometres?").arg(fileName));
  intro->setWordWrap(true);
  layout->addWidget(intro);
  equirect_ = new QRadioButton(tr("Equirectangular about the outline's centroid"));
  equirect_->setObjectName("equirectButton");
  equirect_->setToolTip(
      tr("x = R (lon - lon0) cos lat0, y = R (lat - lat0): true near the centroid, stretched "
         "far from it in latitude"));
  utm_ = new QRadioButton(tr("UTM (WGS84) in the centroid's zone"));
  utm_->setObjectName("utmButton");
  utm_->setToolTip(tr("Universal Transverse Mercator: eastings and northings in km"));
  utmZone_ = new QRadioButton(tr("UTM in zone"));
  utmZone_->setObjectName("utmZoneButton");
  zone_ = new QLineEdit;
  zone_->setObjectName("utmZoneEdit");
  zone_->setPlaceholderText(tr("33N"));
  zone_->setMaximumWidth(80);
  auto* zoneRow = new QHBoxLayout;
  zoneRow->addWidget(utmZone_);
  zoneRow->addWidget(zone_);
  zoneRow->addStretch();
  layout->addWidget(equirect_);
  layout->addWidget(utm_);
  layout->addLayout(zoneRow);
  problem_ = new QLabel;
  problem_->setObjectName("projectionProblem");
  problem_->setStyleSheet("color: #b00020;");
  problem_->hide();
  layout->addWidget(problem_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  connect(zone_, &QLineEdit::textEdited, this, [this] { utmZone_->setChecked(true); });

  const QString last = QSettings().value(kSettingsKey, "equirect").toString();
  if (last == "utm") {
    utm_->setChecked(true);
  } else if (last.startsWith("utm:")) {
    utmZone_->setChecked(true);
    zone_->setText(last.mid(4));
  } else {
    equirect_->setChecked(true);
  }
}

GeoJsonOptions ProjectionDialog::options() const {
  GeoJsonOptions options;
  const std::string text = utm_->isChecked()       ? std::string("utm")
                           : utmZone_->isChecked() ? "utm:" + zone_->text().trimmed().toStdString()
                                                   : std::string("equirect");
  parseGeoProjection(text, options, nullptr);
  return options;
}

void ProjectionDialog::accept() {
  if (utmZone_->isChecked()) {
    const QString zone = zone_->text().trimmed();
    GeoJsonOptions options;
    if (!parseGeoProjection("utm:" + zone.toStdString(), options, nullptr)) {
      problem_->setText(tr("A zone is 1 to 60 with N or S, as 33N, not \"%1\".").arg(zone));
      problem_->show();
      adjustSize();
      zone_->setFocus();
      return;
    }
    QSettings().setValue(kSettingsKey, "utm:" + zone);
  } else {
    QSettings().setValue(kSettingsKey, utm_->isChecked() ? "utm" : "equirect");
  }
  QDialog::accept();
}

bool askGeoJsonProjection(QWidget* parent, const QString& fileName, GeoJsonOptions& options) {
  ProjectionDialog dialog(fileName, parent);
  if (dialog.exec() != QDialog::Accepted) return false;
  options = dialog.options();
  return true;
}

}  // namespace fm::ui
