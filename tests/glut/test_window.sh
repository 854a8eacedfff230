#!/bin/sh
# Real windows under Xvfb.  Each program runs in a window at the screen's
# top left corner, writes the framebuffer hgl rendered (hglWriteColorBuffer),
# and keeps showing it; a screenshot of the screen (xwd -root) must show the
# same pixels there.  Tolerance: a channel may differ by 2, in at most 0.1%
# of the pixels (the picture goes to the system's GL as an RGBA8 texture
# drawn with GL_NEAREST, so it is exact in practice).
#
#  - hgl-gears (GLUT) with vsync off (HGL_VSYNC=0);
#  - hgl-cube (hgl's presenter API) with vsync on;
#  - window_input (GLUT): with xdotool, keys, special keys, modifiers,
#    mouse buttons, the wheel, motion, entry, a resize asked by the program
#    (glutReshapeWindow) and one made from outside, the framebuffer after
#    the resize, and the frame rate in the title.  Without xdotool that
#    part is skipped with a message.
#
# Usage: test_window.sh IMGCMP GEARS CUBE WINDOW_INPUT
# Exit 77 (skipped) without Xvfb or xwd.
set -u
imgcmp=$1
gears=$2
cube=$3
input=$4

skip() { echo "SKIP: $*"; exit 77; }
command -v Xvfb >/dev/null 2>&1 || skip "Xvfb is not installed (apt-get install xvfb)"
command -v xwd >/dev/null 2>&1 || skip "xwd is not installed (apt-get install x11-apps)"

work=$(mktemp -d)
xpid=
ppid_=
cleanup() {
    [ -n "$ppid_" ] && kill "$ppid_" 2>/dev/null
    [ -n "$xpid" ] && kill "$xpid" 2>/dev/null
    rm -rf "$work"
}
trap cleanup EXIT

Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xpid=$!
for _ in $(seq 100); do
    [ -s "$work/display" ] && break
    sleep 0.05
done
[ -s "$work/display" ] || { cat "$work/xvfb.log"; skip "Xvfb did not start"; }
DISPLAY=:$(head -n 1 "$work/display")
export DISPLAY
unset HGL_HEADLESS HGL_FRAMES HGL_OUTPUT HGL_OUTPUT_PATTERN HGL_HOLD
# The programs run the system's GL (Mesa, X11): leaks inside those are not
# hgl's, so a sanitized build does not look for leaks here.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok: $*"; }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

wait_file() { # wait_file FILE: up to 10 s
    for _ in $(seq 200); do
        [ -s "$1" ] && return 0
        sleep 0.05
    done
    return 1
}

# shot NAME FRAMEBUFFER: the screen's top left corner against the framebuffer
# (several tries over about five seconds: on a loaded machine the X server
# may still be drawing the last swap, or the program still answering the
# expose it missed while it loaded the image module to write FRAMEBUFFER).
shot() {
    for try in 1 2 3 4 5 6 7 8 9 10; do
        sleep 0.5
        xwd -root -silent >"$work/$1.xwd"
        if "$imgcmp" "$2" "$work/$1.xwd" --offset 0,0 --tol 2 --max-frac 0.001 \
            --diff "$work/$1-diff.ppm"; then
            ok "$1: the window shows hgl's framebuffer"
            return 0
        fi
        echo "(try $try)"
    done
    bad "$1: the window does not show hgl's framebuffer"
}

# run_shot NAME FB COMMAND...: a program that writes FB after its last frame
# and holds it on screen.
run_shot() {
    name=$1
    fb=$2
    shift 2
    "$@" >"$work/$name.log" 2>&1 &
    ppid_=$!
    if wait_file "$fb"; then
        shot "$name" "$fb"
    else
        bad "$name: no framebuffer written"
        cat "$work/$name.log"
    fi
    kill "$ppid_" 2>/dev/null
    wait "$ppid_" 2>/dev/null
    ppid_=
}

HGL_VSYNC=0 run_shot gears "$work/gears.ppm" \
    "$gears" --frames 8 --output "$work/gears.ppm" --hold 20 -geometry 240x200+0+0
run_shot cube "$work/cube.ppm" \
    "$cube" --frames 8 --output "$work/cube.ppm" --hold 20 --pos 0,0 --size 200x160

if ! command -v xdotool >/dev/null 2>&1; then
    echo "SKIP (part): xdotool is not installed: no keyboard, mouse and resize checks"
    echo "$pass passed, $fail failed"
    [ "$fail" -eq 0 ]
    exit
fi

log=$work/input.log
INPUT_DUMP=$work/input.ppm "$input" >"$log" 2>&1 &
ppid_=$!

# expect LINE: wait up to 5 s for LINE in the program's output.
expect() {
    for _ in $(seq 100); do
        grep -qx "$1" "$log" && { ok "input: $1"; return 0; }
        sleep 0.05
    done
    bad "input: no line '$1'"
    return 1
}

expect "reshape 160 120 160 120"
expect "visibility 1 0 0 0"
expect "ready 160 120 0 0"
xdotool mousemove 30 40
expect "passive 30 40 0 0"
xdotool key a
expect "key 97 30 40 0"
expect "keyup 97 30 40 0"
xdotool key shift+b
expect "key 66 30 40 1"
xdotool key ctrl+c
expect "key 3 30 40 2"
xdotool key Escape
expect "key 27 30 40 0"
xdotool key Return
expect "key 13 30 40 0"
xdotool key F1
expect "special 1 30 40 0"
expect "specialup 1 30 40 0"
xdotool key shift+Left
expect "special 100 30 40 1"
xdotool click 1
expect "mouse 0 0 30 40"
expect "mouse 0 1 30 40"
xdotool click 3
expect "mouse 2 0 30 40"
xdotool click 4
expect "mouse 3 0 30 40"
xdotool mousedown 1 mousemove 50 60 mouseup 1
expect "motion 50 60 0 0"
xdotool mousemove 300 300
expect "entry 0 0 0 0"
xdotool mousemove 30 40
expect "entry 1 0 0 0"
xdotool key r
expect "reshape 180 100 180 100"
xdotool key w
if expect "dumped 180 100 0 0"; then
    shot resized "$work/input.ppm"
fi
win=$(xdotool search --name '^window_input' | head -n 1)
if [ -n "$win" ]; then
    xdotool windowsize "$win" 150 90
    expect "reshape 150 90 150 90"
    rm -f "$work/input.ppm"
    xdotool key w
    expect "dumped 150 90 0 0" && shot resized-outside "$work/input.ppm"
    sleep 1.2 # the title's frame rate is measured over a second
    if xdotool getwindowname "$win" | grep -q '^window_input (.* fps)$'; then
        ok "the title shows the frame rate: $(xdotool getwindowname "$win")"
    else
        bad "the title shows no frame rate: $(xdotool getwindowname "$win")"
    fi
else
    bad "no window named window_input"
fi
xdotool key q
for _ in $(seq 100); do
    kill -0 "$ppid_" 2>/dev/null || break
    sleep 0.05
done
if wait "$ppid_"; then ok "input: q ends the program with status 0"; else bad "input: exit status"; fi
ppid_=
# Keys reported once each: nothing typed twice by GLFW's key and text input.
for k in 97 66 3 27 13; do
    n=$(grep -c "^key $k " "$log")
    if [ "$n" -eq 1 ]; then ok "input: key $k reported once"; else bad "input: key $k reported $n times"; fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
