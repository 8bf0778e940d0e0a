#!/usr/bin/env bash
# Regenerates the pictures the README shows (tools/docs/*.png) with the built odolab.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
odolab=./build/odolab
out=tools/docs
$odolab render --world turtlebot3_world --out $out/turtlebot3_world_scan.png --scan --pixels-per-m 80
$odolab render --world turtlebot3_house --out $out/turtlebot3_house_scan.png --scan --pose -3,1,0.3 \
  --pixels-per-m 50
$odolab render --world office_corridors --out $out/office_corridors.png --pixels-per-m 40
$odolab render --world calibration_hall --out $out/calibration_hall.png --pixels-per-m 20
$odolab render --world turtlebot3_world --out $out/turtlebot3_world_truth.png --truth 0.02
rm -f $out/turtlebot3_world_truth.pgm $out/turtlebot3_world_truth.yaml  # the map_server copy
if [[ -f ../shared/data/intel.gfs.log ]]; then
  tmp=$(mktemp -d)
  $odolab replay --log ../shared/data/intel.gfs.log --out "$tmp"
  cp "$tmp/map.png" $out/intel_map.png
  $odolab replay --log ../shared/data/intel.gfs.log --out "$tmp" --poses odometry
  cp "$tmp/map.png" $out/intel_map_odometry.png
  $odolab replay --log ../shared/data/intel.gfs.log --out "$tmp" --poses scan_matching
  cp "$tmp/map.png" $out/intel_map_scan_matching.png
  rm -rf "$tmp"
fi
tmp=$(mktemp -d)
$odolab sweep --experiment radius --vary robot.wheel_radius_left=0.0325,0.033,0.0335 --vary floor.mu=0.8,0.1 \
  --trials 4 --out "$tmp"
cp "$tmp/sweep.png" $out/radius_sweep.png
rm -rf "$tmp"
tmp=$(mktemp -d)
$odolab demo --out "$tmp"
for f in ground_truth map_true_poses map_odometry map_odometry_slippery map_ekf_slippery \
  map_scan_matching_slippery map_ekf_scan_matching_slippery; do cp "$tmp/$f.png" $out/demo_$f.png; done
rm -rf "$tmp"
tmp=$(mktemp -d)
$odolab map --scenario tour --out "$tmp/tour" --pose-source both
$odolab map --scenario slippery --out "$tmp/slippery"
$odolab map --scenario slippery --out "$tmp/corrected" --pose-source all
cp "$tmp/tour/compare.png" $out/tour_compare.png
cp "$tmp/tour/trajectory.png" $out/tour_trajectory.png
cp "$tmp/slippery/compare.png" $out/slippery_compare.png
cp "$tmp/corrected/compare.png" $out/slippery_corrected_compare.png
cp "$tmp/corrected/trajectory.png" $out/slippery_corrected_trajectory.png
rm -rf "$tmp"
$odolab render --world turtlebot3_world --3d --scan --out $out/turtlebot3_world_3d.png
tmp=$(mktemp -d)
$odolab map --scenario house --render-3d --quiet --out "$tmp"
cp "$tmp/view.png" $out/house_view_3d.png
rm -rf "$tmp"
# The Python tour's pictures (README "Python"), from the module beside the binary.
python=(env PYTHONPATH="$(dirname "$odolab")/python" MPLBACKEND=Agg /usr/bin/python3)
"${python[@]}" tools/python/examples/student_mapper.py --png $out/python_student_map.png
"${python[@]}" tools/python/examples/sweep_plot.py --out $out/python_sweep_radius.png
