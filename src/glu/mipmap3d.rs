//! gluBuild3DMipmaps and gluBuild3DMipmapLevels without a context (the C exports in
//! `glu/mod.rs` feed glTexImage3D through a `Mipmap3dSink`).
//!
//! Method (GLU 1.3 §3.3, which leaves the filter open): the image is read into GLU's
//! 16-bit components (as gluScaleImage reads it, slice by slice under the unpack
//! modes, image height and skipped images included), resized to the closest power of
//! two in each dimension the proxy accepts with an area-weighted box filter, then
//! halved with a 2×2×2 box (fewer where a dimension is already 1). Every level is sent
//! as GL_UNSIGNED_SHORT, tightly packed with alignment 2, as libGLU's 1-D builder does.

use super::GLU_INVALID_VALUE;
use super::mipmap::{
    LevelRange, check_mipmap_args, fill, glu_image_bytes, legal_levels, nearest_power,
};
use crate::gl::*;
use crate::pixel::{PixelStore, components_in_format};

/// Where the 3-D builders send their levels (glTexImage3D) and their proxy probe.
pub trait Mipmap3dSink {
    #[allow(clippy::too_many_arguments)]
    fn tex_image_3d(
        &mut self,
        level: i32,
        width: i32,
        height: i32,
        depth: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        store: &PixelStore,
    );
    /// Would a level-1 image of this size be accepted (GL_PROXY_TEXTURE_3D)?
    fn level_one_fits(&mut self, width: i32, height: i32, depth: i32) -> bool;
}

fn log2_or_minus_one(v: i32) -> i32 {
    if v > 0 && (v as u32).is_power_of_two() {
        v.trailing_zeros() as i32
    } else {
        -1
    }
}

/// The closest powers of two, halved together until the proxy accepts level 1.
pub fn closest_fit_3d(w: i32, h: i32, d: i32, sink: &mut dyn Mipmap3dSink) -> (i32, i32, i32) {
    let np = |v: i32| nearest_power(v.max(1) as u32).unwrap_or(1).min(1 << 30) as i32;
    let (mut w, mut h, mut d) = (np(w), np(h), np(d));
    loop {
        let half = |v: i32| if v > 1 { v >> 1 } else { v };
        if sink.level_one_fits(half(w), half(h), half(d)) || (w, h, d) == (1, 1, 1) {
            return (w, h, d);
        }
        (w, h, d) = (half(w), half(h), half(d));
    }
}

/// The caller's `w × h × d` image as 16-bit components, `c` per texel.
fn read_volume(
    w: usize,
    h: usize,
    d: usize,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    unpack: &PixelStore,
) -> Vec<u16> {
    // One slice's stride: the row size times the image height, by GLU's row rules.
    let flat = PixelStore {
        skip_rows: 0,
        skip_pixels: 0,
        ..*unpack
    };
    let row = glu_image_bytes(w as i32, 2, format, type_, &flat).unwrap_or(0)
        - glu_image_bytes(w as i32, 1, format, type_, &flat).unwrap_or(0);
    let rows = if unpack.image_height > 0 {
        unpack.image_height as usize
    } else {
        h
    };
    let stride = row * rows;
    let mut out = Vec::new();
    for z in 0..d {
        let start = (unpack.skip_images.max(0) as usize + z) * stride;
        let slice = data.get(start..).unwrap_or(&[]);
        out.extend(fill(w, h, format, type_, slice, unpack));
    }
    out
}

/// Area weights of source cells for each of `nout` output cells along one axis.
fn box_weights(nin: usize, nout: usize) -> Vec<Vec<(usize, f64)>> {
    let s = nin as f64 / nout as f64;
    (0..nout)
        .map(|o| {
            let (lo, hi) = (o as f64 * s, (o as f64 + 1.0) * s);
            let mut v = Vec::new();
            let mut i = lo.floor() as usize;
            while (i as f64) < hi && i < nin {
                let a = (i as f64).max(lo);
                let b = ((i + 1) as f64).min(hi);
                if b > a {
                    v.push((i, (b - a) / s));
                }
                i += 1;
            }
            v
        })
        .collect()
}

/// Resizes `c`-component volume `src` from `from` to `to` texels with a box filter.
pub fn scale_volume(c: usize, src: &[u16], from: [usize; 3], to: [usize; 3]) -> Vec<u16> {
    let mut cur: Vec<f64> = src.iter().map(|&v| v as f64).collect();
    let mut dims = from;
    for axis in 0..3 {
        if dims[axis] == to[axis] {
            continue;
        }
        let wts = box_weights(dims[axis], to[axis]);
        let mut nd = dims;
        nd[axis] = to[axis];
        let mut next = vec![0.0; nd[0] * nd[1] * nd[2] * c];
        let idx = |d: [usize; 3], x: usize, y: usize, z: usize| ((z * d[1] + y) * d[0] + x) * c;
        for z in 0..nd[2] {
            for y in 0..nd[1] {
                for x in 0..nd[0] {
                    let o = [x, y, z][axis];
                    let t = idx(nd, x, y, z);
                    for &(i, wgt) in &wts[o] {
                        let mut p = [x, y, z];
                        p[axis] = i;
                        let s = idx(dims, p[0], p[1], p[2]);
                        for k in 0..c {
                            next[t + k] += wgt * cur[s + k];
                        }
                    }
                }
            }
        }
        cur = next;
        dims = nd;
    }
    cur.iter().map(|&v| (v + 0.5).min(65535.0) as u16).collect()
}

/// Halves a volume in every dimension above 1, averaging 2, 4 or 8 texels (rounded).
pub fn halve_volume(c: usize, src: &[u16], dims: [usize; 3]) -> Vec<u16> {
    let nd = dims.map(|v| (v / 2).max(1));
    let step = dims.map(|v| if v > 1 { 2 } else { 1 });
    let n = step[0] * step[1] * step[2];
    let mut out = Vec::with_capacity(nd[0] * nd[1] * nd[2] * c);
    for z in 0..nd[2] {
        for y in 0..nd[1] {
            for x in 0..nd[0] {
                for k in 0..c {
                    let mut sum = 0u32;
                    for dz in 0..step[2] {
                        for dy in 0..step[1] {
                            for dx in 0..step[0] {
                                let (sx, sy, sz) =
                                    (x * step[0] + dx, y * step[1] + dy, z * step[2] + dz);
                                sum += src[((sz * dims[1] + sy) * dims[0] + sx) * c + k] as u32;
                            }
                        }
                    }
                    out.push(((sum + n as u32 / 2) / n as u32) as u16);
                }
            }
        }
    }
    out
}

/// gluBuild3DMipmaps without a context.
#[allow(clippy::too_many_arguments)]
pub fn build_3d_mipmaps(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    unpack: &PixelStore,
    sink: &mut dyn Mipmap3dSink,
) -> Result<(), GLenum> {
    check_mipmap_args(format, type_)?;
    if width < 1 || height < 1 || depth < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    let (nw, nh, nd) = closest_fit_3d(width, height, depth, sink);
    let levels = log2_or_minus_one(nw)
        .max(log2_or_minus_one(nh))
        .max(log2_or_minus_one(nd));
    let lv = LevelRange {
        user: 0,
        base: 0,
        max: levels,
    };
    build_3d_core(
        [width, height, depth],
        [nw, nh, nd],
        format,
        type_,
        data,
        unpack,
        lv,
        sink,
    );
    Ok(())
}

/// gluBuild3DMipmapLevels without a context: no resizing, the image is level
/// `lv.user`, levels `lv.base..=lv.max` are sent; GLU_INVALID_VALUE unless
/// `user <= base <= max <= user + log2(largest dimension)`.
#[allow(clippy::too_many_arguments)]
pub fn build_3d_mipmap_levels(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    lv: LevelRange,
    data: &[u8],
    unpack: &PixelStore,
    sink: &mut dyn Mipmap3dSink,
) -> Result<(), GLenum> {
    check_mipmap_args(format, type_)?;
    if width < 1 || height < 1 || depth < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    let total = log2_or_minus_one(width)
        .max(log2_or_minus_one(height))
        .max(log2_or_minus_one(depth))
        + lv.user;
    if !legal_levels(lv.user, lv.base, lv.max, total) {
        return Err(GLU_INVALID_VALUE);
    }
    let size = [width, height, depth];
    build_3d_core(size, size, format, type_, data, unpack, lv, sink);
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn build_3d_core(
    size: [i32; 3],
    fit: [i32; 3],
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    unpack: &PixelStore,
    lv: LevelRange,
    sink: &mut dyn Mipmap3dSink,
) {
    let c = components_in_format(format).unwrap_or(1);
    let levels = fit.iter().map(|&v| log2_or_minus_one(v)).max().unwrap_or(0) + lv.user;
    let store = PixelStore {
        alignment: 2,
        ..PixelStore::packed()
    };
    let from = size.map(|v| v as usize);
    let mut dims = fit.map(|v| v as usize);
    let mut img = read_volume(from[0], from[1], from[2], format, type_, data, unpack);
    if from != dims {
        img = scale_volume(c, &img, from, dims);
    }
    for level in lv.user..=levels {
        if level > lv.user {
            img = halve_volume(c, &img, dims);
            dims = dims.map(|v| (v / 2).max(1));
        }
        if lv.base <= level && level <= lv.max {
            let bytes: Vec<u8> = img.iter().flat_map(|v| v.to_ne_bytes()).collect();
            let [w, h, d] = dims.map(|v| v as i32);
            sink.tex_image_3d(level, w, h, d, format, GL_UNSIGNED_SHORT, &bytes, &store);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Log {
        levels: Vec<(i32, [i32; 3], Vec<u16>)>,
        max_fit: i32,
    }

    impl Mipmap3dSink for Log {
        fn tex_image_3d(
            &mut self,
            level: i32,
            w: i32,
            h: i32,
            d: i32,
            _format: GLenum,
            type_: GLenum,
            data: &[u8],
            store: &PixelStore,
        ) {
            assert_eq!((type_, store.alignment), (GL_UNSIGNED_SHORT, 2));
            let v = data
                .chunks(2)
                .map(|b| u16::from_ne_bytes([b[0], b[1]]))
                .collect();
            self.levels.push((level, [w, h, d], v));
        }
        fn level_one_fits(&mut self, w: i32, h: i32, d: i32) -> bool {
            self.max_fit == 0 || w.max(h).max(d) <= self.max_fit
        }
    }

    #[test]
    fn power_of_two_volume_halves_to_one_texel() {
        // 4×2×2 luminance bytes 0..16: level 0 is the bytes widened (v * 257).
        let data: Vec<u8> = (0..16).map(|v| v * 16).collect();
        let mut log = Log::default();
        let unpack = PixelStore {
            alignment: 1,
            ..PixelStore::default()
        };
        build_3d_mipmaps(
            4,
            2,
            2,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            &data,
            &unpack,
            &mut log,
        )
        .unwrap();
        let sizes: Vec<(i32, [i32; 3])> = log.levels.iter().map(|l| (l.0, l.1)).collect();
        assert_eq!(sizes, vec![(0, [4, 2, 2]), (1, [2, 1, 1]), (2, [1, 1, 1])]);
        let l0: Vec<u16> = data.iter().map(|&v| v as u16 * 257).collect();
        assert_eq!(log.levels[0].2, l0);
        // Level 1 texel x averages x = 2x, 2x+1 over both rows and slices.
        let avg = |xs: &[usize]| {
            let s: u32 = xs.iter().map(|&i| l0[i] as u32).sum();
            ((s + 4) / 8) as u16
        };
        assert_eq!(
            log.levels[1].2,
            vec![
                avg(&[0, 1, 4, 5, 8, 9, 12, 13]),
                avg(&[2, 3, 6, 7, 10, 11, 14, 15])
            ]
        );
    }

    #[test]
    fn resizing_keeps_a_constant_volume_and_honours_the_proxy() {
        let data = vec![200u8; 3 * 5 * 3 * 3];
        let unpack = PixelStore {
            alignment: 1,
            ..PixelStore::default()
        };
        let mut log = Log {
            max_fit: 2,
            ..Log::default()
        };
        build_3d_mipmaps(5, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, &data, &unpack, &mut log).unwrap();
        // nearest powers 4×4×4; level one must be ≤ 2: 4×4×4 fits (its level 1 is 2).
        assert_eq!(log.levels[0].1, [4, 4, 4]);
        assert_eq!(log.levels.len(), 3);
        for (_, _, v) in &log.levels {
            assert!(v.iter().all(|&x| x == 200 * 257));
        }
        let mut small = Log {
            max_fit: 1,
            ..Log::default()
        };
        build_3d_mipmaps(
            5,
            3,
            3,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            &data,
            &unpack,
            &mut small,
        )
        .unwrap();
        assert_eq!(small.levels[0].1, [2, 2, 2]);
    }

    #[test]
    fn image_height_and_skip_images_select_the_slices() {
        // 2×1×2 luminance, slices 3 rows apart (image height 3), one slice skipped.
        let mut data = vec![0u8; 2 * 3 * 3];
        data[6] = 10;
        data[7] = 20;
        data[12] = 30;
        data[13] = 40;
        let unpack = PixelStore {
            alignment: 1,
            image_height: 3,
            skip_images: 1,
            ..PixelStore::default()
        };
        let mut log = Log::default();
        let lv = LevelRange {
            user: 0,
            base: 0,
            max: 0,
        };
        build_3d_mipmap_levels(
            2,
            1,
            2,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            lv,
            &data,
            &unpack,
            &mut log,
        )
        .unwrap();
        assert_eq!(
            log.levels[0].2,
            vec![10 * 257, 20 * 257, 30 * 257, 40 * 257]
        );
    }

    #[test]
    fn levels_ranges_and_bad_input() {
        let data = vec![0u8; 4096];
        let d = PixelStore::default();
        let mut log = Log::default();
        let lv = |user, base, max| LevelRange { user, base, max };
        build_3d_mipmap_levels(
            8,
            4,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            lv(1, 2, 3),
            &data,
            &d,
            &mut log,
        )
        .unwrap();
        let sizes: Vec<(i32, [i32; 3])> = log.levels.iter().map(|l| (l.0, l.1)).collect();
        assert_eq!(sizes, vec![(2, [4, 2, 1]), (3, [2, 1, 1])]);
        let bad = |r: Result<(), GLenum>| r.unwrap_err();
        let e = bad(build_3d_mipmap_levels(
            8,
            4,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            lv(0, 0, 4),
            &data,
            &d,
            &mut log,
        ));
        assert_eq!(e, GLU_INVALID_VALUE);
        let e = bad(build_3d_mipmap_levels(
            6,
            3,
            3,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            lv(0, 0, 0),
            &data,
            &d,
            &mut log,
        ));
        assert_eq!(e, GLU_INVALID_VALUE);
        let e = bad(build_3d_mipmaps(
            4,
            0,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &data,
            &d,
            &mut log,
        ));
        assert_eq!(e, GLU_INVALID_VALUE);
        let e = bad(build_3d_mipmaps(
            4,
            4,
            2,
            0x1234,
            GL_UNSIGNED_BYTE,
            &data,
            &d,
            &mut log,
        ));
        assert_eq!(e, super::super::GLU_INVALID_ENUM);
        let e = bad(build_3d_mipmaps(
            4,
            4,
            2,
            GL_RGBA,
            GL_UNSIGNED_SHORT_5_6_5,
            &data,
            &d,
            &mut log,
        ));
        assert_eq!(e, super::super::GLU_INVALID_OPERATION);
    }

    #[test]
    fn box_weights_sum_to_one() {
        for (a, b) in [(5, 4), (3, 8), (7, 2), (1, 4), (4, 1)] {
            for w in box_weights(a, b) {
                let s: f64 = w.iter().map(|x| x.1).sum();
                assert!((s - 1.0).abs() < 1e-12, "{a}->{b}: {s}");
            }
        }
    }
}
