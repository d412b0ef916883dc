//! The libjpeg-exact baseline decoder on JPEGs made here with every sampling layout it
//! handles, restart intervals, odd sizes and grey: its samples equal libjpeg-turbo's `djpeg`
//! (when installed) and stay within the rounding of the `image` crate's decoder; what it
//! leaves to the image crate (progressive, CMYK, corrupt data) gives `None`, never a panic.

use facetoon_photo::jpeg;
use jpeg_encoder::{ColorType, Encoder, SamplingFactor};

/// A smooth photo-like test card with edges and colour: `w × h` RGB.
fn card(w: u16, h: u16) -> Vec<u8> {
    let mut v = Vec::with_capacity(w as usize * h as usize * 3);
    for y in 0..h as i32 {
        for x in 0..w as i32 {
            let r = (x * 255 / w as i32) as u8;
            let g = (((x - 40).pow(2) + (y - 30).pow(2) < 900) as u8) * 200 + 20;
            let b = ((x ^ y) & 0xFF) as u8;
            v.extend_from_slice(&[r, g, b]);
        }
    }
    v
}

fn encode(w: u16, h: u16, sampling: SamplingFactor, restart: Option<u16>, grey: bool) -> Vec<u8> {
    let rgb = card(w, h);
    let mut out = Vec::new();
    let mut e = Encoder::new(&mut out, 88);
    e.set_sampling_factor(sampling);
    if let Some(r) = restart {
        e.set_restart_interval(r);
    }
    if grey {
        let g: Vec<u8> = rgb.chunks_exact(3).map(|p| p[1]).collect();
        e.encode(&g, w, h, ColorType::Luma).unwrap();
    } else {
        e.encode(&rgb, w, h, ColorType::Rgb).unwrap();
    }
    out
}

fn djpeg(bytes: &[u8]) -> Option<image::DynamicImage> {
    use std::io::Write;
    let mut f = tempfile::NamedTempFile::new().unwrap();
    f.write_all(bytes).unwrap();
    let out = std::process::Command::new("djpeg")
        .arg("-pnm")
        .arg(f.path())
        .output()
        .ok()?;
    assert!(out.status.success(), "djpeg failed");
    Some(image::load_from_memory_with_format(&out.stdout, image::ImageFormat::Pnm).unwrap())
}

#[test]
fn samples_equal_libjpeg_for_every_layout() {
    let layouts = [
        ("4:4:4", SamplingFactor::F_1_1),
        ("4:2:2", SamplingFactor::F_2_1),
        ("4:4:0", SamplingFactor::F_1_2),
        ("4:2:0", SamplingFactor::F_2_2),
    ];
    let mut cases = Vec::new();
    for (name, s) in layouts {
        for (w, h) in [(64, 48), (61, 37), (33, 50)] {
            cases.push((format!("{name} {w}×{h}"), encode(w, h, s, None, false), 3));
        }
        cases.push((
            format!("{name} restart 3"),
            encode(75, 41, s, Some(3), false),
            3,
        ));
    }
    cases.push((
        "grey 61×37".into(),
        encode(61, 37, SamplingFactor::F_1_1, None, true),
        1,
    ));
    cases.push((
        "grey restart 2".into(),
        encode(70, 45, SamplingFactor::F_1_1, Some(2), true),
        1,
    ));
    let mut checked = 0;
    for (name, bytes, channels) in &cases {
        let d = jpeg::decode(bytes).unwrap_or_else(|| panic!("{name}: not decoded"));
        assert_eq!(d.channels, *channels, "{name}");
        assert_eq!(d.data.len(), d.width * d.height * channels, "{name}");
        // the image crate's decoder rounds differently but must agree closely
        let zune = image::load_from_memory(bytes).unwrap();
        let zune = if *channels == 1 {
            zune.to_luma8().into_raw()
        } else {
            zune.to_rgb8().into_raw()
        };
        assert_eq!(
            (zune.len(), d.width, d.height),
            (d.data.len(), zune.len() / channels / d.height, d.height)
        );
        let mean: f64 = d
            .data
            .iter()
            .zip(&zune)
            .map(|(a, b)| a.abs_diff(*b) as f64)
            .sum::<f64>()
            / zune.len() as f64;
        assert!(mean < 1.5, "{name}: mean difference from zune-jpeg {mean}");
        if let Some(lj) = djpeg(bytes) {
            let lj = if *channels == 1 {
                lj.to_luma8().into_raw()
            } else {
                lj.to_rgb8().into_raw()
            };
            let differ = lj.iter().zip(&d.data).filter(|(a, b)| a != b).count();
            assert_eq!(differ, 0, "{name}: {differ} samples differ from djpeg");
            checked += 1;
        }
    }
    if checked == 0 {
        assert!(
            std::env::var_os("CI").is_none(),
            "djpeg (libjpeg-turbo-progs) is missing under CI"
        );
        eprintln!("djpeg not found: only compared with the image crate");
    }
}

#[test]
fn left_to_the_image_crate_without_panic() {
    // progressive
    let rgb = card(64, 48);
    let mut prog = Vec::new();
    let mut e = Encoder::new(&mut prog, 90);
    e.set_progressive(true);
    e.encode(&rgb, 64, 48, ColorType::Rgb).unwrap();
    assert!(image::load_from_memory(&prog).is_ok());
    assert!(jpeg::decode(&prog).is_none(), "progressive JPEG");
    // CMYK (four components)
    let cmyk: Vec<u8> = rgb
        .chunks_exact(3)
        .flat_map(|p| [p[0], p[1], p[2], 0])
        .collect();
    let mut c = Vec::new();
    Encoder::new(&mut c, 90)
        .encode(&cmyk, 64, 48, ColorType::Cmyk)
        .unwrap();
    assert!(jpeg::decode(&c).is_none(), "CMYK JPEG");
    // not a JPEG, empty, headers only, and every truncation and a corrupted entropy stream
    assert!(jpeg::decode(b"\x89PNG\r\n\x1a\n").is_none());
    assert!(jpeg::decode(&[]).is_none());
    let good = encode(61, 37, SamplingFactor::F_2_2, Some(2), false);
    for n in (0..good.len()).step_by(7) {
        let _ = jpeg::decode(&good[..n]);
    }
    let mut bad = good.clone();
    let start = bad.len() / 2;
    for (i, b) in bad[start..start + 40].iter_mut().enumerate() {
        *b = (i * 37) as u8;
    }
    let _ = jpeg::decode(&bad);
}
