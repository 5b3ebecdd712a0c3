#pragma once

#include "core/improve/improve_report.h"
#include "core/operation/operation.h"

namespace fm {

// An Operation of the improvement toolbox. It owns the mesh it improves (each stage of an
// Improvement is handed the mesh and hands it on), tells what it did so far, and clones.
class ImproveOperation : public Operation {
 public:
  virtual const ImproveCounts& counts() const = 0;
  // Moves the mesh out, as it is now: the batch path takes the result without copying it. The
  // operation is not stepped again.
  virtual TriMesh releaseMesh() = 0;
};

}  // namespace fm
