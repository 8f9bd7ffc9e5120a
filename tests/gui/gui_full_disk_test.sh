#!/usr/bin/env bash
# gui_full_disk: the console on an archive that fills up (capped at 40 pages,
# as a full disk): the mission raises "Archive writes failing", stops itself
# after 3 s of failed writes (the window says Aborted), and Ctrl+Q exits 1
# with one last line naming the archive and the last durable record; what
# was stored passes integrity_check and verify.
#
# Usage: gui_full_disk_test.sh BUILD_DIR. Screenshots go to
# BUILD_DIR/gui-artifacts/full-disk/. Exit 0 passed, 1 failed, 77 skipped.
# shellcheck source-path=SCRIPTDIR disable=SC2034
set -uo pipefail

TEST=gui_full_disk
BUILD=$(cd "${1:?usage: gui_full_disk_test.sh BUILD_DIR}" && pwd)
ART=$BUILD/gui-artifacts/full-disk
# shellcheck source=gui_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/gui_lib.sh"
WIDTH=1280
HEIGHT=800
gui_setup
DB=$TMP/full.db

start_xvfb
NADIR_TEST_ARCHIVE_MAX_PAGES=40 start_nadir --db "$DB" --seed 3
wait_state Idle
key Return
wait_state Aborted
screenshot stopped
log "the mission stopped itself: '$(title)'"

key ctrl+q  # a stopped mission quits at once
wait_exit 1
last=$(tail -n 1 "$ART/nadir.log")
[[ $last =~ ^nadir:\ the\ archive\ .*full\.db\ could\ not\ be\ written\ .*\;\ it\ holds\ the\ mission\ up\ to\ record\ [0-9]+$ ]] ||
  fail "last line '$last', want 'nadir: the archive ... could not be written (...); it holds the mission up to record N'"
[[ $(grep -c "could not be written" "$ART/nadir.log") -eq 1 ]] || fail "the failure is said more than once"

[[ $(sql "PRAGMA integrity_check") == ok ]] || fail "integrity_check: $(sql 'PRAGMA integrity_check')"
"$BUILD/bin/nadir-cli" verify --db "$DB" >"$ART/verify.txt" 2>&1 || fail "verify: $(cat "$ART/verify.txt")"
log "what was stored verifies: $(cat "$ART/verify.txt")"
echo "gui_full_disk: PASS in $(since "$START") s"
