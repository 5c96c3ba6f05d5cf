// Atomic file replacement: a reader (a nightly job polling the directory, a crashed run resumed) sees either the old
// file or the complete new one, never a half-written one.
#pragma once

#include <string>

namespace locobench::reports {

// Writes contents to "<path>.tmp-<pid>-<n>" (n counts calls, so threads never share one) in the same directory (so
// rename stays within one file system), flushes, then renames it over path. Creates missing parent directories. Throws
// InputError(path, "", why) on failure and removes the temporary file.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Whole file as a string; throws InputError(path, "", "cannot open") when it cannot be read.
std::string ReadFileToString(const std::string& path);

}  // namespace locobench::reports
