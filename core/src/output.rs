//! Raster output: PNG, animated PNG (APNG), GIF and contact sheets over `tiny_skia::Pixmap`.
//!
//! Pixmaps hold **premultiplied** RGBA; every encoder demultiplies (`c = c_premul · 255 / a`,
//! rounded) so files carry straight alpha. Encoders return bytes; writing them (atomically) is
//! the caller's job (`io::write_atomic`).

use std::collections::HashMap;
use std::path::{Path, PathBuf};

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
    let mut out = Vec::new();
    let mut enc = ApngWriter::new(&mut out, w, h, frames.len(), fps, loops)?;
    // Each frame is compressed on its own (in parallel: this is most of an animation's cost).
    let encoded: Vec<Vec<u8>> = frames.par_iter().map(encode_png).collect::<Result<_>>()?;
    for png in &encoded {
        enc.push_png(png)?;
    }
    enc.finish()?;
    Ok(out)
}

/// An APNG written frame by frame into `W` (memory stays one frame, whatever the length):
/// [`ApngWriter::new`] writes the header for a known frame count, [`ApngWriter::push`] (or
/// [`ApngWriter::push_png`] with a frame already encoded by [`encode_png`], e.g. in parallel)
/// adds frames, [`ApngWriter::finish`] checks the count and ends the file. Frames as in
/// [`encode_apng`].
pub struct ApngWriter<W: std::io::Write> {
    out: W,
    /// The output, for errors (see [`ApngWriter::named`]).
    path: Option<PathBuf>,
    size: (u32, u32),
    delay: (u16, u16),
    frames: usize,
    written: usize,
    seq: u32,
}

impl<W: std::io::Write> ApngWriter<W> {
    /// Starts an APNG of `frames` frames of `w × h` pixels.
    pub fn new(mut out: W, w: u32, h: u32, frames: usize, fps: f64, loops: u32) -> Result<Self> {
        check_fps(fps)?;
        let count = u32::try_from(frames)
            .ok()
            .filter(|&n| n > 0)
            .ok_or_else(|| {
                Error::invalid(
                    format!("an APNG of {frames} frames cannot be written"),
                    "render at least one frame",
                )
            })?;
        let mut head = PNG_SIGNATURE.to_vec();
        let mut ihdr = Vec::with_capacity(13);
        ihdr.extend_from_slice(&w.to_be_bytes());
        ihdr.extend_from_slice(&h.to_be_bytes());
        ihdr.extend_from_slice(&[8, 6, 0, 0, 0]); // 8-bit RGBA, deflate, adaptive filter, no interlace
        write_chunk(&mut head, b"IHDR", &ihdr);
        let mut actl = count.to_be_bytes().to_vec();
        actl.extend_from_slice(&loops.to_be_bytes());
        write_chunk(&mut head, b"acTL", &actl);
        out.write_all(&head).map_err(|e| write_err(None, e))?;
        Ok(ApngWriter {
            out,
            path: None,
            size: (w, h),
            delay: delay_fraction(fps),
            frames,
            written: 0,
            seq: 0,
        })
    }

    /// Names the output in write errors (a full disk then says which file it was writing).
    pub fn named(mut self, path: &Path) -> Self {
        self.path = Some(path.to_path_buf());
        self
    }

    /// Adds one frame.
    pub fn push(&mut self, frame: &Pixmap) -> Result<()> {
        if (frame.width(), frame.height()) != self.size {
            return Err(Error::invalid(
                format!(
                    "frame {} is {} × {} pixels but the animation is {} × {}",
                    self.written,
                    frame.width(),
                    frame.height(),
                    self.size.0,
                    self.size.1
                ),
                "render all frames at the same size",
            ));
        }
        self.push_png(&encode_png(frame)?)
    }

    /// Adds one frame given as a PNG made by [`encode_png`] (of the animation's size).
    pub fn push_png(&mut self, png: &[u8]) -> Result<()> {
        if self.written == self.frames {
            return Err(Error::invalid_no_hint("more frames than announced"));
        }
        let (w, h) = self.size;
        let mut buf = Vec::with_capacity(png.len() + 64);
        let mut fctl = Vec::with_capacity(26);
        for v in [self.seq, w, h, 0, 0] {
            fctl.extend_from_slice(&v.to_be_bytes());
        }
        fctl.extend_from_slice(&self.delay.0.to_be_bytes());
        fctl.extend_from_slice(&self.delay.1.to_be_bytes());
        fctl.extend_from_slice(&[0, 0]); // dispose: none; blend: source
        write_chunk(&mut buf, b"fcTL", &fctl);
        self.seq += 1;
        for data in idat_chunks(png)? {
            if self.written == 0 {
                write_chunk(&mut buf, b"IDAT", data);
            } else {
                let mut fdat = self.seq.to_be_bytes().to_vec();
                fdat.extend_from_slice(data);
                write_chunk(&mut buf, b"fdAT", &fdat);
                self.seq += 1;
            }
        }
        let path = self.path.as_deref();
        self.out.write_all(&buf).map_err(|e| write_err(path, e))?;
        self.written += 1;
        Ok(())
    }

    /// Ends the file (after exactly the announced number of frames) and returns the writer.
    pub fn finish(mut self) -> Result<W> {
        if self.written != self.frames {
            return Err(Error::invalid_no_hint(format!(
                "{} of {} frames were written",
                self.written, self.frames
            )));
        }
        let mut end = Vec::new();
        write_chunk(&mut end, b"IEND", &[]);
        let path = self.path.as_deref();
        self.out.write_all(&end).map_err(|e| write_err(path, e))?;
        self.out.flush().map_err(|e| write_err(path, e))?;
        Ok(self.out)
    }
}

fn write_err(path: Option<&Path>, e: std::io::Error) -> Error {
    match path {
        Some(p) => write_error(p, e),
        None => Error::invalid(
            format!("writing the animation failed: {e}"),
            "check the free disk space",
        ),
    }
}

/// A failed write of the output `path` as an error for people: a full disk or a file-size
/// limit says so in words (with the file), other failures are [`Error::io`].
pub fn write_error(path: &Path, e: std::io::Error) -> Error {
    // By kind, not raw errno: tempfile wraps the errors of its files (keeping the kind).
    use std::io::ErrorKind as K;
    match e.kind() {
        K::StorageFull | K::QuotaExceeded => Error::parse_hint(
            path,
            None,
            "cannot write the output: the disk is full",
            "free some space or write elsewhere, then run again (an older output at this path is unchanged)",
        ),
        K::FileTooLarge => Error::parse_hint(
            path,
            None,
            "cannot write the output: it is larger than the file-size limit (`ulimit -f`) or the disk is full",
            "raise the limit, free some space or write elsewhere, then run again (an older output at this path is unchanged)",
        ),
        _ => Error::io(path, e),
    }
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
    let bad = || Error::invalid_no_hint("internal error: malformed PNG frame");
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
    let mut out = Vec::new();
    let mut enc = GifWriter::new(&mut out, w, h, fps)?;
    // Quantise in parallel (the slow part), write in order.
    let quantised: Vec<gif::Frame<'static>> = frames
        .par_iter()
        .map(|f| gif_frame(f, w as u16, h as u16))
        .collect();
    for frame in quantised {
        enc.push_frame(frame)?;
    }
    enc.finish()?;
    Ok(out)
}

/// A GIF written frame by frame into `W` (memory stays one frame, whatever the length); frames
/// as in [`encode_gif`]. [`GifWriter::quantise`] makes a frame (in parallel if wanted),
/// [`GifWriter::push_frame`] writes it in order.
pub struct GifWriter<W: std::io::Write> {
    enc: gif::Encoder<W>,
    /// The output, for errors (see [`GifWriter::named`]).
    path: Option<PathBuf>,
    size: (u16, u16),
    fps: f64,
    written: usize,
}

impl<W: std::io::Write> GifWriter<W> {
    /// Starts an infinitely looping GIF of `w × h` pixels (at most 65535 × 65535).
    pub fn new(out: W, w: u32, h: u32, fps: f64) -> Result<Self> {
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
        let mut enc = gif::Encoder::new(out, w16, h16, &[]).map_err(gif_err)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;
        Ok(GifWriter {
            enc,
            path: None,
            size: (w16, h16),
            fps,
            written: 0,
        })
    }

    /// Names the output in write errors (a full disk then says which file it was writing).
    pub fn named(mut self, path: &Path) -> Self {
        self.path = Some(path.to_path_buf());
        self
    }

    /// The GIF frame of a pixmap of the animation's size (thread-safe: call it in parallel).
    pub fn quantise(&self, p: &Pixmap) -> Result<gif::Frame<'static>> {
        if (p.width(), p.height()) != (self.size.0 as u32, self.size.1 as u32) {
            return Err(Error::invalid(
                format!(
                    "a frame is {} × {} pixels but the animation is {} × {}",
                    p.width(),
                    p.height(),
                    self.size.0,
                    self.size.1
                ),
                "render all frames at the same size",
            ));
        }
        Ok(gif_frame(p, self.size.0, self.size.1))
    }

    /// Writes the next frame (from [`GifWriter::quantise`]).
    pub fn push_frame(&mut self, mut frame: gif::Frame<'static>) -> Result<()> {
        frame.delay = gif_delay(self.written, self.fps);
        let path = self.path.as_deref();
        self.enc
            .write_frame(&frame)
            .map_err(|e| gif_write_err(path, e))?;
        self.written += 1;
        Ok(())
    }

    /// Ends the file and returns the writer.
    pub fn finish(self) -> Result<W> {
        if self.written == 0 {
            return Err(Error::invalid(
                "there are no frames to encode",
                "render at least one frame",
            ));
        }
        let path = self.path.clone();
        self.enc
            .into_inner()
            .map_err(|e| gif_write_err(path.as_deref(), e))
    }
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

/// Indices of the frames an animation's contact sheet shows: all `n` when `n ≤ columns`, else
/// as many as fill whole rows of `columns` (at most `max`, at least one row), spread evenly
/// from the first frame to the last, so no cell of the sheet stays empty.
pub fn sheet_frames(n: usize, columns: usize, max: usize) -> Vec<usize> {
    if n == 0 || columns == 0 {
        return Vec::new();
    }
    if n <= columns {
        return (0..n).collect();
    }
    let k = (max.min(n) / columns).max(1) * columns;
    if k == 1 {
        return vec![0];
    }
    (0..k).map(|i| i * (n - 1) / (k - 1)).collect()
}

/// 3 × 5 pixel digits, one row per byte (bit 2 = left column).
const DIGITS: [[u8; 5]; 10] = [
    [0b111, 0b101, 0b101, 0b101, 0b111],
    [0b010, 0b110, 0b010, 0b010, 0b111],
    [0b111, 0b001, 0b111, 0b100, 0b111],
    [0b111, 0b001, 0b111, 0b001, 0b111],
    [0b101, 0b101, 0b111, 0b001, 0b001],
    [0b111, 0b100, 0b111, 0b001, 0b111],
    [0b111, 0b100, 0b111, 0b101, 0b111],
    [0b111, 0b001, 0b010, 0b010, 0b010],
    [0b111, 0b101, 0b111, 0b101, 0b111],
    [0b111, 0b101, 0b111, 0b001, 0b111],
];

/// Writes the frame number `n` in the top-left corner of `px`: black digits (a pixel font,
/// `max(1, side / 64)` pixels per font pixel) on a white box.
pub fn number_frame(px: &mut Pixmap, n: usize) {
    let text = n.to_string();
    let s = (px.width().min(px.height()) / 64).max(1) as f32;
    let mut paint = tiny_skia::Paint::default();
    paint.set_color_rgba8(255, 255, 255, 255);
    let (bw, bh) = (text.len() as f32 * 4.0 * s + s, 7.0 * s);
    if let Some(r) = tiny_skia::Rect::from_xywh(0.0, 0.0, bw, bh) {
        px.fill_rect(r, &paint, Transform::identity(), None);
    }
    paint.set_color_rgba8(0, 0, 0, 255);
    for (i, d) in text.bytes().enumerate() {
        let glyph = DIGITS[usize::from(d - b'0')];
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..3 {
                if bits & (0b100 >> col) != 0 {
                    let x = s + (i as f32 * 4.0 + col as f32) * s;
                    let y = s + row as f32 * s;
                    if let Some(r) = tiny_skia::Rect::from_xywh(x, y, s, s) {
                        px.fill_rect(r, &paint, Transform::identity(), None);
                    }
                }
            }
        }
    }
}

fn png_encoder(out: &mut Vec<u8>, w: u32, h: u32) -> png::Encoder<'static, &mut Vec<u8>> {
    let mut enc = png::Encoder::new(out, w, h);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc
}

fn png_err(e: png::EncodingError) -> Error {
    Error::invalid_no_hint(format!("PNG encoding failed: {e}"))
}

fn gif_err(e: gif::EncodingError) -> Error {
    Error::invalid_no_hint(format!("GIF encoding failed: {e}"))
}

fn gif_write_err(path: Option<&Path>, e: gif::EncodingError) -> Error {
    match e {
        gif::EncodingError::Io(e) => write_err(path, e),
        e => gif_err(e),
    }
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

// ---------------------------------------------------------------------------------------------
// Writing outputs: resolved targets, staging, all-or-nothing commits.

/// Where an output really goes. A symlink at `path` is followed (the file it points to is
/// replaced, the link stays); a path that exists and is not what the output needs — a device,
/// FIFO or socket, a folder where a file goes or a file where a folder goes — is refused with
/// an error naming it, never replaced. `dir` is true for a frame-folder output.
pub fn resolve_output(path: &Path, dir: bool) -> Result<PathBuf> {
    let meta = match std::fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(path.to_path_buf()),
        Err(e) => return Err(Error::io(path, e)),
    };
    let real = if meta.file_type().is_symlink() {
        match std::fs::canonicalize(path) {
            Ok(p) => p,
            // A dangling link: write where it points.
            Err(_) => {
                let target = std::fs::read_link(path).map_err(|e| Error::io(path, e))?;
                match path.parent() {
                    Some(parent) if target.is_relative() => parent.join(target),
                    _ => target,
                }
            }
        }
    } else {
        path.to_path_buf()
    };
    match std::fs::metadata(&real) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(real),
        Err(e) => Err(Error::io(path, e)),
        Ok(m) if dir && m.is_dir() => Ok(real),
        Ok(m) if !dir && m.is_file() => Ok(real),
        Ok(m) => {
            let ft = m.file_type();
            let what = if ft.is_dir() {
                "a folder"
            } else if ft.is_file() {
                "a file"
            } else {
                "a special file (a device, FIFO or socket)"
            };
            let (message, hint) = if dir {
                (
                    format!("the output folder is {what}"),
                    "give the path of a new or existing folder, ending in /",
                )
            } else {
                (
                    format!("the output is {what}, which facetoon does not replace"),
                    "give the path of a new or regular file",
                )
            };
            Err(Error::parse_hint(path, None, message, hint))
        }
    }
}

/// True for the names facetoon gives frames in a frame folder (`frame_0007.png`, `.svg`).
pub fn is_frame_name(name: &str) -> bool {
    let Some(rest) = name.strip_prefix("frame_") else {
        return false;
    };
    let Some((num, ext)) = rest.split_once('.') else {
        return false;
    };
    !num.is_empty() && num.bytes().all(|b| b.is_ascii_digit()) && matches!(ext, "png" | "svg")
}

/// Checks that an existing frame folder holds nothing but frames (a frame folder is replaced
/// as a whole, so the frames of an older, longer run never stay beside the new ones — and a
/// folder with anything else in it is refused rather than emptied).
pub fn check_frame_dir(dir: &Path) -> Result<()> {
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(Error::io(dir, e)),
    };
    for entry in entries {
        let entry = entry.map_err(|e| Error::io(dir, e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let regular = entry.file_type().is_ok_and(|t| t.is_file());
        if !(regular && is_frame_name(&name)) {
            return Err(Error::parse_hint(
                dir,
                None,
                format!("the output folder holds `{name}`, which is not a frame of facetoon"),
                "facetoon replaces the whole frame folder: give a new or empty folder, or one holding only frame_NNNN.png/.svg files",
            ));
        }
    }
    Ok(())
}

/// The folder a staged file or folder for `dest` is created in (the same file system, so the
/// final rename is atomic).
fn parent_of(dest: &Path) -> &Path {
    match dest.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// The prefix of every temporary file and folder facetoon makes beside an output.
const TEMP_PREFIX: &str = ".tmp-facetoon-";

/// The prefix of this process's temporaries: `.tmp-facetoon-<pid>-` (the pid lets a later run
/// tell the leftovers of a killed run from those of a run still going).
fn own_prefix() -> String {
    format!("{TEMP_PREFIX}{}-", std::process::id())
}

/// A new temporary file beside `dest` (see [`Staged`]). A missing output folder is created;
/// errors name `dest`, never the temporary file. Stale temporaries of killed runs beside
/// `dest` are cleaned first (see [`clean_stale_temporaries`]).
pub fn temp_file_for(dest: &Path) -> Result<tempfile::NamedTempFile> {
    let parent = parent_of(dest);
    std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
    clean_stale_temporaries(parent);
    tempfile::Builder::new()
        .prefix(&own_prefix())
        .tempfile_in(parent)
        .map_err(|e| Error::io(dest, std::io::Error::from(e.kind())))
}

/// A new temporary folder beside `dest` (see [`Staged`]). Stale temporaries of killed runs
/// beside `dest` are cleaned first (see [`clean_stale_temporaries`]).
pub fn temp_dir_for(dest: &Path) -> Result<tempfile::TempDir> {
    let parent = parent_of(dest);
    std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
    clean_stale_temporaries(parent);
    tempfile::Builder::new()
        .prefix(&own_prefix())
        .tempdir_in(parent)
        .map_err(|e| Error::io(dest, std::io::Error::from(e.kind())))
}

/// What a name in an output folder says about a temporary of facetoon: the owning process,
/// and for a backup of an old output (`.tmp-facetoon-old-<pid>-<n>-<name>`) the output's name.
fn temporary_owner(name: &str) -> Option<(u32, Option<&str>)> {
    let rest = name.strip_prefix(TEMP_PREFIX)?;
    let (rest, backup) = match rest.strip_prefix("old-") {
        Some(r) => (r, true),
        None => (rest, false),
    };
    let (pid, rest) = rest.split_once('-')?;
    let pid: u32 = pid.parse().ok().filter(|&p| p > 0)?;
    if !backup {
        return Some((pid, None));
    }
    let (n, output) = rest.split_once('-')?;
    (n.parse::<u64>().is_ok() && !output.is_empty()).then_some((pid, Some(output)))
}

/// True when process `pid` exists on this machine (a pid reused by another process counts
/// as alive: its temporaries are left alone, which is safe).
#[cfg(unix)]
fn process_alive(pid: u32) -> bool {
    let Ok(pid) = libc::pid_t::try_from(pid) else {
        return true;
    };
    // SAFETY: kill with signal 0 sends nothing; it only checks that the process exists.
    let r = unsafe { libc::kill(pid, 0) };
    r == 0 || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
}

#[cfg(not(unix))]
fn process_alive(_pid: u32) -> bool {
    true
}

/// Removes, in `dir`, the temporaries left by facetoon runs that were killed (SIGKILL, power
/// loss) before they could clean up: hidden `.tmp-facetoon-<pid>-…` files and folders whose
/// process no longer exists. A backup of an old output whose run died between moving it away
/// and moving the new one in is put back when nothing took its place, so the old output
/// survives the kill. Temporaries of live runs (and names without a pid) are never touched.
/// Errors are ignored: cleaning is best effort and never stops a run.
pub fn clean_stale_temporaries(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(name) = name.to_str() else { continue };
        let Some((pid, backup_of)) = temporary_owner(name) else {
            continue;
        };
        if pid == std::process::id() || process_alive(pid) {
            continue;
        }
        let path = entry.path();
        if let Some(output) = backup_of {
            let dest = dir.join(output);
            if std::fs::symlink_metadata(&dest).is_err() && std::fs::rename(&path, &dest).is_ok() {
                continue;
            }
        }
        let is_dir = entry.file_type().is_ok_and(|t| t.is_dir());
        let _ = if is_dir {
            std::fs::remove_dir_all(&path)
        } else {
            std::fs::remove_file(&path)
        };
    }
}

enum Item {
    File(tempfile::NamedTempFile, PathBuf),
    Dir(tempfile::TempDir, PathBuf),
}

/// What a committed item needs to be undone or finished.
enum Done {
    File {
        dest: PathBuf,
        backup: Option<PathBuf>,
    },
    Dir {
        dest: PathBuf,
        backup: Option<PathBuf>,
    },
}

/// The outputs of one command, written to temporary files and folders beside their targets and
/// moved into place together by [`Staged::commit`]: either every output is replaced or, when
/// one fails, the ones already moved are put back — a failed command leaves the old outputs
/// (or nothing), never a mix. Dropping a `Staged` without committing removes the temporaries.
#[derive(Default)]
pub struct Staged {
    items: Vec<Item>,
}

impl Staged {
    /// Nothing staged yet.
    pub fn new() -> Staged {
        Staged::default()
    }

    /// Stages `bytes` for the file `dest` (already resolved with [`resolve_output`]).
    pub fn bytes(&mut self, dest: &Path, bytes: &[u8]) -> Result<()> {
        let mut tmp = temp_file_for(dest)?;
        std::io::Write::write_all(&mut tmp, bytes).map_err(|e| write_error(dest, e))?;
        self.file(tmp, dest);
        Ok(())
    }

    /// Stages a temporary file (from [`temp_file_for`], fully written) for `dest`.
    pub fn file(&mut self, tmp: tempfile::NamedTempFile, dest: &Path) {
        self.items.push(Item::File(tmp, dest.to_path_buf()));
    }

    /// Stages a temporary folder (from [`temp_dir_for`], fully written) for the folder `dest`.
    pub fn dir(&mut self, tmp: tempfile::TempDir, dest: &Path) {
        self.items.push(Item::Dir(tmp, dest.to_path_buf()));
    }

    /// Moves every staged output into place, all or nothing (see [`Staged`]).
    pub fn commit(self) -> Result<()> {
        let mut done = Vec::new();
        for item in self.items {
            match place(item) {
                Ok(d) => done.push(d),
                Err(e) => {
                    for d in done.into_iter().rev() {
                        undo(d);
                    }
                    return Err(e);
                }
            }
        }
        for d in done {
            match d {
                Done::File {
                    backup: Some(b), ..
                } => {
                    let _ = std::fs::remove_file(b);
                }
                Done::Dir {
                    backup: Some(b), ..
                } => {
                    let _ = std::fs::remove_dir_all(b);
                }
                _ => {}
            }
        }
        Ok(())
    }
}

/// A free name beside `dest` for keeping its old version until the commit is complete.
fn backup_name(dest: &Path) -> PathBuf {
    static N: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let name = dest.file_name().unwrap_or_default().to_string_lossy();
    parent_of(dest).join(format!(
        "{TEMP_PREFIX}old-{}-{n}-{name}",
        std::process::id()
    ))
}

fn place(item: Item) -> Result<Done> {
    match item {
        Item::File(tmp, dest) => {
            tmp.as_file()
                .sync_all()
                .map_err(|e| write_error(&dest, e))?;
            set_output_permissions(tmp.as_file(), &dest).map_err(|e| Error::io(&dest, e))?;
            // Keep the old file (a second name for it) so a later failure can put it back;
            // the rename below replaces `dest` atomically.
            let backup = if dest.is_file() {
                let b = backup_name(&dest);
                match std::fs::hard_link(&dest, &b) {
                    Ok(()) => Some(b),
                    Err(_) => std::fs::copy(&dest, &b).ok().map(|_| b),
                }
            } else {
                None
            };
            match tmp.persist(&dest) {
                Ok(_) => Ok(Done::File { dest, backup }),
                Err(e) => {
                    if let Some(b) = backup {
                        let _ = std::fs::remove_file(b);
                    }
                    Err(Error::io(&dest, e.error))
                }
            }
        }
        Item::Dir(tmp, dest) => {
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                let _ =
                    std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(0o755));
            }
            let backup = if dest.exists() {
                let b = backup_name(&dest);
                std::fs::rename(&dest, &b).map_err(|e| Error::io(&dest, e))?;
                Some(b)
            } else {
                None
            };
            let path = tmp.keep();
            match std::fs::rename(&path, &dest) {
                Ok(()) => Ok(Done::Dir { dest, backup }),
                Err(e) => {
                    let _ = std::fs::remove_dir_all(&path);
                    if let Some(b) = backup {
                        let _ = std::fs::rename(b, &dest);
                    }
                    Err(Error::io(&dest, e))
                }
            }
        }
    }
}

fn undo(d: Done) {
    match d {
        Done::File { dest, backup } => match backup {
            Some(b) => {
                let _ = std::fs::rename(b, &dest);
            }
            None => {
                let _ = std::fs::remove_file(&dest);
            }
        },
        Done::Dir { dest, backup } => {
            let _ = std::fs::remove_dir_all(&dest);
            if let Some(b) = backup {
                let _ = std::fs::rename(b, &dest);
            }
        }
    }
}

/// The new file gets the old file's permissions, or `0644` for a new file (tempfile's private
/// `0600` would make shared outputs unreadable).
#[cfg(unix)]
pub(crate) fn set_output_permissions(file: &std::fs::File, path: &Path) -> std::io::Result<()> {
    use std::os::unix::fs::PermissionsExt;
    let mode = std::fs::metadata(path)
        .map(|m| m.permissions().mode())
        .unwrap_or(0o644);
    file.set_permissions(std::fs::Permissions::from_mode(mode))
}

#[cfg(not(unix))]
pub(crate) fn set_output_permissions(_file: &std::fs::File, _path: &Path) -> std::io::Result<()> {
    Ok(())
}

#[cfg(test)]
mod sheet_tests {
    use super::*;

    #[test]
    fn sheet_frames_fill_whole_rows_from_first_to_last() {
        for n in 1..200 {
            let v = sheet_frames(n, 6, 12);
            if n <= 6 {
                assert_eq!(v, (0..n).collect::<Vec<_>>());
                continue;
            }
            assert!(v.len().is_multiple_of(6) && v.len() <= 12, "{n}: {v:?}");
            assert_eq!((v[0], *v.last().unwrap()), (0, n - 1), "{n}");
            assert!(v.windows(2).all(|w| w[0] < w[1]), "{n}: {v:?}");
        }
        assert_eq!(sheet_frames(0, 6, 12), Vec::<usize>::new());
        assert_eq!(sheet_frames(40, 6, 12).len(), 12);
    }

    fn dark(px: &Pixmap) -> usize {
        px.data().chunks_exact(4).filter(|p| p[0] < 128).count()
    }

    #[test]
    fn frame_numbers_are_drawn_digit_by_digit() {
        // Digit pixels of the font: 1 → 8, 8 → 13, 0 → 12; one font pixel per pixel at 64 px.
        let blank = || {
            let mut p = Pixmap::new(64, 64).unwrap();
            p.fill(tiny_skia::Color::from_rgba8(128, 128, 128, 255));
            p
        };
        for (n, pixels) in [(1, 8), (8, 13), (10, 20), (88, 26)] {
            let mut p = blank();
            number_frame(&mut p, n);
            assert_eq!(dark(&p), pixels, "{n}");
            // Only the label's corner changed.
            let width = n.to_string().len() * 4 + 1;
            for (i, q) in p.data().chunks_exact(4).enumerate() {
                let (x, y) = (i % 64, i / 64);
                if x >= width || y >= 7 {
                    assert_eq!(q, [128, 128, 128, 255], "({x}, {y})");
                }
            }
        }
        // Larger frames get larger digits.
        let mut big = Pixmap::new(256, 256).unwrap();
        big.fill(tiny_skia::Color::from_rgba8(128, 128, 128, 255));
        number_frame(&mut big, 8);
        assert_eq!(dark(&big), 13 * 16);
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_failed_commit_puts_every_output_back() {
        let d = tempfile::tempdir().unwrap();
        let a = d.path().join("a.png");
        std::fs::write(&a, b"old a").unwrap();
        let frames = d.path().join("frames");
        std::fs::create_dir(&frames).unwrap();
        std::fs::write(frames.join("frame_0000.png"), b"old frame").unwrap();
        // The third output cannot be placed: a file cannot replace a non-empty folder.
        let blocker = d.path().join("blocker");
        std::fs::create_dir(&blocker).unwrap();
        std::fs::write(blocker.join("x"), b"x").unwrap();
        let mut st = Staged::new();
        st.bytes(&a, b"new a").unwrap();
        let tmp = temp_dir_for(&frames).unwrap();
        std::fs::write(tmp.path().join("frame_0000.png"), b"new frame").unwrap();
        st.dir(tmp, &frames);
        st.bytes(&blocker, b"new").unwrap();
        assert!(st.commit().is_err());
        assert_eq!(std::fs::read(&a).unwrap(), b"old a");
        assert_eq!(
            std::fs::read(frames.join("frame_0000.png")).unwrap(),
            b"old frame"
        );
        // Nothing temporary is left behind.
        let mut names: Vec<String> = std::fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, ["a.png", "blocker", "frames"]);
        // And a commit that works replaces all of them.
        let mut st = Staged::new();
        st.bytes(&a, b"new a").unwrap();
        let tmp = temp_dir_for(&frames).unwrap();
        std::fs::write(tmp.path().join("frame_0000.png"), b"new frame").unwrap();
        st.dir(tmp, &frames);
        st.commit().unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), b"new a");
        assert_eq!(
            std::fs::read(frames.join("frame_0000.png")).unwrap(),
            b"new frame"
        );
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 3);
    }

    #[test]
    fn temporaries_name_their_owner() {
        assert_eq!(
            temporary_owner(".tmp-facetoon-123-abcDEF"),
            Some((123, None))
        );
        assert_eq!(
            temporary_owner(".tmp-facetoon-old-77-3-anim.gif"),
            Some((77, Some("anim.gif")))
        );
        assert_eq!(
            temporary_owner(".tmp-facetoon-old-77-3-a-b.gif"),
            Some((77, Some("a-b.gif")))
        );
        for other in [
            ".tmp-facetoon-abcdef",
            "anim.gif",
            ".tmp-facetoon-old-x-1-a",
            ".tmp-facetoon-0-x",
        ] {
            assert_eq!(temporary_owner(other), None, "{other}");
        }
    }

    #[test]
    fn stale_temporaries_of_dead_runs_are_cleaned_live_ones_kept() {
        let d = tempfile::tempdir().unwrap();
        // A child that has exited (and been reaped) has a pid no process holds.
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let dead = child.id();
        child.wait().unwrap();
        let live = std::process::id(); // this process: its own temporaries stay
        let p = |n: String| d.path().join(n);
        std::fs::write(p(format!(".tmp-facetoon-{dead}-aaaa")), b"half").unwrap();
        std::fs::create_dir(p(format!(".tmp-facetoon-{dead}-bbbb"))).unwrap();
        std::fs::write(p(format!(".tmp-facetoon-{dead}-bbbb/frame_0000.png")), b"x").unwrap();
        std::fs::write(p(format!(".tmp-facetoon-old-{dead}-0-gone.gif")), b"old").unwrap();
        std::fs::write(p(format!(".tmp-facetoon-old-{dead}-1-kept.gif")), b"older").unwrap();
        std::fs::write(p("kept.gif".into()), b"new").unwrap();
        std::fs::write(p(format!(".tmp-facetoon-{live}-cccc")), b"mine").unwrap();
        std::fs::write(p(".tmp-facetoon-nopid".into()), b"?").unwrap();
        clean_stale_temporaries(d.path());
        let mut names: Vec<String> = std::fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        let mut want = vec![
            format!(".tmp-facetoon-{live}-cccc"),
            ".tmp-facetoon-nopid".to_string(),
            "gone.gif".to_string(),
            "kept.gif".to_string(),
        ];
        want.sort();
        assert_eq!(names, want);
        // The backup of a killed run's old output came back; an output in place was kept.
        assert_eq!(std::fs::read(p("gone.gif".into())).unwrap(), b"old");
        assert_eq!(std::fs::read(p("kept.gif".into())).unwrap(), b"new");
    }

    #[test]
    fn frame_names_are_recognised() {
        assert!(is_frame_name("frame_0001.png") && is_frame_name("frame_12345.svg"));
        assert!(
            !is_frame_name("frame_.png")
                && !is_frame_name("frame_1.txt")
                && !is_frame_name("notes.txt")
        );
    }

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
