//! A reader for dlib's binary serialisation format (`dlib/serialize.h`), as far as the shape
//! predictor needs it.
//!
//! * An integer is a control byte — bit 7 the sign, the low 4 bits the number of magnitude
//!   bytes (1–8) — followed by that many little-endian magnitude bytes.
//! * A float is an integer mantissa followed by an integer exponent: the value is `m·2^e`
//!   (exponents 32000, 32001 and 32002 stand for +∞, −∞ and NaN).
//! * A `std::vector` is its length (an integer) followed by its elements.
//! * A `dlib::matrix` is `−rows`, `−cols` (negative in the current format) and then its
//!   elements row by row.

use crate::Error;

/// A cursor over the bytes of a dlib-serialised file.
pub struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// Starts reading at the first byte.
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, pos: 0 }
    }

    /// How many bytes were read so far.
    pub fn position(&self) -> usize {
        self.pos
    }

    /// True when every byte has been read.
    pub fn at_end(&self) -> bool {
        self.pos >= self.bytes.len()
    }

    fn fail(&self, what: &str) -> Error {
        Error::Model(format!("{what} at byte {}", self.pos))
    }

    fn byte(&mut self) -> Result<u8, Error> {
        let b = *self
            .bytes
            .get(self.pos)
            .ok_or_else(|| self.fail("the file ends early (truncated?)"))?;
        self.pos += 1;
        Ok(b)
    }

    /// A signed integer (dlib's `pack_int` for signed types).
    pub fn int(&mut self) -> Result<i64, Error> {
        let control = self.byte()?;
        let negative = control & 0x80 != 0;
        let size = (control & 0x0F) as usize;
        if size == 0 || size > 8 {
            return Err(self.fail(&format!("bad integer control byte {control:#04x}")));
        }
        let mut magnitude: u64 = 0;
        for i in 0..size {
            magnitude |= (self.byte()? as u64) << (8 * i);
        }
        if magnitude > i64::MAX as u64 {
            return Err(self.fail("integer out of range"));
        }
        let v = magnitude as i64;
        Ok(if negative { -v } else { v })
    }

    /// An unsigned integer (dlib's `pack_int` for unsigned types: no sign bit allowed).
    pub fn uint(&mut self) -> Result<u64, Error> {
        let at = self.pos;
        let v = self.int()?;
        if v < 0 || self.bytes[at] & 0x80 != 0 {
            self.pos = at;
            return Err(self.fail("negative value where an unsigned integer was expected"));
        }
        Ok(v as u64)
    }

    /// A length (an unsigned integer) bounded by `max`, to refuse absurd sizes early.
    pub fn len(&mut self, max: usize) -> Result<usize, Error> {
        let n = self.uint()?;
        if n > max as u64 {
            return Err(self.fail(&format!("length {n} is larger than the {max} expected")));
        }
        Ok(n as usize)
    }

    /// A floating-point number, `mantissa·2^exponent`, as `f64`.
    pub fn float64(&mut self) -> Result<f64, Error> {
        let first = *self
            .bytes
            .get(self.pos)
            .ok_or_else(|| self.fail("the file ends early (truncated?)"))?;
        if first & 0x70 != 0 {
            return Err(self.fail(
                "old ASCII float format (dlib before 2013) is not supported; re-save the model with a current dlib",
            ));
        }
        let mantissa = self.int()?;
        let exponent = self.int()?;
        Ok(match exponent {
            32000 => f64::INFINITY,
            32001 => f64::NEG_INFINITY,
            32002 => f64::NAN,
            e if (-1100..=1100).contains(&e) => mantissa as f64 * 2f64.powi(e as i32),
            e => return Err(self.fail(&format!("float exponent {e} out of range"))),
        })
    }

    /// A `float` (dlib converts the mantissa to `float` and scales it; the model's mantissas
    /// have at most 24 bits, so this is exact).
    pub fn float32(&mut self) -> Result<f32, Error> {
        Ok(self.float64()? as f32)
    }

    /// A column vector `matrix<float,0,1>` (or any matrix, flattened row by row), with its
    /// shape `(rows, cols)`.
    pub fn matrix_f32(&mut self, max: usize) -> Result<(usize, usize, Vec<f32>), Error> {
        let rows = self.int()?.unsigned_abs() as usize;
        let cols = self.int()?.unsigned_abs() as usize;
        let n = rows
            .checked_mul(cols)
            .filter(|&n| n <= max)
            .ok_or_else(|| self.fail(&format!("matrix of {rows}×{cols} is too large")))?;
        let mut data = Vec::with_capacity(n);
        for _ in 0..n {
            data.push(self.float32()?);
        }
        Ok((rows, cols, data))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integers_follow_the_control_byte() {
        // 1, -136, 300 (0x012C), -1
        let b = [0x01, 0x01, 0x81, 0x88, 0x02, 0x2C, 0x01, 0x81, 0x01];
        let mut r = Reader::new(&b);
        assert_eq!(r.int().unwrap(), 1);
        assert_eq!(r.int().unwrap(), -136);
        assert_eq!(r.int().unwrap(), 300);
        assert!(r.uint().is_err());
        assert_eq!(r.int().unwrap(), -1);
        assert!(r.at_end());
        assert!(r.int().is_err());
    }

    #[test]
    fn floats_are_mantissa_times_two_to_the_exponent() {
        // 0x4d38f1 · 2^-29 (the first value of dlib's 68-point model), then 3·2^1 = 6, −∞
        let b = [
            0x03, 0x4d, 0x38, 0xf1, 0x81, 0x1d, 0x01, 0x03, 0x01, 0x01, 0x01, 0x00, 0x02, 0x01,
            0x7D,
        ];
        let mut r = Reader::new(&b);
        let v = r.float64().unwrap();
        assert_eq!(v, 0xf1384d as f64 / (1u64 << 29) as f64);
        assert_eq!(r.float64().unwrap(), 6.0);
        assert_eq!(r.float64().unwrap(), f64::NEG_INFINITY);
    }

    #[test]
    fn bad_bytes_are_errors() {
        assert!(Reader::new(&[0x00]).int().is_err()); // zero length
        assert!(Reader::new(&[0x09, 1, 2, 3, 4, 5, 6, 7, 8, 9])
            .int()
            .is_err()); // 9 bytes
        assert!(Reader::new(&[0x02, 0x01]).int().is_err()); // truncated
        assert!(Reader::new(b"1.5 ").float64().is_err()); // old ASCII format
        let mut r = Reader::new(&[0x81, 0x02, 0x81, 0x02, 0x01, 0x01, 0x01, 0x00]);
        assert!(r.matrix_f32(3).is_err()); // 2×2 > 3
    }
}
