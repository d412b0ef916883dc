//! Vector animation out: a sequence of [`Scene`]s as one self-contained animated SVG that
//! plays in a browser without script (SMIL).
//!
//! The frames are matched into tracks and layers exactly as for Lottie
//! ([`crate::lottie`]): one `<path>` per track, one `<g clip-path>` per clipped layer, each
//! distinct clip a `<clipPath>` whose path is animated too. A track's animation is
//! **discrete** (`calcMode="discrete"`, one value per run of identical frames, `keyTimes` at
//! `k/n`), so the browser shows exactly facetoon's frame `k` from `k/fps` to `(k+1)/fps`:
//! - static tracks are written once, with no animation;
//! - rigid tracks are written once and moved by `<animateTransform>` (translate, and rotate /
//!   scale only when they change);
//! - deforming tracks animate their path data (`<animate attributeName="d">`): every frame's
//!   own path, exact, whatever its number of vertices (discrete values need no common
//!   structure, unlike interpolated ones);
//! - tracks absent from some frames animate `visibility`, changing opacities and stroke widths
//!   are animated too.
//!
//! Why not one `<g>` per frame with discrete visibility: that repeats every static part in
//! every frame (a sketch frame is ≈100 kB of path data, most of it unchanged from frame to
//! frame), and it gives up the transform of rigid parts. Why not interpolated path data: it
//! needs the same command list in every frame (resampling, as Lottie does), which costs
//! fidelity for little gain at the frame rates facetoon renders.

use std::fmt::Write as _;

use kurbo::BezPath;

use crate::error::{Error, Result};
use crate::lottie::{
    consistent_contours, contours_d, track_geometry, Contour, Motion, Timeline, Track,
};
use crate::scene::{num, path_data, Cap, Color, FillRule, Join, Paint, Scene};

/// The frames as one animated SVG at `fps` frames per second, looping forever (see the
/// module documentation).
///
/// Errors: no frames, frames of different canvases, or `fps` not positive and finite.
pub fn to_animated_svg(frames: &[Scene], fps: f64) -> Result<String> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(Error::invalid(
            format!("an animated SVG needs a positive frame rate, got {fps}"),
            "give the `fps` setting a positive number",
        ));
    }
    let tl = Timeline::new(frames)?;
    Ok(write(&tl, fps))
}

/// Runs of equal values: `(first frame, value)` at each change (`None` values are skipped:
/// they do not matter).
fn runs<T: PartialEq + Clone>(values: &[Option<T>]) -> Vec<(usize, T)> {
    let mut out: Vec<(usize, T)> = Vec::new();
    for (f, v) in values.iter().enumerate() {
        if let Some(v) = v {
            if out.last().is_none_or(|(_, last)| last != v) {
                out.push((if out.is_empty() { 0 } else { f }, v.clone()));
            }
        }
    }
    out
}

/// A discrete `<animate>` (or `<animateTransform>` when `tag` says so) of `attr` over the
/// runs; nothing when there is at most one run.
fn animate(s: &mut String, n: usize, dur: &str, attr: &str, runs: &[(usize, String)], extra: &str) {
    if runs.len() < 2 {
        return;
    }
    let tag = if extra.contains("type=") {
        "animateTransform"
    } else {
        "animate"
    };
    let values: Vec<&str> = runs.iter().map(|(_, v)| v.as_str()).collect();
    let times: Vec<String> = runs
        .iter()
        .map(|(f, _)| {
            let t = *f as f64 / n as f64;
            let mut x = format!("{t:.6}");
            while x.ends_with('0') {
                x.pop();
            }
            if x.ends_with('.') {
                x.pop();
            }
            x
        })
        .collect();
    let _ = write!(
        s,
        "<{tag} attributeName=\"{attr}\"{extra} calcMode=\"discrete\" dur=\"{dur}\" repeatCount=\"indefinite\" values=\"{}\" keyTimes=\"{}\"/>",
        values.join(";"),
        times.join(";")
    );
}

fn d_of(p: &BezPath) -> String {
    path_data(p).unwrap_or_else(|| "M0 0".to_string())
}

/// Path data per frame (`None` where not needed) of contour groups.
fn group_d(groups: &[Vec<Option<Contour>>], n: usize) -> Vec<Option<String>> {
    (0..n)
        .map(|f| {
            let cs: Option<Vec<Contour>> = groups.iter().map(|g| g[f].clone()).collect();
            cs.filter(|c| !c.is_empty()).map(|c| contours_d(&c))
        })
        .collect()
}

fn paint_attrs(t: &Track, f0: usize) -> String {
    let rgb = |c: Color| Color { a: 255, ..c }.to_hex();
    let a = t.alpha[f0];
    let opacity = |what: &str| {
        if a >= 0.9995 {
            String::new()
        } else {
            format!(" {what}-opacity=\"{}\"", num(a))
        }
    };
    match &t.paint {
        Paint::Fill { color, rule } => {
            let mut s = format!(" fill=\"{}\"{}", rgb(*color), opacity("fill"));
            if *rule == FillRule::EvenOdd {
                s.push_str(" fill-rule=\"evenodd\"");
            }
            s
        }
        Paint::Stroke {
            color, cap, join, ..
        } => {
            let mut s = format!(
                " fill=\"none\" stroke=\"{}\"{} stroke-width=\"{}\"",
                rgb(*color),
                opacity("stroke"),
                num(t.width(f0))
            );
            s.push_str(match cap {
                Cap::Butt => "",
                Cap::Round => " stroke-linecap=\"round\"",
                Cap::Square => " stroke-linecap=\"square\"",
            });
            s.push_str(match join {
                Join::Miter => "",
                Join::Round => " stroke-linejoin=\"round\"",
                Join::Bevel => " stroke-linejoin=\"bevel\"",
            });
            s
        }
    }
}

fn track_svg(s: &mut String, t: &Track, n: usize, dur: &str) {
    let f0 = t.first();
    if t.items[f0].is_none() {
        return;
    }
    let d = group_d(&track_geometry(t), n);
    let base = d[f0].clone().unwrap_or_else(|| "M0 0".into());
    let shown: Vec<Option<String>> = (0..n)
        .map(|f| Some(if t.shown(f) { "visible" } else { "hidden" }.to_string()))
        .collect();
    let hidden_at_start = !t.shown(0);
    let _ = write!(s, "<path d=\"{base}\"{}", paint_attrs(t, f0));
    if hidden_at_start {
        s.push_str(" visibility=\"hidden\"");
    }
    s.push('>');
    let len = s.len();
    animate(s, n, dur, "visibility", &runs(&shown), "");
    match &t.motion {
        Motion::Static => {}
        Motion::Deforming => animate(s, n, dur, "d", &runs(&d), ""),
        Motion::Rigid(moves) => {
            let tr: Vec<Option<String>> = moves
                .iter()
                .map(|m| m.map(|(t, _)| format!("{},{}", num(t.x), num(t.y))))
                .collect();
            let rot: Vec<Option<String>> = moves
                .iter()
                .map(|m| m.map(|(_, z)| num(z.y.atan2(z.x).to_degrees())))
                .collect();
            let sc: Vec<Option<String>> = moves
                .iter()
                .map(|m| m.map(|(_, z)| num(z.hypot())))
                .collect();
            let (tr, rot, sc) = (runs(&tr), runs(&rot), runs(&sc));
            // The first frame is drawn in place: its transform is the identity, so a
            // transform that never changes needs no element.
            let start = s.len();
            animate(s, n, dur, "transform", &tr, " type=\"translate\"");
            if s.len() == start {
                // Only rotation or scale change: still start the chain with a translate.
                if rot.len() > 1 || sc.len() > 1 {
                    let one = vec![(0, tr.first().map_or("0,0".into(), |v| v.1.clone())); 2];
                    animate(s, n, dur, "transform", &one, " type=\"translate\"");
                }
            }
            animate(
                s,
                n,
                dur,
                "transform",
                &rot,
                " type=\"rotate\" additive=\"sum\"",
            );
            animate(
                s,
                n,
                dur,
                "transform",
                &sc,
                " type=\"scale\" additive=\"sum\"",
            );
        }
    }
    let attr = match t.paint {
        Paint::Fill { .. } => "fill-opacity",
        Paint::Stroke { .. } => "stroke-opacity",
    };
    let op: Vec<Option<String>> = (0..n)
        .map(|f| t.shown(f).then(|| num(t.alpha[f])))
        .collect();
    animate(s, n, dur, attr, &runs(&op), "");
    if matches!(t.paint, Paint::Stroke { .. }) {
        let w: Vec<Option<String>> = (0..n)
            .map(|f| t.shown(f).then(|| num(t.width(f))))
            .collect();
        animate(s, n, dur, "stroke-width", &runs(&w), "");
    }
    if s.len() == len {
        // No animation: a self-closing element.
        s.pop();
        s.push_str("/>\n");
    } else {
        s.push_str("</path>\n");
    }
}

fn write(tl: &Timeline, fps: f64) -> String {
    let n = tl.frames;
    let dur = format!("{}s", num_precise(n as f64 / fps));
    let (w, h) = (num(tl.width), num(tl.height));
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">"
    );
    if let Some(bg) = tl.background {
        let a = f64::from(bg.a) / 255.0;
        let op = if a >= 0.9995 {
            String::new()
        } else {
            format!(" fill-opacity=\"{}\"", num(a))
        };
        let _ = writeln!(
            s,
            "<rect width=\"{w}\" height=\"{h}\" fill=\"{}\"{op}/>",
            Color { a: 255, ..bg }.to_hex()
        );
    }
    for (li, l) in tl.layers.iter().enumerate() {
        if let Some(clip) = &l.clip {
            let paths: Vec<Option<&BezPath>> = clip.iter().map(Some).collect();
            let d = group_d(&consistent_contours(&paths), n);
            let d: Vec<Option<String>> = if d.iter().all(Option::is_some) {
                d
            } else {
                clip.iter().map(|c| Some(d_of(c))).collect()
            };
            let _ = write!(
                s,
                "<clipPath id=\"c{li}\"><path d=\"{}\">",
                d[0].clone().unwrap_or_default()
            );
            let len = s.len();
            animate(&mut s, n, &dur, "d", &runs(&d), "");
            if s.len() == len {
                s.pop();
                s.push_str("/>");
            } else {
                s.push_str("</path>");
            }
            let _ = writeln!(s, "</clipPath>\n<g clip-path=\"url(#c{li})\">");
        }
        for t in &l.tracks {
            track_svg(&mut s, t, n, &dur);
        }
        if l.clip.is_some() {
            s.push_str("</g>\n");
        }
    }
    s.push_str("</svg>\n");
    s
}

/// A duration with up to 6 decimals.
fn num_precise(v: f64) -> String {
    let mut x = format!("{v:.6}");
    while x.ends_with('0') {
        x.pop();
    }
    if x.ends_with('.') {
        x.pop();
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Item;
    use kurbo::Shape as _;

    #[test]
    fn static_parts_are_written_once_and_changes_are_discrete() {
        let frames: Vec<Scene> = (0..4)
            .map(|f| {
                let mut s = Scene::new(64.0, 64.0, Some(Color::WHITE));
                let fill = Paint::Fill {
                    color: Color::BLACK,
                    rule: FillRule::NonZero,
                };
                s.push(
                    kurbo::Rect::new(1.0, 1.0, 5.0, 5.0).to_path(0.1),
                    fill.clone(),
                    1.0,
                    0,
                );
                s.push(
                    kurbo::Rect::new(10.0 + f as f64, 10.0, 20.0 + f as f64, 20.0).to_path(0.1),
                    fill.clone(),
                    1.0,
                    1,
                );
                if f < 2 {
                    let mut tri = BezPath::new();
                    tri.move_to((30.0, 30.0));
                    tri.line_to((40.0 + f as f64 * 5.0, 30.0));
                    tri.line_to((30.0, 40.0));
                    tri.close_path();
                    s.items.push(Item {
                        path: tri,
                        paint: fill,
                        opacity: 0.5,
                        order: 2,
                        clip: None,
                    });
                }
                s
            })
            .collect();
        let svg = to_animated_svg(&frames, 2.0).unwrap();
        // Parses as XML, lasts 2 s, the static square once and not animated.
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let paths: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("path"))
            .collect();
        assert_eq!(paths.len(), 3);
        assert_eq!(paths[0].children().count(), 0);
        // The moving square: a translation by 1 per frame.
        let at = paths[1]
            .children()
            .find(|n| n.has_tag_name("animateTransform"))
            .unwrap();
        assert_eq!(at.attribute("values"), Some("0,0;1,0;2,0;3,0"));
        assert_eq!(at.attribute("keyTimes"), Some("0;0.25;0.5;0.75"));
        assert_eq!(at.attribute("dur"), Some("2s"));
        // The triangle deforms, then disappears at frame 2.
        let anims: Vec<_> = paths[2]
            .children()
            .filter(|n| n.has_tag_name("animate"))
            .collect();
        let vis = anims
            .iter()
            .find(|n| n.attribute("attributeName") == Some("visibility"))
            .unwrap();
        assert_eq!(vis.attribute("values"), Some("visible;hidden"));
        assert_eq!(vis.attribute("keyTimes"), Some("0;0.5"));
        let d = anims
            .iter()
            .find(|n| n.attribute("attributeName") == Some("d"))
            .unwrap();
        assert_eq!(d.attribute("values").unwrap().split(';').count(), 2);
        assert_eq!(paths[2].attribute("fill-opacity"), Some("0.5"));
    }
}
