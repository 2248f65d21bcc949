#include "store/EventLog.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "store/Artifact.h"
#include "store/AtomicFile.h"
#include "store/BuildInfo.h"
#include "store/Placement.h"
#include "store/Sha256.h"

namespace fj::store {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void sys_fail(const fs::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what + ": " + std::strerror(errno));
}

// "" for a regular file, else what the open file is ("a fifo", "a folder", ...).
std::string not_regular(int fd) {
  struct stat st;
  if (fstat(fd, &st) != 0) return "unreadable";
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISFIFO(st.st_mode)) return "a fifo";
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

// Holds the exclusive lock for the lifetime of the object; the fd is the log itself.
class LockedFile {
 public:
  explicit LockedFile(const fs::path& file) : file_(file) {
    // O_NONBLOCK: a fifo in the log's place must not hang the open; it is refused below.
    fd_ = open(file.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC | O_NONBLOCK, 0644);
    if (fd_ < 0) sys_fail(file, "cannot open the event log");
    if (const std::string kind = not_regular(fd_); !kind.empty()) {
      close(fd_);
      throw std::runtime_error(file.string() + ": the event log is " + kind +
                               ", not a regular file; refusing to use it");
    }
    while (flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) sys_fail(file, "cannot lock the event log");
  }
  ~LockedFile() {
    flock(fd_, LOCK_UN);
    close(fd_);
  }
  int fd() const { return fd_; }

  // The last line (without its newline); "" for an empty file. Sets *torn when the file does
  // not end with a newline.
  std::string last_line(bool* torn) const {
    struct stat st;
    if (fstat(fd_, &st) != 0) sys_fail(file_, "fstat");
    off_t end = st.st_size;
    *torn = false;
    if (end == 0) return "";
    char c;
    if (pread(fd_, &c, 1, end - 1) != 1) sys_fail(file_, "read");
    if (c != '\n') *torn = true;
    off_t stop = *torn ? end : end - 1;  // exclusive end of the last line
    std::string tail;
    const off_t chunk = 65536;
    off_t pos = stop;
    while (pos > 0) {
      const off_t from = pos > chunk ? pos - chunk : 0;
      std::string buf(static_cast<std::size_t>(pos - from), '\0');
      if (pread(fd_, buf.data(), buf.size(), from) != static_cast<ssize_t>(buf.size()))
        sys_fail(file_, "read");
      const auto nl = buf.rfind('\n');
      if (nl != std::string::npos) return buf.substr(nl + 1) + tail;
      tail = buf + tail;
      pos = from;
    }
    return tail;
  }

 private:
  fs::path file_;
  int fd_ = -1;
};

// Writes `line` at the end of the locked log, all or nothing: on a short or failed write (a full
// disk, a file size limit) or a failed fdatasync, the file is cut back to its previous length,
// so no torn line is ever left behind by an append.
void append_whole_line(const LockedFile& f, const fs::path& file, const std::string& line) {
  struct stat st;
  if (fstat(f.fd(), &st) != 0) sys_fail(file, "fstat");
  const off_t before = st.st_size;
  auto roll_back = [&](const std::string& what, int err) {
    const bool cut = ftruncate(f.fd(), before) == 0 && fdatasync(f.fd()) == 0;
    throw std::runtime_error(
        file.string() + ": " + what + ": " + std::strerror(err) +
        (cut ? "; the log was cut back to its previous " + std::to_string(before) +
                   " bytes, nothing was appended"
             : "; and the log could not be cut back to " + std::to_string(before) +
                   " bytes: run audit --repair"));
  };
  // One write() of the whole line: O_APPEND and the lock make it atomic with respect to others.
  ssize_t n;
  do {
    n = write(f.fd(), line.data(), line.size());
  } while (n < 0 && errno == EINTR);
  if (n < 0) roll_back("cannot append to the event log", errno);
  if (static_cast<std::size_t>(n) != line.size()) {
    // A short write sets no errno; a second write of the rest says why (ENOSPC, EFBIG).
    const ssize_t rest = write(f.fd(), line.data() + n, line.size() - static_cast<std::size_t>(n));
    const int err = rest < 0 ? errno : ENOSPC;
    roll_back("short write to the event log (" + std::to_string(n) + " of " +
                  std::to_string(line.size()) + " bytes)",
              err);
  }
  if (fdatasync(f.fd()) != 0) roll_back("fdatasync of the event log failed", errno);
}

nlohmann::json append_locked(const LockedFile& f, const fs::path& file, nlohmann::json event) {
  bool torn = false;
  const std::string last = f.last_line(&torn);
  if (torn)
    throw std::runtime_error(file.string() +
                             ": the last line is incomplete (a torn write); run audit --repair "
                             "(docs/store.md, \"Recovering from a full disk\")");
  std::uint64_t seq = 1;
  std::string prev = kGenesis;
  if (!last.empty()) {
    const auto j = nlohmann::json::parse(last, nullptr, false);
    if (!j.is_object() || !j.contains("seq") || !j["seq"].is_number_unsigned())
      throw std::runtime_error(file.string() + ": the last line is not a chained event");
    seq = j["seq"].get<std::uint64_t>() + 1;
    prev = Sha256::of(last);
  }
  event["seq"] = seq;
  event["prev"] = prev;
  event["time"] = utc_now_iso8601();
  // dump() escapes newlines, so this is one line; invalid UTF-8 (say in an error text) is replaced.
  const std::string line =
      event.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  append_whole_line(f, file, line);
  return event;
}

}  // namespace

nlohmann::json EventLog::append(nlohmann::json event) const {
  if (!event.is_object() || !event.contains("type") || !event["type"].is_string())
    throw std::invalid_argument("event log: an event is an object with a string type");
  const fs::path dir = file_.parent_path().empty() ? fs::path(".") : file_.parent_path();
  fs::create_directories(dir);
  const bool created = !fs::exists(file_);
  LockedFile f(file_);
  event = append_locked(f, file_, std::move(event));
  if (created) fsync_path(dir);
  return event;
}

std::optional<nlohmann::json> EventLog::repair_torn_tail() const {
  if (!fs::exists(file_)) return std::nullopt;
  LockedFile f(file_);
  bool torn = false;
  const std::string tail = f.last_line(&torn);
  if (!torn) return std::nullopt;
  struct stat st;
  if (fstat(f.fd(), &st) != 0) sys_fail(file_, "fstat");
  const off_t keep = st.st_size - static_cast<off_t>(tail.size());
  if (ftruncate(f.fd(), keep) != 0 || fdatasync(f.fd()) != 0)
    sys_fail(file_, "cannot cut the torn last line");
  // The removed bytes go into the event itself, so the repair loses nothing.
  nlohmann::json repaired = {{"type", "repaired"},
                             {"action", "truncated a torn last line"},
                             {"truncated_at", static_cast<std::uint64_t>(keep)},
                             {"removed_bytes", tail.size()},
                             {"removed_sha256", Sha256::of(tail)},
                             {"removed_text", tail},
                             {"host", host_name()},
                             {"pid", static_cast<std::int64_t>(getpid())}};
  return append_locked(f, file_, std::move(repaired));
}

std::vector<EventLog::Line> EventLog::read(bool* torn_tail) const {
  std::vector<Line> lines;
  if (torn_tail) *torn_tail = false;
  // Opened without blocking and checked before reading: a fifo in the log's place would hang
  // a plain open (and the audit with it).
  const int fd = open(file_.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    if (errno == ENOENT) return lines;
    sys_fail(file_, "cannot read the event log");
  }
  std::string all;
  try {
    if (const std::string kind = not_regular(fd); !kind.empty())
      throw std::runtime_error(file_.string() + ": the event log is " + kind +
                               ", not a regular file; refusing to read it");
    // A shared lock: an append holds the exclusive one for its single write(), and a read
    // without the lock can see that write half done (a line the audit would call torn).
    while (flock(fd, LOCK_SH) != 0)
      if (errno != EINTR) sys_fail(file_, "cannot lock the event log");
    char buf[65536];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) != 0;) {
      if (n < 0) {
        if (errno == EINTR) continue;
        sys_fail(file_, "cannot read the event log");
      }
      all.append(buf, static_cast<std::size_t>(n));
    }
  } catch (...) {
    close(fd);  // closing releases the lock
    throw;
  }
  close(fd);
  std::size_t pos = 0;
  while (pos < all.size()) {
    const auto nl = all.find('\n', pos);
    const bool last = nl == std::string::npos;
    std::string text = all.substr(pos, last ? std::string::npos : nl - pos);
    if (last && torn_tail) *torn_tail = true;
    auto j = nlohmann::json::parse(text, nullptr, false);
    Line line{lines.size() + 1, std::move(text), std::nullopt};
    if (j.is_object()) line.event = std::move(j);
    lines.push_back(std::move(line));
    pos = last ? all.size() : nl + 1;
  }
  return lines;
}

std::optional<ChainBreak> check_chain(const std::vector<EventLog::Line>& lines, bool torn_tail) {
  std::string prev = kGenesis;
  for (const auto& line : lines) {
    const std::string at = "line " + std::to_string(line.number) + ": ";
    if (!line.event) return ChainBreak{line.number, at + "not a JSON object (edited or torn)"};
    const auto& e = *line.event;
    if (!e.contains("seq") || !e["seq"].is_number_unsigned() ||
        e["seq"].get<std::uint64_t>() != line.number)
      return ChainBreak{line.number, at + "sequence number " +
                                         (e.contains("seq") ? e["seq"].dump() : "missing") +
                                         " where " + std::to_string(line.number) +
                                         " was expected (a line deleted, inserted or moved)"};
    if (!e.contains("prev") || !e["prev"].is_string() || e["prev"].get<std::string>() != prev)
      return ChainBreak{line.number,
                        at + "prev does not match the SHA-256 of line " +
                            std::to_string(line.number - 1) +
                            (line.number == 1 ? " (genesis)" : "") +
                            " (the previous line was edited, or lines were removed or swapped)"};
    prev = Sha256::of(line.text);
  }
  if (torn_tail && !lines.empty())
    return ChainBreak{lines.back().number, "line " + std::to_string(lines.back().number) +
                                               ": no final newline (a torn or truncated write)"};
  return std::nullopt;
}

namespace events {

namespace {

// Adds "slurm" (job, step, node) when the process runs under Slurm; outside it the event is as
// it always was.
nlohmann::json with_placement(nlohmann::json event) {
  const Placement p = current_placement();
  if (p.under_slurm()) event["slurm"] = p.to_json();
  return event;
}

}  // namespace

nlohmann::json started(const std::string& run, const std::string& stage, const std::string& key,
                       std::int64_t algorithm_version, const std::vector<std::string>& input_keys,
                       const std::string& parameters_yaml, const std::string& execution_yaml) {
  const auto& b = build_info();
  return with_placement({{"type", "started"},
                         {"run", run},
                         {"stage", stage},
                         {"key", key},
                         {"algorithm_version", algorithm_version},
                         {"input_keys", input_keys},
                         {"parameters", parameters_yaml},
                         {"execution", execution_yaml},
                         {"git_commit", b.git_commit},
                         {"git_dirty", b.git_dirty},
                         {"executable", executable_text()},
                         {"executable_sha256", executable_sha256()},
                         {"host", host_name()},
                         {"pid", static_cast<std::int64_t>(getpid())}});
}

nlohmann::json finished(const std::string& run, const std::string& stage, const std::string& key,
                        const std::string& path, const std::string& content_hash,
                        double wall_seconds, const std::string& provenance_sha256) {
  nlohmann::json e = {{"type", "finished"},
                      {"run", run},
                      {"stage", stage},
                      {"key", key},
                      {"path", path},
                      {"content_hash", content_hash},
                      {"wall_seconds", wall_seconds}};
  if (!provenance_sha256.empty()) e["provenance_sha256"] = provenance_sha256;
  return e;
}

nlohmann::json failed(const std::string& run, const std::string& stage, const std::string& key,
                      const std::string& error) {
  return {{"type", "failed"}, {"run", run}, {"stage", stage}, {"key", key}, {"error", error}};
}

nlohmann::json rendered(const std::string& figure, const std::string& figure_sha256,
                        const std::vector<std::string>& input_keys) {
  const auto& b = build_info();
  return with_placement({{"type", "rendered"},
                         {"figure", figure},
                         {"figure_sha256", figure_sha256},
                         {"input_keys", input_keys},
                         {"git_commit", b.git_commit},
                         {"host", host_name()}});
}

}  // namespace events
}  // namespace fj::store
