#pragma once
// SHA-256 (FIPS 180-4), for recording which plugin file a run loaded. Small enough to keep
// here rather than bring in a crypto library for one hash.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace stickslip::plugin {

/// Lower-case hex digest of the bytes.
std::string sha256_hex(std::string_view bytes);

/// Lower-case hex digest of a file's contents; std::runtime_error when it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace stickslip::plugin
