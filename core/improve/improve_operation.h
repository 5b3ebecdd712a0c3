#pragma once

#include "core/improve/improve_report.h"
#include "core/operation/operation.h"

namespace fm {

// An Operation of the improvement toolbox: it also tells what it did so far.
class ImproveOperation : public Operation {
 public:
  virtual const ImproveCounts& counts() const = 0;
};

}  // namespace fm
