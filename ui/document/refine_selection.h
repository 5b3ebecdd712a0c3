#pragma once

#include <QString>
#include <vector>

#include "core/refine/mesh_refiner.h"

namespace fm::ui {

class Document;

// Refines the given triangles of the document's mesh (h-refinement, core/refine) as one undo
// step: the new mesh keeps the old one's source domain and cut tree (children take their
// parent's tag). Returns an error message, or "" when done, with what it did in *report.
// Each run starts from the mesh as it is: red-green does not glue green pairs made by an earlier
// run (the command line's --times does, within one run).
QString refineDocumentTriangles(Document& document, const std::vector<int>& triangles,
                                RefineMethod method, RefineReport* report = nullptr);

}  // namespace fm::ui
