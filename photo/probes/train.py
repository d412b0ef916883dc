#!/usr/bin/env python3
"""Trains describe's appearance probes: logistic regressions on FaceRes's face descriptor
(glasses, facial hair, a woman's hair length, and curly hair).

The descriptor (1024 values, L2-normalised here) is what the face-recognition network sees
of a face; glasses and facial hair show in it more plainly than in any colour statistic.
The training faces are the labelled sets of photo/tests/describe*.rs, read with the
networks and dumped with their labels:

    DESCRIBE_DUMP=/tmp/r_deep.jsonl FACETOON_NEW_DIR=... cargo test --release -p facetoon-photo \
        --test all describe_unseen::describe_on_new -- --ignored --nocapture
    (likewise describe_on_held_out, describe_on_final, describe_on_people_it_has_not_seen,
     describe_on_fresh, describe_on_fresh2 ... describe_on_fresh6, and
     describe::describe_with_networks_on_imm; one file per set)
    python3 photo/probes/train.py /tmp/r_*.jsonl > photo/probes/probes.json

Needs numpy and scikit-learn (pip install numpy scikit-learn). The README gives the
accuracy left out one set at a time, and the fresh set none of these faces come from.
"""
import json
import os
import re
import sys

import numpy as np
from sklearn.linear_model import LogisticRegression

rows, seen = [], set()
for path in sys.argv[1:]:
    for line in open(path):
        r = json.loads(line)
        name = r["name"].split("/")[-1]
        if name in seen or not r["features"].get("descriptor"):
            continue
        seen.add(name)
        r["set"] = path
        rows.append(r)
X = np.array([r["features"]["descriptor"] for r in rows], dtype=np.float64)
X /= np.linalg.norm(X, axis=1, keepdims=True)

glasses = LogisticRegression(C=10, max_iter=10000, class_weight="balanced")
glasses.fit(X, np.array([bool(r["labels"][3]) for r in rows]))
facial = LogisticRegression(C=10, max_iter=10000)
facial.fit(X, np.array([r["labels"][2] for r in rows]))

# facial hair with the face parser's pooled features of the lower face and the upper lip
# (parse.lower_deep, parse.lip_deep; the first FACE_DEEP_USED of each, the first two residual
# stages), standardised and weighted FACE_DEEP_WEIGHT / sqrt(FACE_DEEP_USED) against the
# unit descriptor
FACE_DEEP_USED = 192
FACE_DEEP_WEIGHT = 0.5


def face_parts(r):
    p = r["features"].get("parse") or {}
    lower, lip = p.get("lower_deep"), p.get("lip_deep")
    return (lower[:FACE_DEEP_USED], lip[:FACE_DEEP_USED]) if lower and lip else None


with_face = np.array([face_parts(r) is not None for r in rows])
facial_face = None
if with_face.any():
    k = FACE_DEEP_WEIGHT / np.sqrt(FACE_DEEP_USED)
    parts = [face_parts(r) for r in rows if face_parts(r) is not None]
    Lw = np.array([a for a, _ in parts], dtype=np.float64)
    Mw = np.array([b for _, b in parts], dtype=np.float64)
    scales = []
    for A in (Lw, Mw):
        mean, sd = A.mean(axis=0), A.std(axis=0)
        sd[sd == 0] = 1.0
        scales.append((mean, sd / k))
    Z = np.hstack([X[with_face]] + [(A - m) / s for A, (m, s) in zip((Lw, Mw), scales)])
    yf = np.array([r["labels"][2] for r in rows])[with_face]
    facial_face = LogisticRegression(C=10, max_iter=10000).fit(Z, yf)
    sets_f = np.array([r["set"] for r in rows])[with_face]
    fem = np.array([(r.get("female") or 0) > 0.8 for r in rows])[with_face]
    right = right_d = 0
    for g in sorted(set(sets_f)):
        te = sets_f == g
        zs = []
        for A in (Lw, Mw):
            mean, sd = A[~te].mean(axis=0), A[~te].std(axis=0)
            sd[sd == 0] = 1.0
            zs.append((A - mean) / (sd / k))
        Zg = np.hstack([X[with_face]] + zs)
        pred = LogisticRegression(C=10, max_iter=10000).fit(Zg[~te], yf[~te]).predict(Zg[te])
        pred[fem[te]] = "none"
        right += int((pred == yf[te]).sum())
        Xf = X[with_face]
        pd_ = LogisticRegression(C=10, max_iter=10000).fit(Xf[~te], yf[~te]).predict(Xf[te])
        pd_[fem[te]] = "none"
        right_d += int((pd_ == yf[te]).sum())
    print(
        f"facial hair with the lower face's features: {len(yf)} faces, left out a set at a "
        f"time {right} (the descriptor alone {right_d}; women the sex network is sure of read none)",
        file=sys.stderr,
    )
# a woman's hair length (the faces the sex network reads as women's)
women = np.array(
    [(r.get("female") or 0) > 0.5 and r["labels"][0] in ("short", "medium", "long") for r in rows]
)
female_length = LogisticRegression(C=3, max_iter=10000)
female_length.fit(X[women], np.array([r["labels"][0] for r in rows])[women])

# curly hair, from the labellers' notes (the labels have no texture column): a note that says
# curly, afro, coils or ringlets
CURLY = re.compile(r"curl|afro|coil|ringlet")
curly_y = np.array([bool(CURLY.search((r.get("note") or "").lower())) for r in rows])
curly = LogisticRegression(C=3, max_iter=10000, class_weight="balanced")
curly.fit(X, curly_y)
sets = np.array([r["set"] for r in rows])
p_out = np.zeros(len(rows))
for g in sorted(set(sets)):
    te = sets == g
    m = LogisticRegression(C=3, max_iter=10000, class_weight="balanced").fit(X[~te], curly_y[~te])
    p_out[te] = m.predict_proba(X[te])[:, 1]
flag = p_out > 0.7
print(
    f"curly: {int(curly_y.sum())} of {len(rows)} faces; left out a set at a time, p > 0.7 flags "
    f"{int(flag.sum())}, {int((flag & curly_y).sum())} of them curly; agrees with "
    f"{int((flag == curly_y).sum())} (never curly: {int((~curly_y).sum())})",
    file=sys.stderr,
)

# a receding hairline, from the labellers' notes (the labels have no hairline column): a
# short-haired man's note that says receding, thinning or balding. The inputs are the
# descriptor and four measurements of the forehead and crown (hairline height above the
# brows, 0 when not found; the crown band's hair share; the parsed crown's hair and skin
# shares), standardised and weighted by RECEDING_GEOMETRY_WEIGHT against the unit descriptor
RECEDING = re.compile(r"reced|thinning|balding")
RECEDING_GEOMETRY_WEIGHT = 0.1


def receding_geometry(r):
    f = r["features"]
    return [f.get("hairline_height") or 0.0, f["crown_hair"], f["parse"]["crown"][0], f["parse"]["crown"][1]]


short_men = np.array(
    [r["labels"][0] == "short" and (r.get("female") or 0) < 0.5 and bool(r["features"].get("parse")) for r in rows]
)
G = np.array([receding_geometry(r) if m else [0.0] * 4 for r, m in zip(rows, short_men)])[short_men]
g_mean, g_scale = G.mean(axis=0), G.std(axis=0) / RECEDING_GEOMETRY_WEIGHT
XR = np.hstack([X[short_men], (G - g_mean) / g_scale])
receding_y = np.array([bool(RECEDING.search((r.get("note") or "").lower())) for r in rows])[short_men]
receding = LogisticRegression(C=3, max_iter=10000, class_weight="balanced").fit(XR, receding_y)
rsets = sets[short_men]
r_out = np.zeros(len(receding_y))
for g in sorted(set(rsets)):
    te = rsets == g
    Gt = G[~te]
    m_, s_ = Gt.mean(axis=0), Gt.std(axis=0) / RECEDING_GEOMETRY_WEIGHT
    m = LogisticRegression(C=3, max_iter=10000, class_weight="balanced").fit(
        np.hstack([X[short_men][~te], (Gt - m_) / s_]), receding_y[~te]
    )
    r_out[te] = m.predict_proba(np.hstack([X[short_men][te], (G[te] - m_) / s_]))[:, 1]
names_r = [r["name"].split("/")[-1] for r, m in zip(rows, short_men) if m]
if os.environ.get("RECEDING_FLAGS"):
    for n, p_, y_ in zip(names_r, r_out, receding_y):
        if p_ > 0.6 or y_:
            print(f"{n} p={p_:.2f} noted={y_}", file=sys.stderr)
for t in (0.6, 0.7, 0.8):
    flag = r_out > t
    print(
        f"receding: {int(receding_y.sum())} of {len(receding_y)} short-haired men; left out a set "
        f"at a time, p > {t} flags {int(flag.sum())}, {int((flag & receding_y).sum())} of them "
        f"noted receding",
        file=sys.stderr,
    )

r6 = lambda v: [round(float(x), 6) for x in v]
out = {
    "about": "describe's appearance probes (photo/probes/train.py): logistic regressions "
    "on FaceRes's L2-normalised 1024-value face descriptor",
    "faces": len(rows),
    "glasses": {"weights": r6(glasses.coef_[0]), "bias": round(float(glasses.intercept_[0]), 6)},
    "facial_hair": {
        "classes": [str(c) for c in facial.classes_],
        "weights": [r6(w) for w in facial.coef_],
        "bias": r6(facial.intercept_),
    },
    **(
        {
            "facial_hair_face_faces": int(with_face.sum()),
            "facial_hair_face": {
                "classes": [str(c) for c in facial_face.classes_],
                "weights": [r6(w) for w in facial_face.coef_],
                "bias": r6(facial_face.intercept_),
                "lower_mean": r6(scales[0][0]),
                "lower_scale": r6(scales[0][1]),
                "lip_mean": r6(scales[1][0]),
                "lip_scale": r6(scales[1][1]),
            },
        }
        if facial_face is not None
        else {}
    ),
    "curly_faces": int(curly_y.sum()),
    "curly": {"weights": r6(curly.coef_[0]), "bias": round(float(curly.intercept_[0]), 6)},
    "receding_faces": int(receding_y.sum()),
    "receding": {
        "weights": r6(receding.coef_[0][: X.shape[1]]),
        "bias": round(float(receding.intercept_[0]), 6),
        "geometry_weights": r6(receding.coef_[0][X.shape[1] :]),
        "geometry_mean": r6(g_mean),
        "geometry_scale": r6(g_scale),
    },
    "female_length_faces": int(women.sum()),
    "female_length": {
        "classes": [str(c) for c in female_length.classes_],
        "weights": [r6(w) for w in female_length.coef_],
        "bias": r6(female_length.intercept_),
    },
}
json.dump(out, sys.stdout)
print()
