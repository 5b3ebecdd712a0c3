#pragma once

#include <string>
#include <string_view>
#include <vector>

// Line-oriented text reading and writing shared by the readers and writers in core/io. Every
// parse problem becomes a FormatError that names the file and the line.
namespace fm {

// The longest line a reader takes. A longer one is refused as it is read, naming its line, so a
// hostile file of one enormous line is never held whole.
constexpr size_t kMaxLineBytes = size_t{16} << 20;

// The whole file; FormatError when it cannot be read or has a line longer than kMaxLineBytes.
std::string readTextFile(const std::string& path);

// Reads a whole text file and hands it out one non-blank line at a time, split on whitespace.
class TextReader {
 public:
  enum class Comments { None, Hash };  // Hash: '#' starts a comment that runs to the line's end

  TextReader(const std::string& path, Comments comments);  // throws FormatError if unreadable

  // Advances to the next line that has tokens; false at the end of the file.
  bool next();
  // Like next(), but the end of the file is a FormatError "unexpected end of file, expected WHAT".
  void require(std::string_view what);

  size_t size() const { return tokens_.size(); }
  std::string_view token(size_t i) const { return tokens_[i]; }
  std::string_view line() const { return line_; }  // the current line, comment removed
  int lineNumber() const { return lineNumber_; }
  const std::string& path() const { return path_; }

  // A FormatError unless the current line has between min and max tokens.
  void expectTokens(size_t min, size_t max, std::string_view what) const;
  // Token i as a finite real / an integer in [lo, hi]; a FormatError naming WHAT otherwise.
  double real(size_t i, std::string_view what) const;
  long long integer(size_t i, std::string_view what, long long lo, long long hi) const;
  int count(size_t i, std::string_view what) const;  // an integer in [0, 2^31 - 1]

  [[noreturn]] void fail(const std::string& problem) const;  // at the current line

 private:
  std::string path_;
  std::string text_;
  Comments comments_;
  size_t position_ = 0;
  int lineNumber_ = 0;
  std::string_view line_;
  std::vector<std::string_view> tokens_;
};

// A token quoted for an error message: printable, and cut short when long.
std::string quoted(std::string_view token);

// Builds a text file in memory and writes it in one go, so a failed write leaves no half file.
class TextWriter {
 public:
  TextWriter& operator<<(std::string_view text);
  TextWriter& operator<<(char c);
  TextWriter& operator<<(int value);
  TextWriter& operator<<(long long value);
  TextWriter& operator<<(size_t value);
  // The shortest text that reads back as exactly the same double.
  TextWriter& operator<<(double value);

  // Writes to a temporary file next to path, then renames it over path; FormatError on failure.
  void save(const std::string& path) const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// Writes bytes to a temporary file next to path, then renames it over path; FormatError on
// failure, and the file at path is left as it was.
void saveAtomically(const std::string& path, std::string_view bytes);

// The file name's extension in lower case, with its dot (".poly"); empty if it has none.
std::string extensionOf(const std::string& path);
// The path without its extension ("a/b.1.ele" -> "a/b.1").
std::string withoutExtension(const std::string& path);

}  // namespace fm
