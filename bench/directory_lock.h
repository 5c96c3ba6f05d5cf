// One writer per results directory: `run` and `merge` hold an exclusive lock on DIR/.lock while they write, so a second
// run into the same --out is refused (naming the holder's pid) instead of interleaving two suites' files. The lock is
// the kernel's (flock): it ends with the process, so a killed run leaves nothing to clean up; the file stays.
#pragma once

#include <string>

namespace locobench::bench {

class DirectoryLock {
 public:
  // Creates dir if needed and locks it. Throws InputError(dir, "", "is in use by another locobench run (pid N) …").
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace locobench::bench
