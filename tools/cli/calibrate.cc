#include "tools/cli/calibrate.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "sim/error_sources.h"
#include "tools/cli/metrics_json.h"
#include "tools/cli/run_config.h"

namespace odolab::tools {
namespace {

nlohmann::json Interval(const Summary& s) { return {s.ci95_lo, s.ci95_hi}; }

std::string Line(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[256];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

// The breakdown as a table: each source's standard deviation and share of the variance.
void PrintBreakdown(const VarianceBreakdown& b, double unit, const char* unit_name,
                    std::ostream& out) {
  out << "\n  variance by error source (" << b.trials << " trials per run, each source alone on):\n"
      << "  source            std (" << unit_name << ")      share   off with\n";
  for (const SourceVariance& v : b.sources) {
    char row[200];
    std::snprintf(row, sizeof row, "  %-16s  %12.6f   %6.1f %%   %s\n", v.name.c_str(),
                  unit * std::sqrt(v.variance), 100.0 * v.share, v.key.c_str());
    out << row;
  }
  out << Line("  all on            %12.6f   (the sources alone sum to %.6f)\n",
              unit * std::sqrt(b.total_variance), unit * std::sqrt(b.sum_of_sources));
}

// What a run's trials spread by: the simulator's sources that are on, then the protocol's.
std::vector<std::string> SpreadSources(const RunSetup& setup, const char* protocol_name,
                                       bool protocol_on, const TrialVariation& variation) {
  std::vector<std::string> names = sim::EnabledErrorSources(setup.world, setup.robot);
  if (protocol_on) names.push_back(protocol_name);
  if (variation.start_jitter_m > 0.0 || variation.start_yaw_jitter_rad > 0.0) {
    names.push_back("start_jitter");
  }
  return names;
}

std::string Joined(const std::vector<std::string>& names) {
  if (names.empty()) return "none (every trial is the same run)";
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

// The experiment's failed trials: a line on the log, and none valid is the command's failure.
void CheckTrials(const char* experiment, const FailedTrials& failed, int trials,
                 std::ostream& log) {
  if (failed.count() == 0) return;
  if (failed.count() == trials) {
    throw std::runtime_error(std::string(experiment) + ": " + failed.Describe(trials));
  }
  log << experiment << ": " << failed.Describe(trials) << "\n";
}

}  // namespace

nlohmann::json BreakdownJson(const VarianceBreakdown& breakdown) {
  nlohmann::json sources = nlohmann::json::array();
  for (const SourceVariance& v : breakdown.sources) {
    sources.push_back({{"source", v.name},
                       {"off", v.key},
                       {"variance_m2", v.variance},
                       {"std_m", std::sqrt(v.variance)},
                       {"share", v.share}});
  }
  return {{"trials_per_run", breakdown.trials},
          {"total_variance_m2", breakdown.total_variance},
          {"sum_of_sources_m2", breakdown.sum_of_sources},
          {"sources", sources}};
}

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
                         {"radius_m", t.radius_m},
                         {"valid", t.valid()},
                         {"incidents", IncidentsJson(t.incidents)}});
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
          {"valid_trials", result.estimate.n},
          {"failed_trials", result.failed.indices},
          {"per_trial", per_trial}};
}

nlohmann::json SeparationJson(const SeparationResult& result, int trials, std::uint64_t seed) {
  nlohmann::json per_trial = nlohmann::json::array();
  for (const SeparationTrial& t : result.trials) {
    per_trial.push_back({{"trial", t.index},
                         {"seed", t.seed},
                         {"pointer_error_rad", t.pointer_error_rad},
                         {"true_turns", t.true_turns},
                         {"left_ticks", t.left_ticks},
                         {"right_ticks", t.right_ticks},
                         {"half_track_m", t.half_track_m},
                         {"separation_m", t.separation_m},
                         {"valid", t.valid()},
                         {"incidents", IncidentsJson(t.incidents)}});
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
      {"valid_trials", result.estimate.n},
      {"failed_trials", result.failed.indices},
      {"per_trial", per_trial}};
}

nlohmann::json UmbmarkJson(const UmbmarkResult& result, const UmbmarkOptions& options,
                           std::uint64_t seed) {
  const auto round_json = [](const UmbmarkRound& r) -> nlohmann::json {
    return {{"e_max_syst_m", r.e_max_syst_m},
            {"e_nonsys_m", r.e_nonsys_m},
            {"cg_cw_m", {r.x_cw, r.y_cw}},
            {"cg_ccw_m", {r.x_ccw, r.y_ccw}},
            {"alpha_rad", r.alpha_rad},
            {"beta_rad", r.beta_rad},
            {"E_d", r.e_d},
            {"E_b", r.e_b},
            {"failed_runs", r.failed_runs},
            {"first_failure", r.failed_runs > 0 ? IncidentsJson(r.first_failure) : nullptr},
            {"nominal_used",
             {{"wheel_radius_left_m", r.used.wheel_radius_left},
              {"wheel_radius_right_m", r.used.wheel_radius_right},
              {"wheel_separation_m", r.used.wheel_separation}}}};
  };
  nlohmann::json rounds = nlohmann::json::array();
  for (const UmbmarkRound& r : result.rounds) rounds.push_back(round_json(r));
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
          {"e_nonsys_m", result.e_nonsys_m},
          {"e_max_syst_floor_m", result.e_max_syst_floor_m},
          {"truth", {{"E_d", result.e_d_true}, {"E_b", result.e_b_true}}},
          {"E_d_error", result.e_d - result.e_d_true},
          {"E_b_error", result.e_b - result.e_b_true},
          {"validation", round_json(result.validation)},
          {"rounds", rounds}};
}

nlohmann::json RunCalibrate(const CalibrateOptions& options, std::ostream& out, std::ostream& log) {
  if (!options.from_bag.empty()) return CalibrateFromBag(options, out, log);
  if (options.trials < 1 || options.trials > 1000000) {
    throw base::InputError("--trials", 0, "", "must lie in [1, 1000000]");
  }
  if (options.breakdown && options.experiment == "umbmark") {
    throw base::InputError("--breakdown", 0, "", "applies to radius and separation only");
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
    CheckTrials("radius", result.failed, options.trials, log);
    json = RadiusJson(result, options.trials, setup.seed);
    const std::vector<std::string> spread =
        SpreadSources(setup, "tape", options.radius.tape_noise_m > 0.0, options.radius.variation);
    json["spread_sources"] = spread;
    VarianceBreakdown breakdown;
    if (options.breakdown) {
      log << "radius: the variance by error source (" << options.trials << " trials per source)\n";
      breakdown = BreakDownRadius(setup.world, setup.robot, options.radius, options.trials,
                                  setup.seed, options.jobs, options.cancel);
      json["variance_breakdown"] = BreakdownJson(breakdown);
    }
    if (!options.json) {
      out << "Wheel radius: drive " << options.radius.distance_m
          << " m, r = 2 x / sum(dphi_r + dphi_l), " << options.trials << " trials, seed "
          << setup.seed << "\n\n"
          << "  trial   tape x (m)   left ticks   right ticks   r (mm)\n";
      for (const RadiusTrial& t : result.trials) {
        char row[160];
        std::snprintf(row, sizeof row, "  %5d   %10.5f   %10lld   %11lld   %8.5f%s\n", t.index,
                      t.tape_m, static_cast<long long>(t.left_ticks),
                      static_cast<long long>(t.right_ticks), 1000.0 * t.radius_m,
                      t.valid() ? "" : "   FAILED (left out)");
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
          << Line("  expected ticks per wheel: %.0f\n", result.expected_ticks_per_wheel)
          << "  the spread is from: " << Joined(spread) << "\n";
      if (result.failed.count() > 0) out << "  " << result.failed.Describe(options.trials) << "\n";
      if (options.breakdown) PrintBreakdown(breakdown, 1000.0, "mm", out);
    }
  } else if (options.experiment == "separation") {
    SeparationExperimentOptions separation = options.separation;
    if (options.radius_from_estimate) {
      log << "separation: first a radius experiment for r\n";
      const RadiusResult radius =
          RunRadiusExperiment(setup.world, setup.robot, options.radius, options.trials, setup.seed,
                              options.jobs, options.cancel);
      CheckTrials("radius", radius.failed, options.trials, log);
      separation.radius_m = radius.estimate.mean;
    }
    log << "separation: " << options.trials << " trials of " << separation.turns << " turns on "
        << setup.world.name << "\n";
    const SeparationResult result =
        RunSeparationExperiment(setup.world, setup.robot, separation, options.trials, setup.seed,
                                options.jobs, options.cancel);
    CheckTrials("separation", result.failed, options.trials, log);
    json = SeparationJson(result, options.trials, setup.seed);
    const std::vector<std::string> spread =
        SpreadSources(setup, "pointer", separation.pointer_noise_rad > 0.0, separation.variation);
    json["spread_sources"] = spread;
    VarianceBreakdown breakdown;
    if (options.breakdown) {
      log << "separation: the variance by error source (" << options.trials
          << " trials per source)\n";
      breakdown = BreakDownSeparation(setup.world, setup.robot, separation, options.trials,
                                      setup.seed, options.jobs, options.cancel);
      json["variance_breakdown"] = BreakdownJson(breakdown);
    }
    if (!options.json) {
      out << "Wheel separation: " << separation.turns << " in-place turns (laser pointer), "
          << options.trials << " trials, seed " << setup.seed << "\n"
          << "  The lab's b = r/2 sum(dphi_r - dphi_l) / (N 2 pi) is the HALF-TRACK; the\n"
          << "  separation is 2b. r = " << 1000 * result.radius_used_m << " mm.\n\n"
          << "  trial   true turns   left ticks   right ticks   b (mm)    2b (mm)\n";
      for (const SeparationTrial& t : result.trials) {
        char row[160];
        std::snprintf(row, sizeof row, "  %5d   %10.5f   %10lld   %11lld   %8.4f  %8.4f%s\n",
                      t.index, t.true_turns, static_cast<long long>(t.left_ticks),
                      static_cast<long long>(t.right_ticks), 1000 * t.half_track_m,
                      1000 * t.separation_m, t.valid() ? "" : "   FAILED (left out)");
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
          << Line("  expected ticks per wheel: %.0f\n", result.expected_ticks_per_wheel)
          << "  the spread is from: " << Joined(spread) << "\n";
      if (result.failed.count() > 0) out << "  " << result.failed.Describe(options.trials) << "\n";
      if (options.breakdown) PrintBreakdown(breakdown, 1000.0, "mm", out);
    }
  } else if (options.experiment == "umbmark") {
    log << "umbmark: " << options.umbmark.runs_per_direction << " + "
        << options.umbmark.runs_per_direction << " squares of " << options.umbmark.side_m << " m, "
        << options.umbmark.iterations << " corrections, on " << setup.world.name << "\n";
    const UmbmarkResult result = RunUmbmark(setup.world, setup.robot, options.umbmark, setup.seed,
                                            options.jobs, options.cancel);
    // The closed forms assume every square was driven as commanded.
    for (std::size_t i = 0; i <= result.rounds.size(); ++i) {
      const UmbmarkRound& r = i < result.rounds.size() ? result.rounds[i] : result.validation;
      if (r.failed_runs > 0) {
        throw std::runtime_error(
            "umbmark: " + std::to_string(r.failed_runs) + " of " +
            std::to_string(2 * options.umbmark.runs_per_direction) + " squares of " +
            (i < result.rounds.size() ? "round " + std::to_string(i) : std::string("validation")) +
            " failed, so the closed forms do not apply; the first: " +
            DescribeIncidents(r.first_failure));
      }
    }
    json = UmbmarkJson(result, options.umbmark, setup.seed);
    json["spread_sources"] = SpreadSources(setup, "", false, {});
    if (!options.json) {
      out << "UMBmark: " << options.umbmark.side_m << " m squares by odometry, "
          << options.umbmark.runs_per_direction << " clockwise + "
          << options.umbmark.runs_per_direction << " counter-clockwise per round\n\n"
          << "  round        E_max,syst (m)   e_nonsys (m)   E_d (this round)   E_b (this round)\n";
      const auto row = [&](const std::string& name, const UmbmarkRound& r) {
        char text[200];
        std::snprintf(text, sizeof text, "  %-10s   %14.5f   %12.5f   %16.6f   %16.6f\n",
                      name.c_str(), r.e_max_syst_m, r.e_nonsys_m, r.e_d, r.e_b);
        out << text;
      };
      for (std::size_t i = 0; i < result.rounds.size(); ++i) {
        row(std::to_string(i), result.rounds[i]);
      }
      row("validation", result.validation);
      out << "\n"
          << Line("  E_d = D_R / D_L = %.6f, E_b = b_actual / b_nominal = %.6f\n", result.e_d,
                  result.e_b)
          << Line("  corrected: left r %.6f mm, right r %.6f mm,",
                  1000 * result.corrected.wheel_radius_left,
                  1000 * result.corrected.wheel_radius_right)
          << Line(" separation %.4f mm\n", 1000 * result.corrected.wheel_separation)
          << Line("  truth: E_d %.6f (effective radii), E_b %.6f; the estimates are off by %+.6f",
                  result.e_d_true, result.e_b_true, result.e_d - result.e_d_true)
          << Line(" and %+.6f\n", result.e_b - result.e_b_true)
          << Line("  E_max,syst %.4f m before, %.5f m on fresh validation runs: %.1fx better\n",
                  result.e_max_syst_before_m, result.validation.e_max_syst_m,
                  result.improvement_factor)
          << Line(
                 "  non-systematic spread of the validation returns: %.4f m (RMS about their "
                 "centre);\n  E_max,syst below %.4f m is not resolved by these runs\n",
                 result.e_nonsys_m, result.e_max_syst_floor_m);
    }
  } else {
    throw base::InputError(
        "calibrate", 0, "",
        "unknown experiment '" + options.experiment + "' (radius, separation or umbmark)");
  }
  const double dt_s = options.experiment == "radius"       ? options.radius.dt_s
                      : options.experiment == "separation" ? options.separation.dt_s
                                                           : options.umbmark.dt_s;
  json["config"] = RunConfigJson(setup.world, setup.robot, options.overrides, setup.seed, dt_s);
  if (options.json) out << json.dump(2) << "\n";
  return json;
}

}  // namespace odolab::tools
