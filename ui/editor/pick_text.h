#pragma once

#include <QString>

#include "core/domain/domain.h"
#include "ui/editor/domain_pick.h"

namespace fm::ui {

// What the cursor is over, numbered as the domain's file numbers it (ids plus its idBase, as
// check and the Problems dock number them) with its coordinates to the view's scale:
// "vertex 12 (0.25, 1.5)", "segment 7: vertices 6 (0, 0) and 7 (1, 0)", "hole 2 (0.5, 0.5)";
// "" when the pick found nothing.
QString pickText(const Domain& domain, const DomainPick& pick, double worldPerPixel);

}  // namespace fm::ui
