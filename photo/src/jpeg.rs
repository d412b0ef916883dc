//! A baseline JPEG decoder with libjpeg's arithmetic, so that the grey pixels given to the
//! landmark model are the ones dlib saw (dlib decodes with libjpeg's defaults: the accurate
//! integer IDCT `JDCT_ISLOW`, "fancy" triangle-filter chroma upsampling and libjpeg's
//! fixed-point YCbCr → RGB tables). The `image` crate's decoder (zune-jpeg) differs from
//! libjpeg by a few grey levels on many pixels, which moves some of the model's tree
//! decisions; this one gives libjpeg-turbo's `djpeg` output bit for bit on the shared photos.
//!
//! Only what dlib's photos need is handled here: baseline and extended sequential Huffman
//! JPEGs of 8-bit samples, one (grey) or three (YCbCr) components in a single scan, with
//! sampling factors whose ratio to the largest is 1 or 2. Anything else (progressive,
//! arithmetic coding, CMYK, Adobe RGB, several scans, corrupt data) returns `None`, and the
//! caller decodes it with the `image` crate.
//!
//! Written from the JPEG standard (ITU-T T.81) and the published descriptions of libjpeg's
//! algorithms (the Loeffler–Ligtenberg–Moschytz IDCT with 13-bit constants and 2 extra bits
//! between passes; the 3:1 triangle upsampling filter with alternating rounding biases).

/// Decoded samples: `channels` (1 or 3) interleaved 8-bit values per pixel, row-major.
#[derive(Clone, Debug)]
pub struct Decoded {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// 1 for grey, 3 for RGB.
    pub channels: usize,
    /// The samples.
    pub data: Vec<u8>,
}

/// Zig-zag index → natural (row-major) index of the 8×8 block.
const ZIGZAG: [usize; 64] = [
    0, 1, 8, 16, 9, 2, 3, 10, 17, 24, 32, 25, 18, 11, 4, 5, 12, 19, 26, 33, 40, 48, 41, 34, 27, 20,
    13, 6, 7, 14, 21, 28, 35, 42, 49, 56, 57, 50, 43, 36, 29, 22, 15, 23, 30, 37, 44, 51, 58, 59,
    52, 45, 38, 31, 39, 46, 53, 60, 61, 54, 47, 55, 62, 63,
];

#[derive(Clone)]
struct Huffman {
    /// `(max code + 1)` of each length 1..=16 (0 when there is no code of that length).
    maxcode: [i32; 17],
    /// Offset into `values` of the first code of each length, minus that code.
    valptr: [i32; 17],
    values: Vec<u8>,
    /// Fast path: the first 8 bits → (length, value), length 0 when longer.
    lookup: Vec<(u8, u8)>,
}

impl Huffman {
    fn new(counts: &[u8; 16], values: Vec<u8>) -> Option<Huffman> {
        let total: usize = counts.iter().map(|&c| c as usize).sum();
        if total != values.len() || total > 256 {
            return None;
        }
        let mut maxcode = [0i32; 17];
        let mut valptr = [0i32; 17];
        let mut lookup = vec![(0u8, 0u8); 256];
        let (mut code, mut k) = (0i32, 0usize);
        for len in 1..=16 {
            let n = counts[len - 1] as i32;
            valptr[len] = k as i32 - code;
            for _ in 0..n {
                if len <= 8 {
                    let shift = 8 - len;
                    for fill in 0..(1 << shift) {
                        lookup[((code << shift) | fill) as usize] = (len as u8, values[k]);
                    }
                }
                code += 1;
                k += 1;
            }
            if code > (1 << len) {
                return None;
            }
            maxcode[len] = if n > 0 { code } else { 0 };
            code <<= 1;
        }
        Some(Huffman {
            maxcode,
            valptr,
            values,
            lookup,
        })
    }
}

struct Bits<'a> {
    data: &'a [u8],
    pos: usize,
    acc: u64,
    n: u32,
    /// A marker was met: zeros are fed from here on.
    marker: bool,
}

impl Bits<'_> {
    fn fill(&mut self) {
        while self.n <= 56 {
            let mut byte = 0u8;
            if !self.marker && self.pos < self.data.len() {
                byte = self.data[self.pos];
                if byte == 0xFF {
                    let next = self.data.get(self.pos + 1).copied().unwrap_or(0xD9);
                    if next == 0x00 {
                        self.pos += 2;
                    } else {
                        self.marker = true;
                        byte = 0;
                    }
                } else {
                    self.pos += 1;
                }
            } else {
                self.marker = true;
            }
            self.acc |= (byte as u64) << (56 - self.n);
            self.n += 8;
        }
    }

    fn peek8(&mut self) -> usize {
        if self.n < 8 {
            self.fill();
        }
        (self.acc >> 56) as usize
    }

    fn bits(&mut self, k: u32) -> u32 {
        if k == 0 {
            return 0;
        }
        if self.n < k {
            self.fill();
        }
        let v = (self.acc >> (64 - k)) as u32;
        self.acc <<= k;
        self.n -= k;
        v
    }

    fn decode(&mut self, h: &Huffman) -> Option<u8> {
        let (len, val) = h.lookup[self.peek8()];
        if len > 0 {
            self.acc <<= len;
            self.n -= len as u32;
            return Some(val);
        }
        let mut code = self.bits(8) as i32;
        for len in 9..=16 {
            code = (code << 1) | self.bits(1) as i32;
            if code < h.maxcode[len] {
                return h.values.get((code + h.valptr[len]) as usize).copied();
            }
        }
        None
    }

    /// `receive` then `extend` (T.81 F.2.2.1): `s` bits as a signed magnitude category.
    fn signed(&mut self, s: u32) -> i32 {
        if s == 0 {
            return 0;
        }
        let v = self.bits(s) as i32;
        if v < (1 << (s - 1)) {
            v - (1 << s) + 1
        } else {
            v
        }
    }

    /// At a restart interval: drop the partial byte and step over the RSTn marker.
    fn restart(&mut self) -> bool {
        self.acc = 0;
        self.n = 0;
        self.marker = false;
        // find the marker (it may follow padding bits already consumed)
        while self.pos + 1 < self.data.len() {
            if self.data[self.pos] == 0xFF && (0xD0..=0xD7).contains(&self.data[self.pos + 1]) {
                self.pos += 2;
                return true;
            }
            if self.data[self.pos] == 0xFF && self.data[self.pos + 1] != 0x00 {
                return false;
            }
            self.pos += 1;
        }
        false
    }
}

#[derive(Clone, Copy)]
struct Component {
    id: u8,
    h: usize,
    v: usize,
    tq: usize,
    td: usize,
    ta: usize,
}

/// Decodes a baseline JPEG as libjpeg does with its default settings, or `None` when the
/// file uses something this decoder leaves to the `image` crate (see the module doc).
pub fn decode(bytes: &[u8]) -> Option<Decoded> {
    if bytes.len() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8 {
        return None;
    }
    let mut qt = [[0u16; 64]; 4];
    let mut dc: [Option<Huffman>; 4] = [None, None, None, None];
    let mut ac: [Option<Huffman>; 4] = [None, None, None, None];
    let mut frame: Option<(usize, usize, Vec<Component>)> = None;
    let mut restart_interval = 0usize;
    let mut adobe_transform: Option<u8> = None;
    let mut pos = 2;
    loop {
        // next marker
        while pos < bytes.len() && bytes[pos] != 0xFF {
            pos += 1;
        }
        while pos < bytes.len() && bytes[pos] == 0xFF {
            pos += 1;
        }
        let marker = *bytes.get(pos)?;
        pos += 1;
        if marker == 0xD9 {
            return None; // end of image before a scan
        }
        if (0xD0..=0xD7).contains(&marker) || marker == 0x01 {
            continue;
        }
        let len = u16::from_be_bytes([*bytes.get(pos)?, *bytes.get(pos + 1)?]) as usize;
        if len < 2 {
            return None;
        }
        let seg = bytes.get(pos + 2..pos + len)?;
        pos += len;
        match marker {
            // SOF0 baseline, SOF1 extended sequential (Huffman)
            0xC0 | 0xC1 => {
                if seg.len() < 6 || seg[0] != 8 {
                    return None;
                }
                let height = u16::from_be_bytes([seg[1], seg[2]]) as usize;
                let width = u16::from_be_bytes([seg[3], seg[4]]) as usize;
                let n = seg[5] as usize;
                if width == 0 || height == 0 || !(n == 1 || n == 3) || seg.len() < 6 + 3 * n {
                    return None;
                }
                let comps = (0..n)
                    .map(|i| {
                        let c = &seg[6 + 3 * i..9 + 3 * i];
                        Component {
                            id: c[0],
                            h: (c[1] >> 4) as usize,
                            v: (c[1] & 15) as usize,
                            tq: (c[2] & 3) as usize,
                            td: 0,
                            ta: 0,
                        }
                    })
                    .collect::<Vec<_>>();
                let hmax = comps.iter().map(|c| c.h).max().unwrap_or(1);
                let vmax = comps.iter().map(|c| c.v).max().unwrap_or(1);
                // integer upsampling ratios only (libjpeg's own limit)
                if comps.iter().any(|c| {
                    !(1..=4).contains(&c.h)
                        || !(1..=4).contains(&c.v)
                        || hmax % c.h != 0
                        || vmax % c.v != 0
                }) {
                    return None;
                }
                frame = Some((width, height, comps));
            }
            // any other frame type: progressive, lossless, arithmetic, hierarchical
            0xC2 | 0xC3 | 0xC5..=0xC7 | 0xC9..=0xCB | 0xCD..=0xCF => return None,
            0xC4 => {
                let mut s = seg;
                while !s.is_empty() {
                    let (class, id) = ((s[0] >> 4) as usize, (s[0] & 15) as usize);
                    let counts: [u8; 16] = s.get(1..17)?.try_into().ok()?;
                    let total: usize = counts.iter().map(|&c| c as usize).sum();
                    let values = s.get(17..17 + total)?.to_vec();
                    if id > 3 || class > 1 {
                        return None;
                    }
                    let h = Huffman::new(&counts, values)?;
                    if class == 0 {
                        dc[id] = Some(h);
                    } else {
                        ac[id] = Some(h);
                    }
                    s = &s[17 + total..];
                }
            }
            0xDB => {
                let mut s = seg;
                while !s.is_empty() {
                    let (prec, id) = (s[0] >> 4, (s[0] & 15) as usize);
                    if id > 3 {
                        return None;
                    }
                    let size = if prec == 0 { 64 } else { 128 };
                    let t = s.get(1..1 + size)?;
                    for (k, &z) in ZIGZAG.iter().enumerate() {
                        qt[id][z] = if prec == 0 {
                            t[k] as u16
                        } else {
                            u16::from_be_bytes([t[2 * k], t[2 * k + 1]])
                        };
                    }
                    s = &s[1 + size..];
                }
            }
            0xDD => restart_interval = u16::from_be_bytes([*seg.first()?, *seg.get(1)?]) as usize,
            0xEE if seg.len() >= 12 && &seg[..5] == b"Adobe" => adobe_transform = Some(seg[11]),
            0xDA => {
                let (width, height, mut comps) = frame?;
                let ns = *seg.first()? as usize;
                if ns != comps.len() || seg.len() < 1 + 2 * ns + 3 {
                    return None; // several scans: left to the image crate
                }
                for i in 0..ns {
                    let (cid, tables) = (seg[1 + 2 * i], seg[2 + 2 * i]);
                    let c = comps.iter_mut().find(|c| c.id == cid)?;
                    c.td = (tables >> 4) as usize;
                    c.ta = (tables & 15) as usize;
                    if c.td > 3 || c.ta > 3 {
                        return None;
                    }
                }
                let (ss, se, a) = (seg[1 + 2 * ns], seg[2 + 2 * ns], seg[3 + 2 * ns]);
                if ss != 0 || se != 63 || a != 0 {
                    return None;
                }
                if comps.len() == 3 {
                    // libjpeg's colour-space guess: an Adobe transform of 0, or components
                    // named R, G, B, mean RGB, not YCbCr
                    let ids: Vec<u8> = comps.iter().map(|c| c.id).collect();
                    if adobe_transform == Some(0) || ids == b"RGB" {
                        return None;
                    }
                }
                let planes = scan(
                    &bytes[pos..],
                    width,
                    height,
                    &comps,
                    &qt,
                    &dc,
                    &ac,
                    restart_interval,
                )?;
                return Some(output(width, height, &comps, planes));
            }
            _ => {}
        }
    }
}

/// One component's samples after the IDCT: `width × height` with `stride` (a multiple of 8).
struct Plane {
    width: usize,
    height: usize,
    stride: usize,
    data: Vec<u8>,
}

#[allow(clippy::too_many_arguments)]
fn scan(
    data: &[u8],
    width: usize,
    height: usize,
    comps: &[Component],
    qt: &[[u16; 64]; 4],
    dc: &[Option<Huffman>; 4],
    ac: &[Option<Huffman>; 4],
    restart_interval: usize,
) -> Option<Vec<Plane>> {
    let hmax = comps.iter().map(|c| c.h).max()?;
    let vmax = comps.iter().map(|c| c.v).max()?;
    let single = comps.len() == 1;
    // a single-component scan is not interleaved: its MCU is one block
    let (mcux, mcuy) = if single {
        (
            width.div_ceil(8 * hmax / comps[0].h),
            height.div_ceil(8 * vmax / comps[0].v),
        )
    } else {
        (width.div_ceil(8 * hmax), height.div_ceil(8 * vmax))
    };
    let mut planes: Vec<Plane> = comps
        .iter()
        .map(|c| {
            let (bw, bh) = if single {
                (mcux, mcuy)
            } else {
                (mcux * c.h, mcuy * c.v)
            };
            Plane {
                width: (width * c.h).div_ceil(hmax),
                height: (height * c.v).div_ceil(vmax),
                stride: bw * 8,
                data: vec![0; bw * 8 * bh * 8],
            }
        })
        .collect();
    let tables: Vec<(&Huffman, &Huffman, &[u16; 64])> = comps
        .iter()
        .map(|c| Some((dc[c.td].as_ref()?, ac[c.ta].as_ref()?, &qt[c.tq])))
        .collect::<Option<_>>()?;
    let mut bits = Bits {
        data,
        pos: 0,
        acc: 0,
        n: 0,
        marker: false,
    };
    let mut pred = vec![0i32; comps.len()];
    let mut coef = [0i32; 64];
    let total = mcux * mcuy;
    for m in 0..total {
        if restart_interval > 0 && m > 0 && m % restart_interval == 0 {
            if !bits.restart() {
                return None;
            }
            pred.iter_mut().for_each(|p| *p = 0);
        }
        let (mx, my) = (m % mcux, m / mcux);
        for (ci, c) in comps.iter().enumerate() {
            let (bh, bv) = if single { (1, 1) } else { (c.h, c.v) };
            let (dct, act, q) = tables[ci];
            for by in 0..bv {
                for bx in 0..bh {
                    coef.fill(0);
                    let t = bits.decode(dct)? as u32;
                    if t > 11 {
                        return None;
                    }
                    pred[ci] += bits.signed(t);
                    coef[0] = pred[ci];
                    let mut k = 1;
                    while k < 64 {
                        let rs = bits.decode(act)?;
                        let (r, s) = ((rs >> 4) as usize, (rs & 15) as u32);
                        if s == 0 {
                            if r == 15 {
                                k += 16;
                                continue;
                            }
                            break;
                        }
                        k += r;
                        if k > 63 {
                            return None;
                        }
                        coef[ZIGZAG[k]] = bits.signed(s);
                        k += 1;
                    }
                    let p = &mut planes[ci];
                    let (x0, y0) = ((mx * bh + bx) * 8, (my * bv + by) * 8);
                    let stride = p.stride;
                    idct_islow(&coef, q, &mut p.data[y0 * stride + x0..], stride);
                }
            }
        }
    }
    Some(planes)
}

const CONST_BITS: i32 = 13;
const PASS1_BITS: i32 = 2;
const FIX_0_298631336: i64 = 2446;
const FIX_0_390180644: i64 = 3196;
const FIX_0_541196100: i64 = 4433;
const FIX_0_765366865: i64 = 6270;
const FIX_0_899976223: i64 = 7373;
const FIX_1_175875602: i64 = 9633;
const FIX_1_501321110: i64 = 12299;
const FIX_1_847759065: i64 = 15137;
const FIX_1_961570560: i64 = 16069;
const FIX_2_053119869: i64 = 16819;
const FIX_2_562915447: i64 = 20995;
const FIX_3_072711026: i64 = 25172;

fn descale(x: i64, n: i32) -> i64 {
    (x + (1 << (n - 1))) >> n
}

/// The 1-D LL&M butterfly of both passes of libjpeg's `jpeg_idct_islow`: eight inputs → the
/// eight outputs scaled up by 2^CONST_BITS (not yet descaled).
#[inline]
fn butterfly(i: [i64; 8]) -> [i64; 8] {
    // even part
    let (z2, z3) = (i[2], i[6]);
    let z1 = (z2 + z3) * FIX_0_541196100;
    let tmp2 = z1 - z3 * FIX_1_847759065;
    let tmp3 = z1 + z2 * FIX_0_765366865;
    let tmp0 = (i[0] + i[4]) << CONST_BITS;
    let tmp1 = (i[0] - i[4]) << CONST_BITS;
    let (tmp10, tmp13, tmp11, tmp12) = (tmp0 + tmp3, tmp0 - tmp3, tmp1 + tmp2, tmp1 - tmp2);
    // odd part
    let (mut t0, mut t1, mut t2, mut t3) = (i[7], i[5], i[3], i[1]);
    let (mut z1, mut z2, mut z3, mut z4) = (t0 + t3, t1 + t2, t0 + t2, t1 + t3);
    let z5 = (z3 + z4) * FIX_1_175875602;
    t0 *= FIX_0_298631336;
    t1 *= FIX_2_053119869;
    t2 *= FIX_3_072711026;
    t3 *= FIX_1_501321110;
    z1 *= -FIX_0_899976223;
    z2 *= -FIX_2_562915447;
    z3 *= -FIX_1_961570560;
    z4 *= -FIX_0_390180644;
    z3 += z5;
    z4 += z5;
    t0 += z1 + z3;
    t1 += z2 + z4;
    t2 += z2 + z3;
    t3 += z1 + z4;
    [
        tmp10 + t3,
        tmp11 + t2,
        tmp12 + t1,
        tmp13 + t0,
        tmp13 - t0,
        tmp12 - t1,
        tmp11 - t2,
        tmp10 - t3,
    ]
}

/// libjpeg's accurate integer inverse DCT: dequantises `coef` (natural order) with `q` and
/// writes the 8×8 samples (level-shifted by 128 and clamped) at `out` with `stride`.
fn idct_islow(coef: &[i32; 64], q: &[u16; 64], out: &mut [u8], stride: usize) {
    let mut ws = [0i64; 64];
    // pass 1: columns, results scaled up by 2^PASS1_BITS
    for col in 0..8 {
        let c = |r: usize| coef[r * 8 + col] as i64 * q[r * 8 + col] as i64;
        let o = butterfly([c(0), c(1), c(2), c(3), c(4), c(5), c(6), c(7)]);
        for (r, v) in o.iter().enumerate() {
            ws[r * 8 + col] = descale(*v, CONST_BITS - PASS1_BITS);
        }
    }
    // pass 2: rows, scaled down by 2^(CONST_BITS + PASS1_BITS + 3)
    for row in 0..8 {
        let w = &ws[row * 8..row * 8 + 8];
        let o = butterfly([w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7]]);
        let dst = &mut out[row * stride..row * stride + 8];
        for (d, v) in dst.iter_mut().zip(o) {
            *d = (descale(v, CONST_BITS + PASS1_BITS + 3) + 128).clamp(0, 255) as u8;
        }
    }
}

/// The component planes brought to full resolution (libjpeg's fancy upsampling) and
/// converted to RGB (libjpeg's tables).
fn output(width: usize, height: usize, comps: &[Component], planes: Vec<Plane>) -> Decoded {
    if comps.len() == 1 {
        let p = &planes[0];
        let mut data = Vec::with_capacity(width * height);
        for y in 0..height {
            data.extend_from_slice(&p.data[y * p.stride..y * p.stride + width]);
        }
        return Decoded {
            width,
            height,
            channels: 1,
            data,
        };
    }
    let hmax = comps.iter().map(|c| c.h).max().unwrap_or(1);
    let vmax = comps.iter().map(|c| c.v).max().unwrap_or(1);
    let full: Vec<Vec<u8>> = comps
        .iter()
        .zip(&planes)
        .map(|(c, p)| upsample(p, hmax / c.h, vmax / c.v, width, height))
        .collect();
    let mut data = vec![0u8; width * height * 3];
    for (i, px) in data.chunks_exact_mut(3).enumerate() {
        let rgb = ycc_to_rgb(full[0][i], full[1][i], full[2][i]);
        px.copy_from_slice(&rgb);
    }
    Decoded {
        width,
        height,
        channels: 3,
        data,
    }
}

/// libjpeg's YCbCr → RGB: 16-bit fixed point, as its lookup tables compute it.
#[inline]
fn ycc_to_rgb(y: u8, cb: u8, cr: u8) -> [u8; 3] {
    const ONE_HALF: i64 = 1 << 15;
    let (y, cb, cr) = (y as i64, cb as i64 - 128, cr as i64 - 128);
    let r = y + ((91881 * cr + ONE_HALF) >> 16);
    let g = y + ((-22554 * cb + ONE_HALF - 46802 * cr) >> 16);
    let b = y + ((116130 * cb + ONE_HALF) >> 16);
    [
        r.clamp(0, 255) as u8,
        g.clamp(0, 255) as u8,
        b.clamp(0, 255) as u8,
    ]
}

/// A component plane brought to `width × height` by factors `(fx, fy)`: libjpeg's triangle
/// filter for factors of 2 (`h2v1`, `h1v2`, `h2v2` "fancy" upsampling, edges replicated),
/// and pixel replication otherwise.
fn upsample(p: &Plane, fx: usize, fy: usize, width: usize, height: usize) -> Vec<u8> {
    let (pw, ph) = (p.width, p.height);
    let at = |x: usize, y: usize| p.data[y.min(ph - 1) * p.stride + x.min(pw - 1)] as i32;
    let mut out = vec![0u8; width * height];
    // libjpeg filters only planes wider than 2 samples
    let fancy_h = pw > 2;
    match (fx, fy) {
        (1, 1) => {
            for y in 0..height {
                out[y * width..(y + 1) * width]
                    .copy_from_slice(&p.data[y * p.stride..y * p.stride + width]);
            }
        }
        (2, 2) if fancy_h => {
            for y in 0..height {
                let (sy, v) = (y / 2, y % 2);
                // the nearer row, and the other neighbour (edges replicated)
                let other = if v == 0 {
                    sy.saturating_sub(1)
                } else {
                    (sy + 1).min(ph - 1)
                };
                let colsum = |x: usize| at(x, sy) * 3 + at(x, other);
                for x in 0..width {
                    let (sx, u) = (x / 2, x % 2);
                    let this = colsum(sx);
                    let v = if u == 0 {
                        if sx == 0 {
                            (this * 4 + 8) >> 4
                        } else {
                            (this * 3 + colsum(sx - 1) + 8) >> 4
                        }
                    } else if sx + 1 >= pw {
                        (this * 4 + 7) >> 4
                    } else {
                        (this * 3 + colsum(sx + 1) + 7) >> 4
                    };
                    out[y * width + x] = v as u8;
                }
            }
        }
        (2, 1) if fancy_h => {
            for y in 0..height {
                for x in 0..width {
                    let (sx, u) = (x / 2, x % 2);
                    let this = at(sx, y) * 3;
                    let v = if u == 0 {
                        if sx == 0 {
                            this / 3
                        } else {
                            (this + at(sx - 1, y) + 1) >> 2
                        }
                    } else if sx + 1 >= pw {
                        this / 3
                    } else {
                        (this + at(sx + 1, y) + 2) >> 2
                    };
                    out[y * width + x] = v as u8;
                }
            }
        }
        (1, 2) if fancy_h => {
            for y in 0..height {
                let (sy, v) = (y / 2, y % 2);
                let (other, bias) = if v == 0 {
                    (sy.saturating_sub(1), 1)
                } else {
                    ((sy + 1).min(ph - 1), 2)
                };
                for x in 0..width {
                    out[y * width + x] = ((at(x, sy) * 3 + at(x, other) + bias) >> 2) as u8;
                }
            }
        }
        _ => {
            for y in 0..height {
                for x in 0..width {
                    out[y * width + x] = at(x / fx, y / fy) as u8;
                }
            }
        }
    }
    out
}
