#!/usr/bin/env bash
# Writes the fuzz_audio seeds: tiny recordings (50 ms of a tone at 8 kHz, a few hundred bytes;
# the Ogg Vorbis one ~4 KB, its codebooks) in each container and sample format the engine's
# reader meets, made with ffmpeg (scripts/install-deps has it for the video output).
#   fuzz/make_audio_seeds.sh [DIR=fuzz/corpus/fuzz_audio]
set -euo pipefail
dir=${1:-$(dirname "$0")/corpus/fuzz_audio}
mkdir -p "$dir"
tone() { ffmpeg -v error -y -f lavfi -i "sine=frequency=440:sample_rate=8000:duration=${2:-0.05}" "${@:3}" "$dir/$1"; }
tone s16_mono.wav 0.05 -c:a pcm_s16le
tone u8_stereo.wav 0.02 -ac 2 -c:a pcm_u8
tone f32_mono.wav 0.02 -c:a pcm_f32le
tone mono.flac 0.05 -c:a flac
# Without ffmpeg's 8 KB PADDING metadata block (type 1): the last remaining block gets the flag.
python3 - "$dir/mono.flac" <<'PY'
import sys
data = open(sys.argv[1], "rb").read()
pos, blocks = 4, []
while True:
    head, size = data[pos], int.from_bytes(data[pos + 1:pos + 4], "big")
    if head & 0x7F != 1:
        blocks.append(bytearray(data[pos:pos + 4 + size]))
    pos += 4 + size
    if head & 0x80:
        break
for b in blocks:
    b[0] &= 0x7F
blocks[-1][0] |= 0x80
open(sys.argv[1], "wb").write(data[:4] + b"".join(blocks) + data[pos:])
PY
tone mono.ogg 0.05 -c:a libvorbis -q:a 0
tone mono.aiff 0.02 -c:a pcm_s16be
# A WAV whose data chunk promises more than the file holds (the "truncated" refusal).
head -c 200 "$dir/s16_mono.wav" >"$dir/truncated.wav"
# FLACs whose STREAMINFO claims far more than they hold (rate, total frames): the header's
# count once decided the memory (tests/engine/audio/audio_file_fuzz_regression_test.cpp).
claim() {
    python3 - "$dir/mono.flac" "$dir/$1" "$2" "$3" <<'PY'
import sys
d = bytearray(open(sys.argv[1], "rb").read())
bits = int.from_bytes(d[18:26], "big")  # STREAMINFO: rate(20) channels(3) bps(5) frames(36)
bits = (int(sys.argv[3]) << 44) | (bits & (0xFF << 36)) | int(sys.argv[4])
d[18:26] = bits.to_bytes(8, "big")
open(sys.argv[2], "wb").write(d)
PY
}
claim claims_an_hour.flac 48000 170000000
claim claims_over_the_frame_limit.flac 768000 2700000000
