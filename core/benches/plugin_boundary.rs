//! The cost of the plugin boundary: the same style linked statically and loaded as a library
//! through the C ABI (one 512 × 512 frame of the fixture face), and the serialised form's parts.
//! The libraries are built first (`cargo build --release -p facetoon-*-dynamic`).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use facetoon_core::brush::fixtures;
use facetoon_core::plugin::{DynamicStyle, Manifest};
use facetoon_core::style::{Palette, Style, StyleInput};
use facetoon_sdk::abi::wire;

fn target_release() -> PathBuf {
    let exe = std::env::current_exe().expect("bench exe");
    exe.parent()
        .and_then(Path::parent)
        .expect("target/release")
        .to_path_buf()
}

fn dynamic(name: &str, dir: &Path) -> DynamicStyle {
    let lib = target_release().join(format!(
        "{}facetoon_{name}_dynamic{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ));
    let d = dir.join(name);
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(
        d.join("plugin.ron"),
        format!(
            "Plugin(name: \"{name}\", version: \"0\", abi: 1, library: ({}: {:?}))",
            std::env::consts::OS,
            lib.display().to_string()
        ),
    )
    .unwrap();
    DynamicStyle::load(&Manifest::load(&d).unwrap()).expect("load the plugin library")
}

fn boundary(c: &mut Criterion) {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let ok = std::process::Command::new(cargo)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
        .args([
            "build",
            "--release",
            "-p",
            "facetoon-sketch-dynamic",
            "-p",
            "facetoon-cartoon-dynamic",
        ])
        .status()
        .expect("cargo build")
        .success();
    assert!(ok, "building the plugin libraries failed");
    let tmp = tempfile::tempdir().unwrap();
    let strokes = fixtures::face(512.0);
    let palette = Palette::default();
    let input = StyleInput {
        strokes: &strokes,
        width: 512.0,
        height: 512.0,
        face_scale: fixtures::FACE_SCALE_512,
        palette: &palette,
        seed: 7,
        frame: 0,
        options: "",
    };
    let statics: [(&str, Box<dyn Style>); 2] = [
        ("sketch", facetoon_sketch::style()),
        ("cartoon", facetoon_cartoon::style()),
    ];
    for (name, fixed) in statics {
        let dynamic = dynamic(name, tmp.path());
        assert_eq!(
            fixed.render(&input).unwrap(),
            dynamic.render(&input).unwrap()
        );
        // Static and dynamic alternate within each measurement, so a machine whose load
        // drifts (other builds) slows both alike; the first bench reports the static halves,
        // the second the dynamic halves of the same kind of run.
        for (which, report_dynamic) in
            [("interleaved/static", false), ("interleaved/dynamic", true)]
        {
            c.bench_function(&format!("{name}/{which}"), |b| {
                b.iter_custom(|iters| {
                    let (mut d, mut s) = (Duration::ZERO, Duration::ZERO);
                    for _ in 0..iters {
                        let t = Instant::now();
                        std::hint::black_box(dynamic.render(std::hint::black_box(&input)).unwrap());
                        d += t.elapsed();
                        let t = Instant::now();
                        std::hint::black_box(fixed.render(std::hint::black_box(&input)).unwrap());
                        s += t.elapsed();
                    }
                    if report_dynamic {
                        d
                    } else {
                        s
                    }
                })
            });
        }
        c.bench_function(&format!("{name}/static"), |b| {
            b.iter(|| fixed.render(std::hint::black_box(&input)).unwrap())
        });
        c.bench_function(&format!("{name}/dynamic"), |b| {
            b.iter(|| dynamic.render(std::hint::black_box(&input)).unwrap())
        });
        let scene = fixed.render(&input).unwrap();
        let bytes = wire::encode_scene(&scene);
        eprintln!(
            "{name}: {} strokes in {} bytes, scene of {} items in {} bytes",
            strokes.len(),
            wire::encode_input(&input).len(),
            scene.items.len(),
            bytes.len()
        );
        c.bench_function(&format!("{name}/wire/encode+decode_scene"), |b| {
            b.iter(|| {
                let e = wire::encode_scene(std::hint::black_box(&scene));
                wire::decode_scene(&e, &wire::Limits::default()).unwrap()
            })
        });
        // What any other form must do at least: copy the scene into host memory.
        c.bench_function(&format!("{name}/scene_clone"), |b| {
            b.iter(|| std::hint::black_box(&scene).clone())
        });
        c.bench_function(&format!("{name}/rasterize_512"), |b| {
            b.iter(|| scene.rasterize(1.0).unwrap())
        });
    }
    c.bench_function("wire/encode+decode_input", |b| {
        b.iter(|| wire::decode_input(&wire::encode_input(std::hint::black_box(&input))).unwrap())
    });
}

criterion_group!(benches, boundary);
criterion_main!(benches);
