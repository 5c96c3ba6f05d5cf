// gzip (RFC 1952) through zlib, for the trace files of a results directory: a trace is ~100 columns × one row per
// control step of text, which compresses 4–6× (docs/performance.md, "The nightly suite").
#pragma once

#include <string>
#include <string_view>

namespace locobench::reports {

// The gzip stream of `data` at zlib's level 6 (its default: within a few % of level 9's size at a third of the time).
std::string GzipCompress(std::string_view data);

// Whether `data` starts with the gzip magic bytes 1f 8b.
bool IsGzip(std::string_view data);

// The data of a gzip stream; throws InputError(source, "", why) on a corrupt or truncated stream.
std::string GzipDecompress(std::string_view data, const std::string& source);

}  // namespace locobench::reports
