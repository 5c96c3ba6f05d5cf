// Every field of every format people write, made wrong one at a time (issue 16 "every bad input exits 2 with the
// file and the field"). The table is generated from the shipped files: each JSON leaf is replaced by a value of the
// wrong type, by a huge number (1e300) and by numbers no double holds (1e400 and -1e400, as text: JSON has no NaN),
// the file is written to this test's directory and read by the real loader, which must throw an InputError naming
// that file and the field (or the object or array holding it, for fields keyed by joint name).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "bench/suite.h"
#include "common/error.h"
#include "common/json_fields.h"
#include "policies/builtin/builtin_policy.h"
#include "policies/neural/policy_spec.h"
#include "robots/robot_loader.h"
#include "tests/temp_dir.h"
#include "train/training_config.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = LOCOBENCH_SOURCE_DIR;

// A format: its shipped files, where a mutated copy is written and how the real loader reads it.
struct Format {
  std::string name;
  std::vector<fs::path> files;
  // Writes `text` where the loader will find it (beside what the file refers to) and loads it; returns the path.
  std::function<void(const fs::path& dir, const fs::path& original, const std::string& text, std::string* path)> load;
  // Fields that take any value, with why: left out of the table (and checked to exist, so that none goes stale).
  std::map<std::string, std::string> free_form;
};

struct Leaf {
  json::json_pointer pointer;
  std::string path;  // as errors write it: "terrains[2].difficulty"
};

// Every scalar of `j` (objects' and arrays' elements recursively), but "comment", which is free text everywhere, and
// the format's free-form fields.
void CollectLeaves(const json& j, const json::json_pointer& pointer, const std::string& path,
                   const std::map<std::string, std::string>& free_form, std::vector<Leaf>* out) {
  if (free_form.count(path)) return;
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (key != "comment") CollectLeaves(value, pointer / key, FieldPath(path, key), free_form, out);
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) CollectLeaves(j[i], pointer / i, IndexedPath(path, i), free_form, out);
  } else {
    out->push_back({pointer, path});
  }
}

// `field` names the leaf or one of the objects and arrays that hold it.
bool NamesLeaf(const std::string& field, const std::string& leaf) {
  if (field.empty()) return false;
  if (field == leaf) return true;
  return leaf.rfind(field, 0) == 0 && (leaf[field.size()] == '.' || leaf[field.size()] == '[');
}

std::string Mutate(json doc, const Leaf& leaf, const std::string& kind) {
  json& value = doc[leaf.pointer];
  if (kind == "wrong type") {
    value = value.is_string() ? json(7) : json("seven");
  } else if (kind == "1e300") {
    value = 1e300;
  } else {
    value = "@@NUMBER@@";
  }
  std::string text = doc.dump(2);
  if (kind == "1e400" || kind == "-1e400") text.replace(text.find("\"@@NUMBER@@\""), 12, kind);
  return text;
}

class BadInputTest : public ::testing::TestWithParam<Format> {};

TEST_P(BadInputTest, EveryLeafMadeWrongIsAnErrorNamingTheFileAndTheField) {
  const Format& format = GetParam();
  ASSERT_FALSE(format.files.empty());
  for (const fs::path& original : format.files) {
    SCOPED_TRACE(original.string());
    const json doc = ReadJsonFile(original.string());
    const fs::path dir = testing::UniqueTempDir("bad-input-" + format.name);
    std::string path;
    format.load(dir, original, doc.dump(2), &path);  // the file as shipped loads
    for (const auto& [field, why] : format.free_form) EXPECT_TRUE(doc.contains(field)) << field << " (" << why << ")";
    std::vector<Leaf> leaves;
    CollectLeaves(doc, json::json_pointer(), "", format.free_form, &leaves);
    ASSERT_FALSE(leaves.empty());
    for (const Leaf& leaf : leaves) {
      for (const std::string kind : {"wrong type", "1e300", "1e400", "-1e400"}) {
        try {
          format.load(dir, original, Mutate(doc, leaf, kind), &path);
          ADD_FAILURE() << leaf.path << " (" << kind << ") was accepted";
        } catch (const InputError& error) {
          EXPECT_EQ(error.file(), path) << leaf.path << " (" << kind << "): " << error.what();
          EXPECT_TRUE(NamesLeaf(error.field(), leaf.path)) << leaf.path << " (" << kind << "): " << error.what();
        }
      }
    }
  }
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

// A file next to `dir`'s copy of what it refers to (a URDF, an ONNX model): a link to the shipped one.
void LinkBeside(const fs::path& dir, const fs::path& target) {
  const fs::path link = dir / target.filename();
  if (!fs::exists(link)) fs::create_symlink(target, link);
}

// A package's files are read only from inside it (a link out of it is refused), so its ONNX is copied.
void CopyBeside(const fs::path& dir, const fs::path& target) {
  const fs::path copy = dir / target.filename();
  if (!fs::exists(copy)) fs::copy_file(target, copy);
}

std::vector<fs::path> Glob(const fs::path& dir, const std::string& name = "") {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().extension() == ".json" && (name.empty() || entry.path().filename() == name)) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Format> Formats() {
  std::vector<Format> formats;
  formats.push_back({"suite",
                     Glob(kSource / "suites"),
                     [](const fs::path& dir, const fs::path&, const std::string& text, std::string* path) {
                       *path = (dir / "suite.json").string();
                       WriteText(*path, text);
                       LoadSuite(*path);
                     },
                     {}});
  formats.push_back({"robot",
                     Glob(kSource / "robots", "robot.json"),
                     [](const fs::path& dir, const fs::path& original, const std::string& text, std::string* path) {
                       const fs::path own = dir / original.parent_path().filename();
                       fs::create_directories(own);
                       LinkBeside(own, original.parent_path() / (original.parent_path().filename().string() + ".urdf"));
                       *path = (own / "robot.json").string();
                       WriteText(*path, text);
                       robots::LoadRobot(*path, robots::LoadOptions{});
                     },
                     {}});
  std::vector<fs::path> packages;
  for (const fs::path& file : Glob(kSource / "policies", "policy.json")) packages.push_back(file);
  formats.push_back({"policy",
                     packages,
                     [](const fs::path& dir, const fs::path& original, const std::string& text, std::string* path) {
                       const fs::path own = dir / original.parent_path().filename();
                       fs::create_directories(own);
                       const json shipped = ReadJsonFile(original.string());
                       CopyBeside(own, original.parent_path() / shipped.at("model").at("onnx").get<std::string>());
                       *path = (own / "policy.json").string();
                       WriteText(*path, text);
                       policies::neural::LoadPolicySpec(*path);
                     },
                     {{"provenance", "how the policy was made, for people: method, commit, samples, licence"}}});
  formats.push_back({"tuning",
                     Glob(kSource / "policies/builtin/params"),
                     [](const fs::path& dir, const fs::path& original, const std::string& text, std::string* path) {
                       // The tuning reader as the runner uses it: a data root holding
                       // policies/builtin/params/ROBOT.json, the robot's file read, then each built-in controller made
                       // from it.
                       const std::string robot = original.stem().string();
                       const fs::path params_dir = dir / "policies/builtin/params";
                       fs::create_directories(params_dir);
                       *path = (params_dir / (robot + ".json")).string();
                       WriteText(*path, text);
                       static std::map<std::string, robots::RobotModel> models;
                       if (!models.count(robot)) models.emplace(robot, robots::LoadRobot(robot));
                       const json params = policies::builtin::LoadBuiltinParams(dir.string(), robot);
                       policies::builtin::MakeBuiltinPolicy("builtin:stand", models.at(robot), params);
                       policies::builtin::MakeBuiltinPolicy("builtin:trot", models.at(robot), params);
                     },
                     {}});
  formats.push_back({"train",
                     Glob(kSource / "train/configs"),
                     [](const fs::path& dir, const fs::path&, const std::string& text, std::string* path) {
                       *path = (dir / "config.json").string();
                       WriteText(*path, text);
                       train::LoadTrainingConfig(*path);
                     },
                     {}});
  return formats;
}

INSTANTIATE_TEST_SUITE_P(ShippedFiles, BadInputTest, ::testing::ValuesIn(Formats()),
                         [](const ::testing::TestParamInfo<Format>& info) { return info.param.name; });

}  // namespace
}  // namespace locobench::bench
