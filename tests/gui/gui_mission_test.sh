#!/usr/bin/env bash
# gui_mission: the real `nadir` console on its own Xvfb, driven through a whole
# simulated mission with real key presses and mouse clicks (xdotool), checked
# on screen (the analysis overlay and the tracking view in screenshots) and in
# the archive (sqlite3); first, that nadir refuses to start without a display.
#
# Usage: gui_mission_test.sh BUILD_DIR   (ctest passes ${CMAKE_BINARY_DIR})
# Screenshots and the console's output go to BUILD_DIR/gui-artifacts/; the
# archive of a passed run is kept there as mission.db (gui_replay reads it),
# that of a failed run as failed.db. Exit 0 passed, 1 failed, 77 skipped (a
# tool missing). NADIR_GUI_STEP_TIMEOUT (seconds, default 60) bounds each wait.
# shellcheck source-path=SCRIPTDIR disable=SC2034
set -uo pipefail

TEST=gui_mission
BUILD=$(cd "${1:?usage: gui_mission_test.sh BUILD_DIR}" && pwd)
ART=$BUILD/gui-artifacts
# shellcheck source=gui_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/gui_lib.sh"
gui_setup
DB=$TMP/gui.db
MISSION=""

# Mission-scoped counts in the archive.
count() { echo "SELECT COUNT(*) FROM events WHERE mission_id = $MISSION AND $1"; }
OPEN_ALARMS="SELECT (SELECT COUNT(DISTINCT json_extract(data_json, '\$.alarm_id')) FROM events
  WHERE mission_id = \$M AND kind = 'alarm_raised') - (SELECT COUNT(*) FROM events
  WHERE mission_id = \$M AND kind = 'alarm_acknowledged')"
open_alarms() { sql "${OPEN_ALARMS//\$M/$MISSION}"; }

# --- 1. No display: a clear refusal that points to the headless CLI -----------
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$NADIR" --db "$TMP/nodisplay.db" 2>&1)
rc=$?
[[ $rc -eq 2 ]] || fail "without a display nadir exited $rc, want 2 (output: $out)"
[[ $out == *nadir-cli* ]] || fail "without a display nadir's message does not name nadir-cli: $out"
log "no display: exit 2: $out"

# --- 2. Our own X server; the console, idle ----------------------------------------
start_xvfb
# The vehicle panel's values as drawn, for gui_replay to compare its replay with.
export NADIR_PANEL_TRACE=$ART/live-vehicle-panel.txt
rm -f "$NADIR_PANEL_TRACE"
start_nadir --db "$DB" --seed 2
wait_state Idle
MISSION=$(title)
MISSION=${MISSION##* mission }
[[ $MISSION =~ ^[0-9]+$ ]] || fail "no mission id in the window title '$(title)'"
log "window $WIN, mission $MISSION"
# Control: without a capture there is no overlay, so the pixel classes must
# stay (nearly) empty on the console's own chrome.
read -r teal red < <(shot idle count)
log "idle screen: $teal teal px, $red red px"
((teal < 300 && red < 10)) || fail "idle screen has overlay colours (teal $teal, red $red): check the thresholds"

# --- 3. Start (Enter); the captures and the rotation run by themselves ---------
key Return
wait_state ChooseSite

# --- 4. Choose site: the overlay is drawn -------------------------------------------
# The overlay textures are uploaded on the frames after the state change:
# poll screenshots until both views show it.
wait_overlay choose-site
log "overlay: $TEAL teal px (largest region), $RED red px (cables) in the scene"
# What the operator saw, for gui_replay to compare its rebuilt view with.
echo "$TEAL $RED" >"$ART/choose-site.counts"

# The recommendation is recorded after the alarms of the comparison: once it
# is in the archive, so are they.
CHOSEN="SELECT COUNT(*) FROM events WHERE mission_id = $MISSION AND kind = 'site_chosen'"
LAST_CHOICE="SELECT json_extract(data_json, '\$.row') || ' ' || json_extract(data_json, '\$.col')
  || ' ' || json_extract(data_json, '\$.recommended') FROM events WHERE mission_id = $MISSION
  AND kind = 'site_chosen' ORDER BY seq DESC LIMIT 1"
wait_sql "the recommended site" 1 "$CHOSEN"
open=$(open_alarms)
acks=$(sql "$(count "kind = 'alarm_acknowledged'")")
log "open alarms: $open"
if ((open > 0)); then
  key k  # the oldest
  wait_sql "K to acknowledge one alarm" $((acks + 1)) "$(count "kind = 'alarm_acknowledged'")"
  [[ $(open_alarms) -eq $((open - 1)) ]] || fail "K acknowledged more than one alarm"
fi
key ctrl+k  # all the others
t0=$EPOCHREALTIME
while (($(open_alarms) > 0)); do
  older_than "$t0" "$STEP_TIMEOUT" && fail "Ctrl+K left $(open_alarms) alarm(s) open"
  sleep 0.2
done
log "alarms acknowledged (K, Ctrl+K)"

# The terrain map (both views fused, the scene's default view) is the one
# the site is chosen on. Click two cells by where the map's grid puts them
# on screen: one beside the recommended site, then the recommended site
# itself; the archive must name exactly those cells.
read -r site_row site_col recommended < <(sql "$LAST_CHOICE")
[[ $recommended == 1 ]] || fail "the mission's first site choice is not its recommendation"
read -r img_w img_h rows cols < <(sql "SELECT json_extract(result_json, '\$.input.width') || ' ' ||
  json_extract(result_json, '\$.input.height') || ' ' || json_extract(result_json, '\$.grid.rows')
  || ' ' || json_extract(result_json, '\$.grid.cols') FROM analyses WHERE mission_id = $MISSION
  AND capture_index = 3")
((img_w > 0 && rows > 0)) || fail "no analysis of the fused map (capture_index 3) in the archive"
# The other cell lies toward the map's middle: the fused map's corners are
# beyond both views (no data, not choosable).
other_row=$((site_row < rows / 2 ? site_row + 2 : site_row - 2))
other_col=$((site_col < cols / 2 ? site_col + 3 : site_col - 3))
click_cell() {  # click_cell ROW COL NAME
  local x=0 y=0 left top w h t0=$EPOCHREALTIME chosen previous=""
  pointer_away  # the last click's tooltip would cover the map
  # The same place in two screenshots in a row: the V presses have been
  # drawn (a slow frame could still show both views).
  while :; do
    read -r x y left top w h < <(shot "$3" cell "$img_w" "$img_h" "$rows" "$cols" "$1" "$2")
    ((x > 0)) && [[ $previous == "$x $y $w $h" ]] && break
    previous="$x $y $w $h"
    older_than "$t0" "$STEP_TIMEOUT" && fail "the terrain map not found on screen"
    sleep 0.5
  done
  chosen=$(sql "$CHOSEN")
  click_at "$x" "$y"
  wait_sql "the click on cell ($1, $2) at ($x, $y)" $((chosen + 1)) "$CHOSEN"
  read -r got_row got_col _ < <(sql "$LAST_CHOICE")
  log "clicked ($x, $y) in the ${w}x$h image at ($left, $top): chose cell ($got_row, $got_col)"
  [[ $got_row == "$1" && $got_col == "$2" ]] ||
    fail "clicking cell ($1, $2) at ($x, $y) chose cell ($got_row, $got_col)"
}
click_cell "$other_row" "$other_col" site-view
click_cell "$site_row" "$site_col" site-chosen
read -r _ _ recommended < <(sql "$LAST_CHOICE")
[[ $recommended == 1 ]] || fail "the recommended cell ($site_row, $site_col) is no longer recommended"
pointer_away


# --- 5. Accept: Enter alone does not lower, held 1.5 s it does; track ---------------
key Return
stays_in ChooseSite 1.5 "a tap of Enter at ChooseSite"
[[ $(sql "$(count "kind = 'site_accepted'")") -eq 0 ]] || fail "a tap of Enter accepted the site"
log "Enter tapped at ChooseSite: still choosing (hold needed)"
hold_key Return 1.5
wait_state Lower
wait_state Track
# Tracking: the nadir camera sees the robot's marker (the archive's track
# samples). Then the Up arrow held for a second drives the robot (0.3 m/s in
# the simulator, cells are about 7 cm): the tracked cell moves by 2 or more,
# or, when the marker is lost on the way, the marker moves in the nadir
# camera frame on screen (the UAV only re-centres over a tracked robot).
DETECTED="SELECT COUNT(*) FROM track_samples WHERE mission_id = $MISSION AND detected = 1
  AND cell_row >= 0"
LAST_CELL="SELECT cell_row || ' ' || cell_col FROM track_samples WHERE mission_id = $MISSION
  AND detected = 1 AND cell_row >= 0 ORDER BY seq DESC LIMIT 1"
tag() {  # tag NAME: the marker's centroid in the nadir frame on screen, "X Y N"
  REGION=$TRACKING shot "$1" tag
}
wait_sql "the robot's marker in the nadir camera" 1 "$DETECTED"
t0=$EPOCHREALTIME
while :; do
  read -r tag_x0 tag_y0 n < <(tag track-before)
  ((n > 0)) && break
  older_than "$t0" "$STEP_TIMEOUT" && fail "no marker in the nadir camera frame on screen"
  sleep 0.3
done
read -r row0 col0 < <(sql "$LAST_CELL")
log "robot at cell ($row0, $col0), its marker at ($tag_x0, $tag_y0) on screen"
DISPLAY=$DISP xdotool keydown --window "$WIN" Up || fail "xdotool keydown Up"
sleep 1  # held for a second
DISPLAY=$DISP xdotool keyup --window "$WIN" Up || fail "xdotool keyup Up"
t0=$EPOCHREALTIME
while :; do
  read -r row1 col1 < <(sql "$LAST_CELL")
  d_row=$((row1 - row0))
  d_col=$((col1 - col0))
  ((d_row * d_row >= 4 || d_col * d_col >= 4)) && break
  read -r tag_x tag_y n < <(tag track)
  moved=$(((tag_x - tag_x0) * (tag_x - tag_x0) + (tag_y - tag_y0) * (tag_y - tag_y0)))
  ((n > 0 && moved >= 15 * 15)) && break
  older_than "$t0" "$STEP_TIMEOUT" &&
    fail "the robot did not drive: cell ($row0, $col0) -> ($row1, $col1), marker ($tag_x0, $tag_y0) -> ($tag_x, $tag_y) on screen"
  sleep 0.3
done
screenshot track
log "drive (Up held 1 s): tracked cell ($row0, $col0) -> ($row1, $col1)"
# The robot's heading from its tag: an arrow on the camera frame and on the
# terrain map, and a heading in the archive's samples.
read -r heading_px < <(REGION=$TRACKING shot track-heading heading)
((heading_px >= 40)) || fail "no heading arrow in the tracking panel ($heading_px px)"
headings=$(sql "SELECT COUNT(*) FROM track_samples WHERE mission_id = $MISSION AND detected = 1
  AND heading_deg IS NOT NULL")
((headings > 0)) || fail "no tracking sample has a heading"
log "heading: $heading_px arrow px in the tracking panel, $headings samples with one"
sql "SELECT * FROM track_samples WHERE mission_id = $MISSION ORDER BY seq" >"$ART/track_samples.txt"

# --- 6. Enter at Track does not finish; Ctrl+Q asks, Esc stays; the hold finishes ---
key Return
stays_in Track 2 "a tap of Enter at Track"
screenshot track-enter-tapped
key ctrl+q
stays_in Track 1.5 "Ctrl+Q at Track"
screenshot track-quit-asks
key Escape
stays_in Track 0.5 "Esc in the quit dialog"
log "Enter tapped at Track: still tracking; Ctrl+Q asked, Esc stayed"
# Were the quit dialog still open, this hold would abort the mission.
hold_key Return 1.5
wait_state Done
screenshot finished

# --- 7. Quit (Ctrl+Q, the mission has ended: no question): exit status 0 ------------
quit_nadir

# --- 8. The archive -------------------------------------------------------------------
outcome=$(sql "SELECT outcome FROM missions WHERE id = $MISSION")
[[ $outcome == completed ]] || fail "mission $MISSION outcome '$outcome', want completed"
transitions=$(sql "SELECT state FROM events WHERE mission_id = $MISSION AND kind = 'state_changed'
  ORDER BY seq" | tr '\n' ' ')
expected=(Capture1 Rotate Capture2 ChooseSite Lower Track Done)
rest=" $transitions"
for s in "${expected[@]}"; do
  [[ $rest == *" $s "* ]] || fail "transitions '$transitions' lack $s in the order ${expected[*]}"
  rest=" ${rest#* "$s" }"
done
[[ $transitions != *Aborted* ]] || fail "the mission was aborted: $transitions"
log "transitions: $transitions"
for what in "started the mission" "accepted the site" "finished the mission"; do
  [[ $(sql "$(count "kind IN ('operator_decision', 'site_accepted') AND text LIKE '%$what%'")") -ge 1 ]] ||
    fail "no decision '$what' in the archive"
done
captures=$(sql "SELECT COUNT(*) FROM captures WHERE mission_id = $MISSION")
analyses=$(sql "SELECT COUNT(*) FROM analyses WHERE mission_id = $MISSION")
samples=$(sql "SELECT COUNT(*) || ' (' || IFNULL(SUM(detected), 0) || ' detected)' FROM track_samples
  WHERE mission_id = $MISSION")
[[ $captures -eq 2 && $analyses -eq 3 ]] || fail "captures $captures, analyses $analyses; want 2 and 3 (the fused map)"
log "archive: outcome $outcome, $captures captures, $analyses analyses, track samples $samples"
cp "$DB" "$ART/mission.db"
echo "gui_mission: PASS in $(since "$START") s"
