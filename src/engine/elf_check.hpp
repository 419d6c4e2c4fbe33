// A check of a plugin file before dlopen sees it: a shared library cut
// short (a failed copy, a full disk) keeps a valid ELF header whose
// segments lie past the end of the file, and glibc's loader maps them and
// faults with SIGBUS on the first page it touches (measured with a real
// plugin cut after 4 kB: `crossdyn engines` died with status 135). The
// check reads only the headers; a file that is not 64-bit ELF is left for
// dlopen to refuse with its own reason.
#pragma once

#include <optional>
#include <string>

namespace crossdyn {

// Why the ELF file at `path` cannot be complete ("truncated: ..."), or
// nothing if its program headers, loadable segments and section header
// table all lie within the file (or it is not 64-bit ELF at all).
std::optional<std::string> elf_incomplete(const std::string& path);

}  // namespace crossdyn
