#!/usr/bin/env bash
# fps_track: the console's frame rate while tracking, under Xvfb (Mesa's
# software OpenGL), for this build and, to compare in the same conditions,
# another one: each run drives a mission to Track (Enter, Ctrl+K, Enter held),
# tracks for 10 s, and reads the FPS the console prints when it quits there
# (its last half second; Ctrl+Q, confirmed by a hold where the build asks).
# Runs alternate between the builds so load changes hit both alike.
#
# Usage: fps_track.sh BUILD_DIR [OTHER_NADIR_BINARY [RUNS]]   (not a ctest: a measurement)
# shellcheck source-path=SCRIPTDIR disable=SC2034
set -uo pipefail

TEST=fps_track
BUILD=$(cd "${1:?usage: fps_track.sh BUILD_DIR [OTHER_NADIR [RUNS]]}" && pwd)
OTHER=${2:-}
RUNS=${3:-3}
ART=$BUILD/gui-artifacts/fps
# shellcheck source=gui_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/gui_lib.sh"
gui_setup
start_xvfb

one_run() {  # one_run BINARY: prints the FPS at Track
  NADIR=$1
  DB=$TMP/fps-$RANDOM.db
  start_nadir --db "$DB" --seed 2
  wait_state Idle
  key Return
  wait_state ChooseSite
  wait_sql "the recommended site" 1 "SELECT COUNT(*) FROM events WHERE kind = 'site_chosen'"
  key ctrl+k
  sleep 1
  hold_key Return 1.5
  wait_state Track
  sleep 10
  key ctrl+q
  sleep 1
  # A build that asks: hold to confirm (one that does not has quit already).
  kill -0 "$NADIR_PID" 2>/dev/null && hold_key Return 1.5 quits
  wait_exit
  grep -o '[0-9]* FPS' "$ART/nadir.log" | tail -n 1
}

for run in $(seq "$RUNS"); do
  echo "run $run: this build at Track: $(one_run "$BUILD/bin/nadir" | tail -n 1)"
  [[ -n $OTHER ]] && echo "run $run: $OTHER at Track: $(one_run "$OTHER" | tail -n 1)"
done
