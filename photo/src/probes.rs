//! Appearance probes: logistic regressions on FaceRes's face descriptor
//! ([`crate::sex::SexEstimate::descriptor`]) for glasses, facial hair, a woman's hair
//! length, curly hair and (with four forehead measurements) a receding hairline.
//!
//! A face-recognition network's descriptor holds glasses and facial hair plainly (they change
//! how a face looks more than most things), where colour statistics of the lower face and
//! the nose bridge confuse stubble with shadow and thin frames with skin. The weights
//! (`photo/probes/probes.json`) were fitted by `photo/probes/train.py` on the 818 labelled
//! faces of fifteen sets of `photo/tests/describe*.rs` (each fresh set joined after its one
//! clean measurement; see the README); left out one set at a time on thirteen of them, the
//! probes agree with 695
//! of 701 faces' glasses and 618 of 701 faces' facial hair, and with 198 of the 274 women's
//! hair lengths (where "a woman's hair is long" agrees with 181; with the face parser, the
//! length classifier of [`crate::hair_model::hair_length`] reads women's lengths instead).
//!
//! Invariant: the descriptor is L2-normalised before the weights apply (as in training).

use std::sync::OnceLock;

use serde::Deserialize;

#[derive(Deserialize)]
struct Binary {
    weights: Vec<f64>,
    bias: f64,
}

#[derive(Deserialize)]
struct Multi {
    classes: Vec<String>,
    weights: Vec<Vec<f64>>,
    bias: Vec<f64>,
}

/// A binary probe on the descriptor and a few measurements, these standardised
/// (`(x − mean) / scale`, the scale holding the training's weight against the descriptor).
#[derive(Deserialize)]
struct WithGeometry {
    weights: Vec<f64>,
    bias: f64,
    geometry_weights: Vec<f64>,
    geometry_mean: Vec<f64>,
    geometry_scale: Vec<f64>,
}

#[derive(Deserialize)]
struct Probes {
    glasses: Binary,
    curly: Binary,
    receding: WithGeometry,
    facial_hair: Multi,
    female_length: Multi,
}

/// The descriptor's length.
pub const DESCRIPTOR_LEN: usize = 1024;

fn probes() -> &'static Probes {
    static P: OnceLock<Probes> = OnceLock::new();
    P.get_or_init(|| {
        let p: Probes = serde_json::from_str(include_str!("../probes/probes.json"))
            .expect("photo/probes/probes.json is valid (checked by the unit tests)");
        p
    })
}

/// The descriptor L2-normalised, or `None` if it is not [`DESCRIPTOR_LEN`] finite values
/// with a length.
fn normalised(d: &[f32]) -> Option<Vec<f64>> {
    if d.len() != DESCRIPTOR_LEN || d.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let n = d
        .iter()
        .map(|&v| (v as f64) * (v as f64))
        .sum::<f64>()
        .sqrt();
    (n > 1e-12).then(|| d.iter().map(|&v| v as f64 / n).collect())
}

fn dot(w: &[f64], x: &[f64]) -> f64 {
    w.iter().zip(x).map(|(a, b)| a * b).sum()
}

/// The probability that the face wears glasses.
pub fn glasses(descriptor: &[f32]) -> Option<f64> {
    let x = normalised(descriptor)?;
    let g = &probes().glasses;
    Some(1.0 / (1.0 + (-(dot(&g.weights, &x) + g.bias)).exp()))
}

/// The probability that the hair is curly (the labellers' notes said curly, afro, coils or
/// ringlets for 65 of the 701 training faces; left out a set at a time, p > [`CURLY_ABOVE`]
/// flags 38 faces, 29 of them curly).
pub fn curly(descriptor: &[f32]) -> Option<f64> {
    let x = normalised(descriptor)?;
    let c = &probes().curly;
    Some(1.0 / (1.0 + (-(dot(&c.weights, &x) + c.bias)).exp()))
}

/// The curly probe's probability above which `describe` reads the hair curly.
pub const CURLY_ABOVE: f64 = 0.7;

/// The measurements the receding-hairline probe weighs beside the descriptor
/// ([`receding`]), in its order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HairlineGeometry {
    /// The hairline's height above the brow line in face heights (0 when not found:
    /// [`crate::describe::Features::hairline_height`]).
    pub hairline_height: f64,
    /// The crown band's hair share ([`crate::describe::Features::crown_hair`]).
    pub crown_hair: f64,
    /// The parsed crown's hair share ([`crate::describe::ParseFeatures::crown`]).
    pub parsed_crown_hair: f64,
    /// The parsed crown's skin share.
    pub parsed_crown_skin: f64,
}

/// The probability that a short-haired man's hairline recedes (a high or M-shaped hairline,
/// thinning on top). The labels are the labellers' notes, which say receding, thinning or
/// balding for 27 of the 403 short-haired men of fifteen sets (notes undercount it: most
/// labellers do not describe hairlines); left out a set at a time, p > [`RECEDING_ABOVE`]
/// flags 14 of the 403, 9 of them noted, and the 5 others have high hairlines by eye (README).
pub fn receding(descriptor: &[f32], g: HairlineGeometry) -> Option<f64> {
    let x = normalised(descriptor)?;
    let r = &probes().receding;
    let gx = [
        g.hairline_height,
        g.crown_hair,
        g.parsed_crown_hair,
        g.parsed_crown_skin,
    ];
    if gx.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let geometry: f64 = gx
        .iter()
        .zip(&r.geometry_mean)
        .zip(&r.geometry_scale)
        .zip(&r.geometry_weights)
        .map(|(((v, m), s), w)| w * (v - m) / s)
        .sum();
    Some(1.0 / (1.0 + (-(dot(&r.weights, &x) + geometry + r.bias)).exp()))
}

/// The receding probe's probability above which `describe` reads a short-haired man's
/// hairline receding.
pub const RECEDING_ABOVE: f64 = 0.7;

/// The probability of each facial-hair class (`beard`, `moustache`, `none`, `stubble`), as
/// `(class, probability)` summing to 1.
pub fn facial_hair(descriptor: &[f32]) -> Option<Vec<(&'static str, f64)>> {
    let x = normalised(descriptor)?;
    Some(
        softmax(&probes().facial_hair, &x)
            .into_iter()
            .map(|(c, v)| (class_name(c), v))
            .collect(),
    )
}

/// The facial-hair class name as one of [`crate::describe::FACIAL_HAIR`].
fn class_name(c: &str) -> &'static str {
    crate::describe::FACIAL_HAIR
        .iter()
        .find(|&&k| k == c)
        .copied()
        .unwrap_or("none")
}

/// A woman's hair length (`short`, `medium`, `long`), as `(class, probability)` summing to
/// 1: trained on the faces the sex network reads as women's.
pub fn female_hair_length(descriptor: &[f32]) -> Option<Vec<(&'static str, f64)>> {
    let x = normalised(descriptor)?;
    let f = &probes().female_length;
    Some(
        softmax(f, &x)
            .into_iter()
            .map(|(c, v)| {
                let name = crate::describe::HAIR_LENGTHS
                    .iter()
                    .find(|&&k| k == c)
                    .copied()
                    .unwrap_or("long");
                (name, v)
            })
            .collect(),
    )
}

/// The softmax of a multinomial probe's logits at `x`, with its class names.
fn softmax<'a>(f: &'a Multi, x: &[f64]) -> Vec<(&'a str, f64)> {
    let z: Vec<f64> = f
        .weights
        .iter()
        .zip(&f.bias)
        .map(|(w, b)| dot(w, x) + b)
        .collect();
    let m = z.iter().cloned().fold(f64::MIN, f64::max);
    let e: Vec<f64> = z.iter().map(|v| (v - m).exp()).collect();
    let s: f64 = e.iter().sum();
    f.classes
        .iter()
        .map(|c| c.as_str())
        .zip(e.into_iter().map(|v| v / s))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_weights_load_with_the_shapes_inference_needs() {
        let p = probes();
        assert_eq!(p.glasses.weights.len(), DESCRIPTOR_LEN);
        assert_eq!(p.curly.weights.len(), DESCRIPTOR_LEN);
        assert_eq!(p.facial_hair.weights.len(), p.facial_hair.classes.len());
        assert!(p
            .facial_hair
            .weights
            .iter()
            .all(|w| w.len() == DESCRIPTOR_LEN));
        let mut classes: Vec<&str> = p.facial_hair.classes.iter().map(|s| s.as_str()).collect();
        classes.sort();
        let mut want = crate::describe::FACIAL_HAIR.to_vec();
        want.sort();
        assert_eq!(classes, want);
        let mut lengths: Vec<&str> = p.female_length.classes.iter().map(|s| s.as_str()).collect();
        lengths.sort();
        assert_eq!(lengths, ["long", "medium", "short"]);
        assert_eq!(p.female_length.weights.len(), 3);
        assert!(p
            .female_length
            .weights
            .iter()
            .all(|w| w.len() == DESCRIPTOR_LEN));
        let l = female_hair_length(&vec![0.5f32; DESCRIPTOR_LEN]).unwrap();
        assert!((l.iter().map(|(_, v)| v).sum::<f64>() - 1.0).abs() < 1e-12);
        let r = &p.receding;
        assert_eq!(r.weights.len(), DESCRIPTOR_LEN);
        assert_eq!(r.geometry_weights.len(), 4);
        assert_eq!(r.geometry_mean.len(), 4);
        assert_eq!(r.geometry_scale.len(), 4);
        assert!(r.geometry_scale.iter().all(|s| *s > 0.0 && s.is_finite()));
    }

    /// The receding probe against an independent computation: a unit descriptor along one
    /// axis and measurements one scale above their means give the logistic of that weight
    /// plus the geometry weights' sum plus the bias; a higher hairline with less hair on the
    /// crown reads more receding (the signs training found).
    #[test]
    fn the_receding_probe_weighs_the_descriptor_and_the_forehead() {
        let r = &probes().receding;
        let mut d = vec![0f32; DESCRIPTOR_LEN];
        d[11] = 2.0;
        let g = |k: usize| r.geometry_mean[k] + r.geometry_scale[k];
        let at = HairlineGeometry {
            hairline_height: g(0),
            crown_hair: g(1),
            parsed_crown_hair: g(2),
            parsed_crown_skin: g(3),
        };
        let z = r.weights[11] + r.geometry_weights.iter().sum::<f64>() + r.bias;
        let want = 1.0 / (1.0 + (-z).exp());
        assert!((receding(&d, at).unwrap() - want).abs() < 1e-12);
        let bare = HairlineGeometry {
            parsed_crown_hair: at.parsed_crown_hair - 0.3,
            parsed_crown_skin: at.parsed_crown_skin + 0.3,
            ..at
        };
        assert!(receding(&d, bare).unwrap() > receding(&d, at).unwrap());
        let nan = HairlineGeometry {
            crown_hair: f64::NAN,
            ..at
        };
        assert!(receding(&d, nan).is_none());
        assert!(receding(&[1.0; 10], at).is_none());
    }

    /// The probabilities against an independent computation: the logistic of the weights'
    /// dot product with a unit descriptor along one axis is the logistic of that weight plus
    /// the bias; scaling the descriptor changes nothing (it is normalised).
    #[test]
    fn probabilities_follow_the_weights_and_ignore_scale() {
        let p = probes();
        let mut d = vec![0f32; DESCRIPTOR_LEN];
        d[7] = 3.0;
        let want = 1.0 / (1.0 + (-(p.glasses.weights[7] + p.glasses.bias)).exp());
        assert!((glasses(&d).unwrap() - want).abs() < 1e-12);
        let f = facial_hair(&d).unwrap();
        assert!((f.iter().map(|(_, v)| v).sum::<f64>() - 1.0).abs() < 1e-12);
        let z: Vec<f64> = (0..p.facial_hair.classes.len())
            .map(|k| p.facial_hair.weights[k][7] + p.facial_hair.bias[k])
            .collect();
        let s: f64 = z.iter().map(|v| v.exp()).sum();
        for (k, (_, v)) in f.iter().enumerate() {
            assert!((v - z[k].exp() / s).abs() < 1e-9);
        }
        let want_curly = 1.0 / (1.0 + (-(p.curly.weights[7] + p.curly.bias)).exp());
        assert!((curly(&d).unwrap() - want_curly).abs() < 1e-12);
        d[7] = 0.001;
        assert!((glasses(&d).unwrap() - want).abs() < 1e-9);
        assert!((curly(&d).unwrap() - want_curly).abs() < 1e-9);
    }

    #[test]
    fn a_bad_descriptor_gives_nothing() {
        assert!(glasses(&[1.0; 10]).is_none());
        assert!(glasses(&vec![0.0; DESCRIPTOR_LEN]).is_none());
        assert!(curly(&[1.0; 10]).is_none());
        let mut d = vec![1.0f32; DESCRIPTOR_LEN];
        d[3] = f32::NAN;
        assert!(facial_hair(&d).is_none());
    }
}
