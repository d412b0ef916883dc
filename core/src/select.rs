//! Choosing a template from the person: facial geometry ([`crate::pipeline::rank_templates`])
//! plus the appearance read from a photo (hair length, facial hair, face shape, glasses) against
//! the templates' tags `hair:NAME` and `facial-hair:NAME` and their face-shape tag (`oval`,
//! `round`, `square`, `long`).
//!
//! Each template's cost is its geometry score plus a penalty per mismatch: [`HAIR_STEP`] per
//! step between hair lengths (bald < short < medium < long), [`FACIAL_HAIR_MISMATCH`] for other
//! facial hair (half of it between `none` and `stubble`), [`SHAPE_MISMATCH`] for another face
//! shape. The cheapest template wins; ties keep the geometry order.

use crate::compose::{Library, Selection, Slot};
use crate::template::Template;

/// Hair lengths in order.
pub const HAIR_LENGTHS: [&str; 4] = ["bald", "short", "medium", "long"];
/// Facial hair kinds (`goatee` is a part; `describe` reads the first four).
pub const FACIAL_HAIR: [&str; 5] = ["none", "stubble", "moustache", "beard", "goatee"];
/// Penalty of a head whose sex tag (`male`/`female`) disagrees with the appearance's cues
/// (facial hair or bald/short hair suggest `male`; long hair without facial hair `female`).
pub const SEX_MISMATCH: f64 = 0.3;
/// The hair part drawn for each hair length read from a photo.
pub const HAIR_PART_OF_LENGTH: [(&str, &str); 4] = [
    ("bald", "bald"),
    ("short", "short"),
    ("medium", "medium"),
    ("long", "long_straight"),
];
/// The hair part drawn for a woman's medium hair (the sex read by a network), in place of
/// [`HAIR_PART_OF_LENGTH`]'s `medium` (a short side-swept cut that reads male): the bob
/// parted in the middle, without a fringe (the labellers' notes name a fringe for 11 of 246
/// women; `--hair bob` draws the bob with one).
pub const WOMANS_MEDIUM: &str = "bob_parted";
/// The hair part drawn for a woman's short hair (the sex read by a network), in place of
/// [`HAIR_PART_OF_LENGTH`]'s `short` (a man's side-parted crop): a pixie cut with a soft
/// side-swept fringe.
pub const WOMANS_SHORT: &str = "pixie";
/// The hair part drawn for curly hair of each length.
pub const CURLY_PART_OF_LENGTH: [(&str, &str); 3] = [
    ("short", "curly"),
    ("medium", "curly"),
    ("long", "long_wavy"),
];
/// The hair part drawn for a woman's medium curls: the curly crop would lose their length,
/// and the [`WOMANS_MEDIUM`] bob is straight.
pub const WOMANS_MEDIUM_CURLY: &str = "long_wavy";
/// The hair part drawn for a man's short hair whose hairline recedes (read from the photo),
/// in place of [`HAIR_PART_OF_LENGTH`]'s `short`.
pub const RECEDING: &str = "receding";
/// Penalty per hair-length step.
pub const HAIR_STEP: f64 = 0.5;
/// Penalty for other facial hair.
pub const FACIAL_HAIR_MISMATCH: f64 = 0.4;
/// Penalty for another face shape.
pub const SHAPE_MISMATCH: f64 = 0.1;

/// What is wanted of the character (from `describe` and the command line's overrides).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Appearance {
    /// Hair length wanted, and where the wish came from (e.g. `photo`, `--hair`).
    pub hair_length: Option<(String, String)>,
    /// Facial hair wanted, and where from.
    pub facial_hair: Option<(String, String)>,
    /// Face shape wanted, and where from.
    pub face_shape: Option<(String, String)>,
    /// Glasses wanted, and where from.
    pub glasses: Option<(bool, String)>,
    /// A hair part wanted by name (`--hair spiky`), and where from.
    pub hair_style: Option<(String, String)>,
    /// The person's sex (`female` or `male`) when a network read it, and where from.
    pub sex: Option<(String, String)>,
    /// The hair's texture (`curly` or `straight`) when read, and where from.
    pub hair_texture: Option<(String, String)>,
    /// A short-haired man's hairline (`receding` or `full`) when read, and where from.
    pub hairline: Option<(String, String)>,
}

/// A template chosen, with its cost and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Choice {
    /// Index into the templates.
    pub index: usize,
    /// Geometry score plus penalties.
    pub cost: f64,
    /// One line per decision, for `--explain`.
    pub reasons: Vec<String>,
}

/// The value of a template's `key:VALUE` tag.
pub fn tag<'a>(t: &'a Template, key: &str) -> Option<&'a str> {
    t.tags
        .iter()
        .find_map(|s| s.strip_prefix(key).and_then(|r| r.strip_prefix(':')))
}

/// Checks a hair length or facial hair name given on the command line (hair part names are
/// checked against the library by [`choose_parts`]).
pub fn check_name(kind: &str, name: &str) -> Result<(), String> {
    let list: &[&str] = match kind {
        "hair" => &HAIR_LENGTHS,
        _ => &FACIAL_HAIR,
    };
    if list.contains(&name) {
        Ok(())
    } else {
        Err(format!(
            "unknown {kind} `{name}`: use one of {}",
            list.join(", ")
        ))
    }
}

fn hair_index(s: &str) -> Option<usize> {
    HAIR_LENGTHS.iter().position(|h| *h == s)
}

/// The penalty of template `t` for the wanted appearance, with a line per mismatch.
pub fn penalty(t: &Template, want: &Appearance) -> (f64, Vec<String>) {
    let mut cost = 0.0;
    let mut why = Vec::new();
    if let Some((w, from)) = &want.hair_length {
        match tag(t, "hair").and_then(hair_index).zip(hair_index(w)) {
            Some((have, wi)) => {
                let p = HAIR_STEP * have.abs_diff(wi) as f64;
                cost += p;
                why.push(format!(
                    "hair {} vs {w} ({from}): +{p:.2}",
                    HAIR_LENGTHS[have]
                ));
            }
            None => why.push(format!(
                "hair: template has no hair tag, {w} ({from}) ignored"
            )),
        }
    }
    if let Some((w, from)) = &want.facial_hair {
        let have = tag(t, "facial-hair").unwrap_or("none");
        let p = if have == w {
            0.0
        } else if matches!(
            (have, w.as_str()),
            ("none", "stubble") | ("stubble", "none")
        ) {
            FACIAL_HAIR_MISMATCH / 2.0
        } else {
            FACIAL_HAIR_MISMATCH
        };
        cost += p;
        why.push(format!("facial hair {have} vs {w} ({from}): +{p:.2}"));
    }
    if let Some((w, from)) = &want.face_shape {
        let have = ["oval", "round", "square", "long"]
            .into_iter()
            .find(|s| t.tags.iter().any(|x| x == s));
        if let Some(have) = have {
            let p = if have == w { 0.0 } else { SHAPE_MISMATCH };
            cost += p;
            why.push(format!("face shape {have} vs {w} ({from}): +{p:.2}"));
        }
    }
    if let Some((g, from)) = &want.glasses {
        let have = tag(t, "glasses") == Some("yes");
        if have != *g {
            why.push(format!(
                "glasses {} ({from}): no template {} them (glasses parts are not drawn yet)",
                if *g { "wanted" } else { "not wanted" },
                if *g { "has" } else { "lacks" }
            ));
        }
    }
    (cost, why)
}

/// The template of least cost among the geometry `ranking` (`(index, score)`, best first).
pub fn choose(
    templates: &[Template],
    ranking: &[(usize, f64)],
    want: &Appearance,
) -> Option<Choice> {
    let mut best: Option<Choice> = None;
    for &(i, score) in ranking {
        let (p, mut why) = penalty(&templates[i], want);
        why.insert(0, format!("geometry {score:.4}"));
        let c = Choice {
            index: i,
            cost: score + p,
            reasons: why,
        };
        if best.as_ref().is_none_or(|b| c.cost < b.cost) {
            best = Some(c);
        }
    }
    best
}

/// The sex the appearance suggests, with why: the sex a network read ([`Appearance::sex`])
/// when there is one; else `male` for facial hair or bald/short hair, `female` for long hair
/// without facial hair, else none.
pub fn sex_cue(want: &Appearance) -> Option<(&'static str, String)> {
    match want.sex.as_ref().map(|(s, why)| (s.as_str(), why)) {
        Some(("female", why)) => return Some(("female", why.clone())),
        Some(("male", why)) => return Some(("male", why.clone())),
        _ => {}
    }
    let facial = want.facial_hair.as_ref().map(|(f, _)| f.as_str());
    let hair = want.hair_length.as_ref().map(|(h, _)| h.as_str());
    match (facial, hair) {
        (Some(f), _) if f != "none" => Some(("male", format!("facial hair {f}"))),
        (_, Some(h @ ("bald" | "short"))) => Some(("male", format!("{h} hair"))),
        (Some("none") | None, Some("long")) => Some(("female", "long hair, no facial hair".into())),
        _ => None,
    }
}

/// The head for a composed character: geometry, then the face shape and the sex cue
/// ([`sex_cue`]) only — hair and facial hair come from parts, so they do not choose the head.
pub fn choose_head(
    templates: &[Template],
    ranking: &[(usize, f64)],
    want: &Appearance,
) -> Option<Choice> {
    let shape_only = Appearance {
        face_shape: want.face_shape.clone(),
        ..Appearance::default()
    };
    let cue = sex_cue(want);
    let mut best: Option<Choice> = None;
    for &(i, score) in ranking {
        let t = &templates[i];
        let (mut p, mut why) = penalty(t, &shape_only);
        why.insert(0, format!("geometry {score:.4}"));
        if let Some((sex, because)) = &cue {
            let other = if *sex == "male" { "female" } else { "male" };
            if t.tags.iter().any(|x| x == other) {
                p += SEX_MISMATCH;
                why.push(format!("{other} head vs {because}: +{SEX_MISMATCH:.2}"));
            }
        }
        let c = Choice {
            index: i,
            cost: score + p,
            reasons: why,
        };
        if best.as_ref().is_none_or(|b| c.cost < b.cost) {
            best = Some(c);
        }
    }
    best
}

/// The parts for `head` from the wanted appearance, with one line per decision. Hair: a part
/// named by `--hair`, else the part of [`HAIR_PART_OF_LENGTH`] for the wanted length
/// ([`CURLY_PART_OF_LENGTH`] for curly hair, [`WOMANS_MEDIUM`] for a woman's medium hair,
/// [`WOMANS_SHORT`] for her short hair,
/// [`WOMANS_MEDIUM_CURLY`] for her medium curls, [`RECEDING`] for short hair whose hairline
/// recedes). Facial hair: the head's own when it is the wanted kind,
/// removed for `none`, else the part of that name. Glasses: wanted → `rectangular` frames on a
/// round face, `round` ones otherwise (or the only part there is); not wanted → removed. Fails
/// on a part name that is not in the library.
pub fn choose_parts(
    head: &Template,
    lib: &Library,
    want: &Appearance,
) -> Result<(Selection, Vec<String>), String> {
    let mut sel = Selection::default();
    let mut why = Vec::new();
    let need = |kind: &str, name: &str| -> Result<(), String> {
        if lib.get(kind, name).is_some() {
            Ok(())
        } else {
            Err(format!(
                "no {kind} part named `{name}`: {kind} parts are {}",
                lib.names(kind).join(", ")
            ))
        }
    };
    if let Some((name, from)) = &want.hair_style {
        need("hair", name)?;
        sel.set("hair", Slot::Part(name.clone()));
        why.push(format!("hair: part {name} ({from})"));
    } else if let Some((len, from)) = &want.hair_length {
        // always the length's plain part: a head's own hair of the same length may be styled
        // (dev's short hair is curly), which the photo does not say
        let plain = HAIR_PART_OF_LENGTH
            .iter()
            .find(|(l, _)| l == len)
            .map(|(_, n)| *n)
            .ok_or_else(|| format!("unknown hair length `{len}`"))?;
        // a woman's medium hair: the bob, when the library has one; curly hair: the curly
        // part of its length, when the library has it
        let woman = want.sex.as_ref().is_some_and(|(s, _)| s == "female");
        let curly = want
            .hair_texture
            .as_ref()
            .filter(|(t, _)| t == "curly")
            .and_then(|_| {
                if woman && len == "medium" {
                    Some(WOMANS_MEDIUM_CURLY)
                } else {
                    CURLY_PART_OF_LENGTH
                        .iter()
                        .find(|(l, _)| l == len)
                        .map(|(_, n)| *n)
                }
            })
            .filter(|n| lib.get("hair", n).is_some());
        let (name, whose) = if let Some(n) = curly {
            if let Some((_, tfrom)) = &want.hair_texture {
                why.push(format!("hair texture: curly ({tfrom})"));
            }
            (n, if woman { "a woman's curly " } else { "curly " })
        } else if woman && len == "medium" && lib.get("hair", WOMANS_MEDIUM).is_some() {
            (WOMANS_MEDIUM, "a woman's ")
        } else if woman && len == "short" && lib.get("hair", WOMANS_SHORT).is_some() {
            (WOMANS_SHORT, "a woman's ")
        } else if let Some((_, hfrom)) = want.hairline.as_ref().filter(|(h, _)| {
            h == "receding" && !woman && len == "short" && lib.get("hair", RECEDING).is_some()
        }) {
            why.push(format!("hairline: receding ({hfrom})"));
            (RECEDING, "receding ")
        } else {
            (plain, "")
        };
        need("hair", name)?;
        sel.set("hair", Slot::Part(name.to_string()));
        why.push(format!(
            "hair: part {name} for {whose}{len} hair ({from}; {} has {})",
            head.name,
            tag(head, "hair").unwrap_or("no hair tag")
        ));
    }
    if let Some((f, from)) = &want.facial_hair {
        let have = tag(head, "facial-hair").unwrap_or("none");
        if have == f {
            why.push(format!("facial hair: {}'s own {f} ({from})", head.name));
        } else if f == "none" {
            sel.set("facial_hair", Slot::Remove);
            why.push(format!(
                "facial hair: {}'s {have} removed ({from})",
                head.name
            ));
        } else {
            need("facial_hair", f)?;
            sel.set("facial_hair", Slot::Part(f.clone()));
            why.push(format!("facial hair: part {f} ({from})"));
        }
    }
    if let Some((g, from)) = &want.glasses {
        if *g {
            let round_face = want.face_shape.as_ref().is_some_and(|(s, _)| s == "round");
            let prefer = if round_face { "rectangular" } else { "round" };
            let name = if lib.get("glasses", prefer).is_some() {
                prefer.to_string()
            } else {
                lib.names("glasses")
                    .first()
                    .map(|s| s.to_string())
                    .ok_or_else(|| {
                        "glasses wanted but the library has no glasses part".to_string()
                    })?
            };
            why.push(format!(
                "glasses: part {name} ({from}; {} face)",
                if round_face {
                    "round frames avoided on a round"
                } else {
                    "round frames suit a non-round"
                }
            ));
            sel.set("glasses", Slot::Part(name));
        } else if head
            .strokes
            .iter()
            .any(|s| crate::compose::replaced_by("glasses", s))
        {
            sel.set("glasses", Slot::Remove);
            why.push(format!("glasses: {}'s removed ({from})", head.name));
        } else {
            why.push(format!("glasses: none ({from})"));
        }
    }
    Ok((sel, why))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn templates() -> Vec<Template> {
        crate::template::load_all(&crate::template::default_root()).expect("bundled templates")
    }

    #[test]
    fn appearance_outweighs_small_geometry_differences() {
        let all = templates();
        let idx = |n: &str| all.iter().position(|t| t.name == n).unwrap();
        // geometry prefers ava (long hair) a little
        let ranking = vec![
            (idx("ava"), 0.58),
            (idx("dev"), 0.64),
            (idx("ben"), 0.70),
            (idx("cleo"), 0.92),
        ];
        let none = choose(&all, &ranking, &Appearance::default()).unwrap();
        assert_eq!(
            all[none.index].name, "ava",
            "without appearance, geometry decides"
        );
        let want = |h: &str, f: &str| Appearance {
            hair_length: Some((h.into(), "test".into())),
            facial_hair: Some((f.into(), "test".into())),
            ..Appearance::default()
        };
        let c = choose(&all, &ranking, &want("short", "beard")).unwrap();
        assert_eq!(all[c.index].name, "dev", "{:?}", c.reasons);
        let c = choose(&all, &ranking, &want("short", "none")).unwrap();
        assert_eq!(all[c.index].name, "ben", "{:?}", c.reasons);
        let c = choose(&all, &ranking, &want("long", "none")).unwrap();
        assert_eq!(all[c.index].name, "ava", "{:?}", c.reasons);
        let c = choose(&all, &ranking, &want("medium", "none")).unwrap();
        assert_eq!(all[c.index].name, "cleo", "{:?}", c.reasons);
        // the cost is the geometry score plus the listed penalties
        let ben = choose(&all, &[(idx("ben"), 0.70)], &want("long", "beard")).unwrap();
        let expected = 0.70 + 2.0 * HAIR_STEP + FACIAL_HAIR_MISMATCH;
        assert!(
            (ben.cost - expected).abs() < 1e-12,
            "{} vs {expected}",
            ben.cost
        );
    }

    #[test]
    fn a_womans_medium_hair_is_the_bob() {
        let root = crate::template::default_root();
        let lib = crate::compose::Library::load(&crate::compose::parts_root(&root)).unwrap();
        let all = templates();
        let ava = all.iter().find(|t| t.name == "ava").unwrap();
        let want = |len: &str, sex: Option<&str>| Appearance {
            hair_length: Some((len.into(), "test".into())),
            sex: sex.map(|s| (s.into(), "test".into())),
            ..Appearance::default()
        };
        let part = |w: &Appearance| match choose_parts(ava, &lib, w).unwrap().0.slot("hair") {
            Slot::Part(n) => n.clone(),
            other => panic!("{other:?}"),
        };
        assert_eq!(part(&want("medium", Some("female"))), WOMANS_MEDIUM);
        assert_eq!(part(&want("medium", Some("male"))), "medium");
        assert_eq!(part(&want("medium", None)), "medium");
        assert_eq!(part(&want("short", Some("female"))), WOMANS_SHORT);
        assert_eq!(part(&want("short", Some("male"))), "short");
        assert_eq!(part(&want("long", Some("female"))), "long_straight");
        // curly hair: the curly crop, long curls wavy, a woman's medium curls wavy too (not
        // the straight bob), and a bald head bald
        let curly = |len: &str, sex: Option<&str>| Appearance {
            hair_texture: Some(("curly".into(), "test".into())),
            ..want(len, sex)
        };
        assert_eq!(part(&curly("short", Some("male"))), "curly");
        assert_eq!(part(&curly("medium", Some("male"))), "curly");
        assert_eq!(part(&curly("long", Some("female"))), "long_wavy");
        assert_eq!(part(&curly("medium", Some("female"))), WOMANS_MEDIUM_CURLY);
        assert_eq!(part(&curly("bald", Some("male"))), "bald");
        let straight = Appearance {
            hair_texture: Some(("straight".into(), "test".into())),
            ..want("short", Some("male"))
        };
        assert_eq!(part(&straight), "short");
        let (_, why) = choose_parts(ava, &lib, &curly("short", None)).unwrap();
        assert!(
            why.iter().any(|w| w.contains("curly short hair")),
            "{why:?}"
        );
        let (_, why) = choose_parts(ava, &lib, &want("medium", Some("female"))).unwrap();
        assert!(
            why.iter().any(|w| w.contains("a woman's medium hair")),
            "{why:?}"
        );
    }

    #[test]
    fn a_receding_hairline_draws_the_receding_part_for_a_mans_short_hair_only() {
        let root = crate::template::default_root();
        let lib = crate::compose::Library::load(&crate::compose::parts_root(&root)).unwrap();
        let all = templates();
        let ben = all.iter().find(|t| t.name == "ben").unwrap();
        let want = |len: &str, sex: &str, hairline: &str, texture: Option<&str>| Appearance {
            hair_length: Some((len.into(), "test".into())),
            sex: Some((sex.into(), "test".into())),
            hairline: Some((hairline.into(), "the probe".into())),
            hair_texture: texture.map(|t| (t.into(), "test".into())),
            ..Appearance::default()
        };
        let part = |w: &Appearance| match choose_parts(ben, &lib, w).unwrap().0.slot("hair") {
            Slot::Part(n) => n.clone(),
            other => panic!("{other:?}"),
        };
        assert_eq!(part(&want("short", "male", "receding", None)), RECEDING);
        assert_eq!(part(&want("short", "male", "full", None)), "short");
        // not for other lengths, a woman's hair or curls (their own parts win)
        assert_eq!(part(&want("medium", "male", "receding", None)), "medium");
        assert_eq!(part(&want("bald", "male", "receding", None)), "bald");
        assert_eq!(
            part(&want("short", "female", "receding", None)),
            WOMANS_SHORT
        );
        assert_eq!(
            part(&want("short", "male", "receding", Some("curly"))),
            "curly"
        );
        let (_, why) = choose_parts(ben, &lib, &want("short", "male", "receding", None)).unwrap();
        assert!(
            why.iter().any(|w| w == "hairline: receding (the probe)"),
            "{why:?}"
        );
        assert!(
            why.iter()
                .any(|w| w.contains("part receding for receding short hair")),
            "{why:?}"
        );
        // a part named on the command line wins
        let named = Appearance {
            hair_style: Some(("spiky".into(), "--hair".into())),
            ..want("short", "male", "receding", None)
        };
        assert_eq!(part(&named), "spiky");
    }

    #[test]
    fn names_are_checked_and_tags_read() {
        assert!(check_name("hair", "long").is_ok());
        assert!(check_name("hair", "afro")
            .unwrap_err()
            .contains("bald, short, medium, long"));
        assert!(check_name("facial hair", "goatee").is_ok());
        assert!(check_name("facial hair", "sideburns").is_err());
        let all = templates();
        let dev = all.iter().find(|t| t.name == "dev").unwrap();
        assert_eq!(tag(dev, "facial-hair"), Some("beard"));
    }
}
