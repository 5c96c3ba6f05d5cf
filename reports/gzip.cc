#include "reports/gzip.h"

#include <zlib.h>

#include "common/error.h"

namespace locobench::reports {
namespace {

constexpr int kGzipWindowBits = 15 + 16;  // zlib: 2^15 window, gzip header instead of zlib's
constexpr size_t kChunk = 1 << 16;

}  // namespace

std::string GzipCompress(std::string_view data) {
  z_stream z{};
  LOCO_DEMAND(deflateInit2(&z, 6, Z_DEFLATED, kGzipWindowBits, 8, Z_DEFAULT_STRATEGY) == Z_OK, "deflateInit2 failed");
  std::string out;
  out.resize(deflateBound(&z, static_cast<uLong>(data.size())));
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  LOCO_DEMAND(status == Z_STREAM_END, "deflate did not finish within deflateBound");
  return out;
}

bool IsGzip(std::string_view data) {
  return data.size() >= 2 && static_cast<unsigned char>(data[0]) == 0x1f && static_cast<unsigned char>(data[1]) == 0x8b;
}

std::string GzipDecompress(std::string_view data, const std::string& source) {
  z_stream z{};
  LOCO_DEMAND(inflateInit2(&z, kGzipWindowBits) == Z_OK, "inflateInit2 failed");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  std::string out;
  int status = Z_OK;
  while (status == Z_OK) {
    const size_t used = out.size();
    out.resize(used + kChunk);
    z.next_out = reinterpret_cast<Bytef*>(out.data() + used);
    z.avail_out = static_cast<uInt>(kChunk);
    status = inflate(&z, Z_NO_FLUSH);
    out.resize(used + kChunk - z.avail_out);
    if (status == Z_BUF_ERROR && z.avail_in == 0) break;  // input ended before the stream did
  }
  inflateEnd(&z);
  if (status != Z_STREAM_END) {
    throw InputError(source, "",
                     std::string("corrupt or truncated gzip data") + (z.msg ? std::string(": ") + z.msg : ""));
  }
  return out;
}

}  // namespace locobench::reports
