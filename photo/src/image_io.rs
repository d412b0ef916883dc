//! Reading photographs: JPEG (baseline ones with libjpeg's arithmetic, see [`crate::jpeg`])
//! and PNG through the `image` crate, EXIF orientation applied,
//! grey-scale, 16-bit and CMYK inputs turned into 8-bit RGB, and sizes checked before decoding.

use std::path::Path;

use image::{ImageDecoder, ImageReader, RgbImage};

use crate::Error;

/// The largest photo accepted, in pixels (64 megapixels: a 9248×6936 phone photo fits).
pub const MAX_PIXELS: u64 = 64_000_000;
/// The smallest side accepted, in pixels: a face needs more than this to be found.
pub const MIN_SIDE: u32 = 32;

/// An 8-bit grey image, row-major (`pixels[y * width + x]`).
#[derive(Clone, Debug)]
pub struct GreyImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Grey values, one byte per pixel.
    pub pixels: Vec<u8>,
}

impl GreyImage {
    /// dlib's grey conversion: the integer mean of R, G and B.
    pub fn from_rgb(rgb: &RgbImage) -> Self {
        let pixels = rgb
            .pixels()
            .map(|p| ((p[0] as u32 + p[1] as u32 + p[2] as u32) / 3) as u8)
            .collect();
        GreyImage {
            width: rgb.width() as usize,
            height: rgb.height() as usize,
            pixels,
        }
    }
}

/// Reads a photo as 8-bit RGB, upright (EXIF orientation applied).
///
/// Errors name the file and say what is wrong: missing, not an image, corrupt or truncated,
/// too small to hold a face, or too large.
pub fn load_rgb(path: &Path) -> Result<RgbImage, Error> {
    let bytes = std::fs::read(path).map_err(|e| Error::Io(path.to_path_buf(), e))?;
    decode_rgb(&bytes).map_err(|e| e.in_file(path))
}

/// Decodes the bytes of a JPEG or PNG file as [`load_rgb`] does.
pub fn decode_rgb(bytes: &[u8]) -> Result<RgbImage, Error> {
    let reader = ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| Error::Image(format!("cannot read the image: {e}")))?;
    let reader_format = reader.format();
    match reader_format {
        Some(image::ImageFormat::Jpeg) => {
            // the JPEG decoder fills a cut-off file with grey instead of failing: insist on
            // the end-of-image marker
            let tail = &bytes[bytes.len().saturating_sub(4096)..];
            if !tail.windows(2).any(|w| w == [0xFF, 0xD9]) {
                return Err(Error::Image(
                    "the JPEG is truncated (it has no end-of-image marker); re-export or re-download it"
                        .into(),
                ));
            }
        }
        Some(image::ImageFormat::Png) => {}
        Some(f) => {
            return Err(Error::Image(format!(
                "{f:?} images are not supported; use a JPEG or PNG photo"
            )))
        }
        None => {
            return Err(Error::Image(
                "this is not a JPEG or PNG image (unknown file signature)".into(),
            ))
        }
    }
    let mut decoder = reader
        .into_decoder()
        .map_err(|e| Error::Image(format!("cannot decode the image: {e}")))?;
    let (w, h) = decoder.dimensions();
    check_size(w, h)?;
    let orientation = decoder
        .orientation()
        .unwrap_or(image::metadata::Orientation::NoTransforms);
    // baseline JPEGs (nearly all photos) are decoded with libjpeg's arithmetic, as dlib
    // decodes them, so that the landmarks are dlib's; the rest by the image crate
    let libjpeg = match reader_format {
        Some(image::ImageFormat::Jpeg) => crate::jpeg::decode(bytes)
            .filter(|d| d.width == w as usize && d.height == h as usize)
            .and_then(|d| match d.channels {
                1 => image::GrayImage::from_raw(w, h, d.data).map(image::DynamicImage::from),
                _ => RgbImage::from_raw(w, h, d.data).map(image::DynamicImage::from),
            }),
        _ => None,
    };
    let mut img = match libjpeg {
        Some(img) => img,
        None => image::DynamicImage::from_decoder(decoder).map_err(|e| {
            Error::Image(format!(
                "the image is corrupt or truncated ({e}); re-export or re-download it"
            ))
        })?,
    };
    img.apply_orientation(orientation);
    Ok(img.to_rgb8())
}

/// Refuses images too small to hold a face or too large to decode safely.
pub fn check_size(w: u32, h: u32) -> Result<(), Error> {
    if (w as u64) * (h as u64) > MAX_PIXELS {
        return Err(Error::Image(format!(
            "the image is {w}×{h} pixels ({:.0} megapixels), more than the {} accepted; scale it down first",
            (w as f64) * (h as f64) / 1e6,
            MAX_PIXELS / 1_000_000
        )));
    }
    if w < MIN_SIDE || h < MIN_SIDE {
        return Err(Error::Image(format!(
            "the image is only {w}×{h} pixels; a face needs a photo of at least {MIN_SIDE}×{MIN_SIDE} (better 200×200 or more)"
        )));
    }
    Ok(())
}
