//! Criterion benchmark: one transfer frame (ibug68, 68 points, K = 16, full mode).
use criterion::{criterion_group, criterion_main, Criterion};
use facetoon_core::database::ExpressionDb;
use facetoon_core::population::{builtin_sequence, default_population, sample_face};
use facetoon_core::shape_model::ShapeModel;
use facetoon_core::transfer::{Params, Transfer};
use facetoon_core::Scheme;

fn bench(c: &mut Criterion) {
    let scheme = Scheme::ibug68();
    let db = ExpressionDb::from_population(default_population());
    let model = ShapeModel::train(&db.training_shapes(), 0.995).unwrap();
    let seq = builtin_sequence("happy").unwrap();
    let face = sample_face();
    let t = Transfer::new(&scheme, &model, &db, &face, &seq[0], &Params::default()).unwrap();
    let frame = &seq[seq.len() / 2];
    c.bench_function("transfer frame (68 pts, K=16, full)", |b| {
        b.iter(|| t.frame(std::hint::black_box(frame)).unwrap())
    });
    c.bench_function("transfer setup (kNN + QP matrices)", |b| {
        b.iter(|| Transfer::new(&scheme, &model, &db, &face, &seq[0], &Params::default()).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
