#!/usr/bin/env bash
# Runs every command of an odolab binary on fixed inputs and prints one md5 per output file, so
# that two builds (two commits, the SSE2 and the portable build) can be compared byte for byte:
#
#   bash tools/output_digest.sh build/odolab > new.txt
#   git stash; cmake --build build; bash tools/output_digest.sh build/odolab > old.txt; git stash pop
#   diff old.txt new.txt        # nothing printed: every output is byte-identical
#
# Outputs go to a temporary folder, removed afterwards; paths in stdout/stderr are replaced by OUT.
set -uo pipefail
odolab=$(realpath "${1:?usage: output_digest.sh ODOLAB_BINARY}")
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {
  local name=$1
  shift
  "$odolab" "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  echo $? >"$out/$name.status"
}
run demo demo --out "$out/demo"
run scan scan --world turtlebot3_world --pose 0.5,0,0 --json
run scan_noise scan --world turtlebot3_house --pose 1,1,0.3 --seed 7 --json
run scan_table scan --world turtlebot3_world --pose 0.5,0,0
run drive drive --world turtlebot3_world --script worlds/scripts/lab_loop.yaml --out "$out/drive"
run map_tour map --scenario tour --out "$out/map_tour" --quiet --pose-source both --render-3d
run map_lab map --scenario lab --out "$out/map_lab" --quiet --video
run map_slippery map --scenario slippery --out "$out/map_slippery" --quiet
run calibrate_radius calibrate radius --trials 4 --json
run calibrate_separation calibrate separation --trials 3 --json
run calibrate_umbmark calibrate umbmark --set robot.wheel_radius_left=0.0329 \
  --set robot.wheel_radius_right=0.0331 --set robot.wheel_separation=0.29 --json
run calibrate_table calibrate radius --trials 3
run sweep sweep --experiment radius --vary floor.mu=0.3,0.8 --trials 3 --out "$out/sweep"
if [[ -f ../shared/data/intel.gfs.log ]]; then
  run replay replay --log ../shared/data/intel.gfs.log --out "$out/replay"
fi
run render render --world turtlebot3_world --out "$out/render.png" --scan
run render_3d render --world turtlebot3_house --out "$out/render_3d.png" --3d
run render_truth render --world turtlebot3_world --truth 0.05 --out "$out/truth.png"
sed -i "s#$out#OUT#g" "$out"/*.stdout "$out"/*.stderr
find "$out" -type f | sort | while read -r f; do
  echo "$(md5sum <"$f" | cut -c1-32) ${f#"$out"/}"
done
