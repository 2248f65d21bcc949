#include "store/AtomicFile.h"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "store/Artifact.h"

namespace fj::store {

namespace fs = std::filesystem;

void write_file_atomically(const fs::path& file, const std::string& bytes) {
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  fs::create_directories(dir);
  const fs::path tmp = dir / (file.filename().string() + ".tmp-" + std::to_string(getpid()));
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << bytes;
    out.close();  // a full disk often shows only here, when the buffer is written
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    fsync_path(tmp);
    fs::rename(tmp, file);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);  // nothing half-written is left behind, under either name
    throw std::runtime_error("cannot write " + file.string() + ": " + e.what());
  }
  fsync_path(dir);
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
