//! Round-trip tests of `facetoon_core::output`: decode what we encode.

use facetoon_core::output::{contact_sheet, encode_apng, encode_gif, encode_png, pick_frames};
use facetoon_core::scene::Color;
use facetoon_core::Error;
use tiny_skia::{ColorU8, FillRule, Paint, PathBuilder, Pixmap, Transform};

/// A pixmap whose pixel (x, y) has the straight colour `f(x, y)`.
fn pixmap(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) -> Pixmap {
    let mut p = Pixmap::new(w, h).unwrap();
    for (i, px) in p.pixels_mut().iter_mut().enumerate() {
        let [r, g, b, a] = f(i as u32 % w, i as u32 / w);
        *px = ColorU8::from_rgba(r, g, b, a).premultiply();
    }
    p
}

fn solid(w: u32, h: u32, c: [u8; 4]) -> Pixmap {
    pixmap(w, h, |_, _| c)
}

/// A white (or transparent) frame with a black disc at `cx`.
fn disc(w: u32, h: u32, cx: f32, white: bool) -> Pixmap {
    let mut p = Pixmap::new(w, h).unwrap();
    if white {
        p.fill(tiny_skia::Color::WHITE);
    }
    let circle = PathBuilder::from_circle(cx, h as f32 / 2.0, h as f32 / 4.0).unwrap();
    let mut paint = Paint::default();
    paint.set_color_rgba8(0, 0, 0, 255);
    p.fill_path(
        &circle,
        &paint,
        FillRule::Winding,
        Transform::identity(),
        None,
    );
    p
}

fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgba, png::BitDepth::Eight)
    );
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

#[test]
fn png_round_trip_keeps_straight_colours() {
    let f = |x: u32, y: u32| {
        [
            (x * 37 % 256) as u8,
            (y * 53 % 256) as u8,
            ((x + y) * 11 % 256) as u8,
            [255, 200, 128, 40, 0][(x as usize) % 5],
        ]
    };
    let p = pixmap(23, 17, f);
    let (w, h, data) = decode_png(&encode_png(&p).unwrap());
    assert_eq!((w, h), (23, 17));
    for (i, px) in data.chunks_exact(4).enumerate() {
        let want = f(i as u32 % w, i as u32 / w);
        assert_eq!(px[3], want[3], "alpha survives exactly");
        if want[3] == 255 {
            assert_eq!(px, want, "opaque pixels survive exactly");
        } else if want[3] > 0 {
            // Premultiplication quantises a channel to steps of 255/a.
            let tol = (255.0 / want[3] as f64 / 2.0).ceil() as i32 + 1;
            for c in 0..3 {
                assert!(
                    (px[c] as i32 - want[c] as i32).abs() <= tol,
                    "pixel {i}: {px:?} vs {want:?}"
                );
            }
        }
    }
}

#[test]
fn apng_has_all_frames_delays_and_loops() {
    let colours = [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 128],
        [10, 20, 30, 255],
        [0, 0, 0, 0],
    ];
    let frames: Vec<Pixmap> = colours.iter().map(|&c| solid(20, 10, c)).collect();
    let bytes = encode_apng(&frames, 12.5, 3).unwrap();
    let mut reader = png::Decoder::new(std::io::Cursor::new(&bytes[..]))
        .read_info()
        .unwrap();
    let actl = reader.info().animation_control.unwrap();
    assert_eq!((actl.num_frames, actl.num_plays), (5, 3));
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    for want in &colours {
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (20, 10));
        let fc = reader.info().frame_control.unwrap();
        assert_eq!((fc.delay_num, fc.delay_den), (2, 25));
        assert_eq!(
            (fc.width, fc.height, fc.x_offset, fc.y_offset),
            (20, 10, 0, 0)
        );
        assert_eq!(fc.blend_op, png::BlendOp::Source);
        let px = &buf[..4];
        assert_eq!(px[3], want[3]);
        if want[3] == 255 {
            assert_eq!(px, want);
        }
    }
    assert!(reader.next_frame(&mut buf).is_err(), "exactly 5 frames");
}

fn decode_gif(bytes: &[u8]) -> Vec<(u16, u16, u16, Vec<u8>)> {
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(bytes).unwrap();
    let mut out = Vec::new();
    while let Some(f) = dec.read_next_frame().unwrap() {
        out.push((f.width, f.height, f.delay, f.buffer.to_vec()));
    }
    out
}

#[test]
fn gif_round_trip_white_and_transparent_backgrounds() {
    let frames: Vec<Pixmap> = (0..4)
        .map(|i| disc(60, 40, 15.0 + 10.0 * i as f32, i % 2 == 0))
        .collect();
    let decoded = decode_gif(&encode_gif(&frames, 10.0).unwrap());
    assert_eq!(decoded.len(), 4);
    for (i, (w, h, delay, px)) in decoded.iter().enumerate() {
        assert_eq!((*w, *h, *delay), (60, 40, 10));
        let at = |x: usize, y: usize| &px[4 * (y * 60 + x)..4 * (y * 60 + x) + 4];
        let cx = 15 + 10 * i;
        assert_eq!(
            at(cx, 20),
            [0, 0, 0, 255],
            "frame {i}: disc centre is black"
        );
        if i % 2 == 0 {
            assert_eq!(
                at(1, 1),
                [255, 255, 255, 255],
                "frame {i}: background stays pure white"
            );
        } else {
            assert_eq!(at(1, 1)[3], 0, "frame {i}: background stays transparent");
        }
    }
}

#[test]
fn gif_quantises_many_colours_closely() {
    let f = |x: u32, y: u32| [(x * 4) as u8, (y * 4) as u8, ((x + y) * 2) as u8, 255];
    let p = pixmap(64, 64, f); // 4096 colours
    let decoded = decode_gif(&encode_gif(&[p], 25.0).unwrap());
    assert_eq!(decoded[0].2, 4);
    let px = &decoded[0].3;
    let mut total = 0.0;
    for (i, d) in px.chunks_exact(4).enumerate() {
        let want = f(i as u32 % 64, i as u32 / 64);
        assert_eq!(d[3], 255);
        total += (0..3)
            .map(|c| (d[c] as f64 - want[c] as f64).abs())
            .sum::<f64>();
    }
    let mean = total / (64.0 * 64.0 * 3.0);
    assert!(mean < 6.5, "mean channel error {mean}");
}

#[test]
fn encoders_reject_bad_input() {
    let a = solid(4, 4, [1, 2, 3, 255]);
    let b = solid(5, 4, [1, 2, 3, 255]);
    let invalid = |r: Result<Vec<u8>, Error>| matches!(r, Err(Error::Invalid { .. }));
    assert!(invalid(encode_apng(&[], 10.0, 0)));
    assert!(invalid(encode_gif(&[], 10.0)));
    assert!(invalid(encode_apng(&[a.clone(), b.clone()], 10.0, 0)));
    assert!(invalid(encode_gif(&[a.clone(), b.clone()], 10.0)));
    for fps in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(invalid(encode_apng(std::slice::from_ref(&a), fps, 0)));
        assert!(invalid(encode_gif(std::slice::from_ref(&a), fps)));
    }
    assert!(contact_sheet(&[], 2, 1, Color::WHITE).is_err());
    assert!(contact_sheet(&[a.clone(), b], 2, 1, Color::WHITE).is_err());
    assert!(contact_sheet(std::slice::from_ref(&a), 0, 1, Color::WHITE).is_err());
    let msg = encode_gif(&[], 10.0).unwrap_err().to_string();
    assert!(msg.contains("no frames") && msg.contains("hint"), "{msg}");
}

#[test]
fn contact_sheet_geometry() {
    let colours: Vec<[u8; 4]> = (0..5).map(|i| [40 * i as u8, 200, 10, 255]).collect();
    let frames: Vec<Pixmap> = colours.iter().map(|&c| solid(10, 8, c)).collect();
    let bg = Color::rgb(1, 2, 3);
    let sheet = contact_sheet(&frames, 3, 2, bg).unwrap();
    assert_eq!(
        (sheet.width(), sheet.height()),
        (3 * 10 + 4 * 2, 2 * 8 + 3 * 2)
    );
    let at = |x: u32, y: u32| {
        let c = sheet.pixel(x, y).unwrap().demultiply();
        [c.red(), c.green(), c.blue(), c.alpha()]
    };
    for (i, want) in colours.iter().enumerate() {
        let (x0, y0) = (2 + 12 * (i as u32 % 3), 2 + 10 * (i as u32 / 3));
        assert_eq!(&at(x0, y0), want, "frame {i} top-left");
        assert_eq!(&at(x0 + 9, y0 + 7), want, "frame {i} bottom-right");
        assert_eq!(at(x0 - 1, y0), [1, 2, 3, 255], "padding left of frame {i}");
    }
    assert_eq!(
        at(2 + 24 + 5, 12 + 4),
        [1, 2, 3, 255],
        "the empty sixth cell is background"
    );
    // More columns than frames: one row, as wide as needed.
    let row = contact_sheet(&frames[..2], 8, 0, bg).unwrap();
    assert_eq!((row.width(), row.height()), (20, 8));
}

#[test]
fn pick_frames_takes_every_kth() {
    assert_eq!(pick_frames(10, 3), vec![0, 4, 8]);
    assert_eq!(pick_frames(3, 10), vec![0, 1, 2]);
    assert_eq!(pick_frames(12, 4), vec![0, 3, 6, 9]);
    assert!(pick_frames(0, 5).is_empty() && pick_frames(5, 0).is_empty());
    for n in 1..60 {
        for max in 1..20 {
            let v = pick_frames(n, max);
            assert!(!v.is_empty() && v.len() <= max && v[0] == 0 && *v.last().unwrap() < n);
        }
    }
}
