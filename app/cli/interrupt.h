#pragma once

#include "core/operation/operation.h"

namespace fm::cli {

// Cancelled by SIGINT (Ctrl-C) from the first call on: a long mesh or improve run then stops at
// its next check (every few milliseconds) and the command exits with kExitInterrupted, instead
// of the process dying with its output half written. A second SIGINT ends the process.
const CancelToken& interruptToken();

}  // namespace fm::cli
