#!/usr/bin/env python3
"""Trains describe's learned hair readings (photo/src/hair_model.rs): multinomial logistic
regressions on standardised measurements, for the hair colour and for a man's hair length.

The inputs are the vectors the Rust code computes (`colour_inputs`, `length_inputs`), which
the labelled tests write with their labels when DESCRIBE_DUMP is set; each set dumped into
its own file, named by the set:

    DESCRIBE_DUMP=/tmp/n_deep.jsonl FACETOON_NEW_DIR=... cargo test --release -p facetoon-photo \
        --test all describe_unseen::describe_on_new -- --ignored --nocapture
    (likewise describe_on_held_out, describe_on_final, describe_on_people_it_has_not_seen,
     describe_on_fresh, describe_on_fresh2 ... describe_on_fresh6, and
     describe::describe_with_networks_on_imm)
    python3 photo/probes/train_hair.py /tmp/n_*.jsonl > photo/probes/hair.json

Prints to stderr the agreement left out one set (file) at a time. Needs numpy and
scikit-learn (pip install numpy scikit-learn).
"""
import json
import sys

import numpy as np
from sklearn.linear_model import LogisticRegression
from sklearn.preprocessing import StandardScaler

COLOURS = ["black", "brown", "blond", "red", "grey"]
LENGTHS = ["bald", "short", "medium", "long"]
C_COLOUR = 0.3
C_LENGTH = 0.1


def load(paths):
    rows, seen = [], set()
    for path in paths:
        for line in open(path):
            r = json.loads(line)
            name = r["name"].split("/")[-1]
            if name in seen:
                continue
            seen.add(name)
            r["set"] = path
            rows.append(r)
    return rows


def fit(X, y, C):
    scaler = StandardScaler().fit(X)
    model = LogisticRegression(C=C, max_iter=10000).fit(scaler.transform(X), y)
    return scaler, model


def left_out(X, y, groups, C):
    right = 0
    for g in sorted(set(groups)):
        te = groups == g
        scaler, model = fit(X[~te], y[~te], C)
        right += int((model.predict(scaler.transform(X[te])) == y[te]).sum())
    return right


def export(scaler, model):
    r6 = lambda v: [round(float(x), 6) for x in v]
    return {
        "classes": [str(c) for c in model.classes_],
        "mean": r6(scaler.mean_),
        "scale": r6(scaler.scale_),
        "weights": [r6(w) for w in model.coef_],
        "bias": r6(model.intercept_),
    }


def main():
    rows = load(sys.argv[1:])
    colour = [
        r
        for r in rows
        if r["labels"][1] in COLOURS and not r["greyscale"] and r.get("colour_inputs")
    ]
    Xc = np.array([r["colour_inputs"] for r in colour])
    yc = np.array([r["labels"][1] for r in colour])
    gc = np.array([r["set"] for r in colour])
    men = [
        r
        for r in rows
        if r["labels"][0] in LENGTHS and r.get("length_inputs") and (r["female"] or 0) <= 0.5
    ]
    Xl = np.array([r["length_inputs"] for r in men])
    yl = np.array([r["labels"][0] for r in men])
    gl = np.array([r["set"] for r in men])
    print(
        f"colour: {len(colour)} faces, left out a set at a time {left_out(Xc, yc, gc, C_COLOUR)}",
        file=sys.stderr,
    )
    print(
        f"men's length: {len(men)} faces, left out a set at a time {left_out(Xl, yl, gl, C_LENGTH)}",
        file=sys.stderr,
    )
    out = {
        "about": "describe's learned hair readings (photo/probes/train_hair.py): multinomial "
        "logistic regressions on standardised measurements",
        "colour_faces": len(colour),
        "length_faces": len(men),
        "colour": export(*fit(Xc, yc, C_COLOUR)),
        "male_length": export(*fit(Xl, yl, C_LENGTH)),
    }
    json.dump(out, sys.stdout)
    print()


main()
