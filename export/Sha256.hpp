#pragma once
// SHA-256 of input files for the mission record, from OpenSSL's libcrypto (already a
// dependency of GDAL on Debian).
#include <string>

namespace heatcover::out {

// Lowercase hex digest of the file's bytes; throws Error(Input) naming the file.
std::string sha256_file(const std::string& path);
std::string sha256_bytes(const std::string& bytes);

}  // namespace heatcover::out
