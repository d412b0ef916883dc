#!/usr/bin/env python3
# Usage: python3 docs/likeness_trial_fresh.py target/release/facetoon CUTOUTS_DIR LABELS_TSV OUT_DIR [SEED] [N] [CUTOUT_LOG]
# (needs Pillow). CUTOUTS_DIR and LABELS_TSV: the cut-outs `describe_unseen::write_the_cut_outs`
# writes of a set of photos, and the labeller's table (one row per labelled face; docs/fresh_photos.md).
# Each trial shows a character drawn (cartoon style) from a person's cut-out beside five cut-outs,
# that person's and one each of four other people, shuffled; a viewer picks the person. Most people
# of these sets have one photo, so the person's candidate is the photo the character was drawn
# from: a viewer matches a drawing to a face among five, as one would pick a caricature's subject.
# With CUTOUT_LOG (what write_the_cut_outs printed: each cut-out's origin in its photo), the character
# is drawn from the labelled face (`--face-at`, the face's centre in the cut-out), not the cut-out's
# largest face. Writes OUT_DIR/trial_NN.png and, beside OUT_DIR, likeness_key_<OUT_DIR name>.txt.
import csv, os, random, re, subprocess, sys
from PIL import Image, ImageDraw, ImageFont
binary, cuts, labels, out = sys.argv[1:5]
rng = random.Random(int(sys.argv[5]) if len(sys.argv) > 5 else 7)
n = int(sys.argv[6]) if len(sys.argv) > 6 else 20
rows = list(csv.DictReader(open(labels), delimiter="\t"))
os.makedirs(out, exist_ok=True)
font = ImageFont.load_default(size=28)
origins = {}
if len(sys.argv) > 7:
    for line in open(sys.argv[7]):
        m = re.match(r"(\S+\.png) box .* origin \((\d+), (\d+)\)", line)
        if m:
            origins[os.path.basename(m.group(1))] = (int(m.group(2)), int(m.group(3)))
# the same person in several photos, as the labeller's notes say ("same person as X [and Y]",
# "duplicate person of X"; X a cut-out or a photo): never a wrong candidate beside themselves
person = {r["cutout_file"]: r["cutout_file"] for r in rows}
def root(c):
    while person[c] != c:
        c = person[c]
    return c
for r in rows:
    for m in re.finditer(r"(?:same person as|duplicate person of) ([\w ]+?)(?:;|$)", r["note"]):
        for name in m.group(1).split(" and "):
            name = name.strip()
            for q in rows:
                stem = q["cutout_file"].rsplit(".", 1)[0]
                if name in (stem, q["photo_file"].rsplit(".", 1)[0]):
                    person[root(q["cutout_file"])] = root(r["cutout_file"])
picked = rng.sample(rows, min(n, len(rows)))
key = []
W, H = 300, 300
for i, r in enumerate(picked):
    src = f"{cuts}/{r['cutout_file']}"
    ch = f"{out}/char_{i + 1:02d}.png"
    at = []
    if r["cutout_file"] in origins:
        ox, oy = origins[r["cutout_file"]]
        at = ["--face-at", f"{int(r['cx']) - ox},{int(r['cy']) - oy}"]
    subprocess.run([binary, "render", "--face", src, *at, "--style", "plugins/cartoon", "--size", "320",
                    "-o", ch], check=True, capture_output=True)
    others = [q for q in rows if q["photo_file"] != r["photo_file"]
              and root(q["cutout_file"]) != root(r["cutout_file"])]
    cands = [r] + rng.sample(others, 4)
    rng.shuffle(cands)
    sheet = Image.new("RGB", (W + 3 * W + 40, 2 * H + 100), "white")
    c = Image.open(ch).convert("RGB"); c.thumbnail((W + 20, 2 * H))
    sheet.paste(c, (0, 60))
    d = ImageDraw.Draw(sheet)
    d.text((10, 5), "character", fill="black", font=font)
    for k, q in enumerate(cands):
        im = Image.open(f"{cuts}/{q['cutout_file']}").convert("RGB"); im.thumbnail((W - 10, H - 10))
        x = W + 40 + (k % 3) * W
        y = 40 + (k // 3) * (H + 20)
        sheet.paste(im, (x, y + 30))
        d.text((x + 5, y), f"photo {k + 1}", fill="black", font=font)
    sheet.save(f"{out}/trial_{i + 1:02d}.png")
    key.append(f"trial_{i + 1:02d} {r['cutout_file']} answer {cands.index(r) + 1}")
open(f"{out}/../likeness_key_{os.path.basename(out)}.txt", "w").write("\n".join(key) + "\n")
