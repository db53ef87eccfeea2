// PLY vertices (the format of point_cloud_reader.hpp).  The header is parsed into a list of
// elements with their properties; the data are then walked element by element, reading x, y, z
// of "vertex" and skipping everything else (binary lists by their count, ASCII by lines).
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "fragdem/io/point_cloud_parse.hpp"
#include "fragdem/io/point_cloud_reader.hpp"

namespace fragdem::io {
namespace {

enum class Encoding { kAscii, kLittle, kBig };

struct Property {
  std::string name;
  int size = 0;  // bytes of a scalar, or of a list item
  bool is_float = false;
  bool is_list = false;
  int count_size = 0;  // bytes of a list's count
};

struct Element {
  std::string name;
  std::size_t count = 0;
  int line = 0;
  std::vector<Property> props;
};

// Byte size of a PLY type name, 0 if unknown; is_float for float/double types.
int type_size(std::string_view t, bool& is_float) {
  is_float = t == "float" || t == "float32" || t == "double" || t == "float64";
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

struct Header {
  Encoding encoding = Encoding::kAscii;
  std::vector<Element> elements;
  std::size_t data_offset = 0;  // first byte after "end_header\n"
  int end_line = 0;             // line of end_header
};

Header parse_header(const std::string& path, const std::string& text) {
  Header h;
  bool has_format = false, ended = false;
  std::size_t offset = 0;
  cloud::for_each_line(text, [&](int n, std::string_view line) {
    offset += line.size() + 1;
    const auto t = cloud::tokens(line);
    if (n == 1) {
      if (t.size() != 1 || t[0] != "ply")
        cloud::fail(path, 1, "expected \"ply\" as the first line");
      return true;
    }
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") return true;
    if (t[0] == "format") {
      if (t.size() != 3 || t[2] != "1.0")
        cloud::fail(path, n, "expected \"format <encoding> 1.0\"");
      if (t[1] == "ascii")
        h.encoding = Encoding::kAscii;
      else if (t[1] == "binary_little_endian")
        h.encoding = Encoding::kLittle;
      else if (t[1] == "binary_big_endian")
        h.encoding = Encoding::kBig;
      else
        cloud::fail(path, n,
                    "unknown format \"" + std::string(t[1]) +
                        "\" (expected ascii, binary_little_endian or binary_big_endian)");
      has_format = true;
    } else if (t[0] == "element") {
      double c = -1;
      if (t.size() != 3 || !cloud::parse_double(t[2], c) || c < 0 ||
          c != static_cast<double>(static_cast<std::size_t>(c)))
        cloud::fail(path, n, "expected \"element <name> <count>\" with a count >= 0");
      h.elements.push_back({std::string(t[1]), static_cast<std::size_t>(c), n, {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) cloud::fail(path, n, "a property before any \"element\" line");
      Property p;
      bool f = false;
      if (t.size() == 5 && t[1] == "list") {
        p.is_list = true;
        p.count_size = type_size(t[2], f);
        p.size = type_size(t[3], p.is_float);
        p.name = std::string(t[4]);
        if (p.count_size == 0 || f || p.size == 0)
          cloud::fail(path, n, "expected \"property list <integer type> <type> <name>\"");
      } else if (t.size() == 3) {
        p.size = type_size(t[1], p.is_float);
        p.name = std::string(t[2]);
        if (p.size == 0)
          cloud::fail(path, n, "unknown property type \"" + std::string(t[1]) + "\"");
      } else {
        cloud::fail(path, n, "expected \"property <type> <name>\" or \"property list ...\"");
      }
      h.elements.back().props.push_back(p);
    } else if (t[0] == "end_header") {
      ended = true;
      h.end_line = n;
      h.data_offset = std::min(offset, text.size());
      return false;
    } else {
      cloud::fail(path, n, "unknown header line \"" + std::string(line) + "\"");
    }
    return true;
  });
  if (!ended) cloud::fail(path, 0, "no \"end_header\" line");
  if (!has_format) cloud::fail(path, h.end_line, "no \"format\" line in the header");
  return h;
}

// Index of x, y, z in the vertex element; fails unless all three are float or double scalars.
std::array<int, 3> xyz_columns(const std::string& path, const Element& e) {
  std::array<int, 3> col{-1, -1, -1};
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    for (std::size_t j = 0; j < e.props.size(); ++j) {
      if (e.props[j].name == names[k]) col[static_cast<std::size_t>(k)] = static_cast<int>(j);
    }
    const int j = col[static_cast<std::size_t>(k)];
    if (j < 0 || e.props[static_cast<std::size_t>(j)].is_list ||
        !e.props[static_cast<std::size_t>(j)].is_float)
      cloud::fail(
          path, e.line,
          std::string("element vertex needs a property float or double \"") + names[k] + "\"");
  }
  return col;
}

// A float/double, or an unsigned list count, of `size` bytes stored with encoding `enc`.
double read_scalar(const char* p, int size, bool is_float, Encoding enc) {
  unsigned char b[8] = {};
  const bool little = std::endian::native == std::endian::little;
  const bool swap = (enc == Encoding::kBig) == little;
  for (int i = 0; i < size && i < 8; ++i)
    b[i] = static_cast<unsigned char>(p[swap ? size - 1 - i : i]);  // native order
  if (is_float && size == 4) {
    float f = 0;
    std::memcpy(&f, b, 4);
    return static_cast<double>(f);
  }
  if (is_float) {
    double d = 0;
    std::memcpy(&d, b, 8);
    return d;
  }
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) {
    v = (v << 8) | b[little ? size - 1 - i : i];
  }
  return static_cast<double>(v);
}

std::vector<Vec3> read_binary(const std::string& path, const std::string& text, const Header& h) {
  std::vector<Vec3> points;
  std::size_t at = h.data_offset;
  const auto need = [&](std::size_t bytes, const Element& e, std::size_t i) {
    if (at + bytes > text.size())
      cloud::fail(path, h.end_line,
                  "binary data end at byte " + std::to_string(text.size()) + " inside " + e.name +
                      " " + std::to_string(i + 1) + " of " + std::to_string(e.count) +
                      " (file truncated?)");
  };
  for (const Element& e : h.elements) {
    const bool vertex = e.name == "vertex";
    const auto col = vertex ? xyz_columns(path, e) : std::array<int, 3>{-1, -1, -1};
    for (std::size_t i = 0; i < e.count; ++i) {
      Vec3 p = Vec3::Zero();
      for (std::size_t j = 0; j < e.props.size(); ++j) {
        const Property& q = e.props[j];
        if (q.is_list) {
          need(static_cast<std::size_t>(q.count_size), e, i);
          const double n = read_scalar(text.data() + at, q.count_size, false, h.encoding);
          at += static_cast<std::size_t>(q.count_size);
          need(static_cast<std::size_t>(n) * static_cast<std::size_t>(q.size), e, i);
          at += static_cast<std::size_t>(n) * static_cast<std::size_t>(q.size);
          continue;
        }
        need(static_cast<std::size_t>(q.size), e, i);
        for (int k = 0; k < 3; ++k) {
          if (vertex && col[static_cast<std::size_t>(k)] == static_cast<int>(j))
            p[k] = read_scalar(text.data() + at, q.size, true, h.encoding);
        }
        at += static_cast<std::size_t>(q.size);
      }
      if (vertex) {
        if (!p.allFinite())
          cloud::fail(path, h.end_line, "vertex " + std::to_string(i + 1) + " is not finite");
        points.push_back(p);
      }
    }
  }
  return points;
}

std::vector<Vec3> read_ascii(const std::string& path, const std::string& text, const Header& h) {
  std::vector<Vec3> points;
  std::size_t e = 0, i = 0;  // current element and instance
  int last = h.end_line;
  const auto skip_empty = [&] {
    while (e < h.elements.size() && i == h.elements[e].count) {
      ++e;
      i = 0;
    }
  };
  skip_empty();
  cloud::for_each_line(
      std::string_view(text).substr(h.data_offset), [&](int n, std::string_view line) {
        const int ln = h.end_line + n;
        const auto t = cloud::tokens(line);
        if (t.empty()) return true;
        last = ln;
        if (e == h.elements.size())
          cloud::fail(path, ln, "more data lines than the header's elements declare");
        const Element& el = h.elements[e];
        if (el.name == "vertex") {
          const auto col = xyz_columns(path, el);
          if (t.size() < el.props.size())
            cloud::fail(path, ln,
                        "expected " + std::to_string(el.props.size()) + " values for vertex " +
                            std::to_string(i + 1) + ", got " + std::to_string(t.size()));
          Vec3 p;
          for (int k = 0; k < 3; ++k) {
            const auto tok = t[static_cast<std::size_t>(col[static_cast<std::size_t>(k)])];
            if (!cloud::parse_double(tok, p[k]) || !std::isfinite(p[k]))
              cloud::fail(path, ln,
                          "expected a finite number for vertex " + std::to_string(i + 1) +
                              ", got \"" + std::string(tok) + "\"");
          }
          points.push_back(p);
        }
        ++i;
        skip_empty();
        return true;
      });
  if (e < h.elements.size())
    cloud::fail(path, last,
                "data end inside " + h.elements[e].name + " " + std::to_string(i + 1) + " of " +
                    std::to_string(h.elements[e].count) + " (file truncated?)");
  return points;
}

}  // namespace

std::vector<Vec3> read_ply(const std::string& path) {
  const std::string text = cloud::read_bytes(path);
  const Header h = parse_header(path, text);
  const Element* vertex = nullptr;
  for (const Element& e : h.elements) {
    if (e.name == "vertex") vertex = &e;
  }
  if (vertex == nullptr) cloud::fail(path, h.end_line, "no \"element vertex\" in the header");
  xyz_columns(path, *vertex);
  std::vector<Vec3> points =
      h.encoding == Encoding::kAscii ? read_ascii(path, text, h) : read_binary(path, text, h);
  if (points.empty()) cloud::fail(path, vertex->line, "element vertex has no vertices");
  return points;
}

}  // namespace fragdem::io
