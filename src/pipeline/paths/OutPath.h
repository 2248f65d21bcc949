#pragma once
// The common option --out (also copy the artifact to this path), made safe (issue 12): a path
// that exists must be a regular file holding an artifact of the same key (a rerun); a device,
// fifo, socket or folder, a symbolic link to anything but such an artifact, any other file, or
// a missing folder is refused before any work (exit 2), and so is any path inside the store of
// `root` (the store holds only what stages write under their own keys). The copy goes through a temporary in
// the same folder, fsync and rename, and the temporary is removed on any failure.

#include <filesystem>
#include <string>

namespace fj::pipeline {

// Throws InputError (exit 2) naming the path and why; nothing when `out` is empty.
void check_out_path(const std::string& out, const std::string& key,
                    const std::filesystem::path& root);

// Checks again (the path may have changed during the run), then copies `artifact` to `out`
// atomically. Throws std::runtime_error naming the path; leaves no temporary behind.
void copy_to_out(const std::filesystem::path& artifact, const std::string& out,
                 const std::string& key, const std::filesystem::path& root);

}  // namespace fj::pipeline
