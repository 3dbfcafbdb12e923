#include "io/pcd_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace swoop {

namespace {

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  // within a point record (binary) or a column block (binary_compressed)
};

struct Header {
  std::vector<Field> fields;
  std::size_t points = 0, record_bytes = 0;
  std::string data;
};

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw Error(ErrorCode::unreadable_file, path + ": not a readable PCD file (" + why + ")");
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

template <class Apply>
void per_field(Header& h, const std::vector<std::string>& w, const std::string& path, Apply&& apply) {
  if (w.size() != h.fields.size() + 1) refuse(path, w[0] + " does not give one value per field");
  for (std::size_t i = 0; i < h.fields.size(); ++i) apply(h.fields[i], w[i + 1]);
}

int positive(const std::string& text, const std::string& path) {
  try {
    const int n = std::stoi(text);
    if (n > 0) return n;
  } catch (const std::exception&) {
  }
  refuse(path, "'" + text + "' is not a positive number");
}

bool is_packed_colour(const Field& f) { return f.name == "rgb" || f.name == "rgba"; }

// Each field's offset in a point's record, and the record's size.
void lay_out(Header& h) {
  h.record_bytes = 0;
  for (Field& f : h.fields) {
    f.offset = h.record_bytes;
    h.record_bytes += static_cast<std::size_t>(f.size * f.count);
  }
}

Header read_header(std::istream& in, const std::string& path) {
  Header h;
  std::size_t width = 0, height = 1;
  std::string line;
  while (h.data.empty() && std::getline(in, line)) {
    const auto w = words(line);
    if (w.empty() || w[0].starts_with("#")) continue;
    if (w[0] == "FIELDS" || w[0] == "COLUMNS") {
      for (std::size_t i = 1; i < w.size(); ++i) h.fields.push_back({w[i]});
    } else if (w[0] == "SIZE") {
      per_field(h, w, path, [&](Field& f, const std::string& v) { f.size = positive(v, path); });
    } else if (w[0] == "TYPE") {
      per_field(h, w, path, [&](Field& f, const std::string& v) { f.type = v.empty() ? '?' : v[0]; });
    } else if (w[0] == "COUNT") {
      per_field(h, w, path, [&](Field& f, const std::string& v) { f.count = positive(v, path); });
    } else if (w[0] == "WIDTH" && w.size() == 2) {
      width = static_cast<std::size_t>(positive(w[1], path));
    } else if (w[0] == "HEIGHT" && w.size() == 2) {
      height = static_cast<std::size_t>(positive(w[1], path));
    } else if (w[0] == "POINTS" && w.size() == 2) {
      h.points = static_cast<std::size_t>(positive(w[1], path));
    } else if (w[0] == "DATA" && w.size() == 2) {
      h.data = w[1];
    } else if (w[0] != "VERSION" && w[0] != "VIEWPOINT") {
      refuse(path, "unknown header line '" + w[0] + "'");
    }
  }
  if (h.fields.empty() || h.data.empty()) refuse(path, "no FIELDS or no DATA line");
  if (h.points == 0) h.points = width * height;
  for (Field& f : h.fields) {
    if (std::string("FIU").find(f.type) == std::string::npos)
      refuse(path, "field type '" + std::string(1, f.type) + "'");
    const bool sized =
        f.type == 'F' ? f.size == 4 || f.size == 8 : f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8;
    if (!sized) refuse(path, "field " + f.name + " of " + std::to_string(f.size) + " bytes");
  }
  lay_out(h);
  return h;
}

double scalar(const std::uint8_t* p, const Field& f) {
  const auto as = [&](auto value) {
    std::memcpy(&value, p, sizeof value);
    return static_cast<double>(value);
  };
  if (f.type == 'F') return f.size == 8 ? as(double{}) : as(float{});
  if (f.type == 'U')
    return f.size == 1   ? as(std::uint8_t{})
           : f.size == 2 ? as(std::uint16_t{})
           : f.size == 4 ? as(std::uint32_t{})
                         : as(std::uint64_t{});
  return f.size == 1   ? as(std::int8_t{})
         : f.size == 2 ? as(std::int16_t{})
         : f.size == 4 ? as(std::int32_t{})
                       : as(std::int64_t{});
}

// Packed colour (PCL): the bytes b, g, r, a of a 4-byte field, whatever its declared type.
Eigen::Vector3f colour(const std::uint8_t* p) {
  return {static_cast<float>(p[2] / 255.0), static_cast<float>(p[1] / 255.0), static_cast<float>(p[0] / 255.0)};
}

// LZF (liblzf's format, as PCL writes it): literal runs and back references. Refuses anything that would read or
// write out of bounds.
std::vector<std::uint8_t> lzf_decompress(const std::uint8_t* in, std::size_t in_size, std::size_t out_size,
                                         const std::string& path) {
  std::vector<std::uint8_t> out(out_size);
  std::size_t i = 0, o = 0;
  while (i < in_size) {
    const std::size_t ctrl = in[i++];
    if (ctrl < 32) {
      const std::size_t run = ctrl + 1;
      if (i + run > in_size || o + run > out_size) refuse(path, "LZF literal run out of bounds");
      std::memcpy(out.data() + o, in + i, run);
      i += run;
      o += run;
      continue;
    }
    std::size_t length = ctrl >> 5;
    if (length == 7) {
      if (i >= in_size) refuse(path, "LZF data cut short");
      length += in[i++];
    }
    if (i >= in_size) refuse(path, "LZF data cut short");
    const std::size_t back = ((ctrl & 0x1f) << 8) + in[i++] + 1;
    length += 2;
    if (back > o || o + length > out_size) refuse(path, "LZF back reference out of bounds");
    for (std::size_t k = 0; k < length; ++k, ++o) out[o] = out[o - back];
  }
  if (o != out_size) refuse(path, "LZF data shorter than declared");
  return out;
}

const Field* find(const Header& h, const std::string& name) {
  for (const Field& f : h.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

// Points from records laid out one after the other (binary), or one column per field (binary_compressed).
PointCloud unpack(const Header& h, const std::vector<std::uint8_t>& bytes, bool by_column, const std::string& path) {
  const Field *x = find(h, "x"), *y = find(h, "y"), *z = find(h, "z");
  if (!x || !y || !z) refuse(path, "no x, y and z fields");
  const auto colour_field = std::find_if(h.fields.begin(), h.fields.end(), is_packed_colour);
  const Field* rgb = colour_field != h.fields.end() && colour_field->size == 4 ? &*colour_field : nullptr;
  if (bytes.size() < h.points * h.record_bytes) refuse(path, "data shorter than its header says");
  const auto at = [&](const Field& f, std::size_t i) {
    return bytes.data() + (by_column ? f.offset * h.points + i * static_cast<std::size_t>(f.size * f.count)
                                     : i * h.record_bytes + f.offset);
  };
  PointCloud cloud;
  cloud.points_m.reserve(h.points);
  for (std::size_t i = 0; i < h.points; ++i) {
    cloud.points_m.emplace_back(scalar(at(*x, i), *x), scalar(at(*y, i), *y), scalar(at(*z, i), *z));
    if (rgb) cloud.colors_rgb.push_back(colour(at(*rgb, i)));
  }
  return cloud;
}

// Numbers kept as parsed (Open3D reads ascii coordinates as doubles, whatever SIZE says): every field but a
// packed colour becomes 8 bytes wide, then unpacked as binary.
PointCloud read_ascii(Header h, std::istream& in, const std::string& path) {
  for (Field& f : h.fields) {
    if (!is_packed_colour(f)) f = {f.name, 8, f.type == 'F' ? 'F' : 'I', f.count, 0};
  }
  lay_out(h);
  std::vector<std::uint8_t> bytes;  // grown point by point: a POINTS line cannot make it allocate what is not there
  for (std::size_t i = 0; i < h.points; ++i) {
    bytes.resize((i + 1) * h.record_bytes);
    for (const Field& f : h.fields) {
      for (int c = 0; c < f.count; ++c) {
        std::string token;
        if (!(in >> token)) refuse(path, "ascii data ends at point " + std::to_string(i));
        std::uint8_t* p = bytes.data() + i * h.record_bytes + f.offset + static_cast<std::size_t>(c * f.size);
        if (f.size == 4) {  // a packed colour: its bits, as a float or an integer
          // strtof, not stof: packed colours are often denormal floats, which stof refuses as out of range.
          const auto bits = f.type == 'F' ? std::bit_cast<std::uint32_t>(std::strtof(token.c_str(), nullptr))
                                          : static_cast<std::uint32_t>(std::stoul(token));
          std::memcpy(p, &bits, 4);
        } else if (f.type == 'F') {
          const double v = std::stod(token);
          std::memcpy(p, &v, 8);
        } else {
          const long long v = std::stoll(token);
          std::memcpy(p, &v, 8);
        }
      }
    }
  }
  return unpack(h, bytes, false, path);
}

}  // namespace

PointCloud read_pcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::file_not_found, path + ": no such file");
  const Header h = read_header(in, path);
  try {
    if (h.data == "ascii") return read_ascii(h, in, path);
  } catch (const std::logic_error&) {  // stod and friends on a token that is not a number
    refuse(path, "ascii data that is not numbers");
  }
  const std::vector<std::uint8_t> rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (h.data == "binary") return unpack(h, rest, false, path);
  if (h.data != "binary_compressed") refuse(path, "DATA " + h.data);
  if (rest.size() < 8) refuse(path, "no compressed sizes");
  std::uint32_t compressed = 0, uncompressed = 0;
  std::memcpy(&compressed, rest.data(), 4);
  std::memcpy(&uncompressed, rest.data() + 4, 4);
  if (compressed > rest.size() - 8) refuse(path, "compressed data shorter than declared");
  if (uncompressed != h.points * h.record_bytes) refuse(path, "compressed data of another size than the header's");
  // LZF gives at most 264 bytes for 3 (its longest back reference): a larger claim is forged, refused before it
  // is allocated.
  if (uncompressed > static_cast<std::uint64_t>(compressed) * 88) refuse(path, "more data declared than LZF can hold");
  return unpack(h, lzf_decompress(rest.data() + 8, compressed, uncompressed, path), true, path);
}

void write_pcd(const std::string& path, const PointCloud& cloud) {
  std::ofstream out(path, std::ios::binary);
  const bool colours = cloud.has_colors();
  out << "# .PCD v0.7 - Point Cloud Data file format (swoop)\nVERSION 0.7\nFIELDS x y z" << (colours ? " rgb" : "")
      << "\nSIZE 4 4 4" << (colours ? " 4" : "") << "\nTYPE F F F" << (colours ? " F" : "") << "\nCOUNT 1 1 1"
      << (colours ? " 1" : "") << "\nWIDTH " << cloud.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
      << cloud.size() << "\nDATA binary\n";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f p = cloud.points_m[i].cast<float>();
    out.write(reinterpret_cast<const char*>(p.data()), 12);
    if (!colours) continue;
    const auto byte = [&](int c) {
      return static_cast<std::uint8_t>(std::lround(std::clamp(cloud.colors_rgb[i][c], 0.0f, 1.0f) * 255.0f));
    };
    const std::uint8_t bgra[4] = {byte(2), byte(1), byte(0), 0};
    out.write(reinterpret_cast<const char*>(bgra), 4);
  }
  if (!out) throw Error(ErrorCode::unreadable_file, path + ": cannot write point cloud (check the folder)");
}

}  // namespace swoop
