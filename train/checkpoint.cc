#include "train/checkpoint.h"

#include <cstdint>
#include <cstring>
#include <vector>

#include "common/error.h"
#include "reports/atomic_file.h"

namespace locobench::train {
namespace {

constexpr char kMagic[8] = {'L', 'B', 'T', 'R', 'A', 'I', 'N', '\n'};
enum Type : std::uint8_t { kFloat32 = 1, kFloat64 = 2, kInt64 = 3, kBytes = 4 };

class Writer {
 public:
  template <typename T>
  void Raw(const T& value) {
    out_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void Header(const std::string& name, Type type, std::uint64_t count) {
    Raw(static_cast<std::uint32_t>(name.size()));
    out_ += name;
    Raw(static_cast<std::uint8_t>(type));
    Raw(count);
  }
  void Floats(const std::string& name, const Eigen::VectorXf& v) {
    Header(name, kFloat32, static_cast<std::uint64_t>(v.size()));
    if (v.size() > 0)
      out_.append(reinterpret_cast<const char*>(v.data()), sizeof(float) * static_cast<size_t>(v.size()));
  }
  void Double(const std::string& name, double value) {
    Header(name, kFloat64, 1);
    Raw(value);
  }
  void Int(const std::string& name, std::int64_t value) {
    Header(name, kInt64, 1);
    Raw(value);
  }
  void Ints(const std::string& name, const std::vector<std::int64_t>& values) {
    Header(name, kInt64, values.size());
    for (std::int64_t v : values) Raw(v);
  }
  void Bytes(const std::string& name, const std::string& bytes) {
    Header(name, kBytes, bytes.size());
    out_ += bytes;
  }
  std::string& str() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(std::string data, std::string path) : data_(std::move(data)), path_(std::move(path)) {}

  template <typename T>
  T Raw(const std::string& section) {
    T value;
    Take(&value, sizeof(T), section);
    return value;
  }
  // The next section, which must be `name` of `type`; returns its element count.
  std::uint64_t Header(const std::string& name, Type type) {
    const auto length = Raw<std::uint32_t>(name);
    std::string found(length, '\0');
    Take(found.data(), length, name);
    if (found != name) Fail(name, "expected section '" + name + "', found '" + found + "'");
    if (Raw<std::uint8_t>(name) != type) Fail(name, "wrong element type");
    return Raw<std::uint64_t>(name);
  }
  Eigen::VectorXf Floats(const std::string& name, Eigen::Index expected) {
    const std::uint64_t n = Header(name, kFloat32);
    if (expected >= 0 && n != static_cast<std::uint64_t>(expected)) {
      Fail(name, std::to_string(n) + " values, expected " + std::to_string(expected));
    }
    Eigen::VectorXf v(static_cast<Eigen::Index>(n));
    Take(v.data(), sizeof(float) * n, name);
    return v;
  }
  double Double(const std::string& name) {
    if (Header(name, kFloat64) != 1) Fail(name, "expected one value");
    return Raw<double>(name);
  }
  std::int64_t Int(const std::string& name) {
    if (Header(name, kInt64) != 1) Fail(name, "expected one value");
    return Raw<std::int64_t>(name);
  }
  std::vector<std::int64_t> Ints(const std::string& name) {
    const std::uint64_t n = Header(name, kInt64);
    if (n > (data_.size() - at_) / sizeof(std::int64_t)) Fail(name, "file is truncated");
    std::vector<std::int64_t> values(n);
    for (std::int64_t& v : values) v = Raw<std::int64_t>(name);
    return values;
  }
  std::string Bytes(const std::string& name) {
    const std::uint64_t n = Header(name, kBytes);
    std::string out(n, '\0');
    Take(out.data(), n, name);
    return out;
  }
  bool AtEnd() const { return at_ == data_.size(); }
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
  reports::WriteFileAtomically(path, w.str());
}

Checkpoint ReadCheckpoint(const std::string& path) {
  Reader r(reports::ReadFileToString(path), path);
  char magic[sizeof(kMagic)];
  for (char& ch : magic) ch = r.Raw<char>("");
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) r.Fail("", "not a locobench training checkpoint");
  const auto version = r.Raw<std::uint32_t>("schema_version");
  if (version < 1 || version > kCheckpointSchemaVersion) {
    r.Fail("schema_version", "version " + std::to_string(version) + ", this build reads " +
                                 std::to_string(kCheckpointSchemaVersion));
  }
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
  if (generators < 0) r.Fail("generators", "negative count");
  for (std::int64_t i = 0; i < generators; ++i) c.generators.push_back(GeneratorFrom(r.Bytes("generator"), &r, "generator"));
  c.caller_state = r.Bytes("caller_state");
  if (!r.AtEnd()) r.Fail("", "data after the last section");
  return c;
}

}  // namespace locobench::train
