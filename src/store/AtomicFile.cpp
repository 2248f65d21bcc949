#include "store/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace fj::store {

namespace fs = std::filesystem;

void fsync_path(const fs::path& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + path.string() + " to fsync");
  const int rc = fsync(fd);
  close(fd);
  if (rc != 0) throw std::runtime_error("fsync failed on " + path.string());
}

fs::path temporary_name(const fs::path& file) {
  std::random_device rd;
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(rd()));
  return file.parent_path() / (file.filename().string() + ".tmp-" + std::to_string(getpid()) +
                               "-" + hex);
}

namespace {
fs::path folder_of(const fs::path& file) {
  return file.parent_path().empty() ? fs::path(".") : file.parent_path();
}
}  // namespace

void install_atomically(const fs::path& temporary, const fs::path& file) {
  fsync_path(temporary);
  fs::rename(temporary, file);
  fsync_path(folder_of(file));
}

void publish_atomically(const fs::path& file, const std::function<void(const fs::path&)>& write) {
  fs::create_directories(folder_of(file));
  const fs::path tmp = temporary_name(file);
  try {
    write(tmp);
    install_atomically(tmp, file);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);  // nothing half-written is left behind, under either name
    throw;
  }
}

void write_file_atomically(const fs::path& file, const std::string& bytes) {
  try {
    publish_atomically(file, [&](const fs::path& tmp) {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << bytes;
      out.close();  // a full disk often shows only here, when the buffer is written
      if (!out) throw std::runtime_error("cannot write " + tmp.string());
    });
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write " + file.string() + ": " + e.what());
  }
}

bool write_file_if_changed(const fs::path& file, const std::string& bytes) {
  std::error_code ec;
  if (fs::exists(file, ec)) {
    try {
      if (read_file(file) == bytes) return false;
    } catch (const std::exception&) {
      // unreadable: rewrite it
    }
  }
  write_file_atomically(file, bytes);
  return true;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace fj::store
