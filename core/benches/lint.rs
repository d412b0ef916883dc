//! Linting time against template size: the bundled `ava` template with `n` extra paths, all
//! listed in its `template.ron`. Linear in `n` (line numbers come from an index built once;
//! duplicate ids from the parser), where it used to be quadratic (100k paths took 171 s).
//! Run: `cargo bench -p facetoon-core --bench lint`.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use facetoon_core::template;

fn big(n: usize) -> (String, String) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../templates/ava");
    let svg = std::fs::read_to_string(dir.join("template.svg")).unwrap();
    let ron = std::fs::read_to_string(dir.join("template.ron")).unwrap();
    let close = svg.rfind("</svg>").unwrap();
    let paths: String = (0..n)
        .map(|i| format!("<path id=\"x{i}\" d=\"M 200 300 L 220 320\"/>\n"))
        .collect();
    let at = ron.find("strokes: {").unwrap() + "strokes: {".len();
    let entries: String = (0..n)
        .map(|i| format!("\n    \"x{i}\": (part: other, role: detail, order: 90),"))
        .collect();
    (
        format!("{}{entries}{}", &ron[..at], &ron[at..]),
        format!("{}{paths}{}", &svg[..close], &svg[close..]),
    )
}

fn lint(c: &mut Criterion) {
    let mut g = c.benchmark_group("lint_template_with_extra_paths");
    g.sample_size(10);
    let dir = Path::new("ava");
    for n in [5_000, 20_000] {
        let (ron, svg) = big(n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| black_box(template::lint_texts(dir, &ron, &svg)))
        });
    }
    g.finish();
}

criterion_group!(benches, lint);
criterion_main!(benches);
