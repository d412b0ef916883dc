//! Raster output: PNG, animated PNG (APNG), GIF and contact sheets over `tiny_skia::Pixmap`.
//!
//! Pixmaps hold **premultiplied** RGBA; every encoder demultiplies (`c = c_premul · 255 / a`,
//! rounded) so files carry straight alpha. Encoders return bytes; writing them (atomically) is
//! the caller's job (`io::write_atomic`).

use std::collections::HashMap;

use rayon::prelude::*;

use tiny_skia::{Pixmap, PixmapPaint, Transform};

use crate::error::{Error, Result};
use crate::scene::Color;

/// NeuQuant learns from about this many pixels per frame: every pixel of frames up to this
/// size (sampling factor 1, which measurably beats the usual 10), every k-th pixel of larger
/// ones, so the cost per frame stays bounded.
const GIF_QUANT_SAMPLES: usize = 100_000;
/// Alpha at or above which a GIF pixel is opaque (GIF has 1-bit transparency).
const GIF_ALPHA_THRESHOLD: u8 = 128;

/// Straight (non-premultiplied) RGBA bytes of `p`, row-major, 4 bytes per pixel.
pub fn demultiplied_rgba(p: &Pixmap) -> Vec<u8> {
    p.pixels()
        .iter()
        .flat_map(|c| {
            let c = c.demultiply();
            [c.red(), c.green(), c.blue(), c.alpha()]
        })
        .collect()
}

/// Encodes one pixmap as an 8-bit RGBA PNG (straight alpha).
pub fn encode_png(p: &Pixmap) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    let mut writer = png_encoder(&mut out, p.width(), p.height())
        .write_header()
        .map_err(png_err)?;
    writer
        .write_image_data(&demultiplied_rgba(p))
        .map_err(png_err)?;
    writer.finish().map_err(png_err)?;
    Ok(out)
}

/// Encodes `frames` (all the same size) as an APNG at `fps` frames per second, played `loops`
/// times (`0` = forever). Every frame replaces the previous one (blend `Source`, dispose
/// `None`); the first frame is also the default image seen by non-animating viewers. Frame
/// delays are the closest fraction `num/den` (both ≤ 65535) to `1/fps`.
///
/// Errors: no frames, mismatched sizes, `fps` not finite and positive, or an encoder failure.
pub fn encode_apng(frames: &[Pixmap], fps: f64, loops: u32) -> Result<Vec<u8>> {
    let (w, h) = check_frames(frames)?;
    check_fps(fps)?;
    let (num, den) = delay_fraction(fps);
    // Each frame is compressed on its own (in parallel: this is most of an animation's cost),
    // then its IDAT data is re-wrapped as the APNG frame's IDAT (frame 0) or fdAT chunks.
    let encoded: Vec<Vec<u8>> = frames.par_iter().map(encode_png).collect::<Result<_>>()?;
    let mut out = PNG_SIGNATURE.to_vec();
    let mut ihdr = Vec::with_capacity(13);
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 6, 0, 0, 0]); // 8-bit RGBA, deflate, adaptive filter, no interlace
    write_chunk(&mut out, b"IHDR", &ihdr);
    let mut actl = (frames.len() as u32).to_be_bytes().to_vec();
    actl.extend_from_slice(&loops.to_be_bytes());
    write_chunk(&mut out, b"acTL", &actl);
    let mut seq = 0u32;
    for (i, png) in encoded.iter().enumerate() {
        let mut fctl = Vec::with_capacity(26);
        for v in [seq, w, h, 0, 0] {
            fctl.extend_from_slice(&v.to_be_bytes());
        }
        fctl.extend_from_slice(&num.to_be_bytes());
        fctl.extend_from_slice(&den.to_be_bytes());
        fctl.extend_from_slice(&[0, 0]); // dispose: none; blend: source
        write_chunk(&mut out, b"fcTL", &fctl);
        seq += 1;
        for data in idat_chunks(png)? {
            if i == 0 {
                write_chunk(&mut out, b"IDAT", data);
            } else {
                let mut fdat = seq.to_be_bytes().to_vec();
                fdat.extend_from_slice(data);
                write_chunk(&mut out, b"fdAT", &fdat);
                seq += 1;
            }
        }
    }
    write_chunk(&mut out, b"IEND", &[]);
    Ok(out)
}

const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];

/// Appends one PNG chunk: length, type, data, CRC-32 of type and data.
fn write_chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    let mut crc = crc32fast::Hasher::new();
    crc.update(kind);
    crc.update(data);
    out.extend_from_slice(&crc.finalize().to_be_bytes());
}

/// The data of every IDAT chunk of a PNG we encoded, in order.
fn idat_chunks(png: &[u8]) -> Result<Vec<&[u8]>> {
    let bad = || Error::invalid("internal error: malformed PNG frame", "");
    let mut pos = PNG_SIGNATURE.len();
    let mut out = Vec::new();
    while pos + 12 <= png.len() {
        let len = u32::from_be_bytes(png[pos..pos + 4].try_into().map_err(|_| bad())?) as usize;
        let kind = &png[pos + 4..pos + 8];
        let data = png.get(pos + 8..pos + 8 + len).ok_or_else(bad)?;
        if kind == b"IDAT" {
            out.push(data);
        }
        pos += 12 + len;
    }
    if out.is_empty() {
        return Err(bad());
    }
    Ok(out)
}

/// Encodes `frames` (all the same size, at most 65535 × 65535) as an infinitely looping GIF.
///
/// GIF delays are whole centiseconds; frame `i` lasts `round(100 (i+1)/fps) − round(100 i/fps)`
/// so the average rate is `fps` (viewers often slow delays under 2 cs down to 10 cs, so
/// `fps ≤ 50` is advisable). Each frame gets its own palette: exact when it has at most 256
/// colours, otherwise NeuQuant (`color_quant`; frames are quantised in parallel with rayon,
/// learning from ≈100k pixels per frame), with the frame's most frequent colour (its
/// background, e.g. white) kept exact. Pixels with alpha < 128 become transparent (one
/// reserved index), the others opaque; frames are disposed to the background, so transparent
/// frames do not show their predecessors.
///
/// Errors: no frames, mismatched or too-large sizes, `fps` not finite and positive.
pub fn encode_gif(frames: &[Pixmap], fps: f64) -> Result<Vec<u8>> {
    let (w, h) = check_frames(frames)?;
    check_fps(fps)?;
    let (w16, h16) = match (u16::try_from(w), u16::try_from(h)) {
        (Ok(a), Ok(b)) => (a, b),
        _ => {
            return Err(Error::invalid(
                format!("a GIF is at most 65535 × 65535 pixels, the frames are {w} × {h}"),
                "render smaller frames or use APNG",
            ))
        }
    };
    let mut out = Vec::new();
    {
        let mut enc = gif::Encoder::new(&mut out, w16, h16, &[]).map_err(gif_err)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;
        // Quantise in parallel (the slow part), write in order.
        let quantised: Vec<gif::Frame<'static>> =
            frames.par_iter().map(|f| gif_frame(f, w16, h16)).collect();
        for (i, mut frame) in quantised.into_iter().enumerate() {
            frame.delay = gif_delay(i, fps);
            enc.write_frame(&frame).map_err(gif_err)?;
        }
        enc.into_inner().map_err(gif_err)?;
    }
    Ok(out)
}

/// A grid of `frames` (all the same size) in `columns` columns (rows as needed), each cell
/// separated from its neighbours and the border by `pad` pixels of `background`. Frames are
/// composited over the background (source-over). Sheet size:
/// `columns·w + (columns+1)·pad` × `rows·h + (rows+1)·pad`, with `columns` reduced to the frame
/// count when larger. Use [`pick_frames`] to show every k-th frame.
///
/// Errors: no frames, mismatched sizes, `columns = 0`, or a sheet too large to allocate.
pub fn contact_sheet(
    frames: &[Pixmap],
    columns: usize,
    pad: u32,
    background: Color,
) -> Result<Pixmap> {
    let (w, h) = check_frames(frames)?;
    if columns == 0 {
        return Err(Error::invalid(
            "a contact sheet needs at least one column",
            "pass columns ≥ 1",
        ));
    }
    let cols = columns.min(frames.len());
    let rows = frames.len().div_ceil(cols);
    let size = |n: usize, cell: u32| -> Option<u32> {
        let n = u32::try_from(n).ok()?;
        n.checked_mul(cell)?
            .checked_add(n.checked_add(1)?.checked_mul(pad)?)
    };
    let too_large = || {
        Error::invalid(
            format!("a contact sheet of {cols} × {rows} frames of {w} × {h} pixels is too large"),
            "use fewer frames (see pick_frames), fewer columns or smaller frames",
        )
    };
    let (sw, sh) = (
        size(cols, w).ok_or_else(too_large)?,
        size(rows, h).ok_or_else(too_large)?,
    );
    let mut sheet = Pixmap::new(sw, sh).ok_or_else(too_large)?;
    let bg = background;
    sheet.fill(tiny_skia::Color::from_rgba8(bg.r, bg.g, bg.b, bg.a));
    for (i, f) in frames.iter().enumerate() {
        let (c, r) = ((i % cols) as u32, (i / cols) as u32);
        let x = pad + c * (w + pad);
        let y = pad + r * (h + pad);
        sheet.draw_pixmap(
            x as i32,
            y as i32,
            f.as_ref(),
            &PixmapPaint::default(),
            Transform::identity(),
            None,
        );
    }
    Ok(sheet)
}

/// Indices of every k-th of `n` frames, `k = ⌈n / max⌉`, starting at 0: at most `max` indices,
/// all of `0..n` when `n ≤ max`, none when `n = 0` or `max = 0`.
pub fn pick_frames(n: usize, max: usize) -> Vec<usize> {
    if n == 0 || max == 0 {
        return Vec::new();
    }
    (0..n).step_by(n.div_ceil(max)).collect()
}

fn png_encoder(out: &mut Vec<u8>, w: u32, h: u32) -> png::Encoder<'static, &mut Vec<u8>> {
    let mut enc = png::Encoder::new(out, w, h);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc
}

fn png_err(e: png::EncodingError) -> Error {
    Error::invalid(format!("PNG encoding failed: {e}"), "")
}

fn gif_err(e: gif::EncodingError) -> Error {
    Error::invalid(format!("GIF encoding failed: {e}"), "")
}

/// The common frame size; errors for an empty list or mismatched sizes.
fn check_frames(frames: &[Pixmap]) -> Result<(u32, u32)> {
    let first = frames.first().ok_or_else(|| {
        Error::invalid("there are no frames to encode", "render at least one frame")
    })?;
    let (w, h) = (first.width(), first.height());
    if let Some(i) = frames
        .iter()
        .position(|f| (f.width(), f.height()) != (w, h))
    {
        return Err(Error::invalid(
            format!(
                "frame {i} is {} × {} pixels but frame 0 is {w} × {h}",
                frames[i].width(),
                frames[i].height()
            ),
            "render all frames at the same size",
        ));
    }
    Ok((w, h))
}

fn check_fps(fps: f64) -> Result<()> {
    if fps.is_finite() && fps > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(
            format!("the frame rate must be a positive number, got {fps}"),
            "use e.g. fps = 12 or 24",
        ))
    }
}

/// The fraction `num/den` (`1 ≤ num, den ≤ 65535`) closest to `1/fps` among the continued-
/// fraction convergents of `1/fps` (exact for rates such as 24, 12.5 or 29.97).
fn delay_fraction(fps: f64) -> (u16, u16) {
    const MAX: f64 = 65535.0;
    let x = 1.0 / fps;
    if x >= MAX {
        return (65535, 1);
    }
    if x <= 1.0 / MAX {
        return (1, 65535);
    }
    // Convergents h/k of x: h_n = a_n h_{n-1} + h_{n-2}, likewise k.
    let (mut h0, mut k0, mut h1, mut k1) = (0.0, 1.0, 1.0, 0.0);
    let mut best = (1.0, (1.0 / x).round().clamp(1.0, MAX));
    let mut r = x;
    for _ in 0..64 {
        let near = r.round();
        let exact = (r - near).abs() < 1e-9 * r.max(1.0);
        let a = if exact { near } else { r.floor() };
        let (h2, k2) = (a * h1 + h0, a * k1 + k0);
        if h2 > MAX || k2 > MAX {
            break;
        }
        if h2 >= 1.0 {
            best = (h2, k2);
        }
        if exact {
            break;
        }
        (h0, k0, h1, k1) = (h1, k1, h2, k2);
        r = 1.0 / (r - a);
    }
    (best.0 as u16, best.1 as u16)
}

/// Delay of frame `i` in centiseconds, with cumulative rounding (see [`encode_gif`]).
fn gif_delay(i: usize, fps: f64) -> u16 {
    let at = |k: usize| (100.0 * k as f64 / fps).round();
    (at(i + 1) - at(i)).clamp(0.0, 65535.0) as u16
}

/// One GIF frame: straight RGBA, thresholded alpha, per-frame palette.
fn gif_frame(p: &Pixmap, w: u16, h: u16) -> gif::Frame<'static> {
    let mut rgba = demultiplied_rgba(p);
    let mut any_transparent = false;
    for px in rgba.chunks_exact_mut(4) {
        if px[3] < GIF_ALPHA_THRESHOLD {
            px.copy_from_slice(&[0, 0, 0, 0]);
            any_transparent = true;
        } else {
            px[3] = 255;
        }
    }
    let max_colors = if any_transparent { 255 } else { 256 };
    let (palette, indices) =
        exact_palette(&rgba, max_colors).unwrap_or_else(|| quantise(&rgba, max_colors));
    let mut frame = gif::Frame {
        width: w,
        height: h,
        dispose: gif::DisposalMethod::Background,
        ..gif::Frame::default()
    };
    let mut pal = palette;
    let mut buffer = indices;
    if any_transparent {
        let t = (pal.len() / 3) as u8;
        pal.extend_from_slice(&[0, 0, 0]);
        for (b, px) in buffer.iter_mut().zip(rgba.chunks_exact(4)) {
            if px[3] == 0 {
                *b = t;
            }
        }
        frame.transparent = Some(t);
    }
    frame.palette = Some(pal);
    frame.buffer = buffer.into();
    frame
}

/// An exact RGB palette and indices when the opaque pixels use at most `max` colours.
fn exact_palette(rgba: &[u8], max: usize) -> Option<(Vec<u8>, Vec<u8>)> {
    let mut index: HashMap<[u8; 3], u8> = HashMap::new();
    let mut palette = Vec::new();
    let mut buffer = Vec::with_capacity(rgba.len() / 4);
    for px in rgba.chunks_exact(4) {
        if px[3] == 0 {
            buffer.push(0);
            continue;
        }
        let key = [px[0], px[1], px[2]];
        let next = index.len();
        let i = *index.entry(key).or_insert_with(|| {
            palette.extend_from_slice(&key);
            next.min(255) as u8
        });
        if index.len() > max {
            return None;
        }
        buffer.push(i);
    }
    if palette.is_empty() {
        palette.extend_from_slice(&[0, 0, 0]);
    }
    Some((palette, buffer))
}

/// NeuQuant palette of `max` colours over the opaque pixels, with the most frequent colour
/// kept exact; returns the RGB palette and per-pixel indices.
fn quantise(rgba: &[u8], max: usize) -> (Vec<u8>, Vec<u8>) {
    let opaque: Vec<u8> = rgba
        .chunks_exact(4)
        .filter(|p| p[3] != 0)
        .flatten()
        .copied()
        .collect();
    let speed = (opaque.len() / 4).div_ceil(GIF_QUANT_SAMPLES).clamp(1, 30) as i32;
    let nq = color_quant::NeuQuant::new(speed, max, &opaque);
    let mut palette = nq.color_map_rgb();
    if let Some(dominant) = most_frequent(&opaque) {
        let i = nq.index_of(&[dominant[0], dominant[1], dominant[2], 255]);
        palette[3 * i..3 * i + 3].copy_from_slice(&dominant);
    }
    let buffer = rgba
        .chunks_exact(4)
        .map(|p| if p[3] == 0 { 0 } else { nq.index_of(p) as u8 })
        .collect();
    (palette, buffer)
}

fn most_frequent(rgba: &[u8]) -> Option<[u8; 3]> {
    let mut counts: HashMap<[u8; 3], usize> = HashMap::new();
    for p in rgba.chunks_exact(4) {
        *counts.entry([p[0], p[1], p[2]]).or_default() += 1;
    }
    counts
        .into_iter()
        .max_by_key(|&(c, n)| (n, c))
        .map(|(c, _)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delay_fractions_are_exact_for_common_rates() {
        assert_eq!(delay_fraction(30.0), (1, 30));
        assert_eq!(delay_fraction(24.0), (1, 24));
        assert_eq!(delay_fraction(12.5), (2, 25));
        assert_eq!(delay_fraction(29.97), (100, 2997));
        assert_eq!(delay_fraction(0.5), (2, 1));
        assert_eq!(delay_fraction(1e-6), (65535, 1));
        assert_eq!(delay_fraction(1e6), (1, 65535));
        let (n, d) = delay_fraction(std::f64::consts::PI);
        assert!(
            (n as f64 / d as f64 - 1.0 / std::f64::consts::PI).abs() < 1e-7,
            "{n}/{d}"
        );
    }

    #[test]
    fn gif_delays_keep_the_average_rate() {
        let total: u32 = (0..30).map(|i| gif_delay(i, 30.0) as u32).sum();
        assert_eq!(total, 100);
        assert!((0..30).all(|i| (3..=4).contains(&gif_delay(i, 30.0))));
        assert_eq!(gif_delay(0, 10.0), 10);
    }
}
