//! `describe` against labels of the IMM people (subjects 01–32), made by looking at their
//! neutral photos. Thresholds were tuned on the odd-numbered people; the agreement that the
//! tests assert and print is measured on the even-numbered ones (and, separately, on all).

use crate::common;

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
    /// IMM photo type: 1 neutral, 2 smile.
    ty: u32,
    photo: String,
    features: describe::Features,
    greyscale: bool,
    /// The sex network's probability of a woman (none without its model).
    female: Option<f64>,
}

/// Features of every labelled person's photos of the given IMM types (1 = neutral, 2 = smile).
fn measure_all(test: &str, types: &[u32], networks: bool) -> Option<Vec<Row>> {
    let dir = common::shared_or_skip("imm_face_db", test)?;
    let model = common::model_or_skip(test)?;
    let lm = Landmarker::load(Some(&model)).unwrap();
    let reader = if networks {
        describe::Reader::new()
    } else {
        describe::Reader::colour_only()
    };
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
                let d = reader.describe(&rgb, &face.points);
                let features = d.features.clone();
                if let Some(path) = std::env::var_os("DESCRIBE_DUMP") {
                    use std::io::Write;
                    let l = LABELS.iter().find(|l| l.0 == s).unwrap();
                    let line = serde_json::json!({
                        "name": name,
                        "labels": [l.1, l.2.unwrap_or("-"), l.3, false],
                        "greyscale": describe::is_greyscale(&rgb),
                        "female": d.female_probability,
                        "features": &features,
                        "colour_inputs": facetoon_photo::hair_model::colour_inputs(&features),
                        "length_inputs": facetoon_photo::hair_model::length_inputs(&features, d.female_probability),
                        "parse_colour_inputs": facetoon_photo::hair_model::parse_colour_inputs(&features),
                        "parse_length_inputs": facetoon_photo::hair_model::parse_length_inputs(&features),
                        "parse_hair_pixels": features.parse.as_ref().and_then(|p| p.hair.as_ref()).map(|h| &h.pixels),
                    });
                    let mut f = std::fs::OpenOptions::new()
                        .create(true)
                        .append(true)
                        .open(path)
                        .unwrap();
                    writeln!(f, "{line}").unwrap();
                }
                out.push(Row {
                    subject: s,
                    ty: *t,
                    photo: name,
                    features,
                    greyscale: describe::is_greyscale(&rgb),
                    female: d.female_probability,
                });
            }
        }
    }
    Some(out)
}

/// Agreement `(hair length, hair colour, facial hair)` as (agreeing, counted) over the rows
/// of the chosen people.
fn agreement(rows: &[Row], keep: impl Fn(&Row) -> bool, t: &Thresholds) -> [(usize, usize); 3] {
    let mut a = [(0, 0); 3];
    for r in rows.iter().filter(|r| keep(r)) {
        let (_, len, col, fh) = LABELS[(r.subject - 1) as usize];
        let d = describe::classify_with(&r.features, r.greyscale, r.female, t);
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
    let Some(rows) = measure_all("describe_agrees_with_the_labels", &[1, 2], false) else {
        return;
    };
    let t = Thresholds::default();
    println!("photo  greyscale | crown upper lower | hair Lab | lip chin jaw dark | lip chin jaw texture | bridge temple | L/W jaw | described (labels)");
    for r in &rows {
        let f = &r.features;
        let d = describe::classify_with(f, r.greyscale, r.female, &t);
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
        println!(
            "   sides {:?} highlights {:?} background {:?}",
            f.sides.map(|v| (v * 100.0).round() / 100.0),
            f.hair_highlight.map(|c| c.map(|v| v.round())),
            f.back_lab.map(|c| c.map(|v| v.round()))
        );
    }
    if let Some(path) = std::env::var_os("DESCRIBE_DUMP") {
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .unwrap();
        for r in rows.iter().filter(|r| r.ty == 1) {
            let (_, len, col, fh) = LABELS[(r.subject - 1) as usize];
            let line = serde_json::json!({
                "name": format!("imm/{}", r.photo),
                "labels": [len, col.unwrap_or("-"), fh, false],
                "greyscale": r.greyscale,
                "features": &r.features,
                "colour_inputs": facetoon_photo::hair_model::colour_inputs(&r.features),
            });
            writeln!(f, "{line}").unwrap();
        }
    }
    let names = ["hair length", "hair colour", "facial hair"];
    let odd = agreement(&rows, |r| r.subject % 2 == 1 && r.ty == 1, &t);
    let test = agreement(&rows, |r| r.subject % 2 == 0 && r.ty == 1, &t);
    let all = agreement(&rows, |r| r.ty == 1, &t);
    let smile = agreement(&rows, |r| r.subject % 2 == 0 && r.ty == 2, &t);
    for k in 0..3 {
        println!(
            "{:<12} neutral photos: tuning half (odd people) {}/{} = {:.0} %, held-out half (even people) {}/{} = {:.0} %, all {}/{} = {:.0} %; held-out smiles {}/{} = {:.0} %",
            names[k],
            odd[k].0,
            odd[k].1,
            pct(odd[k]),
            test[k].0,
            test[k].1,
            pct(test[k]),
            all[k].0,
            all[k].1,
            pct(all[k]),
            smile[k].0,
            smile[k].1,
            pct(smile[k]),
        );
    }
    // the defaults are what the grid search finds on the odd-numbered people alone
    assert_eq!(
        tune_odd(&rows),
        t,
        "Thresholds::default is not the odd-half tuning"
    );
    // nobody in IMM 01–32 wears glasses
    for r in &rows {
        let d = describe::classify_with(&r.features, r.greyscale, r.female, &t);
        assert!(!d.glasses, "{}: glasses seen where there are none", r.photo);
    }
    // floors just under what the held-out half measured (see the README)
    assert!(pct(test[0]) >= FLOORS[0], "hair length {:?}", test[0]);
    assert!(pct(test[1]) >= FLOORS[1], "hair colour {:?}", test[1]);
    assert!(pct(test[2]) >= FLOORS[2], "facial hair {:?}", test[2]);
}

/// `describe` with the networks (person mask and sex, [`describe::Reader::new`]) on the IMM
/// people's neutral photos. IMM was one of the sets the networks' thresholds were placed on
/// ([`Thresholds::with_networks`]) and the appearance probes trained on
/// (`facetoon_photo::probes`), so this is agreement on seen people: a check that the
/// networks' reading stays where it was measured, not a measure of generalisation (that is
/// `describe_unseen::describe_on_fresh2_photos`).
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn describe_with_networks_on_imm() {
    let test = "describe_with_networks_on_imm";
    if !common::networks_or_skip(test) {
        return;
    }
    let Some(rows) = measure_all(test, &[1], true) else {
        return;
    };
    let t = Thresholds::with_networks();
    let mut agree = [0usize; 4];
    let mut counted = [0usize; 4];
    for r in &rows {
        let d = describe::classify_with(&r.features, r.greyscale, r.female, &t);
        let (_, len, col, fh) = LABELS[(r.subject - 1) as usize];
        let sex = if r.photo.contains('f') {
            "female"
        } else {
            "male"
        };
        let pairs = [
            Some((len, d.hair_length.as_str())),
            col.map(|c| (c, d.hair_colour.as_str())),
            Some((fh, d.facial_hair.as_str())),
            Some((sex, d.sex.as_deref().unwrap_or("-"))),
        ];
        for (k, p) in pairs.iter().enumerate() {
            if let Some((want, got)) = p {
                counted[k] += 1;
                agree[k] += usize::from(want == got);
            }
        }
    }
    let names = ["hair length", "hair colour", "facial hair", "sex"];
    for k in 0..4 {
        println!(
            "{}: {}/{} = {:.0} %",
            names[k],
            agree[k],
            counted[k],
            100.0 * agree[k] as f64 / counted[k] as f64
        );
    }
    // floors just under what was measured (27/32, 22/29, 32/32 (trained on), 32/32)
    let pct = |k: usize| 100.0 * agree[k] as f64 / counted[k] as f64;
    assert!(pct(0) >= 80.0, "hair length {}/{}", agree[0], counted[0]);
    assert!(pct(1) >= 70.0, "hair colour {}/{}", agree[1], counted[1]);
    assert!(pct(2) >= 90.0, "facial hair {}/{}", agree[2], counted[2]);
    assert!(pct(3) >= 95.0, "sex {}/{}", agree[3], counted[3]);
}

/// Held-out agreement floors (percent) for hair length, hair colour and facial hair.
const FLOORS: [f64; 3] = [80.0, 70.0, 85.0];

fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        // rounded, so that a grid value prints (and is written in the defaults) as typed
        .map(|i| ((lo + (hi - lo) * i as f64 / (n - 1) as f64) * 1e9).round() / 1e9)
        .collect()
}

/// The middle one of the values of `grid` on which `score` is highest.
fn centre(grid: &[f64], score: impl Fn(f64) -> usize) -> f64 {
    let s: Vec<usize> = grid.iter().map(|&v| score(v)).collect();
    let top = *s.iter().max().unwrap();
    let at: Vec<f64> = grid
        .iter()
        .zip(&s)
        .filter(|&(_, &x)| x == top)
        .map(|(&v, _)| v)
        .collect();
    at[at.len() / 2]
}

/// The tuning of [`Thresholds::default`]: hair on the odd-numbered people's neutral and smile
/// photos (a smile does not change the hair; two photos per person steady the thresholds),
/// facial hair on their neutral photos only (a smile changes the mouth region).
fn tune_odd(rows: &[Row]) -> Thresholds {
    tune(
        rows,
        |r| r.subject % 2 == 1,
        |r| r.subject % 2 == 1 && r.ty == 1,
    )
}

/// Grid search of the thresholds, each attribute's separately, maximising the agreement on the
/// photos `keep_hair` selects for hair and `keep_face` selects for facial hair (ties: the first
/// found, i.e. the smallest values).
fn tune(
    rows: &[Row],
    keep_hair: impl Fn(&Row) -> bool + Copy,
    keep_face: impl Fn(&Row) -> bool + Copy,
) -> Thresholds {
    let mut best = Thresholds::default();
    let score = |t: &Thresholds, k: usize| {
        if k == 2 {
            agreement(rows, keep_face, t)[k].0
        } else {
            agreement(rows, keep_hair, t)[k].0
        }
    };
    let mut top = (0, best);
    let (long_grid, medium_grid) = (grid(0.1, 0.9, 17), grid(0.02, 0.5, 49));
    for bald in grid(0.0, 0.5, 11) {
        for &long in &long_grid {
            for &medium in &medium_grid {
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
    // the hair thresholds are then moved, one at a time, to the middle of the grid values that
    // score as well (the widest margin on both sides, not the first value that separates)
    best = top.1;
    best.long_sides = centre(&long_grid, |v| {
        score(
            &Thresholds {
                long_sides: v,
                ..best
            },
            0,
        )
    });
    best.medium_sides = centre(&medium_grid, |v| {
        score(
            &Thresholds {
                medium_sides: v,
                ..best
            },
            0,
        )
    });
    // (hair colour is read at the hairline with fixed thresholds, placed by hand on IMM and
    // the unseen sets, see `describe::hairline_colour_class`; `black_hair` and `blond_hair`
    // only serve faces without a hairline, which IMM does not have: not tuned here)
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
/// `Thresholds::default`): `cargo test --release -p facetoon-photo --test all describe:: -- --ignored --nocapture`.
#[test]
#[cfg_attr(shared_data, ignore = "tuning, prints the thresholds")]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn tune_thresholds_on_odd_people() {
    let Some(rows) = measure_all("tune_thresholds", &[1, 2], false) else {
        return;
    };
    let t = tune_odd(&rows);
    println!("{t:#?}");
    println!(
        "odd {:?} even {:?}",
        agreement(&rows, |r| r.subject % 2 == 1 && r.ty == 1, &t),
        agreement(&rows, |r| r.subject % 2 == 0 && r.ty == 1, &t)
    );
}

/// Writes contact sheets of the labelled neutral photos (16 per sheet, subject number in the
/// corner) to the temporary folder, to check the labels by eye:
/// `cargo test --release -p facetoon-photo --test all describe::contact_sheets -- --ignored --nocapture`.
#[test]
#[ignore = "writes contact sheets for looking at the labels"]
fn contact_sheets_of_the_labelled_photos() {
    let Some(dir) = common::shared_or_skip("imm_face_db", "contact_sheets") else {
        return;
    };
    // DESCRIBE_FILES=a.jpg,b.jpg shows those photos, each scaled into 640×480, two to a row
    if let Ok(files) = std::env::var("DESCRIBE_FILES") {
        let files: Vec<&str> = files.split(',').filter(|f| !f.is_empty()).collect();
        let rows = files.len().div_ceil(2) as u32;
        let mut sheet = image::RgbImage::new(2 * 640, 480 * rows);
        for (i, f) in files.iter().enumerate() {
            let rgb = image_io::load_rgb(std::path::Path::new(f)).unwrap();
            let k = (640.0 / rgb.width() as f64).min(480.0 / rgb.height() as f64);
            let (w, h) = (
                (rgb.width() as f64 * k) as u32,
                (rgb.height() as f64 * k) as u32,
            );
            let small = image::imageops::resize(&rgb, w, h, image::imageops::FilterType::Triangle);
            image::imageops::overlay(
                &mut sheet,
                &small,
                (i % 2) as i64 * 640,
                (i / 2) as i64 * 480,
            );
        }
        let out = std::env::temp_dir().join("describe_files.png");
        sheet.save(&out).unwrap();
        println!("{}", out.display());
        return;
    }
    // DESCRIBE_SHOW=8,14 shows those subjects' photos (types 1 and 2) at full size instead
    let show: Vec<u32> = std::env::var("DESCRIBE_SHOW")
        .unwrap_or_default()
        .split(',')
        .filter_map(|x| x.trim().parse().ok())
        .collect();
    if !show.is_empty() {
        let mut sheet = image::RgbImage::new(2 * 640, 480 * show.len() as u32);
        for (i, s) in show.iter().enumerate() {
            for t in 1..=2 {
                for x in ["m", "f"] {
                    let path = dir.join(format!("{s:02}-{t}{x}.jpg"));
                    if path.exists() {
                        let rgb = image_io::load_rgb(&path).unwrap();
                        image::imageops::overlay(&mut sheet, &rgb, (t - 1) * 640, i as i64 * 480);
                    }
                }
            }
        }
        let out = std::env::temp_dir().join("describe_show.png");
        sheet.save(&out).unwrap();
        println!("{}", out.display());
        return;
    }
    for (k, chunk) in LABELS.chunks(16).enumerate() {
        let mut sheet = image::RgbImage::new(4 * 320, 4 * 240);
        for (i, &(s, ..)) in chunk.iter().enumerate() {
            let Some(path) = ["m", "f"]
                .iter()
                .map(|x| dir.join(format!("{s:02}-1{x}.jpg")))
                .find(|p| p.exists())
            else {
                continue;
            };
            let rgb = image_io::load_rgb(&path).unwrap();
            let small =
                image::imageops::resize(&rgb, 320, 240, image::imageops::FilterType::Triangle);
            let (x0, y0) = ((i % 4) as i64 * 320, (i / 4) as i64 * 240);
            image::imageops::overlay(&mut sheet, &small, x0, y0);
            // the subject number as tally marks: tens as tall bars, units as short ones
            for b in 0..(s / 10 + s % 10) {
                let tall = b < s / 10;
                for dy in 0..(if tall { 20 } else { 10 }) {
                    for dx in 0..3 {
                        sheet.put_pixel(
                            (x0 + 4 + b as i64 * 6 + dx) as u32,
                            (y0 + 4 + dy) as u32,
                            image::Rgb([255, 255, 0]),
                        );
                    }
                }
            }
        }
        let out = std::env::temp_dir().join(format!("describe_sheet_{k}.png"));
        sheet.save(&out).unwrap();
        println!("{}", out.display());
    }
}

/// Writes the hair analysis' pixel classes over the labelled photos (hair red, background
/// blue, skin as is, other yellow) to the temporary folder:
/// `cargo test --release -p facetoon-photo --test all describe::pixel_classes -- --ignored --nocapture`.
#[test]
#[ignore = "writes pictures of the pixel classes"]
fn pixel_classes_pictures() {
    use describe::PixelClass;
    let Some(dir) = common::shared_or_skip("imm_face_db", "pixel_classes") else {
        return;
    };
    let model = common::model_or_skip("pixel_classes").unwrap();
    let lm = Landmarker::load(Some(&model)).unwrap();
    let ty: u32 = std::env::var("DESCRIBE_TYPE")
        .ok()
        .and_then(|t| t.parse().ok())
        .unwrap_or(1);
    // DESCRIBE_SHOW=8,14: only those subjects, at full size, two to a row
    let show: Vec<u32> = std::env::var("DESCRIBE_SHOW")
        .unwrap_or_default()
        .split(',')
        .filter_map(|x| x.trim().parse().ok())
        .collect();
    let (subjects, cols, cw, ch): (Vec<u32>, u32, u32, u32) = if show.is_empty() {
        (LABELS.iter().map(|l| l.0).collect(), 4, 320, 240)
    } else {
        (show, 2, 640, 480)
    };
    let per = (cols * cols) as usize;
    for (k, chunk) in subjects.chunks(per).enumerate() {
        let mut sheet = image::RgbImage::new(cols * cw, cols * ch);
        for (i, &s) in chunk.iter().enumerate() {
            let Some(path) = ["m", "f"]
                .iter()
                .map(|x| dir.join(format!("{s:02}-{ty}{x}.jpg")))
                .find(|p| p.exists())
            else {
                continue;
            };
            let mut rgb = image_io::load_rgb(&path).unwrap();
            let face = lm.largest_face(&GreyImage::from_rgb(&rgb)).unwrap();
            let cl = describe::pixel_classes(&rgb, &face.points);
            for (p, c) in rgb.pixels_mut().zip(&cl) {
                let [r, g, b] = p.0;
                p.0 = match c {
                    PixelClass::Background => [r / 3, g / 3, 60 + b / 2],
                    PixelClass::Skin => [r, g, b],
                    PixelClass::Hair => [200, g / 2, b / 2],
                    PixelClass::Other => [220, 220, b / 2],
                };
            }
            let small =
                image::imageops::resize(&rgb, cw, ch, image::imageops::FilterType::Triangle);
            let c = cols as usize;
            image::imageops::overlay(
                &mut sheet,
                &small,
                (i % c) as i64 * cw as i64,
                (i / c) as i64 * ch as i64,
            );
        }
        let out = std::env::temp_dir().join(format!("describe_classes_{k}.png"));
        sheet.save(&out).unwrap();
        println!("{}", out.display());
    }
}
