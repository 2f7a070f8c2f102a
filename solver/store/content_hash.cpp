#include "solver/store/content_hash.hpp"

#include "solver/model/input_file.hpp"

#include <openssl/evp.h>

#include <stdexcept>

namespace tensegrity::store {

std::string sha256_hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed (OpenSSL EVP_Digest)");
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

std::string file_sha256(const std::string& path, std::uint64_t max_bytes) {
  return sha256_hex(read_input_file(path, max_bytes));
}

}  // namespace tensegrity::store
