#include "tools/cli/calibrate.h"

#include <cstdio>

#include "mapper/base/input_error.h"

namespace odolab::tools {
namespace {

nlohmann::json Interval(const Summary& s) { return {s.ci95_lo, s.ci95_hi}; }

std::string Line(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[256];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

}  // namespace

nlohmann::json RadiusJson(const RadiusResult& result, int trials, std::uint64_t seed) {
  nlohmann::json per_trial = nlohmann::json::array();
  for (const RadiusTrial& t : result.trials) {
    per_trial.push_back({{"trial", t.index},
                         {"seed", t.seed},
                         {"true_displacement_m", t.true_displacement_m},
                         {"tape_m", t.tape_m},
                         {"left_ticks", t.left_ticks},
                         {"right_ticks", t.right_ticks},
                         {"wheel_angle_sum_rad", t.wheel_angle_sum_rad},
                         {"true_heading_change_rad", t.true_heading_change_rad},
                         {"radius_m", t.radius_m}});
  }
  return {{"experiment", "radius"},
          {"trials", trials},
          {"seed", seed},
          {"formula", "r = 2 x_tape / sum(dphi_r + dphi_l)"},
          {"truth", {{"wheel_radius_mean_m", result.truth_mean_radius_m}}},
          {"estimate",
           {{"mean_m", result.estimate.mean},
            {"std_m", result.estimate.stddev},
            {"ci95_m", Interval(result.estimate)}}},
          {"bias_m", result.bias_m},
          {"relative_bias", result.relative_bias},
          {"expected_ticks_per_wheel", result.expected_ticks_per_wheel},
          {"per_trial", per_trial}};
}

nlohmann::json SeparationJson(const SeparationResult& result, int trials, std::uint64_t seed) {
  nlohmann::json per_trial = nlohmann::json::array();
  for (const SeparationTrial& t : result.trials) {
    per_trial.push_back({{"trial", t.index},
                         {"seed", t.seed},
                         {"true_turns", t.true_turns},
                         {"left_ticks", t.left_ticks},
                         {"right_ticks", t.right_ticks},
                         {"half_track_m", t.half_track_m},
                         {"separation_m", t.separation_m}});
  }
  return {
      {"experiment", "separation"},
      {"trials", trials},
      {"seed", seed},
      {"formula", "b = r/2 sum(dphi_r - dphi_l) / (N 2 pi) is the half-track; separation = 2 b"},
      {"radius_used_m", result.radius_used_m},
      {"truth", {{"wheel_separation_m", result.truth_separation_m}}},
      {"estimate",
       {{"mean_m", result.estimate.mean},
        {"std_m", result.estimate.stddev},
        {"ci95_m", Interval(result.estimate)}}},
      {"half_track_estimate_m", result.half_track.mean},
      {"bias_m", result.bias_m},
      {"relative_bias", result.relative_bias},
      {"expected_ticks_per_wheel", result.expected_ticks_per_wheel},
      {"per_trial", per_trial}};
}

nlohmann::json UmbmarkJson(const UmbmarkResult& result, const UmbmarkOptions& options,
                           std::uint64_t seed) {
  nlohmann::json rounds = nlohmann::json::array();
  for (const UmbmarkRound& r : result.rounds) {
    rounds.push_back({{"e_max_syst_m", r.e_max_syst_m},
                      {"cg_cw_m", {r.x_cw, r.y_cw}},
                      {"cg_ccw_m", {r.x_ccw, r.y_ccw}},
                      {"alpha_rad", r.alpha_rad},
                      {"beta_rad", r.beta_rad},
                      {"E_d", r.e_d},
                      {"E_b", r.e_b},
                      {"nominal_used",
                       {{"wheel_radius_left_m", r.used.wheel_radius_left},
                        {"wheel_radius_right_m", r.used.wheel_radius_right},
                        {"wheel_separation_m", r.used.wheel_separation}}}});
  }
  return {{"experiment", "umbmark"},
          {"seed", seed},
          {"side_m", options.side_m},
          {"runs_per_direction", options.runs_per_direction},
          {"iterations", options.iterations},
          {"E_d", result.e_d},
          {"E_b", result.e_b},
          {"corrected",
           {{"wheel_radius_left_m", result.corrected.wheel_radius_left},
            {"wheel_radius_right_m", result.corrected.wheel_radius_right},
            {"wheel_separation_m", result.corrected.wheel_separation}}},
          {"e_max_syst_before_m", result.e_max_syst_before_m},
          {"e_max_syst_after_m", result.e_max_syst_after_m},
          {"improvement_factor", result.improvement_factor},
          {"rounds", rounds}};
}

nlohmann::json RunCalibrate(const CalibrateOptions& options, std::ostream& out, std::ostream& log) {
  if (options.trials < 1 || options.trials > 1000000) {
    throw base::InputError("--trials", 0, "", "must lie in [1, 1000000]");
  }
  const RunSetup setup =
      LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
  nlohmann::json json;
  if (options.experiment == "radius") {
    log << "radius: " << options.trials << " trials of " << options.radius.distance_m << " m on "
        << setup.world.name << "\n";
    const RadiusResult result =
        RunRadiusExperiment(setup.world, setup.robot, options.radius, options.trials, setup.seed,
                            options.jobs, options.cancel);
    json = RadiusJson(result, options.trials, setup.seed);
    if (!options.json) {
      out << "Wheel radius: drive " << options.radius.distance_m
          << " m, r = 2 x / sum(dphi_r + dphi_l), " << options.trials << " trials, seed "
          << setup.seed << "\n\n"
          << "  trial   tape x (m)   left ticks   right ticks   r (mm)\n";
      for (const RadiusTrial& t : result.trials) {
        char row[160];
        std::snprintf(row, sizeof row, "  %5d   %10.5f   %10lld   %11lld   %8.5f\n", t.index,
                      t.tape_m, static_cast<long long>(t.left_ticks),
                      static_cast<long long>(t.right_ticks), 1000.0 * t.radius_m);
        out << row;
      }
      out << "\n"
          << Line("  estimate   %.5f mm +- %.5f mm (std)\n", 1000 * result.estimate.mean,
                  1000 * result.estimate.stddev)
          << Line("  95%% CI     [%.5f, %.5f] mm\n", 1000 * result.estimate.ci95_lo,
                  1000 * result.estimate.ci95_hi)
          << Line("  truth      %.5f mm (mean of the two wheels)\n",
                  1000 * result.truth_mean_radius_m)
          << Line("  bias       %+.5f mm (%+.4f %%)\n", 1000 * result.bias_m,
                  100 * result.relative_bias)
          << Line("  expected ticks per wheel: %.0f\n", result.expected_ticks_per_wheel);
    }
  } else if (options.experiment == "separation") {
    SeparationExperimentOptions separation = options.separation;
    if (options.radius_from_estimate) {
      log << "separation: first a radius experiment for r\n";
      const RadiusResult radius =
          RunRadiusExperiment(setup.world, setup.robot, options.radius, options.trials, setup.seed,
                              options.jobs, options.cancel);
      separation.radius_m = radius.estimate.mean;
    }
    log << "separation: " << options.trials << " trials of " << separation.turns << " turns on "
        << setup.world.name << "\n";
    const SeparationResult result =
        RunSeparationExperiment(setup.world, setup.robot, separation, options.trials, setup.seed,
                                options.jobs, options.cancel);
    json = SeparationJson(result, options.trials, setup.seed);
    if (!options.json) {
      out << "Wheel separation: " << separation.turns << " in-place turns (laser pointer), "
          << options.trials << " trials, seed " << setup.seed << "\n"
          << "  The lab's b = r/2 sum(dphi_r - dphi_l) / (N 2 pi) is the HALF-TRACK; the\n"
          << "  separation is 2b. r = " << 1000 * result.radius_used_m << " mm.\n\n"
          << "  trial   true turns   left ticks   right ticks   b (mm)    2b (mm)\n";
      for (const SeparationTrial& t : result.trials) {
        char row[160];
        std::snprintf(row, sizeof row, "  %5d   %10.5f   %10lld   %11lld   %8.4f  %8.4f\n", t.index,
                      t.true_turns, static_cast<long long>(t.left_ticks),
                      static_cast<long long>(t.right_ticks), 1000 * t.half_track_m,
                      1000 * t.separation_m);
        out << row;
      }
      out << "\n"
          << Line("  separation %.4f mm +- %.4f mm (std); half-track %.4f mm\n",
                  1000 * result.estimate.mean, 1000 * result.estimate.stddev,
                  1000 * result.half_track.mean)
          << Line("  95%% CI     [%.4f, %.4f] mm\n", 1000 * result.estimate.ci95_lo,
                  1000 * result.estimate.ci95_hi)
          << Line("  truth      %.4f mm\n", 1000 * result.truth_separation_m)
          << Line("  bias       %+.4f mm (%+.4f %%)\n", 1000 * result.bias_m,
                  100 * result.relative_bias)
          << Line("  expected ticks per wheel: %.0f\n", result.expected_ticks_per_wheel);
    }
  } else if (options.experiment == "umbmark") {
    log << "umbmark: " << options.umbmark.runs_per_direction << " + "
        << options.umbmark.runs_per_direction << " squares of " << options.umbmark.side_m << " m, "
        << options.umbmark.iterations << " corrections, on " << setup.world.name << "\n";
    const UmbmarkResult result = RunUmbmark(setup.world, setup.robot, options.umbmark, setup.seed,
                                            options.jobs, options.cancel);
    json = UmbmarkJson(result, options.umbmark, setup.seed);
    if (!options.json) {
      out << "UMBmark: " << options.umbmark.side_m << " m squares by odometry, "
          << options.umbmark.runs_per_direction << " clockwise + "
          << options.umbmark.runs_per_direction << " counter-clockwise per round\n\n"
          << "  round   E_max,syst (m)   E_d (this round)   E_b (this round)\n";
      for (std::size_t i = 0; i < result.rounds.size(); ++i) {
        char row[160];
        std::snprintf(row, sizeof row, "  %5zu   %14.5f   %16.6f   %16.6f\n", i,
                      result.rounds[i].e_max_syst_m, result.rounds[i].e_d, result.rounds[i].e_b);
        out << row;
      }
      out << "\n"
          << Line("  E_d = D_R / D_L = %.6f, E_b = b_actual / b_nominal = %.6f\n", result.e_d,
                  result.e_b)
          << Line("  corrected: left r %.6f mm, right r %.6f mm,",
                  1000 * result.corrected.wheel_radius_left,
                  1000 * result.corrected.wheel_radius_right)
          << Line(" separation %.4f mm\n", 1000 * result.corrected.wheel_separation)
          << Line("  E_max,syst %.4f m before, %.5f m after: %.0fx better\n",
                  result.e_max_syst_before_m, result.e_max_syst_after_m, result.improvement_factor);
    }
  } else {
    throw base::InputError(
        "calibrate", 0, "",
        "unknown experiment '" + options.experiment + "' (radius, separation or umbmark)");
  }
  if (options.json) out << json.dump(2) << "\n";
  return json;
}

}  // namespace odolab::tools
