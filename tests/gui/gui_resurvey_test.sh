#!/usr/bin/env bash
# gui_resurvey: seed 1, where no place passes from the first hover: Choose
# site offers "Re-survey here [R]"; a real R press flies the UAV over the
# refused place that came nearest (Reposition, in the window title), the
# survey starts over there and proposes a site; the archive holds the
# request with its target. Then Ctrl+Q, held, ends the mission.
#
# Usage: gui_resurvey_test.sh BUILD_DIR. Screenshots go to
# BUILD_DIR/gui-artifacts/resurvey/. Exit 0 passed, 1 failed, 77 skipped.
# shellcheck source-path=SCRIPTDIR disable=SC2034
set -uo pipefail

TEST=gui_resurvey
BUILD=$(cd "${1:?usage: gui_resurvey_test.sh BUILD_DIR}" && pwd)
ART=$BUILD/gui-artifacts/resurvey
# shellcheck source=gui_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/gui_lib.sh"
gui_setup
DB=$TMP/resurvey.db
count() { echo "SELECT COUNT(*) FROM events WHERE mission_id = $MISSION AND $1"; }

start_xvfb
start_nadir --db "$DB" --seed 1
wait_state Idle
MISSION=$(title)
MISSION=${MISSION##* mission }
[[ $MISSION =~ ^[0-9]+$ ]] || fail "no mission id in the window title '$(title)'"

key Return
wait_state ChooseSite
wait_sql "the first proposal" 1 "$(count "kind = 'site_proposed'")"
[[ $(sql "$(count "kind = 'site_chosen'")") -eq 0 ]] || fail "seed 1 had a site from the first hover"
pointer_away
screenshot no-site
log "no site from the first hover; pressing R"

key r
wait_state Reposition
wait_sql "the re-survey request" 1 "$(count "kind = 'resurvey_requested'")"
target=$(sql "SELECT json_extract(data_json, '\$.east_m') || ' ' || json_extract(data_json, '\$.north_m')
  FROM events WHERE mission_id = $MISSION AND kind = 'resurvey_requested'")
log "re-survey over (east north) $target"
screenshot reposition
wait_state Capture1
wait_sql "the second survey's proposal" 2 "$(count "kind = 'site_proposed'")"
wait_state ChooseSite
wait_sql "a site from the second survey" 1 "$(count "kind = 'site_chosen'")"
pointer_away
screenshot site-after-resurvey

key ctrl+q
hold_key Return 1.5 quits
wait_exit
echo "gui_resurvey: PASS in $(since "$START") s"
