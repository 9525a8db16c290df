#!/usr/bin/env bash
# --phonemizer espeak: the speech as a WAV (say --wav) and muxed into the video (render), in
# sync with the track: lengths within one frame, the audio onset at the first phoneme, and
# the bilabials' pose held at the frames where they are heard (docs/TRACKS.md, the sync
# rule). Measured on the files: the WAV's samples, ffprobe's streams, the MP4's decoded audio.
# Usage: bash espeak_voice.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
need python3 ffprobe ffmpeg

# The Russian library with this test's provisional eSpeak map, speaking eSpeak by default.
python3 - "$src/poses/ru.json" "$src/tests/data/speech/espeak_ru_map.json" "$tmp/ru.json" <<'PY'
import json, sys
lib = json.load(open(sys.argv[1]))
m = json.load(open(sys.argv[2]))
lib["sound_source"] = "espeak"
lib["espeak"] = {"voice": m["voice"], "phonemes": m["phonemes"]}
json.dump(lib, open(sys.argv[3], "w"), ensure_ascii=False)
PY
lib=$tmp/ru.json
text="Съешь же ещё этих мягких французских булок"

if ! "$articula" say "а" --library "$lib" -o /dev/null 2>"$tmp/err"; then
    if grep -q "built without eSpeak NG" "$tmp/err"; then
        echo "SKIP: articula was built without eSpeak NG"; exit 0
    fi
    cat "$tmp/err"; fail "say with the espeak library failed"
fi

# 1. say --wav (the library's sound_source picks espeak): the WAV lasts as long as the track.
"$articula" say "$text" --library "$lib" -o "$tmp/track.json" --wav "$tmp/speech.wav" \
    2>"$tmp/err" || { cat "$tmp/err"; fail "say --wav exited $?"; }
grep -q "wrote $tmp/speech.wav" "$tmp/err" || fail "say does not say it wrote the WAV"
grep -q "no pose for eSpeak phoneme" "$tmp/err" && fail "the map leaves phonemes unmapped: $(cat "$tmp/err")"

python3 - "$tmp/track.json" "$tmp/speech.wav" >"$tmp/wavcheck" <<'PY' || fail "WAV vs track: $(cat "$tmp/wavcheck")"
import json, sys, wave, struct
track = json.load(open(sys.argv[1]))
w = wave.open(sys.argv[2])
rate, n = w.getframerate(), w.getnframes()
assert w.getnchannels() == 1 and w.getsampwidth() == 2, "not 16-bit mono"
samples = struct.unpack("<%dh" % n, w.readframes(n))
frame = 1.0 / track["fps"]
wav_seconds = n / rate
assert abs(wav_seconds - track["duration"]) <= frame, \
    "WAV %.4f s, track %.4f s" % (wav_seconds, track["duration"])
letters = [s for s in track["sounds"] if s["kind"] == "letter"]
assert all("phoneme" in s for s in letters), "letter sounds without a phoneme"
onset = next(i for i, s in enumerate(samples) if abs(s) > 0.02 * 32768) / rate
first = letters[0]["start"]
assert abs(onset - first) <= frame, "audio onset %.4f s, first phoneme %.4f s" % (onset, first)
# The sync rule from the track: at every frame inside a closure's interval the muscles are
# those of its pose alone (the same at every such frame of the same pose).
held = {}
closures = [s for s in track["sounds"] if s.get("closure")]
assert len(closures) >= 2, "expected the closures of 'мягких' and 'булок'"
seen = 0
for s in closures:
    inside = [f for f in track["frames"] if s["start"] <= f["t"] < s["end"]]
    if s["end"] - s["start"] >= frame:
        assert inside, "no frame inside %s at %.3f" % (s["phoneme"], s["start"])
    for f in inside:
        ref = held.setdefault(s["key"], f["muscles"])
        assert f["muscles"] == ref, "%s at t=%s is not its pose alone" % (s["key"], f["t"])
        seen += 1
assert seen >= len(closures) - 1, "only %d closed frames for %d closures" % (seen, len(closures))
print("onset %.4f first phoneme %.4f wav %.4f track %.4f closed frames %d of %d closures"
      % (onset, first, wav_seconds, track["duration"], seen, len(closures)))
PY
cat "$tmp/wavcheck"

# 2. Usage: the letters source has no audio; eSpeak times its own pauses.
"$articula" say "мама" --library "$lib" --phonemizer letters -o /dev/null --wav "$tmp/x.wav" 2>"$tmp/err"
[ $? = 2 ] || fail "--wav with letters must exit 2"
grep -q "no audio" "$tmp/err" || fail "the --wav error says why: $(cat "$tmp/err")"
[ -e "$tmp/x.wav" ] && fail "no WAV for letters"
"$articula" say "мама" --library "$lib" --pause-word 0.3 -o /dev/null 2>"$tmp/err"
[ $? = 2 ] || fail "--pause-word with espeak must exit 2"
"$articula" say "мама" --library "$src/tests/data/speech/privet.json" --phonemizer espeak \
    -o /dev/null 2>"$tmp/err"
[ $? = 1 ] || fail "a library without an eSpeak map must exit 1"
grep -q 'no "espeak" settings' "$tmp/err" || fail "the missing map is named: $(cat "$tmp/err")"

# 3. render: an H.264 video and an AAC audio stream of the same length (within one frame),
# the audio onset where the WAV's is.
"$articula" render "$text" --library "$lib" --phonemizer espeak -o "$tmp/ru.mp4" --size 160x160 \
    2>"$tmp/err" || { cat "$tmp/err"; fail "render exited $?"; }
ls -a "$tmp" | grep -q -e partial -e '\.audio-' && fail "temporary files were left behind"
ffprobe -v error -show_entries stream=codec_type,codec_name,duration,nb_frames -of json \
    "$tmp/ru.mp4" >"$tmp/probe.json" || fail "ffprobe failed"
ffmpeg -v error -i "$tmp/ru.mp4" -map 0:a -f s16le -ac 1 -ar 22050 "$tmp/audio.raw" \
    || fail "cannot decode the video's audio"
python3 - "$tmp/probe.json" "$tmp/track.json" "$tmp/audio.raw" >"$tmp/mp4check" <<'PY' || fail "MP4: $(cat "$tmp/mp4check")"
import json, sys, struct
streams = json.load(open(sys.argv[1]))["streams"]
track = json.load(open(sys.argv[2]))
kinds = sorted((s["codec_type"], s["codec_name"]) for s in streams)
assert kinds == [("audio", "aac"), ("video", "h264")], kinds
frame = 1.0 / track["fps"]
video = next(s for s in streams if s["codec_type"] == "video")
audio = next(s for s in streams if s["codec_type"] == "audio")
v, a = float(video["duration"]), float(audio["duration"])
assert abs(v - a) <= frame, "video %.4f s, audio %.4f s" % (v, a)
frames = int(video["nb_frames"])
assert frames == int(track["duration"] * track["fps"] + 1e-9) + 1, "%d frames" % frames
raw = open(sys.argv[3], "rb").read()
samples = struct.unpack("<%dh" % (len(raw) // 2), raw)
onset = next(i for i, s in enumerate(samples) if abs(s) > 0.02 * 32768) / 22050
first = next(s for s in track["sounds"] if s["kind"] == "letter")["start"]
# The first phoneme's video frame is round(first * fps); the audio must start within it.
assert abs(onset - first) <= frame, "MP4 audio onset %.4f s, first phoneme %.4f s" % (onset, first)
print("video %.4f s (%d frames) audio %.4f s onset %.4f first phoneme %.4f" % (v, frames, a, onset, first))
PY
cat "$tmp/mp4check"

# 4. PNG frames cannot carry sound: said, not silent.
"$articula" render "мама" --library "$lib" -o "$tmp/f/%03d.png" --size 32x32 2>"$tmp/err" \
    || fail "PNG frames with espeak failed"
grep -q "carry no sound" "$tmp/err" || fail "PNG frames: no note about the sound"

finish
