#pragma once

#include <stdexcept>
#include <string>

namespace fm {

// A file that cannot be read: what() is "FILE:LINE: PROBLEM" (LINE 0 when no line applies).
class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& file, int line, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string problem_;
};

}  // namespace fm
