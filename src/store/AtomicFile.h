#pragma once
// A small file written whole or not at all: temporary name in the same folder, fsync, rename,
// fsync of the folder. For the index, manifests, data tables, the DAG and the report.

#include <filesystem>
#include <string>

namespace fj::store {

void write_file_atomically(const std::filesystem::path& file, const std::string& bytes);

// The same, but leaves a file that already holds `bytes` alone (bytes and time): for files that
// make compares by time. Returns true when it wrote.
bool write_file_if_changed(const std::filesystem::path& file, const std::string& bytes);

// The file's bytes; throws std::runtime_error naming it when it cannot be read.
std::string read_file(const std::filesystem::path& file);

}  // namespace fj::store
