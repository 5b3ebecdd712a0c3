#pragma once

#include <QColor>
#include <array>

// The editor's palette, in one place so the views, the legend and the panels agree.
namespace fm::ui::colours {

inline const QColor kBoundary{0x1f, 0x2d, 0x3d};
inline const QColor kBoundaryVertex{0x1f, 0x4e, 0x79};
inline const QColor kConstraint{0x6a, 0x3d, 0x9a};
inline const QColor kHole{0x8a, 0x94, 0xa0};
inline const QColor kInvalid{0xd6, 0x27, 0x28};
inline const QColor kSelection{0xff, 0x8c, 0x00};
inline const QColor kHover{0x2c, 0xa0, 0x2c};
inline const QColor kDrawing{0x00, 0x78, 0xd4};
inline const QColor kTargetSize{0x00, 0x78, 0xd4};
inline const QColor kMeshFlat{0xdc, 0xe6, 0xf0};
inline const QColor kMeshStale{0xe4, 0xe6, 0xe9};
inline const QColor kMeshEdge{0x44, 0x52, 0x60};
inline const QColor kMeshVertex{0x1f, 0x2d, 0x3d};
inline const QColor kHighlight{0xc2, 0x18, 0x8b};
inline const QColor kGrid{0xd5, 0xdb, 0xe2};
inline const QColor kGridAxis{0xb0, 0xb8, 0xc2};
inline const QColor kText{0x26, 0x32, 0x3f};

// Quality scale from bad to good (after ColorBrewer RdYlBu), as (fraction of the metric's range,
// colour). Good meshes crowd the top of the range, so the stops are denser there and the good
// end is light: a fine mesh reads as pale blue and its bad triangles catch the eye.
struct ColourStop {
  double at;
  QColor colour;
};
inline const std::array<ColourStop, 5> kQualityScale{
    ColourStop{0.0, QColor(0xa5, 0x00, 0x26)}, ColourStop{0.4, QColor(0xf4, 0x6d, 0x43)},
    ColourStop{0.65, QColor(0xfe, 0xe0, 0x90)}, ColourStop{0.85, QColor(0xc6, 0xe4, 0xee)},
    ColourStop{1.0, QColor(0x8c, 0xba, 0xdc)}};

// Categories (tags, partitions, boundary markers): light enough for black edges on top.
inline const std::array<QColor, 10> kCategories{QColor(0x8d, 0xd3, 0xc7), QColor(0xfd, 0xb4, 0x62),
                                                QColor(0xbe, 0xba, 0xda), QColor(0xfb, 0x80, 0x72),
                                                QColor(0x80, 0xb1, 0xd3), QColor(0xb3, 0xde, 0x69),
                                                QColor(0xfc, 0xcd, 0xe5), QColor(0xff, 0xed, 0x6f),
                                                QColor(0xbc, 0x80, 0xbd), QColor(0xcc, 0xeb, 0xc5)};

// Boundary markers drawn as lines need stronger colours than filled areas. Indexed by marker
// modulo 8, so markers 1, 2, 3 (outer, hole, constraint) are blue, green and the constraint's
// purple; neither red (invalid) nor orange (selection) is among them.
inline const std::array<QColor, 8> kMarkers{QColor(0x17, 0xbe, 0xcf), QColor(0x1f, 0x77, 0xb4),
                                            QColor(0x2c, 0xa0, 0x2c), QColor(0x6a, 0x3d, 0x9a),
                                            QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2),
                                            QColor(0xbc, 0xbd, 0x22), QColor(0x7f, 0x7f, 0x7f)};

}  // namespace fm::ui::colours
