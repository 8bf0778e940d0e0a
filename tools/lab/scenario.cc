#include "tools/lab/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "mapper/base/input_error.h"
#include "mapper/base/yaml_reader.h"
#include "tools/lab/drive_script.h"
#include "tools/lab/resolve.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

Scenario LoadScenario(const std::string& name_or_path) {
  std::string path = name_or_path;
  const bool is_path = path.find('/') != std::string::npos ||
                       (path.size() > 5 && path.substr(path.size() - 5) == ".yaml");
  if (!is_path) path = WorldsDir() + "/scenarios/" + name_or_path + ".yaml";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(WorldsDir() + "/scenarios", ec)) {
      if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    std::string shipped;
    for (const std::string& name : names) shipped += (shipped.empty() ? "" : ", ") + name;
    throw base::InputError("--scenario", 0, "",
                           is_path ? "no scenario file '" + path + "'"
                                   : "no scenario named '" + name_or_path + "' (shipped: " +
                                         shipped + "; or give a path to a .yaml file)");
  }
  const base::YamlValue root = base::YamlValue::LoadFile(path);
  root.RequireMap({"world", "robot", "seed", "path", "script", "controller", "mapper", "set"});
  Scenario scenario;
  scenario.source = path;
  MappingRunOptions& run = scenario.run;
  run.world = root["world"].String();
  if (root.Has("robot")) run.robot = root["robot"].String();
  if (root.Has("seed")) {
    const std::string text = root["seed"].String();
    const std::optional<std::uint64_t> seed = ParseSeed(text);
    if (!seed) root["seed"].Fail(SeedGrammarError(text));
    run.seed = *seed;
  }
  if (root.Has("path") == root.Has("script")) {
    root.Fail("give exactly one of 'path' (waypoints) and 'script' (a drive script)");
  }
  if (root.Has("path")) {
    for (const base::YamlValue& p : root["path"].Elements()) run.path.push_back(p.Point2());
    if (run.path.empty()) root["path"].Fail("needs at least one waypoint");
  } else {
    const std::string text = root["script"].String();
    std::filesystem::path script = text;
    if (text.find('/') == std::string::npos && !script.has_extension()) {
      // A shipped script by name ("lab_loop"), as worlds and robots are.
      try {
        script = ResolveScript(text);
      } catch (const base::InputError& e) {
        root["script"].Fail(e.message());
      }
    } else if (script.is_relative()) {
      script = std::filesystem::path(path).parent_path() / script;
    }
    run.script = script.string();
    // Parsed now, so that a missing or bad script is reported before the run starts.
    if (!std::filesystem::exists(script)) {
      root["script"].Fail("no such drive script '" + run.script + "'");
    }
    LoadDriveScript(run.script);
  }
  if (root.Has("controller")) {
    const base::YamlValue c = root["controller"];
    c.RequireMap({"speed_mps", "steer_by"});
    if (c.Has("speed_mps")) run.speed_mps = c["speed_mps"].Positive();
    if (c.Has("steer_by")) {
      const std::string by = c["steer_by"].String();
      if (by != "odometry" && by != "truth") c["steer_by"].Fail("must be odometry or truth");
      run.steer_by = by == "truth" ? PoseSource::kTruth : PoseSource::kOdometry;
    }
  }
  if (root.Has("mapper")) {
    const base::YamlValue m = root["mapper"];
    m.RequireMap({"preset", "pose_source", "resolution", "obstacle_side", "integration", "ekf"});
    if (m.Has("integration")) {
      const std::optional<mapper::Integration> integration =
          mapper::ParseIntegration(m["integration"].String());
      if (!integration) m["integration"].Fail("must be euler, midpoint or exact_arc");
      run.integration = *integration;
    }
    if (m.Has("preset")) {
      run.preset = m["preset"].String();
      if (run.preset != "default" && run.preset != "lab")
        m["preset"].Fail("must be default or lab");
    }
    if (m.Has("obstacle_side")) {
      const std::string side = m["obstacle_side"].String();
      if (side != "before_hit" && side != "past_hit") {
        m["obstacle_side"].Fail("must be before_hit or past_hit");
      }
      run.obstacle_side =
          side == "past_hit" ? mapper::ObstacleSide::kPastHit : mapper::ObstacleSide::kBeforeHit;
    }
    if (m.Has("pose_source")) {
      const std::optional<MapPoses> source = ParseMapPoses(m["pose_source"].String());
      if (!source) m["pose_source"].Fail("must be " + MapPosesChoices());
      scenario.pose_source = *source;
    }
    if (m.Has("ekf")) {
      const base::YamlValue e = m["ekf"];
      e.RequireMap(
          {"wheel_noise", "slip_fraction", "range_stddev", "ranges", "heading", "gyro_noise"});
      if (e.Has("ranges")) {
        const std::string ranges = e["ranges"].String();
        if (ranges != "two_sided" && ranges != "upper_bound") {
          e["ranges"].Fail("must be two_sided or upper_bound, got '" + ranges + "'");
        }
        run.estimator.ekf.ranges = ranges == "upper_bound" ? mapper::RangeModel::kUpperBound
                                                           : mapper::RangeModel::kTwoSided;
      }
      mapper::PoseEkfOptions& ekf = run.estimator.ekf;
      if (e.Has("heading")) {
        const std::string heading = e["heading"].String();
        if (heading != "wheels" && heading != "gyro") {
          e["heading"].Fail("must be wheels or gyro, got '" + heading + "'");
        }
        run.estimator.gyro_heading = heading == "gyro";
      }
      if (e.Has("gyro_noise")) ekf.gyro_noise_rad_per_sqrt_s = e["gyro_noise"].NonNegative();
      if (e.Has("wheel_noise")) ekf.wheel_noise_m_per_sqrt_m = e["wheel_noise"].NonNegative();
      if (e.Has("slip_fraction")) ekf.wheel_slip_fraction = e["slip_fraction"].NonNegative();
      if (e.Has("range_stddev")) ekf.range_stddev_m = e["range_stddev"].Positive();
    }
    run.resolution_m = run.preset == "lab" ? 0.01 : 0.05;  // the lab's CELL_SIZE; OctoMap-like 5 cm
    if (m.Has("resolution")) run.resolution_m = m["resolution"].Positive();
  }
  std::map<std::string, int> set_lines;
  if (root.Has("set")) {
    const base::YamlValue set = root["set"];
    if (!set.IsMap()) set.Fail("expected a mapping of override keys to values");
    for (const auto& item : set.node()) {
      // Found by the scenario fuzzer: a key or value that is a list or a mapping.
      if (!item.first.IsScalar() || !item.second.IsScalar()) {
        throw base::InputError(path,
                               (item.first.IsScalar() ? item.second : item.first).Mark().line + 1,
                               "set", "expected KEY: VALUE pairs of plain values");
      }
      const std::string key = item.first.as<std::string>();
      const std::string value = item.second.as<std::string>();
      set_lines[key] = item.first.Mark().line + 1;
      try {
        const Override o = ParseOverride(key + "=" + value);
        if (IsMapperKey(o.key)) {
          ApplyMapperOverride(scenario, o);
        } else {
          run.overrides.push_back(o);
        }
      } catch (const base::InputError& e) {
        throw base::InputError(path, set_lines[key], "set." + key, e.message());
      }
    }
  }
  // Load the world and robot once now, so that a bad name or value in 'set' is reported here,
  // against this file's line.
  try {
    LoadRunSetup(run.world, run.robot, run.overrides, run.seed);
  } catch (const base::InputError& e) {
    if (e.file() == "--set" && set_lines.contains(e.key())) {
      throw base::InputError(path, set_lines[e.key()], "set." + e.key(), e.message());
    }
    if (e.file() == "--world" || e.file() == "--robot") {
      const char* key = e.file() == "--world" ? "world" : "robot";
      throw base::InputError(path, root[key].line(), key, e.message());
    }
    throw;
  }
  return scenario;
}

void ApplyMapperOverride(Scenario& scenario, const Override& o) {
  MappingRunOptions& run = scenario.run;
  const auto fail = [&](const std::string& message) {
    throw base::InputError("--set", 0, o.key, message + ", got '" + o.value + "'");
  };
  if (o.key == "mapper.preset") {
    if (o.value != "default" && o.value != "lab") fail("must be default or lab");
    run.preset = o.value;
    run.resolution_m = run.preset == "lab" ? 0.01 : 0.05;
  } else if (o.key == "mapper.resolution") {
    char* end = nullptr;
    const double value = std::strtod(o.value.c_str(), &end);
    if (end == o.value.c_str() || *end != '\0' || !(value > 0.0) || !std::isfinite(value)) {
      fail("must be a cell size > 0 m");
    }
    run.resolution_m = value;
  } else if (o.key == "mapper.obstacle_side") {
    if (o.value != "before_hit" && o.value != "past_hit") fail("must be before_hit or past_hit");
    run.obstacle_side =
        o.value == "past_hit" ? mapper::ObstacleSide::kPastHit : mapper::ObstacleSide::kBeforeHit;
  } else if (o.key == "mapper.pose_source") {
    const std::optional<MapPoses> source = ParseMapPoses(o.value);
    if (!source) fail("must be " + MapPosesChoices());
    scenario.pose_source = *source;
  } else if (o.key == "mapper.ekf.ranges") {
    if (o.value != "two_sided" && o.value != "upper_bound")
      fail("must be two_sided or upper_bound");
    run.estimator.ekf.ranges =
        o.value == "upper_bound" ? mapper::RangeModel::kUpperBound : mapper::RangeModel::kTwoSided;
  } else if (o.key == "mapper.ekf.heading") {
    if (o.value != "wheels" && o.value != "gyro") fail("must be wheels or gyro");
    run.estimator.gyro_heading = o.value == "gyro";
  } else if (o.key == "mapper.ekf.wheel_noise" || o.key == "mapper.ekf.slip_fraction" ||
             o.key == "mapper.ekf.range_stddev" || o.key == "mapper.ekf.gyro_noise") {
    char* end = nullptr;
    const double value = std::strtod(o.value.c_str(), &end);
    const bool positive = o.key == "mapper.ekf.range_stddev";
    if (end == o.value.c_str() || *end != '\0' || !std::isfinite(value) || value < 0.0 ||
        (positive && value == 0.0)) {
      fail(positive ? "must be a standard deviation > 0 m" : "must be a number >= 0");
    }
    mapper::PoseEkfOptions& ekf = run.estimator.ekf;
    (o.key == "mapper.ekf.wheel_noise"     ? ekf.wheel_noise_m_per_sqrt_m
     : o.key == "mapper.ekf.slip_fraction" ? ekf.wheel_slip_fraction
     : o.key == "mapper.ekf.gyro_noise"    ? ekf.gyro_noise_rad_per_sqrt_s
                                           : ekf.range_stddev_m) = value;
  } else if (o.key == "mapper.integration") {
    const std::optional<mapper::Integration> integration = mapper::ParseIntegration(o.value);
    if (!integration) fail("must be euler, midpoint or exact_arc");
    run.integration = *integration;
  } else {
    throw base::InputError("--set", 0, o.key,
                           "unknown key (allowed here: mapper.preset, mapper.resolution, "
                           "mapper.obstacle_side, mapper.pose_source, mapper.integration, "
                           "mapper.ekf.wheel_noise, mapper.ekf.slip_fraction, "
                           "mapper.ekf.range_stddev, mapper.ekf.ranges, mapper.ekf.heading, "
                           "mapper.ekf.gyro_noise)");
  }
  scenario.mapper_overrides.push_back(o);
}

}  // namespace odolab::tools
