#include "store/Sha256.h"

#include <openssl/evp.h>

#include <fstream>
#include <stdexcept>
#include <vector>

namespace fj::store {

struct Sha256::Ctx {
  EVP_MD_CTX* md = nullptr;
};

Sha256::Sha256() : ctx_(std::make_unique<Ctx>()) {
  ctx_->md = EVP_MD_CTX_new();
  if (ctx_->md == nullptr || EVP_DigestInit_ex(ctx_->md, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("sha256: cannot initialise the OpenSSL digest");
}

Sha256::~Sha256() {
  EVP_MD_CTX_free(ctx_->md);
}

Sha256& Sha256::update(const void* data, std::size_t size) {
  if (finished_) throw std::logic_error("sha256: update after hex_digest");
  if (size > 0 && EVP_DigestUpdate(ctx_->md, data, size) != 1)
    throw std::runtime_error("sha256: digest update failed");
  return *this;
}

std::string Sha256::hex_digest() {
  if (finished_) throw std::logic_error("sha256: hex_digest called twice");
  unsigned char out[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_DigestFinal_ex(ctx_->md, out, &len) != 1)
    throw std::runtime_error("sha256: digest final failed");
  finished_ = true;
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex(2 * len, '0');
  for (unsigned int k = 0; k < len; ++k) {
    hex[2 * k] = kHex[out[k] >> 4];
    hex[2 * k + 1] = kHex[out[k] & 0xf];
  }
  return hex;
}

std::string Sha256::of(std::string_view text) {
  return Sha256().update(text).hex_digest();
}

std::string Sha256::of_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Sha256 h;
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h.update(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw std::runtime_error("error while reading " + file.string());
  return h.hex_digest();
}

bool is_sha256_hex(std::string_view text) {
  if (text.size() != 64) return false;
  for (char c : text)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

}  // namespace fj::store
