#pragma once
// One encoding of text that came from the system (paths, the host name) for the log and the
// artifacts alike: valid UTF-8 passes unchanged, every byte that is not part of a valid UTF-8
// sequence becomes the four characters \xHH. JSON would otherwise store U+FFFD where HDF5 keeps
// the raw byte, and the audit would see the two disagree.

#include <string>
#include <string_view>

namespace fj::store {

std::string utf8_escaped(std::string_view text);

}  // namespace fj::store
