#include "core/io/vtk_reader.h"

#include "core/io/base64_decoding.h"
#include "core/io/vtk_data_arrays.h"

#include <adit/error.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace adit::core {
namespace {

// A just-enough XML reader for VTK files: elements with attributes, and the
// text of DataArray elements, found by position in the file.
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::size_t content_begin = 0, content_end = 0;  // text between the tags
  std::vector<Element> children;
};

class VtkText {
 public:
  VtkText(const std::string& text, std::string path) : text_(text), path_(std::move(path)) {}

  Element parse_root() {
    std::size_t at = 0;
    // Skip the declaration and comments.
    while (true) {
      at = text_.find('<', at);
      if (at == std::string::npos) fail(text_.size(), "no VTKFile element");
      if (text_.compare(at, 2, "<?") == 0) at = skip_past(at, "?>");
      else if (text_.compare(at, 4, "<!--") == 0) at = skip_past(at, "-->");
      else break;
    }
    Element root = parse_element(at);
    if (root.name != "VTKFile") fail(at, "the root element is '" + root.name + "', not VTKFile");
    return root;
  }

  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    const auto line = 1 + std::count(text_.begin(), text_.begin() + std::min(offset, text_.size()), '\n');
    throw Error(path_ + ":" + std::to_string(line) + ": " + message);
  }

  // The numbers of a DataArray: exactly `expected` of them (any if 0).
  std::vector<double> numbers(const Element& e, std::size_t expected) const {
    const std::string format = attribute(e, "format", "ascii");
    std::vector<double> values;
    if (format == "appended") values = appended_numbers(e);
    else if (format == "binary") values = inline_binary_numbers(e);
    else if (format == "ascii") values = ascii_numbers(e, expected);
    else fail(e.content_begin, "DataArray '" + attribute(e, "Name", "") + "' has format '" + format +
                                   "'; VTK's formats are ascii, binary and appended");
    if (expected != 0 && values.size() != expected)
      fail(e.content_begin, "DataArray '" + attribute(e, "Name", "") + "' has " + std::to_string(values.size()) +
                                " values, expected " + std::to_string(expected));
    return values;
  }

  // The strings of a field data string array (ASCII: each string's bytes
  // as numbers, each ended by 0).
  std::vector<std::string> strings(const Element& e) const {
    std::vector<std::string> out(1);
    for (double code : ascii_numbers(e, 0)) {
      if (code == 0) out.emplace_back();
      else out.back() += static_cast<char>(static_cast<int>(code));
    }
    out.pop_back();
    return out;
  }

  // Where the appended data starts and ends, how it is encoded (raw bytes,
  // as adit writes it, or base64, VTK's default) and how it is packed (from
  // the VTKFile element's attributes).
  void set_appended(const Element& root) {
    for (const Element& c : root.children)
      if (c.name == "AppendedData") {
        const std::string encoding = attribute(c, "encoding", "");
        if (encoding != "raw" && encoding != "base64")
          fail(c.content_begin, "AppendedData has encoding '" + encoding + "'; only raw and base64 are read");
        appended_base64_ = encoding == "base64";
        appended_begin_ = c.content_begin;
        appended_end_ = c.content_end;
      }
    const std::string compressor = attribute(root, "compressor", "");
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
      fail(root.content_begin, "compressor '" + compressor + "' is not supported (only vtkZLibDataCompressor)");
    compressed_ = !compressor.empty();
    const std::string header = attribute(root, "header_type", "UInt32");
    if (header != "UInt64" && header != "UInt32")
      fail(root.content_begin, "header_type '" + header + "' is not supported (only UInt32 and UInt64)");
    header_width_ = header == "UInt64" ? 8 : 4;
  }

  std::string attribute(const Element& e, const std::string& name, const std::string& fallback) const {
    const auto it = e.attributes.find(name);
    return it == e.attributes.end() ? fallback : it->second;
  }

  std::string required(const Element& e, const std::string& name) const {
    const auto it = e.attributes.find(name);
    if (it == e.attributes.end()) fail(e.content_begin, "element " + e.name + " lacks attribute " + name);
    return it->second;
  }

 private:
  std::size_t skip_past(std::size_t at, const char* marker) const {
    const std::size_t end = text_.find(marker, at);
    if (end == std::string::npos) fail(at, "unterminated markup");
    return end + std::char_traits<char>::length(marker);
  }

  std::vector<double> ascii_numbers(const Element& e, std::size_t expected) const {
    std::vector<double> values;
    values.reserve(expected);
    const char* p = text_.data() + e.content_begin;
    const char* end = text_.data() + e.content_end;
    while (true) {
      while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
      if (p >= end) break;
      char* next = nullptr;
      const double v = std::strtod(p, &next);  // reads VTK's "NaN" too
      if (next == p || next > end) fail(static_cast<std::size_t>(p - text_.data()), "'" + std::string(p, std::min<std::size_t>(20, end - p)) + "' is not a number");
      values.push_back(v);
      p = next;
    }
    return values;
  }

  template <class T>
  static std::vector<double> convert(const std::string& bytes) {
    std::vector<double> out(bytes.size() / sizeof(T));
    for (std::size_t n = 0; n < out.size(); ++n) {
      T v;
      std::memcpy(&v, bytes.data() + n * sizeof(T), sizeof(T));
      out[n] = static_cast<double>(v);
    }
    return out;
  }

  std::vector<double> appended_numbers(const Element& e) const {
    const std::string name = attribute(e, "Name", "");
    if (appended_begin_ == 0) fail(e.content_begin, "DataArray '" + name + "' is appended but there is no AppendedData");
    // The offset counts bytes of the section as stored (base64 characters
    // when it is encoded).
    const std::size_t offset = std::strtoull(required(e, "offset").c_str(), nullptr, 10);
    if (offset >= appended_end_ - appended_begin_) fail(e.content_begin, "DataArray '" + name + "' has an offset past the data");
    const std::size_t begin = appended_begin_ + offset;
    return typed_values(e, appended_base64_ ? decoded_bytes(e, begin, appended_end_) : raw_bytes(e, begin, appended_end_));
  }

  // format="binary": base64 text inside the element.
  std::vector<double> inline_binary_numbers(const Element& e) const {
    return typed_values(e, decoded_bytes(e, e.content_begin, e.content_end));
  }

  // An array's bytes stored as they are in text_[begin, end): a header
  // (the byte count, or the compressed blocks' header), then the data.
  std::string raw_bytes(const Element& e, std::size_t begin, std::size_t end) const {
    const std::string name = attribute(e, "Name", "");
    const char* data = text_.data() + begin;
    const std::size_t available = end - begin;
    if (compressed_) return unzip_blocks(data, available, path_ + ": DataArray '" + name + "'", header_width_);
    const std::size_t w = static_cast<std::size_t>(header_width_);
    if (available < w) fail(e.content_begin, "DataArray '" + name + "' ends inside its header");
    const std::uint64_t size = get_header_word(data, header_width_);
    if (size > available - w) fail(e.content_begin, "DataArray '" + name + "' runs past the end of the file");
    return std::string(data + w, size);
  }

  // The same layout base64-encoded in text_[begin, end). Only what the
  // array's header says it holds is decoded (appended arrays follow one
  // another in one section).
  std::string decoded_bytes(const Element& e, std::size_t begin, std::size_t end) const {
    const std::string name = attribute(e, "Name", "");
    const std::size_t w = static_cast<std::size_t>(header_width_);
    const std::size_t most = (end - begin) / 4 * 3;  // what the text could hold
    auto decode = [&](std::size_t bytes) {
      try {
        return decode_base64(text_.data() + begin, end - begin, bytes);
      } catch (const Base64Error& bad) {
        fail(begin + bad.at, "DataArray '" + name + "': " + bad.what());
      }
    };
    if (!compressed_) {
      const std::uint64_t size = get_header_word(decode(w).data(), header_width_);
      if (size > most) fail(e.content_begin, "DataArray '" + name + "' runs past the end of its data");
      return decode(w + size).substr(w);
    }
    const std::uint64_t blocks = get_header_word(decode(3 * w).data(), header_width_);
    if (blocks > most / w) fail(e.content_begin, "DataArray '" + name + "': the compressed data's header is invalid");
    const std::size_t header_bytes = (3 + blocks) * w;
    const std::string header = decode(header_bytes);
    std::uint64_t total = header_bytes;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      total += get_header_word(header.data() + (3 + b) * w, header_width_);
      if (total > most) fail(e.content_begin, "DataArray '" + name + "': compressed block " + std::to_string(b) + " runs past the end of its data");
    }
    const std::string bytes = decode(total);
    return unzip_blocks(bytes.data(), bytes.size(), path_ + ": DataArray '" + name + "'", header_width_);
  }

  std::vector<double> typed_values(const Element& e, const std::string& bytes) const {
    const std::string name = attribute(e, "Name", "");
    const std::string type = required(e, "type");
    if (type == "Float64") return convert<double>(bytes);
    if (type == "Float32") return convert<float>(bytes);
    if (type == "Int64") return convert<std::int64_t>(bytes);
    if (type == "UInt64") return convert<std::uint64_t>(bytes);
    if (type == "Int32") return convert<std::int32_t>(bytes);
    if (type == "UInt32") return convert<std::uint32_t>(bytes);
    if (type == "Int16") return convert<std::int16_t>(bytes);
    if (type == "UInt16") return convert<std::uint16_t>(bytes);
    if (type == "Int8") return convert<std::int8_t>(bytes);
    if (type == "UInt8") return convert<std::uint8_t>(bytes);
    fail(e.content_begin, "DataArray '" + name + "' has type '" + type + "', which is not read");
  }

  static std::string unescape(const std::string& s) {
    std::string r;
    for (std::size_t n = 0; n < s.size(); ++n) {
      if (s[n] != '&') { r += s[n]; continue; }
      const std::size_t semi = s.find(';', n);
      const std::string entity = s.substr(n + 1, semi - n - 1);
      r += entity == "amp" ? "&" : entity == "lt" ? "<" : entity == "gt" ? ">" : entity == "quot" ? "\"" : entity == "apos" ? "'" : "?";
      n = semi == std::string::npos ? s.size() : semi;
    }
    return r;
  }

  // Parses the element whose '<' is at `at`; leaves pos_ after its end.
  Element parse_element(std::size_t at) {
    Element e;
    std::size_t p = at + 1;
    const std::size_t name_end = text_.find_first_of(" \t\r\n/>", p);
    if (name_end == std::string::npos) fail(at, "unterminated tag");
    e.name = text_.substr(p, name_end - p);
    p = name_end;
    while (true) {
      p = text_.find_first_not_of(" \t\r\n", p);
      if (p == std::string::npos) fail(at, "unterminated tag <" + e.name + ">");
      if (text_[p] == '/') {
        if (p + 1 >= text_.size() || text_[p + 1] != '>') fail(p, "malformed tag <" + e.name + ">");
        e.content_begin = e.content_end = p + 2;
        pos_ = p + 2;
        return e;
      }
      if (text_[p] == '>') break;
      const std::size_t eq = text_.find('=', p);
      if (eq == std::string::npos) fail(p, "malformed attribute in <" + e.name + ">");
      std::string key = text_.substr(p, eq - p);
      key.erase(key.find_last_not_of(" \t\r\n") + 1);
      const std::size_t quote = text_.find_first_of("\"'", eq);
      if (quote == std::string::npos) fail(eq, "attribute " + key + " has no quoted value");
      const std::size_t close = text_.find(text_[quote], quote + 1);
      if (close == std::string::npos) fail(quote, "attribute " + key + " is not terminated");
      e.attributes[key] = unescape(text_.substr(quote + 1, close - quote - 1));
      p = close + 1;
    }
    e.content_begin = p + 1;
    if (e.name == "AppendedData") {
      // Raw bytes follow an '_' up to the closing tag, which only the end
      // of the file can locate.
      const std::size_t underscore = text_.find('_', p + 1);
      const std::size_t closing = text_.rfind("</AppendedData>");
      if (underscore == std::string::npos || closing == std::string::npos || closing < underscore)
        fail(at, "AppendedData has no '_' marker or is not closed");
      e.content_begin = underscore + 1;
      e.content_end = closing;
      pos_ = closing + std::char_traits<char>::length("</AppendedData>");
      return e;
    }
    std::size_t q = p + 1;
    while (true) {
      q = text_.find('<', q);
      if (q == std::string::npos) fail(at, "element <" + e.name + "> is not closed");
      if (text_.compare(q, 4, "<!--") == 0) { q = skip_past(q, "-->"); continue; }
      if (text_.compare(q, 2, "</") == 0) {
        const std::size_t gt = text_.find('>', q);
        if (gt == std::string::npos) fail(q, "unterminated closing tag");
        std::string closing = text_.substr(q + 2, gt - q - 2);
        closing.erase(closing.find_last_not_of(" \t\r\n") + 1);
        if (closing != e.name) fail(q, "</" + closing + "> closes <" + e.name + ">");
        e.content_end = q;
        pos_ = gt + 1;
        return e;
      }
      Element child = parse_element(q);
      e.children.push_back(std::move(child));
      q = pos_;
    }
  }

  const std::string& text_;
  std::string path_;
  std::size_t pos_ = 0;
  std::size_t appended_begin_ = 0, appended_end_ = 0;
  bool appended_base64_ = false;
  bool compressed_ = false;
  int header_width_ = 8;  // bytes per header word: 8 for UInt64, 4 for UInt32
};

const Element* child(const Element& e, const std::string& name) {
  for (const Element& c : e.children)
    if (c.name == name) return &c;
  return nullptr;
}

const Element& need(const VtkText& vtk, const Element& e, const std::string& name) {
  const Element* c = child(e, name);
  if (!c) vtk.fail(e.content_begin, "<" + e.name + "> has no <" + name + ">");
  return *c;
}

std::vector<double> parse_triple(const VtkText& vtk, const Element& e, const std::string& attr) {
  std::istringstream in(vtk.required(e, attr));
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

// One DataArray as a field: kind from its component count.
Field to_field(const VtkText& vtk, const Element& array, std::size_t items) {
  Field f;
  f.name = vtk.required(array, "Name");
  const int components = std::atoi(vtk.attribute(array, "NumberOfComponents", "1").c_str());
  if (components == 1) f.kind = FieldKind::Scalar;
  else if (components == 3) f.kind = FieldKind::Vector;
  else if (components == 6) f.kind = FieldKind::SymTensor;
  else vtk.fail(array.content_begin, "DataArray '" + f.name + "' has " + std::to_string(components) +
                                         " components; 1, 3 or 6 are supported");
  f.values = vtk.numbers(array, items * components);
  return f;
}

// vtkDataSetAttributes::HIDDENPOINT.
constexpr int kHiddenPointBit = 2;

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

Grid3D grid_from(const VtkText& vtk, const Element& root, const std::string& path) {
  const Element& image = need(vtk, root, "ImageData");
  const std::vector<double> extent = parse_triple(vtk, image, "WholeExtent");
  const std::vector<double> origin = parse_triple(vtk, image, "Origin");
  const std::vector<double> spacing = parse_triple(vtk, image, "Spacing");
  if (extent.size() != 6 || origin.size() != 3 || spacing.size() != 3)
    vtk.fail(image.content_begin, "ImageData needs WholeExtent (6 numbers), Origin and Spacing (3 each)");
  Grid3D g;
  g.name = stem(path);
  for (int a = 0; a < 3; ++a) {
    g.dims[a] = static_cast<int>(extent[2 * a + 1] - extent[2 * a]) + 1;
    if (g.dims[a] < 1 || g.dims[a] > 1'000'000) vtk.fail(image.content_begin, "WholeExtent is invalid");
  }
  g.spacing = {spacing[0], spacing[1], spacing[2]};
  g.origin = {origin[0] + extent[0] * spacing[0], origin[1] + extent[2] * spacing[1], origin[2] + extent[4] * spacing[2]};
  if (static_cast<double>(g.dims[0]) * g.dims[1] * g.dims[2] > 2e9) vtk.fail(image.content_begin, "grid too large");
  const Element& piece = need(vtk, image, "Piece");
  // Openings: inside_opening (older files: mask), the HIDDENPOINT ghost
  // flag, or NaN values. Values there go back to 0, as grids hold them.
  std::vector<std::uint8_t> hidden(g.point_count(), 0);
  if (const Element* data = child(piece, "PointData")) {
    for (const Element& array : data->children) {
      if (array.name != "DataArray") continue;
      const std::string name = vtk.attribute(array, "Name", "");
      if (name == "inside_opening" || name == "mask" || name == "vtkGhostType") {
        const auto values = vtk.numbers(array, g.point_count());
        const int bit = name == "vtkGhostType" ? kHiddenPointBit : ~0;
        for (std::size_t n = 0; n < values.size(); ++n)
          if (static_cast<int>(values[n]) & bit) hidden[n] = 1;
        continue;
      }
      g.fields.set(to_field(vtk, array, g.point_count()));
    }
  }
  for (const Field& f : g.fields.fields)
    for (std::size_t n = 0; n < f.values.size(); ++n)
      if (std::isnan(f.values[n])) hidden[n / f.components()] = 1;
  for (Field& f : g.fields.fields)
    for (std::size_t n = 0; n < f.values.size(); ++n)
      if (hidden[n / f.components()]) f.values[n] = 0;
  g.mask = std::move(hidden);
  return g;
}

// The field data string array `name` of a dataset element, if any.
std::vector<std::string> field_strings(const VtkText& vtk, const Element& dataset, const std::string& name) {
  if (const Element* data = child(dataset, "FieldData"))
    for (const Element& a : data->children)
      if (a.name == "Array" && vtk.attribute(a, "Name", "") == name) return vtk.strings(a);
  return {};
}

std::vector<TriangleSurface> surfaces_from(const VtkText& vtk, const Element& root, const std::string& path) {
  const Element& grid = need(vtk, root, "UnstructuredGrid");
  const Element& piece = need(vtk, grid, "Piece");
  const std::size_t points = std::strtoull(vtk.required(piece, "NumberOfPoints").c_str(), nullptr, 10);
  const std::size_t cells = std::strtoull(vtk.required(piece, "NumberOfCells").c_str(), nullptr, 10);
  const Element& point_element = need(vtk, need(vtk, piece, "Points"), "DataArray");
  const std::vector<double> xyz = vtk.numbers(point_element, 3 * points);
  const Element& cell_element = need(vtk, piece, "Cells");
  const Element *connectivity = nullptr, *offsets = nullptr, *types = nullptr;
  for (const Element& a : cell_element.children) {
    const std::string name = vtk.attribute(a, "Name", "");
    if (name == "connectivity") connectivity = &a;
    if (name == "offsets") offsets = &a;
    if (name == "types") types = &a;
  }
  if (!connectivity || !offsets || !types) vtk.fail(cell_element.content_begin, "Cells needs connectivity, offsets and types");
  const auto type = vtk.numbers(*types, cells);
  const auto offset = vtk.numbers(*offsets, cells);
  const auto connect = vtk.numbers(*connectivity, 0);
  for (std::size_t c = 0; c < cells; ++c) {
    if (type[c] != 5 || offset[c] != 3.0 * (c + 1))
      vtk.fail(types->content_begin, "cell " + std::to_string(c) + " is not a triangle; only triangle surfaces are read");
  }
  if (connect.size() != 3 * cells) vtk.fail(connectivity->content_begin, "connectivity does not hold 3 indices per cell");
  for (double v : connect)
    if (!(v >= 0 && v < static_cast<double>(points)))
      vtk.fail(connectivity->content_begin, "connectivity refers to point " + std::to_string(v) + " of " + std::to_string(points));

  std::vector<Field> point_fields, cell_fields;
  std::vector<double> surface_of(cells, 0.0);
  if (const Element* data = child(piece, "PointData"))
    for (const Element& a : data->children)
      if (a.name == "DataArray") point_fields.push_back(to_field(vtk, a, points));
  if (const Element* data = child(piece, "CellData"))
    for (const Element& a : data->children) {
      if (a.name != "DataArray") continue;
      const std::string name = vtk.attribute(a, "Name", "");
      if (name == "surface_index" || name == "surface") surface_of = vtk.numbers(a, cells);
      else cell_fields.push_back(to_field(vtk, a, cells));
    }

  const std::vector<std::string> names = field_strings(vtk, grid, "surface_names");
  // One surface per "surface_index" value, vertices renumbered in first-use order.
  std::map<long long, std::size_t> slot;
  std::vector<TriangleSurface> surfaces;
  std::vector<std::vector<std::size_t>> cell_ids, point_ids;
  std::vector<std::map<std::size_t, std::uint32_t>> local;
  for (std::size_t c = 0; c < cells; ++c) {
    const auto key = static_cast<long long>(surface_of[c]);
    auto [it, inserted] = slot.emplace(key, surfaces.size());
    if (inserted) {
      surfaces.emplace_back();
      surfaces.back().name = key >= 0 && key < static_cast<long long>(names.size()) && !names[key].empty()
                                 ? names[key]
                                 : stem(path) + " " + std::to_string(key);
      cell_ids.emplace_back();
      point_ids.emplace_back();
      local.emplace_back();
    }
    const std::size_t s = it->second;
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      const auto global = static_cast<std::size_t>(connect[3 * c + k]);
      auto [p, fresh] = local[s].emplace(global, static_cast<std::uint32_t>(point_ids[s].size()));
      if (fresh) {
        point_ids[s].push_back(global);
        surfaces[s].vertices.push_back({xyz[3 * global], xyz[3 * global + 1], xyz[3 * global + 2]});
      }
      tri[k] = p->second;
    }
    surfaces[s].triangles.push_back(tri);
    cell_ids[s].push_back(c);
  }
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    for (const Field& f : point_fields) {
      Field part{f.name, f.kind, f.unit, {}};
      for (std::size_t p : point_ids[s])
        part.values.insert(part.values.end(), f.values.begin() + p * f.components(), f.values.begin() + (p + 1) * f.components());
      surfaces[s].point_fields.set(std::move(part));
    }
    for (const Field& f : cell_fields) {
      Field part{f.name, f.kind, f.unit, {}};
      for (std::size_t c : cell_ids[s])
        part.values.insert(part.values.end(), f.values.begin() + c * f.components(), f.values.begin() + (c + 1) * f.components());
      surfaces[s].cell_fields.set(std::move(part));
    }
  }
  return surfaces;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

VisualInput parse_vtk_result(const std::string& text, const std::string& path) {
  VtkText vtk(text, path);
  const Element root = vtk.parse_root();
  vtk.set_appended(root);
  const std::string type = vtk.attribute(root, "type", "");
  VisualInput input;
  if (type == "ImageData") input.grids.push_back(grid_from(vtk, root, path));
  else if (type == "UnstructuredGrid") input.surfaces = surfaces_from(vtk, root, path);
  else vtk.fail(0, "VTKFile type '" + type + "' is not ImageData (.vti) or UnstructuredGrid (.vtu)");
  return input;
}

std::map<std::string, std::vector<double>> parse_vtk_arrays(const std::string& text, const std::string& path) {
  VtkText vtk(text, path);
  const Element root = vtk.parse_root();
  vtk.set_appended(root);
  const std::string type = vtk.attribute(root, "type", "");
  const Element& piece = need(vtk, need(vtk, root, type), "Piece");
  std::map<std::string, std::vector<double>> arrays;
  for (const char* section : {"PointData", "CellData"})
    if (const Element* data = child(piece, section))
      for (const Element& a : data->children)
        if (a.name == "DataArray") arrays[std::string(section) + "/" + vtk.attribute(a, "Name", "")] = vtk.numbers(a, 0);
  return arrays;
}

VisualInput read_vtk_result(const std::string& path) { return parse_vtk_result(read_all(path), path); }

Grid3D read_vti(const std::string& path) {
  VisualInput input = read_vtk_result(path);
  if (input.grids.empty()) throw Error(path + ": not an ImageData (.vti) file");
  return std::move(input.grids.front());
}

std::vector<TriangleSurface> read_vtu(const std::string& path) {
  VisualInput input = read_vtk_result(path);
  if (!input.grids.empty()) throw Error(path + ": not an UnstructuredGrid (.vtu) file");
  return std::move(input.surfaces);
}

}  // namespace adit::core
