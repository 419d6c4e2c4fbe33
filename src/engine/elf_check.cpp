#include "engine/elf_check.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <vector>

namespace crossdyn {

namespace {
// "bytes A..B" of a region, for the reason.
std::string region(unsigned long long begin, unsigned long long size) {
  return "bytes " + std::to_string(begin) + ".." + std::to_string(begin + size);
}
}  // namespace

std::optional<std::string> elf_incomplete(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;  // dlopen says why it cannot open it
  const auto file_size = static_cast<unsigned long long>(in.tellg());
  Elf64_Ehdr eh{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(&eh), sizeof eh)) return std::nullopt;  // "file too short"
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 || eh.e_ident[EI_CLASS] != ELFCLASS64)
    return std::nullopt;

  const std::string cut = "truncated: the file has " + std::to_string(file_size) + " bytes but ";
  // Sizes as unsigned long long: offsets and counts come from the file and
  // may be anything; the products below cannot overflow 64 bits (16-bit
  // counts times 16-bit entry sizes).
  const unsigned long long ph_size = 1ULL * eh.e_phnum * eh.e_phentsize;
  if (eh.e_phoff > file_size || ph_size > file_size - eh.e_phoff)
    return cut + "its program headers are at " + region(eh.e_phoff, ph_size);
  if (eh.e_phentsize < sizeof(Elf64_Phdr)) return std::nullopt;  // malformed: dlopen refuses it
  std::vector<char> table(ph_size);
  in.seekg(static_cast<std::streamoff>(eh.e_phoff));
  if (!in.read(table.data(), static_cast<std::streamsize>(ph_size)))
    return cut + "its program headers cannot be read";
  for (unsigned i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph{};
    std::memcpy(&ph, table.data() + 1ULL * i * eh.e_phentsize, sizeof ph);
    if (ph.p_type != PT_LOAD) continue;
    if (ph.p_offset > file_size || ph.p_filesz > file_size - ph.p_offset)
      return cut + "loadable segment " + std::to_string(i) + " is at " + region(ph.p_offset, ph.p_filesz);
  }
  // The loader does not read section headers, but they sit at the end of
  // the file: a cut that spared every segment still shows here.
  const unsigned long long sh_size = 1ULL * eh.e_shnum * eh.e_shentsize;
  if (eh.e_shoff != 0 && (eh.e_shoff > file_size || sh_size > file_size - eh.e_shoff))
    return cut + "its section headers are at " + region(eh.e_shoff, sh_size);
  return std::nullopt;
}

}  // namespace crossdyn
