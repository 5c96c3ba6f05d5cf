#include "reports/gif_writer.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/error.h"

namespace locobench::reports {
namespace {

constexpr int kLevelsB = 6, kLevelsG = 7, kLevelsR = 6;
constexpr int kPaletteBits = 8;  // 256 entries, 252 of them used

void PutU16(std::string* out, int value) {
  out->push_back(static_cast<char>(value & 0xff));
  out->push_back(static_cast<char>((value >> 8) & 0xff));
}

int Level(int value, int levels) { return (value * (levels - 1) + 127) / 255; }

// Bits into GIF's 255-byte sub-blocks, least significant bit first.
class BitPacker {
 public:
  explicit BitPacker(std::string* out) : out_(out) {}
  void Put(int code, int width) {
    buffer_ |= static_cast<std::uint32_t>(code) << bits_;
    bits_ += width;
    while (bits_ >= 8) {
      Byte(static_cast<char>(buffer_ & 0xff));
      buffer_ >>= 8;
      bits_ -= 8;
    }
  }
  void Flush() {
    if (bits_ > 0) Byte(static_cast<char>(buffer_ & 0xff));
    if (!block_.empty()) EmitBlock();
    out_->push_back('\0');  // block terminator
  }

 private:
  void Byte(char b) {
    block_.push_back(b);
    if (block_.size() == 255) EmitBlock();
  }
  void EmitBlock() {
    out_->push_back(static_cast<char>(block_.size()));
    *out_ += block_;
    block_.clear();
  }
  std::string* out_;
  std::string block_;
  std::uint32_t buffer_ = 0;
  int bits_ = 0;
};

// LZW over palette indices (GIF's variant: clear and end codes, widths growing from min_code_size + 1 to 12 bits).
void Lzw(const std::vector<std::uint8_t>& indices, std::string* out) {
  const int min_code_size = kPaletteBits;
  const int clear = 1 << min_code_size, end = clear + 1;
  out->push_back(static_cast<char>(min_code_size));
  BitPacker packer(out);
  std::unordered_map<std::uint32_t, int> table;  // (prefix code << 8 | next index) → code
  int next_code = end + 1, width = min_code_size + 1;
  packer.Put(clear, width);
  int prefix = indices.empty() ? -1 : indices[0];
  for (size_t i = 1; i < indices.size(); ++i) {
    const std::uint32_t key = (static_cast<std::uint32_t>(prefix) << 8) | indices[i];
    const auto it = table.find(key);
    if (it != table.end()) {
      prefix = it->second;
      continue;
    }
    packer.Put(prefix, width);
    if (next_code < 4096) {
      table.emplace(key, next_code);
      // The decoder widens its codes one code later than the encoder adds them.
      if (next_code == (1 << width) && width < 12) ++width;
      ++next_code;
    } else {
      packer.Put(clear, width);
      table.clear();
      next_code = end + 1;
      width = min_code_size + 1;
    }
    prefix = indices[i];
  }
  if (prefix >= 0) packer.Put(prefix, width);
  // A clear code before the end: the decoder may have widened its codes after the last one, and after a clear both
  // sides agree on the narrowest width.
  packer.Put(clear, width);
  packer.Put(end, min_code_size + 1);
  packer.Flush();
}

}  // namespace

GifWriter::GifWriter(cv::Size size, double frame_delay_s)
    : size_(size), delay_cs_(std::max(2, static_cast<int>(std::lround(frame_delay_s * 100.0)))) {
  LOCO_DEMAND(size.width > 0 && size.height > 0 && size.width < 65536 && size.height < 65536, "GIF frame size");
}

void GifWriter::Add(const cv::Mat& bgr) {
  LOCO_DEMAND(bgr.type() == CV_8UC3 && bgr.size() == size_, "GifWriter::Add: a BGR frame of the writer's size");
  // Graphic control extension: the frame's delay; then the image descriptor (whole canvas, global palette).
  body_ += "\x21\xf9\x04";
  body_.push_back('\x04');  // disposal: do not dispose; no transparency
  PutU16(&body_, delay_cs_);
  body_ += std::string("\x00\x00", 2);
  body_.push_back('\x2c');
  PutU16(&body_, 0);
  PutU16(&body_, 0);
  PutU16(&body_, size_.width);
  PutU16(&body_, size_.height);
  body_.push_back('\0');
  std::vector<std::uint8_t> indices;
  indices.reserve(static_cast<size_t>(size_.area()));
  for (int r = 0; r < bgr.rows; ++r) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(r);
    for (int c = 0; c < bgr.cols; ++c) {
      const int b = Level(row[c][0], kLevelsB), g = Level(row[c][1], kLevelsG), red = Level(row[c][2], kLevelsR);
      indices.push_back(static_cast<std::uint8_t>((red * kLevelsG + g) * kLevelsB + b));
    }
  }
  Lzw(indices, &body_);
}

std::string GifWriter::Finish() const {
  std::string out = "GIF89a";
  PutU16(&out, size_.width);
  PutU16(&out, size_.height);
  out.push_back(static_cast<char>(0x80 | 0x70 | (kPaletteBits - 1)));  // global palette, 8-bit colour resolution
  out += std::string("\x00\x00", 2);                                   // background colour, aspect ratio
  for (int i = 0; i < (1 << kPaletteBits); ++i) {
    const int red = i / (kLevelsG * kLevelsB), g = (i / kLevelsB) % kLevelsG, b = i % kLevelsB;
    const bool used = red < kLevelsR;
    out.push_back(static_cast<char>(used ? red * 255 / (kLevelsR - 1) : 0));
    out.push_back(static_cast<char>(used ? g * 255 / (kLevelsG - 1) : 0));
    out.push_back(static_cast<char>(used ? b * 255 / (kLevelsB - 1) : 0));
  }
  // NETSCAPE2.0 application extension: loop forever.
  out += std::string("\x21\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00", 19);
  return out + body_ + "\x3b";
}

}  // namespace locobench::reports
