#pragma once
// Writing a file so that a reader (or a restart after a crash or a full disk) sees either the
// old file or the complete new one, never a part:
//   1. the content goes to PATH.tmp.<pid> in the same folder (same filesystem, so 3. is atomic),
//   2. fsync(2) of that file (its data are on the disk before its name is),
//   3. rename(2) over PATH,
//   4. fsync(2) of the folder (the rename itself is on the disk).
// On any failure (disk full, folder not writable) the temporary file is removed, PATH is left as
// it was and an io::FileError names PATH and the reason.
#include <cstddef>
#include <functional>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/error/failure.hpp"

namespace aero::io {

/// A file that could not be read or written, or whose content is wrong; what() names the file.
/// Its kind: ExitCode::input for a file read, ExitCode::output for one written.
class FileError : public Failure {
 public:
  FileError(const std::string& path, const std::string& what, ExitCode kind = ExitCode::input)
      : Failure(kind, path + ": " + what), path_(path) {}
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A file being written atomically. Write through stream() or write(); commit() makes it PATH.
/// Destroyed without commit(), the temporary file is removed and PATH is untouched.
class AtomicFile {
 public:
  /// Creates the temporary file (and PATH's folder if missing). Throws FileError.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t bytes);
  void write(std::string_view text) { write(text.data(), text.size()); }
  /// A buffered std::ostream onto the file (formatted output); errors surface at commit().
  std::ostream& stream();
  /// Flush, fsync, rename over PATH, fsync the folder. Throws FileError (PATH then unchanged).
  void commit();

  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  class Buffer;
  void fail(const std::string& what, int err);
  std::string path_, tmp_;
  int fd_ = -1;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
};

/// Writes `bytes` to `path` atomically (steps 1-4 above). Throws FileError.
void write_file_atomic(const std::string& path, std::string_view bytes);
/// Writes what `body` puts on the stream to `path` atomically. Throws FileError.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& body);

/// The fallback of a small status file when the atomic write fails for want of space: `bytes`
/// written over the existing file from its start, the rest cut off, fsync. Not atomic, but it
/// needs no new disk block while `bytes` fit in the blocks the file has. Throws FileError.
void overwrite_in_place(const std::string& path, std::string_view bytes);

/// fsync(2) of a folder, so that a rename or a new file in it is on the disk (error ignored
/// where the filesystem cannot sync folders).
void sync_directory(const std::string& dir);

}  // namespace aero::io
