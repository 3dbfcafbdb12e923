#include "io/ply_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/error.h"

namespace swoop {

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw Error(ErrorCode::unreadable_file, path + ": not a readable PLY file (" + why + ")");
}

struct Property {
  std::string name, type;  // a list's type is that of its items
  std::string count_type;  // lists only
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

enum class Encoding { ascii, little, big };

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

std::size_t type_bytes(const std::string& t, const std::string& path) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  refuse(path, "property type '" + t + "'");
}

Header read_header(std::istream& in, const std::string& path) {
  std::string line;
  if (!std::getline(in, line) || words(line) != std::vector<std::string>{"ply"}) refuse(path, "no 'ply' first line");
  Header h;
  bool format = false;
  while (std::getline(in, line)) {
    const auto w = words(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (!format) refuse(path, "no format line");
      return h;
    }
    if (w[0] == "format" && w.size() >= 2) {
      format = true;
      h.encoding = w[1] == "ascii"                  ? Encoding::ascii
                   : w[1] == "binary_little_endian" ? Encoding::little
                   : w[1] == "binary_big_endian"    ? Encoding::big
                                                    : (refuse(path, "format " + w[1]), Encoding::ascii);
    } else if (w[0] == "element" && w.size() == 3) {
      try {
        h.elements.push_back({w[1], static_cast<std::size_t>(std::stoull(w[2])), {}});
      } catch (const std::exception&) {
        refuse(path, "element count '" + w[2] + "'");
      }
    } else if (w[0] == "property" && !h.elements.empty() && w.size() == 3) {
      type_bytes(w[1], path);
      h.elements.back().properties.push_back({w[2], w[1], ""});
    } else if (w[0] == "property" && !h.elements.empty() && w.size() == 5 && w[1] == "list") {
      type_bytes(w[2], path);
      type_bytes(w[3], path);
      h.elements.back().properties.push_back({w[4], w[3], w[2]});
    } else {
      refuse(path, "header line '" + line + "'");
    }
  }
  refuse(path, "no end_header");
}

// Values one at a time, in the file's encoding.
class ValueReader {
 public:
  ValueReader(std::istream& in, Encoding encoding, const std::string& path)
      : in_(in), encoding_(encoding), path_(path) {}

  double next(const std::string& type) {
    if (encoding_ == Encoding::ascii) {
      double v = 0.0;
      if (!(in_ >> v)) refuse(path_, "ascii data ends early or is not numbers");
      return v;
    }
    std::uint8_t b[8] = {};
    const std::size_t n = std::min(type_bytes(type, path_), sizeof b);  // at most 8: said so the compiler knows
    if (!in_.read(reinterpret_cast<char*>(b), static_cast<std::streamsize>(n))) refuse(path_, "binary data ends early");
    if ((encoding_ == Encoding::big) == (std::endian::native == std::endian::little)) std::reverse(b, b + n);
    return decode(b, type);
  }

 private:
  static double decode(const std::uint8_t* b, const std::string& t) {
    const auto as = [&](auto value) {
      std::memcpy(&value, b, sizeof value);
      return static_cast<double>(value);
    };
    if (t == "char" || t == "int8") return as(std::int8_t{});
    if (t == "uchar" || t == "uint8") return as(std::uint8_t{});
    if (t == "short" || t == "int16") return as(std::int16_t{});
    if (t == "ushort" || t == "uint16") return as(std::uint16_t{});
    if (t == "int" || t == "int32") return as(std::int32_t{});
    if (t == "uint" || t == "uint32") return as(std::uint32_t{});
    if (t == "float" || t == "float32") return as(float{});
    return as(double{});
  }

  std::istream& in_;
  Encoding encoding_;
  const std::string& path_;
};

int index_of(const Element& e, const std::string& name) {
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    if (e.properties[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void read_vertices(const Element& e, ValueReader& values, PlyContents& out, const std::string& path) {
  const int x = index_of(e, "x"), y = index_of(e, "y"), z = index_of(e, "z");
  const int r = index_of(e, "red"), g = index_of(e, "green"), b = index_of(e, "blue");
  if (x < 0 || y < 0 || z < 0) refuse(path, "vertices without x, y and z");
  const bool colours = r >= 0 && g >= 0 && b >= 0;
  // Integer colours span 0..255; float ones 0..1 already.
  const double scale =
      colours && e.properties[static_cast<std::size_t>(r)].type.find("char") != std::string::npos ? 1.0 / 255.0 : 1.0;
  std::vector<double> v(e.properties.size());
  for (std::size_t i = 0; i < e.count; ++i) {
    for (std::size_t p = 0; p < v.size(); ++p) {
      if (!e.properties[p].count_type.empty()) refuse(path, "a list property on vertices");
      v[p] = values.next(e.properties[p].type);
    }
    out.vertices.points_m.emplace_back(v[static_cast<std::size_t>(x)], v[static_cast<std::size_t>(y)],
                                       v[static_cast<std::size_t>(z)]);
    if (colours) {
      out.vertices.colors_rgb.emplace_back(static_cast<float>(v[static_cast<std::size_t>(r)] * scale),
                                           static_cast<float>(v[static_cast<std::size_t>(g)] * scale),
                                           static_cast<float>(v[static_cast<std::size_t>(b)] * scale));
    }
  }
}

// Every row of an element, scalars read past; each list property's items go to on_list(property, items).
template <class OnList>
void read_rows(const Element& e, ValueReader& values, const std::string& path, OnList&& on_list) {
  constexpr double kLongestList = 1e6;
  std::vector<double> items;
  for (std::size_t i = 0; i < e.count; ++i) {
    for (const Property& p : e.properties) {
      if (p.count_type.empty()) {
        values.next(p.type);
        continue;
      }
      const double n = values.next(p.count_type);
      if (!(n >= 0.0 && n <= kLongestList)) refuse(path, "a list of " + std::to_string(n) + " items");
      items.resize(static_cast<std::size_t>(n));
      for (double& item : items) item = values.next(p.type);
      on_list(p, items);
    }
  }
}

void read_faces(const Element& e, ValueReader& values, PlyContents& out, const std::string& path) {
  read_rows(e, values, path, [&](const Property& p, const std::vector<double>& corners) {
    if (p.name != "vertex_indices" && p.name != "vertex_index") return;
    const auto corner = [&](std::size_t k) {
      // An index no int holds names no vertex either; -1 makes the mesh reader refuse the face.
      return corners[k] >= 0.0 && corners[k] < 2147483647.0 ? static_cast<int>(corners[k]) : -1;
    };
    for (std::size_t k = 2; k < corners.size(); ++k) out.triangles.emplace_back(corner(0), corner(k - 1), corner(k));
  });
}

}  // namespace

PlyContents read_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::file_not_found, path + ": no such file");
  const Header h = read_header(in, path);
  ValueReader values(in, h.encoding, path);
  PlyContents out;
  for (const Element& e : h.elements) {
    if (e.name == "vertex") {
      read_vertices(e, values, out, path);
    } else if (e.name == "face") {
      read_faces(e, values, out, path);
    } else {
      read_rows(e, values, path, [](const Property&, const std::vector<double>&) {});
    }
  }
  return out;
}

void write_ply(const std::string& path, const PointCloud& cloud) {
  std::ofstream out(path, std::ios::binary);
  const bool colours = cloud.has_colors();
  out << "ply\nformat binary_little_endian 1.0\ncomment written by swoop\nelement vertex " << cloud.size()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
      << (colours ? "property uchar red\nproperty uchar green\nproperty uchar blue\n" : "") << "end_header\n";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    out.write(reinterpret_cast<const char*>(cloud.points_m[i].data()), 3 * sizeof(double));
    if (!colours) continue;
    for (int c = 0; c < 3; ++c) {
      const auto byte = static_cast<std::uint8_t>(std::lround(std::clamp(cloud.colors_rgb[i][c], 0.0f, 1.0f) * 255.0f));
      out.put(static_cast<char>(byte));
    }
  }
  if (!out) throw Error(ErrorCode::unreadable_file, path + ": cannot write point cloud (check the folder)");
}

}  // namespace swoop
