//! Smooth curves for building synthetic landmark components: a centripetal Catmull–Rom spline
//! through key points, resampled at equal arc length.

use kurbo::Point;

/// Dense polyline of the centripetal Catmull–Rom spline (α = ½, Barry–Goldman form) through
/// `keys`, with `per_segment` samples per key interval. The end tangents come from mirrored
/// phantom points `2·P₀ − P₁`. Centripetal parametrisation never forms cusps or loops inside a
/// segment, so the result is a plausible curve. Fewer than two keys are returned as is.
pub(crate) fn catmull_rom(keys: &[Point], per_segment: usize) -> Vec<Point> {
    if keys.len() < 2 {
        return keys.to_vec();
    }
    let n = keys.len();
    let at = |i: isize| -> Point {
        if i < 0 {
            (keys[0].to_vec2() * 2.0 - keys[1].to_vec2()).to_point()
        } else if i as usize >= n {
            (keys[n - 1].to_vec2() * 2.0 - keys[n - 2].to_vec2()).to_point()
        } else {
            keys[i as usize]
        }
    };
    let mut out = vec![keys[0]];
    for i in 0..n - 1 {
        let p = [
            at(i as isize - 1),
            at(i as isize),
            at(i as isize + 1),
            at(i as isize + 2),
        ];
        for s in 1..=per_segment {
            out.push(segment_point(&p, s as f64 / per_segment as f64));
        }
    }
    out
}

/// Point at fraction `u ∈ [0, 1]` of the centripetal segment between `p[1]` and `p[2]`.
fn segment_point(p: &[Point; 4], u: f64) -> Point {
    let knot = |a: Point, b: Point| a.distance(b).sqrt().max(1e-9);
    let t0 = 0.0;
    let t1 = t0 + knot(p[0], p[1]);
    let t2 = t1 + knot(p[1], p[2]);
    let t3 = t2 + knot(p[2], p[3]);
    let t = t1 + u * (t2 - t1);
    let lerp = |a: Point, b: Point, ta: f64, tb: f64| a.lerp(b, (t - ta) / (tb - ta));
    let a1 = lerp(p[0], p[1], t0, t1);
    let a2 = lerp(p[1], p[2], t1, t2);
    let a3 = lerp(p[2], p[3], t2, t3);
    let b1 = lerp(a1, a2, t0, t2);
    let b2 = lerp(a2, a3, t1, t3);
    lerp(b1, b2, t1, t2)
}

/// `n ≥ 2` points spaced at equal arc length along `poly`, the first and last being the
/// polyline's ends. A degenerate (zero-length) polyline gives `n` copies of its first point.
pub(crate) fn resample(poly: &[Point], n: usize) -> Vec<Point> {
    let Some(&first) = poly.first() else {
        return Vec::new();
    };
    let mut cum = vec![0.0];
    for w in poly.windows(2) {
        cum.push(cum.last().copied().unwrap_or(0.0) + w[0].distance(w[1]));
    }
    let total = *cum.last().unwrap_or(&0.0);
    if total <= 0.0 || n < 2 {
        return vec![first; n];
    }
    let mut out = Vec::with_capacity(n);
    let mut j = 0;
    for k in 0..n {
        let s = total * k as f64 / (n - 1) as f64;
        while j + 2 < cum.len() && cum[j + 1] < s {
            j += 1;
        }
        let seg = (cum[j + 1] - cum[j]).max(1e-12);
        out.push(poly[j].lerp(poly[j + 1], ((s - cum[j]) / seg).clamp(0.0, 1.0)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spline_interpolates_keys_and_resample_is_equal_arc_length() {
        let keys = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 0.0),
        ];
        let dense = catmull_rom(&keys, 50);
        assert!(dense[50].distance(keys[1]) < 1e-9);
        assert!(dense.last().unwrap().distance(keys[2]) < 1e-9);
        let r = resample(&dense, 9);
        let d: Vec<f64> = r.windows(2).map(|w| w[0].distance(w[1])).collect();
        let mean = d.iter().sum::<f64>() / d.len() as f64;
        assert!(d.iter().all(|x| (x - mean).abs() < 0.02 * mean), "{d:?}");
        // On a straight line resampling is exact.
        let line = [Point::new(0.0, 0.0), Point::new(4.0, 0.0)];
        let r = resample(&line, 5);
        for (k, p) in r.iter().enumerate() {
            assert!((p.x - k as f64).abs() < 1e-12 && p.y == 0.0);
        }
    }
}
