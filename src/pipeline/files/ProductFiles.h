#pragma once
// The files a tool writes for people (the report, figures and their data tables, LAMMPS data
// files) never replace a file the pipeline did not write. A ledger in sha256sum format beside
// them (a hidden file the writer names) holds the SHA-256 of every file it wrote; a path may be
// written when nothing is there, or when it is a regular file (not a link) whose bytes are the
// ones the ledger recorded. Anything else (a user's file, a params file, an artifact, a device,
// a folder, a file edited since) is refused with InputError (exit 2) naming the path, before
// anything is written. Writes go through a temporary in the same folder (store/AtomicFile.h).
// One writer of a ledger at a time: each write (and removal) reads the ledger afresh under an
// exclusive lock (flock) on <ledger>.lock and saves it before letting go, so that two renders of
// one figure at once take turns, and the second replaces what the first wrote instead of
// refusing it (issue 40). No lock is held between calls, so two objects of one ledger in one
// process cannot wait on each other.

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

namespace fj::pipeline {

class ProductFiles {
 public:
  // `ledger`: e.g. <out-dir>/data/<product>/.sha256, or .<name>.sha256 beside a single file.
  explicit ProductFiles(std::filesystem::path ledger);
  // The ledger of a file written alone (the report, a LAMMPS data file): .<name>.sha256 beside it.
  static ProductFiles beside(const std::filesystem::path& file);

  // Throws InputError unless `file` may be written (see above). `what` names the option.
  void check_writable(const std::filesystem::path& file, const std::string& what) const;
  // Whether `file` is a regular file whose bytes the ledger recorded.
  bool owns(const std::filesystem::path& file) const;

  // check_writable, then the atomic write, then the ledger updated and saved.
  void write(const std::filesystem::path& file, const std::string& bytes, const std::string& what);
  // Moves a finished temporary (another tool's output, e.g. gnuplot's) onto `file`: checked
  // again, renamed, recorded, saved.
  void install(const std::filesystem::path& temporary, const std::filesystem::path& file,
               const std::string& what);
  // Removes `file` if the ledger owns it (a stale table of an earlier render); leaves any other
  // file alone. Returns whether it removed it.
  bool remove_if_owned(const std::filesystem::path& file);

 private:
  using Hashes = std::map<std::string, std::set<std::string>>;  // name -> SHA-256 hex (1, or 2 mid-write)
  std::string name_of(const std::filesystem::path& file) const;  // relative to the ledger
  Hashes read_ledger() const;  // as saved now; none when there is no ledger yet
  void save(const Hashes& hashes) const;
  bool owns(const std::filesystem::path& file, const Hashes& hashes) const;
  void check_writable(const std::filesystem::path& file, const std::string& what,
                      const Hashes& hashes) const;
  // Under the writers' lock: checks `file` against the ledger as saved now, then replaces it by
  // `put` (which writes or renames it), its new hash recorded before and the old one dropped
  // after: a crash in between leaves either file owned.
  void replace(const std::filesystem::path& file, const std::string& new_hash,
               const std::function<void()>& put, const std::string& what);

  std::filesystem::path ledger_;
};

}  // namespace fj::pipeline
