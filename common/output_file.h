// Every file locobench writes is written here. Atomic replacement: a reader (a nightly job polling the directory, a
// crashed run resumed) sees either the old file or the complete new one, never a half-written one. A target that is
// not a regular file (/dev/null, a FIFO, a symbolic link, a directory) is refused, never replaced or written through.
#pragma once

#include <string>

namespace locobench {

// InputError(path, "", "exists and is a symbolic link/device/…") when `path` exists and is not a regular file (a
// symlink itself counts, whatever it points to): an output never replaces, or writes through, /dev/null or a link.
void RefuseNonRegularTarget(const std::string& path);

// Refuses a target that is not a regular file (RefuseNonRegularTarget), then writes contents to
// "<path>.tmp-<pid>-<n>" (n counts calls, so threads never share one) in the same directory (so rename stays within
// one file system), flushes, then renames it over path. Creates missing parent directories. Throws
// InputError(path, "", why) on failure and removes the temporary file.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace locobench
