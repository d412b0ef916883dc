//! The part libraries (templates/parts) and characters composed from them: every part lints
//! clean; composition swaps exactly what it should; on every head, in every combination that
//! selection can produce, through the expressions, the parts sit where they belong (hair and
//! facial hair never cover the eyes, facial hair stays below the eyes, glasses stay on the eyes)
//! and no stroke's warp folds over it.

use crate::common;

use std::path::Path;

use facetoon_core::compose::{self, Library, Selection, Slot};
use facetoon_core::population;
use facetoon_core::select::{self, Appearance};
use facetoon_core::style::{FillClass, Part, Role, Stroke};
use facetoon_core::template::{self, Template};
use kurbo::{Point, Shape as _};

fn library() -> Library {
    Library::load(&compose::parts_root(&template::default_root())).expect("part libraries load")
}

fn head(name: &str) -> Template {
    common::templates()
        .into_iter()
        .find(|t| t.name == name)
        .expect("bundled head")
}

#[test]
fn every_part_lints_clean_and_the_libraries_are_complete() {
    let root = compose::parts_root(&template::default_root());
    let dirs = compose::part_dirs(&root);
    assert!(dirs.len() >= 19, "only {} parts", dirs.len());
    for d in &dirs {
        let diags = template::lint(d);
        assert!(diags.is_empty(), "{}: {diags:?}", d.display());
    }
    let lib = library();
    let names = |k: &str| lib.names(k);
    for h in [
        "bald",
        "receding",
        "short",
        "spiky",
        "medium",
        "long_straight",
        "bob",
        "bob_parted",
        "pixie",
        "curly",
    ] {
        assert!(names("hair").contains(&h), "no hair part {h}");
    }
    for f in ["stubble", "moustache", "beard", "goatee"] {
        assert!(names("facial_hair").contains(&f), "no facial hair part {f}");
    }
    assert!((1..=3).contains(&names("glasses").len()));
    assert!((2..=3).contains(&names("brows").len()));
    assert!(names("neckline").len() >= 2);
    // every hair length describe can read has its part
    for (len, part) in select::HAIR_PART_OF_LENGTH
        .iter()
        .chain(&select::CURLY_PART_OF_LENGTH)
        .chain(&[
            ("a woman's medium curly", select::WOMANS_MEDIUM_CURLY),
            ("a woman's medium", select::WOMANS_MEDIUM),
            ("a woman's short", select::WOMANS_SHORT),
            ("a man's receding short", select::RECEDING),
        ])
    {
        assert!(names("hair").contains(part), "{len} → {part} missing");
    }
    for p in &lib.parts {
        assert!(template::PART_KINDS.contains(&p.kind.as_str()));
        assert!(!p.strokes.is_empty(), "{}: no strokes", p.name);
    }
}

#[test]
fn an_unknown_kind_is_an_error_with_its_line() {
    let dir = compose::parts_root(&template::default_root()).join("glasses/round");
    let ron = std::fs::read_to_string(dir.join("template.ron")).unwrap();
    let svg = std::fs::read_to_string(dir.join("template.svg")).unwrap();
    let bad = ron.replace("kind: \"glasses\"", "kind: \"hat\"");
    assert_ne!(bad, ron);
    let diags = template::lint_texts(&dir, &bad, &svg);
    let d = diags
        .iter()
        .find(|d| d.message.contains("unknown kind `hat`"))
        .unwrap_or_else(|| panic!("{diags:?}"));
    assert_eq!(d.line, Some(4), "{d}");
    assert!(
        d.help.as_deref().unwrap_or("").contains("facial_hair"),
        "{d}"
    );
    // a whole template has no kind and is `template`
    assert_eq!(head("ava").kind, "template");
}

#[test]
fn composition_removes_what_it_replaces_and_adds_the_part() {
    let lib = library();
    let dev = head("dev");
    let spiky = lib.get("hair", "spiky").unwrap();
    let mut sel = Selection::default();
    sel.set("hair", Slot::Part("spiky".into()));
    sel.set("facial_hair", Slot::Remove);
    sel.set("glasses", Slot::Part("round".into()));
    let t = compose::compose(&dev, &lib, &sel).unwrap();
    let dev_hair = dev.strokes.iter().filter(|s| s.part == Part::Hair).count();
    let dev_facial = dev
        .strokes
        .iter()
        .filter(|s| compose::replaced_by("facial_hair", s))
        .count();
    assert!(dev_hair > 5 && dev_facial > 5);
    let glasses = lib.get("glasses", "round").unwrap().strokes.len();
    assert_eq!(
        t.strokes.len(),
        dev.strokes.len() - dev_hair - dev_facial + spiky.strokes.len() + glasses
    );
    // nothing of dev's hair or beard is left; every spiky and glasses stroke is there
    assert!(t
        .strokes
        .iter()
        .filter(|s| s.part == Part::Hair)
        .all(|s| s.id.starts_with("spiky-")));
    assert!(!t
        .strokes
        .iter()
        .any(|s| s.id.contains("beard") || s.id.contains("moustache")));
    for s in &spiky.strokes {
        assert!(t.stroke(&format!("spiky-{}", s.id)).is_some(), "{}", s.id);
    }
    // drawing order kept, ids unique
    assert!(t.strokes.windows(2).all(|w| w[0].order <= w[1].order));
    let mut ids: Vec<&str> = t.strokes.iter().map(|s| s.id.as_str()).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), t.strokes.len());
    assert_eq!(t.name, "dev-facial_hair+round+spiky");
    // keeping everything is the head itself
    let same = compose::compose(&dev, &lib, &Selection::default()).unwrap();
    assert_eq!(same.strokes.len(), dev.strokes.len());
    // an unknown part is an error naming the parts there are
    let mut bad = Selection::default();
    bad.set("hair", Slot::Part("mohawk".into()));
    let e = compose::compose(&dev, &lib, &bad).unwrap_err().to_string();
    assert!(e.contains("mohawk") && e.contains("curly"), "{e}");
}

/// The part mapped onto another head keeps its place relative to the landmarks: a hair part
/// drawn on ben sits on ava the way ava's anchors say (its parting over the nose bridge, its
/// top above the brows by the same share of the face height).
#[test]
fn a_part_follows_the_head_it_is_placed_on() {
    let lib = library();
    let part = lib.get("hair", "long_straight").unwrap();
    for h in common::templates() {
        let placed = compose::place(part, &h).unwrap();
        let top = placed
            .iter()
            .map(|s| s.path.bounding_box().y0)
            .fold(f64::INFINITY, f64::min);
        let brow_y = (17..27).map(|i| h.anchors.points[i].y).sum::<f64>() / 10.0;
        let chin_y = h.anchors.points[8].y;
        let ratio = (brow_y - top) / (chin_y - brow_y);
        assert!(
            (0.6..1.2).contains(&ratio),
            "{}: hair top {top:.1}, brows {brow_y:.1}, chin {chin_y:.1}: ratio {ratio:.2}",
            h.name
        );
        let parting = placed.iter().find(|s| s.id.ends_with("parting")).unwrap();
        let px = parting.path.bounding_box().center().x;
        let nose_x = h.anchors.points[27].x;
        assert!((px - nose_x).abs() < 20.0, "{}: parting at {px:.1}", h.name);
    }
}

fn centre_of(strokes: &[Stroke], id: &str) -> Point {
    strokes
        .iter()
        .find(|s| s.id == id)
        .unwrap_or_else(|| panic!("no stroke {id}"))
        .path
        .bounding_box()
        .center()
}

/// Every combination selection can produce — each head × each hair part (and the head's own)
/// × each facial hair (and none) × each glasses part (and none) — through the neutral and the
/// apexes of three expressions: hair and facial hair never cover an eye or the mouth, facial
/// hair lies below the eyes, each glasses rim encloses its eye, and the warp of every stroke
/// bound to a component has a positive Jacobian over the stroke (no folds).
#[test]
fn every_combination_stays_in_place_through_the_expressions() {
    let lib = library();
    let face = population::sample_face();
    let t = common::Transferer::new();
    let frames: Vec<_> = ["surprise", "happy", "talk"]
        .iter()
        .map(|n| {
            let f = t.builtin(&face, n);
            f[common::apex_index(&f)].clone()
        })
        .chain(std::iter::once(face.clone()))
        .collect();
    let style = common::style("cartoon");
    let mut hair: Vec<Slot> = lib
        .names("hair")
        .iter()
        .map(|n| Slot::Part(n.to_string()))
        .collect();
    hair.push(Slot::Keep);
    let mut facial: Vec<Slot> = lib
        .names("facial_hair")
        .iter()
        .map(|n| Slot::Part(n.to_string()))
        .collect();
    facial.push(Slot::Remove);
    let mut glasses: Vec<Slot> = lib
        .names("glasses")
        .iter()
        .map(|n| Slot::Part(n.to_string()))
        .collect();
    glasses.push(Slot::Remove);
    let mut checked = 0;
    for h in common::templates() {
        for hs in &hair {
            for fs in &facial {
                for gs in &glasses {
                    let mut sel = Selection::default();
                    sel.set("hair", hs.clone());
                    sel.set("facial_hair", fs.clone());
                    sel.set("glasses", gs.clone());
                    let c = compose::compose(&h, &lib, &sel).unwrap();
                    let rig = common::rig(&c, &face, style.as_ref(), 192.0);
                    for (k, frame) in frames.iter().enumerate() {
                        let what = format!("{}[{k}]", c.name);
                        check_frame(&rig.frame_strokes(frame).unwrap(), fs, gs, &what);
                        for (id, det) in rig.stroke_fold_report(frame).unwrap() {
                            assert!(det > 0.0, "{what}: stroke {id} folds (det {det})");
                        }
                    }
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 4 * 10 * 5 * 3, "{checked} combinations");
}

fn check_frame(strokes: &[Stroke], facial: &Slot, glasses: &Slot, what: &str) {
    let eyes = [
        centre_of(strokes, "sclera_l"),
        centre_of(strokes, "sclera_r"),
    ];
    let mouth = centre_of(strokes, "mouth_interior");
    for s in strokes {
        let region = matches!(s.role, Role::Fill | Role::Shading);
        // hair in front of the face (the scalp under it is skin)
        if s.part == Part::Hair && region && s.fill == Some(FillClass::Hair) && s.order >= 25 {
            for p in eyes.iter().chain([&mouth]) {
                assert_eq!(
                    s.path.winding(*p),
                    0,
                    "{what}: hair `{}` covers {p:?}",
                    s.id
                );
            }
        }
    }
    if let Slot::Part(f) = facial {
        let prefix = format!("{f}-");
        let parts: Vec<&Stroke> = strokes
            .iter()
            .filter(|s| s.id.starts_with(&prefix))
            .collect();
        assert!(!parts.is_empty(), "{what}: no {f} strokes");
        let eye_y = (eyes[0].y + eyes[1].y) / 2.0;
        for s in parts {
            let b = s.path.bounding_box();
            assert!(b.center().y > eye_y, "{what}: `{}` above the eyes", s.id);
            for p in &eyes {
                assert_eq!(s.path.winding(*p), 0, "{what}: `{}` covers an eye", s.id);
            }
        }
    }
    if let Slot::Part(g) = glasses {
        for (side, eye) in [("l", eyes[0]), ("r", eyes[1])] {
            let rim = strokes
                .iter()
                .find(|s| s.id == format!("{g}-glasses_rim_{side}"))
                .unwrap_or_else(|| panic!("{what}: no {side} rim"));
            assert!(
                rim.path.bounding_box().contains(eye),
                "{what}: the {side} rim {:?} misses its eye {eye:?}",
                rim.path.bounding_box()
            );
        }
    }
}

/// Selection from the person: the parts follow the appearance, the head's own hair is kept
/// when it already has the wanted length, overrides win, unknown part names are refused.
#[test]
fn parts_are_chosen_from_the_appearance() {
    let lib = library();
    let ben = head("ben");
    let want = |h: &str, f: &str, g: bool| Appearance {
        hair_length: Some((h.into(), "test".into())),
        facial_hair: Some((f.into(), "test".into())),
        glasses: Some((g, "test".into())),
        face_shape: Some(("oval".into(), "test".into())),
        ..Appearance::default()
    };
    let (sel, why) = select::choose_parts(&ben, &lib, &want("long", "beard", true)).unwrap();
    assert_eq!(
        *sel.slot("hair"),
        Slot::Part("long_straight".into()),
        "{why:?}"
    );
    assert_eq!(*sel.slot("facial_hair"), Slot::Part("beard".into()));
    assert_eq!(*sel.slot("glasses"), Slot::Part("round".into()));
    assert_eq!(why.len(), 3);
    // short hair is the plain short part (even on dev, whose own short hair is curly); ben's
    // stubble is his own; no glasses on a head without them changes nothing
    let (sel, why) = select::choose_parts(&ben, &lib, &want("short", "stubble", false)).unwrap();
    assert_eq!(*sel.slot("hair"), Slot::Part("short".into()), "{why:?}");
    assert_eq!(*sel.slot("facial_hair"), Slot::Keep);
    assert_eq!(*sel.slot("glasses"), Slot::Keep);
    let (sel, _) =
        select::choose_parts(&head("dev"), &lib, &want("short", "beard", false)).unwrap();
    assert_eq!(*sel.slot("hair"), Slot::Part("short".into()));
    assert_eq!(*sel.slot("facial_hair"), Slot::Keep);
    let (sel, _) = select::choose_parts(&ben, &lib, &want("bald", "none", false)).unwrap();
    assert_eq!(*sel.slot("hair"), Slot::Part("bald".into()));
    assert_eq!(*sel.slot("facial_hair"), Slot::Remove);
    // a round face gets rectangular frames
    let mut w = want("short", "none", true);
    w.face_shape = Some(("round".into(), "test".into()));
    let (sel, _) = select::choose_parts(&ben, &lib, &w).unwrap();
    assert_eq!(*sel.slot("glasses"), Slot::Part("rectangular".into()));
    // a hair part by name wins over the length
    let mut w = want("long", "none", false);
    w.hair_style = Some(("spiky".into(), "--hair".into()));
    let (sel, _) = select::choose_parts(&ben, &lib, &w).unwrap();
    assert_eq!(*sel.slot("hair"), Slot::Part("spiky".into()));
    w.hair_style = Some(("mohawk".into(), "--hair".into()));
    let e = select::choose_parts(&ben, &lib, &w).unwrap_err();
    assert!(e.contains("mohawk") && e.contains("receding"), "{e}");
    // the head: a bearded or short-haired person is not drawn on a female head when geometry
    // is close, a long-haired clean-shaven one not on a male head
    let all = common::templates();
    let idx = |n: &str| all.iter().position(|t| t.name == n).unwrap();
    let ranking = vec![(idx("ava"), 0.58), (idx("ben"), 0.70), (idx("cleo"), 0.92)];
    let c = select::choose_head(&all, &ranking, &want("short", "beard", false)).unwrap();
    assert_eq!(all[c.index].name, "ben", "{:?}", c.reasons);
    let c = select::choose_head(&all, &ranking, &want("long", "none", false)).unwrap();
    assert_eq!(all[c.index].name, "ava", "{:?}", c.reasons);
    // geometry alone when the appearance gives no cue
    let c = select::choose_head(&all, &ranking, &Appearance::default()).unwrap();
    assert_eq!(all[c.index].name, "ava");
    // the sex a network read wins over the hair's cue: a woman with short hair on a female
    // head, a clean-shaven man with long hair on a male one
    let mut w = want("short", "none", false);
    w.sex = Some(("female".into(), "test".into()));
    let c = select::choose_head(&all, &ranking, &w).unwrap();
    assert_eq!(all[c.index].name, "ava", "{:?}", c.reasons);
    let mut w = want("long", "none", false);
    w.sex = Some(("male".into(), "test".into()));
    let c = select::choose_head(&all, &ranking, &w).unwrap();
    assert_eq!(all[c.index].name, "ben", "{:?}", c.reasons);
}

#[test]
fn the_library_refuses_a_part_in_the_wrong_folder() {
    let dir = std::env::temp_dir().join(format!("facetoon-parts-{}", std::process::id()));
    let src = compose::parts_root(&template::default_root()).join("glasses/round");
    let dst = dir.join("hair/round");
    std::fs::create_dir_all(&dst).unwrap();
    for f in ["template.ron", "template.svg"] {
        std::fs::copy(src.join(f), dst.join(f)).unwrap();
    }
    let e = Library::load(&dir).unwrap_err().to_string();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(e.contains("kind `glasses`") && e.contains("hair/"), "{e}");
    // a missing folder is an empty library
    assert!(Library::load(Path::new("/nonexistent/parts"))
        .unwrap()
        .parts
        .is_empty());
}
