#pragma once
// A full disk for tests: a tmpfs of a few pages mounted on a temporary folder (root only; the
// tests that need one skip otherwise), and a filler that leaves it with a chosen free space.

#include <sys/mount.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/TempDir.h"

namespace fj::test_support {

class TinyDisk {
 public:
  // Mounts a tmpfs of `bytes`; mounted() is false when that is not allowed (not root).
  explicit TinyDisk(std::uint64_t bytes) {
    if (geteuid() != 0) return;
    const std::string options = "size=" + std::to_string(bytes);
    mounted_ = mount("tmpfs", dir_.path().c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~TinyDisk() {
    if (mounted_) umount2(dir_.path().c_str(), MNT_DETACH);
  }
  TinyDisk(const TinyDisk&) = delete;
  TinyDisk& operator=(const TinyDisk&) = delete;

  bool mounted() const { return mounted_; }
  const std::filesystem::path& path() const { return dir_.path(); }

  std::uint64_t free_bytes() const {
    struct statvfs s;
    if (statvfs(dir_.path().c_str(), &s) != 0) return 0;
    return static_cast<std::uint64_t>(s.f_bavail) * s.f_frsize;
  }

  // Writes filler until at most `free` bytes are left (tmpfs counts whole pages).
  void fill_leaving(std::uint64_t free) {
    std::ofstream out(dir_.path() / "filler", std::ios::binary | std::ios::app);
    const std::string page(4096, 'x');
    while (free_bytes() > free && out.write(page.data(), page.size())) out.flush();
  }
  void remove_filler() { std::filesystem::remove(dir_.path() / "filler"); }

 private:
  TempDir dir_;
  bool mounted_ = false;
};

}  // namespace fj::test_support
