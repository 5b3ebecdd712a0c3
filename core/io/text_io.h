#pragma once

#include <charconv>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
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
  // The same with a description made only when it is needed: `what()` gives the text. For the
  // loops over millions of lines, which must not build a message per line.
  template <typename Describe>
  void requireWith(Describe&& what) {
    if (!next()) fail("unexpected end of file, expected " + std::string(what()));
  }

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

  // The whole text and where the next line starts, for a format whose sections hold raw bytes
  // (binary .msh); seek() moves the reading on to `offset`, counting the lines it passes.
  std::string_view text() const { return text_; }
  size_t offset() const { return position_; }
  void seek(size_t offset);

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
// Numbers are formatted with std::to_chars straight into one growing buffer (never
// zero-filled), so formatting a large mesh costs little more than the digits themselves.
class TextWriter {
 public:
  TextWriter() = default;
  TextWriter(TextWriter&&) noexcept = default;
  TextWriter& operator=(TextWriter&&) noexcept = default;

  TextWriter& operator<<(std::string_view text) {
    std::memcpy(room(text.size()), text.data(), text.size());
    size_ += text.size();
    return *this;
  }
  TextWriter& operator<<(const char* text) { return *this << std::string_view(text); }
  TextWriter& operator<<(char c) {
    *room(1) = c;
    ++size_;
    return *this;
  }
  TextWriter& operator<<(int value) { return number(value); }
  TextWriter& operator<<(long long value) { return number(value); }
  TextWriter& operator<<(size_t value) { return number(value); }
  // The shortest text that reads back as exactly the same double.
  TextWriter& operator<<(double value) { return number(value); }
  // Raw bytes (binary formats), in the machine's byte order.
  template <typename T>
  TextWriter& bytes(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(room(sizeof(T)), &value, sizeof(T));
    size_ += sizeof(T);
    return *this;
  }

  // Makes room for at least `bytes` more without growing again.
  void reserve(size_t bytes);
  size_t size() const { return size_; }

  // Writes to a temporary file next to path, then renames it over path; FormatError on failure.
  void save(const std::string& path) const;
  std::string_view text() const { return {buffer_.get(), size_}; }

 private:
  template <typename T>
  TextWriter& number(T value) {
    constexpr size_t kLongest = 32;  // a double's shortest form takes at most 24
    char* at = room(kLongest);
    size_ += static_cast<size_t>(std::to_chars(at, at + kLongest, value).ptr - at);
    return *this;
  }
  char* room(size_t bytes) {
    if (capacity_ - size_ < bytes) grow(bytes);
    return buffer_.get() + size_;
  }
  void grow(size_t bytes);

  std::unique_ptr<char[]> buffer_;
  size_t size_ = 0;
  size_t capacity_ = 0;
};

// Formats items [0, count) in chunks of a fixed size, in parallel on up to `threads` threads
// (0: all the hardware's; 1: this thread only), and returns the chunks in order. The chunks
// do not depend on the thread count, so neither does the text they make.
std::vector<TextWriter> formatChunks(
    size_t count, int threads, const std::function<void(TextWriter&, size_t, size_t)>& format);

// A file written as pieces in order: text written to the current piece, and runs of items
// formatted in parallel chunks (formatChunks) after it.
class TextPieces {
 public:
  explicit TextPieces(int threads = 1) : threads_(threads) {}
  // The piece being written; a reference to it lasts until the next formatEach.
  TextWriter& out();
  // Formats items [0, count) after what is written so far, by chunks on the threads.
  void formatEach(size_t count, const std::function<void(TextWriter&, size_t, size_t)>& format);
  size_t size() const;  // bytes
  void save(const std::string& path) const;
  template <typename Visit>
  void forEach(Visit&& visit) const {
    for (const TextWriter& piece : pieces_) visit(piece.text());
  }

 private:
  int threads_;
  std::vector<TextWriter> pieces_;
  bool open_ = false;  // the last piece takes text
};

// Writes pieces one after the other to a temporary file next to path, then renames it over
// path; FormatError on failure, and the file at path is left as it was.
void saveAtomically(const std::string& path, const std::vector<std::string_view>& pieces);

// Writes bytes to a temporary file next to path, then renames it over path; FormatError on
// failure, and the file at path is left as it was.
void saveAtomically(const std::string& path, std::string_view bytes);

// The file name's extension in lower case, with its dot (".poly"); empty if it has none.
std::string extensionOf(const std::string& path);
// The path without its extension ("a/b.1.ele" -> "a/b.1").
std::string withoutExtension(const std::string& path);

}  // namespace fm
