#include "policies/neural/policy_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "common/error.h"
#include "common/json_fields.h"

namespace locobench::policies::neural {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr int kSchemaVersion = 1;

// Reads JSON fields with errors naming the file and the field path.
struct Reader {
  const std::string& file;

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw InputError(file, field, message);
  }
  const json& Get(const json& obj, const std::string& key, const std::string& field) const {
    if (!obj.is_object() || !obj.contains(key)) Fail(field, "missing");
    return obj.at(key);
  }
  std::string String(const json& v, const std::string& field) const {
    if (!v.is_string()) Fail(field, "must be a string, got " + v.dump());
    return v.get<std::string>();
  }
  double Number(const json& v, const std::string& field) const {
    if (!v.is_number()) Fail(field, "must be a number, got " + v.dump());
    return v.get<double>();
  }
  int Int(const json& v, const std::string& field) const {
    if (!v.is_number_integer()) Fail(field, "must be an integer, got " + v.dump());
    return v.get<int>();
  }
  // A number (one value for every component) or an array of `size` numbers.
  Eigen::VectorXd NumberOrVector(const json& v, int size, const std::string& field) const {
    if (v.is_number()) return Eigen::VectorXd::Constant(1, v.get<double>());
    if (!v.is_array()) Fail(field, "must be a number or an array of " + std::to_string(size) + " numbers");
    if (static_cast<int>(v.size()) != size) {
      Fail(field, "has " + std::to_string(v.size()) + " values, expected 1 or " + std::to_string(size));
    }
    Eigen::VectorXd out(size);
    for (int k = 0; k < size; ++k) out(k) = Number(v[static_cast<size_t>(k)], field + "[" + std::to_string(k) + "]");
    return out;
  }
  // A per-joint vector: an array in the policy's joint order, or an object keyed by joint name covering every joint.
  Eigen::VectorXd JointVector(const json& v, const std::vector<std::string>& joints, const std::string& field) const {
    const int n = static_cast<int>(joints.size());
    if (v.is_array()) {
      if (static_cast<int>(v.size()) != n) {
        Fail(field, "has " + std::to_string(v.size()) + " values for " + std::to_string(n) + " joints");
      }
      Eigen::VectorXd out(n);
      for (int k = 0; k < n; ++k) out(k) = Number(v[static_cast<size_t>(k)], field + "[" + std::to_string(k) + "]");
      return out;
    }
    if (!v.is_object()) Fail(field, "must be an array in joint order or an object keyed by joint name");
    Eigen::VectorXd out(n);
    for (int k = 0; k < n; ++k) {
      const std::string& name = joints[static_cast<size_t>(k)];
      if (!v.contains(name)) Fail(field + "." + name, "missing (every joint of `joints` needs a value)");
      out(k) = Number(v.at(name), field + "." + name);
    }
    for (const auto& [key, value] : v.items()) {
      if (std::find(joints.begin(), joints.end(), key) == joints.end()) {
        Fail(field + "." + key, "is not one of the policy's joints");
      }
    }
    return out;
  }
};

void CheckPositive(const Reader& r, const Eigen::VectorXd& v, const std::string& field, bool allow_zero) {
  for (int k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v(k)) || v(k) < 0.0 || (!allow_zero && v(k) == 0.0)) {
      r.Fail(field, "must be " + std::string(allow_zero ? "non-negative" : "positive") + " and finite");
    }
  }
}

json VectorJson(const Eigen::VectorXd& v) {
  if (v.size() == 1) return v(0);
  return std::vector<double>(v.data(), v.data() + v.size());
}

json Bound(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

int PolicySpec::observation_size() const {
  int n = 0;
  for (const ObsTermSpec& t : observation) n += t.total_size();
  return n;
}

PolicySpec LoadPolicySpec(const std::string& path) {
  fs::path file = path;
  if (fs::is_directory(file)) file /= "policy.json";
  return ParsePolicySpec(ReadJsonFile(file.string(), "the policy file"), file.string(), fs::absolute(file).parent_path().string());
}

PolicySpec ParsePolicySpec(const json& j, const std::string& file, const std::string& dir) {
  const Reader r{file};
  if (!j.is_object()) r.Fail("", "the policy file must hold a JSON object");
  PolicySpec spec;
  spec.source = file;
  spec.schema_version = r.Int(r.Get(j, "schema_version", "schema_version"), "schema_version");
  if (spec.schema_version < 1 || spec.schema_version > kSchemaVersion) {
    r.Fail("schema_version", "is " + std::to_string(spec.schema_version) + "; this build reads version " +
                                 std::to_string(kSchemaVersion));
  }
  spec.name = j.contains("name") ? r.String(j.at("name"), "name") : fs::path(dir).filename().string();
  spec.robot = r.String(r.Get(j, "robot", "robot"), "robot");
  if (j.contains("description")) spec.description = r.String(j.at("description"), "description");

  const json& joints = r.Get(j, "joints", "joints");
  if (!joints.is_array() || joints.empty()) r.Fail("joints", "must be a non-empty array of joint names");
  std::set<std::string> seen;
  for (size_t k = 0; k < joints.size(); ++k) {
    const std::string field = "joints[" + std::to_string(k) + "]";
    spec.joints.push_back(r.String(joints[k], field));
    if (!seen.insert(spec.joints.back()).second) r.Fail(field, "'" + spec.joints.back() + "' is listed twice");
  }
  const int nj = spec.num_joints();
  if (j.contains("default_joint_positions")) {
    spec.default_joint_positions = r.JointVector(j.at("default_joint_positions"), spec.joints,
                                                 "default_joint_positions");
  }
  if (j.contains("height_scan_size")) {
    spec.height_scan_size = r.Int(j.at("height_scan_size"), "height_scan_size");
    if (spec.height_scan_size <= 0) r.Fail("height_scan_size", "must be positive");
  }

  const json& obs = r.Get(j, "observation", "observation");
  if (!obs.is_array() || obs.empty()) r.Fail("observation", "must be a non-empty array of terms");
  for (size_t k = 0; k < obs.size(); ++k) {
    const std::string base = "observation[" + std::to_string(k) + "]";
    const json& t = obs[k];
    if (!t.is_object()) r.Fail(base, "must be an object with a `term`");
    ObsTermSpec term;
    const std::string name = r.String(r.Get(t, "term", base + ".term"), base + ".term");
    const auto kind = ObsTermFromName(name);
    if (!kind) {
      std::string known;
      for (const std::string& n : ObsTermNames()) known += (known.empty() ? "" : ", ") + n;
      r.Fail(base + ".term", "unknown term '" + name + "'; the catalogue has " + known);
    }
    term.term = *kind;
    term.size = ObsTermSize(term.term, nj, spec.height_scan_size);
    if (t.contains("scale")) term.scale = r.NumberOrVector(t.at("scale"), term.size, base + ".scale");
    if (t.contains("offset")) term.offset = r.NumberOrVector(t.at("offset"), term.size, base + ".offset");
    if (t.contains("noise")) {
      term.noise = r.NumberOrVector(t.at("noise"), term.size, base + ".noise");
      CheckPositive(r, term.noise, base + ".noise", /*allow_zero=*/true);
    }
    if (t.contains("clip") && !t.at("clip").is_null()) {
      const json& c = t.at("clip");
      if (c.is_number()) {
        term.clip_hi = r.Number(c, base + ".clip");
        term.clip_lo = -term.clip_hi;
      } else if (c.is_array() && c.size() == 2) {
        term.clip_lo = r.Number(c[0], base + ".clip[0]");
        term.clip_hi = r.Number(c[1], base + ".clip[1]");
      } else {
        r.Fail(base + ".clip", "must be a number (symmetric), [lo, hi] or null");
      }
      if (!(term.clip_lo < term.clip_hi)) r.Fail(base + ".clip", "needs lo < hi");
    }
    if (t.contains("history")) {
      term.history = r.Int(t.at("history"), base + ".history");
      if (term.history < 1) r.Fail(base + ".history", "must be at least 1");
    }
    spec.observation.push_back(term);
  }

  const json& action = r.Get(j, "action", "action");
  if (!action.is_object()) r.Fail("action", "must be an object");
  if (action.contains("offset")) {
    const json& o = action.at("offset");
    if (o.is_string()) {
      if (o.get<std::string>() != "default") r.Fail("action.offset", "must be \"default\" or per-joint values");
    } else {
      spec.action.offset = r.JointVector(o, spec.joints, "action.offset");
    }
  }
  if (action.contains("scale")) spec.action.scale = r.NumberOrVector(action.at("scale"), nj, "action.scale");
  if (action.contains("clip") && !action.at("clip").is_null()) {
    spec.action.clip = r.Number(action.at("clip"), "action.clip");
    if (!(spec.action.clip > 0.0)) r.Fail("action.clip", "must be positive");
  }
  for (const char* gain : {"kp", "kd"}) {
    const std::string field = std::string("action.") + gain;
    if (!action.contains(gain)) continue;
    const json& g = action.at(gain);
    if (g.is_string()) {
      if (g.get<std::string>() != "robot") r.Fail(field, "must be \"robot\", a number or per-joint values");
      continue;
    }
    Eigen::VectorXd v = g.is_object() ? r.JointVector(g, spec.joints, field) : r.NumberOrVector(g, nj, field);
    CheckPositive(r, v, field, /*allow_zero=*/true);
    (std::string(gain) == "kp" ? spec.action.kp : spec.action.kd) = v;
  }

  spec.control_dt_s = r.Number(r.Get(j, "control_dt_s", "control_dt_s"), "control_dt_s");
  if (!(spec.control_dt_s > 0.0) || !std::isfinite(spec.control_dt_s)) r.Fail("control_dt_s", "must be positive");

  const json& model = r.Get(j, "model", "model");
  const std::string onnx = r.String(r.Get(model, "onnx", "model.onnx"), "model.onnx");
  fs::path onnx_path = onnx;
  if (onnx_path.is_relative()) onnx_path = fs::path(dir) / onnx_path;
  if (!fs::exists(onnx_path)) r.Fail("model.onnx", "'" + onnx_path.string() + "' does not exist");
  spec.model.onnx_path = fs::weakly_canonical(onnx_path).string();
  if (model.contains("input")) spec.model.input = r.String(model.at("input"), "model.input");
  if (model.contains("output")) spec.model.output = r.String(model.at("output"), "model.output");

  if (j.contains("provenance")) {
    if (!j.at("provenance").is_object()) r.Fail("provenance", "must be an object");
    spec.provenance = j.at("provenance");
  }
  return spec;
}

json PolicySpecToJson(const PolicySpec& spec) {
  json j;
  j["schema_version"] = spec.schema_version;
  j["name"] = spec.name;
  j["robot"] = spec.robot;
  j["description"] = spec.description;
  j["source"] = spec.source;
  j["joints"] = spec.joints;
  if (spec.default_joint_positions) j["default_joint_positions"] = VectorJson(*spec.default_joint_positions);
  j["observation"] = json::array();
  int offset = 0;
  for (const ObsTermSpec& t : spec.observation) {
    j["observation"].push_back({{"term", ObsTermName(t.term)},
                                {"size", t.size},
                                {"history", t.history},
                                {"first_index", offset},
                                {"scale", VectorJson(t.scale)},
                                {"offset", VectorJson(t.offset)},
                                {"noise", VectorJson(t.noise)},
                                {"clip", {Bound(t.clip_lo), Bound(t.clip_hi)}}});
    offset += t.total_size();
  }
  j["observation_size"] = spec.observation_size();
  json action;
  action["offset"] = spec.action.offset ? VectorJson(*spec.action.offset) : json("default");
  action["scale"] = VectorJson(spec.action.scale);
  action["clip"] = Bound(spec.action.clip);
  action["kp"] = spec.action.kp.size() ? VectorJson(spec.action.kp) : json("robot");
  action["kd"] = spec.action.kd.size() ? VectorJson(spec.action.kd) : json("robot");
  j["action"] = action;
  j["control_dt_s"] = spec.control_dt_s;
  j["model"] = {{"onnx", spec.model.onnx_path}, {"input", spec.model.input}, {"output", spec.model.output}};
  j["height_scan_size"] = spec.height_scan_size;
  j["provenance"] = spec.provenance;
  return j;
}

}  // namespace locobench::policies::neural
