#include "common/io/line_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/io/atomic_file.hpp"

namespace aero::io {

namespace {
constexpr std::size_t kPendingMax = 1 << 16;
}

LineFile::LineFile(const std::string& path, Mode mode) : path_(path) {
  const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (mode == Mode::fresh ? O_TRUNC : 0);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0)
    throw FileError(path, std::string("cannot be opened for writing: ") + std::strerror(errno) + " (does the run folder exist and is it writable?)",
                    ExitCode::output);
}

LineFile::~LineFile() {
  try {
    flush();
  } catch (...) {
  }
  if (fd_ >= 0) ::close(fd_);
}

void LineFile::line(std::string_view text) {
  pending_.append(text);
  pending_ += '\n';
  if (pending_.size() >= kPendingMax) flush();
}

void LineFile::flush() {
  if (pending_.empty() || fd_ < 0) return;
  struct stat st {};
  const off_t before = ::fstat(fd_, &st) == 0 ? st.st_size : -1;
  const char* p = pending_.data();
  std::size_t left = pending_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      if (before >= 0) (void)::ftruncate(fd_, before);  // back to the last whole line
      pending_.clear();
      throw FileError(path_, std::string("cannot write: ") + std::strerror(err) + (err == ENOSPC ? " (the disk is full: free space, then restart from the last "
                                                                                                   "checkpoint)"
                                                                                                 : ""),
                      ExitCode::output);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  pending_.clear();
}

}  // namespace aero::io
