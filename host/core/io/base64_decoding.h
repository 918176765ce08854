// Base64 as VTK's XML writers produce it (vtkBase64OutputStream, the
// "binary" inline format and base64 AppendedData): groups of four
// characters of the standard alphabet, each run padded with '=' on its
// own. A compressed array is two runs back to back (its block header, then
// its blocks), so decoding group by group, a padded group ending one run,
// reads both in one pass. Whitespace between characters is skipped (inline
// arrays are indented).
#pragma once

#include <adit/error.h>

#include <cstddef>
#include <string>

namespace adit::core {

// What is wrong and where: `at` counts characters from the start of the
// text given to decode_base64.
class Base64Error : public Error {
 public:
  Base64Error(std::size_t at, const std::string& message) : Error(message), at(at) {}
  std::size_t at;
};

// Decodes whole groups of text[0, length) until `wanted` bytes are out.
// Throws Base64Error on a character outside the alphabet, misplaced
// padding, a group cut short, or text that ends first.
std::string decode_base64(const char* text, std::size_t length, std::size_t wanted);

}  // namespace adit::core
