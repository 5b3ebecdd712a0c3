#include "core/io/text_io.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/io/format_error.h"

namespace fm {

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw FormatError(path, 0, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  constexpr size_t kChunk = size_t{1} << 20;
  std::string text;
  const auto fileSize = std::filesystem::file_size(path, error);
  if (!error) text.reserve(static_cast<size_t>(fileSize) + kChunk);
  size_t lineStart = 0;  // where the line being read began
  int line = 1;
  while (in) {
    const size_t scanned = text.size();
    text.resize(scanned + kChunk);
    in.read(text.data() + scanned, static_cast<std::streamsize>(kChunk));
    text.resize(scanned + static_cast<size_t>(in.gcount()));
    for (size_t i = text.find('\n', scanned); i != std::string::npos; i = text.find('\n', i + 1)) {
      if (i - lineStart > kMaxLineBytes) break;
      lineStart = i + 1;
      ++line;
    }
    const size_t end = std::min(text.find('\n', lineStart), text.size());
    if (end - lineStart > kMaxLineBytes)
      throw FormatError(path, line,
                        "the line is longer than " + std::to_string(kMaxLineBytes >> 20) +
                            " MiB; this is not a text file the readers take");
  }
  if (in.bad()) throw FormatError(path, 0, "cannot read");
  return text;
}

TextReader::TextReader(const std::string& path, Comments comments)
    : path_(path), text_(readTextFile(path)), comments_(comments) {}

bool TextReader::next() {
  while (position_ < text_.size()) {
    const size_t end = std::min(text_.find('\n', position_), text_.size());
    std::string_view line(text_.data() + position_, end - position_);
    position_ = end + 1;
    ++lineNumber_;
    if (comments_ == Comments::Hash) line = line.substr(0, line.find('#'));
    tokens_.clear();
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && isSpace(line[i])) ++i;
      const size_t start = i;
      while (i < line.size() && !isSpace(line[i])) ++i;
      if (i > start) tokens_.push_back(line.substr(start, i - start));
    }
    if (!tokens_.empty()) {
      line_ = line;
      return true;
    }
  }
  // At the end: errors from here on cite the file's last line.
  position_ = text_.size();
  const auto lines = std::count(text_.begin(), text_.end(), '\n') +
                     (!text_.empty() && text_.back() != '\n' ? 1 : 0);
  lineNumber_ = std::max(1, static_cast<int>(lines));
  tokens_.clear();
  line_ = {};
  return false;
}

void TextReader::require(std::string_view what) {
  if (!next()) fail("unexpected end of file, expected " + std::string(what));
}

void TextReader::seek(size_t offset) {
  offset = std::min(offset, text_.size());
  if (offset > position_)
    lineNumber_ +=
        static_cast<int>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(position_),
                                    text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  position_ = offset;
}

void TextReader::expectTokens(size_t min, size_t max, std::string_view what) const {
  if (tokens_.size() >= min && tokens_.size() <= max) return;
  std::string expected =
      min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max);
  fail(std::string(what) + ": expected " + expected + " fields, found " +
       std::to_string(tokens_.size()));
}

double TextReader::real(size_t i, std::string_view what) const {
  if (i >= tokens_.size()) fail(std::string(what) + " is missing");
  std::string_view t = tokens_[i];
  if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (error == std::errc::result_out_of_range)
    fail(std::string(what) + " " + quoted(tokens_[i]) + " is out of the range of a double");
  if (error != std::errc() || end != t.data() + t.size())
    fail(std::string(what) + " " + quoted(tokens_[i]) + " is not a number");
  if (!std::isfinite(value)) fail(std::string(what) + " " + quoted(tokens_[i]) + " is not finite");
  return value;
}

long long TextReader::integer(size_t i, std::string_view what, long long lo, long long hi) const {
  if (i >= tokens_.size()) fail(std::string(what) + " is missing");
  std::string_view t = tokens_[i];
  if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
  long long value = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (error != std::errc() || end != t.data() + t.size())
    fail(std::string(what) + " " + quoted(tokens_[i]) + " is not an integer");
  if (value < lo || value > hi)
    fail(std::string(what) + " " + std::to_string(value) + " is out of range [" +
         std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return value;
}

int TextReader::count(size_t i, std::string_view what) const {
  return static_cast<int>(integer(i, what, 0, std::numeric_limits<int>::max()));
}

void TextReader::fail(const std::string& problem) const {
  throw FormatError(path_, lineNumber_, problem);
}

std::string quoted(std::string_view token) {
  constexpr size_t kLongest = 40;
  std::string out = "'";
  for (size_t i = 0; i < token.size() && i < kLongest; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (token.size() > kLongest) out += "...";
  return out + "'";
}

void TextWriter::reserve(size_t bytes) {
  if (capacity_ - size_ < bytes) grow(bytes);
}

void TextWriter::grow(size_t bytes) {
  const size_t capacity = std::max({size_ + bytes, 2 * capacity_, size_t{1} << 12});
  auto buffer = std::make_unique_for_overwrite<char[]>(capacity);
  if (size_ > 0) std::memcpy(buffer.get(), buffer_.get(), size_);
  buffer_ = std::move(buffer);
  capacity_ = capacity;
}

void TextWriter::save(const std::string& path) const {
  saveAtomically(path, text());
}

std::vector<TextWriter> formatChunks(
    size_t count, int threads, const std::function<void(TextWriter&, size_t, size_t)>& format) {
  constexpr size_t kChunk = size_t{1} << 15;  // items per chunk, whatever the thread count
  std::vector<TextWriter> chunks((count + kChunk - 1) / kChunk);
  auto formatChunk = [&](size_t c) {
    const size_t begin = c * kChunk, end = std::min(count, begin + kChunk);
    format(chunks[c], begin, end);
  };
  if (threads == 1 || chunks.size() < 2) {
    for (size_t c = 0; c < chunks.size(); ++c) formatChunk(c);
    return chunks;
  }
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute(
      [&] { tbb::parallel_for(size_t{0}, chunks.size(), [&](size_t c) { formatChunk(c); }); });
  return chunks;
}

TextWriter& TextPieces::out() {
  if (!open_) {
    pieces_.emplace_back();
    open_ = true;
  }
  return pieces_.back();
}

void TextPieces::formatEach(size_t count,
                            const std::function<void(TextWriter&, size_t, size_t)>& format) {
  for (TextWriter& chunk : formatChunks(count, threads_, format))
    pieces_.push_back(std::move(chunk));
  open_ = false;
}

size_t TextPieces::size() const {
  size_t bytes = 0;
  for (const TextWriter& piece : pieces_) bytes += piece.size();
  return bytes;
}

void TextPieces::save(const std::string& path) const {
  std::vector<std::string_view> pieces;
  pieces.reserve(pieces_.size());
  for (const TextWriter& piece : pieces_) pieces.push_back(piece.text());
  saveAtomically(path, pieces);
}

void saveAtomically(const std::string& path, std::string_view bytes) {
  saveAtomically(path, std::vector<std::string_view>{bytes});
}

void saveAtomically(const std::string& path, const std::vector<std::string_view>& pieces) {
  const std::string temporary = path + ".part";
  {
    std::FILE* out = std::fopen(temporary.c_str(), "wb");
    if (!out) throw FormatError(path, 0, std::string("cannot write: ") + std::strerror(errno));
    std::setvbuf(out, nullptr, _IONBF, 0);  // the pieces are large: write them as they are
    bool written = true;
    for (std::string_view piece : pieces)
      written = written && std::fwrite(piece.data(), 1, piece.size(), out) == piece.size();
    written = std::fclose(out) == 0 && written;
    if (!written) {
      std::remove(temporary.c_str());
      throw FormatError(path, 0, "cannot write (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw FormatError(path, 0, "cannot replace: " + error.message());
  }
}

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string withoutExtension(const std::string& path) {
  const std::filesystem::path p(path);
  return p.has_extension() ? std::filesystem::path(p).replace_extension().string() : path;
}

}  // namespace fm
