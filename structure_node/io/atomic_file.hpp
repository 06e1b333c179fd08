#pragma once
// Writing result files atomically: the text goes to PATH.tmp, which is renamed to PATH only when
// complete, so a reader never sees a half-written file.
#include <string>

namespace aero::structure::io {

/// Throws std::runtime_error naming the path when it cannot be written.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace aero::structure::io
