// Reads what the plugin registry needs from an ELF64 shared library without
// loading it: the bytes of a named section and whether a dynamic symbol is
// defined. Every offset is checked against the file size, so a truncated or
// hostile file gives an error, never a crash.
#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace adit::core {

class ElfFile {
 public:
  // Throws adit::Error with a short reason ("not an ELF file", "truncated
  // section headers", ...) that the registry shows after the file name.
  explicit ElfFile(const std::string& path);

  // The section's bytes, or nothing when the file has no section of that name.
  std::optional<std::vector<char>> section(const std::string& name);
  // True when .dynsym defines (not merely references) the symbol.
  bool defines_dynamic_symbol(const std::string& name);

 private:
  struct Section {
    std::string name;
    std::uint32_t type;
    std::uint64_t offset;
    std::uint64_t size;
    std::uint32_t link;
    std::uint64_t entry_size;
  };
  std::vector<char> read(std::uint64_t offset, std::uint64_t size);

  std::ifstream in_;
  std::uint64_t file_size_ = 0;
  std::vector<Section> sections_;
};

}  // namespace adit::core
