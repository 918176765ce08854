#include "core/plugins/elf_file.h"

#include <adit/error.h>

#include <elf.h>

#include <cstring>

namespace adit::core {

namespace {

// The machine this host was built for: a plugin for another one cannot load.
constexpr std::uint16_t host_machine() {
#if defined(__x86_64__)
  return EM_X86_64;
#elif defined(__aarch64__)
  return EM_AARCH64;
#else
  return EM_NONE;  // unknown: the machine check is skipped
#endif
}

// The C string starting at offset in a string table, bounded by the table.
std::string string_at(const std::vector<char>& table, std::uint64_t offset) {
  if (offset >= table.size()) return {};
  const char* start = table.data() + offset;
  return std::string(start, strnlen(start, table.size() - offset));
}

}  // namespace

ElfFile::ElfFile(const std::string& path) : in_(path, std::ios::binary) {
  if (!in_) throw Error("cannot open the file");
  in_.seekg(0, std::ios::end);
  file_size_ = static_cast<std::uint64_t>(in_.tellg());

  Elf64_Ehdr header;
  if (file_size_ < sizeof header) throw Error("not an ELF shared library (file too short)");
  std::vector<char> bytes = read(0, sizeof header);
  std::memcpy(&header, bytes.data(), sizeof header);
  if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0) throw Error("not an ELF shared library");
  if (header.e_ident[EI_CLASS] != ELFCLASS64) throw Error("not a 64-bit ELF library");
  if (header.e_ident[EI_DATA] != ELFDATA2LSB) throw Error("not a little-endian ELF library");
  if (header.e_type != ET_DYN) throw Error("not a shared library (ELF type " + std::to_string(header.e_type) + ")");
  if (host_machine() != EM_NONE && header.e_machine != host_machine())
    throw Error("built for another processor (ELF machine " + std::to_string(header.e_machine) + ")");
  if (header.e_shoff == 0) throw Error("the library has no section headers");
  if (header.e_shentsize != sizeof(Elf64_Shdr)) throw Error("unexpected ELF section header size");

  // Large counts live in the first section header (SHN_XINDEX convention).
  auto read_header = [&](std::uint64_t index) {
    Elf64_Shdr sh;
    std::vector<char> raw = read(header.e_shoff + index * sizeof sh, sizeof sh);
    std::memcpy(&sh, raw.data(), sizeof sh);
    return sh;
  };
  std::uint64_t count = header.e_shnum;
  std::uint64_t names_index = header.e_shstrndx;
  if (count == 0) count = read_header(0).sh_size;
  if (names_index == SHN_XINDEX) names_index = read_header(0).sh_link;
  if (count > (file_size_ - header.e_shoff) / sizeof(Elf64_Shdr))
    throw Error("truncated ELF section headers");
  if (names_index >= count) throw Error("bad ELF section name table index");

  std::vector<Elf64_Shdr> headers;
  headers.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) headers.push_back(read_header(i));
  const Elf64_Shdr& names_header = headers[names_index];
  std::vector<char> names = read(names_header.sh_offset, names_header.sh_size);
  for (const Elf64_Shdr& sh : headers) {
    sections_.push_back({string_at(names, sh.sh_name), sh.sh_type, sh.sh_offset, sh.sh_size,
                         sh.sh_link, sh.sh_entsize});
  }
}

std::vector<char> ElfFile::read(std::uint64_t offset, std::uint64_t size) {
  if (offset > file_size_ || size > file_size_ - offset) throw Error("truncated ELF file");
  std::vector<char> bytes(size);
  in_.seekg(static_cast<std::streamoff>(offset));
  in_.read(bytes.data(), static_cast<std::streamsize>(size));
  if (!in_) throw Error("cannot read the file");
  return bytes;
}

std::optional<std::vector<char>> ElfFile::section(const std::string& name) {
  for (const Section& s : sections_) {
    if (s.name != name) continue;
    if (s.type == SHT_NOBITS) return std::vector<char>(s.size, 0);
    return read(s.offset, s.size);
  }
  return std::nullopt;
}

bool ElfFile::defines_dynamic_symbol(const std::string& name) {
  for (const Section& s : sections_) {
    if (s.type != SHT_DYNSYM) continue;
    if (s.link >= sections_.size()) throw Error("bad ELF dynamic string table index");
    if (s.entry_size != sizeof(Elf64_Sym)) throw Error("unexpected ELF symbol size");
    const Section& strings = sections_[s.link];
    std::vector<char> table = read(strings.offset, strings.size);
    std::vector<char> symbols = read(s.offset, s.size);
    for (std::size_t at = 0; at + sizeof(Elf64_Sym) <= symbols.size(); at += sizeof(Elf64_Sym)) {
      Elf64_Sym sym;
      std::memcpy(&sym, symbols.data() + at, sizeof sym);
      if (sym.st_shndx != SHN_UNDEF && string_at(table, sym.st_name) == name) return true;
    }
  }
  return false;
}

}  // namespace adit::core
