#!/usr/bin/env bash
# Nadir's one entry point for developers and CI:
#   ./dev.sh run    install missing Debian packages, build, start the console
#   ./dev.sh test   install missing Debian packages, build, run every test
#   ./dev.sh deps | build | fuzz   the single steps
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake g++ make pkg-config clang libclang-rt-14-dev
  libopencv-dev libopencv-core-dev libopencv-imgproc-dev libopencv-calib3d-dev libpng-dev libjpeg62-turbo-dev
  libeigen3-dev libapriltag-dev libsqlite3-dev sqlite3 libglfw3-dev libimgui-dev libv4l-dev
  libgtest-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev libssl-dev
  xvfb xauth xdotool libgl1-mesa-dri imagemagick
  opencv-doc
)
JOBS=$(nproc)

deps() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "dev.sh: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DNADIR_WERROR=ON >/dev/null
  cmake --build build -j"$JOBS"
}

# Each libFuzzer target runs for a bounded time on its seed corpus.
fuzz() {
  local seconds=${NADIR_FUZZ_SECONDS:-20}
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DNADIR_FUZZ=ON -DNADIR_BUILD_TESTS=ON >/dev/null
  local targets
  targets=$(sed -n 's/^add_nadir_fuzzer(\([a-z_]*\).*/\1/p' tests/fuzz/CMakeLists.txt)
  for t in $targets; do
    cmake --build build-fuzz -j"$JOBS" --target "$t"
    local corpus="build-fuzz/corpus/$t"
    mkdir -p "$corpus"
    cp -n tests/fuzz/seeds/"$t"/* "$corpus"/ 2>/dev/null || true
    echo "dev.sh: fuzzing $t for ${seconds}s"
    "build-fuzz/fuzz/$t" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 "$corpus" 2>&1 | tail -3
  done
}

# The console on the default simulated mission (extra arguments go to it,
# e.g. ./dev.sh run --seed 4 or ./dev.sh run --replay ~/.local/share/nadir/missions.db).
run() {
  deps
  build
  exec ./build/bin/nadir "$@"
}

test_all() {
  deps
  build
  ctest --test-dir build --output-on-failure -j"$JOBS"
  fuzz
}

case "${1:-}" in
  run) shift; run "$@" ;;
  test) test_all ;;
  deps) deps ;;
  build) deps; build ;;
  fuzz) fuzz ;;
  *) echo "usage: ./dev.sh run|test|deps|build|fuzz" >&2; exit 2 ;;
esac
