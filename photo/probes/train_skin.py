#!/usr/bin/env python3
"""Trains describe's skin-tone reading (photo/src/probes.rs, `skin_tone`): a ridge regression
of the labelled skin tone (1 very fair ... 6 dark brown, docs/skin_tones*.tsv) on the
L2-normalised face descriptor and six standardised photo measurements (the cheeks' and the
eye whites' CIE Lab, `Features::cheek_lab`, `Features::sclera_lab`).

The inputs come from the labelled sets' dumps (DESCRIBE_DUMP, see train_hair.py), one file
per set named like /tmp/k_fresh4.jsonl:

    python3 photo/probes/train_skin.py /tmp/k_fresh*.jsonl > photo/probes/skin.json

Prints to stderr, left out one set at a time, how far the drawn skin's lightness is from the
lightness an artist paints the labelled tone (L* 85, 78, 70, 60, 48, 35), for the photo's
white-balanced cheeks alone (what facetoon drew before) and with the reading.
Needs numpy, scipy and scikit-learn.
"""
import csv
import json
import os
import sys

import numpy as np
from scipy.stats import spearmanr
from sklearn.linear_model import Ridge

HERE = os.path.dirname(os.path.abspath(__file__))
DOCS = os.path.join(HERE, "..", "..", "docs")
ALPHA = float(os.environ.get("SKIN_ALPHA", "0.3"))
# the photo measurements' weight against the descriptor (their standardised values are
# divided by this before the fit, so a larger scale shrinks them less)
GEOMETRY_SCALE = float(os.environ.get("SKIN_GEOMETRY_SCALE", "0.03"))
# the drawn lightness: this share from the reading's tone, the rest from the photo
READING_SHARE = float(os.environ.get("SKIN_READING_SHARE", "0.85"))
# each face weighs (its rounded tone's share of the faces) ** -BALANCE in the fit: rare
# (dark and very fair) tones would otherwise be pulled toward the common fair ones
BALANCE = float(os.environ.get("SKIN_BALANCE", "1.0"))
TARGET = [(1, 85.0), (2, 78.0), (3, 70.0), (4, 60.0), (5, 48.0), (6, 35.0)]


def target_l(t):
    return float(np.interp(t, [k for k, _ in TARGET], [v for _, v in TARGET]))


def lin(c):
    c = np.asarray(c, float) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def unlin(v):
    v = np.clip(v, 0, 1)
    return 255 * np.where(v <= 0.0031308, 12.92 * v, 1.055 * v ** (1 / 2.4) - 0.055)


def lab_to_lin(lab):
    L, a, b = lab
    fy = (L + 16) / 116
    fx, fz = fy + a / 500, fy - b / 200
    fi = lambda f: f ** 3 if f ** 3 > 216 / 24389 else (116 * f - 16) * 27 / 24389
    x, y, z = fi(fx) * 0.95047, fi(fy), fi(fz) * 1.08883
    return np.array([
        3.2404542 * x - 1.5371385 * y - 0.4985314 * z,
        -0.9692660 * x + 1.8760108 * y + 0.0415560 * z,
        0.0556434 * x - 0.2040259 * y + 1.0572252 * z,
    ])


def lstar_of_lin(v):
    y = 0.2126729 * v[0] + 0.7151522 * v[1] + 0.0721750 * v[2]
    return 116 * np.cbrt(y) - 16 if y > 216 / 24389 else 24389 / 27 * y


def balanced_l(cheek, sclera, white=(253, 252, 250)):
    """The L* of the cheeks after PhotoColors::white_balanced (palette.rs)."""
    c = np.clip(lab_to_lin(cheek), 0, 1)
    c = lin(np.round(unlin(c)))
    lum = lambda v: 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2]
    if sclera is None:
        return lstar_of_lin(c)
    s = lin(np.round(unlin(np.clip(lab_to_lin(sclera), 0, 1))))
    if np.hypot(sclera[1], sclera[2]) > 12 or sclera[0] < 20:
        gain = np.full(3, 1.6)
    else:
        w = lin(white)
        ys, yw = max(lum(s), 1e-4), max(lum(w), 1e-4)
        gain = np.array([np.clip((w[k] / yw) / max(s[k] / ys, 1e-4), 0.92, 1.08)
                         * np.clip(0.55 / ys, 1, 1.6) for k in range(3)])
    v = c * gain
    v = v / max(v.max(), 1.0)
    return lstar_of_lin(lin(np.round(unlin(v))))


def labels():
    out = {}
    for r in csv.DictReader(open(os.path.join(DOCS, "skin_tones.tsv")), delimiter="\t"):
        t = [int(v) for v in (r["tone_1"], r["tone_2"]) if v.isdigit()]
        if t:
            out[r["cutout_file"]] = float(np.mean(t))
    for r in csv.DictReader(open(os.path.join(DOCS, "skin_tones_fresh6.tsv")), delimiter="\t"):
        if r["tone"].isdigit():
            out[r["cutout_file"]] = float(r["tone"])
    return out


def load(paths, tone):
    rows = []
    for path in paths:
        for line in open(path):
            r = json.loads(line)
            name = r["name"].split("/")[-1]
            f = r["features"]
            if name not in tone or r.get("greyscale") or not f.get("descriptor"):
                continue
            if f.get("cheek_lab") is None:
                continue
            rows.append((path, name, tone[name], f))
    return rows


def geometry(f):
    sc = f.get("sclera_lab") or [70.0, 0.0, 0.0]
    return list(f["cheek_lab"]) + list(sc)


def unit(D):
    D = np.asarray(D, float)
    return D / np.linalg.norm(D, axis=1, keepdims=True)


def fit(D, G, y):
    mean, sd = G.mean(0), G.std(0) + 1e-9
    scale = sd / GEOMETRY_SCALE
    X = np.hstack([D, (G - mean) / scale])
    r = np.round(y).astype(int)
    share = np.bincount(r, minlength=7) / len(r)
    w = share[r] ** -BALANCE
    m = Ridge(alpha=ALPHA).fit(X, y, sample_weight=w / w.mean())
    return m, mean, scale


def predict(model, D, G):
    m, mean, scale = model
    return m.predict(np.hstack([D, (G - mean) / scale]))


def main():
    tone = labels()
    rows = load(sys.argv[1:], tone)
    sets = np.array([r[0] for r in rows])
    y = np.array([r[2] for r in rows])
    D = unit([r[3]["descriptor"] for r in rows])
    G = np.array([geometry(r[3]) for r in rows])
    photo_l = np.array([balanced_l(r[3]["cheek_lab"], r[3].get("sclera_lab")) for r in rows])
    want = np.array([target_l(t) for t in y])
    pred = np.zeros(len(y))
    for s in sorted(set(sets)):
        te = sets == s
        pred[te] = predict(fit(D[~te], G[~te], y[~te]), D[te], G[te])
    pred = np.clip(pred, 1, 6)
    drawn = READING_SHARE * np.array([target_l(t) for t in pred]) + (1 - READING_SHARE) * photo_l
    err = lambda l, m=slice(None): np.abs(l[m] - want[m]).mean()
    print(f"{len(y)} faces from {len(set(sets))} sets; tones (rounded) "
          f"{np.bincount(np.round(y).astype(int), minlength=7)[1:].tolist()}", file=sys.stderr)
    for name, l in [("photo alone (before)", photo_l), ("with the reading", drawn)]:
        by = " ".join(f"{t}:{err(l, np.round(y) == t):.1f}" for t in range(1, 7)
                      if (np.round(y) == t).any())
        bal = np.mean([err(l, np.round(y) == t) for t in range(1, 7) if (np.round(y) == t).any()])
        print(f"{name}: mean |L* - target| {err(l):.1f}, over tones {bal:.1f} (by tone {by}); Spearman with the "
              f"tone {spearmanr(l, y)[0]:+.2f}", file=sys.stderr)
    print(f"reading alone: tone within 0.5 for {np.mean(np.abs(pred - y) <= 0.5):.0%}, "
          f"Spearman {spearmanr(pred, y)[0]:+.2f}", file=sys.stderr)
    m, mean, scale = fit(D, G, y)
    json.dump({
        "about": "photo/probes/train_skin.py: ridge regression of the labelled skin tone "
                 "(1-6) on the L2-normalised descriptor and six standardised photo measurements",
        "faces": int(len(y)),
        "weights": m.coef_[:D.shape[1]].tolist(),
        "bias": float(m.intercept_),
        "geometry_weights": m.coef_[D.shape[1]:].tolist(),
        "geometry_mean": mean.tolist(),
        "geometry_scale": scale.tolist(),
    }, sys.stdout)


if __name__ == "__main__":
    main()
