#include "common/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <streambuf>
#include <vector>

namespace aero::io {

namespace fs = std::filesystem;

namespace {

std::string reason(int err) {
  std::string r = std::strerror(err);
  if (err == ENOSPC || err == EDQUOT) r += " (the disk or quota is full: free space and run again)";
  if (err == EACCES || err == EROFS) r += " (the folder is not writable)";
  return r;
}

std::string folder_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

}  // namespace

void sync_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

/// The stream buffer of stream(): 64 KiB blocks written with write(2); the first error is kept.
class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(AtomicFile& f) : file_(f), data_(1 << 16) { setp(data_.data(), data_.data() + data_.size()); }
  bool drain() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    setp(data_.data(), data_.data() + data_.size());
    if (n == 0) return true;
    try {
      file_.write(data_.data(), n);
    } catch (const FileError&) {
      error_ = std::current_exception();
      return false;
    }
    return true;
  }
  void rethrow() {
    if (error_) std::rethrow_exception(error_);
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  AtomicFile& file_;
  std::vector<char> data_;
  std::exception_ptr error_;
};

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const std::string dir = folder_of(path_);
  std::error_code ec;
  fs::create_directories(dir, ec);
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw FileError(path_, "cannot create the temporary file " + tmp_ + ": " + reason(errno), ExitCode::output);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::fail(const std::string& what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  tmp_.clear();
  throw FileError(path_, what + ": " + reason(err) + "; the file was left as it was", ExitCode::output);
}

void AtomicFile::write(const void* data, std::size_t bytes) {
  if (fd_ < 0) throw FileError(path_, "written after a failure or after commit()", ExitCode::internal);
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd_, p, bytes);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
    }
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
}

std::ostream& AtomicFile::stream() {
  if (!stream_) {
    buffer_ = std::make_unique<Buffer>(*this);
    stream_ = std::make_unique<std::ostream>(buffer_.get());
  }
  return *stream_;
}

void AtomicFile::commit() {
  if (stream_) {
    stream_->flush();
    buffer_->rethrow();
    if (!*stream_) fail("cannot write", EIO);
  }
  if (fd_ < 0) throw FileError(path_, "committed after a failure or twice", ExitCode::internal);
  if (::fsync(fd_) != 0) fail("cannot sync to the disk", errno);
  if (::close(fd_) != 0) {
    fd_ = -1;
    fail("cannot close", errno);
  }
  fd_ = -1;
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string what = "cannot rename " + tmp_ + " over it: " + reason(errno);
    ::unlink(tmp_.c_str());
    tmp_.clear();
    throw FileError(path_, what, ExitCode::output);
  }
  tmp_.clear();
  sync_directory(folder_of(path_));
}

void overwrite_in_place(const std::string& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw FileError(path, std::string("cannot be opened to write its final state: ") + reason(errno), ExitCode::output);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::pwrite(fd, bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      throw FileError(path, "cannot write its final state in place: " + reason(err), ExitCode::output);
    }
    done += static_cast<std::size_t>(n);
  }
  const bool ok = ::ftruncate(fd, static_cast<off_t>(bytes.size())) == 0 && ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!ok) throw FileError(path, "cannot finish its final state in place: " + reason(err), ExitCode::output);
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& body) {
  AtomicFile f(path);
  body(f.stream());
  f.commit();
}

}  // namespace aero::io
