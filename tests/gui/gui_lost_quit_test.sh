#!/usr/bin/env bash
# gui_lost_quit: the console at 1024x700 with a nadir camera that never sees
# the robot's marker (a grey frame played as the camera): at Track the
# tracking panel shows "--" for range and offsets, "ROBOT LOST" and no
# centering command, the red banner is at the top of the window, and the
# UAV's hold and search legs are in the archive; then
# Ctrl+Q mid-mission asks, and held to confirm ends the mission: the archive
# says interrupted, reason "operator quit". Prints the console's FPS while
# tracking.
#
# Usage: gui_lost_quit_test.sh BUILD_DIR. Screenshots go to
# BUILD_DIR/gui-artifacts/lost-quit/. Exit 0 passed, 1 failed, 77 skipped.
# shellcheck source-path=SCRIPTDIR disable=SC2034
set -uo pipefail

TEST=gui_lost_quit
BUILD=$(cd "${1:?usage: gui_lost_quit_test.sh BUILD_DIR}" && pwd)
ART=$BUILD/gui-artifacts/lost-quit
# shellcheck source=gui_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/gui_lib.sh"
WIDTH=1024  # the smallest window the console is laid out for
HEIGHT=700
gui_setup
DB=$TMP/lost.db
count() { echo "SELECT COUNT(*) FROM events WHERE mission_id = $MISSION AND $1"; }

# A camera that sees only grey: the marker is never detected.
convert -size 640x480 xc:gray40 "$TMP/grey.png" || fail "convert could not make the grey frame"
start_xvfb
export NADIR_TRACKING_TRACE=$ART/tracking-panel.txt
start_nadir --db "$DB" --seed 2 --nadir-camera "$TMP/grey.png"
wait_state Idle
MISSION=$(title)
MISSION=${MISSION##* mission }
[[ $MISSION =~ ^[0-9]+$ ]] || fail "no mission id in the window title '$(title)'"
screenshot idle-1024x700

# --- 1. To Track: start, acknowledge, hold to accept the site and lower -------------
key Return
wait_state ChooseSite
wait_sql "the recommended site" 1 "$(count "kind = 'site_chosen'")"
key ctrl+k
t0=$EPOCHREALTIME
until [[ $(sql "SELECT COUNT(*) FROM events WHERE mission_id = $MISSION AND kind = 'alarm_raised'
  AND json_extract(data_json, '\$.alarm_id') NOT IN (SELECT json_extract(data_json, '\$.alarm_id')
  FROM events WHERE mission_id = $MISSION AND kind = 'alarm_acknowledged')") -eq 0 ]]; do
  older_than "$t0" "$STEP_TIMEOUT" && fail "Ctrl+K left alarms open"
  sleep 0.2
done
screenshot choose-site-1024x700
hold_key Return 1.5
wait_state Lower
wait_state Track

# --- 2. The tag is lost: "--", ROBOT LOST, no command; the banner on top -------------
wait_sql "the mission declaring the robot lost" 1 "$(count "kind = 'track_lost'")"
want="ROBOT LOST; Range --; Offset north --  east --; no command without a fix"
t0=$EPOCHREALTIME
until [[ -s $NADIR_TRACKING_TRACE && $(tail -n 1 "$NADIR_TRACKING_TRACE") == *"$want" ]]; do
  older_than "$t0" "$STEP_TIMEOUT" &&
    fail "tracking panel shows '$(tail -n 1 "$NADIR_TRACKING_TRACE" 2>/dev/null)', want '$want'"
  sleep 0.2
done
grep -q "0\.00" "$NADIR_TRACKING_TRACE" && fail "the tracking panel showed zeros: $(grep -m1 '0\.00' "$NADIR_TRACKING_TRACE")"
screenshot lost-1024x700
# The banner: a band of the warning red (220, 45, 45) across the top rows.
banner=$(convert "$ART/lost-1024x700.png" -crop "${WIDTH}x40+0+0" -depth 8 rgb:- | python3 -c "
import sys
px = sys.stdin.buffer.read()
print(sum(1 for i in range(0, len(px), 3) if abs(px[i] - 220) < 12 and abs(px[i+1] - 45) < 12 and abs(px[i+2] - 45) < 12))")
((banner >= 5000)) || fail "no ROBOT LOST banner at the top: $banner warning-red px in the top 40 rows (want >= 5000)"
log "robot lost: panel '$(tail -n 1 "$NADIR_TRACKING_TRACE")', banner $banner px"
# The UAV holds over where the robot was last seen, then searches: both archived.
phase() { count "kind = 'robot_search' AND json_extract(data_json, '\$.phase') = '$1'"; }
wait_sql "the UAV holding over the last fix" 1 "$(phase holding)"
wait_sql "a search leg" 1 "$(phase leg)"
log "archive: the UAV held, then flew $(sql "$(phase leg)") search leg(s)"

# --- 3. Ctrl+Q asks; held to confirm, the mission ends and the console quits ---------
key ctrl+q
stays_in Track 1.5 "Ctrl+Q at Track"
screenshot quit-asks-1024x700
hold_key Return 1.5 quits
wait_exit
fps=$(grep -o '[0-9]* FPS' "$ART/nadir.log" | tail -n 1)
log "FPS while tracking (1024x700, Xvfb, software GL): $fps"
outcome=$(sql "SELECT outcome FROM missions WHERE id = $MISSION")
[[ $outcome == interrupted ]] || fail "mission $MISSION outcome '$outcome' after a confirmed quit, want interrupted"
reason=$(sql "SELECT COUNT(*) FROM events WHERE mission_id = $MISSION AND kind = 'operator_decision'
  AND json_extract(data_json, '\$.reason') = 'operator quit'")
[[ $reason -eq 1 ]] || fail "no operator decision with the reason 'operator quit' in the archive"
log "archive: outcome $outcome, reason 'operator quit'"
echo "gui_lost_quit: PASS in $(since "$START") s"
