#include "core/io/base64_decoding.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>

namespace adit::core {
namespace {

constexpr signed char kNotBase64 = -1, kSpace = -2, kPad = -3;

constexpr std::array<signed char, 256> make_table() {
  std::array<signed char, 256> t{};
  for (auto& v : t) v = kNotBase64;
  const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (int n = 0; n < 64; ++n)
    t[static_cast<unsigned char>(alphabet[n])] = static_cast<signed char>(n);
  for (char c : {' ', '\t', '\r', '\n'}) t[static_cast<unsigned char>(c)] = kSpace;
  t['='] = kPad;
  return t;
}

constexpr std::array<signed char, 256> kTable = make_table();

std::string shown(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7F) return std::string("'") + c + "'";
  char code[8];
  std::snprintf(code, sizeof code, "0x%02X", u);
  return code;
}

}  // namespace

std::string decode_base64(const char* text, std::size_t length, std::size_t wanted) {
  std::string out;
  out.reserve(std::min(wanted, length / 4 * 3 + 3));
  std::size_t at = 0;
  while (out.size() < wanted) {
    std::uint32_t bits = 0;
    int count = 0, pads = 0;
    std::size_t group_start = length;
    while (count < 4) {
      while (at < length && kTable[static_cast<unsigned char>(text[at])] == kSpace) ++at;
      if (at == length) break;
      if (count == 0) group_start = at;
      const signed char v = kTable[static_cast<unsigned char>(text[at])];
      if (v == kNotBase64)
        throw Base64Error(at, shown(text[at]) + " at character " + std::to_string(at) +
                                  " is not a base64 character");
      if (v == kPad) {
        if (count < 2)
          throw Base64Error(at, "'=' padding at character " + std::to_string(at) +
                                    " is too early in its group of four");
        ++pads;
      } else if (pads > 0) {
        throw Base64Error(
            at, "data at character " + std::to_string(at) + " follows '=' padding in its group");
      }
      bits = (bits << 6) | static_cast<std::uint32_t>(v == kPad ? 0 : v);
      ++count;
      ++at;
    }
    if (count == 0)
      throw Base64Error(length, "the base64 data ends after " + std::to_string(out.size()) +
                                    " bytes, " + std::to_string(wanted) + " expected");
    if (count < 4)
      throw Base64Error(group_start, "the base64 data ends inside a group of four, at character " +
                                         std::to_string(length));
    out += static_cast<char>((bits >> 16) & 0xFF);
    if (pads < 2) out += static_cast<char>((bits >> 8) & 0xFF);
    if (pads < 1) out += static_cast<char>(bits & 0xFF);
  }
  out.resize(wanted);
  return out;
}

}  // namespace adit::core
