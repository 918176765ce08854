// The DataArray elements of VTK XML files, in either of the encodings VTK
// reads: ASCII text inside the element, or (the default, what ParaView
// writes) binary data appended after the XML in zlib-compressed blocks
// (vtkZLibDataCompressor with header_type UInt64: a header of UInt64
// [block count, block size, size of the last partial block or 0,
// compressed size of each block], then the blocks; the appended section is
// raw, starting after an '_').
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace adit::core {

enum class VtkEncoding { Binary, Ascii };

// Uncompressed bytes per zlib block (VTK's default).
inline constexpr std::size_t kVtkBlockSize = 32768;

// Collects arrays for one file: each call writes the element into `xml` and,
// for the binary encoding, its compressed data into the appended section.
class VtkArrayWriter {
 public:
  explicit VtkArrayWriter(VtkEncoding encoding) : encoding_(encoding) {}

  VtkEncoding encoding() const { return encoding_; }

  // The VTKFile element's attributes that say how arrays are stored.
  std::string file_attributes() const;

  // One DataArray. `name` may be empty (Points); `components` 1, 3, 6, ...
  void write(std::ostream& xml, const std::string& name, int components, const std::vector<double>& values);
  void write(std::ostream& xml, const std::string& name, int components, const std::vector<float>& values);
  void write(std::ostream& xml, const std::string& name, int components, const std::vector<std::int64_t>& values);
  void write(std::ostream& xml, const std::string& name, int components, const std::vector<std::int32_t>& values);
  void write(std::ostream& xml, const std::string& name, int components, const std::vector<std::uint8_t>& values);

  // The <AppendedData> element (empty for ASCII), to follow the dataset.
  void write_appended(std::ostream& xml) const;

 private:
  template <class T>
  void write_array(std::ostream& xml, const char* type, const std::string& name, int components,
                   const std::vector<T>& values);

  VtkEncoding encoding_;
  std::string appended_;
};

// Compresses `bytes` into the vtkZLibDataCompressor layout described above.
std::string zlib_blocks(const void* bytes, std::size_t size);

// The inverse; throws adit::Error with `what` in the message on bad data.
// header_width: bytes per header word, 8 for header_type UInt64 (as Adit
// writes) or 4 for UInt32 (VTK's default).
std::string unzip_blocks(const char* data, std::size_t available, const std::string& what,
                         int header_width = 8);

// A little-endian header word of `width` bytes (4 or 8).
std::uint64_t get_header_word(const char* p, int width);

// Text safe inside an XML attribute.
std::string xml_escape(const std::string& text);

// Writes NaN as VTK writes it ("NaN"), other numbers in the shortest form
// that reads back to the same value.
void put_vtk_number(std::ostream& out, double value);

}  // namespace adit::core
