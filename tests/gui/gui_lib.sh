# Shared by the GUI tests (sourced): a private Xvfb, the nadir window found by
# its title, waits that poll (never fixed sleeps for a state), screenshots with
# tests/gui/overlay_pixels.py, archive queries, and a failure report that
# keeps what is needed to see what went wrong.
#
# The sourcing script sets TEST (its name), BUILD (the build directory) and
# ART (where screenshots go), then calls gui_setup.
# shellcheck shell=bash disable=SC2034

GUI_LIB_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
NADIR=${NADIR_BIN:-$BUILD/bin/nadir}  # NADIR_BIN: another build, to compare
STEP_TIMEOUT=${NADIR_GUI_STEP_TIMEOUT:-60}  # seconds, for each wait
WIDTH=1600
HEIGHT=900
# The scene panel's columns at 1600 px (ui/layout.cpp: left 22 %, right 24 %)
# down to the status bar (26 px); the alarm strip above it has no teal and no
# pure red, so the rows start at the top.
SCENE="352 1216 0 874"
# The tracking panel's columns, down to below its nadir camera frame (a
# third of the panel's height under the fixed alarm strip): the marker search
# reads only those rows.
TRACKING="1220 1596 0 460"

START=$EPOCHREALTIME
XVFB_PID=""
NADIR_PID=""
WIN=""
DISP=""
DB=""
LAST_TITLE=""
TEAL=0
RED=0

since() { awk -v now="$EPOCHREALTIME" -v t0="$1" 'BEGIN { printf "%.1f", now - t0 }'; }
older_than() { awk -v now="$EPOCHREALTIME" -v t0="$1" -v s="$2" 'BEGIN { exit !(now - t0 > s) }'; }
log() { printf '[%5ss] %s\n' "$(since "$START")" "$*"; }

# Checks the tools (exit 77, skipped, without them), empties ART and makes TMP.
gui_setup() {
  local tool
  for tool in Xvfb xdotool import convert sqlite3 python3 awk md5sum; do
    if ! command -v "$tool" >/dev/null; then
      echo "$TEST: SKIP: $tool is not installed"
      exit 77
    fi
  done
  if [[ ! -x $NADIR ]]; then
    echo "$TEST: FAIL: $NADIR is not built"
    exit 1
  fi
  rm -rf "$ART"
  mkdir -p "$ART"
  TMP=$(mktemp -d "${TMPDIR:-/tmp}/nadir-$TEST.XXXXXX")
  trap gui_cleanup EXIT
  trap 'exit 130' INT TERM
}

gui_cleanup() {
  if [[ -n $NADIR_PID ]] && kill -0 "$NADIR_PID" 2>/dev/null; then
    kill "$NADIR_PID" 2>/dev/null
    wait "$NADIR_PID" 2>/dev/null
  fi
  if [[ -n $XVFB_PID ]]; then
    kill "$XVFB_PID" 2>/dev/null
    wait "$XVFB_PID" 2>/dev/null
  fi
  [[ -n ${TMP:-} ]] && rm -rf "$TMP"
}

fail() {
  echo "$TEST: FAIL: $*"
  if [[ -n $NADIR_PID ]] && kill -0 "$NADIR_PID" 2>/dev/null; then
    local t
    t=$(title)
    echo "$TEST: stuck in '$(state_of "$t")' (window title '$t')"
    screenshot failure && echo "$TEST: screenshot $ART/failure.png"
  elif [[ -n $NADIR_PID ]]; then
    wait "$NADIR_PID" 2>/dev/null
    echo "$TEST: nadir is gone (exit status $?)"
  fi
  if [[ -n $DB && -f $DB ]]; then
    cp "$DB" "$ART/failed.db" 2>/dev/null
    echo "$TEST: archive kept as $ART/failed.db; its last events:"
    sql "SELECT seq, kind, state, text FROM events ORDER BY seq" | tail -n 25 | sed 's/^/  /'
  fi
  if [[ -s $ART/nadir.log ]]; then
    echo "$TEST: last lines of $ART/nadir.log:"
    tail -n 15 "$ART/nadir.log" | sed 's/^/  /'
  fi
  ls "$ART"/*.png >/dev/null 2>&1 && echo "$TEST: screenshots in $ART/"
  exit 1
}

# Our own X server: Xvfb picks a free display itself (-displayfd writes its
# number once the server accepts connections), so tests running side by side
# never probe or share one another's display.
start_xvfb() {
  local numfile=$TMP/xvfb.display t0=$EPOCHREALTIME
  : >"$numfile"
  Xvfb -displayfd 3 -screen 0 "${WIDTH}x${HEIGHT}x24" -nolisten tcp 3>"$numfile" >"$ART/xvfb.log" 2>&1 &
  XVFB_PID=$!
  until [[ $(cat "$numfile") == *[0-9] ]]; do
    kill -0 "$XVFB_PID" 2>/dev/null || fail "Xvfb exited at start (see $ART/xvfb.log)"
    older_than "$t0" 20 && fail "Xvfb gave no display within 20 s (see $ART/xvfb.log)"
    sleep 0.1
  done
  DISP=":$(tr -dc 0-9 <"$numfile")"
  log "Xvfb on $DISP"
}

# start_nadir ARGS...: runs nadir on our display and finds its window.
start_nadir() {
  DISPLAY=$DISP "$NADIR" "$@" --width $WIDTH --height $HEIGHT >"$ART/nadir.log" 2>&1 &
  NADIR_PID=$!
  local t0=$EPOCHREALTIME
  WIN=""
  LAST_TITLE=""
  while :; do
    WIN=$(DISPLAY=$DISP xdotool search --name '^Nadir' 2>/dev/null | head -n 1)
    [[ -n $WIN ]] && break
    kill -0 "$NADIR_PID" 2>/dev/null || fail "nadir exited before its window appeared"
    older_than "$t0" "$STEP_TIMEOUT" && fail "no window named Nadir after ${STEP_TIMEOUT}s"
    sleep 0.2
  done
  # Keep the pointer off the views: tooltips would cover them.
  pointer_away
}

# quit_nadir: Ctrl+Q, then the exit status must be 0.
quit_nadir() {
  key ctrl+q
  wait_exit
}
# wait_exit [STATUS]: nadir exits, with STATUS (default 0).
wait_exit() {
  local t0=$EPOCHREALTIME rc want=${1:-0}
  while kill -0 "$NADIR_PID" 2>/dev/null; do
    older_than "$t0" "$STEP_TIMEOUT" && fail "nadir still running ${STEP_TIMEOUT}s after Ctrl+Q"
    sleep 0.2
  done
  wait "$NADIR_PID"
  rc=$?
  NADIR_PID=""
  WIN=""
  [[ $rc -eq $want ]] || fail "nadir exited $rc after Ctrl+Q, want $want"
  log "quit: exit $rc; $(tail -n 1 "$ART/nadir.log")"
}

title() { [[ -n $WIN ]] && DISPLAY=$DISP xdotool getwindowname "$WIN" 2>/dev/null; }

state_of() {  # "Nadir - Track - mission 1", "Nadir replay - Track - mission 1" -> Track
  local s=${1#Nadir - }
  s=${s#Nadir replay - }
  echo "${s%% - *}"
}

# wait_state STATE: polls the window title until it shows STATE. The timeout
# restarts whenever the title changes (each step gets STEP_TIMEOUT seconds);
# the titles passed on the way are logged.
wait_state() {
  local want=$1 t0=$EPOCHREALTIME t state
  while :; do
    t=$(title)
    state=$(state_of "$t")
    if [[ $t != "$LAST_TITLE" ]]; then
      [[ -n $t ]] && log "window: $t"
      LAST_TITLE=$t
      t0=$EPOCHREALTIME
    fi
    [[ $state == "$want" ]] && return 0
    [[ $state == Aborted && $want != Aborted ]] && fail "the mission was aborted while waiting for $want"
    kill -0 "$NADIR_PID" 2>/dev/null || fail "nadir exited while waiting for $want"
    older_than "$t0" "$STEP_TIMEOUT" && fail "no $want after ${STEP_TIMEOUT}s in ${state:-?}"
    sleep 0.2
  done
}

# Real key presses (X key events) to the window, and the pointer.
key() { DISPLAY=$DISP xdotool key --window "$WIN" "$@" || fail "xdotool key $*"; }
click_at() {  # click_at X Y: move there, let ImGui see the pointer, click
  DISPLAY=$DISP xdotool mousemove --window "$WIN" "$1" "$2" || fail "xdotool mousemove"
  sleep 0.3  # a few frames for ImGui to see the pointer over the widget
  DISPLAY=$DISP xdotool click --window "$WIN" 1 || fail "xdotool click"
}
# hold_key KEY SECONDS [quits]: held as a person holds it (the
# hold-to-confirm); with "quits" the window may be gone before the release.
hold_key() {
  DISPLAY=$DISP xdotool keydown --window "$WIN" "$1" || fail "xdotool keydown $1"
  sleep "$2"
  if [[ ${3:-} == quits ]]; then
    DISPLAY=$DISP xdotool keyup --window "$WIN" "$1" 2>/dev/null
  else
    DISPLAY=$DISP xdotool keyup --window "$WIN" "$1" || fail "xdotool keyup $1"
  fi
}
# stays_in STATE SECONDS WHAT: the title keeps STATE (and nadir runs) for SECONDS.
stays_in() {
  local t0=$EPOCHREALTIME
  while ! older_than "$t0" "$2"; do
    kill -0 "$NADIR_PID" 2>/dev/null || fail "nadir exited after $3"
    [[ $(state_of "$(title)") == "$1" ]] || fail "$3 left $1: $(title)"
    sleep 0.1
  done
}
pointer_away() { DISPLAY=$DISP xdotool mousemove --window "$WIN" 1500 890; }  # status bar: no tooltips

screenshot() { DISPLAY=$DISP import -window root "$ART/$1.png" 2>>"$ART/import.log"; }

# shot NAME MODE [ARGS]: screenshot NAME, then what overlay_pixels.py MODE
# finds in the scene panel (or in REGION when set).
shot() {
  local name=$1 mode=$2
  shift 2
  screenshot "$name" || fail "screenshot $name failed (see $ART/import.log)"
  # shellcheck disable=SC2086
  convert "$ART/$name.png" -depth 8 rgb:- |
    python3 "$GUI_LIB_DIR/overlay_pixels.py" "$mode" $WIDTH $HEIGHT ${REGION:-$SCENE} "$@"
}

# wait_overlay NAME: polls screenshots until the scene shows the analysis
# overlay (teal largest region, red cables); sets TEAL and RED.
wait_overlay() {
  local t0=$EPOCHREALTIME
  while :; do
    read -r TEAL RED < <(shot "$1" count)
    ((TEAL >= 5000 && RED >= 30)) && return 0
    older_than "$t0" "$STEP_TIMEOUT" &&
      fail "no analysis overlay on screen: $TEAL teal px (want >= 5000), $RED red px (want >= 30)"
    sleep 0.3
  done
}

sql() { sqlite3 -batch -noheader -cmd ".timeout 5000" "$DB" "$1" 2>>"$ART/sqlite.log"; }

# wait_sql WHAT MIN QUERY: polls until QUERY's number is at least MIN.
wait_sql() {
  local what=$1 min=$2 query=$3 t0=$EPOCHREALTIME got
  while :; do
    got=$(sql "$query")
    [[ $got =~ ^-?[0-9]+$ ]] && ((got >= min)) && return 0
    kill -0 "$NADIR_PID" 2>/dev/null || fail "nadir exited while waiting for $what"
    older_than "$t0" "$STEP_TIMEOUT" &&
      fail "timed out after ${STEP_TIMEOUT}s waiting for $what (archive: '$got', want >= $min)"
    sleep 0.2
  done
}
