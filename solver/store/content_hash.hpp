// SHA-256 (OpenSSL's libcrypto) as 64 lowercase hex digits: the content hash
// that keys the evaluation store (evaluation_store.hpp) by what decides a
// value, and that tells one model file from another whatever its name.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace tensegrity::store {

std::string sha256_hex(std::string_view bytes);

// The SHA-256 of a file's bytes (read as an input, at most `max_bytes`;
// ModelError naming the file otherwise).
std::string file_sha256(const std::string& path, std::uint64_t max_bytes);

}  // namespace tensegrity::store
