#!/usr/bin/env python3
# Usage: python3 docs/skin_tone_check.py target/release/facetoon CUTOUTS LABELS_TSV CUTOUT_LOG [SKIN_TSV]
# How close the drawn skin's lightness is to what an artist paints for each labelled skin tone
# (README, "Palette"). CUTOUTS, LABELS_TSV, CUTOUT_LOG: the sixth fresh set's cut-outs, labels and
# write_the_cut_outs log (docs/fresh_photos.md); SKIN_TSV (default docs/skin_tones_fresh6.tsv): a
# helper's skin tones by eye, 1 very fair ... 6 dark brown. Renders each labelled face
# (`--face-at`) with FACETOON_DEBUG_PALETTE=1 and reads the sampled and the white-balanced skin;
# "before" is the earlier balance (eye whites made white, gains 0.7-2.5 per channel).
import csv, os, re, subprocess, sys, tempfile
binary, cuts, labels, log = sys.argv[1:5]
skin_tsv = sys.argv[5] if len(sys.argv) > 5 else os.path.join(os.path.dirname(__file__), "skin_tones_fresh6.tsv")
TARGET = {1: 85, 2: 78, 3: 70, 4: 60, 5: 48, 6: 35}
def lin(c):
    c = c / 255
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
def unlin(v):
    v = min(max(v, 0), 1)
    return 255 * (12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055)
def lstar(c):
    y = 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2])
    return 116 * (y ** (1 / 3) if y > 0.008856 else 7.787 * y + 16 / 116) - 16
def before(s, sc, white=(253, 252, 250)):
    return [unlin(lin(s[k]) * min(max(lin(white[k]) / max(lin(sc[k]), 1e-4), 0.7), 2.5)) for k in range(3)]
origin = {}
for line in open(log):
    m = re.match(r"(\S+\.png) box .* origin \((\d+), (\d+)\)", line)
    if m:
        origin[os.path.basename(m.group(1))] = (int(m.group(2)), int(m.group(3)))
tone = {r["cutout_file"]: r["tone"] for r in csv.DictReader(open(skin_tsv), delimiter="\t")}
rows = []
scratch = tempfile.mkdtemp()
for r in csv.DictReader(open(labels), delimiter="\t"):
    f = r["cutout_file"]
    if tone.get(f, "-") == "-":
        continue
    ox, oy = origin.get(f, (0, 0))
    err = subprocess.run([binary, "render", "--face", os.path.join(cuts, f), "--face-at",
                          f"{int(r['cx']) - ox},{int(r['cy']) - oy}", "--size", "48", "-o", os.path.join(scratch, "x.png")],
                         env=dict(os.environ, FACETOON_DEBUG_PALETTE="1"), capture_output=True, text=True).stderr
    num = r"Some\(\[(\d+), (\d+), (\d+)\]\)"
    m = re.search(r"\(sampled\).*?skin: " + num + r".*?sclera: " + num, err)
    w = re.search(r"\(white-balanced\).*?skin: " + num, err)
    drawn = re.search(r"\(drawn skin, tone .*?\): \[(\d+), (\d+), (\d+)\]", err)
    if drawn:
        w = drawn
    if m and w:
        v = list(map(int, m.groups()))
        rows.append((int(tone[f]), v[:3], v[3:], list(map(int, w.groups()))))
for name, pick in [("before", lambda s, sc, d: before(s, sc)), ("now", lambda s, sc, d: d)]:
    e = [abs(lstar(pick(s, sc, d)) - TARGET[t]) for t, s, sc, d in rows]
    dark = [abs(lstar(pick(s, sc, d)) - TARGET[t]) for t, s, sc, d in rows if t >= 4]
    print(f"{name}: {len(rows)} faces, mean |L* - target| {sum(e) / len(e):.1f}, tones 4-6 {sum(dark) / max(len(dark), 1):.1f}")
