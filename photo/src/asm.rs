//! A classic Active Shape Model (Cootes, Taylor, Cooper & Graham 1995; Cootes & Taylor's
//! multi-resolution search): a PCA model of aligned shapes, grey-level profiles along the
//! normals at every landmark (mean and covariance of the normalised derivative, per pyramid
//! level), and a search that moves each point to its best-matching profile position, then
//! projects the shape back into the model (±3 standard deviations).
//!
//! Trained here on the IMM face database's 58-point annotations (`.asf`), started from the
//! face detector's box.

use std::path::Path;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::detect::{BoxCorrection, DetectOptions, FaceDetector};
use crate::image_io::{self, GreyImage};
use crate::Error;

/// Pixels sampled on each side of a landmark for its profile.
const K: usize = 4;
/// Positions searched on each side during the search.
const M: i64 = 3;
/// Pyramid levels (0 = full resolution).
const LEVELS: usize = 3;
/// Iterations per level.
const ITERS: usize = 8;

/// A trained ASM.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Asm {
    /// Number of landmarks.
    pub n: usize,
    /// For each landmark, the two neighbours whose difference gives the contour direction.
    pub neighbours: Vec<(usize, usize)>,
    /// Mean aligned shape `[x0, y0, x1, y1, ...]` (centred, unit RMS radius).
    pub mean: Vec<f64>,
    /// Modes of variation (each `2n` long) and their variances.
    pub modes: Vec<Vec<f64>>,
    /// Variance of every mode.
    pub variances: Vec<f64>,
    /// Per level, per landmark: mean profile (`2K` values) and inverse covariance (row-major).
    pub profiles: Vec<Vec<(Vec<f64>, Vec<f64>)>>,
    /// Mean shape placement relative to the detector's raw box: the similarity's `a` and `b`
    /// over the box width, and the centre offset in box widths (medians over the training set).
    pub placement: [f64; 4],
}

/// One annotated training photo.
pub struct Sample {
    /// The photo, grey.
    pub image: GreyImage,
    /// The landmarks, pixels.
    pub points: Vec<[f64; 2]>,
}

/// An annotation: the points and each point's two contour neighbours.
pub type Annotation = (Vec<[f64; 2]>, Vec<(usize, usize)>);

/// Reads an IMM `.asf` file: the points (pixels, for a `w`×`h` image) and each point's
/// `(connects_from, connects_to)` neighbours.
pub fn read_asf(path: &Path, w: f64, h: f64) -> Result<Annotation, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::Io(path.to_path_buf(), e))?;
    let mut pts = Vec::new();
    let mut nb = Vec::new();
    for line in text.lines().filter(|l| !l.trim_start().starts_with('#')) {
        let v: Vec<&str> = line.split_whitespace().collect();
        if v.len() < 7 {
            continue;
        }
        let num = |s: &str| -> Result<f64, Error> {
            s.parse()
                .map_err(|_| Error::Image(format!("{}: bad number `{s}`", path.display())))
        };
        pts.push([num(v[2])? * w, num(v[3])? * h]);
        nb.push((num(v[5])? as usize, num(v[6])? as usize));
    }
    if pts.is_empty() || nb.iter().any(|&(a, b)| a >= pts.len() || b >= pts.len()) {
        return Err(Error::Image(format!(
            "{}: not an IMM .asf annotation",
            path.display()
        )));
    }
    Ok((pts, nb))
}

fn centroid(s: &[f64]) -> (f64, f64) {
    let n = s.len() / 2;
    let (mut x, mut y) = (0.0, 0.0);
    for i in 0..n {
        x += s[2 * i];
        y += s[2 * i + 1];
    }
    (x / n as f64, y / n as f64)
}

/// The similarity `(a, b, tx, ty)` (`x' = a x − b y + tx`, `y' = b x + a y + ty`) that maps
/// `from` onto `to` in the least-squares sense.
fn similarity(from: &[f64], to: &[f64]) -> [f64; 4] {
    let (fx, fy) = centroid(from);
    let (tx, ty) = centroid(to);
    let (mut sxx, mut sab, mut sba) = (0.0, 0.0, 0.0);
    for i in 0..from.len() / 2 {
        let (x, y) = (from[2 * i] - fx, from[2 * i + 1] - fy);
        let (u, v) = (to[2 * i] - tx, to[2 * i + 1] - ty);
        sxx += x * x + y * y;
        sab += x * u + y * v;
        sba += x * v - y * u;
    }
    let a = sab / sxx.max(1e-12);
    let b = sba / sxx.max(1e-12);
    [a, b, tx - (a * fx - b * fy), ty - (b * fx + a * fy)]
}

fn apply(t: [f64; 4], s: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; s.len()];
    for i in 0..s.len() / 2 {
        let (x, y) = (s[2 * i], s[2 * i + 1]);
        out[2 * i] = t[0] * x - t[1] * y + t[2];
        out[2 * i + 1] = t[1] * x + t[0] * y + t[3];
    }
    out
}

fn invert(t: [f64; 4]) -> [f64; 4] {
    let d = t[0] * t[0] + t[1] * t[1];
    let (a, b) = (t[0] / d, -t[1] / d);
    [a, b, -(a * t[2] - b * t[3]), -(b * t[2] + a * t[3])]
}

fn normalise(s: &[f64]) -> Vec<f64> {
    let (cx, cy) = centroid(s);
    let mut out: Vec<f64> = s.chunks(2).flat_map(|p| [p[0] - cx, p[1] - cy]).collect();
    let r = (out.iter().map(|v| v * v).sum::<f64>() / (s.len() / 2) as f64).sqrt();
    out.iter_mut().for_each(|v| *v /= r.max(1e-12));
    out
}

/// Halves an image `l` times (2×2 means).
fn pyramid(img: &GreyImage) -> Vec<GreyImage> {
    let mut out = vec![img.clone()];
    for _ in 1..LEVELS {
        let p = out.last().unwrap();
        let (w, h) = (p.width / 2, p.height / 2);
        let mut px = vec![0u8; w * h];
        for y in 0..h {
            for x in 0..w {
                let s = p.pixels[2 * y * p.width + 2 * x] as u32
                    + p.pixels[2 * y * p.width + 2 * x + 1] as u32
                    + p.pixels[(2 * y + 1) * p.width + 2 * x] as u32
                    + p.pixels[(2 * y + 1) * p.width + 2 * x + 1] as u32;
                px[y * w + x] = (s / 4) as u8;
            }
        }
        out.push(GreyImage {
            width: w,
            height: h,
            pixels: px,
        });
    }
    out
}

fn pixel(img: &GreyImage, x: f64, y: f64) -> f64 {
    let (xi, yi) = (x.round(), y.round());
    if xi < 0.0 || yi < 0.0 || xi >= img.width as f64 || yi >= img.height as f64 {
        return 0.0;
    }
    img.pixels[yi as usize * img.width + xi as usize] as f64
}

/// Unit normal at landmark `i` of shape `s` (pixels of the level).
fn normal(s: &[f64], nb: (usize, usize), i: usize) -> (f64, f64) {
    let (a, b) = if nb.0 == i && nb.1 == i { (i, i) } else { nb };
    let (dx, dy) = (s[2 * b] - s[2 * a], s[2 * b + 1] - s[2 * a + 1]);
    let l = (dx * dx + dy * dy).sqrt();
    if l < 1e-9 {
        (1.0, 0.0)
    } else {
        (-dy / l, dx / l)
    }
}

/// The normalised derivative profile of `2·len` values centred `off` steps along the normal.
fn profile(img: &GreyImage, c: (f64, f64), n: (f64, f64), off: i64, len: usize) -> Vec<f64> {
    let samples: Vec<f64> = (-(len as i64)..=(len as i64))
        .map(|k| {
            let t = (k + off) as f64;
            pixel(img, c.0 + t * n.0, c.1 + t * n.1)
        })
        .collect();
    let mut d: Vec<f64> = samples.windows(2).map(|w| w[1] - w[0]).collect();
    let s = d.iter().map(|v| v.abs()).sum::<f64>();
    if s > 0.0 {
        d.iter_mut().for_each(|v| *v /= s);
    }
    d
}

impl Asm {
    /// Trains on annotated photos whose points connect as `neighbours`; `variance` is the
    /// share of shape variance the model keeps.
    pub fn train(
        samples: &[Sample],
        neighbours: &[(usize, usize)],
        variance: f64,
    ) -> Result<Asm, Error> {
        if samples.len() < 3 {
            return Err(Error::Image(
                "an ASM needs at least 3 annotated photos".into(),
            ));
        }
        let n = neighbours.len();
        let shapes: Vec<Vec<f64>> = samples
            .iter()
            .map(|s| s.points.iter().flat_map(|p| [p[0], p[1]]).collect())
            .collect();
        // generalised Procrustes alignment
        let mut mean = normalise(&shapes[0]);
        let mut aligned: Vec<Vec<f64>> = Vec::new();
        for _ in 0..10 {
            aligned = shapes
                .iter()
                .map(|s| apply(similarity(s, &mean), s))
                .collect();
            let mut m = vec![0.0; 2 * n];
            for a in &aligned {
                for (mi, ai) in m.iter_mut().zip(a) {
                    *mi += ai / aligned.len() as f64;
                }
            }
            let m = normalise(&m);
            let m = apply(similarity(&m, &mean), &m);
            mean = normalise(&m);
        }
        // PCA
        let rows = aligned.len();
        let mut data = DMatrix::zeros(rows, 2 * n);
        for (r, a) in aligned.iter().enumerate() {
            for c in 0..2 * n {
                data[(r, c)] = a[c] - mean[c];
            }
        }
        let cov = data.transpose() * &data / (rows as f64 - 1.0);
        let eig = cov.symmetric_eigen();
        let mut order: Vec<usize> = (0..2 * n).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
        let total: f64 = eig.eigenvalues.iter().filter(|v| **v > 0.0).sum();
        let (mut modes, mut variances, mut acc) = (Vec::new(), Vec::new(), 0.0);
        for &k in &order {
            let l = eig.eigenvalues[k];
            if l <= 0.0 || acc >= variance * total {
                break;
            }
            acc += l;
            variances.push(l);
            modes.push(eig.eigenvectors.column(k).iter().cloned().collect());
        }
        // profiles per level and landmark
        let mut profiles = Vec::new();
        let pyramids: Vec<Vec<GreyImage>> = samples.iter().map(|s| pyramid(&s.image)).collect();
        for level in 0..LEVELS {
            let f = 0.5f64.powi(level as i32);
            let mut per_point = Vec::new();
            for i in 0..n {
                let gs: Vec<Vec<f64>> = samples
                    .iter()
                    .zip(&pyramids)
                    .zip(&shapes)
                    .map(|((_, pyr), s)| {
                        let sl: Vec<f64> = s.iter().map(|v| v * f).collect();
                        let nrm = normal(&sl, neighbours[i], i);
                        profile(&pyr[level], (sl[2 * i], sl[2 * i + 1]), nrm, 0, K)
                    })
                    .collect();
                let d = 2 * K;
                let mut gm = DVector::zeros(d);
                for g in &gs {
                    gm += DVector::from_column_slice(g);
                }
                gm /= gs.len() as f64;
                let mut c = DMatrix::zeros(d, d);
                for g in &gs {
                    let e = DVector::from_column_slice(g) - &gm;
                    c += &e * e.transpose();
                }
                c /= gs.len() as f64;
                let reg = c.trace() / d as f64 * 0.05 + 1e-9;
                for k in 0..d {
                    c[(k, k)] += reg;
                }
                let inv = c
                    .try_inverse()
                    .ok_or_else(|| Error::Image("singular profile covariance".into()))?;
                per_point.push((gm.iter().cloned().collect(), inv.iter().cloned().collect()));
            }
            profiles.push(per_point);
        }
        // placement of the mean shape in the detector's raw box
        let det = FaceDetector::new();
        let opts = DetectOptions {
            correction: BoxCorrection::NONE,
            // the ASM is placed in upright boxes
            tilt: 0.0,
            ..DetectOptions::default()
        };
        let mut place = Vec::new();
        for (s, shape) in samples.iter().zip(&shapes) {
            let Some(d) = det
                .detect(&s.image, &opts)
                .into_iter()
                .max_by(|a, b| a.raw[2].total_cmp(&b.raw[2]))
            else {
                continue;
            };
            let t = similarity(&mean, shape);
            let w = d.raw[2];
            let (cx, cy) = (d.raw[0] + w / 2.0, d.raw[1] + d.raw[3] / 2.0);
            place.push([t[0] / w, t[1] / w, (t[2] - cx) / w, (t[3] - cy) / w]);
        }
        if place.is_empty() {
            return Err(Error::NoFace(
                "no face was detected in any training photo".into(),
            ));
        }
        let median = |k: usize| {
            let mut v: Vec<f64> = place.iter().map(|p| p[k]).collect();
            v.sort_by(|a, b| a.total_cmp(b));
            v[v.len() / 2]
        };
        let placement = [median(0), median(1), median(2), median(3)];
        Ok(Asm {
            n,
            neighbours: neighbours.to_vec(),
            mean,
            modes,
            variances,
            profiles,
            placement,
        })
    }

    /// Trains on an IMM folder (`NN-Tg.jpg` + `.asf`), skipping the subjects in `exclude`.
    pub fn train_imm(dir: &Path, exclude: &[u32]) -> Result<Asm, Error> {
        let mut files: Vec<_> = std::fs::read_dir(dir)
            .map_err(|e| Error::Io(dir.to_path_buf(), e))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "asf"))
            .filter(|p| {
                let subj: Option<u32> = p
                    .file_name()
                    .and_then(|n| n.to_str())
                    .and_then(|n| n.get(..2))
                    .and_then(|s| s.parse().ok());
                subj.is_some_and(|s| !exclude.contains(&s))
            })
            .collect();
        files.sort();
        let mut samples = Vec::new();
        let mut nb = Vec::new();
        for f in &files {
            let img = image_io::load_rgb(&f.with_extension("jpg"))?;
            let (pts, n) = read_asf(f, img.width() as f64, img.height() as f64)?;
            nb = n;
            samples.push(Sample {
                image: GreyImage::from_rgb(&img),
                points: pts,
            });
        }
        Asm::train(&samples, &nb, 0.90)
    }

    /// Saves as RON.
    pub fn save(&self, path: &Path) -> Result<(), Error> {
        let text = ron::to_string(self).map_err(|e| Error::Model(e.to_string()))?;
        std::fs::write(path, text).map_err(|e| Error::Io(path.to_path_buf(), e))
    }

    /// Loads a model saved by [`save`](Self::save).
    pub fn load(path: &Path) -> Result<Asm, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io(path.to_path_buf(), e))?;
        let a: Asm = ron::from_str(&text)
            .map_err(|e| Error::Model(format!("{}: not an ASM model: {e}", path.display())))?;
        if a.mean.len() != 2 * a.n
            || a.profiles.len() != LEVELS
            || a.modes.len() != a.variances.len()
        {
            return Err(Error::Model(format!(
                "{}: inconsistent ASM model",
                path.display()
            )));
        }
        Ok(a)
    }

    /// Fits the model to the face whose detector raw box is `raw` (`x, y, w, h`): five
    /// searches, started from the mean shape at the box's centre and shifted 0.1 and 0.2 box
    /// widths to either side (turned heads), and the one whose profiles match best is kept.
    pub fn fit(&self, img: &GreyImage, raw: [f64; 4]) -> Vec<[f64; 2]> {
        let pyr = pyramid(img);
        [0.0, -0.1, 0.1, -0.2, 0.2]
            .iter()
            .map(|&dx| self.fit_from(&pyr, raw, dx))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(s, _)| s)
            .unwrap_or_default()
    }

    /// One search from the mean shape shifted `dx` box widths; returns the shape and its mean
    /// profile distance at full resolution.
    fn fit_from(&self, pyr: &[GreyImage], raw: [f64; 4], dx: f64) -> (Vec<[f64; 2]>, f64) {
        let w = raw[2];
        let (cx, cy) = (raw[0] + w / 2.0, raw[1] + raw[3] / 2.0);
        let mut t = [
            self.placement[0] * w,
            self.placement[1] * w,
            cx + (self.placement[2] + dx) * w,
            cy + self.placement[3] * w,
        ];
        let mut b = vec![0.0; self.modes.len()];
        let mut cost = 0.0;
        let model_shape = |b: &[f64]| -> Vec<f64> {
            let mut x = self.mean.clone();
            for (m, bi) in self.modes.iter().zip(b) {
                for (xi, mi) in x.iter_mut().zip(m) {
                    *xi += bi * mi;
                }
            }
            x
        };
        let mut shape = apply(t, &model_shape(&b));
        for level in (0..LEVELS).rev() {
            let f = 0.5f64.powi(level as i32);
            for _ in 0..ITERS {
                // best profile position along each normal
                let sl: Vec<f64> = shape.iter().map(|v| v * f).collect();
                let mut target = sl.clone();
                cost = 0.0;
                for i in 0..self.n {
                    let nrm = normal(&sl, self.neighbours[i], i);
                    let (gm, inv) = &self.profiles[level][i];
                    let mut best = (f64::MAX, 0i64);
                    for d in -M..=M {
                        let g = profile(&pyr[level], (sl[2 * i], sl[2 * i + 1]), nrm, d, K);
                        let e: Vec<f64> = g.iter().zip(gm).map(|(a, b)| a - b).collect();
                        let dd = e.len();
                        let mut q = 0.0;
                        for r in 0..dd {
                            let mut s = 0.0;
                            for c in 0..dd {
                                s += inv[c * dd + r] * e[c];
                            }
                            q += e[r] * s;
                        }
                        if q < best.0 {
                            best = (q, d);
                        }
                    }
                    cost += best.0 / self.n as f64;
                    target[2 * i] += best.1 as f64 * nrm.0;
                    target[2 * i + 1] += best.1 as f64 * nrm.1;
                }
                let y: Vec<f64> = target.iter().map(|v| v / f).collect();
                // fit pose and shape parameters to the targets
                for _ in 0..3 {
                    let x = model_shape(&b);
                    t = similarity(&x, &y);
                    let yy = apply(invert(t), &y);
                    // project onto the tangent space of the mean
                    let dot: f64 = yy.iter().zip(&self.mean).map(|(a, m)| a * m).sum();
                    let mm: f64 = self.mean.iter().map(|m| m * m).sum();
                    let yy: Vec<f64> = yy.iter().map(|v| v * mm / dot.max(1e-9)).collect();
                    for (k, m) in self.modes.iter().enumerate() {
                        let v: f64 = m
                            .iter()
                            .zip(yy.iter().zip(&self.mean))
                            .map(|(mi, (a, mm))| mi * (a - mm))
                            .sum();
                        let lim = 3.0 * self.variances[k].sqrt();
                        b[k] = v.clamp(-lim, lim);
                    }
                }
                shape = apply(t, &model_shape(&b));
            }
        }
        (shape.chunks(2).map(|p| [p[0], p[1]]).collect(), cost)
    }

    /// Detects the largest face and fits the model to it.
    pub fn detect_and_fit(&self, img: &GreyImage) -> Result<Vec<[f64; 2]>, Error> {
        let det = FaceDetector::new();
        let opts = DetectOptions {
            correction: BoxCorrection::NONE,
            // the ASM is placed in upright boxes
            tilt: 0.0,
            ..DetectOptions::default()
        };
        let d = det
            .detect(img, &opts)
            .into_iter()
            .max_by(|a, b| a.raw[2].total_cmp(&b.raw[2]))
            .ok_or_else(|| {
                Error::NoFace(format!(
                    "no face found in the {}×{} image",
                    img.width, img.height
                ))
            })?;
        Ok(self.fit(img, d.raw))
    }
}
