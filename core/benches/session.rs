//! Criterion benchmark of [`Session::update`]: what a save costs in `render --watch` (one
//! 512 px frame, PNG encoded, as written to disk): a style-preset edit (restyle and render), a
//! template edit (reload the templates, choose, fit, render), a face edit (re-transfer and fit).
use std::path::{Path, PathBuf};

use criterion::{criterion_group, criterion_main, Criterion};
use facetoon_core::plugin::{Chosen, Plugins};
use facetoon_core::population::{builtin_sequence, sample_face};
use facetoon_core::session::{Inputs, Motion, Session, Settings, Sources};
use facetoon_core::{template, Result, Shape};

struct Bench {
    preset: PathBuf,
}

impl Inputs for Bench {
    fn face(&mut self) -> Result<Shape> {
        Ok(sample_face())
    }
    fn style(&mut self) -> Result<Chosen> {
        Plugins::new(&[facetoon_sketch::style, facetoon_cartoon::style])
            .resolve(self.preset.to_str().unwrap(), "")
    }
    fn sequence(&mut self, spec: &str) -> Result<(Vec<Shape>, Shape)> {
        let f = builtin_sequence(spec.trim_start_matches("builtin:"))?;
        let n = f[0].clone();
        Ok((f, n))
    }
    fn sources(&self) -> Sources {
        Sources {
            face: vec![PathBuf::from("face.json")],
            style: vec![self.preset.clone()],
            sequence: Vec::new(),
        }
    }
}

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let preset = root.join("styles/comic.ron");
    let templates = template::default_root();
    let settings = Settings {
        template: "ava".into(),
        motion: Motion::Apex("builtin:happy".into()),
        ..Settings::default()
    };
    let mut session = Session::new(
        settings,
        Box::new(Bench {
            preset: preset.clone(),
        }),
    )
    .expect("session");
    let mut save = |changed: &Path| {
        session.update(&[changed.to_path_buf()]).unwrap();
        session.still().unwrap().to_png(1.0).unwrap()
    };
    let template_file = templates.join("ava/template.ron");
    c.bench_function(
        "session update: style edit (restyle, render, PNG; 512 px)",
        |b| b.iter(|| save(&preset)),
    );
    c.bench_function(
        "session update: template edit (load, choose, fit, render, PNG; 512 px)",
        |b| b.iter(|| save(&template_file)),
    );
    c.bench_function(
        "session update: face edit (transfer, fit, render, PNG; 512 px)",
        |b| b.iter(|| save(Path::new("face.json"))),
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
