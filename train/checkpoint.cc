#include "train/checkpoint.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "common/error.h"
#include "common/input_file.h"
#include "common/output_file.h"

namespace locobench::train {
namespace {

constexpr char kMagic[8] = {'L', 'B', 'T', 'R', 'A', 'I', 'N', '\n'};
enum Type : std::uint8_t { kFloat32 = 1, kFloat64 = 2, kInt64 = 3, kBytes = 4 };

// Longest section name the format has ("adam_segment_steps" is 18): a longer length field is corruption.
constexpr std::uint32_t kMaxSectionName = 64;

std::uint64_t ElementSize(Type type) { return type == kFloat32 ? 4 : type == kBytes ? 1 : 8; }

// CRC-32 (zlib's) of one section: its header and its data.
std::uint32_t Crc32(const std::string& data, size_t begin, size_t end) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes a uInt length: large sections go in pieces.
  for (size_t at = begin; at < end;) {
    const size_t n = std::min<size_t>(end - at, size_t{1} << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data.data() + at), static_cast<uInt>(n));
    at += n;
  }
  return static_cast<std::uint32_t>(crc);
}

// Each section: name length (uint32), name, element type (uint8), element count (uint64), the elements, and (from
// version 4) the CRC-32 of all of that.
class Writer {
 public:
  template <typename T>
  void Raw(const T& value) {
    out_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void Floats(const std::string& name, const Eigen::VectorXf& v) {
    Header(name, kFloat32, static_cast<std::uint64_t>(v.size()));
    if (v.size() > 0)
      out_.append(reinterpret_cast<const char*>(v.data()), sizeof(float) * static_cast<size_t>(v.size()));
    End();
  }
  void Double(const std::string& name, double value) {
    Header(name, kFloat64, 1);
    Raw(value);
    End();
  }
  void Int(const std::string& name, std::int64_t value) {
    Header(name, kInt64, 1);
    Raw(value);
    End();
  }
  void Ints(const std::string& name, const std::vector<std::int64_t>& values) {
    Header(name, kInt64, values.size());
    for (std::int64_t v : values) Raw(v);
    End();
  }
  void Bytes(const std::string& name, const std::string& bytes) {
    Header(name, kBytes, bytes.size());
    out_ += bytes;
    End();
  }
  std::string& str() { return out_; }

 private:
  void Header(const std::string& name, Type type, std::uint64_t count) {
    section_begin_ = out_.size();
    Raw(static_cast<std::uint32_t>(name.size()));
    out_ += name;
    Raw(static_cast<std::uint8_t>(type));
    Raw(count);
  }
  void End() { Raw(Crc32(out_, section_begin_, out_.size())); }

  std::string out_;
  size_t section_begin_ = 0;
};

class Reader {
 public:
  Reader(std::string data, std::string path) : data_(std::move(data)), path_(std::move(path)) {}
  // Files of version 4 on carry a checksum after each section.
  void SetVersion(std::uint32_t version) { checksums_ = version >= 4; }

  template <typename T>
  T Raw(const std::string& section) {
    T value;
    Take(&value, sizeof(T), section);
    return value;
  }
  // The next section, which must be `name` of `type`; returns its element count, which the file's remaining bytes
  // are checked to hold before anything is allocated for it.
  std::uint64_t Header(const std::string& name, Type type) {
    section_begin_ = at_;
    const auto length = Raw<std::uint32_t>(name);
    if (length > kMaxSectionName || length > data_.size() - at_) {
      Fail(name, "a section name of " + std::to_string(length) + " bytes (the file is corrupt or truncated)");
    }
    std::string found(length, '\0');
    Take(found.data(), length, name);
    if (found != name) Fail(name, "expected section '" + name + "', found '" + found + "'");
    if (Raw<std::uint8_t>(name) != type) Fail(name, "wrong element type");
    const auto count = Raw<std::uint64_t>(name);
    if (count > (data_.size() - at_) / ElementSize(type)) {
      Fail(name, std::to_string(count) + " elements, more than the " + std::to_string(data_.size() - at_) +
                     " bytes left in the file hold (the file is corrupt or truncated)");
    }
    return count;
  }
  // After a section's data: its checksum (version 4 on).
  void End(const std::string& name) {
    if (!checksums_) return;
    const size_t end = at_;
    if (Raw<std::uint32_t>(name) != Crc32(data_, section_begin_, end)) {
      Fail(name, "checksum mismatch: the section is corrupt (the file was changed after it was written)");
    }
  }
  Eigen::VectorXf Floats(const std::string& name, Eigen::Index expected) {
    const std::uint64_t n = Header(name, kFloat32);
    if (expected >= 0 && n != static_cast<std::uint64_t>(expected)) {
      Fail(name, std::to_string(n) + " values, expected " + std::to_string(expected));
    }
    Eigen::VectorXf v(static_cast<Eigen::Index>(n));
    Take(v.data(), sizeof(float) * n, name);
    End(name);
    return v;
  }
  double Double(const std::string& name) {
    if (Header(name, kFloat64) != 1) Fail(name, "expected one value");
    const auto value = Raw<double>(name);
    End(name);
    return value;
  }
  std::int64_t Int(const std::string& name) {
    if (Header(name, kInt64) != 1) Fail(name, "expected one value");
    const auto value = Raw<std::int64_t>(name);
    End(name);
    return value;
  }
  std::vector<std::int64_t> Ints(const std::string& name) {
    const std::uint64_t n = Header(name, kInt64);
    std::vector<std::int64_t> values(n);
    for (std::int64_t& v : values) v = Raw<std::int64_t>(name);
    End(name);
    return values;
  }
  std::string Bytes(const std::string& name) {
    const std::uint64_t n = Header(name, kBytes);
    std::string out(n, '\0');
    Take(out.data(), n, name);
    End(name);
    return out;
  }
  bool AtEnd() const { return at_ == data_.size(); }
  size_t BytesLeft() const { return data_.size() - at_; }
  [[noreturn]] void Fail(const std::string& section, const std::string& what) const {
    throw InputError(path_, section, what);
  }

 private:
  void Take(void* out, std::uint64_t n, const std::string& section) {
    if (n > data_.size() - at_) Fail(section, "file is truncated");
    if (n == 0) return;  // an empty section's vector has no storage
    std::memcpy(out, data_.data() + at_, n);
    at_ += n;
  }
  std::string data_;
  std::string path_;
  size_t at_ = 0;
  size_t section_begin_ = 0;
  bool checksums_ = false;
};

Rng GeneratorFrom(const std::string& state, Reader* reader, const std::string& section) {
  Rng rng(0);
  try {
    rng.SetState(state);
  } catch (const InputError& e) {
    reader->Fail(section, e.what());
  }
  return rng;
}

}  // namespace

void WriteCheckpoint(const std::string& path, const Checkpoint& c) {
  const TrainingState& s = c.state;
  LOCO_DEMAND(s.adam.m.size() == s.theta.size() && s.adam.v.size() == s.theta.size(), "Adam moments of another model");
  Writer w;
  w.str().append(kMagic, sizeof(kMagic));
  w.Raw(static_cast<std::uint32_t>(kCheckpointSchemaVersion));
  w.Floats("parameters", s.theta);
  w.Floats("adam_m", s.adam.m);
  w.Floats("adam_v", s.adam.v);
  w.Int("adam_steps", s.adam.steps);
  w.Ints("adam_segment_begin", std::vector<std::int64_t>(s.adam.segment_begin.begin(), s.adam.segment_begin.end()));
  w.Ints("adam_segment_steps", s.adam.segment_steps);
  w.Double("learning_rate", s.learning_rate);
  w.Int("iteration", s.iteration);
  w.Int("samples", s.samples);
  w.Floats("actor_average", s.actor_average);
  w.Bytes("rng", s.rng.State());
  w.Int("generators", static_cast<std::int64_t>(c.generators.size()));
  for (const Rng& g : c.generators) w.Bytes("generator", g.State());
  w.Bytes("caller_state", c.caller_state);
  WriteFileAtomically(path, w.str());
}

Checkpoint ReadCheckpoint(const std::string& path) {
  Reader r(ReadInputFile(path, "the file"), path);
  char magic[sizeof(kMagic)];
  for (char& ch : magic) ch = r.Raw<char>("");
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) r.Fail("", "not a locobench training checkpoint");
  const auto version = r.Raw<std::uint32_t>("schema_version");
  if (version < 1 || version > kCheckpointSchemaVersion) {
    r.Fail("schema_version", "version " + std::to_string(version) + ", this build reads " +
                                 std::to_string(kCheckpointSchemaVersion));
  }
  r.SetVersion(version);
  Checkpoint c;
  TrainingState& s = c.state;
  s.theta = r.Floats("parameters", -1);
  s.adam.m = r.Floats("adam_m", s.theta.size());
  s.adam.v = r.Floats("adam_v", s.theta.size());
  s.adam.steps = r.Int("adam_steps");
  if (version == 1) {
    s.adam.segment_steps = {s.adam.steps};  // version 1 kept one t for every parameter
  } else {
    const std::vector<std::int64_t> begin = r.Ints("adam_segment_begin");
    s.adam.segment_steps = r.Ints("adam_segment_steps");
    bool ordered = !begin.empty() && begin[0] == 0 && begin.size() == s.adam.segment_steps.size();
    for (size_t k = 1; ordered && k < begin.size(); ++k) ordered = begin[k - 1] < begin[k] && begin[k] < s.theta.size();
    for (std::int64_t t : s.adam.segment_steps) ordered = ordered && 0 <= t && t <= s.adam.steps;
    if (!ordered) r.Fail("adam_segment_begin", "step-count segments are not ordered ranges of the parameters");
    s.adam.segment_begin.assign(begin.begin(), begin.end());
  }
  s.learning_rate = r.Double("learning_rate");
  s.iteration = r.Int("iteration");
  s.samples = r.Int("samples");
  if (version >= 3) {
    s.actor_average = r.Floats("actor_average", -1);
    if (s.actor_average.size() > s.theta.size()) r.Fail("actor_average", "longer than the parameters");
  }
  s.rng = GeneratorFrom(r.Bytes("rng"), &r, "rng");
  const std::int64_t generators = r.Int("generators");
  // Each generator's section is at least its header: a count the file cannot hold is corruption, found before a loop.
  if (generators < 0 || static_cast<std::uint64_t>(generators) > r.BytesLeft() / 13) {
    r.Fail("generators", "a count of " + std::to_string(generators) + " the file cannot hold");
  }
  for (std::int64_t i = 0; i < generators; ++i) c.generators.push_back(GeneratorFrom(r.Bytes("generator"), &r, "generator"));
  c.caller_state = r.Bytes("caller_state");
  if (!r.AtEnd()) r.Fail("", "data after the last section");
  return c;
}

}  // namespace locobench::train
