#include "bench/sweep.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/error.h"
#include "common/json_fields.h"

namespace locobench::bench {
namespace {

struct EpisodeParameter {
  const char* name;
  Range range;
};

// Ranges as the suite's randomisation section takes them (episodes/setup_json.h), command_scale up to 5×.
constexpr EpisodeParameter kEpisodeParameters[] = {
    {"friction", {0.0, 10.0}},          {"added_mass_kg", {-100.0, 100.0}}, {"motor_strength", {0.0, 10.0}},
    {"push_velocity_mps", {0.0, 10.0}}, {"command_scale", {0.0, 5.0}},
};

const EpisodeParameter* FindEpisodeParameter(const std::string& name) {
  for (const EpisodeParameter& p : kEpisodeParameters) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::string KnownParameters(const std::vector<terrains::TerrainSpec>& terrain_specs) {
  std::string known;
  for (const EpisodeParameter& p : kEpisodeParameters) known += (known.empty() ? "" : ", ") + std::string(p.name);
  std::set<std::string> terrain_params;
  for (const terrains::TerrainSpec& spec : terrain_specs) {
    for (const auto& [name, value] : terrains::ResolveTerrain(spec).params) terrain_params.insert(name);
  }
  for (const std::string& name : terrain_params) known += ", " + name;
  return known;
}

// A terrain parameter: every entry's type has it, and each value resolves at every difficulty of the entry.
void CheckTerrainSweep(const JsonFields& f, const Sweep& sweep, const std::vector<terrains::TerrainSpec>& terrain_specs,
                       const std::vector<std::vector<double>>& difficulties) {
  for (size_t t = 0; t < terrain_specs.size(); ++t) {
    const auto params = terrains::ResolveTerrain(terrain_specs[t]).params;
    const bool has =
        std::any_of(params.begin(), params.end(), [&](const auto& p) { return p.first == sweep.parameter; });
    if (!has) {
      f.Fail("parameter", "'" + sweep.parameter + "' is not a parameter of terrains[" + std::to_string(t) + "] (" +
                              terrain_specs[t].type +
                              ") and not an episode parameter (known: " + KnownParameters(terrain_specs) + ")");
    }
    for (size_t v = 0; v < sweep.values.size(); ++v) {
      for (double d : difficulties[t]) {
        terrains::TerrainSpec spec = terrain_specs[t];
        spec.difficulty = d;
        spec.params[sweep.parameter] = sweep.values[v];
        try {
          terrains::ResolveTerrain(spec);
        } catch (const InputError& error) {
          f.Fail(IndexedPath("values", v),
                 "for terrains[" + std::to_string(t) + "] (" + spec.type + "): " + error.what());
        }
      }
    }
  }
}

}  // namespace

bool IsEpisodeSweepParameter(const std::string& parameter) { return FindEpisodeParameter(parameter) != nullptr; }

std::vector<Sweep> ParseSweeps(const nlohmann::json& sweeps, const std::string& file,
                               const std::vector<terrains::TerrainSpec>& terrain_specs,
                               const std::vector<std::vector<double>>& difficulties, double push_interval_s) {
  if (!sweeps.is_array()) throw InputError(file, "sweeps", "must be an array of {\"parameter\", \"values\"}");
  std::vector<Sweep> out;
  std::set<std::string> seen;
  for (size_t i = 0; i < sweeps.size(); ++i) {
    const JsonFields f(sweeps[i], file, IndexedPath("sweeps", i), {"parameter", "values"});
    Sweep sweep;
    sweep.parameter = f.Required("parameter").String();
    if (!seen.insert(sweep.parameter).second) f.Fail("parameter", "'" + sweep.parameter + "' is swept twice");
    const EpisodeParameter* episode_parameter = FindEpisodeParameter(sweep.parameter);
    const JsonValue values = f.Required("values");
    if (values.ArraySize() == 0 || values.ArraySize() > 1000) f.Fail("values", "must hold 1 to 1000 numbers");
    sweep.values = values.Numbers(0, episode_parameter ? episode_parameter->range : Range{-1e6, 1e6});
    for (size_t v = 0; v < sweep.values.size(); ++v) {
      for (size_t k = 0; k < v; ++k) {
        if (sweep.values[k] == sweep.values[v])
          f.Fail(IndexedPath("values", v), "repeats " + FormatNumber(sweep.values[v]));
      }
    }
    if (!episode_parameter) {
      CheckTerrainSweep(f, sweep, terrain_specs, difficulties);
    } else if (sweep.parameter == "push_velocity_mps" && !(push_interval_s > 0.0)) {
      f.Fail("parameter", "push_velocity_mps needs pushes: set randomisation.push.interval_s");
    }
    out.push_back(std::move(sweep));
  }
  return out;
}

double LargestCommandScale(const std::vector<Sweep>& sweeps) {
  double largest = 1.0;
  for (const Sweep& sweep : sweeps) {
    if (sweep.parameter != "command_scale") continue;
    for (double v : sweep.values) largest = std::max(largest, v);
  }
  return largest;
}

void ApplySweepPoint(const reports::SweepPoint& point, terrains::TerrainSpec* terrain) {
  if (point.empty() || IsEpisodeSweepParameter(point.parameter)) return;
  terrain->params[point.parameter] = point.value;
}

void ApplySweepPoint(const reports::SweepPoint& point, episodes::EpisodeSetup* setup) {
  episodes::Randomisation& r = setup->randomisation;
  if (point.parameter == "friction") {
    r.friction_min = r.friction_max = point.value;
  } else if (point.parameter == "added_mass_kg") {
    r.added_base_mass_min_kg = r.added_base_mass_max_kg = point.value;
  } else if (point.parameter == "motor_strength") {
    r.motor_strength_min = r.motor_strength_max = point.value;
  } else if (point.parameter == "push_velocity_mps") {
    r.push_max_velocity_mps = point.value;
  } else if (point.parameter == "command_scale") {
    setup->commands = ScaledSegments(point, std::move(setup->commands));
  }
}

std::vector<CommandSegment> ScaledSegments(const reports::SweepPoint& point, std::vector<CommandSegment> segments) {
  if (point.parameter != "command_scale") return segments;
  for (CommandSegment& s : segments) {
    s.command.vx_mps *= point.value;
    s.command.vy_mps *= point.value;
    s.command.yaw_rate_radps *= point.value;
  }
  return segments;
}

}  // namespace locobench::bench
