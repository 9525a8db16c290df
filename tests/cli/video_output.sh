#!/usr/bin/env bash
# The video written by `render -o NAME.mp4` follows the atomic writers' rules (issue 13): its
# temporary file is .NAME.tmp.PID.N (it was .STEM.partial-PID.EXT: not shortened, so a
# 250-byte name failed, and never swept), a kill -9's leftover is swept by the next render
# next to it, and a replaced video keeps its mode.
# Usage: bash video_output.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
lib=$src/tests/data/speech/privet.json
temps() { find "$1" -maxdepth 1 -name '.*.tmp.*' | sort; }
if ! command -v ffmpeg >/dev/null ||
    ! "$articula" render --contact-sheet --library "$lib" --size 32x32 -o "$tmp/probe.png" 2>/dev/null; then
    echo "SKIP: needs ffmpeg and offscreen GL"
    exit 0
fi
render() { "$articula" render "мама" --library "$lib" --size 32x32 "$@"; }

long=$tmp/$(printf 'v%.0s' $(seq 1 246)).mp4  # 250 bytes
render -o "$long" 2>"$tmp/err" || fail "a 250-byte video name: $(cat "$tmp/err")"
[ -s "$long" ] || fail "a 250-byte video name: no video"

echo old >"$tmp/talk.mp4"
chmod 0640 "$tmp/talk.mp4"
render -o "$tmp/talk.mp4" 2>"$tmp/err" || fail "render over talk.mp4: $(cat "$tmp/err")"
[ "$(stat -c %a "$tmp/talk.mp4")" = 640 ] || fail "the replaced video's mode: $(stat -c %a "$tmp/talk.mp4")"
[ "$(head -c 3 "$tmp/talk.mp4" | tr -d '\0')" != old ] || fail "talk.mp4 was not replaced"
ffprobe -v error "$tmp/talk.mp4" 2>/dev/null || ! command -v ffprobe >/dev/null || fail "talk.mp4 is not a video"

# kill -9 while ffmpeg writes: the temporary file stays (nothing can catch SIGKILL) ...
python3 -c 'print("мама " * 3000)' >"$tmp/long.txt"
mkdir -p "$tmp/k"
"$articula" render -f "$tmp/long.txt" --library "$lib" --size 64x64 -o "$tmp/k/talk.mp4" 2>/dev/null &
pid=$!
# The render's ffmpeg (a child of one of its threads), once it runs.
ffmpeg_child() {
    local c
    for c in $(cat /proc/"$pid"/task/*/children 2>/dev/null); do
        [ "$(cat /proc/"$c"/comm 2>/dev/null)" = ffmpeg ] && { echo "$c"; return; }
    done
}
ff=""
for _ in $(seq 1 1000); do
    [ -n "$(temps "$tmp/k")" ] && ff=$(ffmpeg_child) && [ -n "$ff" ] && break
    sleep 0.01
done
kill -9 $pid
wait $pid 2>/dev/null
left=$(temps "$tmp/k")
[ -n "$ff" ] || fail "the render's ffmpeg did not start"
# Its ffmpeg sees the end of its input, finishes the file and exits (a zombie counts as gone:
# a container's init may never reap it). Waiting for the process, not for the file's open
# descriptors: those are not seen while ffmpeg is still being exec'd.
for _ in $(seq 1 200); do
    state=$(awk '{print $3}' /proc/"$ff"/stat 2>/dev/null)
    [ -n "$state" ] && [ "$state" != Z ] || break
    sleep 0.05
done
[ -n "$left" ] || fail "no temporary video while rendering"
case $left in *"/.talk.mp4.tmp.$pid."*) ;; *) fail "the temporary video's name: $left" ;; esac
# ... and the next render of the same video (a minute later: a live writer's file is never
# swept) removes it.
touch -d '2 minutes ago' $left
render -o "$tmp/k/talk.mp4" 2>"$tmp/err" || fail "the next render: $(cat "$tmp/err")"
[ -s "$tmp/k/talk.mp4" ] || fail "the next render wrote no video"
[ -z "$(temps "$tmp/k")" ] || fail "the killed render's temporary video was not swept: $(temps "$tmp/k")"

finish
