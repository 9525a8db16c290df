#!/usr/bin/env python3
"""Lip sync without a transcript in Russian and Ukrainian: PocketSphinx's phone loop (English
acoustic model) through the library's eSpeak map, against the track the transcript gives
(bench/RESULTS.md "Lip sync without a transcript, other languages").

Each sentence of accuracy.py's ru/uk corpus is spoken by articula-align-corpus-voice with
another voice, pitch and speed than the aligner's (its RECORDING table, no ramp), then
exported as Rhubarb JSON three ways: with the transcript (eSpeak NG + DTW: the reference,
median phone error ~10 ms on this corpus), without it (the phone loop), and without it with
--aligner dtw (no PocketSphinx: the ROUGH loudness fallback). Per 10 ms frame:
  - talking vs rest: both tracks show rest (X, or no cue), or both show a mouth shape;
  - pose class: both show the same Rhubarb shape (A..H, X).

usage: phone_loop.py BUILD_DIR
"""
import json, os, subprocess, sys, tempfile, wave

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from accuracy import RECORDING, SENTENCES  # noqa: E402


def cues(build, wav, lang, text=None, extra=()):
    out = wav + ".json"
    cmd = [os.path.join(build, "cli", "articula"), "export", "--audio", wav, "--voice", lang,
           "--format", "rhubarb-json", "-o", out, *extra]
    if text:
        cmd += ["--text", text]
    subprocess.run(cmd, check=True, capture_output=True)
    return json.load(open(out))["mouthCues"]


def shape(cs, t):
    for c in cs:
        if c["start"] <= t < c["end"]:
            return c["value"]
    return "X"


def main():
    build = sys.argv[1]
    print("| language | frames | talking vs rest (phone loop) | pose class (phone loop) | "
          "talking vs rest (ROUGH) | pose class (ROUGH) |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for lang in ("ru", "uk"):
            voice, rate, pitch = RECORDING[lang]
            n = 0
            agree = dict(loop=[0, 0], rough=[0, 0])
            for k, text in enumerate(SENTENCES[lang]):
                wav = os.path.join(tmp, f"{lang}{k}.wav")
                subprocess.run([os.path.join(build, "bench", "articula-align-corpus-voice"),
                                voice, str(rate), str(pitch), "1", "1", text, wav,
                                wav + ".tsv"], check=True, capture_output=True)
                with wave.open(wav) as w:
                    seconds = w.getnframes() / w.getframerate()
                ref = cues(build, wav, lang, text)
                tracks = dict(loop=cues(build, wav, lang),
                              rough=cues(build, wav, lang, extra=("--aligner", "dtw")))
                t = 0.005
                while t < seconds:
                    a = shape(ref, t)
                    for name, cs in tracks.items():
                        b = shape(cs, t)
                        agree[name][0] += (a == "X") == (b == "X")
                        agree[name][1] += a == b
                    n += 1
                    t += 0.01
            print(f"| {lang} | {n} | {100 * agree['loop'][0] / n:.1f} % | "
                  f"{100 * agree['loop'][1] / n:.1f} % | {100 * agree['rough'][0] / n:.1f} % | "
                  f"{100 * agree['rough'][1] / n:.1f} % |")


if __name__ == "__main__":
    main()
