//! The polyline-level brush functions give exactly what the path-level ones give.

use facetoon_sdk::brush::{
    default_max_segment, fixtures, flatten, flatten_for_jitter, jitter, jitter_polylines,
    polylines_to_path, taper_profile, variable_width_outline, variable_width_outline_polylines,
    Rng,
};

#[test]
fn jitter_of_polylines_is_jitter_of_the_path() {
    for (k, s) in fixtures::face(512.0).iter().enumerate() {
        let tol = 0.3;
        let mut a = Rng::from_seed(k as u64);
        let mut b = a.clone();
        let whole = jitter(&s.path, 2.5, 5, &mut a, tol);
        let polys = flatten_for_jitter(&s.path, tol, default_max_segment(tol));
        let parts = polylines_to_path(&jitter_polylines(&polys, 2.5, 5, &mut b));
        assert_eq!(whole, parts, "stroke {}", s.id);
        assert_eq!(a, b, "the generators advance alike");
        // And the outline of the jittered polylines is the outline of the jittered path.
        let polys = flatten(&whole, tol);
        let w = taper_profile(0.7, 2.0);
        assert_eq!(
            variable_width_outline(&whole, &w, tol),
            variable_width_outline_polylines(&polys, &w, tol, default_max_segment(tol)),
            "stroke {}",
            s.id
        );
    }
}

#[test]
fn a_coarser_segment_gives_fewer_vertices_on_the_same_line() {
    let s = &fixtures::face(512.0)[0];
    let fine = flatten_for_jitter(&s.path, 0.3, 3.6);
    let coarse = flatten_for_jitter(&s.path, 0.3, 7.2);
    let n = |p: &[facetoon_sdk::brush::Polyline]| p.iter().map(|l| l.points.len()).sum::<usize>();
    assert!(n(&coarse) < n(&fine));
    // Every coarse vertex lies on the fine polyline's path (subdivision only adds points on
    // the flattened chords).
    let flat = flatten(&s.path, 0.3);
    for (c, f) in coarse.iter().zip(&flat) {
        for p in &f.points {
            assert!(c.points.iter().any(|q| q.distance(*p) < 1e-9));
        }
    }
}
