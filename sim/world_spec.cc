#include "sim/world_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "mapper/base/yaml_reader.h"
#include "sim/map_image.h"

namespace odolab::sim {
namespace {

using base::YamlValue;

// odolab worlds fit in 2 km x 2 km around the origin: every coordinate within +-kLimitM, every
// length at most 2 kLimitM. (The lab's worlds are metres across; the limit keeps a typo such as
// 1e7 from asking the ray caster and the truth raster for gigabytes.)
constexpr double kLimitM = 1000.0;

Vec2 ReadPoint(const YamlValue& value) {
  const Vec2 p = value.Point2();
  if (!(std::abs(p.x()) <= kLimitM && std::abs(p.y()) <= kLimitM)) {
    value.Fail("must lie within 1000 m of the origin in x and y (worlds are at most 2 km across)");
  }
  return p;
}

double ReadLength(const YamlValue& value) {
  const double length = value.Positive();
  if (length > 2 * kLimitM) value.Fail("must be at most 2000 m (worlds are at most 2 km across)");
  return length;
}

double ReadRollingResistance(const YamlValue& value) {
  const double c = value.NonNegative();
  if (c > 0.5) value.Fail("must be at most 0.5");
  return c;
}

// A height or width of the floor's relief: non-negative, at most 5 cm (a robot with 33 mm wheels
// climbs nothing higher).
double ReadRelief(const YamlValue& value) {
  const double h = value.NonNegative();
  if (h > 0.05) value.Fail("must be at most 0.05 m");
  return h;
}

// Resource limits, as bad input before anything is built: a polygon or wall of at most
// kMaxPoints points (its self-intersection check is quadratic: 5e7 edge pairs, a tenth of a
// second), at most kMaxObstacles obstacles and kMaxWorldPoints points in all (the lab's worlds
// have tens of obstacles and hundreds of points).
constexpr std::size_t kMaxPoints = 10'000;
constexpr std::size_t kMaxObstacles = 10'000;
constexpr std::size_t kMaxWorldPoints = 100'000;

// The points an obstacle holds (a polygon's or wall's; a circle, box or map image holds none).
std::size_t ObstaclePoints(const Obstacle& obstacle) {
  if (const auto* polygon = std::get_if<PolygonObstacle>(&obstacle.shape)) {
    return polygon->points.size();
  }
  if (const auto* wall = std::get_if<WallObstacle>(&obstacle.shape)) return wall->points.size();
  return 0;
}

Polygon ReadPoints(const YamlValue& value) {
  Polygon points;
  for (const YamlValue& element : value.Elements(kMaxPoints, "points")) {
    points.push_back(ReadPoint(element));
  }
  return points;
}

// Reads a solid simple polygon: at least 3 points, no self-intersection, non-zero area.
Polygon ReadSimplePolygon(const YamlValue& value) {
  Polygon points = ReadPoints(value);
  if (points.size() < 3) {
    value.Fail("a polygon needs at least 3 points, got " + std::to_string(points.size()));
  }
  if (const auto crossing = FindSelfIntersection(points)) {
    if (crossing->first == crossing->second) {
      value.Fail("point " + std::to_string(crossing->first) + " repeats the next point");
    }
    value.Fail("the polygon intersects itself (edges " + std::to_string(crossing->first) + " and " +
               std::to_string(crossing->second) + ")");
  }
  if (SignedArea(points) == 0.0) value.Fail("the polygon has zero area");
  return points;
}

Obstacle ReadObstacle(const YamlValue& value, const std::string& base_dir) {
  if (!value.IsMap()) value.Fail("expected a mapping with a 'type' key");
  if (!value.Has("type")) value.Fail("missing key 'type' (circle, box, polygon, wall, map_image)");
  const std::string type = value["type"].String();
  Obstacle obstacle;
  obstacle.line = value.line();
  if (type == "circle") {
    value.RequireMap({"type", "center", "radius", "label", "approximate"});
    obstacle.shape = CircleObstacle{ReadPoint(value["center"]), ReadLength(value["radius"])};
  } else if (type == "box") {
    value.RequireMap({"type", "center", "size", "yaw", "label", "approximate"});
    BoxObstacle box;
    box.center = ReadPoint(value["center"]);
    const auto size = value["size"].Numbers<2>();
    if (!(size[0] > 0.0 && size[1] > 0.0)) value["size"].Fail("both sizes must be > 0");
    if (!(size[0] <= 2 * kLimitM && size[1] <= 2 * kLimitM)) {
      value["size"].Fail("both sizes must be at most 2000 m (worlds are at most 2 km across)");
    }
    box.size_m = {size[0], size[1]};
    box.yaw_rad = value.DoubleOr("yaw", 0.0);
    obstacle.shape = box;
  } else if (type == "polygon") {
    value.RequireMap({"type", "points", "label", "approximate"});
    obstacle.shape = PolygonObstacle{ReadSimplePolygon(value["points"])};
  } else if (type == "wall") {
    value.RequireMap({"type", "points", "thickness", "closed", "label", "approximate"});
    WallObstacle wall;
    wall.points = ReadPoints(value["points"]);
    if (value.Has("thickness")) wall.thickness_m = ReadLength(value["thickness"]);
    if (value.Has("closed")) wall.closed = value["closed"].Bool();
    const std::size_t needed = wall.closed ? 3 : 2;
    if (wall.points.size() < needed) {
      value["points"].Fail(std::string("a ") + (wall.closed ? "closed" : "open") +
                           " wall needs at least " + std::to_string(needed) + " points");
    }
    for (std::size_t i = 0; i + 1 < wall.points.size(); ++i) {
      if (wall.points[i] == wall.points[i + 1]) {
        value["points"].Fail("point " + std::to_string(i) + " repeats the next point");
      }
    }
    obstacle.shape = wall;
  } else if (type == "map_image") {
    value.RequireMap({"type", "yaml", "label", "approximate"});
    const YamlValue yaml_value = value["yaml"];
    std::filesystem::path path = yaml_value.String();
    if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      yaml_value.Fail("map file '" + path.string() + "' is a folder, not a map_server YAML file");
    }
    if (!std::filesystem::exists(path, ec)) {
      yaml_value.Fail("map file '" + path.string() + "' does not exist");
    }
    MapImageObstacle image;
    image.yaml_path = path.string();
    // Errors inside the map's own files name those files.
    const base::OccupancyValues map = base::ReadMapServer(image.yaml_path);
    const double reach = std::max(std::abs(map.origin.x_m), std::abs(map.origin.y_m)) +
                         std::hypot(map.width, map.height) * map.resolution_m;
    if (!(reach <= kLimitM)) {
      yaml_value.Fail("the map reaches " + std::to_string(reach) +
                      " m from the origin; worlds are at most 2 km across");
    }
    for (const std::int8_t cell : map.data) {
      image.occupied_cells += cell == base::OccupancyValues::kOccupied;
    }
    image.rects = MergeOccupiedCells(map);
    obstacle.shape = std::move(image);
  } else {
    value["type"].Fail("unknown obstacle type '" + type +
                       "' (expected circle, box, polygon, wall or map_image)");
  }
  if (value.Has("label")) obstacle.label = value["label"].String();
  if (value.Has("approximate")) obstacle.approximate = value["approximate"].Bool();
  return obstacle;
}

// A probability in [0, 1).
double ReadDropout(const YamlValue& value) {
  const double p = value.NonNegative();
  if (!(p < 1.0)) value.Fail("must be a probability in [0, 1), got " + std::to_string(p));
  return p;
}

BeaconSystem ReadBeacons(const YamlValue& value) {
  value.RequireMap(
      {"rate", "noise_stddev", "dropout", "nlos_dropout", "nlos_bias", "max_range", "anchors"});
  BeaconSystem beacons;
  BeaconModel& m = beacons.model;
  if (value.Has("rate")) {
    m.rate_hz = value["rate"].Positive();
    // At most one sample per step of the finest step the simulator takes (1 ms).
    if (m.rate_hz > 100.0) value["rate"].Fail("must be at most 100 Hz");
  }
  if (value.Has("noise_stddev")) {
    m.noise_stddev_m = value["noise_stddev"].NonNegative();
    if (m.noise_stddev_m > 10.0) value["noise_stddev"].Fail("must be at most 10 m");
  }
  if (value.Has("dropout")) m.dropout = ReadDropout(value["dropout"]);
  if (value.Has("nlos_dropout")) m.nlos_dropout = ReadDropout(value["nlos_dropout"]);
  if (value.Has("nlos_bias")) {
    m.nlos_bias_m = value["nlos_bias"].NonNegative();
    if (m.nlos_bias_m > 100.0) value["nlos_bias"].Fail("must be at most 100 m");
  }
  if (value.Has("max_range")) m.max_range_m = ReadLength(value["max_range"]);
  constexpr std::size_t kMaxBeacons = 64;
  for (const YamlValue& element : value["anchors"].Elements(kMaxBeacons, "anchors")) {
    element.RequireMap({"id", "position"});
    Beacon beacon;
    beacon.line = element.line();
    beacon.id = element["id"].String();
    if (beacon.id.empty()) element["id"].Fail("must not be empty");
    for (const Beacon& other : beacons.anchors) {
      if (other.id == beacon.id) {
        element["id"].Fail("'" + beacon.id + "' is also the id of the anchor on line " +
                           std::to_string(other.line));
      }
    }
    beacon.position = ReadPoint(element["position"]);
    beacons.anchors.push_back(std::move(beacon));
  }
  if (beacons.anchors.empty()) value["anchors"].Fail("needs at least one anchor");
  return beacons;
}

}  // namespace

WorldSpec WorldSpecFromYaml(const YamlValue& root, const std::string& base_dir) {
  root.RequireMap({"name", "floor", "spawn", "bounds", "obstacles", "surfaces", "beacons"});

  WorldSpec world;
  world.source = root.file();
  world.name = root["name"].String();
  if (root.Has("floor")) {
    const YamlValue floor = root["floor"];
    floor.RequireMap({"mu", "rolling_resistance", "mu_trial_stddev", "mu_spatial_stddev",
                      "mu_spatial_scale", "roughness", "tile_joints", "bumps"});
    world.floor_mu = floor["mu"].Positive();
    if (floor.Has("rolling_resistance")) {
      world.floor_rolling_resistance = ReadRollingResistance(floor["rolling_resistance"]);
    }
    if (floor.Has("roughness")) {
      const YamlValue roughness = floor["roughness"];
      roughness.RequireMap({"stddev", "scale"});
      if (roughness.Has("stddev")) {
        world.relief.roughness_stddev_m = ReadRelief(roughness["stddev"]);
      }
      if (roughness.Has("scale")) {
        world.relief.roughness_scale_m = roughness["scale"].Positive();
        if (world.relief.roughness_scale_m < 0.01) roughness["scale"].Fail("must be >= 0.01 m");
      }
    }
    if (floor.Has("tile_joints")) {
      const YamlValue joints = floor["tile_joints"];
      joints.RequireMap({"spacing", "width", "depth"});
      world.relief.joint_spacing_m = joints["spacing"].NonNegative();
      if (world.relief.joint_spacing_m > 0.0 && world.relief.joint_spacing_m < 0.05) {
        joints["spacing"].Fail("must be 0 (no joints) or at least 0.05 m");
      }
      if (joints.Has("width")) world.relief.joint_width_m = ReadRelief(joints["width"]);
      if (joints.Has("depth")) world.relief.joint_depth_m = ReadRelief(joints["depth"]);
    }
    if (floor.Has("bumps")) {
      for (const YamlValue& element : floor["bumps"].Elements()) {
        element.RequireMap({"from", "to", "height", "width", "label"});
        FloorBump bump;
        bump.line = element.line();
        bump.a = ReadPoint(element["from"]);
        bump.b = ReadPoint(element["to"]);
        if (bump.a == bump.b) element["to"].Fail("must differ from 'from'");
        bump.height_m = ReadRelief(element["height"]);
        bump.width_m = element["width"].Positive();
        if (bump.width_m > 1.0) element["width"].Fail("must be at most 1 m");
        if (element.Has("label")) bump.label = element["label"].String();
        world.relief.bumps.push_back(bump);
      }
    }
    if (floor.Has("mu_trial_stddev"))
      world.mu_trial_stddev = floor["mu_trial_stddev"].NonNegative();
    if (floor.Has("mu_spatial_stddev")) {
      world.mu_spatial_stddev = floor["mu_spatial_stddev"].NonNegative();
    }
    if (floor.Has("mu_spatial_scale"))
      world.mu_spatial_scale_m = floor["mu_spatial_scale"].Positive();
  }
  if (root.Has("spawn")) {
    const auto spawn = root["spawn"].Numbers<3>();
    if (!(std::abs(spawn[0]) <= kLimitM && std::abs(spawn[1]) <= kLimitM)) {
      root["spawn"].Fail("must lie within 1000 m of the origin in x and y");
    }
    world.spawn = {spawn[0], spawn[1], base::WrapAngle(spawn[2])};
    world.spawn_line = root["spawn"].line();
  }
  if (root.Has("bounds")) {
    const YamlValue bounds_value = root["bounds"];
    const auto b = bounds_value.Numbers<4>();
    if (!(b[2] > b[0] && b[3] > b[1])) {
      bounds_value.Fail("expected [xmin, ymin, xmax, ymax] with xmax > xmin and ymax > ymin");
    }
    for (const double v : b) {
      if (!(std::abs(v) <= kLimitM)) {
        bounds_value.Fail("must lie within 1000 m of the origin (worlds are at most 2 km across)");
      }
    }
    Aabb bounds;
    bounds.min = {b[0], b[1]};
    bounds.max = {b[2], b[3]};
    world.bounds = bounds;
  }
  if (root.Has("obstacles")) {
    std::size_t points = 0;
    for (const YamlValue& element : root["obstacles"].Elements(kMaxObstacles, "obstacles")) {
      world.obstacles.push_back(ReadObstacle(element, base_dir));
      points += ObstaclePoints(world.obstacles.back());
      if (points > kMaxWorldPoints) {
        element.Fail("the world's obstacles hold more than " + std::to_string(kMaxWorldPoints) +
                     " points in all");
      }
    }
  }
  if (root.Has("surfaces")) {
    for (const YamlValue& element : root["surfaces"].Elements(kMaxObstacles, "surfaces")) {
      element.RequireMap({"name", "mu", "rolling_resistance", "tile_joints", "polygon"});
      FrictionZone zone;
      zone.name = element["name"].String();
      zone.mu = element["mu"].Positive();
      if (element.Has("rolling_resistance")) {
        zone.rolling_resistance = ReadRollingResistance(element["rolling_resistance"]);
      }
      if (element.Has("tile_joints")) zone.tile_joints = element["tile_joints"].Bool();
      zone.polygon = ReadSimplePolygon(element["polygon"]);
      world.surfaces.push_back(std::move(zone));
    }
  }
  if (root.Has("beacons")) world.beacons = ReadBeacons(root["beacons"]);
  return world;
}

WorldSpec ParseWorldSpec(const std::string& text, const std::string& file_label,
                         const std::string& base_dir) {
  return WorldSpecFromYaml(YamlValue::LoadString(text, file_label), base_dir);
}

WorldSpec LoadWorldSpec(const std::string& path) {
  return WorldSpecFromYaml(YamlValue::LoadFile(path),
                           std::filesystem::path(path).parent_path().string());
}

Surface SurfaceAt(const WorldSpec& world, const Vec2& point) {
  for (auto it = world.surfaces.rbegin(); it != world.surfaces.rend(); ++it) {
    if (PointInPolygon(point, it->polygon))
      return {it->mu, it->rolling_resistance, it->tile_joints};
  }
  return {world.floor_mu, world.floor_rolling_resistance, true};
}

double FrictionAt(const WorldSpec& world, const Vec2& point) { return SurfaceAt(world, point).mu; }

}  // namespace odolab::sim
