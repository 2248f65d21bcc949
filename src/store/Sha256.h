#pragma once
// SHA-256 through OpenSSL's EVP interface: the one hash of the store (keys, content hashes,
// the log's chain, figure and executable hashes). Digests are lower-case hex, 64 characters.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace fj::store {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  Sha256& update(const void* data, std::size_t size);
  Sha256& update(std::string_view text) { return update(text.data(), text.size()); }

  // Finishes the digest; the object cannot be updated afterwards.
  std::string hex_digest();

  static std::string of(std::string_view text);
  // Streams the file; throws std::runtime_error naming the file when it cannot be read.
  static std::string of_file(const std::filesystem::path& file);

 private:
  struct Ctx;
  std::unique_ptr<Ctx> ctx_;
  bool finished_ = false;
};

// True for 64 lower-case hex characters: what a key or a hash looks like.
bool is_sha256_hex(std::string_view text);

}  // namespace fj::store
