//! The One-Euro filter (Casiez, Roussel & Vogel, CHI 2012): an adaptive low-pass filter whose
//! cut-off rises with speed, so slow jitter is smoothed away while fast motion keeps little lag.

/// A One-Euro filter for one scalar signal.
#[derive(Clone, Debug)]
pub struct OneEuro {
    /// Cut-off frequency at rest (Hz): lower smooths more.
    pub min_cutoff: f64,
    /// How fast the cut-off grows with speed: higher lags less in fast motion.
    pub beta: f64,
    /// Cut-off of the speed estimate (Hz).
    pub d_cutoff: f64,
    prev: Option<(f64, f64)>,
}

fn alpha(cutoff: f64, dt: f64) -> f64 {
    let tau = 1.0 / (2.0 * std::f64::consts::PI * cutoff);
    1.0 / (1.0 + tau / dt)
}

impl OneEuro {
    /// A filter with the given parameters.
    pub fn new(min_cutoff: f64, beta: f64, d_cutoff: f64) -> Self {
        OneEuro {
            min_cutoff,
            beta,
            d_cutoff,
            prev: None,
        }
    }

    /// Filters the next sample, taken `dt` seconds after the previous one.
    pub fn filter(&mut self, x: f64, dt: f64) -> f64 {
        match self.prev {
            None => {
                self.prev = Some((x, 0.0));
                x
            }
            Some((prev_x, prev_dx)) => {
                let dt = dt.max(1e-6);
                let dx = (x - prev_x) / dt;
                let ad = alpha(self.d_cutoff, dt);
                let dx_hat = ad * dx + (1.0 - ad) * prev_dx;
                let cutoff = self.min_cutoff + self.beta * dx_hat.abs();
                let a = alpha(cutoff, dt);
                let x_hat = a * x + (1.0 - a) * prev_x;
                self.prev = Some((x_hat, dx_hat));
                x_hat
            }
        }
    }
}

/// One-Euro filters for a whole landmark track, each coordinate on its own.
#[derive(Clone, Debug)]
pub struct PointsFilter {
    filters: Vec<[OneEuro; 2]>,
    proto: OneEuro,
}

impl PointsFilter {
    /// Filters for tracks in pixels, with parameters given relative to the face size:
    /// `min_cutoff` in Hz and `beta` per (face widths per second).
    pub fn new(min_cutoff: f64, beta: f64) -> Self {
        PointsFilter {
            filters: Vec::new(),
            proto: OneEuro::new(min_cutoff, beta, 1.0),
        }
    }

    /// Smooths one frame of points, `dt` seconds after the previous frame. `scale` (e.g. the
    /// face box width) makes the filter independent of the image size.
    pub fn filter(&mut self, points: &[[f64; 2]], dt: f64, scale: f64) -> Vec<[f64; 2]> {
        if self.filters.len() != points.len() {
            self.filters = vec![[self.proto.clone(), self.proto.clone()]; points.len()];
        }
        let s = scale.max(1e-9);
        points
            .iter()
            .zip(&mut self.filters)
            .map(|(p, f)| [f[0].filter(p[0] / s, dt) * s, f[1].filter(p[1] / s, dt) * s])
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_passes_unchanged() {
        let mut f = OneEuro::new(1.0, 0.0, 1.0);
        for _ in 0..10 {
            assert!((f.filter(3.5, 1.0 / 30.0) - 3.5).abs() < 1e-12);
        }
    }

    #[test]
    fn with_zero_beta_it_is_the_exponential_filter_of_its_cutoff() {
        let mut f = OneEuro::new(2.0, 0.0, 1.0);
        let dt = 0.04;
        f.filter(0.0, dt);
        let a = 1.0 / (1.0 + 1.0 / (2.0 * std::f64::consts::PI * 2.0) / dt);
        let y = f.filter(1.0, dt);
        assert!((y - a).abs() < 1e-12);
        let y2 = f.filter(1.0, dt);
        assert!((y2 - (a + (1.0 - a) * a)).abs() < 1e-12);
    }

    #[test]
    fn jitter_is_reduced_and_a_fast_move_is_followed() {
        let dt = 1.0 / 30.0;
        // jitter ±1 around 100
        let mut f = OneEuro::new(1.0, 0.05, 1.0);
        let mut out = Vec::new();
        for i in 0..60 {
            let x = 100.0 + if i % 2 == 0 { 1.0 } else { -1.0 };
            out.push(f.filter(x, dt));
        }
        let spread = out[30..].iter().cloned().fold(f64::MIN, f64::max)
            - out[30..].iter().cloned().fold(f64::MAX, f64::min);
        assert!(spread < 0.5, "jitter spread {spread}");
        // a step of 200: with beta the filter catches up within a few frames
        let mut g = OneEuro::new(1.0, 0.05, 1.0);
        g.filter(0.0, dt);
        let mut y = 0.0;
        for _ in 0..8 {
            y = g.filter(200.0, dt);
        }
        assert!(y > 190.0, "lag: {y}");
        // without beta it lags far more
        let mut h = OneEuro::new(1.0, 0.0, 1.0);
        h.filter(0.0, dt);
        let mut z = 0.0;
        for _ in 0..8 {
            z = h.filter(200.0, dt);
        }
        assert!(z < y);
    }
}
