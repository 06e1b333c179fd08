#pragma once
// Shared by the tests of files written safely and of failures: a small disk that fills (a tmpfs
// mounted for the life of a test; mounting needs root, so a test skips where mounted() is false)
// and the message of the exception a call throws.
#include <sys/mount.h>

#include <exception>
#include <filesystem>
#include <functional>
#include <string>

namespace aero::test {

/// A tmpfs of `kib` KiB mounted on `dir` for the life of the object (mounted() false without root).
/// What was written on it goes with it; the mount point is removed too when it is left empty.
class SmallDisk {
 public:
  SmallDisk(const std::filesystem::path& dir, int kib) : dir_(dir) {
    std::filesystem::create_directories(dir);
    const std::string opt = "size=" + std::to_string(kib) + "k";
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, opt.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    std::error_code ignored;
    std::filesystem::remove(dir_, ignored);  // only if empty
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  [[nodiscard]] bool mounted() const { return mounted_; }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
};

/// What `f` throws (std::exception::what()), or "(no exception)".
inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace aero::test
