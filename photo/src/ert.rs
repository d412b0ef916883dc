//! The ensemble-of-regression-trees shape predictor (Kazemi & Sullivan 2014), reading and
//! running dlib's `shape_predictor` models such as `shape_predictor_68_face_landmarks.dat`.
//!
//! The arithmetic follows dlib's so that the landmarks agree with dlib's to the pixel: shapes
//! and leaves are `f32`, the similarity between the initial and the current shape is found in
//! `f64` and applied in `f32`, feature pixels are looked up without interpolation (nearest
//! pixel, `floor(x + 0.5)`), and pixels outside the image read 0.

use crate::dlib_format::Reader;
use crate::image_io::GreyImage;
use crate::{Error, FaceBox};

/// One cascade level: its feature pixels and its trees.
struct Cascade {
    /// Anchor landmark of every feature pixel.
    anchor: Vec<usize>,
    /// Offset of every feature pixel from its anchor, in the initial shape's frame.
    delta: Vec<[f32; 2]>,
    /// Trees of this level, all of the same depth.
    trees: Vec<Tree>,
}

/// A complete binary tree: `splits.len()` internal nodes (heap order) and `splits.len() + 1`
/// leaves, each a whole shape increment.
struct Tree {
    splits: Vec<Split>,
    /// Leaf vectors, `2N` floats each, one after the other.
    leaves: Vec<f32>,
}

#[derive(Clone, Copy)]
struct Split {
    idx1: u32,
    idx2: u32,
    thresh: f32,
}

/// A dlib shape predictor loaded in memory.
pub struct ShapePredictor {
    /// The mean shape in box coordinates (`[x0, y0, x1, y1, ...]`, box corners at 0 and 1).
    initial: Vec<f32>,
    cascades: Vec<Cascade>,
}

/// Sanity bounds for what a model may declare (dlib's 68-point model has 15 cascades of 500
/// trees of depth 4 and 400 feature pixels per cascade).
const MAX_PARTS: usize = 10_000;
const MAX_COUNT: usize = 1_000_000;

impl ShapePredictor {
    /// Reads a model from the bytes of a dlib `.dat` file.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let mut r = Reader::new(bytes);
        let version = r.int()?;
        if version != 1 {
            return Err(Error::Model(format!(
                "unexpected shape_predictor version {version} (expected 1); is this a dlib shape predictor model?"
            )));
        }
        let (rows, cols, initial) = r.matrix_f32(2 * MAX_PARTS)?;
        if cols != 1 || rows == 0 || rows % 2 != 0 {
            return Err(Error::Model(format!(
                "the initial shape is {rows}×{cols}, expected 2N×1"
            )));
        }
        let n2 = rows;
        let n_cascades = r.len(1000)?;
        let mut forests = Vec::with_capacity(n_cascades);
        for _ in 0..n_cascades {
            let n_trees = r.len(MAX_COUNT)?;
            let mut trees = Vec::with_capacity(n_trees);
            for _ in 0..n_trees {
                let n_splits = r.len(1 << 16)?;
                let mut splits = Vec::with_capacity(n_splits);
                for _ in 0..n_splits {
                    let idx1 = r.uint()?;
                    let idx2 = r.uint()?;
                    let thresh = r.float32()?;
                    splits.push(Split {
                        idx1: u32::try_from(idx1)
                            .map_err(|_| Error::Model("split index too large".into()))?,
                        idx2: u32::try_from(idx2)
                            .map_err(|_| Error::Model("split index too large".into()))?,
                        thresh,
                    });
                }
                let n_leaves = r.len(1 << 17)?;
                if n_leaves != n_splits + 1 || !n_leaves.is_power_of_two() {
                    return Err(Error::Model(format!(
                        "a tree has {n_splits} splits and {n_leaves} leaves; dlib trees are complete (leaves = splits + 1, a power of 2)"
                    )));
                }
                let mut leaves = Vec::with_capacity(n_leaves * n2);
                for _ in 0..n_leaves {
                    let (lr, lc, v) = r.matrix_f32(2 * MAX_PARTS)?;
                    if lr != n2 || lc != 1 {
                        return Err(Error::Model(format!(
                            "a leaf is {lr}×{lc}, expected {n2}×1"
                        )));
                    }
                    leaves.extend_from_slice(&v);
                }
                trees.push(Tree { splits, leaves });
            }
            forests.push(trees);
        }
        let n_anchor = r.len(1000)?;
        if n_anchor != n_cascades {
            return Err(Error::Model(format!(
                "{n_anchor} anchor lists for {n_cascades} cascades"
            )));
        }
        let mut anchors = Vec::with_capacity(n_anchor);
        for _ in 0..n_anchor {
            let n = r.len(MAX_COUNT)?;
            let mut a = Vec::with_capacity(n);
            for _ in 0..n {
                let i = r.uint()? as usize;
                if i >= n2 / 2 {
                    return Err(Error::Model(format!(
                        "anchor landmark {i} out of range (the model has {} landmarks)",
                        n2 / 2
                    )));
                }
                a.push(i);
            }
            anchors.push(a);
        }
        let n_delta = r.len(1000)?;
        if n_delta != n_cascades {
            return Err(Error::Model(format!(
                "{n_delta} delta lists for {n_cascades} cascades"
            )));
        }
        let mut cascades = Vec::with_capacity(n_cascades);
        for (trees, anchor) in forests.into_iter().zip(anchors) {
            let n = r.len(MAX_COUNT)?;
            if n != anchor.len() {
                return Err(Error::Model(format!(
                    "{n} feature offsets for {} anchors",
                    anchor.len()
                )));
            }
            let mut delta = Vec::with_capacity(n);
            for _ in 0..n {
                delta.push([r.float32()?, r.float32()?]);
            }
            for t in &trees {
                if t.splits
                    .iter()
                    .any(|s| s.idx1 as usize >= n || s.idx2 as usize >= n)
                {
                    return Err(Error::Model(format!(
                        "a split reads a feature pixel beyond the {n} of its cascade"
                    )));
                }
            }
            cascades.push(Cascade {
                anchor,
                delta,
                trees,
            });
        }
        if !r.at_end() {
            return Err(Error::Model(format!(
                "{} unexpected bytes after the model",
                bytes.len() - r.position()
            )));
        }
        Ok(ShapePredictor { initial, cascades })
    }

    /// Reads a model file.
    pub fn load(path: &std::path::Path) -> Result<Self, Error> {
        let bytes = std::fs::read(path).map_err(|e| Error::Io(path.to_path_buf(), e))?;
        Self::from_bytes(&bytes).map_err(|e| match e {
            Error::Model(m) => Error::Model(format!("{}: {m}", path.display())),
            e => e,
        })
    }

    /// The number of landmarks the model places (68 for dlib's face model).
    pub fn num_parts(&self) -> usize {
        self.initial.len() / 2
    }

    /// The number of cascade levels.
    pub fn num_cascades(&self) -> usize {
        self.cascades.len()
    }

    /// The number of trees over all levels.
    pub fn num_trees(&self) -> usize {
        self.cascades.iter().map(|c| c.trees.len()).sum()
    }

    /// The landmarks of the face in `rect`, in pixel coordinates of `img` (unrounded; dlib
    /// rounds them to whole pixels with `floor(x + 0.5)`).
    pub fn predict(&self, img: &GreyImage, rect: &FaceBox) -> Vec<[f64; 2]> {
        self.predict_with(img, rect, BoxMapping::Affine)
    }

    /// [`predict`](Self::predict) with a chosen mapping of the box to the image.
    pub fn predict_with(
        &self,
        img: &GreyImage,
        rect: &FaceBox,
        mapping: BoxMapping,
    ) -> Vec<[f64; 2]> {
        let n2 = self.initial.len();
        let mut shape = self.initial.clone();
        let mut feats: Vec<f32> = Vec::new();
        let to_img = BoxTransform::new(rect, mapping);
        for c in &self.cascades {
            // similarity (2×2 part) from the initial shape to the current shape
            let m = similarity_2x2(&self.initial, &shape);
            feats.clear();
            for (&a, d) in c.anchor.iter().zip(&c.delta) {
                let px = (m[0][0] * d[0] + m[0][1] * d[1]) + shape[2 * a];
                let py = (m[1][0] * d[0] + m[1][1] * d[1]) + shape[2 * a + 1];
                let (x, y) = to_img.apply(px as f64, py as f64);
                let (x, y) = ((x + 0.5).floor(), (y + 0.5).floor());
                let v = if x >= 0.0 && y >= 0.0 && x < img.width as f64 && y < img.height as f64 {
                    img.pixels[y as usize * img.width + x as usize] as f32
                } else {
                    0.0
                };
                feats.push(v);
            }
            for t in &c.trees {
                let mut i = 0usize;
                let ns = t.splits.len();
                while i < ns {
                    let s = t.splits[i];
                    i = if feats[s.idx1 as usize] - feats[s.idx2 as usize] > s.thresh {
                        2 * i + 1
                    } else {
                        2 * i + 2
                    };
                }
                let leaf = &t.leaves[(i - ns) * n2..(i - ns + 1) * n2];
                for (s, l) in shape.iter_mut().zip(leaf) {
                    *s += *l;
                }
            }
        }
        (0..n2 / 2)
            .map(|i| {
                let (x, y) = to_img.apply(shape[2 * i] as f64, shape[2 * i + 1] as f64);
                [x, y]
            })
            .collect()
    }
}

/// dlib's `unnormalizing_tform`: (0,0) → the box's top-left pixel, (1,1) → its bottom-right
/// pixel (dlib rectangles are inclusive: `right = left + width − 1`).
struct BoxTransform {
    m: [[f64; 2]; 2],
    b: [f64; 2],
}

/// How box coordinates map to the image.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BoxMapping {
    /// dlib since April 2015: the affine map of three box corners (exact for any box).
    #[default]
    Affine,
    /// dlib of 2014, which trained the 68-point model and wrote its example landmarks: the
    /// least-squares similarity of the same three corners (equal to `Affine` for square boxes).
    Similarity2014,
}

impl BoxTransform {
    fn new(r: &FaceBox, mapping: BoxMapping) -> Self {
        let (l, t) = (r.left as f64, r.top as f64);
        let (sx, sy) = ((r.right - r.left) as f64, (r.bottom - r.top) as f64);
        match mapping {
            BoxMapping::Affine => BoxTransform {
                m: [[sx, 0.0], [0.0, sy]],
                b: [l, t],
            },
            BoxMapping::Similarity2014 => {
                // Umeyama from (0,0), (1,0), (1,1) to the three corners, in closed form
                let a = (sx + sy) / 2.0;
                let c = (sy - sx) / 4.0;
                let m = [[a, -c], [c, a]];
                let (fx, fy) = (2.0 / 3.0, 1.0 / 3.0);
                let (tx, ty) = (l + 2.0 * sx / 3.0, t + sy / 3.0);
                BoxTransform {
                    m,
                    b: [
                        tx - (m[0][0] * fx + m[0][1] * fy),
                        ty - (m[1][0] * fx + m[1][1] * fy),
                    ],
                }
            }
        }
    }

    fn apply(&self, u: f64, v: f64) -> (f64, f64) {
        (
            self.m[0][0] * u + self.m[0][1] * v + self.b[0],
            self.m[1][0] * u + self.m[1][1] * v + self.b[1],
        )
    }
}

/// The 2×2 part of the least-squares similarity (Umeyama) that maps `from` onto `to`, computed
/// in `f64` from `f32` points and returned in `f32`, as dlib's `find_similarity_transform`.
///
/// In 2-D the rotation-constrained optimum has a closed form: with the centred cross-covariance
/// `C`, `a = C₀₀ + C₁₁`, `b = C₁₀ − C₀₁`, the matrix is `[[a, −b], [b, a]] / σ²_from`.
fn similarity_2x2(from: &[f32], to: &[f32]) -> [[f32; 2]; 2] {
    let n = from.len() / 2;
    let (mut mfx, mut mfy, mut mtx, mut mty) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in 0..n {
        mfx += from[2 * i] as f64;
        mfy += from[2 * i + 1] as f64;
        mtx += to[2 * i] as f64;
        mty += to[2 * i + 1] as f64;
    }
    let nf = n as f64;
    let (mfx, mfy, mtx, mty) = (mfx / nf, mfy / nf, mtx / nf, mty / nf);
    let mut sigma = 0.0f64;
    let (mut c00, mut c01, mut c10, mut c11) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in 0..n {
        let fx = from[2 * i] as f64 - mfx;
        let fy = from[2 * i + 1] as f64 - mfy;
        let tx = to[2 * i] as f64 - mtx;
        let ty = to[2 * i + 1] as f64 - mty;
        sigma += fx * fx + fy * fy;
        c00 += tx * fx;
        c01 += tx * fy;
        c10 += ty * fx;
        c11 += ty * fy;
    }
    if sigma == 0.0 {
        return [[1.0, 0.0], [0.0, 1.0]];
    }
    let a = (c00 + c11) / sigma;
    let b = (c10 - c01) / sigma;
    [[a as f32, -b as f32], [b as f32, a as f32]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn similarity_recovers_a_known_rotation_and_scale() {
        let from: Vec<f32> = vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.3, 0.7];
        let (s, th) = (1.7f64, 0.4f64);
        let to: Vec<f32> = from
            .chunks(2)
            .flat_map(|p| {
                let (x, y) = (p[0] as f64, p[1] as f64);
                [
                    (s * (th.cos() * x - th.sin() * y) + 3.0) as f32,
                    (s * (th.sin() * x + th.cos() * y) - 2.0) as f32,
                ]
            })
            .collect();
        let m = similarity_2x2(&from, &to);
        assert!((m[0][0] as f64 - s * th.cos()).abs() < 1e-5);
        assert!((m[1][0] as f64 - s * th.sin()).abs() < 1e-5);
        assert_eq!(m[0][1], -m[1][0]);
        assert_eq!(m[0][0], m[1][1]);
    }

    #[test]
    fn box_transform_maps_corners() {
        let t = BoxTransform::new(
            &FaceBox {
                left: 10,
                top: 20,
                right: 60,
                bottom: 90,
            },
            BoxMapping::Affine,
        );
        assert_eq!(t.apply(0.0, 0.0), (10.0, 20.0));
        assert_eq!(t.apply(1.0, 1.0), (60.0, 90.0));
    }

    /// A hand-built model of one landmark, one cascade and one stump: the leaf chosen must be
    /// the one the pixel difference says.
    #[test]
    fn a_tiny_model_reads_and_predicts() {
        fn int(v: i64, out: &mut Vec<u8>) {
            let m = v.unsigned_abs();
            let bytes: Vec<u8> = m.to_le_bytes().into_iter().collect();
            let n = (8 - (m.leading_zeros() / 8) as usize).max(1);
            out.push(n as u8 | if v < 0 { 0x80 } else { 0 });
            out.extend_from_slice(&bytes[..n]);
        }
        fn float(v: f64, out: &mut Vec<u8>) {
            // v = m·2^-8 for the small values used here
            int((v * 256.0) as i64, out);
            int(-8, out);
        }
        let mut b = Vec::new();
        int(1, &mut b); // version
        int(-4, &mut b); // initial shape 4×1: two landmarks
        int(-1, &mut b);
        for v in [0.25, 0.25, 0.75, 0.75] {
            float(v, &mut b);
        }
        int(1, &mut b); // one cascade
        int(1, &mut b); // one tree
        int(1, &mut b); // one split
        int(0, &mut b);
        int(1, &mut b);
        float(10.0, &mut b);
        int(2, &mut b); // two leaves
        for leaf in [[0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0]] {
            int(-4, &mut b);
            int(-1, &mut b);
            for v in leaf {
                float(v, &mut b);
            }
        }
        int(1, &mut b); // anchors
        int(2, &mut b);
        int(0, &mut b);
        int(1, &mut b);
        int(1, &mut b); // deltas
        int(2, &mut b);
        for v in [0.0, 0.0, 0.0, 0.0] {
            float(v, &mut b);
        }
        let sp = ShapePredictor::from_bytes(&b).unwrap();
        assert_eq!(sp.num_parts(), 2);
        // 0-based box 0..=100; landmark 0 at pixel (25, 25), landmark 1 at (75, 75)
        let rect = FaceBox {
            left: 0,
            top: 0,
            right: 100,
            bottom: 100,
        };
        let mut img = GreyImage {
            width: 101,
            height: 101,
            pixels: vec![0; 101 * 101],
        };
        img.pixels[25 * 101 + 25] = 200; // pixel[0] − pixel[1] = 200 > 10 → left leaf
        let p = sp.predict(&img, &rect);
        assert_eq!(p[0], [75.0, 25.0]);
        img.pixels[25 * 101 + 25] = 5; // 5 − 0 ≤ 10 → right leaf
        let p = sp.predict(&img, &rect);
        assert_eq!(p[0], [25.0, 75.0]);
        // truncated model: clear error, no panic
        assert!(ShapePredictor::from_bytes(&b[..b.len() - 3]).is_err());
    }
}
