#pragma once
// What a path that is not a regular file is, for messages that say what was found instead of
// an artifact, a checkpoint or a product file: "a folder", "a fifo", ...

#include <filesystem>
#include <string>

namespace fj::store {

// A symlink_status type gives "a symbolic link"; a status type of a dangling link, "nothing".
std::string kind_of(std::filesystem::file_type t);

}  // namespace fj::store
