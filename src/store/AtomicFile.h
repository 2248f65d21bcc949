#pragma once
// The one way a file is published, whole or not at all: written under a temporary name beside it
// (<file>.tmp-<pid>-<random>, which remove_stale_temporaries recognises), fsynced, renamed over
// it, and the folder fsynced. Artifacts, checkpoints, --out copies, figures, the index,
// manifests, data tables, the DAG and the report all go through it.

#include <filesystem>
#include <functional>
#include <string>

namespace fj::store {

// fsync a file or a folder by path; throws on failure.
void fsync_path(const std::filesystem::path& path);

// The temporary name of one publish of `file`: <file>.tmp-<pid>-<8 random hex digits>.
std::filesystem::path temporary_name(const std::filesystem::path& file);

// `write(tmp)` fills the temporary; then it is installed over `file`. On any failure the
// temporary is removed and the exception goes on: `file` is then as it was. Creates the folder.
void publish_atomically(const std::filesystem::path& file,
                        const std::function<void(const std::filesystem::path& tmp)>& write);

// The second half, for a temporary another program wrote (gnuplot's figure): fsync it, rename it
// over `file`, fsync the folder.
void install_atomically(const std::filesystem::path& temporary, const std::filesystem::path& file);

// A small file of `bytes`, published so.
void write_file_atomically(const std::filesystem::path& file, const std::string& bytes);

// The same, but leaves a file that already holds `bytes` alone (bytes and time): for files that
// make compares by time. Returns true when it wrote.
bool write_file_if_changed(const std::filesystem::path& file, const std::string& bytes);

// The file's bytes; throws std::runtime_error naming it when it cannot be read.
std::string read_file(const std::filesystem::path& file);

}  // namespace fj::store
