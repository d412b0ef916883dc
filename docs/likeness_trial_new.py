#!/usr/bin/env python3
# Usage: python3 docs/likeness_trial_new.py target/release/facetoon PHOTOS_DIR OUT_DIR [SEED]
# (needs Pillow). PHOTOS_DIR: the test photos of the deepface package
# (github.com/serengil/deepface, tests/unit/dataset/; img47.jpg, a WebP file, saved as
# img47.png), people facetoon has never seen. Each trial shows a character drawn (cartoon
# style) from one photo of a person beside five other photos: a *different* photo of that
# person and one photo each of four other people, shuffled; a viewer picks the person.
# Writes OUT_DIR/trial_NN.png and, beside OUT_DIR, likeness_key_<OUT_DIR name>.txt.
import sys, os, random, subprocess
from PIL import Image, ImageDraw, ImageFont
binary, photos, out = sys.argv[1], sys.argv[2], sys.argv[3]
rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 7)
# deepface's photos by person (single-person photos only; the first one draws the character)
PEOPLE = {
    "A": ["img1.jpg", "img2.jpg", "img4.jpg", "img5.jpg", "img6.jpg", "img7.jpg", "img10.jpg"],
    "B": ["img3.jpg", "img12.jpg", "img53.jpg", "img54.jpg", "img55.jpg", "img56.jpg"],
    "C": ["img13.jpg", "img14.jpg", "img15.jpg", "img57.jpg", "img58.jpg"],
    "D": ["img16.jpg", "img17.jpg", "img59.jpg", "img61.jpg", "img62.jpg"],
    "E": ["img18.jpg", "img19.jpg", "img67.jpg"],
    "F": ["img20.jpg", "img21.jpg"],
    "G": ["img23.jpg", "img22.jpg"],
    "H": ["img24.jpg", "img25.jpg"],
    "I": ["img26.jpg", "img27.jpg", "img28.jpg", "img42.jpg", "img43.jpg", "img45.jpg", "img46.jpg"],
    "J": ["img29.jpg", "img30.jpg", "img31.jpg", "img32.jpg", "img33.jpg"],
    "K": ["img34.jpg", "img35.jpg", "img36.jpg", "img37.jpg"],
    "L": ["img38.jpg", "img39.jpg", "img40.jpg", "img41.jpg"],
    "M": ["img8.jpg", "img9.jpg", "img48.jpg", "img49.jpg", "img50.jpg", "img51.jpg"],
}
os.makedirs(out, exist_ok=True)
font = ImageFont.load_default(size=28)
people = sorted(PEOPLE)
order = people[:]
rng.shuffle(order)
key = []
W, H = 300, 300
for i, p in enumerate(order):
    src = PEOPLE[p][0]
    ch = f"{out}/char_{p}.png"
    subprocess.run([binary, "render", "--face", f"{photos}/{src}", "--style", "plugins/cartoon",
                    "--size", "320", "-o", ch], check=True, capture_output=True)
    same = rng.choice(PEOPLE[p][1:])
    others = [q for q in people if q != p]
    rng.shuffle(others)
    cands = [(q, rng.choice(PEOPLE[q])) for q in others[:4]] + [(p, same)]
    rng.shuffle(cands)
    sheet = Image.new("RGB", (W + 3 * W + 40, 2 * H + 100), "white")
    c = Image.open(ch).convert("RGB"); c.thumbnail((W + 20, 2 * H))
    sheet.paste(c, (0, 60))
    d = ImageDraw.Draw(sheet)
    d.text((10, 5), "character", fill="black", font=font)
    for k, (q, f) in enumerate(cands):
        im = Image.open(f"{photos}/{f}").convert("RGB"); im.thumbnail((W - 10, H - 10))
        x = W + 40 + (k % 3) * W
        y = 40 + (k // 3) * (H + 20)
        sheet.paste(im, (x, y + 30))
        d.text((x + 5, y), f"photo {k + 1}", fill="black", font=font)
    name = f"{out}/trial_{i + 1:02d}.png"
    sheet.save(name)
    key.append(f"trial_{i + 1:02d} person {p} from {src} same-person photo {same} answer {[q for q, _ in cands].index(p) + 1}")
open(f"{out}/../likeness_key_{os.path.basename(out)}.txt", "w").write("\n".join(key) + "\n")
print(f"{len(key)} trials written to {out}")
