#pragma once
// The files a tool writes for people (the report, figures and their data tables, LAMMPS data
// files) never replace a file the pipeline did not write. A ledger in sha256sum format beside
// them (a hidden file the writer names) holds the SHA-256 of every file it wrote; a path may be
// written when nothing is there, or when it is a regular file (not a link) whose bytes are the
// ones the ledger recorded. Anything else (a user's file, a params file, an artifact, a device,
// a folder, a file edited since) is refused with InputError (exit 2) naming the path, before
// anything is written. Writes go through a temporary in the same folder (store/AtomicFile.h).
// One writer of a ledger at a time: from reading the ledger to the last write, a ProductFiles
// holds an exclusive lock (flock) on <ledger>.lock, so that two renders of one figure at once
// take turns, and the second replaces what the first wrote instead of refusing it (issue 40).

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

namespace fj::pipeline {

class ProductFiles {
 public:
  ProductFiles(const ProductFiles&) = delete;
  ProductFiles& operator=(const ProductFiles&) = delete;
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
  std::string name_of(const std::filesystem::path& file) const;  // relative to the ledger
  // Replaces `file` by `put` (which writes or renames it), its new hash recorded before and
  // the old one dropped after: a crash in between leaves either file owned.
  void replace(const std::filesystem::path& file, const std::string& new_hash,
               const std::function<void()>& put);
  void save() const;

  // The exclusive lock on <ledger>.lock, held for the object's life (none when the folder does
  // not exist: nothing can be written there).
  class Lock {
   public:
    explicit Lock(const std::filesystem::path& file);
    ~Lock();
    Lock(const Lock&) = delete;
    Lock& operator=(const Lock&) = delete;

   private:
    int fd_ = -1;
  };

  std::filesystem::path ledger_;
  Lock lock_;  // taken before the ledger is read (members are made in this order)
  std::map<std::string, std::set<std::string>> hashes_;  // name -> SHA-256 hex (1, or 2 mid-write)
};

}  // namespace fj::pipeline
