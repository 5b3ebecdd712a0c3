// Fuzz target: one reader (FUZZ_EXTENSION picks it: .poly .node .ele .msh .fmproj .geojson .svg,
// or .jsonl for step traces) on arbitrary bytes. Reading must succeed or throw FormatError;
// anything else (a crash, another exception, a sanitizer report) is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/file_io.h"
#include "core/io/format_error.h"
#include "core/io/step_trace.h"

#ifndef FUZZ_EXTENSION
#error "FUZZ_EXTENSION must name the reader's extension, e.g. \".poly\""
#endif

namespace {

// The readers take paths: each input is written to one file per process, rewritten each time.
const std::string& inputPath() {
  static const std::string path =
      "/tmp/frontmesh_fuzz_" + std::to_string(getpid()) + "/input" FUZZ_EXTENSION;
  return path;
}

void writeInput(const std::uint8_t* data, size_t size) {
  static const bool made = [] {
    std::error_code error;
    return std::filesystem::create_directories(std::filesystem::path(inputPath()).parent_path(),
                                               error);
  }();
  (void)made;
  std::ofstream out(inputPath(), std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (std::string(FUZZ_EXTENSION) == ".ele") {
    // An .ele needs its .node: a fixed square's.
    std::ofstream node(inputPath().substr(0, inputPath().size() - 4) + ".node");
    node << "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  writeInput(data, size);
  try {
    if (std::string(FUZZ_EXTENSION) == ".jsonl")
      fm::readStepTrace(inputPath());
    else
      fm::readFile(inputPath());
  } catch (const fm::FormatError&) {
  }
  return 0;
}
