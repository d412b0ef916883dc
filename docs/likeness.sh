#!/bin/sh
# Regenerates docs/likeness.png: IMM photos beside the characters facetoon draws from them
# (head chosen by geometry, hair, facial hair and glasses parts by `describe`, palette from
# the photo; `--explain` on one render prints each choice and why).
# Usage: sh docs/likeness.sh /path/to/imm_face_db
set -e
IMM=${1:?usage: sh docs/likeness.sh IMM_FOLDER}
cargo build --release --bin facetoon
cargo build --release -p facetoon-photo --example likeness_sheet
TMP=$(mktemp -d)
ARGS=""
for n in 01-1m 06-1m 08-1f 10-1m 18-1m 22-1f 26-1m 30-1f; do
  ./target/release/facetoon render --face "$IMM/$n.jpg" --style cartoon --size 256 -o "$TMP/$n.png"
  ARGS="$ARGS $IMM/$n.jpg $TMP/$n.png"
done
./target/release/examples/likeness_sheet docs/likeness.png $ARGS
rm -r "$TMP"
