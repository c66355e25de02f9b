#pragma once
// SHA-256 of a byte string, as 64 lowercase hex digits (identifies training files in model
// metadata), and FNV-1a 64 (the model file checksum).

#include <cstdint>
#include <string>
#include <string_view>

namespace tdbn {

std::string sha256_hex(std::string_view bytes);
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace tdbn
