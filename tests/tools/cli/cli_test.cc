// Tests for tools/cli/main.cc: the CLI as a user runs it (exit codes, JSON, files).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "tests/temp_files.h"
#include "tools/bench/bench.h"

namespace {

struct CliRun {
  int status = -1;
  std::string out;
};

// Runs odolab with 'args'; captures stdout, and stderr too unless 'stdout_only'.
CliRun Odolab(const std::string& args, bool stdout_only = false) {
  const std::string command =
      std::string(ODOLAB_TEST_BINARY) + " " + args + (stdout_only ? " 2>/dev/null" : " 2>&1");
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// Only stdout, for JSON.
CliRun OdolabStdout(const std::string& args) { return Odolab(args, /*stdout_only=*/true); }

TEST(CliTest, ScanJsonHasTheDocumentedShape) {
  const CliRun run = OdolabStdout("scan --world turtlebot3_world --pose 0.5,0,0 --no-noise --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json scan = nlohmann::json::parse(run.out);
  for (const char* key : {"true_lidar_pose", "frame_id", "angle_min", "angle_increment",
                          "range_min", "range_max", "time_increment", "ranges"}) {
    EXPECT_TRUE(scan.contains(key)) << key;
  }
  // origin is the LiDAR's pose: 0.064 m behind base_link.
  EXPECT_NEAR(scan["true_lidar_pose"][0].get<double>(), 0.436, 1e-12);
  EXPECT_EQ(scan["ranges"].size(), 360u);
  // Beam 0 meets pillar (1.1, 0) r 0.15 at x = 0.95: 0.514 m from the sensor.
  EXPECT_NEAR(scan["ranges"][0].get<double>(), 0.514, 1e-6);
  EXPECT_NEAR(scan["angle_increment"].get<double>(), M_PI / 180.0, 1e-15);
}

TEST(CliTest, NoReturnIsNullInJson) {
  // In the empty world no beam returns: all 360 are no-returns, null in JSON (+inf) or 0.0.
  const CliRun run = OdolabStdout("scan --world empty --pose 0,0,0 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json scan = nlohmann::json::parse(run.out);
  ASSERT_EQ(scan["ranges"].size(), 360u);
  for (const auto& range : scan["ranges"]) EXPECT_TRUE(range.is_null());
  const CliRun zero = OdolabStdout("scan --world empty --pose 0,0,0 --json --no-return zero");
  ASSERT_EQ(zero.status, 0) << zero.out;
  const nlohmann::json zero_scan = nlohmann::json::parse(zero.out);
  ASSERT_EQ(zero_scan["ranges"].size(), 360u);
  for (const auto& range : zero_scan["ranges"]) EXPECT_EQ(range, 0.0);
  // Where beams do return (turtlebot3_world), only the no-returns are null.
  const CliRun world = OdolabStdout("scan --world turtlebot3_world --pose 0.5,0,0 --json");
  ASSERT_EQ(world.status, 0) << world.out;
  const nlohmann::json world_scan = nlohmann::json::parse(world.out);
  int numbers = 0;
  for (const auto& range : world_scan["ranges"]) numbers += range.is_number();
  EXPECT_GT(numbers, 300);
}

TEST(CliTest, NoisyScansRepeatForTheSameSeed) {
  const CliRun a = OdolabStdout("scan --world turtlebot3_house --pose -3,1,0.3 --seed 5 --json");
  const CliRun b = OdolabStdout("scan --world turtlebot3_house --pose -3,1,0.3 --seed 5 --json");
  const CliRun c = OdolabStdout("scan --world turtlebot3_house --pose -3,1,0.3 --seed 6 --json");
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST(CliTest, BadInputExitsWithStatus2AndOneClearMessage) {
  const struct {
    std::string args;
    std::string expected;
  } cases[] = {
      {"scan --world nowhere --pose 0,0,0 --json", "--world: no world named 'nowhere'"},
      {"scan --world empty --pose 0,0 --json", "--pose: expected X,Y,YAW"},
      {"scan --world empty --pose a,b,c --json", "--pose: expected X,Y,YAW"},
      {"scan --world empty --pose 0,0,nan --json", "--pose"},
      {"scan --world empty --pose 0,0,0 --robot wheelbarrow", "--robot: no robot named"},
      {"scan --world empty --pose 0,0,0 --no-return maybe", "--no-return"},
      {"scan --pose 0,0,0", "--world is required"},
      {"render --world empty --out x.png --pixels-per-m -3", "--pixels-per-m"},
      {"scan --world empty --pose 0,0,0 --set lidar.noise=loud", "--set: lidar.noise: must be"},
      {"scan --world empty --pose 0,0,0 --set floor.muu=1", "--set: floor.muu: unknown key"},
      {"scan --world empty --pose 0,0,0 --set nokey", "--set: expected KEY=VALUE"},
      {"drive --world empty --script /nonexistent.yaml --out /tmp/x", "/nonexistent.yaml"},
      {"drive --world empty --script x.yaml --out /tmp/x --dt 0.5", "--dt"},
      {"frobnicate", "frobnicate"},
  };
  for (const auto& c : cases) {
    const CliRun run = Odolab(c.args);
    EXPECT_EQ(run.status, 2) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.expected), std::string::npos) << c.args << "\n" << run.out;
    EXPECT_EQ(run.out.find("terminate"), std::string::npos) << run.out;
  }
}

TEST(CliTest, BadWorldFileNamesFileLineAndKey) {
  const auto dir = odolab::testing::FreshDir();
  const std::string path = odolab::testing::WriteFile(
      dir / "typo.yaml", "name: t\nobstacles:\n  - {type: circle, center: [0, 0], radus: 1}\n");
  const std::string out = (dir / "x.png").string();
  const CliRun run = Odolab("render --world " + path + " --out " + out);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find(path + ":3: obstacles[0].radus: unknown key"), std::string::npos)
      << run.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliTest, DriveWithABadScriptNamesTheLineAndWritesNothing) {
  const auto dir = odolab::testing::FreshDir();
  const std::string script = odolab::testing::WriteFile(
      dir / "s.yaml", "steps:\n  - {straight_m: 1.0}\n  - {rotate_turns: 1, stop_by: feel}\n");
  const CliRun run =
      Odolab("drive --world empty --script " + script + " --out " + (dir / "out").string());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find(script + ":3: steps[1].stop_by: must be time, odometry or truth"),
            std::string::npos)
      << run.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "encoders.csv"));
}

TEST(CliTest, DriveWritesItsFiles) {
  const auto dir = odolab::testing::FreshDir();
  const std::string script =
      odolab::testing::WriteFile(dir / "s.yaml", "steps:\n  - {straight_m: 0.3, speed_mps: 0.2}\n");
  const CliRun run = Odolab("drive --world calibration_hall --script " + script + " --out " +
                            (dir / "out").string() + " --set floor.mu=0.5 --seed 2");
  ASSERT_EQ(run.status, 0) << run.out;
  for (const char* name :
       {"encoders.csv", "truth.csv", "odometry.csv", "scans.jsonl", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / name)) << name;
  }
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["seed"], 2);
  EXPECT_NEAR(summary["end_odometry"][0].get<double>() - summary["start_truth"][0].get<double>(),
              0.3, 0.005);
}

TEST(CliTest, CalibrateJsonHasTheContractedKeys) {
  const CliRun radius = OdolabStdout("calibrate radius --trials 2 --json --jobs 2");
  ASSERT_EQ(radius.status, 0) << radius.out;
  const nlohmann::json r = nlohmann::json::parse(radius.out);
  EXPECT_EQ(r["experiment"], "radius");
  EXPECT_EQ(r["trials"], 2);
  EXPECT_EQ(r["seed"], 1);
  EXPECT_DOUBLE_EQ(r["truth"]["wheel_radius_mean_m"].get<double>(), 0.033);
  for (const char* key : {"mean_m", "std_m", "ci95_m"})
    EXPECT_TRUE(r["estimate"].contains(key)) << key;
  EXPECT_EQ(r["estimate"]["ci95_m"].size(), 2u);
  for (const char* key : {"bias_m", "relative_bias", "expected_ticks_per_wheel", "per_trial"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_EQ(r["per_trial"].size(), 2u);
  const CliRun separation = OdolabStdout("calibrate separation --trials 1 --json");
  ASSERT_EQ(separation.status, 0) << separation.out;
  const nlohmann::json s = nlohmann::json::parse(separation.out);
  EXPECT_DOUBLE_EQ(s["truth"]["wheel_separation_m"].get<double>(), 0.287);
  EXPECT_NEAR(s["half_track_estimate_m"].get<double>(), s["estimate"]["mean_m"].get<double>() / 2,
              1e-12);
  EXPECT_NEAR(s["expected_ticks_per_wheel"].get<double>(), 178114.0, 0.5);
  const CliRun umbmark = OdolabStdout("calibrate umbmark --iterations 1 --json");
  ASSERT_EQ(umbmark.status, 0) << umbmark.out;
  const nlohmann::json u = nlohmann::json::parse(umbmark.out);
  for (const char* key : {"experiment", "E_d", "E_b", "e_max_syst_before_m", "e_max_syst_after_m",
                          "improvement_factor"}) {
    EXPECT_TRUE(u.contains(key)) << key;
  }
  EXPECT_EQ(Odolab("calibrate wheelbase").status, 2);
  EXPECT_EQ(Odolab("calibrate radius --trials 0").status, 2);
  EXPECT_EQ(Odolab("calibrate radius --set robot.wheel_radius_left=-1").status, 2);
}

TEST(CliTest, RenderWritesDecodablePictures) {
  const auto dir = odolab::testing::FreshDir();
  const std::string world = (dir / "world.png").string();
  const std::string truth = (dir / "truth.png").string();
  ASSERT_EQ(Odolab("render --world turtlebot3_world --out " + world + " --scan").status, 0);
  ASSERT_EQ(Odolab("render --world turtlebot3_world --out " + truth + " --truth 0.05").status, 0);
  const cv::Mat picture = cv::imread(world);
  ASSERT_FALSE(picture.empty());
  EXPECT_GT(picture.cols, 500);
  const cv::Mat raster = cv::imread(truth, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(raster.empty());
  EXPECT_EQ(raster.cols, 170);  // bounds [-3.5, 5.0] at 0.05 m
  EXPECT_EQ(raster.rows, 140);  // bounds [-3.5, 3.5]
  // The spawn cell (0.5, 0) is free (254); row 0 is the top (y = 3.5).
  EXPECT_EQ(raster.at<std::uint8_t>(70, 80), 254);
  // Pillar (0, 0) covers its cell: column 70, row 70 - 1.
  EXPECT_EQ(raster.at<std::uint8_t>(69, 70), 0);
  // Beyond the outer wall, in the corner: outside (205).
  EXPECT_EQ(raster.at<std::uint8_t>(2, 2), 205);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "left a temporary file";
  }
}

TEST(CliTest, Render3dAndMapRender3dWriteThePerspectiveView) {
  const auto dir = odolab::testing::FreshDir();
  const std::string view = (dir / "view.png").string();
  const CliRun run = Odolab("render --world turtlebot3_house --3d --scan --out " + view);
  ASSERT_EQ(run.status, 0) << run.out;
  const cv::Mat picture = cv::imread(view);
  ASSERT_FALSE(picture.empty());
  EXPECT_EQ(picture.size(), cv::Size(1280, 800));
  // The LiDAR's beams are drawn: some pixels are clearly red.
  cv::Mat channels[3];
  cv::split(picture, channels);
  cv::Mat red = channels[2] > channels[1] + 60;
  EXPECT_GT(cv::countNonZero(red), 500);
  const CliRun map =
      Odolab("map --quiet --render-3d --scenario tour --out " + (dir / "m").string());
  ASSERT_EQ(map.status, 0) << map.out;
  EXPECT_EQ(cv::imread((dir / "m" / "view.png").string()).size(), cv::Size(1280, 800));
}

TEST(CliTest, DemoWritesItsPicturesAndSummary) {
  const auto dir = odolab::testing::FreshDir();
  const CliRun run = Odolab("demo --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.out;
  for (const char* name : {"world.png", "scan.png"}) {
    EXPECT_FALSE(cv::imread((dir / name).string()).empty()) << name;
  }
  const nlohmann::json scan = nlohmann::json::parse(std::ifstream(dir / "scan.json"));
  EXPECT_EQ(scan["ranges"].size(), 360u);
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.md"));
  for (const char* name :
       {"ground_truth.png", "map_true_poses.png", "map_odometry.png", "map_odometry_slippery.png",
        "map_ekf_slippery.png", "map_scan_matching_slippery.png",
        "map_ekf_scan_matching_slippery.png"}) {
    EXPECT_FALSE(cv::imread((dir / name).string()).empty()) << name;
  }
  const nlohmann::json calibration = nlohmann::json::parse(std::ifstream(dir / "calibration.json"));
  EXPECT_LT(calibration["radius_on_ice"]["relative_bias"].get<double>(),
            calibration["radius"]["relative_bias"].get<double>());
  const nlohmann::json maps = nlohmann::json::parse(std::ifstream(dir / "maps.json"));
  EXPECT_GE(maps["tile"]["truth_poses"]["occupied_tol1"]["f1"].get<double>(), 0.9);
  // The slippery floor's drift, corrected by the scan matcher (as `map --pose-source all`).
  const nlohmann::json& corrected = maps["slippery_mu_0.1"]["corrected_poses"];
  EXPECT_EQ(corrected.size(), 3u);
  EXPECT_GE(corrected["scan_matching"]["occupied_tol1"]["f1"].get<double>(), 0.9);
  EXPECT_LT(maps["slippery_mu_0.1"]["odometry_poses"]["occupied_tol1"]["f1"].get<double>(), 0.3);
  std::ifstream summary(dir / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(summary)), {});
  EXPECT_NE(text.find("| ekf+scan_matching | 0.9"), std::string::npos) << text;
}

TEST(CliTest, MapQuietPrintsNothingButStillWritesAndFails) {
  const auto dir = odolab::testing::FreshDir();
  const CliRun loud = Odolab("map --scenario tour --out " + (dir / "loud").string());
  ASSERT_EQ(loud.status, 0) << loud.out;
  EXPECT_NE(loud.out.find("mapped "), std::string::npos) << loud.out;
  EXPECT_EQ(loud.out.find('\r'), std::string::npos);  // no progress redraws off a terminal
  const CliRun quiet = Odolab("map --quiet --scenario tour --out " + (dir / "quiet").string());
  ASSERT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_EQ(quiet.out, "");
  EXPECT_FALSE(cv::imread((dir / "quiet" / "compare.png").string()).empty());
  // Errors still reach stderr.
  const CliRun bad =
      Odolab("map --quiet --scenario tour --set lidar.noise=loud --out " + (dir / "bad").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("lidar.noise"), std::string::npos) << bad.out;
}

}  // namespace

namespace {

// Starts odolab with 'args' (stderr to 'log'), waits until 'log' shows 'marker' (the run has
// begun, past the signal handler's installation), lets it work 'work_ms', sends SIGINT and
// returns the exit status (-1 if it did not stop within a minute: then it is killed).
int InterruptOdolab(const std::vector<std::string>& args, const std::filesystem::path& log,
                    const std::string& marker, int work_ms) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(ODOLAB_TEST_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(ODOLAB_TEST_BINARY, argv.data());
    ::_exit(127);
  }
  const auto wait_for = [&](int timeout_ms, const std::function<bool()>& done) {
    for (int waited = 0; waited < timeout_ms; waited += 10) {
      if (done()) return true;
      ::usleep(10000);
    }
    return done();
  };
  int status = 0;
  const auto exited = [&] { return ::waitpid(pid, &status, WNOHANG) == pid; };
  bool gone = false;
  if (!wait_for(60000, [&] {
        gone = gone || exited();
        return gone || odolab::testing::ReadAll(log).find(marker) != std::string::npos;
      })) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return -1;
  }
  if (gone) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  ::usleep(work_ms * 1000);
  ::kill(pid, SIGINT);
  if (!wait_for(60000, exited)) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every regular file under 'dir' (none if it does not exist).
std::vector<std::string> FilesUnder(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  if (!std::filesystem::exists(dir)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path().string());
  }
  return files;
}

TEST(CliTest, AnInterruptedMappingRunSaysWhereItStoppedAndLeavesNoFile) {
  const auto dir = odolab::testing::FreshDir();
  // Twenty laps of the lanes: about two minutes of work, far more than the test waits.
  std::string path = "path: [";
  for (int lap = 0; lap < 20; ++lap) {
    path +=
        std::string(lap ? ", " : "") + "[0.55, 0.55], [-0.55, 0.55], [-0.55, -0.55], [0.55, -0.55]";
  }
  const std::string scenario = odolab::testing::WriteFile(
      dir / "long.yaml", "world: turtlebot3_world\n" + path + "]\ncontroller: {steer_by: truth}\n");
  const auto out = dir / "out";
  const int status = InterruptOdolab(
      {"map", "--scenario", scenario, "--out", out.string(), "--video", "--render-3d"},
      dir / "log.txt", "mapping ", 300);
  const std::string log = odolab::testing::ReadAll(dir / "log.txt");
  EXPECT_EQ(status, 130) << log;
  EXPECT_NE(log.find("odolab: interrupted at simulated t = "), std::string::npos) << log;
  EXPECT_NE(log.find(" scans; no partial file is left"), std::string::npos) << log;
  EXPECT_EQ(FilesUnder(out), std::vector<std::string>{});  // not even the video's temporary
}

TEST(CliTest, AnInterruptedSweepCountsItsTrialsAndLeavesNoFile) {
  const auto dir = odolab::testing::FreshDir();
  const auto out = dir / "out";
  const int status =
      InterruptOdolab({"sweep", "--experiment", "radius", "--vary", "floor.mu=0.5,0.8", "--trials",
                       "100000", "--out", out.string()},
                      dir / "log.txt", "radius sweep", 300);
  const std::string log = odolab::testing::ReadAll(dir / "log.txt");
  EXPECT_EQ(status, 130) << log;
  EXPECT_NE(log.find("odolab: interrupted after "), std::string::npos) << log;
  EXPECT_NE(log.find(" of 200000 trials"), std::string::npos) << log;
  EXPECT_EQ(FilesUnder(out), std::vector<std::string>{});
}

}  // namespace

namespace {

TEST(CliTest, BenchPrintsEveryFigureAsJson) {
  const CliRun run = OdolabStdout("bench --scale 0.02 --repetitions 1 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json bench = nlohmann::json::parse(run.out);
  for (const char* key :
       {"lidar_rays_per_s", "box2d_rays_per_s", "lidar_beam_rays_per_s",
        "lidar_traversal_rays_per_s", "sim_real_time_factor", "mapper_scans_per_s",
        "mapper_lab_scans_per_s", "mapper_cells_per_s", "mapper_visits_per_s",
        "marking_walk_visits_per_s", "raster_pass_cells_per_s", "calibration_trials_per_s",
        "sweep_core_hours_per_million_trials"}) {
    ASSERT_TRUE(bench.contains(key)) << key;
    EXPECT_GT(bench[key].get<double>(), 0.0) << key;
  }
  ASSERT_TRUE(bench.contains("octomap_scans_per_s"));
  EXPECT_EQ(bench["octomap_scans_per_s"].is_null(), !odolab::tools::HaveOctomap());
  // Each scan visits tens of cells per beam: cells/s far above scans/s.
  EXPECT_GT(bench["mapper_cells_per_s"].get<double>(),
            1000.0 * bench["mapper_scans_per_s"].get<double>());
  // Once per scan, a cell is visited by many beams but updated once.
  EXPECT_GE(bench["mapper_visits_per_s"].get<double>(), bench["mapper_cells_per_s"].get<double>());
  // 10^6 trials' core-hours from the trial rate on its threads.
  EXPECT_NEAR(bench["sweep_core_hours_per_million_trials"].get<double>(),
              1e6 * bench["calibration_threads"].get<double>() /
                  bench["calibration_trials_per_s"].get<double>() / 3600.0,
              1e-9);
  EXPECT_NE(bench["machine"].get<std::string>().find("cores"), std::string::npos);
  // The sparse run's grid: every page touched holds exactly the plain arrays of its tiles
  // (log-odds and stamps of every cell of the 32 x 32 tiles that cover it, each a page); on
  // first touch it holds at least the observed cells' own bytes and less than the plain arrays.
  const double side_cells = 32.0 * std::ceil(bench["sparse_run_side_m"].get<double>() / 0.05 / 32);
  const double plain = 8.0 * side_cells * side_cells;
  const double dense = bench["sparse_run_dense_bytes"].get<double>();
  EXPECT_GE(dense, plain);
  EXPECT_LE(dense, plain + 2 * 4096.0);
  const double lazy = bench["sparse_run_resident_bytes"].get<double>();
  EXPECT_GE(lazy, bench["sparse_run_observed_bytes"].get<double>());
  EXPECT_GT(bench["sparse_run_observed_bytes"].get<double>(), 0.0);
  EXPECT_LT(lazy, 0.9 * dense);
  const CliRun table = OdolabStdout("bench --scale 0.02 --repetitions 1");
  ASSERT_EQ(table.status, 0);
  EXPECT_NE(table.out.find("| LiDAR rays/s"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("| mapper grid memory, a sparse run 500 m on a side"), std::string::npos)
      << table.out;
  EXPECT_NE(table.out.find(bench["machine"].get<std::string>()), std::string::npos) << table.out;
}

}  // namespace
