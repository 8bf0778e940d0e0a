#include "tools/cli/sweep_emit.h"

#include <filesystem>
#include <string_view>

#include "mapper/base/input_error.h"
#include "tools/cli/output_set.h"

namespace odolab::tools {
namespace {

using base::InputError;

bool PlainChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view("._/+-,=@:%~").find(c) != std::string_view::npos;
}

bool Plain(const std::string& word) {
  if (word.empty()) return false;
  for (const char c : word) {
    if (!PlainChar(c)) return false;
  }
  return true;
}

// A folder the scripts name in #SBATCH lines and unquoted expansions must be plain.
void RequirePlainPath(const std::string& path, const char* flag, const char* what) {
  if (!Plain(path)) {
    throw InputError(flag, 0, "",
                     std::string(what) + " '" + path +
                         "' must be a path of letters, digits and ._/+-,=@:%~ only (a job "
                         "script names it unquoted)");
  }
}

std::string Join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ' ';
    out += ShellQuote(w);
  }
  return out;
}

constexpr const char* kHeader = "#!/usr/bin/env bash\n";

std::string Note(const SweepEmitOptions& o) {
  // A newline inside a quoted word would end the comment line: shown as \n.
  std::string sweep;
  for (const char c : Join(o.sweep_args))
    sweep += c == '\n' ? std::string("\\n") : std::string(1, c);
  return "# Written by `odolab sweep ... --emit " + o.format + " " + o.dir + " --shards " +
         std::to_string(o.shards) + "`: the sweep\n#   odolab sweep " + sweep + "\n# in " +
         std::to_string(o.shards) + " shards, merged into " + o.out_dir + ".\n";
}

std::string ShardScript(const SweepEmitOptions& o) {
  const std::string n = std::to_string(o.shards);
  std::string s = kHeader + Note(o);
  s += "# bash shard.sh K: shard K (0 <= K < " + n + ") into " + o.dir + "/parts/shard-K.\n";
  s += "set -euo pipefail\n";
  s += "k=${1:?usage: shard.sh K, 0 <= K < " + n + "}\n";
  s += "cd " + ShellQuote(o.workdir) + "\n";
  // Under Slurm the task's CPUs are its threads.
  s += "exec \"${ODOLAB:-" + o.odolab + "}\" sweep " + Join(o.sweep_args) +
       " --jobs \"${SLURM_CPUS_PER_TASK:-" + std::to_string(o.threads) + "}\" --shard \"$k/" + n +
       "\" --out " + o.dir + "/parts/shard-\"$k\"\n";
  return s;
}

std::string MergeScript(const SweepEmitOptions& o) {
  const std::string n = std::to_string(o.shards);
  std::string s = kHeader + Note(o);
  s += "# bash merge.sh: joins the " + n + " shards' parts into " + o.out_dir + ".\n";
  s += "set -euo pipefail\n";
  s += "cd " + ShellQuote(o.workdir) + "\n";
  s += "parts=()\n";
  s += "for ((k = 0; k < " + n + "; k++)); do parts+=(" + o.dir + "/parts/shard-\"$k\"); done\n";
  s += "exec \"${ODOLAB:-" + o.odolab + "}\" sweep merge --out " + ShellQuote(o.out_dir) +
       " \"${parts[@]}\"\n";
  return s;
}

// A batch script: the header, what it is, its #SBATCH directives (one task of 'cpus' CPUs, its
// log in 'log'), then 'command'.
std::string BatchScript(const SweepEmitOptions& o, const std::string& what,
                        const std::string& job_name, const std::string& extra_directive, int cpus,
                        const std::string& log, const std::string& command) {
  std::string s = kHeader + Note(o) + "# " + what + "\n";
  s += "#SBATCH --job-name=" + job_name + "\n";
  if (!extra_directive.empty()) s += "#SBATCH " + extra_directive + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
  s += "#SBATCH --output=" + o.dir + "/logs/" + log + "\n";
  return s + command + "\n";
}

std::string ArrayScript(const SweepEmitOptions& o) {
  return BatchScript(o, "One shard per array task: SLURM_ARRAY_TASK_ID is the shard.",
                     "odolab-sweep", "--array=0-" + std::to_string(o.shards - 1), o.threads,
                     "shard-%a.log", "exec bash " + o.dir + "/shard.sh \"$SLURM_ARRAY_TASK_ID\"");
}

std::string MergeJobScript(const SweepEmitOptions& o) {
  return BatchScript(o,
                     "The merge, submitted by submit.sh to start after every array task "
                     "succeeded.",
                     "odolab-sweep-merge", "", 1, "merge.log", "exec bash " + o.dir + "/merge.sh");
}

std::string SubmitScript(const SweepEmitOptions& o) {
  std::string s = kHeader + Note(o);
  s += "# bash submit.sh [sbatch options]: submits the job array, then the merge to run after it\n";
  s += "# (afterok; cancelled if a shard fails). The options (--partition, --time, --account,\n";
  s += "# ...) go to both jobs. Prints the two job ids: array=ID merge=ID.\n";
  s += "set -euo pipefail\n";
  s += "mkdir -p " + o.dir + "/logs " + o.dir + "/parts\n";
  s += "array=$(sbatch --parsable \"$@\" " + o.dir + "/sweep.sbatch)\n";
  s += "array=${array%%;*}\n";
  s += "merge=$(sbatch --parsable \"$@\" --dependency=afterok:\"$array\" "
       "--kill-on-invalid-dep=yes " +
       o.dir + "/merge.sbatch)\n";
  s += "merge=${merge%%;*}\n";
  s += "echo \"array=$array merge=$merge\"\n";
  return s;
}

std::string ParallelCommand(const SweepEmitOptions& o) {
  // As many shards at once as the machine has cores for their threads.
  const std::string jobs = o.threads == 1
                               ? std::string("100%")
                               : "$(( $(nproc) / " + std::to_string(o.threads) +
                                     " > 0 ? $(nproc) / " + std::to_string(o.threads) + " : 1 ))";
  return "seq 0 " + std::to_string(o.shards - 1) + " | parallel --will-cite --joblog " + o.dir +
         "/parallel.joblog --resume-failed --halt soon,fail=1 --jobs \"" + jobs + "\" bash " +
         o.dir + "/shard.sh {}";
}

std::string ParallelScript(const SweepEmitOptions& o) {
  std::string s = kHeader + Note(o);
  s += "# bash run.sh: every shard with GNU parallel, then the merge. Run it again after a\n";
  s += "# failure or an interruption: the joblog skips the shards that finished.\n";
  s += "set -euo pipefail\n";
  s += "mkdir -p " + o.dir + "/parts\n";
  s += ParallelCommand(o) + "\n";
  s += "bash " + o.dir + "/merge.sh\n";
  return s;
}

}  // namespace

std::string ShellQuote(const std::string& word) {
  if (Plain(word)) return word;
  std::string out = "'";
  for (const char c : word) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

EmittedSweep EmitSweep(const SweepEmitOptions& options) {
  if (options.format != "slurm" && options.format != "parallel") {
    throw InputError("--emit", 0, "",
                     "expected slurm or parallel and a folder, got '" + options.format + "'");
  }
  if (options.shards < 1 || options.shards > kMaxEmittedShards) {
    throw InputError("--shards", 0, "",
                     "expected a whole number in [1, " + std::to_string(kMaxEmittedShards) +
                         "], got " + std::to_string(options.shards));
  }
  RequirePlainPath(options.dir, "--emit", "the folder");
  RequirePlainPath(options.odolab, "--emit", "odolab's path");
  std::vector<std::pair<std::string, std::string>> files = {{"shard.sh", ShardScript(options)},
                                                            {"merge.sh", MergeScript(options)}};
  EmittedSweep emitted;
  if (options.format == "slurm") {
    files.emplace_back("sweep.sbatch", ArrayScript(options));
    files.emplace_back("merge.sbatch", MergeJobScript(options));
    files.emplace_back("submit.sh", SubmitScript(options));
    emitted.start = "bash " + options.dir + "/submit.sh";
    emitted.command = "sbatch " + options.dir + "/sweep.sbatch (an array of " +
                      std::to_string(options.shards) +
                      "), then sbatch --dependency=afterok:ARRAY " + options.dir + "/merge.sbatch";
  } else {
    files.emplace_back("run.sh", ParallelScript(options));
    emitted.start = "bash " + options.dir + "/run.sh";
    emitted.command = ParallelCommand(options) + ", then bash " + options.dir + "/merge.sh";
  }
  std::vector<std::string> names;
  for (const auto& [name, text] : files) names.push_back(name);
  OutputSet set(options.dir, names, nullptr, "--emit");
  for (const auto& [name, text] : files) set.Write(name, text);
  set.Commit();
  for (const std::string& name : names) {
    std::error_code ec;  // executable as a convenience; the scripts are run with bash
    std::filesystem::permissions(std::filesystem::path(options.dir) / name,
                                 std::filesystem::perms::owner_exec |
                                     std::filesystem::perms::group_exec |
                                     std::filesystem::perms::others_exec,
                                 std::filesystem::perm_options::add, ec);
  }
  emitted.files = names;
  return emitted;
}

}  // namespace odolab::tools
