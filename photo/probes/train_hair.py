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

Each file is named TAG_SET.jsonl, SET as in docs/hair_colours.tsv (deep, held, final, shared,
imm, fresh, fresh2, ...): the hair colours are taken from that file's second labels where it
has them (written by one rule, docs/hair_colours.md; where its two labellers differ, the one
that agrees with the set's own label), the set's own labels elsewhere. With
`--lengths-from FILE` the length classifiers are copied from FILE (an earlier hair.json)
instead of refitted. With `--quick` the left-out counts are not printed (they refit
everything once per set and take most of the time).

Where the dumps hold the face parser's pooled features of the hair (`parse.hair_deep`), a
colour probe on them is fitted and its log-probabilities join the colour classifier's inputs
(`colour_deep` in the output; describe falls back to `colour_parse` without them).

Prints to stderr the agreement left out one set (file) at a time. Needs numpy and
scikit-learn (pip install numpy scikit-learn).
"""
import csv
import json
import os
import sys

import numpy as np
from sklearn.decomposition import PCA
from sklearn.linear_model import LogisticRegression
from sklearn.preprocessing import StandardScaler

COLOURS = ["black", "brown", "blond", "red", "grey"]
LENGTHS = ["bald", "short", "medium", "long"]
C_COLOUR = 0.3
C_LENGTH = 0.1
# the length of every face with the face parser's inputs
C_LENGTH_PARSE = 0.1
# with the face descriptor, the colour classifier also weighs a colour probe's
# log-probabilities (a logistic regression on the L2-normalised descriptor, C_PROBE) and the
# descriptor's first principal components
DESCRIPTOR_COMPONENTS = 8
C_PROBE = 3.0
C_COLOUR_DESCRIPTOR = 0.1
# with the face parser's own features of the hair (`parse.hair_deep`, 960 values), a second
# colour probe: a logistic regression on them standardised, whose log-probabilities (out of
# fold while training) join the inputs
C_HAIR_PROBE = 0.01


SECOND_LABELS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../docs/hair_colours.tsv")


def second_colours(path=SECOND_LABELS):
    """(set, cut-out) -> the hair colour of docs/hair_colours.tsv."""
    out = {}
    for r in csv.DictReader(open(path), delimiter="\t"):
        a, b = r["colour_1"], r["colour_2"]
        if a and b and a != b:
            c = a if a == r["first_label"] else (b if b == r["first_label"] else a)
        else:
            c = a or b
        out[(r["set"], r["cutout_file"])] = c
    return out


def load(paths, relabel=True):
    second = second_colours() if relabel else {}
    rows, seen = [], set()
    for path in paths:
        set_name = os.path.basename(path)[: -len(".jsonl")].split("_", 1)[-1]
        for line in open(path):
            r = json.loads(line)
            name = r["name"].split("/")[-1]
            if name in seen:
                continue
            seen.add(name)
            r["set"] = path
            colour = second.get((set_name, name))
            if colour is not None:
                r["labels"][1] = colour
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


def unit(D):
    D = np.array(D, dtype=np.float64)
    return D / np.linalg.norm(D, axis=1, keepdims=True)


def probe_fit(D, y):
    return LogisticRegression(C=C_PROBE, max_iter=10000).fit(D, y)


def probe_inputs(probe, D):
    """The colour probe's log-probabilities, in COLOURS order."""
    lp = probe.predict_log_proba(D)
    return np.stack([lp[:, list(probe.classes_).index(c)] for c in COLOURS], axis=1)


def probe_out_of_fold(D, y, groups):
    """Each face's probe log-probabilities from a probe fitted without its set, so the
    classifier learns how far to trust the probe on faces it was not fitted on."""
    out = np.zeros((len(y), len(COLOURS)))
    for g in sorted(set(groups)):
        te = groups == g
        out[te] = probe_inputs(probe_fit(D[~te], y[~te]), D[te])
    return out


def hair_probe_fit(H, y):
    scaler = StandardScaler().fit(H)
    return scaler, LogisticRegression(C=C_HAIR_PROBE, max_iter=10000).fit(scaler.transform(H), y)


def hair_probe_inputs(sm, H):
    scaler, probe = sm
    lp = probe.predict_log_proba(scaler.transform(H))
    return np.stack([lp[:, list(probe.classes_).index(c)] for c in COLOURS], axis=1)


def hair_probe_out_of_fold(H, y, groups):
    out = np.zeros((len(y), len(COLOURS)))
    for g in sorted(set(groups)):
        te = groups == g
        out[te] = hair_probe_inputs(hair_probe_fit(H[~te], y[~te]), H[te])
    return out


def left_out_with_hair(X, D, H, y, groups, C):
    """As `left_out_with_descriptor`, with the hair probe's log-probabilities after the
    descriptor's inputs (both probes fitted without the left-out set)."""
    right = 0
    for g in sorted(set(groups)):
        te = groups == g
        pca = PCA(DESCRIPTOR_COMPONENTS).fit(D[~te])
        train = np.hstack(
            [
                with_descriptor(X[~te], D[~te], pca, probe_out_of_fold(D[~te], y[~te], groups[~te])),
                hair_probe_out_of_fold(H[~te], y[~te], groups[~te]),
            ]
        )
        test = np.hstack(
            [
                with_descriptor(X[te], D[te], pca, probe_inputs(probe_fit(D[~te], y[~te]), D[te])),
                hair_probe_inputs(hair_probe_fit(H[~te], y[~te]), H[te]),
            ]
        )
        scaler, model = fit(train, y[~te], C)
        right += int((model.predict(scaler.transform(test)) == y[te]).sum())
    return right


def with_descriptor(X, D, pca, probe_lp):
    return np.hstack([X, probe_lp, pca.transform(D)])


def left_out_with_descriptor(X, D, y, groups, C):
    """As `left_out`, the probe and the principal components fitted without the left-out
    set too (the probe's training inputs out of fold within the other sets)."""
    right = 0
    for g in sorted(set(groups)):
        te = groups == g
        pca = PCA(DESCRIPTOR_COMPONENTS).fit(D[~te])
        train_lp = probe_out_of_fold(D[~te], y[~te], groups[~te])
        test_lp = probe_inputs(probe_fit(D[~te], y[~te]), D[te])
        scaler, model = fit(with_descriptor(X[~te], D[~te], pca, train_lp), y[~te], C)
        pred = model.predict(scaler.transform(with_descriptor(X[te], D[te], pca, test_lp)))
        right += int((pred == y[te]).sum())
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
    args = sys.argv[1:]
    lengths_from = None
    quick = False
    while args[:1] in (["--lengths-from"], ["--quick"]):
        if args[0] == "--quick":
            quick = True
            args = args[1:]
        else:
            lengths_from = json.load(open(args[1]))
            args = args[2:]
    rows = load(args)
    colour = [
        r
        for r in rows
        if r["labels"][1] in COLOURS and not r["greyscale"] and r.get("colour_inputs")
    ]
    Xc = np.array([r["colour_inputs"] for r in colour])
    yc = np.array([r["labels"][1] for r in colour])
    gc = np.array([r["set"] for r in colour])
    # the faces with a descriptor too (FaceRes ran)
    colour_d = [r for r in colour if r["features"].get("descriptor")]
    Xd = np.array([r["colour_inputs"] for r in colour_d])
    Dd = unit([r["features"]["descriptor"] for r in colour_d])
    yd = np.array([r["labels"][1] for r in colour_d])
    gd = np.array([r["set"] for r in colour_d])
    men = [
        r
        for r in rows
        if r["labels"][0] in LENGTHS and r.get("length_inputs") and (r["female"] or 0) <= 0.5
    ]
    Xl = np.array([r["length_inputs"] for r in men])
    yl = np.array([r["labels"][0] for r in men])
    gl = np.array([r["set"] for r in men])
    if not quick:
        print(
            f"colour: {len(colour)} faces, left out a set at a time {left_out(Xc, yc, gc, C_COLOUR)}",
            file=sys.stderr,
        )
    if not quick:
        print(
            f"colour with the descriptor: {len(colour_d)} faces, left out a set at a time "
            f"{left_out_with_descriptor(Xd, Dd, yd, gd, C_COLOUR_DESCRIPTOR)} (without it "
            f"{left_out(Xd, yd, gd, C_COLOUR)})",
            file=sys.stderr,
        )
    if not quick:
        print(
            f"men's length: {len(men)} faces, left out a set at a time {left_out(Xl, yl, gl, C_LENGTH)}",
            file=sys.stderr,
        )
    # with the face parser: colour on colour_inputs + parse_colour_inputs (+ the descriptor),
    # length of every face on length_inputs + parse_length_inputs
    colour_p = [r for r in colour_d if r.get("parse_colour_inputs")]
    Xcp = np.array([r["colour_inputs"] + r["parse_colour_inputs"] for r in colour_p])
    Dcp = unit([r["features"]["descriptor"] for r in colour_p])
    ycp = np.array([r["labels"][1] for r in colour_p])
    gcp = np.array([r["set"] for r in colour_p])
    Xcp_old = np.array([r["colour_inputs"] for r in colour_p])
    if not quick:
        print(
            f"colour with the face parser: {len(colour_p)} faces, left out a set at a time "
            f"{left_out_with_descriptor(Xcp, Dcp, ycp, gcp, C_COLOUR_DESCRIPTOR)} (without it "
            f"{left_out_with_descriptor(Xcp_old, Dcp, ycp, gcp, C_COLOUR_DESCRIPTOR)})",
            file=sys.stderr,
        )
    everyone = [
        r
        for r in rows
        if r["labels"][0] in LENGTHS and r.get("length_inputs") and r.get("parse_length_inputs")
    ]
    Xlp = np.array([r["length_inputs"] + r["parse_length_inputs"] for r in everyone])
    ylp = np.array([r["labels"][0] for r in everyone])
    glp = np.array([r["set"] for r in everyone])
    if not quick:
        print(
            f"length with the face parser: {len(everyone)} faces, left out a set at a time "
            f"{left_out(Xlp, ylp, glp, C_LENGTH_PARSE)}",
            file=sys.stderr,
        )
    pca_p = PCA(DESCRIPTOR_COMPONENTS).fit(Dcp)
    probe_p = probe_fit(Dcp, ycp)
    colour_parse = export(
        *fit(
            with_descriptor(Xcp, Dcp, pca_p, probe_out_of_fold(Dcp, ycp, gcp)),
            ycp,
            C_COLOUR_DESCRIPTOR,
        )
    )
    colour_parse["pca_mean"] = [round(float(x), 7) for x in pca_p.mean_]
    colour_parse["pca_components"] = [[round(float(x), 7) for x in c] for c in pca_p.components_]
    order_p = [list(probe_p.classes_).index(c) for c in COLOURS]
    colour_parse["probe"] = {
        "classes": COLOURS,
        "weights": [[round(float(x), 7) for x in probe_p.coef_[i]] for i in order_p],
        "bias": [round(float(probe_p.intercept_[i]), 7) for i in order_p],
    }
    # with the parser's features of the hair too
    colour_h = [r for r in colour_p if r["features"]["parse"].get("hair_deep")]
    Xch = np.array([r["colour_inputs"] + r["parse_colour_inputs"] for r in colour_h])
    Dch = unit([r["features"]["descriptor"] for r in colour_h])
    Hch = np.array([r["features"]["parse"]["hair_deep"] for r in colour_h], dtype=np.float64)
    ych = np.array([r["labels"][1] for r in colour_h])
    gch = np.array([r["set"] for r in colour_h])
    colour_deep = None
    if colour_h:
        if not quick:
            print(
                f"colour with the parser's hair features: {len(colour_h)} faces, left out a set "
                f"at a time {left_out_with_hair(Xch, Dch, Hch, ych, gch, C_COLOUR_DESCRIPTOR)} "
                f"(without them {left_out_with_descriptor(Xch, Dch, ych, gch, C_COLOUR_DESCRIPTOR)})",
                file=sys.stderr,
            )
        pca_h = PCA(DESCRIPTOR_COMPONENTS).fit(Dch)
        probe_h = probe_fit(Dch, ych)
        train = np.hstack(
            [
                with_descriptor(Xch, Dch, pca_h, probe_out_of_fold(Dch, ych, gch)),
                hair_probe_out_of_fold(Hch, ych, gch),
            ]
        )
        colour_deep = export(*fit(train, ych, C_COLOUR_DESCRIPTOR))
        colour_deep["pca_mean"] = [round(float(x), 7) for x in pca_h.mean_]
        colour_deep["pca_components"] = [[round(float(x), 7) for x in c] for c in pca_h.components_]
        order_h = [list(probe_h.classes_).index(c) for c in COLOURS]
        colour_deep["probe"] = {
            "classes": COLOURS,
            "weights": [[round(float(x), 7) for x in probe_h.coef_[i]] for i in order_h],
            "bias": [round(float(probe_h.intercept_[i]), 7) for i in order_h],
        }
        hs, hp = hair_probe_fit(Hch, ych)
        order_hp = [list(hp.classes_).index(c) for c in COLOURS]
        r7 = lambda v: [round(float(x), 7) for x in v]
        colour_deep["hair_probe"] = {
            "classes": COLOURS,
            "mean": r7(hs.mean_),
            "scale": r7(hs.scale_),
            "weights": [r7(hp.coef_[i]) for i in order_hp],
            "bias": [round(float(hp.intercept_[i]), 7) for i in order_hp],
        }
    pca = PCA(DESCRIPTOR_COMPONENTS).fit(Dd)
    probe = probe_fit(Dd, yd)
    assert sorted(probe.classes_) == sorted(COLOURS)
    colour_descriptor = export(
        *fit(with_descriptor(Xd, Dd, pca, probe_out_of_fold(Dd, yd, gd)), yd, C_COLOUR_DESCRIPTOR)
    )
    colour_descriptor["pca_mean"] = [round(float(x), 7) for x in pca.mean_]
    colour_descriptor["pca_components"] = [[round(float(x), 7) for x in c] for c in pca.components_]
    order = [list(probe.classes_).index(c) for c in COLOURS]
    colour_descriptor["probe"] = {
        "classes": COLOURS,
        "weights": [[round(float(x), 7) for x in probe.coef_[i]] for i in order],
        "bias": [round(float(probe.intercept_[i]), 7) for i in order],
    }
    out = {
        "about": "describe's learned hair readings (photo/probes/train_hair.py): multinomial "
        "logistic regressions on standardised measurements",
        "colour_faces": len(colour),
        "length_faces": len(men),
        "colour": export(*fit(Xc, yc, C_COLOUR)),
        "colour_descriptor_faces": len(colour_d),
        "colour_descriptor": colour_descriptor,
        "male_length": export(*fit(Xl, yl, C_LENGTH)),
        "colour_parse_faces": len(colour_p),
        "colour_parse": colour_parse,
        "length_parse_faces": len(everyone),
        "length_parse": export(*fit(Xlp, ylp, C_LENGTH_PARSE)),
    }
    if colour_deep is not None:
        out["colour_deep_faces"] = len(colour_h)
        out["colour_deep"] = colour_deep
    if lengths_from is not None:
        for k in ("length_faces", "male_length", "length_parse_faces", "length_parse"):
            out[k] = lengths_from[k]
    json.dump(out, sys.stdout)
    print()


main()
