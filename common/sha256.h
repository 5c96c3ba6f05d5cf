// SHA-256 of files and strings (OpenSSL's libcrypto), for results.json's provenance: which exact robot, policy,
// tuning and suite files a run used.
#pragma once

#include <string>
#include <string_view>

namespace locobench {

// Lower-case hex digest (64 characters).
std::string Sha256Hex(std::string_view data);
// Of a file's bytes; throws InputError(path, "", "cannot open") when it cannot be read.
std::string FileSha256Hex(const std::string& path);

}  // namespace locobench
