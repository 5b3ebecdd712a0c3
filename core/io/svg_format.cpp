#include "core/io/svg_format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

#include "core/domain/loops.h"
#include "core/io/format_error.h"
#include "core/io/text_io.h"

namespace fm {

namespace {

// x' = a x + c y + e, y' = b x + d y + f, as SVG's matrix(a b c d e f).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 operator()(const Vec2& p) const {
    return {a * p.x() + c * p.y() + e, b * p.x() + d * p.y() + f};
  }
  Affine operator*(const Affine& o) const {  // this after o
    return {a * o.a + c * o.b, b * o.a + d * o.b,     a * o.c + c * o.d,
            b * o.c + d * o.d, a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
};

// A piece of an outline in the drawing's final coordinates: a line (2 points) or a cubic Bézier
// (4 points). Quadratics are raised to cubics and arcs split into cubics before the transform,
// which maps Béziers to Béziers exactly.
using Piece = std::vector<Vec2>;

struct Outline {
  std::vector<Piece> pieces;
  std::string name;
  int line = 0;
};

struct Attribute {
  std::string name, value;
};

struct Tag {
  std::string name;
  std::vector<Attribute> attributes;
  bool closing = false;      // </name>
  bool selfClosing = false;  // <name ... />
  int line = 0;
  const std::string* find(const char* key) const {
    for (const Attribute& a : attributes)
      if (a.name == key) return &a.value;
    return nullptr;
  }
};

bool isSpace(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == ',';
}

class SvgReader {
 public:
  SvgReader(const std::string& path, const SvgImportOptions& options)
      : path_(path), text_(readTextFile(path)), options_(options) {}

  SvgContents read() {
    std::vector<Affine> transforms{Affine{}};
    std::vector<std::string> open;
    int hidden = 0;  // depth inside elements that are not drawn
    bool sawSvg = false;
    while (std::optional<Tag> tag = nextTag()) {
      if (tag->closing) {
        if (open.empty() || open.back() != tag->name)
          fail(tag->line, "</" + tag->name + "> closes " +
                              (open.empty() ? "nothing" : "<" + open.back() + ">"));
        if (notDrawn(open.back())) --hidden;
        open.pop_back();
        transforms.pop_back();
        continue;
      }
      sawSvg = sawSvg || tag->name == "svg";
      Affine transform = transforms.back();
      if (const std::string* t = tag->find("transform"))
        transform = transform * parseTransform(*t, tag->line);
      if (hidden == 0) element(*tag, transform);
      if (!tag->selfClosing) {
        open.push_back(tag->name);
        transforms.push_back(transform);
        if (notDrawn(tag->name)) ++hidden;
      }
    }
    if (!sawSvg) fail(0, "this is not an SVG drawing: there is no <svg> element");
    if (!open.empty()) fail(lineAt(text_.size()), "<" + open.back() + "> is never closed");
    return assemble();
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw FormatError(path_, line, problem);
  }
  int lineAt(size_t offset) {
    for (; lineScan_ < offset && lineScan_ < text_.size(); ++lineScan_)
      if (text_[lineScan_] == '\n') ++lineCount_;
    return lineCount_;
  }

  static bool notDrawn(const std::string& name) {
    for (const char* n : {"defs", "clipPath", "mask", "marker", "pattern", "symbol"})
      if (name == n) return true;
    return false;
  }

  // --- XML, as much as an SVG drawing needs ---------------------------------------------------

  std::optional<Tag> nextTag() {
    for (;;) {
      pos_ = text_.find('<', pos_);
      if (pos_ == std::string::npos) return std::nullopt;
      const int line = lineAt(pos_);
      if (text_.compare(pos_, 4, "<!--") == 0) {
        skipPast("-->", line, "a comment");
      } else if (text_.compare(pos_, 9, "<![CDATA[") == 0) {
        skipPast("]]>", line, "a CDATA section");
      } else if (text_.compare(pos_, 2, "<?") == 0) {
        skipPast("?>", line, "a processing instruction");
      } else if (text_.compare(pos_, 2, "<!") == 0) {
        skipDeclaration(line);
      } else {
        return tag(line);
      }
    }
  }

  void skipPast(const char* end, int line, const char* what) {
    const size_t at = text_.find(end, pos_);
    if (at == std::string::npos) fail(line, std::string(what) + " is never closed");
    pos_ = at + std::char_traits<char>::length(end);
  }

  void skipDeclaration(int line) {  // <!DOCTYPE ...> with an optional [internal subset]
    int depth = 0;
    for (size_t i = pos_ + 2; i < text_.size(); ++i) {
      if (text_[i] == '[') ++depth;
      if (text_[i] == ']') --depth;
      if (text_[i] == '>' && depth <= 0) {
        pos_ = i + 1;
        return;
      }
    }
    fail(line, "a <! declaration is never closed");
  }

  static bool isNameChar(char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == ':' || ch == '-' || ch == '_' ||
           ch == '.';
  }

  Tag tag(int line) {
    Tag t;
    t.line = line;
    size_t i = pos_ + 1;
    if (i < text_.size() && text_[i] == '/') {
      t.closing = true;
      ++i;
    }
    const size_t nameStart = i;
    while (i < text_.size() && isNameChar(text_[i])) ++i;
    t.name = localName(text_.substr(nameStart, i - nameStart));
    if (t.name.empty()) fail(line, "a '<' that starts no element");
    for (;;) {
      while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
      if (i >= text_.size()) fail(line, "<" + t.name + "> is never closed by '>'");
      if (text_[i] == '>') {
        pos_ = i + 1;
        return t;
      }
      if (text_.compare(i, 2, "/>") == 0) {
        t.selfClosing = true;
        pos_ = i + 2;
        return t;
      }
      const size_t keyStart = i;
      while (i < text_.size() && isNameChar(text_[i])) ++i;
      if (i == keyStart)
        fail(lineAt(i), "unexpected '" + std::string(1, text_[i]) + "' in <" + t.name + ">");
      Attribute a{localName(text_.substr(keyStart, i - keyStart)), {}};
      while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
      if (i >= text_.size() || text_[i] != '=')
        fail(lineAt(i), "attribute '" + a.name + "' of <" + t.name + "> has no value");
      ++i;
      while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
      if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\''))
        fail(lineAt(i), "attribute '" + a.name + "' of <" + t.name + "> is not quoted");
      const size_t end = text_.find(text_[i], i + 1);
      if (end == std::string::npos)
        fail(lineAt(i), "attribute '" + a.name + "' of <" + t.name + "> is never closed");
      a.value = text_.substr(i + 1, end - i - 1);
      t.attributes.push_back(std::move(a));
      i = end + 1;
    }
  }

  // "svg:path" is a path too; "xlink:href" stays "xlink:href" only where it matters (nowhere).
  static std::string localName(std::string name) {
    const size_t colon = name.find(':');
    return colon == std::string::npos ? name : name.substr(colon + 1);
  }

  // --- numbers and transforms -----------------------------------------------------------------

  // Numbers in SVG's compact syntax ("1.5.5" is 1.5 and .5, "1-2" is 1 and -2), skipping
  // whitespace and commas.
  class Numbers {
   public:
    Numbers(const std::string& text, SvgReader& reader, int line)
        : text_(text), reader_(reader), line_(line) {}
    bool atEnd() {
      skip();
      return i_ >= text_.size();
    }
    bool startsNumber() {
      skip();
      if (i_ >= text_.size()) return false;
      const char ch = text_[i_];
      return std::isdigit(static_cast<unsigned char>(ch)) || ch == '-' || ch == '+' || ch == '.';
    }
    char peek() {
      skip();
      return i_ < text_.size() ? text_[i_] : '\0';
    }
    char take() { return text_[i_++]; }
    double number(const char* what) {
      skip();
      const char* begin = text_.data() + i_;
      const char* end = text_.data() + text_.size();
      if (begin < end && *begin == '+') ++begin;
      double value = 0;
      const auto [ptr, ec] = std::from_chars(begin, end, value);
      if (ec != std::errc() || !std::isfinite(value))
        reader_.fail(line_, std::string("expected a number for ") + what + " at '" +
                                text_.substr(i_, std::min<size_t>(20, text_.size() - i_)) + "'");
      i_ = static_cast<size_t>(ptr - text_.data());
      return value;
    }
    bool flag(const char* what) {  // an arc flag: one digit, maybe without a separator
      skip();
      if (i_ < text_.size() && (text_[i_] == '0' || text_[i_] == '1')) return text_[i_++] == '1';
      reader_.fail(line_, std::string("expected 0 or 1 for ") + what);
    }

   private:
    void skip() {
      while (i_ < text_.size() && isSpace(text_[i_])) ++i_;
    }
    const std::string& text_;
    SvgReader& reader_;
    int line_;
    size_t i_ = 0;
  };

  Affine parseTransform(const std::string& text, int line) {
    Affine out;
    size_t i = 0;
    for (;;) {
      while (i < text.size() && isSpace(text[i])) ++i;
      if (i >= text.size()) return out;
      const size_t open = text.find('(', i), close = text.find(')', i);
      if (open == std::string::npos || close == std::string::npos || close < open)
        fail(line, "malformed transform '" + text + "'");
      std::string name = text.substr(i, open - i);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back())))
        name.pop_back();
      const std::string args = text.substr(open + 1, close - open - 1);
      Numbers numbers(args, *this, line);
      std::vector<double> v;
      while (!numbers.atEnd()) v.push_back(numbers.number("a transform argument"));
      out = out * transformOf(name, v, line);
      i = close + 1;
    }
  }

  Affine transformOf(const std::string& name, const std::vector<double>& v, int line) {
    auto need = [&](size_t lo, size_t hi) {
      if (v.size() < lo || v.size() > hi)
        fail(line, name + "() takes " + std::to_string(lo) +
                       (hi > lo ? " to " + std::to_string(hi) : "") + " numbers, not " +
                       std::to_string(v.size()));
    };
    const double degree = M_PI / 180.0;
    if (name == "matrix") {
      need(6, 6);
      return {v[0], v[1], v[2], v[3], v[4], v[5]};
    }
    if (name == "translate") {
      need(1, 2);
      return {1, 0, 0, 1, v[0], v.size() > 1 ? v[1] : 0};
    }
    if (name == "scale") {
      need(1, 2);
      return {v[0], 0, 0, v.size() > 1 ? v[1] : v[0], 0, 0};
    }
    if (name == "rotate") {
      need(1, 3);
      if (v.size() == 2) fail(line, "rotate() takes an angle, or an angle and a centre");
      const double c = std::cos(v[0] * degree), s = std::sin(v[0] * degree);
      const Affine r{c, s, -s, c, 0, 0};
      if (v.size() == 1) return r;
      return Affine{1, 0, 0, 1, v[1], v[2]} * r * Affine{1, 0, 0, 1, -v[1], -v[2]};
    }
    if (name == "skewX") {
      need(1, 1);
      return {1, 0, std::tan(v[0] * degree), 1, 0, 0};
    }
    if (name == "skewY") {
      need(1, 1);
      return {1, std::tan(v[0] * degree), 0, 1, 0, 0};
    }
    fail(line, "unknown transform '" + name + "'");
  }

  double length(const Tag& t, const char* key, double fallback = 0.0) {
    const std::string* value = t.find(key);
    if (!value) return fallback;
    Numbers numbers(*value, *this, t.line);
    return numbers.number(key);  // a unit after it ("px") is ignored
  }

  // --- elements -------------------------------------------------------------------------------

  std::string nameOf(const Tag& t) const {
    if (const std::string* id = t.find("id"); id && !id->empty()) return *id;
    return "<" + t.name + "> at line " + std::to_string(t.line);
  }

  void element(const Tag& t, const Affine& transform) {
    if (t.name == "path") {
      if (const std::string* d = t.find("d")) path(*d, t, transform);
    } else if (t.name == "polygon" || t.name == "polyline") {
      const std::string* points = t.find("points");
      if (!points) return;
      Numbers numbers(*points, *this, t.line);
      std::vector<Vec2> corners;
      while (!numbers.atEnd()) {
        const double x = numbers.number("an x of points");
        corners.emplace_back(x, numbers.number("a y of points"));
      }
      polygon(corners, t, transform);
    } else if (t.name == "rect") {
      rect(t, transform);
    } else if (t.name == "circle" || t.name == "ellipse") {
      const double cx = length(t, "cx"), cy = length(t, "cy");
      const double rx = t.name == "circle" ? length(t, "r") : length(t, "rx");
      const double ry = t.name == "circle" ? rx : length(t, "ry");
      if (!(rx > 0 && ry > 0)) return;  // SVG draws nothing
      Outline o{{}, nameOf(t), t.line};
      Vec2 from(cx + rx, cy);
      for (int k = 1; k <= 4; ++k) {
        const double angle = k * M_PI / 2;
        const Vec2 to(cx + rx * std::cos(angle), cy + ry * std::sin(angle));
        arc(o, from, rx, ry, 0, false, true, to, transform);
        from = to;
      }
      outlines_.push_back(std::move(o));
    }
  }

  void polygon(const std::vector<Vec2>& corners, const Tag& t, const Affine& transform) {
    if (corners.size() < 3) return;
    Outline o{{}, nameOf(t), t.line};
    for (size_t i = 0; i + 1 < corners.size(); ++i)
      o.pieces.push_back({transform(corners[i]), transform(corners[i + 1])});
    outlines_.push_back(std::move(o));
  }

  void rect(const Tag& t, const Affine& transform) {
    const double x = length(t, "x"), y = length(t, "y");
    const double w = length(t, "width"), h = length(t, "height");
    if (!(w > 0 && h > 0)) return;  // SVG draws nothing
    double rx = length(t, "rx", -1), ry = length(t, "ry", -1);
    if (rx < 0) rx = std::max(ry, 0.0);
    if (ry < 0) ry = rx;
    rx = std::min(rx, w / 2);
    ry = std::min(ry, h / 2);
    if (rx <= 0 || ry <= 0) {
      polygon({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}, {x, y}}, t, transform);
      return;
    }
    Outline o{{}, nameOf(t), t.line};
    const std::array<Vec2, 8> p = {
        Vec2(x + rx, y),         Vec2(x + w - rx, y), Vec2(x + w, y + ry), Vec2(x + w, y + h - ry),
        Vec2(x + w - rx, y + h), Vec2(x + rx, y + h), Vec2(x, y + h - ry), Vec2(x, y + ry)};
    for (size_t k = 0; k < 8; k += 2) {
      o.pieces.push_back({transform(p[k]), transform(p[k + 1])});
      arc(o, p[k + 1], rx, ry, 0, false, true, p[(k + 2) % 8], transform);
    }
    outlines_.push_back(std::move(o));
  }

  void path(const std::string& d, const Tag& t, const Affine& transform) {
    Numbers in(d, *this, t.line);
    Outline o{{}, nameOf(t), t.line};
    Vec2 current(0, 0), start(0, 0), lastControl(0, 0);
    char previous = 0, command = 0;
    auto finish = [&] {
      if (!o.pieces.empty()) outlines_.push_back(o);
      o.pieces.clear();
    };
    auto line = [&](const Vec2& to) {
      o.pieces.push_back({transform(current), transform(to)});
      current = to;
    };
    auto cubic = [&](const Vec2& c1, const Vec2& c2, const Vec2& to) {
      o.pieces.push_back({transform(current), transform(c1), transform(c2), transform(to)});
      lastControl = c2;
      current = to;
    };
    auto quadratic = [&](const Vec2& c, const Vec2& to) {
      const Vec2 from = current;
      cubic(from + (c - from) * (2.0 / 3.0), to + (c - to) * (2.0 / 3.0), to);
      lastControl = c;
    };
    while (!in.atEnd()) {
      if (!in.startsNumber()) {
        command = in.take();
        if (!std::strchr("MmLlHhVvCcSsQqTtAaZz", command))
          fail(t.line, std::string("unknown path command '") + command + "'");
      } else if (command == 0) {
        fail(t.line, "a path starts with a command (M), not a number");
      } else if (command == 'Z' || command == 'z') {
        fail(t.line, "a number after Z");
      }
      const bool rel = std::islower(static_cast<unsigned char>(command));
      const Vec2 base = rel ? current : Vec2(0, 0);
      auto point = [&](const char* what) -> Vec2 {
        const double x = in.number(what);
        return Vec2(x, in.number(what)) + base;
      };
      switch (std::toupper(static_cast<unsigned char>(command))) {
        case 'M':
          finish();
          current = start = point("a moveto");
          command = rel ? 'l' : 'L';  // further pairs are lines
          break;
        case 'L':
          line(point("a lineto"));
          break;
        case 'H':
          line(Vec2(in.number("a horizontal lineto") + (rel ? current.x() : 0), current.y()));
          break;
        case 'V':
          line(Vec2(current.x(), in.number("a vertical lineto") + (rel ? current.y() : 0)));
          break;
        case 'C': {
          const Vec2 c1 = point("a curveto"), c2 = point("a curveto");
          cubic(c1, c2, point("a curveto"));
          break;
        }
        case 'S': {
          const bool follows = std::strchr("CcSs", previous) != nullptr;
          const Vec2 c1 = follows ? Vec2(current * 2.0 - lastControl) : current;
          const Vec2 c2 = point("a smooth curveto");
          cubic(c1, c2, point("a smooth curveto"));
          break;
        }
        case 'Q': {
          const Vec2 c = point("a quadratic curveto");
          quadratic(c, point("a quadratic curveto"));
          break;
        }
        case 'T': {
          const bool follows = std::strchr("QqTt", previous) != nullptr;
          quadratic(follows ? Vec2(current * 2.0 - lastControl) : current,
                    point("a smooth quadratic"));
          break;
        }
        case 'A': {
          const double rx = std::abs(in.number("an arc radius")),
                       ry = std::abs(in.number("an arc radius"));
          const double rotation = in.number("an arc rotation");
          const bool large = in.flag("the large-arc flag"), sweep = in.flag("the sweep flag");
          const Vec2 to = point("an arc end");
          arc(o, current, rx, ry, rotation, large, sweep, to, transform);
          current = to;
          break;
        }
        case 'Z':
          if (current != start) line(start);
          current = start;
          finish();
          break;
      }
      previous = command;
    }
    finish();
  }

  // Appends the elliptical arc from `from` to `to` (SVG's endpoint parameters) as cubics of at
  // most a quarter turn each (F.6 of the SVG specification, for the centre parameters).
  void arc(Outline& o, const Vec2& from, double rx, double ry, double rotationDegrees, bool large,
           bool sweep, const Vec2& to, const Affine& transform) {
    if (from == to) return;
    if (!(rx > 0 && ry > 0)) {
      o.pieces.push_back({transform(from), transform(to)});
      return;
    }
    const double phi = rotationDegrees * M_PI / 180.0, cp = std::cos(phi), sp = std::sin(phi);
    const Vec2 half = (from - to) * 0.5;
    const Vec2 p(cp * half.x() + sp * half.y(), -sp * half.x() + cp * half.y());
    const double lambda = (p.x() * p.x()) / (rx * rx) + (p.y() * p.y()) / (ry * ry);
    if (lambda > 1) {
      rx *= std::sqrt(lambda);
      ry *= std::sqrt(lambda);
    }
    const double num = rx * rx * ry * ry - rx * rx * p.y() * p.y() - ry * ry * p.x() * p.x();
    const double den = rx * rx * p.y() * p.y() + ry * ry * p.x() * p.x();
    double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
    if (large == sweep) k = -k;
    const Vec2 cPrime(k * rx * p.y() / ry, -k * ry * p.x() / rx);
    const Vec2 mid = (from + to) * 0.5;
    const Vec2 centre(cp * cPrime.x() - sp * cPrime.y() + mid.x(),
                      sp * cPrime.x() + cp * cPrime.y() + mid.y());
    auto angleOf = [](const Vec2& u) { return std::atan2(u.y(), u.x()); };
    const double theta = angleOf(Vec2((p.x() - cPrime.x()) / rx, (p.y() - cPrime.y()) / ry));
    double delta = angleOf(Vec2((-p.x() - cPrime.x()) / rx, (-p.y() - cPrime.y()) / ry)) - theta;
    if (sweep && delta < 0) delta += 2 * M_PI;
    if (!sweep && delta > 0) delta -= 2 * M_PI;
    const int parts = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / (M_PI / 2) - 1e-9)));
    const double step = delta / parts;
    const double alpha = 4.0 / 3.0 * std::tan(step / 4);
    auto onEllipse = [&](double t) -> Vec2 {
      const Vec2 e(rx * std::cos(t), ry * std::sin(t));
      return Vec2(cp * e.x() - sp * e.y(), sp * e.x() + cp * e.y()) + centre;
    };
    auto tangent = [&](double t) -> Vec2 {
      const Vec2 e(-rx * std::sin(t), ry * std::cos(t));
      return Vec2(cp * e.x() - sp * e.y(), sp * e.x() + cp * e.y());
    };
    Vec2 a = from;
    for (int i = 0; i < parts; ++i) {
      const double t0 = theta + i * step, t1 = t0 + step;
      const Vec2 b = i + 1 == parts ? to : onEllipse(t1);
      o.pieces.push_back({transform(a), transform(a + tangent(t0) * alpha),
                          transform(b - tangent(t1) * alpha), transform(b)});
      a = b;
    }
  }

  // --- flattening and the domain --------------------------------------------------------------

  static void flatten(const Piece& c, double tolerance, std::vector<Vec2>& out, int depth = 0) {
    // The control points' distance from the chord bounds the curve's.
    const Vec2 chord = c[3] - c[0];
    const double len = chord.norm();
    auto distance = [&](const Vec2& q) {
      return len > 0 ? std::abs(cross(c[0], c[3], q)) / len : (q - c[0]).norm();
    };
    if (depth >= 16 || std::max(distance(c[1]), distance(c[2])) <= tolerance) {
      out.push_back(c[3]);
      return;
    }
    const Vec2 ab = (c[0] + c[1]) * 0.5, bc = (c[1] + c[2]) * 0.5, cd = (c[2] + c[3]) * 0.5;
    const Vec2 abc = (ab + bc) * 0.5, bcd = (bc + cd) * 0.5, m = (abc + bcd) * 0.5;
    flatten({c[0], ab, abc, m}, tolerance, out, depth + 1);
    flatten({m, bcd, cd, c[3]}, tolerance, out, depth + 1);
  }

  SvgContents assemble() {
    SvgContents out;
    BBox box;
    for (const Outline& o : outlines_)
      for (const Piece& piece : o.pieces)
        for (const Vec2& q : piece) box.extend(q);
    if (box.empty()) fail(0, "the drawing has no path, polygon, polyline, rect, circle or ellipse");
    for (const Outline& o : outlines_)
      for (const Piece& piece : o.pieces)
        for (const Vec2& q : piece)
          if (!finite(q)) fail(o.line, "a point of '" + o.name + "' is not finite");
    const double extent = std::max(box.size().x(), box.size().y());
    out.tolerance = options_.tolerance > 0 ? options_.tolerance : 1e-3 * extent;
    if (!(out.tolerance > 0)) out.tolerance = 1.0;  // a drawing of one point: nothing to flatten
    const double merge = 1e-9 * extent;
    std::vector<std::vector<Vec2>> loops;
    std::vector<const Outline*> owner;
    for (const Outline& o : outlines_) {
      std::vector<Vec2> loop{o.pieces.front().front()};
      for (const Piece& piece : o.pieces) {
        if (piece.size() == 2)
          loop.push_back(piece[1]);
        else
          flatten(piece, out.tolerance, loop);
      }
      for (Vec2& q : loop) q = Vec2(q.x(), -q.y());  // SVG's y grows downwards
      // A closing arc or relative line ends a rounding error away from where its subpath began.
      auto same = [merge](const Vec2& p, const Vec2& q) { return (p - q).norm() <= merge; };
      loop.erase(std::unique(loop.begin(), loop.end(), same), loop.end());
      while (loop.size() > 1 && same(loop.front(), loop.back())) loop.pop_back();
      if (loop.size() < 3) continue;
      loops.push_back(std::move(loop));
      owner.push_back(&o);
    }
    if (loops.empty()) fail(0, "no outline of the drawing has three distinct points");
    std::vector<int> depth(loops.size(), 0);
    for (size_t i = 0; i < loops.size(); ++i)
      for (size_t j = 0; j < loops.size(); ++j)
        if (i != j && insidePolygon(loops[j], loops[i].front())) ++depth[i];
    Domain& d = out.domain;
    d.idBase = 1;
    for (size_t i = 0; i < loops.size(); ++i) {
      const bool hole = depth[i] % 2 == 1;
      const int marker = hole ? 2 : 1;
      const int first = static_cast<int>(d.vertices.size());
      const int n = static_cast<int>(loops[i].size());
      for (const Vec2& q : loops[i]) d.addVertex(q, 0.0, marker);
      for (int k = 0; k < n; ++k) d.addSegment(first + k, first + (k + 1) % n, marker);
      if (hole) {
        std::vector<std::vector<Vec2>> islands;  // the loops directly inside this hole
        for (size_t j = 0; j < loops.size(); ++j)
          if (depth[j] == depth[i] + 1 && insidePolygon(loops[i], loops[j].front()))
            islands.push_back(loops[j]);
        d.holes.push_back(pointInsideLoop(loops[i], islands));
      }
      out.loops.push_back({owner[i]->name, owner[i]->line, first, n, hole});
    }
    return out;
  }

  std::string path_;
  std::string text_;
  SvgImportOptions options_;
  size_t pos_ = 0;
  size_t lineScan_ = 0;
  int lineCount_ = 1;
  std::vector<Outline> outlines_;
};

}  // namespace

SvgContents readSvg(const std::string& path, const SvgImportOptions& options) {
  return SvgReader(path, options).read();
}

}  // namespace fm
