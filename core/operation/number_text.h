#pragma once

#include <cstdio>
#include <string>

namespace fm {

// A number as the option and error messages print it: the shortest of %g ("0.05", "1e-06").
inline std::string numberText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace fm
