//! The neural networks (src/tfjs.rs, src/segment.rs, src/sex.rs): the interpreter against
//! TensorFlow.js itself, hostile model files, person masks and the sex classifiers' accuracy
//! on the IMM photos.
//!
//! The models are found as the library finds them (`$FACETOON_MODELS`,
//! `~/.cache/facetoon/models`, `/usr/share/facetoon/models`; `scripts/fetch-models` installs
//! them); a test that needs one and does not find it prints "SKIPPED …" (under CI it fails).
//!
//! The reference values were printed by `tests/nets_reference.js` (TensorFlow.js 4.22.0, its
//! pure-JavaScript CPU backend); its header says how to rerun it.

use crate::common;

use std::path::{Path, PathBuf};
use std::time::Instant;

use facetoon_photo::image::RgbImage;
use facetoon_photo::segment::{self, Segmenter};
use facetoon_photo::sex::{self, SexEstimator, SexNet};
use facetoon_photo::tfjs::{self, GraphModel, Tensor};
use facetoon_photo::{image_io, GreyImage, Landmarker};

/// The `model.json` of `name`, or `None` after printing why the caller skips; under CI a
/// missing model is a failure.
fn model_or_skip(name: &str, test: &str) -> Option<PathBuf> {
    match tfjs::find_model(name) {
        Ok(p) => Some(p),
        Err(e) => {
            assert!(
                std::env::var_os("CI").is_none(),
                "{test}: the network model is missing under CI: {e}"
            );
            eprintln!("SKIPPED {test}: {e}");
            None
        }
    }
}

/// One output tensor as TensorFlow.js computed it: its sum, the sum of its absolute values
/// and its values at some indices.
struct Out {
    sum: f64,
    abs_sum: f64,
    at: &'static [(usize, f64)],
}

/// Asserts that `got` matches the reference: each recorded value within 1e-3 (relative to the
/// value when it is larger than 1), the sum within 1e-4 of the sum of absolute values.
/// Returns the largest value difference.
fn check(what: &str, got: &Tensor, want: &Out) -> f64 {
    let d = got.data();
    let sum: f64 = d.iter().map(|&v| v as f64).sum();
    let abs_sum: f64 = d.iter().map(|&v| (v as f64).abs()).sum();
    let tol = 1e-4 * want.abs_sum.max(1.0);
    assert!(
        (sum - want.sum).abs() <= tol && (abs_sum - want.abs_sum).abs() <= tol,
        "{what}: sum {sum} (abs {abs_sum}), TF.js {} (abs {})",
        want.sum,
        want.abs_sum
    );
    let mut worst = 0f64;
    for &(i, v) in want.at {
        let g = d[i] as f64;
        let diff = (g - v).abs();
        worst = worst.max(diff / v.abs().max(1.0));
        assert!(
            diff <= 1e-3 * v.abs().max(1.0),
            "{what}[{i}] = {g}, TF.js {v}"
        );
    }
    worst
}

/// The synthetic input of `nets_reference.js`: b = ((3x + 5y + 71c) mod 256) / 255, mapped
/// to the model's range.
fn synthetic(shape: [usize; 4], map: fn(f64) -> f64) -> Tensor {
    let [n, h, w, c] = shape;
    let mut data = Vec::with_capacity(n * h * w * c);
    for y in 0..h {
        for x in 0..w {
            for ch in 0..c {
                let b = ((3 * x + 5 * y + 71 * ch) % 256) as f64 / 255.0;
                data.push(map(b) as f32);
            }
        }
    }
    Tensor::new(shape.to_vec(), data).unwrap()
}

const SELFIE_OUT: [&str; 2] = ["activation_10", "segment_add"];

/// TF.js on the synthetic inputs: selfie (sigmoid, logits), gender, faceres (gender, descriptor,
/// age).
const REF_SYNTHETIC: [Out; 6] = [
    // selfie activation_10
    Out {
        sum: 0.00001901086005,
        abs_sum: 0.00001901086005,
        at: &[
            (0, 7.44229614e-42),
            (9362, 0.00000000),
            (12800, 0.00000376887783),
            (13056, 0.0000149752677),
            (21845, 0.00000000),
            (32768, 0.00000000),
            (39168, 2.62030369e-7),
            (43690, 0.00000000),
            (65535, 0.00000000),
        ],
    },
    // selfie segment_add
    Out {
        sum: -20529806.77,
        abs_sum: 20529806.77,
        at: &[
            (0, -94.7014542),
            (9362, -214.540833),
            (12800, -12.4887295),
            (13056, -11.1090956),
            (21845, -492.531342),
            (32768, -125.467941),
            (39168, -15.1548052),
            (43690, -196.421921),
            (65535, -447.277222),
        ],
    },
    // gender Identity
    Out {
        sum: 1.000000030,
        abs_sum: 1.000000030,
        at: &[(0, 0.573644817), (1, 0.426355213)],
    },
    // faceres gender_pred/Sigmoid
    Out {
        sum: 0.8132400513,
        abs_sum: 0.8132400513,
        at: &[(0, 0.813240051)],
    },
    // faceres global_pooling/Mean
    Out {
        sum: 39.60986491,
        abs_sum: 39.60986491,
        at: &[
            (0, 0.00000000),
            (146, 0.00000000),
            (160, 3.53488827),
            (341, 0.00000000),
            (512, 0.00000000),
            (568, 4.04788637),
            (584, 3.70435214),
            (682, 0.00000000),
            (1023, 0.00000000),
        ],
    },
    // faceres age_pred/Softmax
    Out {
        sum: 0.9999999836,
        abs_sum: 0.9999999836,
        at: &[
            (0, 0.0153588429),
            (14, 0.00735418499),
            (21, 0.0416676663),
            (23, 0.0379377753),
            (29, 0.0729920790),
            (33, 0.0297236685),
            (50, 0.00450793561),
            (66, 0.000660035585),
            (99, 0.000309322932),
        ],
    },
];

/// TF.js on the photo inputs of [`photo_inputs`], in the same order as [`REF_SYNTHETIC`].
const REF_PHOTO: [Out; 6] = [
    // selfie activation_10
    Out {
        sum: 21340.65959,
        abs_sum: 21340.65959,
        at: &[
            (0, 3.06043585e-42),
            (9362, 0.666815042),
            (10354, 1.00000000),
            (10355, 1.00000000),
            (10356, 1.00000000),
            (21845, 0.999961972),
            (32768, 1.13813461e-41),
            (43690, 0.0874385759),
            (65535, 0.00000000),
        ],
    },
    // selfie segment_add
    Out {
        sum: -4615383.695,
        abs_sum: 12252350.25,
        at: &[
            (0, -95.5901794),
            (9362, 0.693814874),
            (21845, 10.1779013),
            (32768, -94.2765427),
            (43690, -2.34531879),
            (64148, 434.900970),
            (64150, 428.955902),
            (64660, 425.874298),
            (65535, -308.749817),
        ],
    },
    // gender Identity
    Out {
        sum: 1.000000000,
        abs_sum: 1.000000000,
        at: &[(0, 0.327693760), (1, 0.672306240)],
    },
    // faceres gender_pred/Sigmoid
    Out {
        sum: 0.2497663200,
        abs_sum: 0.2497663200,
        at: &[(0, 0.249766320)],
    },
    // faceres global_pooling/Mean
    Out {
        sum: 258.8409071,
        abs_sum: 258.8409071,
        at: &[
            (0, 0.363763243),
            (146, 0.0750410110),
            (196, 1.91890979),
            (341, 0.146664277),
            (347, 1.98164511),
            (512, 0.0119157033),
            (550, 2.16190815),
            (682, 0.00000000),
            (1023, 0.164285049),
        ],
    },
    // faceres age_pred/Softmax
    Out {
        sum: 1.000000039,
        abs_sum: 1.000000039,
        at: &[
            (0, 0.00123657938),
            (14, 0.0222798064),
            (16, 0.0498018526),
            (23, 0.0474088863),
            (29, 0.0562388524),
            (33, 0.0237923730),
            (50, 0.00179575791),
            (66, 0.000384021783),
            (99, 0.0000250211942),
        ],
    },
];

/// The sums of the photo inputs as TF.js read them (selfie, gender, faceres).
const REF_PHOTO_INPUT_SUMS: [f64; 3] = [49787.8053, -1333.5591, 12919873.6153];

/// The photo of the reference: IMM's `08-1f.jpg` (640×480).
const PHOTO: &str = "08-1f.jpg";
/// The region of the selfie input: the whole photo.
const PHOTO_PERSON: [f64; 4] = [0.0, 0.0, 640.0, 480.0];
/// The square face region of the sex classifiers (`sex::face_region` of its landmarks,
/// rounded).
const PHOTO_FACE: [f64; 4] = [171.0, 156.0, 465.0, 450.0];

/// The three loaded models, or `None` (skipped).
fn models(test: &str) -> Option<(GraphModel, GraphModel, GraphModel)> {
    let load = |n: &str| model_or_skip(n, test).map(|p| GraphModel::load(&p).unwrap());
    Some((load("selfie")?, load("gender")?, load("faceres")?))
}

/// The outputs compared with TF.js, in the order of [`REF_SYNTHETIC`].
fn all_outputs(m: &(GraphModel, GraphModel, GraphModel), inputs: [Tensor; 3]) -> Vec<Tensor> {
    let [a, b, c] = inputs;
    let mut out = m.0.run_nodes(a, &SELFIE_OUT).unwrap();
    out.extend(m.1.run(b).unwrap());
    assert_eq!(
        m.2.output_names(),
        [
            "gender_pred/Sigmoid",
            "global_pooling/Mean",
            "age_pred/Softmax"
        ]
    );
    out.extend(m.2.run(c).unwrap());
    out
}

#[test]
fn interpreter_matches_tfjs_on_synthetic_inputs() {
    let test = "interpreter_matches_tfjs_on_synthetic_inputs";
    let Some(m) = models(test) else { return };
    let inputs = [
        synthetic([1, 256, 256, 3], |b| b),
        synthetic([1, 64, 64, 1], |b| (b - 0.5) * 2.0),
        synthetic([1, 224, 224, 3], |b| b * 255.0),
    ];
    let out = all_outputs(&m, inputs);
    let mut worst = 0f64;
    for (i, (o, r)) in out.iter().zip(&REF_SYNTHETIC).enumerate() {
        worst = worst.max(check(&format!("synthetic output {i}"), o, r));
    }
    eprintln!("{test}: largest difference from TF.js {worst:.2e}");
}

/// The photo inputs: the selfie input of the whole photo, the two sex classifiers' inputs of
/// its face (made as the library makes them).
fn photo_inputs(test: &str) -> Option<[Tensor; 3]> {
    let dir = common::shared_or_skip("imm_face_db", test)?;
    let img = image_io::load_rgb(&dir.join(PHOTO)).unwrap();
    let seg = Segmenter::load(Some(&model_or_skip("selfie", test)?)).unwrap();
    let g =
        SexEstimator::load(SexNet::MiniXception, Some(&model_or_skip("gender", test)?)).unwrap();
    let f = SexEstimator::load(SexNet::FaceRes, Some(&model_or_skip("faceres", test)?)).unwrap();
    Some([
        seg.input(&img, PHOTO_PERSON).unwrap(),
        g.input(&img, PHOTO_FACE).unwrap(),
        f.input(&img, PHOTO_FACE).unwrap(),
    ])
}

/// Writes the photo inputs for `nets_reference.js` when `FACETOON_NETS_DUMP` names a folder.
#[test]
fn dump_inputs() {
    let Some(dir) = std::env::var_os("FACETOON_NETS_DUMP").map(PathBuf::from) else {
        return;
    };
    let Some(inputs) = photo_inputs("dump_inputs") else {
        return;
    };
    std::fs::create_dir_all(&dir).unwrap();
    for (name, t) in ["selfie", "gender", "faceres"].iter().zip(&inputs) {
        let bytes: Vec<u8> = t.data().iter().flat_map(|v| v.to_le_bytes()).collect();
        std::fs::write(dir.join(format!("{name}.f32")), bytes).unwrap();
    }
    eprintln!("dump_inputs: wrote the photo inputs in {}", dir.display());
}

#[test]
fn interpreter_matches_tfjs_on_a_photo() {
    let test = "interpreter_matches_tfjs_on_a_photo";
    let Some(m) = models(test) else { return };
    let Some(inputs) = photo_inputs(test) else {
        return;
    };
    for (t, &want) in inputs.iter().zip(&REF_PHOTO_INPUT_SUMS) {
        let sum: f64 = t.data().iter().map(|&v| v as f64).sum();
        assert!(
            (sum - want).abs() <= 1e-3 * want.abs().max(1.0),
            "the photo input changed: sum {sum}, recorded {want} (JPEG decoding or cropping changed?)"
        );
    }
    let out = all_outputs(&m, inputs);
    let mut worst = 0f64;
    for (i, (o, r)) in out.iter().zip(&REF_PHOTO).enumerate() {
        worst = worst.max(check(&format!("photo output {i}"), o, r));
    }
    eprintln!("{test}: largest difference from TF.js {worst:.2e}");
}

/// Writes `json` and `bin` as `m.json` + `m.bin` in `dir` and loads them.
fn load_files(dir: &Path, json: &str, bin: &[u8]) -> Result<GraphModel, tfjs::Error> {
    std::fs::write(dir.join("m.json"), json).unwrap();
    std::fs::write(dir.join("m.bin"), bin).unwrap();
    GraphModel::load(&dir.join("m.json"))
}

/// A one-convolution model: `x` (1×4×4×1) → Conv2D with the 3×3 filter `w` → `y`.
fn conv_model(op: &str, weights: &str) -> String {
    format!(
        r#"{{"format":"graph-model","modelTopology":{{"node":[
        {{"name":"x","op":"Placeholder","attr":{{"shape":{{"shape":{{"dim":[{{"size":"1"}},{{"size":"4"}},{{"size":"4"}},{{"size":"1"}}]}}}}}}}},
        {{"name":"w","op":"Const"}},
        {{"name":"y","op":"{op}","input":["x","w"],"attr":{{"padding":{{"s":"U0FNRQ=="}},"strides":{{"list":{{"i":["1","2","2","1"]}}}}}}}}]}},
        "weightsManifest":[{{"paths":["m.bin"],"weights":[{weights}]}}]}}"#
    )
}

const W3: &str = r#"{"name":"w","shape":[3,3,1,1],"dtype":"float32"}"#;

#[test]
fn hostile_model_files_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // a good one first: the same files load and run
    let m = load_files(d, &conv_model("Conv2D", W3), &[0u8; 36]).unwrap();
    let y = m.run(Tensor::zeros(vec![1, 4, 4, 1]).unwrap()).unwrap();
    assert_eq!(y[0].shape(), [1, 2, 2, 1]);

    let expect_err = |json: &str, bin: &[u8], needle: &str| match load_files(d, json, bin) {
        Ok(_) => panic!("a model that should fail with `{needle}` loaded"),
        Err(e) => assert!(
            e.to_string().contains(needle),
            "`{e}` does not say `{needle}`"
        ),
    };
    // truncated weights
    expect_err(&conv_model("Conv2D", W3), &[0u8; 35], "truncated");
    // shapes whose products overflow usize, or exceed the element cap
    expect_err(
        &conv_model(
            "Conv2D",
            r#"{"name":"w","shape":[18446744073709551615,2,1,1],"dtype":"float32"}"#,
        ),
        &[0u8; 36],
        "elements",
    );
    expect_err(
        &conv_model(
            "Conv2D",
            r#"{"name":"w","shape":[65536,65536,1,1],"dtype":"float32"}"#,
        ),
        &[0u8; 36],
        "elements",
    );
    // a negative or fractional size
    expect_err(
        &conv_model(
            "Conv2D",
            r#"{"name":"w","shape":[-3,3,1,1],"dtype":"float32"}"#,
        ),
        &[0u8; 36],
        "shape",
    );
    // an unknown op, named
    expect_err(
        &conv_model("Conv3DWithMagic", W3),
        &[0u8; 36],
        "Conv3DWithMagic",
    );
    // an unknown dtype or quantisation
    expect_err(
        &conv_model(
            "Conv2D",
            r#"{"name":"w","shape":[3,3,1,1],"dtype":"complex64"}"#,
        ),
        &[0u8; 72],
        "complex64",
    );
    expect_err(
        &conv_model(
            "Conv2D",
            r#"{"name":"w","shape":[3,3,1,1],"dtype":"float32","quantization":{"dtype":"uint8"}}"#,
        ),
        &[0u8; 9],
        "min",
    );
    // a constant the manifest lacks
    expect_err(
        &conv_model("Conv2D", r#"{"name":"v","shape":[1],"dtype":"float32"}"#),
        &[0u8; 4],
        "not in the manifest",
    );
    // a weight path outside the model's folder
    let escape = conv_model("Conv2D", W3).replace("m.bin", "../m.bin");
    expect_err(&escape, &[0u8; 36], "not a file name");
    // not JSON, JSON without nodes, attributes of the wrong kind
    expect_err("{\"format\":", &[], "JSON");
    expect_err("{}", &[], "weightsManifest");
    let bad_attr = conv_model("Conv2D", W3).replace(r#"{"s":"U0FNRQ=="}"#, r#"{"s":42}"#);
    expect_err(&bad_attr, &[0u8; 36], "padding");
    let bad_strides =
        conv_model("Conv2D", W3).replace(r#"["1","2","2","1"]"#, r#"["1","0","2","1"]"#);
    expect_err(&bad_strides, &[0u8; 36], "strides");
    // an input of the wrong shape is an error at run time
    let m = load_files(d, &conv_model("Conv2D", W3), &[0u8; 36]).unwrap();
    assert!(m.run(Tensor::zeros(vec![1, 5, 4, 1]).unwrap()).is_err());
    // weight files larger than the cap are refused before they are read
    std::fs::write(d.join("m.json"), conv_model("Conv2D", W3)).unwrap();
    let f = std::fs::File::create(d.join("m.bin")).unwrap();
    f.set_len(tfjs::MAX_WEIGHT_BYTES + 1).unwrap();
    let e = GraphModel::load(&d.join("m.json")).unwrap_err();
    assert!(e.to_string().contains("more than"), "{e}");
    // a missing weight file
    std::fs::remove_file(d.join("m.bin")).unwrap();
    assert!(matches!(
        GraphModel::load(&d.join("m.json")),
        Err(tfjs::Error::Io { .. })
    ));

    // the real models cut short, or with a byte of their JSON changed, are errors
    if let Some(p) = model_or_skip("gender", "hostile_model_files_are_errors (real models)") {
        let json = std::fs::read_to_string(&p).unwrap();
        let bin = std::fs::read(p.with_extension("bin")).unwrap();
        let json = json.replace("gender.bin", "m.bin");
        for cut in [0, 1, bin.len() / 2, bin.len() - 1] {
            expect_err(&json, &bin[..cut], "truncated");
        }
        expect_err(&json.replace("\"MaxPool\"", "\"MinPool\""), &bin, "MinPool");
        let huge = json.replace(r#"{"size":"64"}"#, r#"{"size":"99999999999999999999"}"#);
        assert_ne!(huge, json);
        expect_err(&huge, &bin, "no shape");
        let overflow = json.replacen("[3,3,64,1]", "[3,3,64,4611686018427387904]", 1);
        assert_ne!(overflow, json);
        expect_err(&overflow, &bin, "elements");
    }
}

#[test]
fn a_missing_model_says_how_to_install_it() {
    let e = tfjs::find_model("no-such-network").unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("no-such-network.json") && msg.contains("scripts/fetch-models"),
        "{msg}"
    );
    assert!(
        msg.contains(".cache/facetoon/models") || std::env::var_os("HOME").is_none(),
        "{msg}"
    );
}

/// The IMM photos: `(file name, is female)`.
fn imm_photos(dir: &Path) -> Vec<(String, bool)> {
    let mut v: Vec<(String, bool)> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().to_string();
            let stem = n.strip_suffix(".jpg")?;
            match stem.chars().last()? {
                'f' => Some((n, true)),
                'm' => Some((n, false)),
                _ => None,
            }
        })
        .collect();
    v.sort();
    v
}

#[test]
fn person_mask_of_an_imm_photo() {
    let test = "person_mask_of_an_imm_photo";
    let Some(dir) = common::shared_or_skip("imm_face_db", test) else {
        return;
    };
    let Some(p) = model_or_skip("selfie", test) else {
        return;
    };
    let Some(lmp) = common::model_or_skip(test) else {
        return;
    };
    let seg = Segmenter::load(Some(&p)).unwrap();
    let lm = Landmarker::load(Some(&lmp)).unwrap();
    let img = image_io::load_rgb(&dir.join("01-1m.jpg")).unwrap();
    let face = lm.largest_face(&GreyImage::from_rgb(&img)).unwrap();
    let region = [0.0, 0.0, img.width() as f64, img.height() as f64];
    let t0 = Instant::now();
    let mask = seg.person_mask(&img, region).unwrap();
    let dt = t0.elapsed();
    // the nose tip and the cheeks are the person, the photo's top corners are not
    for i in [30, 2, 14] {
        let [x, y] = face.points[i];
        let p = mask.at(x + 0.5, y + 0.5);
        assert!(p > 0.9, "landmark {i}: person probability {p}");
    }
    for (x, y) in [(5.0, 5.0), (635.0, 5.0)] {
        let p = mask.at(x, y);
        assert!(p < 0.1, "corner ({x}, {y}): person probability {p}");
    }
    // a region reaching outside the image works (edges repeated), a flat grey one is no person
    let wide = seg
        .person_mask(&img, [-200.0, -100.0, 840.0, 580.0])
        .unwrap();
    let [x, y] = face.points[30];
    assert!(wide.at(x, y) > 0.9);
    let grey = RgbImage::from_pixel(64, 64, facetoon_photo::image::Rgb([128, 128, 128]));
    let flat = seg.person_mask(&grey, [0.0, 0.0, 64.0, 64.0]).unwrap();
    assert!(
        flat.coverage() < 0.05,
        "a flat grey image: coverage {}",
        flat.coverage()
    );
    // the library's entry point finds the model itself
    if segment::find_model().is_ok() {
        let again = segment::person_mask(&img, region).unwrap();
        assert_eq!(again.data, mask.data);
    }
    eprintln!(
        "{test}: selfie network {:.0} ms per call (256×256, release build), person coverage {:.0} %",
        dt.as_secs_f64() * 1e3,
        100.0 * mask.coverage()
    );
}

/// `(accuracy, women right, women, men right, men, ms per call)` of `net` on the IMM photos.
fn accuracy(
    net: &SexEstimator,
    faces: &[(RgbImage, Vec<[f64; 2]>, bool, String)],
) -> (f64, usize, usize, usize, usize, f64) {
    let (mut fr, mut f, mut mr, mut m) = (0, 0, 0, 0);
    let t0 = Instant::now();
    for (img, pts, female, name) in faces {
        let e = net.estimate(img, pts).unwrap();
        if std::env::var_os("FACETOON_NETS_VERBOSE").is_some() {
            eprintln!(
                "{:?} {name}: female {:.3} age {:?}",
                net.kind(),
                e.female,
                e.age
            );
        }
        if *female {
            f += 1;
            fr += usize::from(e.is_female());
        } else {
            m += 1;
            mr += usize::from(!e.is_female());
        }
    }
    let ms = t0.elapsed().as_secs_f64() * 1e3 / faces.len() as f64;
    ((fr + mr) as f64 / (f + m) as f64, fr, f, mr, m, ms)
}

#[test]
fn sex_accuracy_on_imm() {
    let test = "sex_accuracy_on_imm";
    let Some(dir) = common::shared_or_skip("imm_face_db", test) else {
        return;
    };
    let Some(lmp) = common::model_or_skip(test) else {
        return;
    };
    let Some(fp) = model_or_skip("faceres", test) else {
        return;
    };
    let Some(gp) = model_or_skip("gender", test) else {
        return;
    };
    let lm = Landmarker::load(Some(&lmp)).unwrap();
    let faces: Vec<_> = imm_photos(&dir)
        .into_iter()
        .map(|(name, female)| {
            let img = image_io::load_rgb(&dir.join(&name)).unwrap();
            let face = lm.largest_face(&GreyImage::from_rgb(&img)).unwrap();
            (img, face.points, female, name)
        })
        .collect();
    assert_eq!(faces.len(), 192);
    let faceres = SexEstimator::load(SexNet::FaceRes, Some(&fp)).unwrap();
    let mini = SexEstimator::load(SexNet::MiniXception, Some(&gp)).unwrap();
    let mut results = Vec::new();
    for net in [&faceres, &mini] {
        let (acc, fr, f, mr, m, ms) = accuracy(net, &faces);
        let balanced = (fr as f64 / f as f64 + mr as f64 / m as f64) / 2.0;
        eprintln!(
            "{test}: {:?}: {:.1} % right ({fr}/{f} women, {mr}/{m} men; balanced {:.1} %), {ms:.0} ms per call",
            net.kind(),
            100.0 * acc,
            100.0 * balanced
        );
        results.push((acc, balanced));
    }
    // measured (dlib's landmarks, Human's crop: the box × 1.4): FaceRes 191/192 = 99.5 %
    // (balanced 98.6 %), the mini-Xception 147/192 = 76.6 % (balanced 76.0 %)
    let [(f_acc, f_bal), (m_acc, m_bal)] = results[..] else {
        unreachable!()
    };
    assert!(
        f_acc >= 0.97 && f_bal >= 0.95,
        "FaceRes: {f_acc} (balanced {f_bal})"
    );
    assert!(
        m_acc >= 0.72 && m_bal >= 0.70,
        "mini-Xception: {m_acc} (balanced {m_bal})"
    );
    // the default is the better one
    assert!(f_bal > m_bal);
    assert_eq!(sex::DEFAULT_NET, SexNet::FaceRes);
    // the library's entry point finds the default model itself
    if sex::find_model(sex::DEFAULT_NET).is_ok() {
        let (img, pts, female, name) = &faces[0];
        let e = sex::estimate_sex(img, pts).unwrap();
        assert_eq!(e.net, SexNet::FaceRes);
        assert_eq!(e.is_female(), *female, "{name}");
        assert!(
            e.age.is_some_and(|a| (10.0..90.0).contains(&a)),
            "{name}: age {:?}",
            e.age
        );
    }
}
