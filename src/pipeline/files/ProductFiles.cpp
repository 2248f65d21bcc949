#include "pipeline/files/ProductFiles.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <system_error>

#include "pipeline/paths/OutPath.h"
#include "pipeline/cli/InputError.h"
#include "store/Artifact.h"
#include "store/AtomicFile.h"
#include "store/FileKind.h"
#include "store/Sha256.h"

namespace fj::pipeline {

namespace fs = std::filesystem;

namespace {

// An exclusive flock on <ledger>.lock for its life (none when the folder does not exist: nothing
// can be written there). Not through a link, never blocking on a fifo; the lock file is kept
// (removing it would let a third writer lock a new file while the second waits on the old one).
class WritersLock {
 public:
  explicit WritersLock(const fs::path& ledger) {
    const fs::path file = ledger.string() + ".lock";
    std::error_code ec;
    const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    if (!fs::is_directory(folder, ec)) return;
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
    struct stat st{};
    if (fd_ < 0 || ::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) fail(file, fd_ < 0 ? errno : 0);
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) fail(file, errno);
  }
  ~WritersLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  WritersLock(const WritersLock&) = delete;
  WritersLock& operator=(const WritersLock&) = delete;

 private:
  [[noreturn]] void fail(const fs::path& file, int error) {
    const std::string why = error != 0 ? std::strerror(error) : "it is not a regular file";
    if (fd_ >= 0) ::close(fd_);
    throw InputError(file.string() + ": cannot take the writers' lock (" + why + ")");
  }
  int fd_ = -1;
};

}  // namespace

ProductFiles::ProductFiles(fs::path ledger) : ledger_(std::move(ledger)) {
  (void)read_ledger();  // a ledger that is not a regular file is refused at once
}

ProductFiles::Hashes ProductFiles::read_ledger() const {
  Hashes hashes;
  std::error_code ec;
  const fs::file_status s = fs::symlink_status(ledger_, ec);
  if (s.type() == fs::file_type::not_found) return hashes;
  if (s.type() != fs::file_type::regular)
    throw InputError(ledger_.string() + ": the ledger of written files is " + store::kind_of(s.type()) +
                     ", not a regular file");
  std::istringstream lines(store::read_file(ledger_));
  for (std::string line; std::getline(lines, line);)  // "<64 hex>  <name>"
    if (line.size() > 66 && store::is_sha256_hex(line.substr(0, 64)) && line.substr(64, 2) == "  ")
      hashes[line.substr(66)].insert(line.substr(0, 64));
  return hashes;
}

ProductFiles ProductFiles::beside(const fs::path& file) {
  std::string name = ".";  // appended piecewise: "x" + string trips GCC 12's -Wrestrict false positive
  name += file.filename().string();
  name += ".sha256";
  return ProductFiles(file.parent_path() / name);
}

std::string ProductFiles::name_of(const fs::path& file) const {
  const fs::path base = ledger_.parent_path().empty() ? fs::path(".") : ledger_.parent_path();
  return fs::absolute(file).lexically_normal().lexically_relative(
                         fs::absolute(base).lexically_normal()).string();
}

bool ProductFiles::owns(const fs::path& file) const { return owns(file, read_ledger()); }

bool ProductFiles::owns(const fs::path& file, const Hashes& hashes) const {
  std::error_code ec;
  if (fs::symlink_status(file, ec).type() != fs::file_type::regular) return false;
  const auto it = hashes.find(name_of(file));
  return it != hashes.end() && it->second.count(store::Sha256::of_file(file)) > 0;
}

void ProductFiles::check_writable(const fs::path& file, const std::string& what) const {
  check_writable(file, what, read_ledger());
}

void ProductFiles::check_writable(const fs::path& file, const std::string& what,
                                  const Hashes& hashes) const {
  std::error_code ec;
  const fs::file_status s = fs::symlink_status(file, ec);
  if (s.type() == fs::file_type::not_found || owns(file, hashes)) return;
  const std::string at = what + " " + file.string() + ": ";
  if (s.type() != fs::file_type::regular)
    throw InputError(at + "is " + store::kind_of(s.type()) + "; only a regular file this tool wrote is replaced");
  throw InputError(at + "exists and is not a file this tool wrote (or it was changed since; " +
                   ledger_.string() + " holds the hashes of what it wrote): refusing to "
                   "overwrite it; remove it or choose another path");
}

void ProductFiles::replace(const fs::path& file, const std::string& new_hash,
                           const std::function<void()>& put, const std::string& what) {
  const WritersLock lock(ledger_);
  Hashes hashes = read_ledger();
  check_writable(file, what, hashes);
  std::set<std::string>& known = hashes[name_of(file)];
  known.insert(new_hash);
  save(hashes);
  put();
  known = {new_hash};
  save(hashes);
}

void ProductFiles::save(const Hashes& hashes) const {
  std::string text;
  for (const auto& [name, known] : hashes)
    for (const auto& hash : known) text += hash + "  " + name + "\n";
  store::write_file_atomically(ledger_, text);
}

void ProductFiles::write(const fs::path& file, const std::string& bytes, const std::string& what) {
  replace(file, store::Sha256::of(bytes), [&] { store::write_file_atomically(file, bytes); }, what);
}

void ProductFiles::install(const fs::path& temporary, const fs::path& file,
                           const std::string& what) {
  replace(file, store::Sha256::of_file(temporary),
          [&] { store::install_atomically(temporary, file); }, what);
}

bool ProductFiles::remove_if_owned(const fs::path& file) {
  const WritersLock lock(ledger_);
  Hashes hashes = read_ledger();
  if (!owns(file, hashes)) return false;
  fs::remove(file);
  hashes.erase(name_of(file));
  save(hashes);
  return true;
}

}  // namespace fj::pipeline
