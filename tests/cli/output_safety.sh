#!/usr/bin/env bash
# Writes that never harm (issue 13, items 3-5 and 7): Ctrl+C or SIGTERM during `say -o` leaves
# no temporary file and exits 128 + signal; a kill -9's leftover is swept by the next write;
# devices, FIFOs and /dev/stdout are written directly, never replaced; `-` is stdout for every
# command that writes; a file the shell's `>` could not write is refused; the owner and mode
# are kept; a 250-byte name works; every command says exit 3 when it cannot write.
# Device nodes are made with mknod in a temporary directory (a failing build must not
# replace the machine's /dev/null).
# Usage: bash output_safety.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
skip() { echo "SKIP: $*"; }

library_args=()
[ -f "$src/poses/ru.json" ] || library_args=(--library "$src/tests/data/speech/privet.json")
say() { "$articula" say "${library_args[@]}" "$@"; }
temps() { find "$1" -maxdepth 1 -name '.*.tmp.*' | sort; }

# A text long enough that `say` runs for seconds (about 4 s and 100 MB of track; the tests
# stop it early).
python3 -c 'print(("привет мир, " * 40 + "\n") * 60)' >"$tmp/big.txt"

# ---- Item 3: signals -------------------------------------------------------------------------

# Starts `say` on the big text writing to $1, waits (polling) until its temporary file exists.
start_long_say() {
    local out=$1
    # A background job of a script ignores SIGINT; give the program the default action.
    env --default-signal=INT,TERM "$articula" say "${library_args[@]}" -f "$tmp/big.txt" \
        -o "$out" 2>"$tmp/long.err" &
    pid=$!
    for _ in $(seq 1 2000); do
        [ -n "$(temps "$(dirname "$out")")" ] && return 0
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.01
    done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    fail "say -o $out: no temporary file appeared ($(cat "$tmp/long.err"))"
    return 1
}

for sig in INT TERM; do
    mkdir -p "$tmp/sig$sig"
    if start_long_say "$tmp/sig$sig/track.json"; then
        kill -s "$sig" "$pid"
        wait "$pid"
        rc=$?
        expected=$((128 + $(kill -l "$sig")))
        [ "$rc" = "$expected" ] || fail "SIG$sig during say -o: exit $rc, expected $expected"
        left=$(temps "$tmp/sig$sig")
        [ -z "$left" ] || fail "SIG$sig during say -o left $left"
        [ -e "$tmp/sig$sig/track.json" ] && fail "SIG$sig during say -o wrote a partial track"
    fi
done

# kill -9 cannot be caught: the next write next to the same target sweeps the leftover.
mkdir -p "$tmp/kill9"
if start_long_say "$tmp/kill9/track.json"; then
    kill -9 "$pid"
    wait "$pid" 2>/dev/null
    stale=$(temps "$tmp/kill9")
    [ -n "$stale" ] || fail "kill -9: expected a stale temporary file to test the sweep"
    # One written to a moment ago stays (its process may live in another PID namespace).
    say "мир" -o "$tmp/kill9/track.json" 2>"$tmp/err" || fail "say after kill -9: $(cat "$tmp/err")"
    [ "$(temps "$tmp/kill9")" = "$stale" ] || fail "a fresh temporary file was swept"
    touch -d '2 minutes ago' $stale
    say "мир" -o "$tmp/kill9/track.json" 2>"$tmp/err" || fail "say after kill -9: $(cat "$tmp/err")"
    left=$(temps "$tmp/kill9")
    [ -z "$left" ] || fail "the next write did not sweep the stale temporary file $left"
    [ -s "$tmp/kill9/track.json" ] || fail "say after kill -9 wrote no track"
fi

# ---- Item 4: targets that are not regular files ------------------------------------------------

if [ "$(id -u)" = 0 ] && mknod "$tmp/null" c 1 3 2>/dev/null && mknod "$tmp/full" c 1 7; then
    null=$tmp/null full=$tmp/full
else
    null=/dev/null full=/dev/full  # not root: these cannot be replaced anyway
fi
say "мир" -o "$null" 2>"$tmp/err"; rc=$?
[ $rc = 0 ] || fail "say -o $null: exit $rc ($(cat "$tmp/err"))"
[ -c "$null" ] || fail "say -o $null replaced the device with a regular file"
say "мир" -o "$full" 2>"$tmp/err"; rc=$?
[ $rc = 3 ] || fail "say -o $full: exit $rc, expected 3"
grep -q "cannot write $full: .*No space left on device" "$tmp/err" || fail "say -o $full: $(cat "$tmp/err")"
[ -c "$full" ] || fail "say -o $full replaced the device with a regular file"
"$articula" mesh --su 8 --sv 4 -o "$full" 2>"$tmp/err"; rc=$?
[ $rc = 3 ] || fail "mesh -o $full: exit $rc, expected 3 ($(cat "$tmp/err"))"
[ -c "$full" ] || fail "mesh -o $full replaced the device with a regular file"
"$articula" mesh --su 8 --sv 4 -o "$null" 2>"$tmp/err" || fail "mesh -o $null: $(cat "$tmp/err")"
[ -c "$null" ] || fail "mesh -o $null replaced the device"

# A FIFO is written into, not replaced (a reader gets the track).
mkfifo "$tmp/fifo"
timeout 20 cat "$tmp/fifo" >"$tmp/from_fifo" &
reader=$!
say "мир" -o "$tmp/fifo" 2>"$tmp/err" || fail "say -o FIFO: $(cat "$tmp/err")"
[ -p "$tmp/fifo" ] || { fail "say -o FIFO replaced the FIFO"; : >"$tmp/fifo" & }
wait "$reader"
grep -q '"frames"' "$tmp/from_fifo" || fail "the FIFO's reader got no track"

# /dev/stdout is the shell's standard output, with its redirection (>> appends).
echo "first line" >"$tmp/appended"
say "мир" -o /dev/stdout >>"$tmp/appended" 2>"$tmp/err"; rc=$?
[ $rc = 0 ] || fail "say -o /dev/stdout: exit $rc ($(cat "$tmp/err"))"
if [ "$(head -n 1 "$tmp/appended")" = "first line" ] && grep -q '"frames"' "$tmp/appended"; then
    # Only now the pipe case: a writer that replaces would replace /dev/stdout itself.
    "$articula" mesh --su 8 --sv 4 -o /dev/stdout 2>"$tmp/err" | grep -c '^v ' >"$tmp/count"
    [ "$(cat "$tmp/count")" = 32 ] || fail "mesh -o /dev/stdout | ...: $(cat "$tmp/count") vertices"
else
    fail "say -o /dev/stdout >> FILE replaced FILE instead of appending: $(head -c 80 "$tmp/appended")"
fi

# `-` is stdout for every command that writes (render: a still or a contact sheet as PNG; a
# phrase makes a video or many files, so `render TEXT -o -` is a usage error).
cd "$tmp"
"$articula" mesh --su 8 --sv 4 -o - 2>/dev/null >"$tmp/stdout.obj"
[ "$(grep -c '^v ' "$tmp/stdout.obj")" = 32 ] || fail "mesh -o - did not write the mesh to stdout"
lib=$src/tests/data/libraries/small.json
"$articula" merge "$lib" "$lib" -o - 2>"$tmp/err" >"$tmp/merged.json" || fail "merge -o -: $(cat "$tmp/err")"
"$articula" validate "$tmp/merged.json" >/dev/null 2>&1 || fail "merge -o - did not write a library to stdout"
"$articula" retarget "$lib" "$lib" -o - 2>"$tmp/err" >"$tmp/retargeted.json" || fail "retarget -o -: $(cat "$tmp/err")"
"$articula" validate "$tmp/retargeted.json" >/dev/null 2>&1 || fail "retarget -o - did not write a library to stdout"
if "$articula" render --size 32x32 -o "$tmp/probe.png" >/dev/null 2>&1; then
    "$articula" render --size 32x32 -o - 2>"$tmp/err" >"$tmp/still.png" || fail "render -o -: $(cat "$tmp/err")"
    [ "$(head -c 8 "$tmp/still.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] \
        || fail "render -o - did not write a PNG to stdout"
    "$articula" render "мир" --size 32x32 -o - >/dev/null 2>"$tmp/err"; rc=$?
    [ $rc = 2 ] || fail "render TEXT -o -: exit $rc, expected 2 (usage)"
    grep -q "for a phrase, -o must be a video" "$tmp/err" || fail "render TEXT -o -: $(cat "$tmp/err")"
    if command -v ffmpeg >/dev/null; then
        mkfifo "$tmp/video_fifo.mp4"
        "$articula" render "мир" --size 32x32 -o "$tmp/video_fifo.mp4" 2>"$tmp/err"; rc=$?
        [ $rc = 3 ] || fail "render -o FIFO.mp4: exit $rc, expected 3"
        grep -q "cannot write $tmp/video_fifo.mp4: not a regular file" "$tmp/err" \
            || fail "render -o FIFO.mp4: $(cat "$tmp/err")"
        [ -p "$tmp/video_fifo.mp4" ] || fail "render -o FIFO.mp4 replaced the FIFO"
        # SIGTERM while ffmpeg writes the video: its .NAME.tmp.PID.N is removed too.
        mkdir -p "$tmp/video"
        env --default-signal=INT,TERM "$articula" render "${library_args[@]}" -f "$tmp/big.txt" \
            --size 64x64 -o "$tmp/video/talk.mp4" 2>"$tmp/long.err" &
        pid=$!
        for _ in $(seq 1 2000); do
            [ -n "$(find "$tmp/video" -name '.talk.mp4.tmp.*')" ] && break
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.01
        done
        if [ -n "$(find "$tmp/video" -name '.talk.mp4.tmp.*')" ]; then
            kill -TERM "$pid"
            wait "$pid"
            rc=$?
            [ $rc = 143 ] || fail "SIGTERM during render -o talk.mp4: exit $rc, expected 143"
            sleep 0.5  # ffmpeg sees the end of its input and exits
            left=$(find "$tmp/video" -mindepth 1)
            [ -z "$left" ] || fail "SIGTERM during render -o talk.mp4 left $left"
        else
            kill -9 "$pid" 2>/dev/null
            wait "$pid" 2>/dev/null
            fail "render -o talk.mp4: no partial video appeared ($(cat "$tmp/long.err"))"
        fi
    fi
else
    skip "render: no offscreen GL here"
fi
[ -e "$tmp/-" ] && fail "a command created a file named '-'"
cd - >/dev/null

# ---- Item 5: permissions, owner, hard links, long names ------------------------------------------

long=$(printf 'n%.0s' $(seq 1 245)).json  # 250 bytes
say "мир" -o "$tmp/$long" 2>"$tmp/err" || fail "say -o <250-byte name>: $(cat "$tmp/err")"
[ -s "$tmp/$long" ] || fail "no file with a 250-byte name"
"$articula" mesh --su 8 --sv 4 -o "$tmp/$long" 2>"$tmp/err" || fail "mesh -o <250-byte name>: $(cat "$tmp/err")"

say "мир" -o "$tmp/moded.json" 2>/dev/null
chmod 0640 "$tmp/moded.json"
say "мир" -o "$tmp/moded.json" 2>/dev/null
[ "$(stat -c %a "$tmp/moded.json")" = 640 ] || fail "mode not kept: $(stat -c %a "$tmp/moded.json")"

# A replace breaks a hard link (documented): the other name keeps the old content.
echo old >"$tmp/linked.json"
ln "$tmp/linked.json" "$tmp/other_name.json"
say "мир" -o "$tmp/linked.json" 2>/dev/null
[ "$(cat "$tmp/other_name.json")" = old ] || fail "hard link: the other name changed"
grep -q '"frames"' "$tmp/linked.json" || fail "hard link: the target was not written"

as_nobody=()
if [ "$(id -u)" = 0 ] && setpriv --reuid=nobody --regid=nogroup --clear-groups true 2>/dev/null; then
    as_nobody=(setpriv --reuid=nobody --regid=nogroup --clear-groups)
fi
library_file=${library_args[1]:-$src/poses/ru.json}
if [ ${#as_nobody[@]} = 0 ]; then
    skip "owner and permission cases need root and setpriv (running as $(id -un))"
elif ! "${as_nobody[@]}" test -x "$articula" -a -r "$library_file"; then
    # A checkout inside a private directory (mktemp -d, a 0700 home): nobody cannot reach it.
    skip "owner and permission cases: user nobody cannot run $articula or read $library_file"
else
    # As root the owner is kept too.
    say "мир" -o "$tmp/owned.json" 2>/dev/null
    chown nobody:nogroup "$tmp/owned.json"
    chmod 0604 "$tmp/owned.json"
    say "мир" -o "$tmp/owned.json" 2>/dev/null
    [ "$(stat -c %U:%G:%a "$tmp/owned.json")" = nobody:nogroup:604 ] \
        || fail "owner/mode not kept: $(stat -c %U:%G:%a "$tmp/owned.json")"

    # A world-writable directory: nobody may create files there, not replace root's file or
    # a read-only one, as the shell's `>` may not.
    mkdir -m 0777 "$tmp/shared"
    echo "root's" >"$tmp/shared/root.json"
    chmod 0644 "$tmp/shared/root.json"
    echo "read-only" >"$tmp/shared/ro.json"
    chown nobody:nogroup "$tmp/shared/ro.json"
    chmod 0444 "$tmp/shared/ro.json"
    for f in root ro; do
        before=$(cat "$tmp/shared/$f.json")
        "${as_nobody[@]}" "$articula" say "${library_args[@]}" "мир" -o "$tmp/shared/$f.json" 2>"$tmp/err"; rc=$?
        [ $rc = 3 ] || fail "nobody: say -o $f.json: exit $rc, expected 3"
        grep -q "cannot write $tmp/shared/$f.json: Permission denied" "$tmp/err" \
            || fail "nobody: say -o $f.json: $(cat "$tmp/err")"
        [ "$(cat "$tmp/shared/$f.json")" = "$before" ] || fail "nobody replaced $f.json"
        "${as_nobody[@]}" "$articula" mesh --su 8 --sv 4 -o "$tmp/shared/$f.json" 2>"$tmp/err"; rc=$?
        [ $rc = 3 ] || fail "nobody: mesh -o $f.json: exit $rc, expected 3"
        [ "$(cat "$tmp/shared/$f.json")" = "$before" ] || fail "nobody: mesh replaced $f.json"
    done
    # A video is moved into place by a rename: the same refusal, before anything is rendered.
    echo "root's video" >"$tmp/shared/root.mp4"
    "${as_nobody[@]}" "$articula" render "${library_args[@]}" "мир" --size 32x32 \
        -o "$tmp/shared/root.mp4" 2>"$tmp/err"; rc=$?
    [ $rc = 3 ] || fail "nobody: render -o root.mp4: exit $rc, expected 3"
    grep -q "cannot write $tmp/shared/root.mp4: Permission denied" "$tmp/err" \
        || fail "nobody: render -o root.mp4: $(cat "$tmp/err")"
    [ "$(cat "$tmp/shared/root.mp4")" = "root's video" ] || fail "nobody replaced root.mp4"
    "${as_nobody[@]}" "$articula" say "${library_args[@]}" "мир" -o "$tmp/shared/new.json" 2>"$tmp/err" \
        || fail "nobody: a new file in a writable directory: $(cat "$tmp/err")"
fi

# ---- Item 7: mesh's write failure is exit 3, as in every command ----------------------------------
"$articula" mesh --su 8 --sv 4 -o "$tmp/no/such/dir/head.obj" 2>"$tmp/err"; rc=$?
[ $rc = 3 ] || fail "mesh -o into a missing directory: exit $rc, expected 3"
grep -q "cannot write $tmp/no/such/dir/head.obj" "$tmp/err" || fail "mesh write failure: $(cat "$tmp/err")"
"$articula" mesh --su 8 --sv 4 -o "$tmp" 2>"$tmp/err"; rc=$?
[ $rc = 3 ] || fail "mesh -o DIRECTORY: exit $rc, expected 3 ($(cat "$tmp/err"))"

finish
