// Raw-file checks of the mesh formats assimp misreads (see core/scene/mesh_file_checks.h).
//
// The text formats are read a line at a time through LineReader, which splits a line into
// whitespace-separated tokens and counts lines from 1 as editors do. What each check
// accepts was found by reading damaged files with assimp 5.2.5 itself: blank lines are
// skipped by its OFF and ASCII PLY readers, so they are allowed here; a comment line
// inside an OFF's vertex or face list stops its reader with a parse error, so it is
// refused here as a line that is not a vertex or face; two PLY elements on one line are
// read as one, so every element must be on its own line.

#include "core/scene/mesh_file_checks.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/util/input_error.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const fs::path& file, const std::string& message) {
  throw InputError(file.string(), std::nullopt, "", message);
}

[[noreturn]] void FailAt(const fs::path& file, std::size_t line, const std::string& message) {
  throw InputError(file.string(), static_cast<int>(std::min<std::size_t>(line, INT32_MAX)), "",
                   message);
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// A token for a message: quoted, cut to 40 characters.
std::string Quoted(std::string_view token) {
  if (token.size() > 40) return "\"" + std::string(token.substr(0, 40)) + "...\"";
  return "\"" + std::string(token) + "\"";
}

std::string Plural(std::uint64_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// A number as assimp's fast_atoreal reads one: an optional sign, digits, fraction,
/// exponent, or nan / inf (the loader rejects non-finite coordinates itself, naming them).
bool IsNumber(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return end == token.data() + token.size() &&
         (ec == std::errc() || ec == std::errc::result_out_of_range);
}

std::optional<std::uint64_t> ParseCount(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

/// Reads a text file a line at a time, each split into tokens (views into the line).
class LineReader {
 public:
  explicit LineReader(const fs::path& file) : in_(file, std::ios::binary) {
    if (!in_) Fail(file, "cannot open the mesh file for reading");
  }

  /// The next line's tokens (cut at `comment` when given); false at the end of the file.
  bool Next(char comment = '\0') {
    if (!std::getline(in_, line_)) return false;
    ++number_;
    tokens_.clear();
    std::string_view rest = line_;
    if (comment != '\0') rest = rest.substr(0, rest.find(comment));
    for (std::size_t at = 0; at < rest.size();) {
      while (at < rest.size() && IsSpace(rest[at])) ++at;
      std::size_t end = at;
      while (end < rest.size() && !IsSpace(rest[end])) ++end;
      if (end > at) tokens_.push_back(rest.substr(at, end - at));
      at = end;
    }
    return true;
  }

  /// The next line holding a token; false at the end of the file.
  bool NextWithTokens(char comment = '\0') {
    while (Next(comment))
      if (!tokens_.empty()) return true;
    return false;
  }

  /// The next line that is not empty; false at the end of the file. A line of spaces is
  /// not empty: assimp's OFF reader skips empty lines only, and reads a line of spaces as
  /// a vertex or face.
  bool NextNonEmpty() {
    while (Next())
      if (!line_.empty() && line_ != "\r") return true;
    return false;
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::size_t line() const { return number_; }
  std::istream& stream() { return in_; }

 private:
  std::ifstream in_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  std::size_t number_ = 0;
};

std::uintmax_t FileSize(const fs::path& file) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) Fail(file, "cannot read the mesh file's size: " + ec.message());
  return size;
}

// --- STL -------------------------------------------------------------------------------

void CheckAsciiStl(const fs::path& file) {
  LineReader in(file);
  bool in_solid = false, in_facet = false;
  std::size_t facets = 0, vertices = 0, facet_line = 0, solid_line = 0;
  while (in.Next()) {
    const auto& t = in.tokens();
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string_view word = t[i];
      // `solid` and `endsolid` as assimp matches them: as the start of a token, so a name
      // written without a space ("solidcube") is read as assimp reads it.
      if (!in_solid) {
        if (word.substr(0, 5) != "solid")
          FailAt(file, in.line(),
                 "ASCII STL: " + Quoted(word) +
                     " where a new `solid` or the end of the file "
                     "should be (data after `endsolid` would be ignored)");
        in_solid = true;
        solid_line = in.line();
        break;  // the rest of the line is the solid's name
      }
      if (word == "facet") {
        if (in_facet)
          FailAt(file, facet_line,
                 "ASCII STL: facet " + std::to_string(facets) +
                     " has no `endfacet` before the next facet begins");
        in_facet = true;
        ++facets;
        vertices = 0;
        facet_line = in.line();
      } else if (word == "vertex") {
        if (!in_facet) FailAt(file, in.line(), "ASCII STL: a `vertex` outside any facet");
        for (std::size_t k = 1; k <= 3; ++k)
          if (i + k >= t.size() || !IsNumber(t[i + k]))
            FailAt(file, in.line(),
                   "ASCII STL: a vertex needs 3 numbers x y z on its line, got " +
                       (i + k >= t.size() ? std::string("fewer") : Quoted(t[i + k])));
        i += 3;
        ++vertices;
      } else if (word == "endfacet") {
        if (!in_facet) FailAt(file, in.line(), "ASCII STL: `endfacet` without a facet");
        if (vertices != 3)
          FailAt(file, facet_line,
                 "ASCII STL: facet " + std::to_string(facets) + " has " +
                     Plural(vertices, "vertex", "vertices") +
                     "; an STL facet is a triangle of exactly 3 (assimp would keep " +
                     (vertices > 3 ? "the first 3" : "a corrupt triangle") + ")");
        in_facet = false;
      } else if (word.substr(0, 8) == "endsolid") {
        if (in_facet)
          FailAt(file, facet_line,
                 "ASCII STL: facet " + std::to_string(facets) + " has no `endfacet`");
        in_solid = false;
        break;  // the rest of the line is the solid's name
      }
      // normal, outer, loop, endloop and the normal's numbers carry no geometry.
    }
  }
  if (in_facet)
    FailAt(file, facet_line,
           "ASCII STL: the file ends inside facet " + std::to_string(facets) +
               ", with no `endfacet` and no `endsolid`: it is truncated");
  if (in_solid)
    FailAt(file, solid_line,
           "ASCII STL: the solid begun here has no `endsolid`: the file ends after " +
               Plural(facets, "facet", "facets") +
               ", so it is truncated and facets may be missing");
}

}  // namespace

void CheckStlFile(const fs::path& file) {
  const std::uintmax_t size = FileSize(file);
  if (size == 0) Fail(file, "the STL file is empty");
  std::ifstream in(file, std::ios::binary);
  std::array<char, 512> head{};
  in.read(head.data(), head.size());
  const std::size_t got = static_cast<std::size_t>(in.gcount());
  // assimp's own order: a file of exactly 84 + 50 n bytes is binary, whatever it starts with.
  std::uint64_t declared = 0;
  if (size >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, head.data() + 80, 4);  // little-endian, as the format and this host
    declared = n;
    if (84 + 50 * declared == size) return;
  }
  const std::string_view text(head.data(), got);
  const std::size_t start = text.find_first_not_of(" \t\r\n\f\v");
  const bool ascii = start != std::string_view::npos && text.substr(start, 5) == "solid" &&
                     text.find('\0') == std::string_view::npos;
  if (ascii) return CheckAsciiStl(file);
  if (size < 84)
    Fail(file, "not an STL file: " + Plural(size, "byte", "bytes") +
                   ", too short for a binary STL (an 80-byte header and a 4-byte triangle "
                   "count), and not an ASCII STL (which begins with `solid`)");
  Fail(file, "binary STL: the header declares " + Plural(declared, "triangle", "triangles") +
                 ", so the file should have 84 + 50 x " + std::to_string(declared) + " = " +
                 std::to_string(84 + 50 * declared) + " bytes, but it has " + std::to_string(size) +
                 " (it is truncated, or its triangle count is wrong)");
}

// --- OFF -------------------------------------------------------------------------------

void CheckOffFile(const fs::path& file) {
  LineReader in(file);
  if (!in.NextWithTokens('#')) Fail(file, "the OFF file holds no header or counts");
  // The keyword [ST][C][N][4][n]OFF, optional; the counts may follow on its line.
  std::size_t first = 0;
  unsigned dimensions = 3;
  bool homogeneous = false;
  {
    std::string_view k = in.tokens()[0];
    if (k.size() >= 3 && k.substr(k.size() - 3) == "OFF") {
      std::string_view flags = k.substr(0, k.size() - 3);
      auto take = [&](std::string_view f) {
        if (flags.substr(0, f.size()) != f) return false;
        flags.remove_prefix(f.size());
        return true;
      };
      take("ST");
      take("C");
      take("N");
      homogeneous = take("4");
      const bool has_dimension = take("n");
      if (!flags.empty()) FailAt(file, in.line(), "OFF: unknown header keyword " + Quoted(k));
      first = 1;
      if (has_dimension) {
        if (first >= in.tokens().size() && !in.NextWithTokens('#'))
          Fail(file, "OFF: the file ends before the nOFF dimension");
        if (first >= in.tokens().size()) first = 0;
        const auto d = ParseCount(in.tokens()[first]);
        if (!d || *d < 1 || *d > 3)
          FailAt(file, in.line(),
                 "OFF: the nOFF dimension must be 1, 2 or 3, got " + Quoted(in.tokens()[first]));
        dimensions = static_cast<unsigned>(*d);
        ++first;
      }
      if (first >= in.tokens().size()) {
        if (!in.NextWithTokens('#')) Fail(file, "OFF: the file ends before the counts line");
        first = 0;
      }
    }
  }
  const auto& c = in.tokens();
  if (c.size() - first != 3)
    FailAt(file, in.line(),
           "OFF: the counts line must hold 3 integers (vertices faces edges), it holds " +
               std::to_string(c.size() - first) + " values");
  std::array<std::uint64_t, 3> counts{};
  for (int k = 0; k < 3; ++k) {
    const auto v = ParseCount(c[first + k]);
    if (!v || *v > std::numeric_limits<std::uint32_t>::max())
      FailAt(file, in.line(),
             "OFF: the counts line must hold 3 non-negative integers, got " + Quoted(c[first + k]));
    counts[k] = *v;
  }
  const std::uint64_t vertex_count = counts[0], face_count = counts[1];
  const std::size_t needed = dimensions + (homogeneous ? 1 : 0);
  for (std::uint64_t v = 0; v < vertex_count; ++v) {
    if (!in.NextNonEmpty())
      Fail(file, "OFF: the file ends after " + std::to_string(v) + " of the " +
                     Plural(vertex_count, "vertex", "vertices") +
                     " its header declares: it is truncated, or the count is wrong");
    const auto& t = in.tokens();
    if (t.size() < needed || !std::all_of(t.begin(), t.begin() + needed, IsNumber))
      FailAt(file, in.line(),
             "OFF: vertex " + std::to_string(v + 1) + " of " + std::to_string(vertex_count) +
                 " must begin with " + std::to_string(needed) + " numbers, the line holds " +
                 (t.empty() ? std::string("none") : Quoted(t[0]) + (t.size() > 1 ? " ..." : "")));
  }
  for (std::uint64_t f = 0; f < face_count; ++f) {
    if (!in.NextNonEmpty())
      Fail(file, "OFF: the file ends after " + std::to_string(f) + " of the " +
                     Plural(face_count, "face", "faces") +
                     " its header declares: it is truncated, or the count is wrong");
    const auto& t = in.tokens();
    const std::string face = "OFF: face " + std::to_string(f + 1);
    const std::optional<std::uint64_t> parsed = t.empty() ? std::nullopt : ParseCount(t[0]);
    if (!parsed)
      FailAt(file, in.line(),
             face + " must begin with its vertex count, got " +
                 (t.empty() ? std::string("a line of spaces") : Quoted(t[0])) +
                 " (assimp would drop the face)");
    const std::uint64_t k = *parsed;
    if (k == 0) FailAt(file, in.line(), face + " has no vertex");
    if (k > 9)
      FailAt(file, in.line(),
             face + " has " + std::to_string(k) +
                 " vertices; assimp reads OFF faces of at most 9 and would drop it "
                 "(export it triangulated)");
    if (t.size() < 1 + k)
      FailAt(file, in.line(),
             face + " declares " + std::to_string(k) + " vertices but its line lists " +
                 std::to_string(t.size() - 1));
    for (std::size_t i = 1; i <= k; ++i) {
      const auto index = ParseCount(t[i]);
      if (!index)
        FailAt(file, in.line(),
               face + ": vertex index " + Quoted(t[i]) + " is not a non-negative integer");
      if (*index >= vertex_count)
        FailAt(file, in.line(),
               face + " uses vertex " + std::to_string(*index) + " but the file has " +
                   Plural(vertex_count, "vertex", "vertices") +
                   (vertex_count > 0 ? " (numbered 0 to " + std::to_string(vertex_count - 1) + ")"
                                     : std::string()));
    }
  }
  if (in.NextWithTokens('#'))
    FailAt(file, in.line(),
           "OFF: data after the " + Plural(face_count, "face", "faces") +
               " the header declares (is the face count wrong?)");
}

// --- PLY -------------------------------------------------------------------------------

namespace {

enum class PlyFormat { kAscii, kLittleEndian, kBigEndian };

struct PlyProperty {
  std::string name;
  int size = 0;  ///< bytes of the value (of each item, for a list)
  bool integer = false;
  bool is_signed = false;
  bool list = false;
  int count_size = 0;  ///< bytes of a list's count
  bool count_signed = false;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;  ///< the header line declaring it
  std::vector<PlyProperty> properties;
};

/// The spec's scalar types (and their sized aliases): bytes, integer, signed. 0: unknown.
std::array<int, 3> PlyType(std::string_view type) {
  struct Entry {
    std::string_view a, b;
    int size, integer, is_signed;
  };
  static constexpr Entry kTypes[] = {{"char", "int8", 1, 1, 1},     {"uchar", "uint8", 1, 1, 0},
                                     {"short", "int16", 2, 1, 1},   {"ushort", "uint16", 2, 1, 0},
                                     {"int", "int32", 4, 1, 1},     {"uint", "uint32", 4, 1, 0},
                                     {"float", "float32", 4, 0, 1}, {"double", "float64", 8, 0, 1}};
  for (const Entry& e : kTypes)
    if (type == e.a || type == e.b) return {e.size, e.integer, e.is_signed};
  return {0, 0, 0};
}

/// The header's maximum size: real headers end within a few hundred bytes, and a file
/// whose `end_header` never comes is not read to its end line by line.
constexpr std::uintmax_t kMaxPlyHeaderBytes = 1 << 20;

[[noreturn]] void FailNoEndHeader(const fs::path& file) {
  Fail(file, "PLY header has no end_header line (the file is truncated or corrupt)");
}

bool IsFaceIndexList(const PlyElement& e, const PlyProperty& p) {
  return e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

std::string ElementLabel(const PlyElement& e, std::uint64_t i) {
  return "PLY: " + e.name + " " + std::to_string(i + 1) + " of " + std::to_string(e.count);
}

/// Reads one binary value of `size` bytes as an integer (or tells it is not one).
std::int64_t ReadBinaryInteger(const char* bytes, int size, bool is_signed, bool big_endian) {
  unsigned char b[8] = {};
  std::memcpy(b, bytes, static_cast<std::size_t>(size));
  if (big_endian) std::reverse(b, b + size);
  std::uint64_t u = 0;
  for (int k = size; k-- > 0;) u = u << 8 | b[k];
  if (is_signed && size < 8 && (u >> (8 * size - 1)) != 0) u |= ~0ULL << (8 * size);
  return static_cast<std::int64_t>(u);
}

void CheckAsciiPlyBody(const fs::path& file, LineReader& in,
                       const std::vector<PlyElement>& elements, std::uint64_t vertex_count) {
  for (const PlyElement& e : elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      if (!in.NextNonEmpty())
        Fail(file, "PLY: the file ends after " + std::to_string(i) + " of the " +
                       std::to_string(e.count) + " " + e.name +
                       " elements its header declares: it is truncated, or the count is wrong");
      const auto& t = in.tokens();
      std::size_t at = 0;
      for (const PlyProperty& p : e.properties) {
        if (at >= t.size())
          FailAt(file, in.line(),
                 ElementLabel(e, i) + ": the line ends before its " + p.name +
                     " (every element is one line of all its properties)");
        if (!p.list) {
          if (!IsNumber(t[at]))
            FailAt(file, in.line(),
                   ElementLabel(e, i) + ": " + p.name + " " + Quoted(t[at]) + " is not a number");
          ++at;
          continue;
        }
        const auto n = ParseCount(t[at]);
        if (!n)
          FailAt(file, in.line(),
                 ElementLabel(e, i) + ": the count of list " + p.name + " " + Quoted(t[at]) +
                     " is not a non-negative integer");
        ++at;
        if (t.size() - at < *n)
          FailAt(file, in.line(),
                 ElementLabel(e, i) + ": list " + p.name + " declares " + std::to_string(*n) +
                     " values but the line holds " + std::to_string(t.size() - at));
        for (std::uint64_t k = 0; k < *n; ++k, ++at) {
          if (!IsNumber(t[at]))
            FailAt(file, in.line(),
                   ElementLabel(e, i) + ": " + p.name + " value " + Quoted(t[at]) +
                       " is not a number");
          if (IsFaceIndexList(e, p)) {
            const auto index = ParseCount(t[at]);
            if (!index || *index >= vertex_count)
              FailAt(file, in.line(),
                     ElementLabel(e, i) + " uses vertex " + std::string(t[at]) +
                         " but the file has " + Plural(vertex_count, "vertex", "vertices"));
          }
        }
      }
      if (at != t.size())
        FailAt(file, in.line(),
               ElementLabel(e, i) + ": the line holds " + std::to_string(t.size()) +
                   " values, its properties take " + std::to_string(at) +
                   " (every element is one line of all its properties)");
    }
  }
  if (in.NextWithTokens())
    FailAt(file, in.line(),
           "PLY: data after the last element the header declares (is a count wrong?)");
}

void CheckBinaryPlyBody(const fs::path& file, std::istream& in,
                        const std::vector<PlyElement>& elements, std::uint64_t vertex_count,
                        bool big_endian, std::uint64_t body_bytes) {
  std::vector<char> buffer;
  for (const PlyElement& e : elements) {
    bool scalars_only = true;
    std::uint64_t scalar_bytes = 0;
    for (const PlyProperty& p : e.properties) {
      scalars_only = scalars_only && !p.list;
      scalar_bytes += static_cast<std::uint64_t>(p.list ? p.count_size : p.size);
    }
    const auto ends = [&](std::uint64_t i) {
      Fail(file, "PLY: the file ends inside " + e.name + " " + std::to_string(i + 1) + " of the " +
                     std::to_string(e.count) +
                     " its header declares: it is truncated, or the count is wrong");
    };
    if (scalars_only) {  // fixed-size elements: skipped in one stretch
      const std::uint64_t bytes = scalar_bytes * e.count;
      for (std::uint64_t done = 0; done < bytes;) {
        const std::uint64_t step = std::min<std::uint64_t>(bytes - done, 1 << 30);
        in.ignore(static_cast<std::streamsize>(step));
        done += static_cast<std::uint64_t>(in.gcount());
        if (static_cast<std::uint64_t>(in.gcount()) != step)
          ends(scalar_bytes == 0 ? 0 : done / scalar_bytes);
      }
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          if (!in.ignore(p.size) || in.gcount() != p.size) ends(i);
          continue;
        }
        char count_bytes[8];
        if (!in.read(count_bytes, p.count_size)) ends(i);
        const std::int64_t n =
            ReadBinaryInteger(count_bytes, p.count_size, p.count_signed, big_endian);
        if (n < 0)
          Fail(file, ElementLabel(e, i) + ": list " + p.name + " has a negative count (" +
                         std::to_string(n) + ")");
        const std::uint64_t bytes = static_cast<std::uint64_t>(n) * p.size;
        if (bytes > body_bytes) ends(i);  // before anything is allocated for it
        if (!IsFaceIndexList(e, p)) {
          in.ignore(static_cast<std::streamsize>(bytes));
          if (static_cast<std::uint64_t>(in.gcount()) != bytes) ends(i);
          continue;
        }
        buffer.resize(bytes);
        if (!in.read(buffer.data(), static_cast<std::streamsize>(bytes))) ends(i);
        for (std::int64_t k = 0; k < n; ++k) {
          if (!p.integer)
            Fail(file, ElementLabel(e, i) + ": list " + p.name +
                           " holds floating-point "
                           "values where vertex indices belong");
          const std::int64_t index =
              ReadBinaryInteger(buffer.data() + k * p.size, p.size, p.is_signed, big_endian);
          if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count)
            Fail(file, ElementLabel(e, i) + " uses vertex " + std::to_string(index) +
                           " but the file has " + Plural(vertex_count, "vertex", "vertices"));
        }
      }
    }
  }
  std::uint64_t trailing = 0;
  for (char ch; in.get(ch);)
    if (!IsSpace(ch) && ch != '\n') ++trailing;
  if (trailing > 0)
    Fail(file, "PLY: " + Plural(trailing, "byte", "bytes") +
                   " after the last element the header declares (is a count wrong?)");
}

}  // namespace

void CheckPlyFile(const fs::path& file) {
  const std::uintmax_t size = FileSize(file);
  {  // A header cut short is said so first, before its lines are read.
    std::ifstream head(file, std::ios::binary);
    std::string text(static_cast<std::size_t>(std::min<std::uintmax_t>(size, kMaxPlyHeaderBytes)),
                     '\0');
    head.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (text.find("end_header") == std::string::npos) FailNoEndHeader(file);
  }
  LineReader in(file);
  if (!in.Next() || in.tokens().size() != 1 || in.tokens()[0] != "ply")
    FailAt(file, 1, "a PLY file begins with the line `ply`");
  std::optional<PlyFormat> format;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (!ended) {
    if (in.stream().tellg() > static_cast<std::streamoff>(kMaxPlyHeaderBytes) || !in.Next())
      FailNoEndHeader(file);
    const auto& t = in.tokens();
    if (t.empty()) continue;
    const std::string_view key = t[0];
    if (key == "end_header" && t.size() == 1) {
      ended = true;
    } else if (key == "comment" || key == "obj_info") {
    } else if (key == "format") {
      if (format || t.size() != 3 || t[2] != "1.0")
        FailAt(file, in.line(),
               "PLY: the format line must be `format ascii 1.0` (or "
               "binary_little_endian, binary_big_endian), once");
      if (t[1] == "ascii")
        format = PlyFormat::kAscii;
      else if (t[1] == "binary_little_endian")
        format = PlyFormat::kLittleEndian;
      else if (t[1] == "binary_big_endian")
        format = PlyFormat::kBigEndian;
      else
        FailAt(file, in.line(), "PLY: unknown format " + Quoted(t[1]));
    } else if (key == "element") {
      const auto count = t.size() == 3 ? ParseCount(t[2]) : std::nullopt;
      if (!count)
        FailAt(file, in.line(), "PLY: an element line is `element NAME COUNT`, COUNT an integer");
      if (*count > std::numeric_limits<std::uint32_t>::max())
        FailAt(file, in.line(),
               "PLY: element " + std::string(t[1]) + " declares " + std::to_string(*count) +
                   " items, over assimp's 2^32 - 1");
      elements.push_back({std::string(t[1]), *count, in.line(), {}});
    } else if (key == "property") {
      if (elements.empty()) FailAt(file, in.line(), "PLY: a property before any element line");
      PlyProperty p;
      const bool list = t.size() == 5 && t[1] == "list";
      if (!list && t.size() != 3)
        FailAt(file, in.line(),
               "PLY: a property line is `property TYPE NAME` or "
               "`property list COUNT_TYPE TYPE NAME`");
      const auto type = PlyType(t[list ? 3 : 1]);
      if (type[0] == 0)
        FailAt(file, in.line(), "PLY: unknown property type " + Quoted(t[list ? 3 : 1]));
      p.size = type[0];
      p.integer = type[1] != 0;
      p.is_signed = type[2] != 0;
      p.list = list;
      p.name = std::string(t.back());
      if (list) {
        const auto count_type = PlyType(t[2]);
        if (count_type[0] == 0 || count_type[1] == 0)
          FailAt(file, in.line(),
                 "PLY: a list's count type must be an integer type, got " + Quoted(t[2]));
        p.count_size = count_type[0];
        p.count_signed = count_type[2] != 0;
      }
      elements.back().properties.push_back(p);
    } else {
      FailAt(file, in.line(),
             "PLY: unknown header line " + Quoted(key) +
                 " (a header line is format, comment, obj_info, element, "
                 "property or end_header)");
    }
  }
  if (!format) FailAt(file, in.line(), "PLY: the header has no format line");

  // Counts the rest of the file cannot hold are refused before anything is allocated: an
  // ASCII value takes at least 2 bytes (a digit and a separator), a binary one its size.
  const std::streamoff header_end = in.stream().tellg();
  const std::uintmax_t body =
      size - static_cast<std::uintmax_t>(std::max<std::streamoff>(0, header_end));
  std::uint64_t vertex_count = 0;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") vertex_count = e.count;
    std::uint64_t least = 0;
    for (const PlyProperty& p : e.properties)
      least += *format == PlyFormat::kAscii
                   ? 2
                   : static_cast<std::uint64_t>(p.list ? p.count_size : p.size);
    if (least > 0 && e.count > body / least)
      FailAt(file, e.line,
             "PLY: the header declares " + std::to_string(e.count) + " " + e.name +
                 " elements, which take at least " + std::to_string(least) +
                 " bytes each, but the file holds " + std::to_string(body) +
                 " bytes after its header: it is truncated, or the count is wrong");
  }
  if (*format == PlyFormat::kAscii) return CheckAsciiPlyBody(file, in, elements, vertex_count);
  CheckBinaryPlyBody(file, in.stream(), elements, vertex_count, *format == PlyFormat::kBigEndian,
                     body);
}

// --- COLLADA ---------------------------------------------------------------------------

void CheckColladaFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) Fail(file, "cannot open the mesh file for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = 0; (at = text.find("<unit", at)) != std::string::npos; ++at) {
    const std::size_t after = at + 5;
    if (after < text.size() && !std::isspace(static_cast<unsigned char>(text[after])) &&
        text[after] != '/' && text[after] != '>')
      continue;  // another tag, e.g. <unitless>
    const std::size_t close = text.find('>', after);
    const std::string_view tag(text.data() + at,
                               (close == std::string::npos ? text.size() : close) - at);
    std::size_t m = tag.find("meter");
    while (m != std::string_view::npos && m > 0 &&
           !std::isspace(static_cast<unsigned char>(tag[m - 1])))
      m = tag.find("meter", m + 1);
    if (m == std::string_view::npos) continue;  // no meter attribute: 1 m, the default
    std::size_t q = tag.find_first_not_of(" \t\r\n", m + 5);
    if (q == std::string_view::npos || tag[q] != '=') continue;
    q = tag.find_first_not_of(" \t\r\n", q + 1);
    if (q == std::string_view::npos || (tag[q] != '"' && tag[q] != '\'')) continue;
    const std::size_t end = tag.find(tag[q], q + 1);
    if (end == std::string_view::npos) continue;  // malformed XML: assimp's parser says so
    std::string_view value = tag.substr(q + 1, end - q - 1);
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.front())))
      value.remove_prefix(1);
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back())))
      value.remove_suffix(1);
    double meter = 0.0;
    std::string_view digits = value;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    const auto [stop, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), meter);
    const bool number =
        !digits.empty() && ec == std::errc() && stop == digits.data() + digits.size();
    // The line only for the message: counting it per tag would make the check quadratic.
    const auto line = [&] { return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n')); };
    if (!number || !std::isfinite(meter) || !(meter > 0.0))
      FailAt(file, line(),
             "COLLADA <unit meter=\"" + std::string(value) +
                 "\">: the unit must be a positive, finite number of meters (assimp would " +
                 (number && meter < 0.0 ? "reflect the mesh through the origin"
                                        : "scale the mesh by it") +
                 ")");
  }
}

void CheckMeshFile(const fs::path& file) {
  const std::string ext = Lower(file.extension().string());
  {
    std::ifstream in(file, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    if (in.gcount() >= 3 && std::string_view(magic, 3) == "ply") return CheckPlyFile(file);
  }
  if (ext == ".stl") return CheckStlFile(file);
  if (ext == ".off") return CheckOffFile(file);
  if (ext == ".ply") return CheckPlyFile(file);
  if (ext == ".dae") return CheckColladaFile(file);
}

}  // namespace nudge
