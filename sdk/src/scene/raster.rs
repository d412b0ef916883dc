//! The scene's raster back end: `vello_cpu` (Linebender's sparse-strip CPU renderer) paints
//! the display list straight into tiny-skia's premultiplied RGBA8 pixmap.
//!
//! Why not tiny-skia's painter (kept as [`super::Scene::rasterize_reference`]): it runs its
//! raster pipeline once per run of equal coverage, so every anti-aliased edge pixel of a thin
//! line costs a pipeline call (`load_dst_tail`, `lowp::start`...), and the styles' scenes are
//! almost all edge. vello_cpu computes exact-area coverage per 4×4 tile and composites whole
//! strips with SIMD: 2–2.5× less CPU time on the styles' frames.
//!
//! vello_cpu's fixed-point tiling is meant for geometry near the canvas; a scene with any
//! item reaching farther than [`REACH`] outside it (only hostile input does) is painted by
//! the reference painter instead, which clips such paths safely.

use kurbo::{BezPath, PathEl};
use vello_cpu::color::{AlphaColor, Srgb};
use vello_cpu::peniko::Fill;

use super::{effective_alpha, el_finite, Cap, FillRule, Item, Join, Paint, Scene};

/// How far (device pixels) outside the canvas an item's control box may reach for vello_cpu
/// to paint the scene.
pub(crate) const REACH: f64 = 4096.0;

/// True when every item (and clip) with finite geometry lies within [`REACH`] of the
/// `pw × ph` canvas at `scale`, stroke widths included.
pub(crate) fn near_canvas(scene: &Scene, scale: f64, pw: u32, ph: u32) -> bool {
    let near = |path: &BezPath, pad: f64| {
        if !path.elements().iter().all(el_finite) {
            return true; // skipped when painting
        }
        let (lo_x, lo_y) = (-REACH - pad, -REACH - pad);
        let (hi_x, hi_y) = (f64::from(pw) + REACH + pad, f64::from(ph) + REACH + pad);
        let ok = |p: kurbo::Point| {
            let (x, y) = (p.x * scale, p.y * scale);
            x >= lo_x && x <= hi_x && y >= lo_y && y <= hi_y
        };
        path.elements().iter().all(|el| match *el {
            PathEl::MoveTo(p) | PathEl::LineTo(p) => ok(p),
            PathEl::QuadTo(a, p) => ok(a) && ok(p),
            PathEl::CurveTo(a, b, p) => ok(a) && ok(b) && ok(p),
            PathEl::ClosePath => true,
        })
    };
    scene.items.iter().all(|item| {
        // A stroke may reach its mitre length (limit 4 × half the width) beyond the path;
        // strokes wider than the reach itself take the reference painter.
        let pad = match &item.paint {
            Paint::Fill { .. } => 0.0,
            Paint::Stroke { width, .. } => {
                let w = width * scale;
                if w.is_finite() && w > REACH {
                    return false;
                }
                (2.0 * w).max(0.0)
            }
        };
        // `-pad` shrinks the allowed box for wide strokes.
        near(&item.path, -pad) && item.clip.as_ref().is_none_or(|c| near(c, 0.0))
    })
}

thread_local! {
    // One render context per thread, reset between frames: its tile and strip buffers are
    // reused instead of reallocated for every frame.
    static CONTEXT: std::cell::RefCell<Option<vello_cpu::RenderContext>> =
        const { std::cell::RefCell::new(None) };
}

/// Drops this thread's render context (after a panic left it in an unknown state).
pub(crate) fn discard_context() {
    CONTEXT.with(|c| {
        if let Ok(mut c) = c.try_borrow_mut() {
            *c = None;
        }
    });
}

/// Paints `scene` (background first, then the items in [`Scene::draw_order`]) into
/// `pixmap`, which is `pw × ph` (each ≤ [`super::MAX_RASTER_SIDE`] < 65,536).
pub(crate) fn paint(scene: &Scene, scale: f64, pixmap: &mut tiny_skia::Pixmap) {
    let (pw, ph) = (pixmap.width() as u16, pixmap.height() as u16);
    CONTEXT.with_borrow_mut(|slot| {
        let ctx = match slot {
            Some(c) if (c.width(), c.height()) == (pw, ph) => {
                c.reset();
                c
            }
            _ => slot.insert(vello_cpu::RenderContext::new(pw, ph)),
        };
        ctx.set_transform(kurbo::Affine::scale(scale));
        for i in scene.draw_order() {
            draw_item(ctx, &scene.items[i]);
        }
        ctx.flush();
        let clear = scene.background.map_or(AlphaColor::TRANSPARENT, |bg| {
            AlphaColor::<Srgb>::from_rgba8(bg.r, bg.g, bg.b, bg.a)
        });
        let settings = vello_cpu::RasterizerSettings {
            target_init: vello_cpu::TargetInit::Clear(clear),
            ..Default::default()
        };
        if let Some(target) = vello_cpu::PixmapMut::new(pw, ph, pixmap.data_mut()) {
            ctx.render_with(target, &mut vello_cpu::Resources::new(), settings);
        }
        // Nothing of this frame stays referenced (paths, paints) until the next one.
        ctx.reset();
    });
}

/// Adds one item (silently skips undrawable ones: non-finite geometry or width, zero alpha).
fn draw_item(ctx: &mut vello_cpu::RenderContext, item: &Item) {
    if !item.path.elements().iter().all(el_finite) {
        return;
    }
    let color = match &item.paint {
        Paint::Fill { color, .. } | Paint::Stroke { color, .. } => *color,
    };
    let alpha = effective_alpha(color, item.opacity);
    if alpha <= 0.0 {
        return;
    }
    if let Paint::Stroke { width, .. } = &item.paint {
        if !(width.is_finite() && *width > 0.0) {
            return;
        }
    }
    let clip = match &item.clip {
        Some(c) if !c.elements().iter().all(el_finite) => return, // a degenerate clip hides
        c => c.as_ref(),
    };
    ctx.set_paint(AlphaColor::<Srgb>::new([
        f32::from(color.r) / 255.0,
        f32::from(color.g) / 255.0,
        f32::from(color.b) / 255.0,
        alpha as f32,
    ]));
    if let Some(c) = clip {
        ctx.set_fill_rule(Fill::NonZero);
        ctx.push_clip_path(c);
    }
    match &item.paint {
        Paint::Fill { rule, .. } => {
            ctx.set_fill_rule(match rule {
                FillRule::NonZero => Fill::NonZero,
                FillRule::EvenOdd => Fill::EvenOdd,
            });
            ctx.fill_path(&item.path);
        }
        Paint::Stroke {
            width, cap, join, ..
        } => {
            let stroke = kurbo::Stroke::new(*width)
                .with_caps(match cap {
                    Cap::Butt => kurbo::Cap::Butt,
                    Cap::Round => kurbo::Cap::Round,
                    Cap::Square => kurbo::Cap::Square,
                })
                .with_join(match join {
                    Join::Miter => kurbo::Join::Miter,
                    Join::Round => kurbo::Join::Round,
                    Join::Bevel => kurbo::Join::Bevel,
                });
            ctx.set_stroke(stroke);
            ctx.stroke_path(&item.path);
        }
    }
    if clip.is_some() {
        ctx.pop_clip();
    }
}
