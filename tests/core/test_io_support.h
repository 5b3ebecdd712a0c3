#pragma once

// Shared by the io test suites: files in temporary directories, and the damaged variants of a
// good file that every reader must reject with a located FormatError.
#include <QTest>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/file_io.h"

namespace fm::test {

inline std::string dataPath(const std::string& relative) {
  return std::string(FRONTMESH_TEST_DATA) + "/" + relative;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The data part of a line: what is left once a '#' comment is cut off (when the format has them).
inline std::string dataOf(const std::string& line, bool hashComments) {
  return hashComments ? line.substr(0, line.find('#')) : line;
}

inline bool hasData(const std::string& line, bool hashComments) {
  return dataOf(line, hashComments).find_first_not_of(" \t\r") != std::string::npos;
}

struct Damaged {
  std::string name;
  std::string text;
  int line = 0;  // the line a reader must name; 0 when only "some line" is known
};

// The file cut after every line whose removal loses data (the empty file included).
inline std::vector<Damaged> truncations(const std::string& text, bool hashComments) {
  const std::vector<std::string> lines = splitLines(text);
  std::vector<Damaged> out;
  for (size_t keep = 0; keep < lines.size(); ++keep) {
    bool losesData = false;
    for (size_t i = keep; i < lines.size(); ++i)
      losesData = losesData || hasData(lines[i], hashComments);
    if (!losesData) continue;
    std::string cut;
    for (size_t i = 0; i < keep; ++i) cut += lines[i] + "\n";
    out.push_back({"cut after line " + std::to_string(keep), cut, 0});
  }
  return out;
}

// Each data token in turn replaced by something that is no valid value of any field.
inline std::vector<Damaged> corruptions(const std::string& text, bool hashComments) {
  const std::vector<std::string> lines = splitLines(text);
  std::vector<Damaged> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string data = dataOf(lines[i], hashComments);
    size_t pos = 0;
    while ((pos = data.find_first_not_of(" \t\r", pos)) != std::string::npos) {
      const size_t end = std::min(data.find_first_of(" \t\r", pos), data.size());
      for (const char* bad : {"abc", "nan", "inf", "1e999"}) {
        std::string changed;
        for (size_t j = 0; j < lines.size(); ++j)
          changed +=
              (j == i ? lines[j].substr(0, pos) + bad + lines[j].substr(end) : lines[j]) + "\n";
        out.push_back({"line " + std::to_string(i + 1) + " token '" + data.substr(pos, end - pos) +
                           "' -> " + bad,
                       changed, static_cast<int>(i + 1)});
      }
      pos = end;
    }
  }
  return out;
}

// Writes each damaged text to `target` and runs `read`, which must throw a FormatError naming
// `target` (and the expected line, where known). Returns a description of the first case that
// breaks this, or an empty string.
inline std::string firstMisread(const std::vector<Damaged>& cases, const std::string& target,
                                const std::function<void()>& read) {
  for (const Damaged& d : cases) {
    writeText(target, d.text);
    try {
      read();
    } catch (const FormatError& e) {
      if (e.file() != target) return d.name + ": the error names another file: " + e.what();
      if (d.line > 0 && e.line() != d.line)
        return d.name + ": expected line " + std::to_string(d.line) + ": " + e.what();
      continue;
    }
    return d.name + ": read without error";
  }
  return {};
}

}  // namespace fm::test
