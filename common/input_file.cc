#include "common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/error.h"

namespace locobench {
namespace {

std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

void CheckStat(const struct stat& st, const std::string& path, const std::string& what) {
  if (!S_ISREG(st.st_mode)) throw InputError(path, "", what + " must be a regular file, not " + KindOf(st.st_mode));
  if (static_cast<std::uint64_t>(st.st_size) > kMaxInputFileBytes) {
    throw InputError(path, "",
                     what + " is larger than the 1 GiB limit for inputs (" + std::to_string(st.st_size) + " bytes)");
  }
}

[[noreturn]] void ThrowOpenError(int error, const std::string& path, const std::string& what) {
  throw InputError(path, "", "cannot open " + what + " (" + std::strerror(error) + ")");
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string ReadInputFile(const std::string& path, const std::string& what) {
  // O_NONBLOCK: opening a FIFO without a writer would otherwise wait for one; fstat then refuses it.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) ThrowOpenError(errno, path, what);
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) ThrowOpenError(errno, path, what);
  CheckStat(st, path, what);
  std::string bytes(static_cast<size_t>(st.st_size), '\0');
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, "", "cannot read " + what + " (" + std::strerror(errno) + ")");
    if (n == 0) break;  // shrank while being read: what is there
    done += static_cast<size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

void CheckInputFile(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) ThrowOpenError(errno, path, what);
  CheckStat(st, path, what);
}

bool PathExists(const std::string& path, const std::string& file, const std::string& field) {
  std::error_code error;
  const bool exists = std::filesystem::exists(path, error);
  if (error) throw InputError(file, field, "cannot look up " + path + ": " + error.message());
  return exists;
}

std::string ResolvedPath(const std::string& path) {
  std::error_code error;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(std::filesystem::absolute(path), error);
  return error ? std::string() : resolved.string();
}

bool IsInsideDirectory(const std::string& path, const std::string& root) {
  const std::filesystem::path p = ResolvedPath(path), r = ResolvedPath(root);
  if (p.empty() || r.empty()) return false;
  auto at = p.begin();
  for (auto part = r.begin(); part != r.end(); ++part, ++at) {
    if (part->empty()) continue;  // the empty last element of a root that ends in '/'
    if (at == p.end() || *at != *part) return false;
  }
  return true;
}

}  // namespace locobench
