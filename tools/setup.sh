#!/usr/bin/env bash
# odolab's one set-up script: installs the Debian 12 packages that are missing, builds, and runs.
#
#   bash tools/setup.sh demo      install, build (Release), run `odolab demo --out out`
#   bash tools/setup.sh test      install, build (warnings are errors), run every test (ctest)
#   bash tools/setup.sh sanitize  the tests again under AddressSanitizer + UBSan (build-asan/),
#                                 but for the long "soak" ones
#   bash tools/setup.sh portable  the tests again built without any x86 intrinsic
#                                 (-DODOLAB_PORTABLE=ON, build-portable/), but for the soak ones
#   bash tools/setup.sh bench     install, build, run the benchmarks
#   bash tools/setup.sh fuzz      install clang, build the libFuzzer targets (build-fuzz/), run
#                                 each for ODOLAB_FUZZ_SECONDS (default 60) from its seed corpus
#   bash tools/setup.sh install   only install what is missing
#
# The README's two commands and .ci/run all call this script, so they cannot drift apart.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

PACKAGES=(
  cmake g++ make pkg-config
  libbox2d-dev libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libosmesa6-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  zlib1g-dev libgtest-dev libbenchmark-dev
  # Sweeps on a real scheduler (README "Sweeps on a cluster"): the tests run a single-node Slurm
  # (with munge) and GNU parallel.
  slurm-wlm munge parallel
  # The Python module and its tests and examples (README "Python").
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-skimage
  # ROS 1 (README "ROS 1"): bags through librosbag, the live node through roscpp, the messages,
  # gencpp for SensorState, and what the tests read bags and tf and run nodes with. odolab builds
  # without them (the ROS parts off).
  librosbag-dev libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libtf2-msgs-dev libros-rosgraph-msgs-dev python3-gencpp ros-std-msgs
  python3-rosbag python3-genmsg python3-genpy python3-rospy python3-tf2-ros python3-sensor-msgs
  python3-nav-msgs python3-geometry-msgs python3-tf2-msgs python3-rosgraph-msgs python3-std-msgs ros-core
)
JOBS=$(nproc 2>/dev/null || echo 2)

install_missing() {
  local missing=() package
  for package in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  ((${#missing[@]})) || return 0
  echo "setup: installing ${missing[*]}" >&2
  local sudo=()
  [[ $(id -u) -eq 0 ]] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >&2
}

# build DIR [cmake options...]
build() {
  local dir=$1
  shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir" -j "$JOBS"
}

command=${1:-}
shift || true
case "$command" in
  install)
    install_missing
    ;;
  demo)
    install_missing
    build build
    ./build/odolab demo --out out "$@"
    ;;
  test)
    install_missing
    build build -DODOLAB_WERROR=ON
    ctest --test-dir build --output-on-failure -j "$JOBS" "$@"
    ;;
  sanitize)
    install_missing
    build build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DODOLAB_SANITIZE=ON -DODOLAB_WERROR=ON \
      -DODOLAB_BUILD_BENCHMARKS=OFF -DODOLAB_PYTHON=OFF -DODOLAB_ROS=OFF
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
      LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp" \
      ctest --test-dir build-asan --output-on-failure -j "$JOBS" --label-exclude soak "$@"
    ;;
  portable)
    install_missing
    build build-portable -DODOLAB_PORTABLE=ON -DODOLAB_WERROR=ON -DODOLAB_BUILD_BENCHMARKS=OFF \
      -DODOLAB_PYTHON=OFF -DODOLAB_ROS=OFF
    ctest --test-dir build-portable --output-on-failure -j "$JOBS" --label-exclude soak "$@"
    ;;
  bench)
    # OctoMap is the mapper benchmark's optional baseline: only this command installs it.
    PACKAGES+=(liboctomap-dev)
    install_missing
    build build
    ./build/lidar_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
    ./build/sim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
    ./build/mapper_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
    ./build/calibration_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true "$@"
    ;;
  fuzz)
    # libFuzzer comes with Debian's clang 14 (its runtime is only recommended, so named here).
    PACKAGES+=(clang libclang-rt-14-dev)
    install_missing
    CC=clang CXX=clang++ build build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DODOLAB_FUZZ=ON \
      -DODOLAB_BUILD_TESTS=OFF -DODOLAB_BUILD_BENCHMARKS=OFF -DODOLAB_PYTHON=OFF -DODOLAB_ROS=OFF
    seconds=${ODOLAB_FUZZ_SECONDS:-60}
    repo=$PWD
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    # Seeds: the shipped files of each kind, tests/fuzz/corpus/<target>/ and the regressions.
    declare -A shipped=([world]=worlds [robot]=worlds/robots [scenario]=worlds/scenarios
      [drive_script]=worlds/scripts)
    # Every target the build made (CMakeLists.txt: ODOLAB_FUZZ_*_TARGETS).
    for fuzzer in build-fuzz/fuzz/*_fuzzer; do
      target=$(basename "$fuzzer" _fuzzer)
      # New inputs go to a scratch folder; the repo is only read. A crash leaves its input as
      # build-fuzz/crash-<target>-*: add it to tests/fuzz/regressions/<target>/.
      mkdir -p "$work/$target"
      seeds=()
      for dir in "${shipped[$target]:-}" "tests/fuzz/corpus/$target" "tests/fuzz/regressions/$target"; do
        [[ -n $dir && -d $dir ]] && seeds+=("$repo/$dir")
      done
      echo "fuzz: $target for ${seconds} s" >&2
      (cd "$work" && "$repo/build-fuzz/fuzz/${target}_fuzzer" -max_total_time="$seconds" \
        -max_len=8192 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$repo/build-fuzz/crash-$target-" \
        "$work/$target" "${seeds[@]}" 2>&1 | tail -n 12 >&2) ||
        { echo "fuzz: $target found a crash (see above)" >&2; exit 1; }
    done
    ;;
  *)
    sed -n '2,14p' "$0" >&2
    exit 2
    ;;
esac
