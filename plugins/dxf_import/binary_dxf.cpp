#include "binary_dxf.h"

#include <adit/error.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <type_traits>

namespace adit::dxf {
namespace {

constexpr std::string_view kSentinel{"AutoCAD Binary DXF\r\n\x1a\0", 22};

enum class ValueType { String, Boolean, Int16, Int32, Int64, Double, Chunk };

bool within(int code, int first, int last) {
  return code >= first && code <= last;
}

// DXF reference, "Group code value types" (the ranges ezdxf and GDAL use).
ValueType value_type(int code) {
  if (within(code, 10, 59) || within(code, 110, 149) || within(code, 210, 239) ||
      within(code, 460, 469) || within(code, 1010, 1059))
    return ValueType::Double;
  if (within(code, 60, 79) || within(code, 170, 179) || within(code, 270, 289) ||
      within(code, 370, 389) || within(code, 400, 409) || within(code, 1060, 1070))
    return ValueType::Int16;
  if (within(code, 90, 99) || within(code, 420, 459) || code == 1071) return ValueType::Int32;
  if (within(code, 160, 169)) return ValueType::Int64;
  if (within(code, 290, 299)) return ValueType::Boolean;
  if (within(code, 310, 319) || code == 1004) return ValueType::Chunk;
  return ValueType::String;
}

class Cursor {
 public:
  Cursor(const std::string& label, std::string_view bytes) : label_(label), bytes_(bytes) {}
  bool done() const { return at_ >= bytes_.size(); }
  std::size_t offset() const { return at_; }

  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    throw Error(label_ + ": binary DXF: " + what + " at byte offset " + std::to_string(offset));
  }
  // `count` bytes from here, or an error naming what was cut short.
  const char* take(std::size_t count, std::size_t group_start, const char* what) {
    if (bytes_.size() - at_ < count) fail(group_start, std::string("the file ends inside ") + what);
    const char* p = bytes_.data() + at_;
    at_ += count;
    return p;
  }
  template <class T>
  T little_endian(std::size_t group_start, const char* what) {
    const auto* p = reinterpret_cast<const unsigned char*>(take(sizeof(T), group_start, what));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= std::uint64_t(p[i]) << (8 * i);
    T out;
    if constexpr (sizeof(T) == 8) {
      std::memcpy(&out, &v, 8);
    } else {
      using U = std::conditional_t<sizeof(T) == 2, std::uint16_t, std::uint32_t>;
      const U narrow = static_cast<U>(v);
      std::memcpy(&out, &narrow, sizeof(T));
    }
    return out;
  }
  std::string_view zero_terminated(std::size_t group_start) {
    const std::size_t end = bytes_.find('\0', at_);
    if (end == std::string_view::npos)
      fail(group_start, "the file ends inside a string (no terminating zero)");
    const std::string_view s = bytes_.substr(at_, end - at_);
    at_ = end + 1;
    return s;
  }

 private:
  const std::string& label_;
  std::string_view bytes_;
  std::size_t at_ = kSentinel.size();
};

template <class T>
void append_number(std::string& out, const char* format, T value) {
  char text[40];
  std::snprintf(text, sizeof text, format, value);
  out += text;
}

}  // namespace

bool is_binary_dxf(std::string_view bytes) {
  return bytes.substr(0, kSentinel.size()) == kSentinel;
}

std::string ascii_from_binary_dxf(const std::string& label, std::string_view bytes) {
  if (!is_binary_dxf(bytes)) throw Error(label + ": not a binary DXF file (no sentinel)");
  Cursor in(label, bytes);
  // R13 and later write two-byte codes: the first group (0, "SECTION") then
  // begins with two zero bytes; R12 writes one byte and the string follows.
  const bool two_byte_codes =
      bytes.size() > kSentinel.size() + 1 && bytes[kSentinel.size() + 1] == '\0';
  std::string out;
  out.reserve(bytes.size() * 2);
  while (!in.done()) {
    const std::size_t start = in.offset();
    int code = 0;
    if (two_byte_codes) {
      code = in.little_endian<std::int16_t>(start, "a group code");
    } else {
      code = static_cast<unsigned char>(*in.take(1, start, "a group code"));
      if (code == 255) code = in.little_endian<std::int16_t>(start, "an extended group code");
    }
    if (code < 0 || code > 1071)
      in.fail(start, "group code " + std::to_string(code) + " is not a DXF group code");
    append_number(out, "%d", code);
    out += '\n';
    switch (value_type(code)) {
      case ValueType::String: {
        // A line break inside a value would split the ASCII pair.
        for (char c : in.zero_terminated(start)) out += (c == '\n' || c == '\r') ? ' ' : c;
        break;
      }
      case ValueType::Boolean:
        append_number(out, "%d",
                      int(static_cast<unsigned char>(*in.take(1, start, "a boolean value"))));
        break;
      case ValueType::Int16:
        append_number(out, "%d", int(in.little_endian<std::int16_t>(start, "a 16-bit integer")));
        break;
      case ValueType::Int32:
        append_number(out, "%ld", long(in.little_endian<std::int32_t>(start, "a 32-bit integer")));
        break;
      case ValueType::Int64:
        append_number(
            out, "%lld",
            static_cast<long long>(in.little_endian<std::int64_t>(start, "a 64-bit integer")));
        break;
      case ValueType::Double:
        append_number(out, "%.17g", in.little_endian<double>(start, "a double"));
        break;
      case ValueType::Chunk: {
        const std::size_t length =
            static_cast<unsigned char>(*in.take(1, start, "a binary chunk's length"));
        const char* chunk = in.take(length, start, "a binary chunk");
        for (std::size_t i = 0; i < length; ++i)
          append_number(out, "%02X", unsigned(static_cast<unsigned char>(chunk[i])));
        break;
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace adit::dxf
