#include "tools/cli/drive.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "tools/cli/metrics_json.h"
#include "tools/cli/run_config.h"
#include "tools/cli/scan_json.h"

namespace odolab::tools {
namespace {

void WritePoseRow(std::string& out, double t, const base::Pose2& pose) {
  char row[128];
  std::snprintf(row, sizeof row, "%.6f,%.9f,%.9f,%.9f\n", t, pose.x_m, pose.y_m, pose.yaw_rad);
  out += row;
}

// One row per anchor per sample: the range (empty: no reading) and, as truth.csv is, the truth
// the robot never has: the true range and whether the line of sight was clear.
std::string BeaconsCsv(const DriveRecord& record) {
  std::string out = "t_s,anchor,range_m,true_range_m,line_of_sight\n";
  const std::vector<sim::Beacon>& anchors = record.setup.world.beacons.anchors;
  for (const sim::BeaconRanges& ranges : record.beacons) {
    for (const sim::BeaconReading& r : ranges.readings) {
      char range[32] = "";
      if (r.valid) std::snprintf(range, sizeof range, "%.6f", r.range_m);
      char row[160];
      std::snprintf(row, sizeof row, "%.6f,%s,%s,%.6f,%d\n", ranges.stamp_s,
                    anchors[r.anchor].id.c_str(), range, r.true_range_m, r.line_of_sight ? 1 : 0);
      out += row;
    }
  }
  return out;
}

}  // namespace

const std::vector<std::string>& DriveFileNames() {
  // beacons.csv only for a world with range beacons (an earlier run's is removed).
  static const std::vector<std::string> names = {"encoders.csv", "gyro.csv",    "truth.csv",
                                                 "odometry.csv", "scans.jsonl", "beacons.csv",
                                                 "summary.json"};
  return names;
}

nlohmann::json DriveSummaryJson(const DriveRecord& record) {
  const RunSetup& setup = record.setup;
  const RunResult& result = record.result;
  return {
      {"world", setup.world.name},
      {"robot", setup.robot.name},
      {"seed", setup.seed},
      {"dt_s", record.dt_s},
      {"completed", result.completed},
      {"duration_s", result.duration_s},
      {"start_truth", PoseJson(result.start_truth)},
      {"end_truth", PoseJson(result.end_truth)},
      {"end_odometry", PoseJson(result.end_odometry)},
      {"left_ticks", result.left_ticks},
      {"right_ticks", result.right_ticks},
      {"scans", static_cast<std::int64_t>(record.scans.size())},
      {"lidar_mount", PoseJson(setup.robot.lidar.mount)},  // base_scan in base_link
      {"contact_steps", record.contact_steps},
      {"incidents", IncidentsJson(result.incidents)},
      {"config",
       RunConfigJson(setup.world, setup.robot, record.overrides, setup.seed, record.dt_s)},
  };
}

std::vector<std::pair<std::string, std::string>> DriveFiles(const DriveRecord& record) {
  std::string encoders = "t_s,left_ticks,right_ticks\n";
  for (const base::EncoderSample& sample : record.encoders) {
    char row[96];
    std::snprintf(row, sizeof row, "%.6f,%d,%d\n", sample.stamp_s, sample.left_ticks,
                  sample.right_ticks);
    encoders += row;
  }
  // The gyro's rate and, as truth.csv is, the true mean rate over the sample's period.
  std::string gyro = "t_s,yaw_rate_radps,true_yaw_rate_radps\n";
  for (const sim::GyroReading& g : record.gyro) {
    char row[96];
    std::snprintf(row, sizeof row, "%.6f,%.9f,%.9f\n", g.sample.stamp_s, g.sample.yaw_rate_radps,
                  g.true_yaw_rate_radps);
    gyro += row;
  }
  std::string truth = "t_s,x_m,y_m,yaw_rad\n";
  for (const sim::TruthSample& sample : record.truth) {
    WritePoseRow(truth, sample.stamp_s, sample.pose);
  }
  std::string odometry = "t_s,x_m,y_m,yaw_rad\n";
  for (const OdometrySample& sample : record.odometry) {
    WritePoseRow(odometry, sample.stamp_s, sample.pose);
  }
  std::string scans;
  for (const RecordedScan& scan : record.scans) {
    nlohmann::json line = ScanToJson(scan.scan, scan.true_lidar_pose);
    line["true_base_pose"] = PoseJson(scan.true_base_pose);
    scans += line.dump();
    scans += '\n';
  }
  std::vector<std::pair<std::string, std::string>> files = {{"encoders.csv", std::move(encoders)},
                                                            {"gyro.csv", std::move(gyro)},
                                                            {"truth.csv", std::move(truth)},
                                                            {"odometry.csv", std::move(odometry)},
                                                            {"scans.jsonl", std::move(scans)}};
  if (!record.setup.world.beacons.anchors.empty()) {
    files.emplace_back("beacons.csv", BeaconsCsv(record));
  }
  files.emplace_back("summary.json", DriveSummaryJson(record).dump(2) + "\n");
  return files;
}

void RunDrive(const DriveOptions& options, std::ostream& log) {
  const std::filesystem::path out(options.out_dir);
  std::unique_ptr<OutputSet> files;
  const DriveRecord record = RecordDrive(
      options, [&] { files = std::make_unique<OutputSet>(out, DriveFileNames(), options.cancel); });
  for (const auto& [name, contents] : DriveFiles(record)) files->Write(name, contents);
  files->Commit();
  const RunResult& result = record.result;
  char line[256];
  std::snprintf(line, sizeof line,
                "drove %.1f s%s: true end (%.3f, %.3f, %.3f), odometry end (%.3f, %.3f, %.3f), "
                "%zu scans\n",
                result.duration_s,
                result.completed         ? ""
                : result.incidents.stuck ? " (stuck)"
                                         : " (--max-duration reached)",
                result.end_truth.x_m, result.end_truth.y_m, result.end_truth.yaw_rad,
                result.end_odometry.x_m, result.end_odometry.y_m, result.end_odometry.yaw_rad,
                record.scans.size());
  log << line << "wrote " << out.string()
      << "/{encoders.csv,gyro.csv,truth.csv,odometry.csv,scans.jsonl,"
      << (record.setup.world.beacons.anchors.empty() ? "" : "beacons.csv,") << "summary.json}\n";
  if (!result.incidents.clean()) log << "warning: " << DescribeIncidents(result.incidents) << "\n";
  if (result.incidents.stuck) {
    throw std::runtime_error("drive: the robot got stuck; " + out.string() +
                             " holds the record up to then");
  }
}

}  // namespace odolab::tools
