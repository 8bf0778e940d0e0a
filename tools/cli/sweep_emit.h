// `odolab sweep ... --emit slurm|parallel DIR --shards N`: a sweep written out as the job
// scripts of a real scheduler instead of run. The shards are `odolab sweep --shard K/N` (every
// item draws from its own seed, so the merged result is the unsharded run's byte for byte) and
// the merge is `odolab sweep merge`.
//
// Both formats write DIR/shard.sh (`bash shard.sh K` runs shard K into DIR/parts/shard-K) and
// DIR/merge.sh (joins the N parts into the sweep's --out). Then:
//  - slurm: DIR/sweep.sbatch, a job array of N tasks (SLURM_ARRAY_TASK_ID is K, each task's log
//    DIR/logs/shard-K.log), DIR/merge.sbatch, and DIR/submit.sh, which submits the array and the
//    merge as a job that depends on it (afterok; cancelled if a shard fails). submit.sh passes
//    its arguments to both sbatch calls (--partition, --time, --account, ...).
//  - parallel: DIR/run.sh, the GNU parallel command line (--joblog DIR/parallel.joblog, and
//    --resume-failed: run again, it skips the shards that finished and retries the failed ones),
//    then the merge.
// The scripts run from the folder the sweep was emitted in (relative --world or --robot paths
// stay right) and run odolab from where it was emitted, or $ODOLAB.
#ifndef ODOLAB_TOOLS_CLI_SWEEP_EMIT_H_
#define ODOLAB_TOOLS_CLI_SWEEP_EMIT_H_

#include <ostream>
#include <string>
#include <vector>

namespace odolab::tools {

// The most shards one emitted sweep splits into (each is a job array task or a parallel job; a
// cluster's MaxArraySize is often lower, 1001 by Slurm's default).
inline constexpr int kMaxEmittedShards = 10'000;

struct SweepEmitOptions {
  std::string format;  // slurm | parallel
  std::string dir;     // the scripts' folder
  int shards = 0;      // N
  int threads = 1;     // each shard's --jobs (Slurm: --cpus-per-task)
  // The sweep's own flags (all but --out, --shard, --jobs and the emit flags), as given.
  std::vector<std::string> sweep_args;
  std::string out_dir;  // where the merge writes the sweep's files
  std::string odolab;   // the executable the scripts run (absolute)
  std::string workdir;  // the folder the scripts run in (absolute)
};

// The command that starts the emitted sweep (printed by the CLI), e.g. "bash DIR/submit.sh".
struct EmittedSweep {
  std::string start;
  // What it runs: the GNU parallel command line, or the two sbatch calls.
  std::string command;
  std::vector<std::string> files;  // written, in DIR
};

// Writes the scripts into options.dir, all or none (OutputSet). Throws base::InputError
// (naming --emit or --shards) for a format it does not know, a shard count out of range or a
// folder whose path a job script cannot carry (whitespace, quotes, '$' and the like).
EmittedSweep EmitSweep(const SweepEmitOptions& options);

// 'word' as one word of a POSIX shell command ('...' quoted unless it is plainly safe).
std::string ShellQuote(const std::string& word);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_SWEEP_EMIT_H_
