//! Appearance probes: logistic regressions on FaceRes's face descriptor
//! ([`crate::sex::SexEstimate::descriptor`]) for glasses, facial hair, a woman's hair
//! length, curly hair and (with four forehead measurements) a receding hairline, and a
//! linear regression (with the cheeks' and eye whites' colours) for the skin tone.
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
//! Facial hair is read, where the face parser ran, by a probe that also weighs the parser's
//! pooled features of the lower face and of the upper lip ([`facial_hair_with_face`]): left
//! out a set at a time on twenty-eight sets it agrees with 1,435 of 1,580 faces, the
//! descriptor alone with 1,396 (women the sex network is sure of read `none` in both).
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

/// A multinomial probe on the descriptor and the face parser's features of the lower face
/// and of the upper lip (the first [`FACE_DEEP_USED`] of each, standardised as
/// `(x − mean) / scale`, the scale holding the training's weight against the descriptor).
#[derive(Deserialize)]
struct WithFace {
    classes: Vec<String>,
    /// Over the L2-normalised descriptor, then the lower face's, then the upper lip's.
    weights: Vec<Vec<f64>>,
    bias: Vec<f64>,
    lower_mean: Vec<f64>,
    lower_scale: Vec<f64>,
    lip_mean: Vec<f64>,
    lip_scale: Vec<f64>,
}

/// How many of the parser's pooled features ([`crate::parse::Parse::lower_deep`],
/// [`crate::parse::Parse::lip_deep`]) the facial-hair probe weighs: the first two residual
/// stages' (64 + 128 channels, fine texture).
pub const FACE_DEEP_USED: usize = 192;

#[derive(Deserialize)]
struct Probes {
    glasses: Binary,
    curly: Binary,
    receding: WithGeometry,
    facial_hair: Multi,
    /// The facial-hair probe with the parser's features of the lower face.
    #[serde(default)]
    facial_hair_face: Option<WithFace>,
    female_length: Multi,
}

/// The skin-tone reading's weights (`photo/probes/skin.json`, fitted by
/// `photo/probes/train_skin.py`): a linear regression, not a logistic one.
fn skin() -> &'static WithGeometry {
    static S: OnceLock<WithGeometry> = OnceLock::new();
    S.get_or_init(|| {
        serde_json::from_str(include_str!("../probes/skin.json"))
            .expect("photo/probes/skin.json is valid (checked by the unit tests)")
    })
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

/// The person's skin tone on the labellers' scale, 1 (very fair) to 6 (dark brown), as a
/// number between: a linear regression on the descriptor and the photo's cheek and eye-white
/// colours (CIE Lab, [`crate::describe::Features::cheek_lab`] and
/// [`crate::describe::Features::sclera_lab`]; an unreadable eye sample counts as L* 70
/// grey), clamped to 1–6. A face-recognition descriptor is trained to know a person under
/// any light, so it holds their skin tone where the photo's pixels hold the light as much
/// as the skin (README, "Palette"). `None` for a bad descriptor or measurement.
pub fn skin_tone(
    descriptor: &[f32],
    cheek_lab: [f64; 3],
    sclera_lab: Option<[f64; 3]>,
) -> Option<f64> {
    let x = normalised(descriptor)?;
    let sc = sclera_lab.unwrap_or([70.0, 0.0, 0.0]);
    let gx = [
        cheek_lab[0],
        cheek_lab[1],
        cheek_lab[2],
        sc[0],
        sc[1],
        sc[2],
    ];
    if gx.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let r = skin();
    let geometry: f64 = gx
        .iter()
        .zip(&r.geometry_mean)
        .zip(&r.geometry_scale)
        .zip(&r.geometry_weights)
        .map(|(((v, m), s), w)| w * (v - m) / s)
        .sum();
    Some((dot(&r.weights, &x) + geometry + r.bias).clamp(1.0, 6.0))
}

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

/// As [`facial_hair`], also weighing the face parser's features of the lower face and of the
/// upper lip ([`crate::parse::Parse::lower_deep`], [`crate::parse::Parse::lip_deep`]), which
/// see stubble and moustaches the descriptor misses; `None` without its weights or inputs.
pub fn facial_hair_with_face(
    descriptor: &[f32],
    lower: &[f32],
    lip: &[f32],
) -> Option<Vec<(&'static str, f64)>> {
    let p = probes().facial_hair_face.as_ref()?;
    let mut x = normalised(descriptor)?;
    for (v, mean, scale) in [
        (lower, &p.lower_mean, &p.lower_scale),
        (lip, &p.lip_mean, &p.lip_scale),
    ] {
        if v.len() < FACE_DEEP_USED || mean.len() != FACE_DEEP_USED || scale.len() != FACE_DEEP_USED
        {
            return None;
        }
        x.extend(
            v[..FACE_DEEP_USED]
                .iter()
                .zip(mean)
                .zip(scale)
                .map(|((&v, m), s)| (f64::from(v) - m) / s),
        );
    }
    if x.iter().any(|v| !v.is_finite()) || p.weights.iter().any(|w| w.len() != x.len()) {
        return None;
    }
    let logits: Vec<f64> = p
        .weights
        .iter()
        .zip(&p.bias)
        .map(|(w, b)| dot(w, &x) + b)
        .collect();
    let top = logits.iter().cloned().fold(f64::MIN, f64::max);
    let e: Vec<f64> = logits.iter().map(|l| (l - top).exp()).collect();
    let sum: f64 = e.iter().sum();
    Some(
        p.classes
            .iter()
            .zip(e)
            .map(|(c, v)| (class_name(c), v / sum))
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
        let k = skin();
        assert_eq!(k.weights.len(), DESCRIPTOR_LEN);
        assert_eq!(k.geometry_weights.len(), 6);
        assert_eq!(k.geometry_mean.len(), 6);
        assert_eq!(k.geometry_scale.len(), 6);
        assert!(k.geometry_scale.iter().all(|s| *s > 0.0 && s.is_finite()));
    }

    /// The skin-tone reading against an independent computation: a unit descriptor along
    /// one axis and measurements one scale above their means give that weight plus the
    /// geometry weights' sum plus the bias, clamped to the scale; darker cheeks in the same
    /// light read darker (the sign training found); a missing eye sample is grey L* 70.
    #[test]
    fn the_skin_tone_reading_weighs_the_descriptor_and_the_colours() {
        let k = skin();
        let mut d = vec![0f32; DESCRIPTOR_LEN];
        d[5] = 4.0;
        let g = |i: usize| k.geometry_mean[i] + k.geometry_scale[i];
        let (cheek, sclera) = ([g(0), g(1), g(2)], [g(3), g(4), g(5)]);
        let want = (k.weights[5] + k.geometry_weights.iter().sum::<f64>() + k.bias).clamp(1.0, 6.0);
        assert!((skin_tone(&d, cheek, Some(sclera)).unwrap() - want).abs() < 1e-12);
        let grey = [70.0, 0.0, 0.0];
        let want_grey = k.weights[5]
            + k.bias
            + (0..3).map(|i| k.geometry_weights[i]).sum::<f64>()
            + (0..3)
                .map(|i| {
                    k.geometry_weights[3 + i] * (grey[i] - k.geometry_mean[3 + i])
                        / k.geometry_scale[3 + i]
                })
                .sum::<f64>();
        assert!((skin_tone(&d, cheek, None).unwrap() - want_grey.clamp(1.0, 6.0)).abs() < 1e-12);
        let typical = [k.geometry_mean[0], k.geometry_mean[1], k.geometry_mean[2]];
        let darker = [typical[0] - 15.0, typical[1], typical[2]];
        let mean_sclera = Some([k.geometry_mean[3], k.geometry_mean[4], k.geometry_mean[5]]);
        let mut avg = vec![0f32; DESCRIPTOR_LEN];
        avg[0] = 1.0;
        assert!(
            skin_tone(&avg, darker, mean_sclera).unwrap()
                >= skin_tone(&avg, typical, mean_sclera).unwrap()
        );
        for t in [
            skin_tone(&avg, [0.0, 0.0, 0.0], mean_sclera),
            skin_tone(&avg, [100.0, 0.0, 0.0], mean_sclera),
        ] {
            let t = t.unwrap();
            assert!((1.0..=6.0).contains(&t), "{t}");
        }
        assert!(skin_tone(&avg, [f64::NAN, 0.0, 0.0], None).is_none());
        assert!(skin_tone(&[1.0; 10], typical, None).is_none());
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
