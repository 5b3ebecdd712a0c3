#include "core/io/format_error.h"

namespace fm {

namespace {

std::string locate(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

}  // namespace

FormatError::FormatError(const std::string& file, int line, const std::string& problem)
    : std::runtime_error(locate(file, line) + ": " + problem),
      file_(file),
      line_(line),
      problem_(problem) {}

}  // namespace fm
