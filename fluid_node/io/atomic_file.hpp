#pragma once
// Writes a file atomically: the content goes to PATH.tmp, which is renamed to PATH only when it
// was written completely, so that a reader never sees a half-written file.
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace aero::fluid::io {

inline void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& body,
                             bool binary = false) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "': check that the folder exists and is writable");
    body(out);
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      throw std::runtime_error("writing '" + tmp + "' failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

}  // namespace aero::fluid::io
