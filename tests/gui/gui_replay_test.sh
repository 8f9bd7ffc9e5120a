#!/usr/bin/env bash
# gui_replay: the console's supervisor mode (nadir --replay) on its own Xvfb,
# over the archive gui_mission left behind: the mission list (a click picks
# the mission, Enter opens it), Space plays, ] and [ step through the events
# in the order the archive recorded them, the overlay is drawn again at
# ChooseSite, operator keys change nothing, at Track the archived nadir frame
# and the tether length are shown, and the archive file is unchanged.
#
# Usage: gui_replay_test.sh BUILD_DIR   (ctest passes ${CMAKE_BINARY_DIR};
# the gui_archive fixture runs gui_mission first). Screenshots go to
# BUILD_DIR/gui-artifacts/replay/. Exit 0 passed, 1 failed, 77 skipped.
# shellcheck source-path=SCRIPTDIR disable=SC2034
set -uo pipefail

TEST=gui_replay
BUILD=$(cd "${1:?usage: gui_replay_test.sh BUILD_DIR}" && pwd)
ARCHIVE=$BUILD/gui-artifacts/mission.db
ART=$BUILD/gui-artifacts/replay
# shellcheck source=gui_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/gui_lib.sh"
gui_setup
[[ -f $ARCHIVE ]] || fail "no archive $ARCHIVE: run gui_mission first (ctest -R gui_ pulls it in)"
DB=$TMP/replay.db
cp "$ARCHIVE" "$DB"
md5_before=$(md5sum <"$DB")
MISSION=$(sql "SELECT id FROM missions WHERE outcome = 'completed' ORDER BY id DESC LIMIT 1")
[[ -n $MISSION ]] || fail "$ARCHIVE holds no completed mission"
events_before=$(sql "SELECT COUNT(*) FROM events")
mapfile -t expected < <(sql "SELECT state FROM events WHERE mission_id = $MISSION
  AND kind = 'state_changed' ORDER BY seq")
log "mission $MISSION: ${#expected[@]} transitions: ${expected[*]}"

# --- 1. The mission list: click the mission, Enter opens it -------------------------
start_xvfb
start_nadir --replay "$DB"
wait_state missions
t0=$EPOCHREALTIME
while :; do  # the row of the mission: its green "completed"
  read -r _ row_y n < <(REGION="0 $WIDTH 0 874" shot list green)
  ((n > 0)) && break
  older_than "$t0" "$STEP_TIMEOUT" && fail "no completed mission in the list on screen"
  sleep 0.3
done
click_at 600 "$row_y"
# Held as a person presses it: the list reads Enter from ImGui's key state,
# which misses a press and release within one frame (xdotool's tap). On a
# loaded machine a frame can outlast the hold, so the press is repeated (as a
# person would press again) until the mission opens.
for attempt in 1 2 3; do
  DISPLAY=$DISP xdotool keydown --window "$WIN" Return || fail "xdotool keydown Return"
  sleep 0.6
  DISPLAY=$DISP xdotool keyup --window "$WIN" Return || fail "xdotool keyup Return"
  t0=$EPOCHREALTIME
  until [[ $(state_of "$(title)") != missions ]] || older_than "$t0" 15; do sleep 0.3; done
  [[ $(state_of "$(title)") != missions ]] && break
  log "Enter press $attempt did not open the mission; pressing again"
done
pointer_away
wait_state Idle
[[ $(title) == "Nadir replay - Idle - mission $MISSION" ]] || fail "replay title '$(title)'"
screenshot replay-start

# --- 2. Space plays, Space pauses ------------------------------------------------
key space
wait_state "${expected[1]}"
key space
log "played to ${expected[1]}, paused"

# --- 3. ] steps through the events: the states come in the recorded order --------
# Each ] goes to the next event; most events (alarms, notes, decisions) keep
# the state, so a press changes the title at most once.
index_of() {
  local i
  for i in "${!expected[@]}"; do [[ ${expected[$i]} == "$1" ]] && echo "$i" && return; done
  echo -1
}
last=$(state_of "$(title)")
i=$(index_of "$last")
((i >= 1)) || fail "paused in '$last', not a state of the mission"
presses=0
checked_choose_site=0
while [[ $last != Done ]]; do
  key bracketright
  presses=$((presses + 1))
  ((presses <= 200)) || fail "200 presses of ] and still in $last"
  t0=$EPOCHREALTIME
  state=$last
  while [[ $state == "$last" ]] && ! older_than "$t0" 0.5; do
    sleep 0.1
    state=$(state_of "$(title)")
  done
  ((presses == 3)) && screenshot replay-jumped  # the event landed on is named
  [[ $state == "$last" ]] && continue
  i=$((i + 1))
  [[ $state == "${expected[$i]:-}" ]] ||
    fail "] went from $last to $state; the archive has ${expected[$i]:-nothing} next"
  log "] x$presses: $state"
  last=$state
  if [[ $state == ChooseSite ]]; then
    # One event on: the site's proposal, and the fused map it was made on,
    # which the operator's screenshot shows.
    key bracketright
    sleep 1
    wait_overlay replay-choose-site
    log "overlay: $TEAL teal px, $RED red px (the captures re-analysed)"
    # The same views as the operator's at that step: the share of teal
    # (largest region) to red (cables) does not depend on the views' scale.
    # Within 40 %: the two screens differ in alarm strip, replay bar (so the
    # scale, and the anti-aliased edges with it) and the hover highlight; a
    # missing overlay, cable or region is far outside that.
    if read -r LIVE_TEAL LIVE_RED <"$BUILD/gui-artifacts/choose-site.counts" 2>/dev/null; then
      python3 -c "import sys; l=$LIVE_TEAL/$LIVE_RED; r=$TEAL/$RED; sys.exit(0 if abs(r-l) <= 0.4*l else 1)" ||
        fail "replayed overlay differs from the operator's: teal/red $TEAL/$RED vs $LIVE_TEAL/$LIVE_RED"
      log "overlay matches the operator's (teal/red $TEAL/$RED vs $LIVE_TEAL/$LIVE_RED)"
    fi
    # Read-only: Enter (accept), K and Ctrl+K (acknowledge) change nothing.
    key Return k ctrl+k
    t0=$EPOCHREALTIME
    while ! older_than "$t0" 1; do
      [[ $(state_of "$(title)") == ChooseSite ]] || fail "Enter in replay left ChooseSite: $(title)"
      sleep 0.2
    done
    checked_choose_site=1
  fi
done
((checked_choose_site)) || fail "the replay never showed ChooseSite"
((i == ${#expected[@]} - 1)) || fail "reached Done after ${expected[$i]}, not at the end"
screenshot replay-done

# --- 4. [ goes back one event: the last decision, still tracking ---------------
key bracketleft
wait_state Track
key bracketright
wait_state Done
log "[ back to Track, ] again to Done"

quit_nadir

# --- 5. At Track the vehicle panel shows what the operator's did -----------------
# The live console traced every change of its vehicle panel with the mission
# time; the replay opened at such a time must draw the same values.
LIVE_TRACE=$BUILD/gui-artifacts/live-vehicle-panel.txt
# A moment with an archived nadir frame (2 a second once tracking): the
# first traced line at least half a second after the first frame.
first_frame=$(sql "SELECT MIN(t_s) FROM frames WHERE mission_id = $MISSION")
[[ -n $first_frame ]] || fail "no nadir frame archived for mission $MISSION"
live_line=$(awk -v t="$first_frame" '$1 >= t + 0.5 && /Robot: on the ground/' "$LIVE_TRACE" | head -n 1)
[[ -n $live_line ]] || fail "no vehicle panel at Track in $LIVE_TRACE"
at=${live_line%% *}
export NADIR_PANEL_TRACE=$ART/replay-vehicle-panel.txt
rm -f "$NADIR_PANEL_TRACE"
start_nadir --replay "$DB" --mission "$MISSION" --at "$at"
t0=$EPOCHREALTIME
until [[ -s $NADIR_PANEL_TRACE ]]; do
  older_than "$t0" "$STEP_TIMEOUT" && fail "the replay drew no vehicle panel"
  sleep 0.2
done
replay_line=$(head -n 1 "$NADIR_PANEL_TRACE")
[[ ${replay_line#* } == "${live_line#* }" ]] ||
  fail "vehicle panel at $at s: replay '${replay_line#* }', live '${live_line#* }'"
[[ ${live_line#* } == *"Tether out: "[1-9]* ]] || fail "live tether at Track: ${live_line#* }"
log "vehicle panel at $at s as the operator saw it: ${replay_line#* }"
# The nadir camera frame archived at that time, with the robot's marker in it.
t0=$EPOCHREALTIME
while :; do
  read -r tag_x tag_y n < <(REGION=$TRACKING shot replay-track-vehicle tag)
  ((n > 0)) && break
  older_than "$t0" "$STEP_TIMEOUT" && fail "the replay at Track shows no archived nadir frame with the marker"
  sleep 0.3
done
log "archived nadir frame at $at s: the marker at ($tag_x, $tag_y) on screen"
quit_nadir
unset NADIR_PANEL_TRACE

# --- 6. The archive is as it was ---------------------------------------------------
[[ $(md5sum <"$DB") == "$md5_before" ]] || fail "the replay changed the archive file"
[[ $(sql "SELECT COUNT(*) FROM events") == "$events_before" ]] || fail "the replay added events"
echo "gui_replay: PASS in $(since "$START") s"
