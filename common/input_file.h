// Every file locobench reads is read (or, for files another library opens, checked) here. A FIFO, a device such as
// /dev/zero or a directory given where a file belongs would block or read for ever, so anything that is not a
// regular file is refused before a byte is read, as is a file above kMaxInputFileBytes (docs/commands.md "Inputs").
#pragma once

#include <cstdint>
#include <string>

namespace locobench {

// 1 GiB: far above any real input (the largest, a results.json of a nightly run, is tens of MB), far below what
// a 2-core, few-GB machine can hold.
inline constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t{1} << 30;

// The bytes of the regular file at `path`. InputError(path, "", ...): "cannot open WHAT (no such file)", "WHAT must
// be a regular file, not a directory/FIFO/device", "WHAT is larger than 1 GiB", or a read error. `what` names the
// file's role ("the suite file").
std::string ReadInputFile(const std::string& path, const std::string& what);

// The same checks without reading, for files another library opens by name (assimp's meshes).
void CheckInputFile(const std::string& path, const std::string& what);

// Whether `path` exists. Where std::filesystem would throw (a name longer than the system allows, no permission to
// look), InputError(file, field, "cannot look up PATH: why"): a name from an input file is bad input, not a crash.
bool PathExists(const std::string& path, const std::string& file, const std::string& field);

// `path` with every symbolic link and `..` resolved (as far as it exists), absolute; empty when it cannot be.
std::string ResolvedPath(const std::string& path);

// Whether `path` lies inside the directory `root` once both are resolved: a package's files (a robot's meshes, a
// policy's ONNX) are read only from inside it, never through `../..`, an absolute path or a link out of it.
bool IsInsideDirectory(const std::string& path, const std::string& root);

}  // namespace locobench
