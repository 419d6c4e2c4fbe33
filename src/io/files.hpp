// Writing whole files so that a failure never leaves half of one behind.
#pragma once

#include <string>

namespace crossdyn::io {

// Writes `text` to a temporary file beside `path`, then renames it over
// `path`. Creates missing parent directories. Throws InputError naming the
// path on failure.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace crossdyn::io
