// odolab.Mapper (the mapper library's log-odds grid from Python) and odolab.score.
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "sim/ground_truth_raster.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"
#include "tools/cli/output_set.h"
#include "tools/cli/score_command.h"
#include "tools/lab/resolve.h"
#include "tools/python/py_common.h"

namespace odolab::python {
namespace {

// At most this many cells in a Mapper's grid (400 MB of log-odds).
constexpr double kMaxMapperCells = 1e8;

class PyMapper {
 public:
  PyMapper(const std::string& preset, const std::string& obstacle_side,
           const base::OccupancyValues& extent)
      : preset_(preset),
        inserter_(Options(preset, obstacle_side)),
        grid_(extent.width, extent.height, extent.resolution_m, extent.origin,
              inserter_.options().min_log_odds, inserter_.options().max_log_odds) {}

  void Insert(const PyLaserScan& scan, const base::Pose2& pose,
              const std::optional<base::Pose2>& end) {
    inserter_.Insert(scan.scan, pose, grid_, end ? &*end : nullptr);
  }

  const mapper::OccupancyGrid& grid() const { return grid_; }
  const std::string& preset() const { return preset_; }
  std::int64_t cell_updates() const { return inserter_.cell_updates(); }

 private:
  static mapper::ScanInserterOptions Options(const std::string& preset,
                                             const std::string& obstacle_side) {
    if (preset != "default" && preset != "lab") {
      throw base::InputError("preset", 0, "", "expected 'default' or 'lab', got '" + preset + "'");
    }
    mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Preset(preset);
    if (obstacle_side == "before_hit") {
      options.obstacle_side = mapper::ObstacleSide::kBeforeHit;
    } else if (obstacle_side == "past_hit") {
      options.obstacle_side = mapper::ObstacleSide::kPastHit;
    } else {
      throw base::InputError("obstacle_side", 0, "",
                             "expected 'before_hit' or 'past_hit', got '" + obstacle_side + "'");
    }
    return options;
  }

  std::string preset_;
  mapper::ScanInserter inserter_;
  mapper::OccupancyGrid grid_;
};

// The grid a world's maps share (its ground-truth raster's), as `odolab map` lays it out.
base::OccupancyValues WorldExtent(const std::string& world_name, double resolution_m) {
  const sim::WorldSpec world = sim::LoadWorldSpec(tools::ResolveWorld(world_name, "world"));
  const sim::WorldGeometry geometry = sim::BuildWorldGeometry(world);
  if (const double cells = sim::RasterCellCount(geometry, resolution_m);
      cells > sim::kMaxRasterCells) {
    throw base::InputError("resolution", 0, "",
                           std::to_string(resolution_m) + " m cells make " +
                               std::to_string(static_cast<long long>(cells)) +
                               " cells over this world; at most 25 M");
  }
  base::OccupancyValues extent = sim::RasterValues(
      sim::RasterizeWorld(geometry, resolution_m, {world.spawn.x_m, world.spawn.y_m}));
  extent.data.clear();
  return extent;
}

base::OccupancyValues SizeExtent(double width_m, double height_m, const base::Pose2& origin,
                                 double resolution_m) {
  if (!(width_m > 0.0 && height_m > 0.0) || !std::isfinite(width_m) || !std::isfinite(height_m)) {
    throw base::InputError("size", 0, "", "expected (width_m, height_m), both > 0");
  }
  const double width = std::ceil(width_m / resolution_m - 1e-9);
  const double height = std::ceil(height_m / resolution_m - 1e-9);
  if (width * height > kMaxMapperCells) {
    throw base::InputError("size", 0, "",
                           std::to_string(static_cast<long long>(width * height)) +
                               " cells; at most 100 M (use coarser cells or a smaller map)");
  }
  base::OccupancyValues extent;
  extent.width = static_cast<int>(width);
  extent.height = static_cast<int>(height);
  extent.resolution_m = resolution_m;
  extent.origin = origin;
  return extent;
}

py::array_t<std::int8_t> ValuesArray(const base::OccupancyValues& values) {
  py::array_t<std::int8_t> array(
      {static_cast<py::ssize_t>(values.height), static_cast<py::ssize_t>(values.width)});
  std::copy(values.data.begin(), values.data.end(), array.mutable_data());
  return array;
}

// A map from Python: a Mapper, a map_server YAML path, or an int8 array with its resolution and
// origin.
base::OccupancyValues MapFromPython(const py::handle& map, const py::object& resolution,
                                    const py::object& origin, std::string& name) {
  if (py::isinstance<PyMapper>(map)) {
    name = "Mapper";
    return map.cast<const PyMapper&>().grid().ToValues();
  }
  if (py::isinstance<py::str>(map) || py::hasattr(map, "__fspath__")) {
    name = py::str(py::module_::import("os").attr("fspath")(map)).cast<std::string>();
    return base::ReadMapServer(name);
  }
  name = "values";
  py::array_t<std::int8_t, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<std::int8_t, py::array::c_style | py::array::forcecast>::ensure(map);
  } catch (const py::error_already_set&) {
  }
  if (!array || array.ndim() != 2) {
    throw base::InputError("map", 0, "",
                           "expected a Mapper, a map_server YAML path or a 2-D int8 array");
  }
  if (resolution.is_none()) {
    throw base::InputError("resolution", 0, "", "is required with an array (m per cell)");
  }
  base::OccupancyValues values;
  values.resolution_m = resolution.cast<double>();
  if (!(values.resolution_m > 0.0) || !std::isfinite(values.resolution_m)) {
    throw base::InputError("resolution", 0, "", "must be > 0");
  }
  values.origin = origin.is_none() ? base::Pose2{} : ToPose(origin, "origin");
  values.height = static_cast<int>(array.shape(0));
  values.width = static_cast<int>(array.shape(1));
  values.data.assign(array.data(), array.data() + array.size());
  for (const std::int8_t v : values.data) {
    if (v < -1 || v > 100) {
      throw base::InputError("values", 0, "",
                             "cells hold -1 (unknown) or 0..100, got " + std::to_string(v));
    }
  }
  return values;
}

const char* const kMapperDoc =
    R"(odolab's occupancy-grid mapper: log-odds updates from LaserScans placed at poses.

Mapper(preset="default", resolution=0.05, world=None, size=(20.0, 20.0), origin=None,
obstacle_side="before_hit"). preset "default" is OctoMap's semantics (hit 0.7, miss 0.4, clamped
to [0.12, 0.97], exact ray walk, each cell once per scan, no-returns clear); "lab" is the ROB521
Lab III mapper (+1 / -1 log-odds, skimage.draw.line's Bresenham, the last 3 cells of a beam
occupied). The grid: with world (a name or path), the world's ground-truth grid at this
resolution (as `odolab map` uses); else size (width_m, height_m) with its lower-left corner at
origin (x_m, y_m, yaw_rad; default: centred on the world origin).

values(): numpy int8 (height, width): -1 unknown, else round(100 p); row iy, column ix is the
cell whose lower-left corner is origin + (ix, iy) * resolution, as nav_msgs/OccupancyGrid data
(so row 0 is at the origin, the bottom of a picture).)";

}  // namespace

void BindMapper(py::module_& m) {
  py::class_<PyMapper>(m, "Mapper", kMapperDoc)
      .def(py::init([](const std::string& preset, double resolution, const py::object& world,
                       const py::object& size, const py::object& origin,
                       const std::string& obstacle_side) {
             if (!(resolution > 0.0) || !std::isfinite(resolution)) {
               throw base::InputError("resolution", 0, "", "must be > 0 (m per cell)");
             }
             base::OccupancyValues extent;
             if (!world.is_none()) {
               if (!origin.is_none()) {
                 throw base::InputError("origin", 0, "", "the world sets the grid; give one");
               }
               extent = WorldExtent(py::str(world).cast<std::string>(), resolution);
             } else {
               double w = 20.0, h = 20.0;
               if (!size.is_none()) {
                 if (!py::isinstance<py::sequence>(size) || py::len(size) != 2) {
                   throw base::InputError("size", 0, "", "expected (width_m, height_m)");
                 }
                 w = size[py::int_(0)].cast<double>();
                 h = size[py::int_(1)].cast<double>();
               }
               const base::Pose2 corner = origin.is_none() ? base::Pose2{-0.5 * w, -0.5 * h, 0.0}
                                                           : ToPose(origin, "origin");
               extent = SizeExtent(w, h, corner, resolution);
             }
             return std::make_unique<PyMapper>(preset, obstacle_side, extent);
           }),
           py::arg("preset") = "default", py::arg("resolution") = 0.05,
           py::arg("world") = py::none(), py::arg("size") = py::none(),
           py::arg("origin") = py::none(), py::arg("obstacle_side") = "before_hit")
      .def(
          "insert",
          [](PyMapper& mapper, const PyLaserScan& scan, const py::object& lidar_pose,
             const py::object& lidar_pose_end) {
            const base::Pose2 pose = ToPose(lidar_pose, "lidar_pose");
            std::optional<base::Pose2> end;
            if (!lidar_pose_end.is_none()) end = ToPose(lidar_pose_end, "lidar_pose_end");
            py::gil_scoped_release release;
            mapper.Insert(scan, pose, end);
          },
          py::arg("scan"), py::arg("lidar_pose"), py::arg("lidar_pose_end") = py::none(),
          "Inserts a LaserScan taken from lidar_pose: (x_m, y_m, yaw_rad) of base_scan in the map "
          "frame when beam 0 fired (scan.true_lidar_pose, or your own estimate). With "
          "lidar_pose_end (the pose at the last beam) each beam is placed at the pose "
          "interpolated at its own time (de-skew).")
      .def(
          "values", [](const PyMapper& mapper) { return ValuesArray(mapper.grid().ToValues()); },
          "numpy int8 (height, width): -1 unknown, 0..100 occupancy; row 0 at the origin")
      .def(
          "log_odds",
          [](const PyMapper& mapper) {
            const mapper::OccupancyGrid& grid = mapper.grid();
            py::array_t<float> array(
                {static_cast<py::ssize_t>(grid.height()), static_cast<py::ssize_t>(grid.width())});
            float* out = array.mutable_data();
            for (int iy = 0; iy < grid.height(); ++iy) {
              for (int ix = 0; ix < grid.width(); ++ix) *out++ = grid.log_odds(grid.Index(ix, iy));
            }
            return array;
          },
          "numpy float32 (height, width) log-odds; NaN where no beam has been")
      .def(
          "save",
          [](const PyMapper& mapper, const py::handle& path) {
            std::filesystem::path yaml(
                py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>());
            if (yaml.extension() != ".yaml") yaml += ".yaml";
            const std::string stem = yaml.stem().string();
            const base::OccupancyValues values = mapper.grid().ToValues();
            py::gil_scoped_release release;
            std::filesystem::path dir = yaml.parent_path();
            if (dir.empty()) dir = ".";
            tools::OutputSet files(dir, {stem + ".pgm", stem + ".yaml"}, nullptr, "path");
            files.Write(stem + ".pgm", base::EncodeMapServerPgm(values));
            files.Write(stem + ".yaml", base::MapServerYaml(values, stem + ".pgm"));
            files.Commit();
            return yaml.string();
          },
          py::arg("path"),
          "Writes the map as map_server does (map_saver -f PATH): PATH.pgm and PATH.yaml (trinary, "
          "occupied_thresh 0.65, free_thresh 0.196). Returns the YAML's path.")
      .def_property_readonly(
          "resolution", [](const PyMapper& mapper) { return mapper.grid().resolution_m(); },
          "m per cell")
      .def_property_readonly(
          "origin", [](const PyMapper& mapper) { return FromPose(mapper.grid().origin()); },
          "(x_m, y_m, yaw_rad) of cell (0, 0)'s lower-left corner in the map frame")
      .def_property_readonly(
          "shape",
          [](const PyMapper& mapper) {
            return py::make_tuple(mapper.grid().height(), mapper.grid().width());
          },
          "(height, width) in cells, as values() has it")
      .def_property_readonly("preset", &PyMapper::preset)
      .def_property_readonly("cell_updates", &PyMapper::cell_updates,
                             "cell updates made so far (hits and misses)")
      .def("__repr__", [](const PyMapper& mapper) {
        std::ostringstream text;
        text << "<odolab.Mapper " << mapper.preset() << ", " << mapper.grid().width() << " x "
             << mapper.grid().height() << " cells of " << mapper.grid().resolution_m() << " m>";
        return text.str();
      });

  m.def(
      "score",
      [](const py::object& map, const std::string& world, bool align, const py::object& resolution,
         const py::object& origin) {
        std::string name;
        const base::OccupancyValues values = MapFromPython(map, resolution, origin, name);
        return JsonToPython(RunInterruptible([&](const tools::CancelToken*) {
          std::ostringstream log;
          return tools::ScoreMap(values, name, world, align, log);
        }));
      },
      py::arg("map"), py::arg("world"), py::arg("align") = false,
      py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
      R"(Scores a map against a world's ground truth, as `odolab score --json`; returns a dict.

map: a Mapper, a map_server YAML path (a student's map_saver output), or a numpy int8 array
(height, width) of -1 / 0..100 with resolution (m) and origin (x_m, y_m, yaw_rad of cell (0, 0)'s
lower-left corner; default (0, 0, 0)). world: a name or path. align: first fit the rigid
transform from the map to the truth. Keys: occupied, occupied_tol1 ({precision, recall, f1,
iou}), coverage, free_accuracy, chamfer_m, alignment, overlap_cells, resolution_m, world, map.)");
}

}  // namespace odolab::python
