#!/usr/bin/env bash
# A sweep emitted for a real scheduler and run on it, whose merged result must be the unsharded
# sweep's byte for byte (sweep.json but for "merged_from_shards").
#
#   sweep_scheduler_test.sh slurm ODOLAB    a single-node Slurm (slurmctld + slurmd on
#                                           localhost, munge with its own key and socket), all
#                                           started from a generated slurm.conf and stopped after;
#                                           a 4-task job array and its dependent merge job
#   sweep_scheduler_test.sh parallel ODOLAB GNU parallel with a joblog: a run where one shard
#                                           fails merges nothing; run again, only what did not
#                                           succeed runs, and the merge is the same result
#
# Exit 77 (skipped) only when the scheduler's programs are not installed (tools/setup.sh
# installs them).
set -euo pipefail
mode=${1:?usage: sweep_scheduler_test.sh slurm|parallel ODOLAB}
odolab=$(readlink -f "${2:?usage: sweep_scheduler_test.sh slurm|parallel ODOLAB}")
work=$(mktemp -d "${TMPDIR:-/tmp}/odolab-sweep-$mode.XXXXXX")
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

need() {
  for program in "$@"; do
    if ! command -v "$program" >/dev/null; then
      echo "SKIP: $program is not installed (bash tools/setup.sh install)" >&2
      exit 77
    fi
  done
}

# The sweep: two grid points x 6 trials, 12 items split 4 ways (3 each).
sweep=(sweep --experiment radius --vary floor.mu=0.5,0.9 --vary robot.wheel_radius_left=0.033,0.0333
  --trials 3 --seed 11)

# Byte for byte, but sweep.json's "merged_from_shards".
same_result() {
  local a=$1 b=$2 name
  for name in trials.csv sweep.csv sweep.md sweep.png; do
    cmp "$a/$name" "$b/$name" || fail "$b/$name differs from the unsharded sweep's"
  done
  python3 - "$a/sweep.json" "$b/sweep.json" <<'EOF' || fail "$2/sweep.json differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
assert b.pop("merged_from_shards") == 4, "merged from 4 shards"
assert a == b, "sweep.json differs from the unsharded sweep's"
EOF
}

cleanup_slurm() {
  local pids=() file pid
  for file in "$work"/slurm/slurmctld.pid "$work"/slurm/slurmd.pid "$work"/munge/munged.pid; do
    [[ -f $file ]] && pids+=("$(cat "$file")")
  done
  [[ -n ${SLURM_CONF:-} ]] && scontrol shutdown >/dev/null 2>&1 || true
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill "$pid" 2>/dev/null || true
  done
  rm -rf "$work"
}

free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

start_slurm() {
  need munged slurmctld slurmd sbatch squeue sinfo scontrol
  [[ $(id -u) -eq 0 ]] || { echo "SKIP: a single-node Slurm runs its daemons as root" >&2; exit 77; }
  mkdir -p "$work"/munge "$work"/slurm/state "$work"/slurm/spool
  chmod 711 "$work" "$work"/munge
  head -c 1024 /dev/urandom >"$work"/munge/munge.key
  chmod 400 "$work"/munge/munge.key
  munged --force --socket="$work"/munge/socket --key-file="$work"/munge/munge.key \
    --log-file="$work"/munge/munged.log --pid-file="$work"/munge/munged.pid \
    --seed-file="$work"/munge/munged.seed
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  cat >"$work"/slurm/slurm.conf <<EOF
ClusterName=odolab-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
StateSaveLocation=$work/slurm/state
SlurmdSpoolDir=$work/slurm/spool
SlurmctldPidFile=$work/slurm/slurmctld.pid
SlurmdPidFile=$work/slurm/slurmd.pid
SlurmctldLogFile=$work/slurm/slurmctld.log
SlurmdLogFile=$work/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=odolab Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$work/slurm/slurm.conf
  slurmctld -i
  slurmd
  for _ in $(seq 300); do
    [[ $(sinfo -h -o %T 2>/dev/null) == idle ]] && return 0
    sleep 0.2
  done
  tail -n 20 "$work"/slurm/slurmctld.log "$work"/slurm/slurmd.log >&2 || true
  fail "the single-node Slurm did not come up"
}

case "$mode" in
  slurm)
    trap cleanup_slurm EXIT
    start_slurm
    ;;
  parallel)
    need parallel
    trap 'rm -rf "$work"' EXIT
    ;;
  *) fail "unknown mode '$mode'" ;;
esac

cd "$work"
"$odolab" "${sweep[@]}" --jobs 1 --out whole 2>/dev/null
start=$("$odolab" "${sweep[@]}" --out merged --emit "$mode" jobs --shards 4)

if [[ $mode == slurm ]]; then
  [[ $start == "bash $work/jobs/submit.sh" ]] || fail "emit printed '$start'"
  grep -qx '#SBATCH --array=0-3' jobs/sweep.sbatch || fail "sweep.sbatch is not a 4-task array"
  ids=$(bash jobs/submit.sh --time=10)
  [[ $ids =~ ^array=([0-9]+)\ merge=([0-9]+)$ ]] || fail "submit.sh printed '$ids'"
  array=${BASH_REMATCH[1]}
  merge=${BASH_REMATCH[2]}
  for _ in $(seq 1500); do
    [[ -z $(squeue -h -j "$array,$merge" 2>/dev/null) ]] && break
    sleep 0.2
  done
  [[ -z $(squeue -h -j "$array,$merge") ]] || fail "the jobs did not finish in 300 s"
  for k in 0 1 2 3; do
    grep -q "shard $k/4: 3 trials" jobs/logs/shard-$k.log ||
      fail "array task $k did not run shard $k: $(cat jobs/logs/shard-$k.log)"
  done
  # The merge ran after every task had ended (the dependency), and all five succeeded.
  python3 - "$array" "$merge" <<'EOF' || fail "the jobs' states and times are wrong"
import re, subprocess, sys
array, merge = sys.argv[1:]
def jobs(job):
    text = subprocess.run(["scontrol", "-o", "show", "job", job], check=True,
                          capture_output=True, text=True).stdout
    return [dict(re.findall(r"(\w+)=(\S*)", line)) for line in text.splitlines() if line]
tasks, (m,) = jobs(array), jobs(merge)
assert sorted(t["ArrayTaskId"] for t in tasks) == ["0", "1", "2", "3"], tasks
assert all(t["JobState"] == "COMPLETED" for t in tasks + [m]), [t["JobState"] for t in tasks + [m]]
assert m["StartTime"] >= max(t["EndTime"] for t in tasks), (m["StartTime"], [t["EndTime"] for t in tasks])
assert m["Dependency"] == "(null)" or "afterok:" + array in m["Dependency"], m["Dependency"]
EOF
  grep -q "merged 4 shards (12 trials)" jobs/logs/merge.log ||
    fail "the merge job did not merge: $(cat jobs/logs/merge.log)"
  same_result whole merged
  echo "slurm: a 4-task array (jobs $array, merge $merge) merged into the unsharded result"
else
  [[ $start == "bash $work/jobs/run.sh" ]] || fail "emit printed '$start'"
  # First a run where shard 2 fails (odolab replaced by a wrapper that fails it): run.sh fails,
  # no merge is written, and the joblog records the failure.
  cat >fail_shard_2.sh <<EOF
#!/usr/bin/env bash
[[ -e $work/fail_shard_2 && " \$* " == *" --shard 2/4 "* ]] && { echo "shard 2 fails" >&2; exit 3; }
exec "$odolab" "\$@"
EOF
  chmod +x fail_shard_2.sh
  touch fail_shard_2
  if ODOLAB=$work/fail_shard_2.sh bash jobs/run.sh 2>run.log; then fail "run.sh passed a failed shard"; fi
  [[ ! -e merged ]] || fail "a failed run merged"
  [[ $(tail -n +2 jobs/parallel.joblog | awk '$7 == 3' | wc -l) -eq 1 ]] ||
    fail "the joblog does not record shard 2's failure: $(cat jobs/parallel.joblog)"
  # Then again, as a user would after fixing it: only what did not succeed runs.
  rm fail_shard_2
  ODOLAB=$work/fail_shard_2.sh bash jobs/run.sh 2>run.log || fail "run.sh failed: $(cat run.log)"
  same_result whole merged
  [[ $(tail -n +2 jobs/parallel.joblog | awk '$7 == 0' | wc -l) -eq 4 ]] ||
    fail "the joblog does not hold 4 successful shards: $(cat jobs/parallel.joblog)"
  # Each shard succeeded once and shard 2 failed once: five rows, whichever shards the first run
  # reached before it halted.
  [[ $(tail -n +2 jobs/parallel.joblog | wc -l) -eq 5 ]] ||
    fail "a shard that had succeeded ran again: $(cat jobs/parallel.joblog)"
  # Again: the joblog resumes, so no shard runs twice, and the merge is the same.
  touch -d '2000-01-01' jobs/parts/shard-*/trials.csv
  rm -r merged
  bash jobs/run.sh 2>run.log || fail "run.sh, resumed, failed: $(cat run.log)"
  [[ $(tail -n +2 jobs/parallel.joblog | wc -l) -eq 5 ]] || fail "a shard ran twice"
  for f in jobs/parts/shard-*/trials.csv; do
    [[ $(stat -c %Y "$f") -eq $(date -d '2000-01-01' +%s) ]] || fail "$f was written again"
  done
  same_result whole merged
  echo "parallel: 4 shards with a joblog, a failed shard rerun alone, merged into the unsharded result"
fi
