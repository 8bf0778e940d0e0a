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
  Polygon polygon;
};

struct WorldSpec {
  std::string name;
  std::string source;     // the file it came from, for messages
  double floor_mu = 0.8;  // default wheel-floor friction coefficient
  // Seeded variation of every friction coefficient (floor and zones), as relative standard
  // deviations: once per run (trial to trial), and over space on a lattice of the given spacing.
  double mu_trial_stddev = 0.0;
  double mu_spatial_stddev = 0.0;
  double mu_spatial_scale_m = 0.5;
  base::Pose2 spawn;           // default robot base_link pose
  std::optional<Aabb> bounds;  // the extent of the place; computed from the geometry when absent
  std::vector<Obstacle> obstacles;
  std::vector<FrictionZone> surfaces;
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

// Returns the wheel-floor friction coefficient at 'point' (world frame).
double FrictionAt(const WorldSpec& world, const Vec2& point);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_WORLD_SPEC_H_
