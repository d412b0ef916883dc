#!/usr/bin/env python3
# Usage: python3 docs/likeness_trial.py target/release/facetoon OUT_DIR [SEED]  (needs Pillow: pip install pillow)
# Writes OUT_DIR/trial_NN.png and, beside OUT_DIR, likeness_key_<OUT_DIR name>.txt (the answers).
# Likeness trial: each character (drawn from a person's neutral IMM photo) beside five photos
# (the person's smiling photo and four other people's), shuffled; a viewer picks the person.
import sys, os, random, subprocess, glob
from PIL import Image, ImageDraw, ImageFont
binary, out = sys.argv[1], sys.argv[2]
IMM = os.environ.get("IMM", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data", "imm_face_db"))
os.makedirs(out, exist_ok=True)
people = [f"{n:02d}" for n in range(2, 33, 2)]
def photo(p, t):
    return glob.glob(f"{IMM}/{p}-{t}?.jpg")[0]
rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 7)
font = ImageFont.load_default(size=28)
key = []
order = people[:]
rng.shuffle(order)
for i, p in enumerate(order):
    ch = f"{out}/char_{p}.png"
    subprocess.run([binary, "render", "--face", photo(p, 1), "--style", "plugins/cartoon", "--size", "320", "-o", ch], check=True, capture_output=True)
    others = [q for q in people if q != p]
    rng.shuffle(others)
    cands = others[:4] + [p]
    rng.shuffle(cands)
    W, H = 320, 256
    sheet = Image.new("RGB", (W + 3 * W + 40, 2 * H + 100), "white")
    c = Image.open(ch).convert("RGB"); c.thumbnail((2 * W, 2 * H))
    sheet.paste(c, (0, 40))
    d = ImageDraw.Draw(sheet)
    d.text((10, 5), "character", fill="black", font=font)
    for k, q in enumerate(cands):
        im = Image.open(photo(q, 2)).convert("RGB").resize((W, int(W * 480 / 640)))
        x = W + 40 + (k % 3) * W
        y = 40 + (k // 3) * (H + 20)
        sheet.paste(im, (x, y + 24))
        d.text((x + 5, y), f"photo {k + 1}", fill="black", font=font)
    name = f"{out}/trial_{i + 1:02d}.png"
    sheet.save(name)
    key.append(f"trial_{i + 1:02d} person {p} answer {cands.index(p) + 1}")
open(f"{out}/../likeness_key_{os.path.basename(out)}.txt", "w").write("\n".join(key) + "\n")
print("\n".join(key))
