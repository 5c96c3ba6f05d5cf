#include "bench/list_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/command.h"
#include "bench/suite.h"
#include "common/error.h"
#include "common/json_fields.h"
#include "policies/neural/policy_spec.h"
#include "robots/robot_loader.h"
#include "terrains/terrain_registry.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ListArgs {
  std::string what;
  bool json_output = false;
};

// The entries of DataRoot()/FOLDER, sorted, that hold `file` (a folder per entry) or end in `file` (a file each).
std::vector<fs::path> Entries(const std::string& folder, const std::string& file, bool folders) {
  std::vector<fs::path> out;
  const fs::path root = fs::path(DataRoot()) / folder;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(root, ec)) {
    if (folders ? fs::is_regular_file(entry.path() / file) : entry.path().extension() == file) out.push_back(entry);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A row that could not be read says why instead of stopping the list: one broken package must not hide the others.
json Unreadable(const std::string& name, const std::exception& error) { return {{"name", name}, {"error", error.what()}}; }

json ListRobots() {
  json rows = json::array();
  for (const fs::path& dir : Entries("robots", "robot.json", true)) {
    try {
      const robots::RobotModel model = robots::LoadRobot((dir / "robot.json").string());
      int feet = 0;
      for (int foot = 0; foot < 4; ++foot) feet += model.foot_frame(foot) >= 0;
      rows.push_back({{"name", model.name()},
                      {"mass_kg", model.total_mass_kg()},
                      {"dof", model.nq()},
                      {"feet", feet},
                      {"nominal_base_height_m", model.config().nominal_base_height_m}});
    } catch (const std::exception& error) {
      rows.push_back(Unreadable(dir.filename().string(), error));
    }
  }
  return rows;
}

// "2.5 Hz" from [2.5, 2.5], "2–3 Hz" from [2, 3]; "" when the range is not there.
std::string RangeText(const json& commands, const char* key, const char* unit) {
  if (!commands.contains(key) || !commands[key].is_array() || commands[key].size() != 2) return "";
  const double lo = commands[key][0].get<double>(), hi = commands[key][1].get<double>();
  return (lo == hi ? FormatNumber(lo) : FormatNumber(lo) + "–" + FormatNumber(hi)) + " " + unit;
}

json ListPolicies() {
  json rows = json::array();
  // builtin:trot runs on any robot; the robots with a tuning file (policies/builtin/params/ROBOT.json) are named.
  std::string tuned;
  for (const fs::path& file : Entries("policies/builtin/params", ".json", false)) {
    tuned += (tuned.empty() ? "" : ", ") + file.stem().string();
  }
  for (const char* name : {"builtin:stand", "builtin:trot"}) {
    rows.push_back({{"name", name}, {"kind", "builtin"}, {"robot", "any (tuned: " + tuned + ")"}, {"trained_gait", ""}});
  }
  for (const fs::path& dir : Entries("policies", "policy.json", true)) {
    try {
      const policies::neural::PolicySpec spec = policies::neural::LoadPolicySpec((dir / "policy.json").string());
      // The gait a package was trained with, where its provenance keeps the training config (locobench train's
      // packages do); a package from elsewhere does not say.
      std::string gait;
      const json& config = spec.provenance.contains("config") ? spec.provenance["config"] : json::object();
      if (config.is_object() && config.contains("commands") && config["commands"].is_object()) {
        const json& commands = config["commands"];
        gait = RangeText(commands, "frequency_hz", "Hz");
        const std::string swing = RangeText(commands, "swing_height_m", "m swing");
        if (!swing.empty()) gait += (gait.empty() ? "" : ", ") + swing;
      }
      rows.push_back({{"name", dir.filename().string()}, {"kind", "onnx"}, {"robot", spec.robot},
                      {"trained_gait", gait}});
    } catch (const std::exception& error) {
      rows.push_back(Unreadable(dir.filename().string(), error));
    }
  }
  return rows;
}

json ListSuites() {
  json rows = json::array();
  for (const fs::path& file : Entries("suites", ".json", false)) {
    try {
      const Suite suite = LoadSuite(file.string());
      rows.push_back({{"name", suite.name}, {"episodes", ExpandSuite(suite).size()}, {"file", file.string()}});
    } catch (const std::exception& error) {
      rows.push_back(Unreadable(file.stem().string(), error));
    }
  }
  return rows;
}

json ListTerrains() {
  json rows = json::array();
  for (const terrains::TerrainTypeInfo& t : terrains::TerrainTypes()) {
    rows.push_back({{"name", t.name}, {"stepped", t.stepped}, {"summary", t.summary}});
  }
  return rows;
}

std::string Text(const json& row, const char* key) {
  if (!row.contains(key)) return "";
  return row[key].is_string() ? row[key].get<std::string>() : row[key].dump();
}

void PrintRows(const std::string& what, const json& rows) {
  for (const json& row : rows) {
    std::string line = Text(row, "name");
    if (row.contains("error")) {
      line += "  UNREADABLE: " + Text(row, "error");
    } else if (what == "robots") {
      line += "  " + FormatNumber(std::round(row["mass_kg"].get<double>() * 100) / 100) + " kg, " + Text(row, "dof") +
              " DOF, " + Text(row, "feet") + " feet, nominal height " +
              FormatNumber(std::round(row["nominal_base_height_m"].get<double>() * 1000) / 1000) + " m";
    } else if (what == "policies") {
      const std::string gait = Text(row, "trained_gait");
      line += "  " + Text(row, "kind") + ", robot " + Text(row, "robot") +
              (gait.empty() ? "" : ", trained gait " + gait);
    } else if (what == "suites") {
      line += "  " + Text(row, "episodes") + " episodes";
    } else {
      line += "  " + std::string(row["stepped"].get<bool>() ? "stepped, " : "") + Text(row, "summary");
    }
    std::cout << line << "\n";
  }
}

void RunList(const ListArgs& args) {
  json rows = args.what == "robots"     ? ListRobots()
              : args.what == "policies" ? ListPolicies()
              : args.what == "suites"   ? ListSuites()
                                        : ListTerrains();
  if (args.json_output) {
    std::cout << json{{"data_root", DataRoot()}, {"data_root_rule", FindDataRoot().rule}, {args.what, rows}}.dump(2)
              << "\n";
  } else {
    PrintRows(args.what, rows);
  }
}

}  // namespace

void AddListCommand(CLI::App& root) {
  auto args = std::make_shared<ListArgs>();
  CLI::App* list =
      root.add_subcommand("list",
                          "list the robots, policies, suites or terrain types this build finds under its data root "
                          "(docs/commands.md \"Data root\"), one line each");
  list->add_option("WHAT", args->what, "robots, policies, suites or terrains")
      ->required()
      ->check(CLI::IsMember({"robots", "policies", "suites", "terrains"}));
  list->add_flag("--json", args->json_output, "print JSON: {data_root, WHAT: [rows]}");
  list->callback([args] { RunList(*args); });
}

}  // namespace locobench::bench
