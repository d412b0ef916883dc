//! `describe` against labels of the IMM people (subjects 01–32), made by looking at their
//! neutral photos. Thresholds were tuned on the odd-numbered people; the agreement that the
//! tests assert and print is measured on the even-numbered ones (and, separately, on all).

mod common;

use facetoon_photo::describe::{self, Thresholds};
use facetoon_photo::{image_io, GreyImage, Landmarker};

/// `(subject, hair length, hair colour (None: a grey photo), facial hair)`, one row per
/// person, labelled from their photo `NN-1m.jpg` / `NN-1f.jpg`.
const LABELS: [(u32, &str, Option<&str>, &str); 32] = [
    (1, "short", Some("blond"), "beard"),
    (2, "short", None, "beard"),
    (3, "short", None, "none"),
    (4, "short", None, "beard"),
    (5, "short", Some("brown"), "beard"),
    (6, "short", Some("brown"), "beard"),
    (7, "short", Some("brown"), "none"),
    (8, "medium", Some("red"), "none"),
    (9, "short", Some("black"), "none"),
    (10, "short", Some("black"), "moustache"),
    (11, "short", Some("brown"), "none"),
    (12, "short", Some("brown"), "none"),
    (13, "short", Some("brown"), "none"),
    (14, "medium", Some("brown"), "none"),
    (15, "medium", Some("brown"), "none"),
    (16, "short", Some("brown"), "none"),
    (17, "short", Some("brown"), "none"),
    (18, "short", Some("black"), "beard"),
    (19, "short", Some("brown"), "none"),
    (20, "short", Some("brown"), "none"),
    (21, "short", Some("brown"), "none"),
    (22, "long", Some("black"), "none"),
    (23, "short", Some("brown"), "stubble"),
    (24, "short", Some("brown"), "none"),
    (25, "short", Some("brown"), "none"),
    (26, "medium", Some("brown"), "moustache"),
    (27, "short", Some("brown"), "stubble"),
    (28, "short", Some("brown"), "none"),
    (29, "short", Some("brown"), "stubble"),
    (30, "long", Some("brown"), "none"),
    (31, "short", Some("blond"), "beard"),
    (32, "short", Some("blond"), "beard"),
];

struct Row {
    subject: u32,
    photo: String,
    features: describe::Features,
    greyscale: bool,
}

/// Features of every labelled person's photos of the given IMM types (1 = neutral, 2 = smile).
fn measure_all(test: &str, types: &[u32]) -> Option<Vec<Row>> {
    let dir = common::shared_or_skip("imm_face_db", test)?;
    let model = common::model_or_skip(test)?;
    let lm = Landmarker::load(Some(&model)).unwrap();
    let mut out = Vec::new();
    for &(s, ..) in &LABELS {
        for t in types {
            for sex in ["m", "f"] {
                let name = format!("{s:02}-{t}{sex}.jpg");
                let path = dir.join(&name);
                if !path.exists() {
                    continue;
                }
                let rgb = image_io::load_rgb(&path).unwrap();
                let face = lm.largest_face(&GreyImage::from_rgb(&rgb)).unwrap();
                out.push(Row {
                    subject: s,
                    photo: name,
                    features: describe::measure(&rgb, &face.points),
                    greyscale: describe::is_greyscale(&rgb),
                });
            }
        }
    }
    Some(out)
}

/// Agreement `(hair length, hair colour, facial hair)` as (agreeing, counted) over the rows
/// of the chosen people.
fn agreement(rows: &[Row], keep: impl Fn(u32) -> bool, t: &Thresholds) -> [(usize, usize); 3] {
    let mut a = [(0, 0); 3];
    for r in rows.iter().filter(|r| keep(r.subject)) {
        let (_, len, col, fh) = LABELS[(r.subject - 1) as usize];
        let d = describe::classify(&r.features, r.greyscale, t);
        a[0].1 += 1;
        a[0].0 += usize::from(d.hair_length == len);
        if let Some(c) = col {
            a[1].1 += 1;
            a[1].0 += usize::from(d.hair_colour == c);
        }
        a[2].1 += 1;
        a[2].0 += usize::from(d.facial_hair == fh);
    }
    a
}

fn pct(x: (usize, usize)) -> f64 {
    100.0 * x.0 as f64 / x.1.max(1) as f64
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn describe_agrees_with_the_labels_on_held_out_people() {
    let Some(rows) = measure_all("describe_agrees_with_the_labels", &[1]) else {
        return;
    };
    let t = Thresholds::default();
    // the defaults are what the grid search finds on the odd-numbered people alone
    assert_eq!(
        tune(&rows, |s| s % 2 == 1),
        t,
        "Thresholds::default is not the odd-half tuning"
    );
    println!("photo  greyscale | crown upper lower | hair Lab | lip chin jaw dark | lip chin jaw texture | bridge temple | L/W jaw | described (labels)");
    for r in &rows {
        let f = &r.features;
        let d = describe::classify(f, r.greyscale, &t);
        let (_, len, col, fh) = LABELS[(r.subject - 1) as usize];
        println!(
            "{} {} | {:.2} {:.2} {:.2} | {:?} | {:.1} {:.1} {:.1} | {:.2} {:.2} {:.2} | {:.2} {:.2} | {:.2} {:.2} | {} {} {} {} ({len} {} {fh})",
            r.photo,
            r.greyscale,
            f.crown_hair,
            f.upper_sides_hair,
            f.lower_sides_hair,
            (
                f.hair_lab.map(|c| [c[0].round(), c[1].round(), c[2].round()]),
                f.skin_lab.map(|c| [c[0].round(), c[1].round(), c[2].round()])
            ),
            f.lip_dark,
            f.chin_dark,
            f.jaw_dark,
            f.lip_texture,
            f.chin_texture,
            f.jaw_texture,
            f.bridge_edges,
            f.temple_edges,
            f.length_ratio,
            f.jaw_ratio,
            d.hair_length,
            d.hair_colour,
            d.facial_hair,
            d.face_shape,
            col.unwrap_or("-"),
        );
    }
    let names = ["hair length", "hair colour", "facial hair"];
    let tune = agreement(&rows, |s| s % 2 == 1, &t);
    let test = agreement(&rows, |s| s % 2 == 0, &t);
    let all = agreement(&rows, |_| true, &t);
    for k in 0..3 {
        println!(
            "{:<12} tuning half (odd people) {}/{} = {:.0} %, held-out half (even people) {}/{} = {:.0} %, all {}/{} = {:.0} %",
            names[k],
            tune[k].0,
            tune[k].1,
            pct(tune[k]),
            test[k].0,
            test[k].1,
            pct(test[k]),
            all[k].0,
            all[k].1,
            pct(all[k])
        );
    }
    // nobody in IMM 01–32 wears glasses
    for r in &rows {
        let d = describe::classify(&r.features, r.greyscale, &t);
        assert!(!d.glasses, "{}: glasses seen where there are none", r.photo);
    }
    // floors just under what the held-out half measured (see the README)
    assert!(pct(test[0]) >= FLOORS[0], "hair length {:?}", test[0]);
    assert!(pct(test[1]) >= FLOORS[1], "hair colour {:?}", test[1]);
    assert!(pct(test[2]) >= FLOORS[2], "facial hair {:?}", test[2]);
}

/// Held-out agreement floors (percent) for hair length, hair colour and facial hair.
const FLOORS: [f64; 3] = [60.0, 60.0, 85.0];

fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        // rounded, so that a grid value prints (and is written in the defaults) as typed
        .map(|i| ((lo + (hi - lo) * i as f64 / (n - 1) as f64) * 1e9).round() / 1e9)
        .collect()
}

/// Grid search of the thresholds, each attribute's separately, maximising the agreement on the
/// people `keep` selects (ties: the first found, i.e. the smallest values).
fn tune(rows: &[Row], keep: impl Fn(u32) -> bool + Copy) -> Thresholds {
    let mut best = Thresholds::default();
    let score = |t: &Thresholds, k: usize| agreement(rows, keep, t)[k].0;
    let mut top = (0, best);
    for bald in grid(0.0, 0.5, 11) {
        for long in grid(0.2, 0.9, 15) {
            for medium in grid(0.1, 0.9, 17) {
                let t = Thresholds {
                    bald_crown: bald,
                    long_sides: long,
                    medium_sides: medium,
                    ..best
                };
                let s = score(&t, 0);
                if s > top.0 {
                    top = (s, t);
                }
            }
        }
    }
    best = top.1;
    top = (0, best);
    for black in grid(0.05, 0.5, 19) {
        let t = Thresholds {
            black_hair: black,
            ..best
        };
        let s = score(&t, 1);
        if s > top.0 {
            top = (s, t);
        }
    }
    best = top.1;
    top = (0, best);
    for margin in grid(0.0, 20.0, 11) {
        for bd in grid(8.0, 30.0, 12) {
            for bt in grid(1.0, 1.6, 13) {
                for sd in grid(4.0, 20.0, 9) {
                    for st in grid(0.95, 1.3, 8) {
                        let t = Thresholds {
                            moustache_margin: margin,
                            beard_dark: bd,
                            beard_texture: bt,
                            stubble_dark: sd,
                            stubble_texture: st,
                            ..best
                        };
                        let s = score(&t, 2);
                        if s > top.0 {
                            top = (s, t);
                        }
                    }
                }
            }
        }
    }
    top.1
}

/// Prints the thresholds tuned on the odd-numbered people (copy them into
/// `Thresholds::default`): `cargo test --release -p facetoon-photo --test describe -- --ignored --nocapture`.
#[test]
#[ignore = "tuning, prints the thresholds"]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn tune_thresholds_on_odd_people() {
    let Some(rows) = measure_all("tune_thresholds", &[1]) else {
        return;
    };
    let t = tune(&rows, |s| s % 2 == 1);
    println!("{t:#?}");
    println!(
        "odd {:?} even {:?}",
        agreement(&rows, |s| s % 2 == 1, &t),
        agreement(&rows, |s| s % 2 == 0, &t)
    );
}
