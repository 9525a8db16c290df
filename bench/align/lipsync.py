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
    less the last 40 ms before speech resumes (the mouth's lead, --lead 0.04).

  - closures against PocketSphinx's own phone alignment (pocketsphinx_continuous with the
    en-us acoustic model, a dictionary of its phones and a JSGF grammar of the transcript's
    CMUdict phones, /work/shared/PLATFORM.md section 8; a trained model, not our detector):
    a p or b is hit when the exported cues show the closed shape (A) at the middle of its
    PocketSphinx segment, an m when A shows at 1/4, 1/2 and 3/4 of it; the onset is the start
    of the A cue there against the segment's start (goal: -60 .. +20 ms);
  - words: the shortest aligned word; word starts against PocketSphinx's (its phones grouped
    by the dictionary's counts): median and 95th percentile of the error;
  - real-time factor: the wall time of `export --format rhubarb-json` over the clip's length.

  - phone starts against PocketSphinx's: our final track (`align`), and eSpeak NG + DTW
    (`align --aligner dtw`, what every other language gets) on the same clips, each word's
    phones matched to PocketSphinx's by edit distance (vowels match vowels): median and p95.

usage: lipsync.py BUILD_DIR [--data DIR] [--json] [--check-hits MIN] [--check-phones MED P95]
                  [--check-dtw-phones MED P95] [--no-dtw] [--clips A,B]
"""
import argparse, array, json, resource, math, os, re, statistics, subprocess, sys, tempfile, time, wave

DATA = "/usr/share/pocketsphinx/test/data"
FPS = 24.0
LEAD = 0.04  # export's default --lead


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


MODEL = "/usr/share/pocketsphinx/model/en-us"


def cmudict():
    d = {}
    with open(os.path.join(MODEL, "cmudict-en-us.dict")) as f:
        for line in f:
            w, *ph = line.split()
            d.setdefault(w, ph)
    return d


def pocketsphinx_phones(clip, text, tmp, dictionary):
    """[(word index, phone, start, end)] from PocketSphinx's phone-level forced alignment."""
    words = text.lower().split()
    prons = [dictionary[w] for w in words]
    phones = sorted({p for ph in prons for p in ph})
    pdict, gram = os.path.join(tmp, "phones.dict"), os.path.join(tmp, "g.gram")
    with open(pdict, "w") as f:
        f.writelines(f"{p.lower()} {p}\n" for p in phones)
    with open(gram, "w") as f:
        f.write("#JSGF V1.0;\ngrammar g;\npublic <s> = " +
                " ".join("( " + " ".join(p.lower() for p in ph) + " )" for ph in prons) + ";\n")
    out = subprocess.run(["pocketsphinx_continuous", "-infile", clip, "-hmm",
                          os.path.join(MODEL, "en-us"), "-dict", pdict, "-jsgf", gram,
                          "-time", "yes"], capture_output=True, text=True, check=True).stdout
    segs = []
    for line in out.splitlines():
        f = line.split()
        if len(f) == 4 and not f[0].startswith("<") and re.match(r"^[0-9.]+$", f[1]):
            segs.append((f[0].upper(), float(f[1]), float(f[2]) + 0.01))
    expected = [(k, p) for k, ph in enumerate(prons) for p in ph]
    if [p for _, p in expected] != [p for p, _, _ in segs]:
        sys.exit(f"{clip}: PocketSphinx's phones are not the transcript's")
    return [(k, p, s, e) for (k, p), (_, s, e) in zip(expected, segs)]


def shape_at(cues, t):
    for c in cues:
        if c["start"] <= t < c["end"]:
            return c
    return None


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
    began = time.perf_counter()
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run([os.path.join(build, "cli", "articula"), "export", "--audio", clip,
                        "--text", text, "--voice", "en", "--format", fmt, "-o", out],
                       capture_output=True, text=True)
    export.seconds = time.perf_counter() - began
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    export.cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    if r.returncode != 0:
        sys.exit(f"{clip}: export failed: {r.stderr}")
    m = re.search(r"\((\d+) rhubarb cues", r.stderr)
    return open(out).read(), int(m.group(1)) if m else None


def recognise(build, clip, tmp):
    """The no-transcript export's cues and the words PocketSphinx recognised."""
    out = os.path.join(tmp, "none.json")
    r = subprocess.run([os.path.join(build, "cli", "articula"), "export", "--audio", clip,
                        "--voice", "en", "--format", "rhubarb-json", "-o", out],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{clip}: export without a transcript failed: {r.stderr}")
    m = re.search(r'recognised "([^"]*)"', r.stderr)
    return json.load(open(out))["mouthCues"], (m.group(1) if m else None)


def edit_errors(reference, hypothesis):
    a, b = reference.split(), hypothesis.split()
    d = list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        prev, d[0] = d[0], i
        for j in range(1, len(b) + 1):
            prev, d[j] = d[j], min(d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] != b[j - 1]))
    return d[len(b)], len(a)


def talking_agreement(with_text, without, duration):
    same = total = 0
    t = 0.005
    while t < duration:
        x, y = shape_at(with_text, t), shape_at(without, t)
        same += (x is None or x["value"] == "X") == (y is None or y["value"] == "X")
        total += 1
        t += 0.01
    return same, total


def aligned(build, clip, text, aligner=None):
    """The take's alignment (words, phonemes) of `articula align` (--aligner when given)."""
    cmd = [os.path.join(build, "cli", "articula"), "align", clip, "--text", text, "--voice", "en",
           "--format", "json"]
    if aligner:
        cmd += ["--aligner", aligner]
    r = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return json.loads(r.stdout)["alignment"]


# CMUdict's ARPAbet as eSpeak NG's English mnemonics (pocketsphinx_alignment.cpp's table).
ARPABET_ESPEAK = dict(AA="A:", AE="a", AH="V", AO="O:", AW="aU", AY="aI", B="b", CH="tS", D="d",
                      DH="D", EH="E", ER="3:", EY="eI", F="f", G="g", HH="h", IH="I", IY="i:",
                      JH="dZ", K="k", L="l", M="m", N="n", NG="N", OW="oU", OY="OI", P="p",
                      R="r", S="s", SH="S", T="t", TH="T", UH="U", UW="u:", V="v", W="w", Y="j",
                      Z="z", ZH="Z")


def phone_class(mnemonic):
    """Vowels match each other, a consonant its own letters (eSpeak's stress and length marks,
    variants such as r- or I2, dropped)."""
    core = "".join(c for c in mnemonic if c.isalpha() or c in "@3")
    if not core or core[0] in "aeiouAEIOUV@30":
        return "vowel"
    return core


def phone_start_errors(ps, phonemes):
    """|our start - PocketSphinx's start| of each phone, word by word, the two phone sequences
    matched by edit distance on phone_class (a substitution pairs its positions too; an
    inserted or deleted phone has no counterpart). Seconds."""
    errors = []
    words = sorted({k for k, _, _, _ in ps})
    for k in words:
        ref = [(phone_class(ARPABET_ESPEAK.get(p, p)), s) for kk, p, s, _ in ps if kk == k]
        hyp = [(phone_class(x["phoneme"]), x["start"]) for x in phonemes if x["word"] == k]
        n, m = len(ref), len(hyp)
        d = [[0] * (m + 1) for _ in range(n + 1)]
        for i in range(n + 1):
            d[i][0] = i
        for j in range(m + 1):
            d[0][j] = j
        for i in range(1, n + 1):
            for j in range(1, m + 1):
                d[i][j] = min(d[i - 1][j] + 1, d[i][j - 1] + 1,
                              d[i - 1][j - 1] + (ref[i - 1][0] != hyp[j - 1][0]))
        i, j = n, m
        while i > 0 and j > 0:
            if d[i][j] == d[i - 1][j - 1] + (ref[i - 1][0] != hyp[j - 1][0]):
                errors.append(abs(ref[i - 1][1] - hyp[j - 1][1]))
                i, j = i - 1, j - 1
            elif d[i][j] == d[i - 1][j] + 1:
                i -= 1
            else:
                j -= 1
    return errors


def percentile(sorted_values, q):
    if not sorted_values:
        return 0.0
    return sorted_values[min(len(sorted_values) - 1, int(q * len(sorted_values)))]


def overlap(a, b, c, d):
    return max(0.0, min(b, d) - max(a, c))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--data", default=DATA)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--check-hits", type=float, default=None,
                    help="exit 1 when a clip's closure hit rate is below this (0..1)")
    ap.add_argument("--check-phones", type=float, nargs=2, default=None, metavar=("MEDIAN", "P95"),
                    help="exit 1 when our phone starts against PocketSphinx's exceed these (ms)")
    ap.add_argument("--check-dtw-phones", type=float, nargs=2, default=None,
                    metavar=("MEDIAN", "P95"), help="the same for --aligner dtw")
    ap.add_argument("--no-dtw", action="store_true", help="skip the --aligner dtw measure")
    ap.add_argument("--clips", default="", help="comma-separated clip names (default: all)")
    args = ap.parse_args()
    dictionary = cmudict()
    closures_all, onsets_all, word_errors, shortest, speech_seconds, run_seconds = [], [], [], [], 0.0, 0.0
    failed = []
    wer_errors, agreement = [0, 0], [0, 0]
    cpu_seconds = 0.0
    phone_errors = dict(ours=[], dtw=[])
    closed_or_rest = 0
    total = dict(printed=0, written=0, closures=0, short=0, dat_closures=0, silences=0,
                 open_in_silence=0.0, worst_open=0.0)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, clip, text in clips(args.data):
            if args.clips and name not in args.clips.split(","):
                continue
            doc, printed = export(args.build, clip, text, "rhubarb-json", tmp)
            run_seconds += export.seconds
            cpu_seconds += export.cpu
            cues = json.loads(doc)["mouthCues"]
            ps = pocketsphinx_phones(clip, text, tmp, dictionary)
            hits = 0
            bilabials = [x for x in ps if x[1] in ("P", "B", "M")]
            for _, ph, s0, e0 in bilabials:
                points = [0.5] if ph in ("P", "B") else [0.25, 0.5, 0.75]
                shown = [shape_at(cues, s0 + f * (e0 - s0)) for f in points]
                hit = all(c is not None and c["value"] == "A" for c in shown)
                hits += hit
                closed_or_rest += all(c is not None and c["value"] in ("A", "X") for c in shown)
                if hit:
                    onsets_all.append(shown[len(shown) // 2]["start"] - s0)
            closures_all.append((hits, len(bilabials)))
            heard_cues, heard = recognise(args.build, clip, tmp)
            if heard is None:
                errors_words = (len(text.split()), len(text.split()))
            else:
                errors_words = edit_errors(text, heard)
            wer_errors[0] += errors_words[0]
            wer_errors[1] += errors_words[1]
            with wave.open(clip) as w:
                seconds = w.getnframes() / w.getframerate()
            same, frames = talking_agreement(cues, heard_cues, seconds)
            agreement[0] += same
            agreement[1] += frames
            alignment = aligned(args.build, clip, text)
            words = alignment["words"]
            phone_errors["ours"] += phone_start_errors(ps, alignment["phonemes"])
            if not args.no_dtw:
                phone_errors["dtw"] += phone_start_errors(ps, aligned(args.build, clip, text,
                                                                      "dtw")["phonemes"])
            starts = {}
            for k, _, s0, _ in ps:
                starts.setdefault(k, s0)
            word_errors += [abs(w["start"] - starts[k]) for k, w in enumerate(words) if k in starts]
            shortest.append(min(w["end"] - w["start"] for w in words))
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
            with wave.open(clip) as w:
                speech_seconds += w.getnframes() / w.getframerate()
            rate = hits / len(bilabials) if bilabials else 1.0
            if args.check_hits is not None and rate < args.check_hits:
                failed.append(f"{name}: closure hit rate {rate:.2f} < {args.check_hits}")
            row = dict(clip=name, hits=f"{hits}/{len(bilabials)}", shortest_word=shortest[-1],
                       heard=heard, wer=errors_words[0] / errors_words[1],
                       talking=same / frames,
                       printed=printed, written=len(cues), closures=len(closures),
                       short=len(short), dat_closures=dat_a, silences=len(sil),
                       open_in_silence=sum(opened), worst_open=max(opened, default=0.0))
            rows.append(row)
            for k in total:
                total[k] = max(total[k], row[k]) if k == "worst_open" else total[k] + row[k]
    hits = sum(h for h, _ in closures_all)
    count = sum(n for _, n in closures_all)
    onset_ok = sum(1 for o in onsets_all if -0.06 - 1e-9 <= o <= 0.02 + 1e-9)
    errors = sorted(word_errors)
    summary = dict(closure_hits=hits, closures=count, closed_or_rest=closed_or_rest,
                   hit_rate=hits / count if count else 1.0,
                   onsets_in_window=onset_ok, onsets=len(onsets_all),
                   shortest_word=min(shortest, default=0.0),
                   word_start_median_ms=1000 * statistics.median(errors) if errors else 0.0,
                   word_start_p95_ms=1000 * errors[min(len(errors) - 1, int(0.95 * len(errors)))]
                   if errors else 0.0,
                   speech_seconds=speech_seconds, export_seconds=run_seconds,
                   **{f"phone_start_{name}_{stat}": 1000 * f(sorted(e))
                      for name, e in phone_errors.items()
                      for stat, f in (("median_ms", lambda v: statistics.median(v) if v else 0.0),
                                      ("p95_ms", lambda v: percentile(v, 0.95)))},
                   phone_starts_compared=len(phone_errors["ours"]),
                   phone_starts_compared_dtw=len(phone_errors["dtw"]),
                   export_cpu_seconds=cpu_seconds,
                   wer=wer_errors[0] / wer_errors[1] if wer_errors[1] else 0.0,
                   talking_agreement=agreement[0] / agreement[1] if agreement[1] else 0.0,
                   real_time_factor=run_seconds / speech_seconds if speech_seconds else 0.0)
    for name, limit in (("ours", args.check_phones), ("dtw", args.check_dtw_phones)):
        if limit is not None and (round(summary[f"phone_start_{name}_median_ms"], 1) > limit[0] or
                                  round(summary[f"phone_start_{name}_p95_ms"], 1) > limit[1]):
            failed.append(f"phone starts ({name}) vs PocketSphinx: median "
                          f"{summary[f'phone_start_{name}_median_ms']:.0f} ms, p95 "
                          f"{summary[f'phone_start_{name}_p95_ms']:.0f} ms, over {limit}")
    if args.json:
        print(json.dumps(dict(clips=rows, total=total, summary=summary), indent=1))
    else:
        print_tables(rows, total, summary)
    if failed:
        print("\n".join(failed), file=sys.stderr)
        sys.exit(1)


def print_tables(rows, total, summary):
    print("| clip | closures hit (vs PocketSphinx) | shortest word (s) | cues printed / written "
          "| closures (A) | < 1 frame | in the dat | silences >= 0.1 s | open in them (s) | worst (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    s = summary
    for r in rows + [dict(total, clip="**all**", hits=f"{s['closure_hits']}/{s['closures']}",
                          shortest_word=s["shortest_word"])]:
        print(f"| {r['clip']} | {r['hits']} | {r['shortest_word']:.3f} | {r['printed']} / {r['written']} "
              f"| {r['closures']} | {r['short']} "
              f"| {r['dat_closures']} | {r['silences']} | {r['open_in_silence']:.2f} "
              f"| {r['worst_open']:.2f} |")
    print("\n| clip | recognised without a transcript | WER | talking-vs-rest agreement |")
    print("|---|---|---|---|")
    for r in rows:
        print(f"| {r['clip']} | {r['heard']} | {100 * r['wer']:.0f} % | {100 * r['talking']:.1f} % |")
    print(f"\nwithout a transcript: WER {100 * s['wer']:.1f} %, talking-vs-rest agreement with the "
          f"transcript's track {100 * s['talking_agreement']:.1f} %")
    print(f"\nclosure hit rate {100 * s['hit_rate']:.1f} % ({s['closure_hits']}/{s['closures']}; "
          f"A or the idle X, lips together too: {s['closed_or_rest']}/{s['closures']}); "
          f"onsets of the hit closures within -60..+20 ms: {s['onsets_in_window']}/{s['onsets']}; "
          f"shortest word {1000 * s['shortest_word']:.0f} ms; word starts vs PocketSphinx: median "
          f"{s['word_start_median_ms']:.0f} ms, p95 {s['word_start_p95_ms']:.0f} ms; export "
          f"{s['export_seconds']:.2f} s wall, {s['export_cpu_seconds']:.2f} s CPU for "
          f"{s['speech_seconds']:.1f} s of speech (real-time factor {s['real_time_factor']:.3f} wall, "
          f"{s['export_cpu_seconds'] / s['speech_seconds']:.3f} CPU)")
    print(f"\nphone starts against PocketSphinx's own phone alignment: ours (the final track) "
          f"median {s['phone_start_ours_median_ms']:.0f} ms, p95 {s['phone_start_ours_p95_ms']:.0f} ms "
          f"({s['phone_starts_compared']} phones); eSpeak NG + DTW (--aligner dtw) median "
          f"{s['phone_start_dtw_median_ms']:.0f} ms, p95 {s['phone_start_dtw_p95_ms']:.0f} ms "
          f"({s['phone_starts_compared_dtw']} phones)")


if __name__ == "__main__":
    main()
