#!/usr/bin/env python3
"""Lip-sync figures on real speech (issue 21, bench/RESULTS.md "Lip sync on real speech").

The five LibriVox clips and cards/005 of Debian's pocketsphinx-testdata, each with its
transcript, through `articula export --audio CLIP -f TEXT --voice en` (rhubarb-json and dat
at 24 fps). Per clip and in total:
  - cues: the count export prints against the count the JSON holds;
  - closures (shape A): how many, how many shorter than one 24-fps frame, how many the dat
    file keys (a closure the dat drops never shows in Moho);
  - silences: runs of 10 ms frames under the clip's noise floor (its 5th percentile) + 10 dB
    lasting >= 0.1 s; the time inside them the mouth shows neither rest (X) nor a closure (A),
    less the last 60 ms before speech resumes (the mouth's lead, --lead 0.06).

usage: lipsync.py BUILD_DIR [--data DIR] [--json]
"""
import argparse, array, json, math, os, re, subprocess, sys, tempfile, wave

DATA = "/usr/share/pocketsphinx/test/data"
FPS = 24.0
LEAD = 0.06  # export's default --lead


def clips(data):
    out = []
    lines = open(os.path.join(data, "librivox", "transcription")).read().splitlines()
    for line in lines:
        m = re.match(r"<s>\s*(.*?)\s*</s>\s*\((.*)\)", line)
        if m:
            out.append((m.group(2)[-4:], os.path.join(data, "librivox", m.group(2) + ".wav"),
                        m.group(1)))
    out.append(("cards/005", os.path.join(data, "cards", "005.wav"),
                "eight of spades four of clubs seven of hearts"))
    return out


def frame_db(path):
    with wave.open(path) as w:
        rate = w.getframerate()
        data = array.array("h", w.readframes(w.getnframes()))
    hop = rate // 100
    return [10 * math.log10(sum(x * x for x in data[i:i + hop]) / hop / 32768.0 ** 2 + 1e-12)
            for i in range(0, len(data) - hop + 1, hop)]


def silences(db, min_seconds=0.1):
    floor = sorted(db)[len(db) // 20] + 10.0
    runs, start = [], None
    for k, v in enumerate(db + [0.0]):
        if v < floor and start is None:
            start = k
        elif v >= floor and start is not None:
            if (k - start) * 0.01 >= min_seconds:
                runs.append((start * 0.01, k * 0.01))
            start = None
    return runs


def export(build, clip, text, fmt, tmp):
    out = os.path.join(tmp, "cues." + fmt)
    r = subprocess.run([os.path.join(build, "cli", "articula"), "export", "--audio", clip,
                        "--text", text, "--voice", "en", "--format", fmt, "-o", out],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{clip}: export failed: {r.stderr}")
    m = re.search(r"\((\d+) rhubarb cues", r.stderr)
    return open(out).read(), int(m.group(1)) if m else None


def overlap(a, b, c, d):
    return max(0.0, min(b, d) - max(a, c))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--data", default=DATA)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    total = dict(printed=0, written=0, closures=0, short=0, dat_closures=0, silences=0,
                 open_in_silence=0.0, worst_open=0.0)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, clip, text in clips(args.data):
            doc, printed = export(args.build, clip, text, "rhubarb-json", tmp)
            cues = json.loads(doc)["mouthCues"]
            dat, _ = export(args.build, clip, text, "dat", tmp)
            dat_a = sum(1 for line in dat.splitlines()[1:] if line.split()[1] == "A")
            closures = [c for c in cues if c["value"] == "A"]
            short = [c for c in closures if c["end"] - c["start"] < 1.0 / FPS - 0.001]
            db = frame_db(clip)
            clip_end = len(db) * 0.01
            sil = silences(db)
            # The last LEAD seconds of a silence before speech are the mouth's lead (it opens
            # ahead of the sound), not a mouth left open.
            opened = [sum(overlap(s, e - (LEAD if e < clip_end - 0.01 else 0), c["start"], c["end"])
                          for c in cues if c["value"] not in ("X", "A")) for s, e in sil]
            row = dict(clip=name, printed=printed, written=len(cues), closures=len(closures),
                       short=len(short), dat_closures=dat_a, silences=len(sil),
                       open_in_silence=sum(opened), worst_open=max(opened, default=0.0))
            rows.append(row)
            for k in total:
                total[k] = max(total[k], row[k]) if k == "worst_open" else total[k] + row[k]
    if args.json:
        print(json.dumps(dict(clips=rows, total=total), indent=1))
        return
    print("| clip | cues printed / written | closures (A) | < 1 frame | in the dat | "
          "silences >= 0.1 s | open in them (s) | worst (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows + [dict(total, clip="**all**")]:
        print(f"| {r['clip']} | {r['printed']} / {r['written']} | {r['closures']} | {r['short']} "
              f"| {r['dat_closures']} | {r['silences']} | {r['open_in_silence']:.2f} "
              f"| {r['worst_open']:.2f} |")


if __name__ == "__main__":
    main()
