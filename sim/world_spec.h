// WorldSpec: a place, parsed from worlds/*.yaml; it never changes during a run (the role of
// MuJoCo's mjModel). The schema is documented in README "World files".
#ifndef ODOLAB_SIM_WORLD_SPEC_H_
#define ODOLAB_SIM_WORLD_SPEC_H_

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/base/yaml_reader.h"
#include "sim/geometry.h"

namespace odolab::sim {

struct CircleObstacle {
  Vec2 center{0.0, 0.0};
  double radius_m = 0.0;
};

struct BoxObstacle {
  Vec2 center{0.0, 0.0};
  Vec2 size_m{0.0, 0.0};  // along the box's own x and y before the yaw
  double yaw_rad = 0.0;
};

// A solid simple polygon (either winding).
struct PolygonObstacle {
  Polygon points;
};

// A polyline of wall segments of the given thickness, centred on the line; each segment is a
// rectangle extended by half the thickness at both ends (square caps) so corners close.
struct WallObstacle {
  Polygon points;
  double thickness_m = 0.1;
  bool closed = false;
};

// A ROS map_server map whose occupied pixels become geometry, merged into rectangles.
struct MapImageObstacle {
  std::string yaml_path;    // resolved path of the map's YAML
  std::vector<Aabb> rects;  // merged occupied pixels, world frame
  int occupied_cells = 0;   // occupied pixels before merging
};

struct Obstacle {
  std::variant<CircleObstacle, BoxObstacle, PolygonObstacle, WallObstacle, MapImageObstacle> shape;
  std::string label;         // optional free text (e.g. the Gazebo element it stands for)
  bool approximate = false;  // true where the true shape is unknown (e.g. a mesh-only model)
  int line = 0;              // line in the world file, for messages
};

// A floor friction zone: inside 'polygon' the wheel-floor friction is 'mu'. Later zones in the
// file take precedence where zones overlap.
struct FrictionZone {
  std::string name;
  double mu = 0.8;
  double rolling_resistance = 0.0;  // added to every rolling contact's own (tyres, ball casters)
  bool tile_joints = false;         // whether the floor's tile joints run through the zone
  Polygon polygon;
};

// A discrete bump on the floor (a threshold, a cable crossing): a raised cosine profile of the
// given height and width across the segment from a to b.
struct FloorBump {
  Vec2 a{0.0, 0.0};
  Vec2 b{0.0, 0.0};
  double height_m = 0.0;
  double width_m = 0.0;
  std::string label;
  int line = 0;
};

// The floor's unevenness as the wheels roll over it (sim/floor_profile.h): random roughness,
// tile joints on a square grid (outside zones without them), and discrete bumps.
struct FloorRelief {
  double roughness_stddev_m = 0.0;  // height
  double roughness_scale_m = 0.1;   // correlation length
  double joint_spacing_m = 0.0;     // 0: no tile joints
  double joint_width_m = 0.004;
  double joint_depth_m = 0.001;
  std::vector<FloorBump> bumps;
};

// Range beacons (UWB indoor positioning): anchors at known positions, each ranged from the
// robot's base_link at 'rate_hz' (sim/beacon_sensor.h). A range is the true distance plus
// Gaussian noise; where a solid blocks the straight line (non-line-of-sight) it is longer by a
// positive bias drawn from an exponential of mean 'nlos_bias_m', and the reading drops out with
// probability 'nlos_dropout' instead of 'dropout'. Beyond 'max_range_m' there is no reading.
struct BeaconModel {
  double rate_hz = 10.0;
  double noise_stddev_m = 0.05;
  double dropout = 0.01;
  double nlos_dropout = 0.1;
  double nlos_bias_m = 0.3;
  double max_range_m = 30.0;
};

struct Beacon {
  std::string id;
  Vec2 position{0.0, 0.0};
  int line = 0;  // in the world file, for messages
};

struct BeaconSystem {
  BeaconModel model;
  std::vector<Beacon> anchors;  // none: the world has no beacons
};

struct WorldSpec {
  std::string name;
  std::string source;                     // the file it came from, for messages
  double floor_mu = 0.8;                  // default wheel-floor friction coefficient
  double floor_rolling_resistance = 0.0;  // the floor's share of every rolling contact's
  // Seeded variation of every friction coefficient (floor and zones), as relative standard
  // deviations: once per run (trial to trial), and over space on a lattice of the given spacing.
  double mu_trial_stddev = 0.0;
  double mu_spatial_stddev = 0.0;
  double mu_spatial_scale_m = 0.5;
  FloorRelief relief;
  base::Pose2 spawn;           // default robot base_link pose
  int spawn_line = 0;          // its line in the file (0: not given there)
  std::optional<Aabb> bounds;  // the extent of the place; computed from the geometry when absent
  std::vector<Obstacle> obstacles;
  std::vector<FrictionZone> surfaces;
  BeaconSystem beacons;
};

// Parses the world file at 'path'. Throws base::InputError naming the file, line and key.
WorldSpec LoadWorldSpec(const std::string& path);

// Parses world YAML from 'text'; messages name 'file_label', and relative map_image paths are
// resolved from 'base_dir'.
WorldSpec ParseWorldSpec(const std::string& text, const std::string& file_label,
                         const std::string& base_dir);

// Reads a world from parsed YAML ('root' names its file); relative map_image paths are resolved
// from 'base_dir'. The loader behind the other two, and behind --set overrides.
WorldSpec WorldSpecFromYaml(const base::YamlValue& root, const std::string& base_dir);

// What the floor is at a point: the zone's (or the default floor's) friction coefficient and
// rolling resistance, and whether tile joints run there.
struct Surface {
  double mu = 0.8;
  double rolling_resistance = 0.0;
  bool tile_joints = true;
};

// Returns the surface at 'point' (world frame): the last zone containing it, else the floor.
Surface SurfaceAt(const WorldSpec& world, const Vec2& point);

// Returns the wheel-floor friction coefficient at 'point' (world frame).
double FrictionAt(const WorldSpec& world, const Vec2& point);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_WORLD_SPEC_H_
