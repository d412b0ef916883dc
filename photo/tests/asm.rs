//! The ASM against the ERT on IMM photos of subjects left out of the ASM's training.

use crate::common;

use facetoon_photo::asm::{read_asf, Asm};
use facetoon_photo::{image_io, GreyImage, Landmarker};

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn asm_leaves_subjects_out_and_is_compared_with_the_ert() {
    let test = "asm_leaves_subjects_out";
    let Some(dir) = common::shared_or_skip("imm_face_db", test) else {
        return;
    };
    let Some(model) = common::model_or_skip(test) else {
        return;
    };
    // train on subjects 01–24, test on 25–32 (48 photos)
    let t = std::time::Instant::now();
    let asm = Asm::train_imm(&dir, &(25..=32).collect::<Vec<_>>()).unwrap();
    println!(
        "ASM trained in {:.1} s: {} modes",
        t.elapsed().as_secs_f64(),
        asm.modes.len()
    );
    let tmp = tempfile::tempdir().unwrap();
    let p = tmp.path().join("asm.ron");
    asm.save(&p).unwrap();
    let asm = Asm::load(&p).unwrap();
    let lm = Landmarker::load(Some(&model)).unwrap();
    let dist = |a: [f64; 2], b: [f64; 2]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
    let pairs = [(21, 36), (13, 45), (25, 39), (17, 42), (39, 48), (43, 54)];
    let (mut asm58, mut asm6, mut ert6) = (Vec::new(), Vec::new(), Vec::new());
    let (mut t_asm, mut t_ert) = (0.0, 0.0);
    let mut by_type: Vec<Vec<f64>> = vec![Vec::new(); 6];
    for s in 25..=32 {
        for k in 1..=6 {
            let stem = std::fs::read_dir(&dir)
                .unwrap()
                .flatten()
                .map(|e| e.path())
                .find(|p| {
                    let n = p.file_name().unwrap().to_string_lossy().to_string();
                    n.starts_with(&format!("{s:02}-{k}")) && n.ends_with(".jpg")
                })
                .unwrap();
            let g = GreyImage::from_rgb(&image_io::load_rgb(&stem).unwrap());
            let (truth, _) = read_asf(&stem.with_extension("asf"), 640.0, 480.0).unwrap();
            let iod = dist(truth[21], truth[13]);
            let t = std::time::Instant::now();
            let a = asm.detect_and_fit(&g).unwrap();
            t_asm += t.elapsed().as_secs_f64();
            let t = std::time::Instant::now();
            let e = lm.largest_face(&g).unwrap().points;
            t_ert += t.elapsed().as_secs_f64();
            asm58.push(a.iter().zip(&truth).map(|(p, q)| dist(*p, *q)).sum::<f64>() / 58.0 / iod);
            by_type[k - 1].push(*asm58.last().unwrap());
            asm6.push(
                pairs
                    .iter()
                    .map(|&(i, _)| dist(a[i], truth[i]))
                    .sum::<f64>()
                    / 6.0
                    / iod,
            );
            ert6.push(
                pairs
                    .iter()
                    .map(|&(i, j)| dist(e[j], truth[i]))
                    .sum::<f64>()
                    / 6.0
                    / iod,
            );
        }
    }
    for (k, v) in by_type.iter().enumerate() {
        println!(
            "ASM, photo type {}: mean {:.4} over {} photos",
            k + 1,
            v.iter().sum::<f64>() / v.len() as f64,
            v.len()
        );
    }
    let stats = |v: &mut Vec<f64>| {
        v.sort_by(|a, b| a.total_cmp(b));
        let n = v.len();
        (
            v.iter().sum::<f64>() / n as f64,
            v[n / 2],
            v.iter().filter(|e| **e > 0.1).count(),
        )
    };
    let (a58, a58m, a58f) = stats(&mut asm58);
    let (a6, a6m, a6f) = stats(&mut asm6);
    let (e6, e6m, e6f) = stats(&mut ert6);
    let n = asm6.len();
    println!("ASM, all 58 points: mean {a58:.4} median {a58m:.4}, {a58f}/{n} over 0.1");
    println!(
        "ASM, 6 shared points: mean {a6:.4} median {a6m:.4}, {a6f}/{n} over 0.1; {:.1} ms/photo",
        t_asm / n as f64 * 1e3
    );
    println!(
        "ERT, 6 shared points: mean {e6:.4} median {e6m:.4}, {e6f}/{n} over 0.1; {:.1} ms/photo",
        t_ert / n as f64 * 1e3
    );
    assert!(a58 < 0.10, "ASM mean error {a58}");
    assert!(e6 < a6, "the ERT should beat the classic ASM");
}
