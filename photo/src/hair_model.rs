//! Learned hair readings: multinomial logistic regressions on `describe`'s measurements (with
//! the person mask) for the hair colour, and for a man's hair length.
//!
//! Hand-placed thresholds on one colour (the hairline's, the highlights') confused black with
//! brown and brown with blond; the colour classifier weighs the lightness percentiles, the
//! chroma and the hue of three hair samples ([`crate::describe::HairStats`]) against the
//! skin's and the eye whites', beside the earlier single colours. The length classifier
//! weighs the person mask's side and crown shares. The weights (`photo/probes/hair.json`) are
//! fitted by `photo/probes/train_hair.py` on the labelled sets of `photo/tests/describe*.rs`
//! dumped with `DESCRIBE_DUMP` (which writes [`colour_inputs`] and [`length_inputs`] for each
//! face, so training and inference read the same numbers). Where the face-recognition network
//! ran, the colour classifier also weighs a colour probe on its face descriptor (which sees
//! the hair around the face) and the descriptor's first 8 principal components. Fitted on
//! twelve sets (609 faces with a colour label, 396 read as men), left out one set at a time
//! they agree with 464 of 609 colours (420 without the descriptor) and 336 of 396 men's
//! lengths. Measured cleanly on sets none of their faces came from: the fourth fresh set's
//! colours 58 % right (the rules 48 %) and lengths 66 % (62 %); the fifth's 61 % (48 %) and
//! 78 % (73 %); the sixth's 69 % (39 %) and 76 % (71 %); the seventh's, the first with the
//! descriptor, 73 % (42 %) and 78 % (77 %) (the README, section "Likeness").
//!
//! Where the face parser ran ([`crate::parse`]), the colour classifier also weighs its hair
//! pixels' statistics against its skin ([`parse_colour_inputs`]), and one length classifier
//! reads every face, man's or woman's, from [`length_inputs`] and the parser's hair shares
//! beside and below the face ([`parse_length_inputs`]). Fitted on the same twelve sets, left
//! out one set at a time: colours 469 of 609, lengths 542 of 642 (where the readings without
//! the parser give 464 and 515: the men's classifier 336 of 396 and the women's probe 179 of
//! 246); measured once on the eighth fresh set, unseen: lengths 78 % (61 % without the
//! parser), colours 67 % (71 %). Refitted on thirteen sets, left out a set at a time:
//! colours 505 of 664 (498 without the parser), lengths 589 of 701 (555). The length
//! classifier then gained the shoulders ([`parse_length_inputs`]: where the parsed clothes
//! beside the face begin, the hair on them, how far below them the hair reaches): lengths 598
//! of 701; measured once on the ninth fresh set, unseen: lengths 86 %, colours 65 %.
//! Refitted with it (fourteen sets; the weights shipped) and measured once on the tenth,
//! unseen: lengths 85 %, colours 69 %. A refit on all fifteen sets (left out a set at a time,
//! colours 577 of 774, lengths 699 of 818) was not kept: it reads the chin-length curls of
//! the woman in dlib's 2008_001322 `short` (`describe_cli` checks `medium`).
//!
//! Where the parser's own features of the hair were pooled
//! ([`crate::parse::Parse::hair_deep`]: its ResNet-18's four stages averaged over the hair
//! pixels), the colour classifier also weighs a colour probe on them (a logistic regression
//! on the 960 values standardised, its log-probabilities out of fold while training). Left
//! out a set at a time on twenty-eight sets (1,494 faces with a colour): 1,195 right against
//! 1,163 without them; fitted on those sets and measured once on the twenty-fourth to
//! twenty-seventh fresh sets, never fitted on (colour 79.1 %, the readings before 75.9 %), then
//! refitted on all thirty-two (shipped) and measured once on the twenty-eighth to thirtieth
//! (78.2 %; the README, section "Likeness").
//!
//! Invariant: the inputs are standardised with the training set's means and scales before
//! the weights apply; a weight file whose shapes disagree with the inputs is refused by the
//! unit tests, and at run time yields no reading (the rules then decide).

use std::sync::OnceLock;

use serde::Deserialize;

use crate::describe::{Features, SampleStats};

#[derive(Deserialize)]
struct Model {
    classes: Vec<String>,
    mean: Vec<f64>,
    scale: Vec<f64>,
    weights: Vec<Vec<f64>>,
    bias: Vec<f64>,
}

/// A multinomial logistic regression on the L2-normalised descriptor itself.
#[derive(Deserialize)]
struct Probe {
    classes: Vec<String>,
    weights: Vec<Vec<f64>>,
    bias: Vec<f64>,
}

/// A model whose inputs end with what the face descriptor gives: the log-probabilities of a
/// colour probe on it ([`Probe`], one per class of `probe.classes`), then its principal
/// components (the descriptor, L2-normalised, minus `pca_mean`, projected on each of
/// `pca_components`).
#[derive(Deserialize)]
struct DescriptorModel {
    #[serde(flatten)]
    model: Model,
    pca_mean: Vec<f64>,
    pca_components: Vec<Vec<f64>>,
    probe: Probe,
}

#[derive(Deserialize)]
struct Models {
    colour: Model,
    colour_descriptor: DescriptorModel,
    male_length: Model,
    /// With the face parser: the colour classifier on [`colour_inputs`], then
    /// [`parse_colour_inputs`], then the descriptor's.
    #[serde(default)]
    colour_parse: Option<DescriptorModel>,
    /// With the face parser: the length classifier (every face) on [`length_inputs`], then
    /// [`parse_length_inputs`].
    #[serde(default)]
    length_parse: Option<Model>,
    /// With the parser's features of the hair ([`crate::describe::ParseFeatures::hair_deep`]):
    /// the colour classifier on the inputs of `colour_parse`, then the log-probabilities of
    /// a colour probe on those features.
    #[serde(default)]
    colour_deep: Option<DeepColourModel>,
}

/// [`Models::colour_deep`]: a [`DescriptorModel`] whose inputs end with the log-probabilities
/// of `hair_probe` (a logistic regression on the standardised hair features, its classes
/// [`crate::describe::HAIR_COLOURS`] in order).
#[derive(Deserialize)]
struct DeepColourModel {
    #[serde(flatten)]
    inner: DescriptorModel,
    hair_probe: Model,
}

fn models() -> &'static Models {
    static M: OnceLock<Models> = OnceLock::new();
    M.get_or_init(|| {
        serde_json::from_str(include_str!("../probes/hair.json"))
            .expect("photo/probes/hair.json is valid (checked by the unit tests)")
    })
}

impl Model {
    /// The log-probability of every class (the log-softmax of the logits), in the order of
    /// `classes`; `None` when the input's length is not the model's.
    fn log_probs(&self, x: &[f64]) -> Option<Vec<f64>> {
        if x.len() != self.mean.len() || x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let z: Vec<f64> = x
            .iter()
            .zip(&self.mean)
            .zip(&self.scale)
            .map(|((v, m), s)| (v - m) / s)
            .collect();
        let logits: Vec<f64> = self
            .weights
            .iter()
            .zip(&self.bias)
            .map(|(w, b)| w.iter().zip(&z).map(|(a, b)| a * b).sum::<f64>() + b)
            .collect();
        let top = logits.iter().cloned().fold(f64::MIN, f64::max);
        let log_sum = logits.iter().map(|l| (l - top).exp()).sum::<f64>().ln() + top;
        Some(logits.iter().map(|l| l - log_sum).collect())
    }

    /// `(class, probability)` for every class, the probabilities summing to 1; `None` when
    /// the input's length is not the model's.
    fn classify(&self, x: &[f64]) -> Option<Vec<(String, f64)>> {
        let log_probs = self.log_probs(x)?;
        Some(
            self.classes
                .iter()
                .cloned()
                .zip(log_probs.into_iter().map(f64::exp))
                .collect(),
        )
    }
}

/// The most probable class, as one of `names`.
fn best(p: &[(String, f64)], names: &[&'static str]) -> Option<&'static str> {
    let (c, _) = p.iter().max_by(|a, b| a.1.total_cmp(&b.1))?;
    names.iter().find(|&&n| n == c).copied()
}

/// A sample's 15 inputs: its lightness percentiles relative to the skin's lightness, its
/// lightness range, median a and b, the lighter half's a and b, both chromas relative to the
/// skin's, the lighter half's hue (radians), its share, and 1 when the sample is missing (all
/// others then 0).
fn sample_inputs(s: Option<&SampleStats>, skin: [f64; 3]) -> [f64; 15] {
    let Some(s) = s else {
        let mut out = [0.0; 15];
        out[14] = 1.0;
        return out;
    };
    let sl = skin[0].max(1.0);
    let sc = skin[1].hypot(skin[2]).max(1.0);
    let [a, b] = s.ab;
    let [al, bl] = s.ab_light;
    [
        s.l[0] / sl,
        s.l[1] / sl,
        s.l[2] / sl,
        s.l[3] / sl,
        s.l[4] / sl,
        (s.l[4] - s.l[0]) / sl,
        a,
        b,
        al,
        bl,
        a.hypot(b) / sc,
        al.hypot(bl) / sc,
        bl.atan2(al),
        s.share,
        0.0,
    ]
}

/// A single colour's 7 inputs beside the skin (the skin's own when missing): L, a, b, L
/// minus the skin's, chroma, chroma relative to the skin's, L relative to the skin's.
fn colour_of(c: Option<[f64; 3]>, skin: [f64; 3]) -> [f64; 7] {
    let c = c.unwrap_or(skin);
    let chroma = c[1].hypot(c[2]);
    [
        c[0],
        c[1],
        c[2],
        c[0] - skin[0],
        chroma,
        chroma / skin[1].hypot(skin[2]).max(1.0),
        c[0] / skin[0].max(1.0),
    ]
}

/// The colour classifier's 93 inputs: the three samples of [`Features::hair_stats`] (15
/// each, [`sample_inputs`]), the skin's Lab, the eye whites' lightness relative to the
/// skin's and their a and b (70, 0, 0 when not found), and 7 each ([`colour_of`]) for the
/// hair's median, its highlights, the hairline's colour, the person's hair median and
/// highlights, and the person's crown. `None` without a person mask or a skin reference.
pub fn colour_inputs(f: &Features) -> Option<Vec<f64>> {
    let stats = f.hair_stats.as_ref()?;
    let skin = f.skin_lab?;
    let mut x = Vec::with_capacity(93);
    for s in [&stats.above, &stats.clean, &stats.sides] {
        x.extend(sample_inputs(s.as_ref(), skin));
    }
    x.extend(skin);
    let sc = f.sclera_lab.unwrap_or([70.0, 0.0, 0.0]);
    x.extend([sc[0] / skin[0].max(1.0), sc[1], sc[2]]);
    let (ph, phl) = match f.person_hair {
        Some((m, h)) => (Some(m), Some(h)),
        None => (None, None),
    };
    for c in [
        f.hair_lab,
        f.hair_highlight,
        f.hairline_lab,
        ph,
        phl,
        f.person_crown_lab.map(|c| c.0),
    ] {
        x.extend(colour_of(c, skin));
    }
    Some(x)
}

/// The length classifier's 25 inputs: the person's eight side shares
/// ([`Features::person_sides`]), the smaller and the larger of each left–right pair of the
/// last three pairs, the person's crown share, the share of the crown's person pixels that
/// are skin, the sex network's probability of a woman, the crown's hair share, the six side
/// hair shares ([`Features::sides`]) and the hairline's height (0 when not found). `None`
/// without a person mask or a sex estimate.
pub fn length_inputs(f: &Features, female: Option<f64>) -> Option<Vec<f64>> {
    let ps = f.person_sides?;
    let female = female?;
    let mut x = Vec::with_capacity(25);
    x.extend(ps);
    for k in [2, 4, 6] {
        x.extend([ps[k].min(ps[k + 1]), ps[k].max(ps[k + 1])]);
    }
    x.push(f.person_crown?);
    x.push(f.person_crown_lab.map_or(0.0, |c| c.1));
    x.push(female);
    x.push(f.crown_hair);
    x.extend(f.sides);
    x.push(f.hairline_height.unwrap_or(0.0));
    Some(x)
}

/// The face parser's 19 colour inputs: its hair sample's 15 ([`sample_inputs`], against the
/// parsed skin's colour, else the cheeks'), that skin's Lab, and the hair's area over the
/// skin's. `None` without the parser or a skin colour.
pub fn parse_colour_inputs(f: &Features) -> Option<Vec<f64>> {
    let p = f.parse.as_ref()?;
    let skin = p.skin.or(f.skin_lab)?;
    let mut x = sample_inputs(p.hair.as_ref(), skin).to_vec();
    x.extend(skin);
    x.push(p.hair_to_skin);
    Some(x)
}

/// The face parser's 19 length inputs: the crown's shares of hair, skin and hat, the hair
/// share of the five side bands and how much of each is in the photo, how far down the hair
/// reaches, the hair's area over the skin's, then the shoulders' top (0 when not seen), 1
/// when they are not seen, the hair share at the shoulders, and how far below their top the
/// hair reaches (0 when not seen) ([`crate::describe::ParseFeatures`]). `None` without the
/// parser.
pub fn parse_length_inputs(f: &Features) -> Option<Vec<f64>> {
    let p = f.parse.as_ref()?;
    let mut x = Vec::with_capacity(19);
    x.extend(p.crown);
    x.extend(p.sides);
    x.extend(p.sides_visible);
    x.push(p.lowest);
    x.push(p.hair_to_skin);
    match p.shoulder {
        Some(top) => x.extend([top, 0.0, p.hair_at_shoulder, p.lowest - top]),
        None => x.extend([0.0, 1.0, p.hair_at_shoulder, 0.0]),
    }
    Some(x)
}

impl DescriptorModel {
    /// The descriptor L2-normalised (`None` unless it has the PCA's length and is finite and
    /// not zero).
    fn unit(&self, descriptor: &[f32]) -> Option<Vec<f64>> {
        if descriptor.len() != self.pca_mean.len() || descriptor.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let norm = descriptor
            .iter()
            .map(|&v| f64::from(v).powi(2))
            .sum::<f64>()
            .sqrt();
        (norm > 1e-12).then(|| descriptor.iter().map(|&v| f64::from(v) / norm).collect())
    }

    /// The descriptor's principal components.
    fn components(&self, descriptor: &[f32]) -> Option<Vec<f64>> {
        let u = self.unit(descriptor)?;
        Some(
            self.pca_components
                .iter()
                .map(|c| {
                    c.iter()
                        .zip(&u)
                        .zip(&self.pca_mean)
                        .map(|((w, d), m)| w * (d - m))
                        .sum()
                })
                .collect(),
        )
    }

    /// The colour probe's log-probabilities (log-softmax of its logits), one per class.
    fn probe_log_probs(&self, descriptor: &[f32]) -> Option<Vec<f64>> {
        let u = self.unit(descriptor)?;
        let logits: Vec<f64> = self
            .probe
            .weights
            .iter()
            .zip(&self.probe.bias)
            .map(|(w, b)| w.iter().zip(&u).map(|(a, b)| a * b).sum::<f64>() + b)
            .collect();
        let top = logits.iter().cloned().fold(f64::MIN, f64::max);
        let log_sum = logits.iter().map(|l| (l - top).exp()).sum::<f64>().ln() + top;
        Some(logits.iter().map(|l| l - log_sum).collect())
    }

    /// The inputs after `colour_inputs`: the probe's log-probabilities, then the components.
    /// `None` also when the probe's classes are not [`crate::describe::HAIR_COLOURS`] in
    /// order (the order the classifier was trained on).
    fn descriptor_inputs(&self, descriptor: &[f32]) -> Option<Vec<f64>> {
        if self.probe.classes != crate::describe::HAIR_COLOURS {
            return None;
        }
        let mut x = self.probe_log_probs(descriptor)?;
        x.extend(self.components(descriptor)?);
        Some(x)
    }
}

/// The hair colour read by the classifier, with every class's probability (`None` without
/// its inputs). With the face descriptor ([`Features::descriptor`]) the classifier also
/// weighs a colour probe on it and its principal components (left out one set at a time
/// this reads 464 of 609 colours right, 420 without); without it, the colour measurements
/// alone decide.
pub fn hair_colour(f: &Features) -> Option<(&'static str, Vec<(String, f64)>)> {
    let x = colour_inputs(f)?;
    let m = models();
    let with_deep = m.colour_deep.as_ref().and_then(|cd| {
        let hair = f.parse.as_ref()?.hair_deep.as_ref()?;
        if cd.hair_probe.classes != crate::describe::HAIR_COLOURS {
            return None;
        }
        let mut x = x.clone();
        x.extend(parse_colour_inputs(f)?);
        x.extend(cd.inner.descriptor_inputs(f.descriptor.as_deref()?)?);
        let hair: Vec<f64> = hair.iter().map(|&v| f64::from(v)).collect();
        x.extend(cd.hair_probe.log_probs(&hair)?);
        cd.inner.model.classify(&x)
    });
    if let Some(p) = with_deep {
        return Some((best(&p, &crate::describe::HAIR_COLOURS)?, p));
    }
    let with_parse = m.colour_parse.as_ref().and_then(|cp| {
        let mut x = x.clone();
        x.extend(parse_colour_inputs(f)?);
        x.extend(cp.descriptor_inputs(f.descriptor.as_deref()?)?);
        cp.model.classify(&x)
    });
    if let Some(p) = with_parse {
        return Some((best(&p, &crate::describe::HAIR_COLOURS)?, p));
    }
    let with_descriptor = f
        .descriptor
        .as_deref()
        .and_then(|d| m.colour_descriptor.descriptor_inputs(d))
        .and_then(|c| {
            let mut x = x.clone();
            x.extend(c);
            m.colour_descriptor.model.classify(&x)
        });
    let p = match with_descriptor {
        Some(p) => p,
        None => m.colour.classify(&x)?,
    };
    Some((best(&p, &crate::describe::HAIR_COLOURS)?, p))
}

/// The hair length read by the face parser's classifier (any face), with every class's
/// probability (`None` without its inputs or its weights).
pub fn hair_length(
    f: &Features,
    female: Option<f64>,
) -> Option<(&'static str, Vec<(String, f64)>)> {
    let m = models().length_parse.as_ref()?;
    let mut x = length_inputs(f, female)?;
    x.extend(parse_length_inputs(f)?);
    let p = m.classify(&x)?;
    Some((best(&p, &crate::describe::HAIR_LENGTHS)?, p))
}

/// A man's hair length read by the classifier, with every class's probability (`None`
/// without its inputs).
pub fn male_hair_length(
    f: &Features,
    female: Option<f64>,
) -> Option<(&'static str, Vec<(String, f64)>)> {
    let p = models().male_length.classify(&length_inputs(f, female)?)?;
    Some((best(&p, &crate::describe::HAIR_LENGTHS)?, p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_weights_have_the_shapes_of_the_inputs() {
        let m = models();
        let k = m.colour_descriptor.pca_components.len();
        assert!(k > 0);
        assert_eq!(
            m.colour_descriptor.pca_mean.len(),
            crate::probes::DESCRIPTOR_LEN
        );
        assert!(m
            .colour_descriptor
            .pca_components
            .iter()
            .all(|c| c.len() == crate::probes::DESCRIPTOR_LEN));
        for (model, n, names) in [
            (&m.colour, 93, &crate::describe::HAIR_COLOURS[..]),
            (
                &m.colour_descriptor.model,
                93 + m.colour_descriptor.probe.classes.len() + k,
                &crate::describe::HAIR_COLOURS[..],
            ),
            (&m.male_length, 25, &crate::describe::HAIR_LENGTHS[..]),
        ]
        .into_iter()
        .chain(m.colour_parse.as_ref().map(|cp| {
            (
                &cp.model,
                93 + 19 + cp.probe.classes.len() + cp.pca_components.len(),
                &crate::describe::HAIR_COLOURS[..],
            )
        }))
        .chain(
            m.length_parse
                .as_ref()
                .map(|lp| (lp, 25 + 19, &crate::describe::HAIR_LENGTHS[..])),
        )
        .chain(m.colour_deep.iter().flat_map(|cd| {
            [
                (
                    &cd.inner.model,
                    93 + 19
                        + cd.inner.probe.classes.len()
                        + cd.inner.pca_components.len()
                        + cd.hair_probe.classes.len(),
                    &crate::describe::HAIR_COLOURS[..],
                ),
                (
                    &cd.hair_probe,
                    crate::parse::HAIR_DEEP_LEN,
                    &crate::describe::HAIR_COLOURS[..],
                ),
            ]
        })) {
            assert_eq!(model.mean.len(), n);
            assert_eq!(model.scale.len(), n);
            assert!(model.scale.iter().all(|&s| s > 0.0));
            assert_eq!(model.weights.len(), model.classes.len());
            assert_eq!(model.bias.len(), model.classes.len());
            assert!(model.weights.iter().all(|w| w.len() == n));
            assert!(model.classes.iter().all(|c| names.contains(&c.as_str())));
        }
    }

    /// The hair probe's log-probabilities are the log-softmax of its logits on the
    /// standardised features, computed here independently; they exponentiate to 1.
    #[test]
    fn the_hair_probe_gives_log_probabilities_of_standardised_inputs() {
        let m = Model {
            classes: vec!["a".into(), "b".into(), "c".into()],
            mean: vec![1.0, -2.0],
            scale: vec![2.0, 0.5],
            weights: vec![vec![1.0, 0.0], vec![0.0, 1.0], vec![-1.0, 2.0]],
            bias: vec![0.0, 0.5, -1.0],
        };
        let x = [3.0, -1.0]; // standardised: [1, 2]
        let logits = [1.0, 2.5, 2.0];
        let lse = logits.iter().map(|l: &f64| l.exp()).sum::<f64>().ln();
        let lp = m.log_probs(&x).unwrap();
        for (got, l) in lp.iter().zip(logits) {
            assert!((got - (l - lse)).abs() < 1e-12, "{lp:?}");
        }
        assert!((lp.iter().map(|v| v.exp()).sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(m.log_probs(&[1.0]).is_none() && m.log_probs(&[f64::NAN, 0.0]).is_none());
    }

    #[test]
    fn the_descriptor_components_are_orthonormal_and_ignore_its_scale() {
        let d = &models().colour_descriptor;
        for (i, a) in d.pca_components.iter().enumerate() {
            for (j, b) in d.pca_components.iter().enumerate() {
                let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((dot - want).abs() < 1e-4, "components {i}, {j}: {dot}");
            }
        }
        // a descriptor along the first component, offset by the mean: its projection is its
        // length on that component and 0 on the others, whatever the descriptor's scale
        let v: Vec<f64> = d
            .pca_mean
            .iter()
            .zip(&d.pca_components[0])
            .map(|(m, c)| m + 0.01 * c)
            .collect();
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let desc: Vec<f32> = v.iter().map(|x| (x / n * 7.0) as f32).collect();
        let c = d.components(&desc).unwrap();
        // the unit descriptor is v / n, so the projection is (v / n − mean) · c
        for (k, comp) in d.pca_components.iter().enumerate() {
            let want: f64 = comp
                .iter()
                .zip(&v)
                .zip(&d.pca_mean)
                .map(|((w, x), m)| w * (x / n - m))
                .sum();
            assert!(
                (c[k] - want).abs() < 1e-5,
                "component {k}: {} vs {want}",
                c[k]
            );
        }
        let half: Vec<f32> = desc.iter().map(|x| x * 0.5).collect();
        let c2 = d.components(&half).unwrap();
        assert!(c.iter().zip(&c2).all(|(a, b)| (a - b).abs() < 1e-6));
        assert!(d
            .components(&[0.0; crate::probes::DESCRIPTOR_LEN])
            .is_none());
        assert!(d.components(&[1.0; 7]).is_none());
    }

    #[test]
    fn the_colour_probe_gives_log_probabilities_of_its_logits() {
        let d = &models().colour_descriptor;
        let p = &d.probe;
        assert_eq!(p.classes, crate::describe::HAIR_COLOURS);
        assert!(p
            .weights
            .iter()
            .all(|w| w.len() == crate::probes::DESCRIPTOR_LEN));
        assert_eq!(p.bias.len(), p.classes.len());
        // the unit vector along axis 3: each logit is weight[3] + bias, and the
        // probabilities are their softmax, computed here directly
        let mut desc = vec![0.0f32; crate::probes::DESCRIPTOR_LEN];
        desc[3] = 2.5;
        let lp = d.probe_log_probs(&desc).unwrap();
        let logits: Vec<f64> = p
            .weights
            .iter()
            .zip(&p.bias)
            .map(|(w, b)| w[3] + b)
            .collect();
        let z: f64 = logits.iter().map(|l| l.exp()).sum();
        for (got, l) in lp.iter().zip(&logits) {
            assert!(
                (got.exp() - l.exp() / z).abs() < 1e-9,
                "{got} vs {}",
                (l.exp() / z).ln()
            );
        }
        assert!((lp.iter().map(|l| l.exp()).sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_descriptor_decides_only_where_it_was_measured() {
        let mut f = Features {
            skin_lab: Some([60.0, 15.0, 18.0]),
            hair_stats: Some(crate::describe::HairStats::default()),
            ..Features::default()
        };
        let without = hair_colour(&f).unwrap().1;
        // a broken descriptor (wrong length) falls back to the colour measurements alone
        f.descriptor = Some(vec![1.0; 3]);
        assert_eq!(hair_colour(&f).unwrap().1, without);
        // a whole descriptor: the descriptor model reads it, its components appended
        let d = &models().colour_descriptor;
        f.descriptor = Some(d.pca_mean.iter().map(|&m| m as f32).collect());
        let mut x = colour_inputs(&f).unwrap();
        let extra = d
            .descriptor_inputs(f.descriptor.as_deref().unwrap())
            .unwrap();
        assert_eq!(extra.len(), d.probe.classes.len() + d.pca_components.len());
        x.extend(&extra);
        assert_eq!(hair_colour(&f).unwrap().1, d.model.classify(&x).unwrap());
    }

    #[test]
    fn softmax_follows_the_logits() {
        // two classes, one input: logits z and −z with z = 2·(x − 1)/0.5
        let m = Model {
            classes: vec!["a".into(), "b".into()],
            mean: vec![1.0],
            scale: vec![0.5],
            weights: vec![vec![2.0], vec![-2.0]],
            bias: vec![0.0, 0.0],
        };
        let p = m.classify(&[1.25]).unwrap();
        // z = 1: p(a) = e / (e + 1/e) = 1 / (1 + e^−2)
        let want = 1.0 / (1.0 + (-2.0f64).exp());
        assert!((p[0].1 - want).abs() < 1e-12, "{p:?}");
        assert!((p[0].1 + p[1].1 - 1.0).abs() < 1e-12);
        assert!(m.classify(&[1.0, 2.0]).is_none());
        assert!(m.classify(&[f64::NAN]).is_none());
    }

    #[test]
    fn inputs_have_their_documented_lengths_and_need_the_mask() {
        let mut f = Features {
            skin_lab: Some([60.0, 15.0, 18.0]),
            ..Features::default()
        };
        assert!(colour_inputs(&f).is_none());
        assert!(length_inputs(&f, Some(0.1)).is_none());
        f.hair_stats = Some(crate::describe::HairStats::default());
        f.person_sides = Some([0.5; 8]);
        f.person_crown = Some(0.7);
        let x = colour_inputs(&f).unwrap();
        assert_eq!(x.len(), 93);
        // a missing sample: zeros and the flag
        assert_eq!(x[14], 1.0);
        assert!(x[..14].iter().all(|&v| v == 0.0));
        assert_eq!(length_inputs(&f, Some(0.1)).unwrap().len(), 25);
        assert!(length_inputs(&f, None).is_none());
        // the face parser's: none without it; 19 and 19 with it, a missing hair sample
        // flagged as above
        assert!(parse_colour_inputs(&f).is_none() && parse_length_inputs(&f).is_none());
        f.parse = Some(crate::describe::ParseFeatures::default());
        let x = parse_colour_inputs(&f).unwrap();
        assert_eq!(x.len(), 19);
        assert_eq!(x[14], 1.0);
        assert_eq!(&x[15..18], &[60.0, 15.0, 18.0]); // no parsed skin: the cheeks'
                                                     // no shoulders seen: their inputs 0, flagged, and the hair below them 0
        let x = parse_length_inputs(&f).unwrap();
        assert_eq!(x.len(), 19);
        assert_eq!(&x[15..], &[0.0, 1.0, 0.0, 0.0]);
        let p = f.parse.as_mut().unwrap();
        (p.shoulder, p.lowest, p.hair_at_shoulder) = (Some(0.4), 0.9, 0.3);
        let x = parse_length_inputs(&f).unwrap();
        assert_eq!(&x[13..], &[0.9, 0.0, 0.4, 0.0, 0.3, 0.9 - 0.4]);
    }
}
