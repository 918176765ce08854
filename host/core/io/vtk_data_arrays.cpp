#include "core/io/vtk_data_arrays.h"

#include <adit/error.h>

#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstring>
#include <thread>
#include <type_traits>

namespace adit::core {
namespace {

// Fast over best: stress fields are doubles that compress little anyway,
// and a 128^3 grid should not take minutes to write.
constexpr int kCompressionLevel = Z_BEST_SPEED;

void put_u64(std::string& out, std::uint64_t v) {
  char b[8];
  for (int k = 0; k < 8; ++k) b[k] = static_cast<char>((v >> (8 * k)) & 0xFF);
  out.append(b, 8);
}

template <class T>
void put_ascii(std::ostream& out, T v) {
  if constexpr (std::is_floating_point_v<T>) {
    put_vtk_number(out, static_cast<double>(v));
  } else {
    char buffer[24];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, static_cast<long long>(v));
    out.write(buffer, r.ptr - buffer);
  }
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string r;
  for (char c : text) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

void put_vtk_number(std::ostream& out, double value) {
  if (std::isnan(value)) {
    out << "NaN";
    return;
  }
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, r.ptr - buffer);
}

std::string zlib_blocks(const void* bytes, std::size_t size) {
  const std::size_t blocks = (size + kVtkBlockSize - 1) / kVtkBlockSize;
  std::vector<std::string> packed(blocks);
  const auto* in = static_cast<const unsigned char*>(bytes);
  std::atomic<bool> failed{false};
  // Blocks are independent: compress them on every core (zlib dominates
  // the write time of a large grid).
  auto work = [&](std::size_t first, std::size_t step) {
    std::vector<unsigned char> buffer(compressBound(kVtkBlockSize));
    for (std::size_t b = first; b < blocks; b += step) {
      const std::size_t length = std::min(kVtkBlockSize, size - b * kVtkBlockSize);
      uLongf out_length = static_cast<uLongf>(buffer.size());
      if (compress2(buffer.data(), &out_length, in + b * kVtkBlockSize, static_cast<uLong>(length),
                    kCompressionLevel) != Z_OK)
        failed = true;
      else
        packed[b].assign(reinterpret_cast<const char*>(buffer.data()), out_length);
    }
  };
  const std::size_t threads =
      std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), std::max<std::size_t>(1, blocks / 8));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
  work(0, threads);
  for (std::thread& t : pool) t.join();
  if (failed) throw Error("zlib could not compress a block");

  std::size_t total = 24 + 8 * blocks;
  for (const std::string& p : packed) total += p.size();
  std::string out;
  out.reserve(total);
  put_u64(out, blocks);
  put_u64(out, kVtkBlockSize);
  put_u64(out, size % kVtkBlockSize);
  for (const std::string& p : packed) put_u64(out, p.size());
  for (const std::string& p : packed) out += p;
  return out;
}

std::uint64_t get_header_word(const char* p, int width) {
  std::uint64_t v = 0;
  for (int k = width - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(p[k]);
  return v;
}

std::string unzip_blocks(const char* data, std::size_t available, const std::string& what, int header_width) {
  auto fail = [&](const std::string& why) -> void { throw Error(what + ": " + why); };
  const std::size_t w = static_cast<std::size_t>(header_width);
  if (available < 3 * w) fail("compressed data ends inside its header");
  const std::uint64_t blocks = get_header_word(data, header_width),
                      block_size = get_header_word(data + w, header_width),
                      last = get_header_word(data + 2 * w, header_width);
  if (block_size == 0 || block_size > (std::uint64_t{1} << 30) || last > block_size ||
      blocks > (available - 3 * w) / w)
    fail("the compressed data's header is invalid");
  const char* sizes = data + 3 * w;
  std::size_t at = 3 * w + w * blocks;
  std::string out;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t packed = get_header_word(sizes + w * b, header_width);
    if (packed > available - at) fail("compressed block " + std::to_string(b) + " runs past the end of the file");
    const std::uint64_t expected = (b + 1 == blocks && last != 0) ? last : block_size;
    const std::size_t start = out.size();
    out.resize(start + expected);
    uLongf length = static_cast<uLongf>(expected);
    if (uncompress(reinterpret_cast<unsigned char*>(&out[start]), &length,
                   reinterpret_cast<const unsigned char*>(data + at), static_cast<uLong>(packed)) != Z_OK ||
        length != expected)
      fail("compressed block " + std::to_string(b) + " is corrupt");
    at += packed;
  }
  return out;
}

std::string VtkArrayWriter::file_attributes() const {
  std::string a = "byte_order=\"LittleEndian\" header_type=\"UInt64\"";
  if (encoding_ == VtkEncoding::Binary) a += " compressor=\"vtkZLibDataCompressor\"";
  return a;
}

template <class T>
void VtkArrayWriter::write_array(std::ostream& xml, const char* type, const std::string& name, int components,
                                 const std::vector<T>& values) {
  xml << "<DataArray type=\"" << type << "\"";
  if (!name.empty()) xml << " Name=\"" << xml_escape(name) << "\"";
  xml << " NumberOfComponents=\"" << components << "\"";
  if (encoding_ == VtkEncoding::Binary) {
    xml << " format=\"appended\" offset=\"" << appended_.size() << "\"/>\n";
    appended_ += zlib_blocks(values.data(), values.size() * sizeof(T));
    return;
  }
  xml << " format=\"ascii\">\n";
  for (std::size_t i = 0; i < values.size(); ++i) {
    put_ascii(xml, values[i]);
    xml << ((i + 1) % static_cast<std::size_t>(components) == 0 ? '\n' : ' ');
  }
  xml << "</DataArray>\n";
}

void VtkArrayWriter::write(std::ostream& xml, const std::string& name, int components,
                           const std::vector<double>& values) {
  write_array(xml, "Float64", name, components, values);
}
void VtkArrayWriter::write(std::ostream& xml, const std::string& name, int components,
                           const std::vector<float>& values) {
  write_array(xml, "Float32", name, components, values);
}
void VtkArrayWriter::write(std::ostream& xml, const std::string& name, int components,
                           const std::vector<std::int64_t>& values) {
  write_array(xml, "Int64", name, components, values);
}
void VtkArrayWriter::write(std::ostream& xml, const std::string& name, int components,
                           const std::vector<std::int32_t>& values) {
  write_array(xml, "Int32", name, components, values);
}
void VtkArrayWriter::write(std::ostream& xml, const std::string& name, int components,
                           const std::vector<std::uint8_t>& values) {
  write_array(xml, "UInt8", name, components, values);
}

void VtkArrayWriter::write_appended(std::ostream& xml) const {
  if (encoding_ != VtkEncoding::Binary) return;
  xml << "<AppendedData encoding=\"raw\">\n_";
  xml.write(appended_.data(), static_cast<std::streamsize>(appended_.size()));
  xml << "\n</AppendedData>\n";
}

}  // namespace adit::core
