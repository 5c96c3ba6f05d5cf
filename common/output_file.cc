#include "common/output_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/error.h"
#include "common/input_file.h"

namespace locobench {

void RefuseNonRegularTarget(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);  // the link itself, not what it points to
  if (ec || status.type() == fs::file_type::not_found || status.type() == fs::file_type::regular) return;
  const char* kind = status.type() == fs::file_type::symlink     ? "a symbolic link"
                     : status.type() == fs::file_type::directory ? "a directory"
                     : status.type() == fs::file_type::fifo      ? "a FIFO"
                     : status.type() == fs::file_type::character || status.type() == fs::file_type::block
                         ? "a device"
                         : "not a regular file";
  throw InputError(path, "",
                   std::string("exists and is ") + kind +
                       ": an output is written only as a new or a regular file, never through or over "
                       "anything else (give a path to a regular file)");
}

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  RefuseNonRegularTarget(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw InputError(path, "", "cannot create directory: " + ec.message());
  // Unique per process and per call: two threads writing one path must not share a temporary file.
  static std::atomic<unsigned long> calls{0};
  const fs::path tmp = target.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(++calls);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", std::string("cannot write: ") + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      throw InputError(path, "", "write failed");
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(path, "", "cannot rename temporary file: " + ec.message());
  }
}

}  // namespace locobench
