use super::mipmap::*;
use super::*;
use crate::pixel::{PixelStore, unpack_rgba};

/// Outputs of Mesa's libGLU (SGI GLU 9.0) under OSMesa for the inputs below, made by
/// `testdata/glu_ref.c`.
const MESA: &str = include_str!("testdata/mesa_glu_ref.txt");

fn reference(name: &str) -> Vec<u8> {
    let line = MESA
        .lines()
        .find(|l| l.starts_with(&format!("{name}: ")))
        .unwrap_or_else(|| panic!("no reference {name}"));
    line[name.len() + 2..]
        .split(',')
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().unwrap())
        .collect()
}

fn pattern(n: usize) -> Vec<u8> {
    (0..n).map(|i| ((i * 37 + 11) % 256) as u8).collect()
}

#[test]
fn scale_image_matches_mesa_glu() {
    let d = PixelStore::default();
    for (name, fmt, comps, wi, hi, wo, ho) in [
        ("s_rgb_5x3_8x4", GL_RGB, 3, 5, 3, 8, 4),
        ("s_rgb_7x5_3x2", GL_RGB, 3, 7, 5, 3, 2),
        ("s_rgba_4x4_2x2", GL_RGBA, 4, 4, 4, 2, 2),
        ("s_la_3x3_5x2", GL_LUMINANCE_ALPHA, 2, 3, 3, 5, 2),
        ("s_l_9x1_4x3", GL_LUMINANCE, 1, 9, 1, 4, 3),
    ] {
        let input = pattern(4096);
        let want = reference(name);
        let mut out = vec![0xEEu8; want.len()];
        scale_image(
            fmt,
            wi,
            hi,
            GL_UNSIGNED_BYTE,
            &input,
            wo,
            ho,
            GL_UNSIGNED_BYTE,
            &mut out,
            &d,
            &d,
        )
        .unwrap();
        // Compare the groups only (row padding is untouched, 0xEE on both sides).
        let row = wo as usize * comps;
        let padded = row.div_ceil(4) * 4;
        for y in 0..ho as usize {
            assert_eq!(
                &out[y * padded..y * padded + row],
                &want[y * padded..y * padded + row],
                "{name} row {y}"
            );
        }
    }
}

/// Records what gluBuild2DMipmaps would upload, as RGBA bytes.
#[derive(Default)]
struct Recorder {
    levels: Vec<(i32, i32, i32, Vec<u8>)>,
    max_fit: i32,
}

impl MipmapSink for Recorder {
    fn tex_image_2d(
        &mut self,
        level: i32,
        w: i32,
        h: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        store: &PixelStore,
    ) {
        let px = unpack_rgba(w, h, 1, format, type_, data, &store.for_2d()).unwrap();
        let bytes = px
            .iter()
            .flat_map(|p| p.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8))
            .collect();
        self.levels.push((level, w, h, bytes));
    }
    fn level_one_fits(&mut self, w: i32, h: i32) -> bool {
        w <= self.max_fit && h <= self.max_fit
    }
}

#[test]
fn build_2d_mipmaps_matches_mesa_glu() {
    for (name, fmt, w, h) in [
        ("m_rgba_5x3", GL_RGBA, 5, 3),
        ("m_rgba_8x2", GL_RGBA, 8, 2),
        ("m_rgb_6x6", GL_RGB, 6, 6),
        ("m_rgba_3x7", GL_RGBA, 3, 7),
        ("m_l_13x10", GL_LUMINANCE, 13, 10),
    ] {
        let input = pattern(8192);
        let mut rec = Recorder {
            max_fit: 8192,
            ..Default::default()
        };
        build_2d_mipmaps(
            w,
            h,
            fmt,
            GL_UNSIGNED_BYTE,
            &input,
            &PixelStore::default(),
            16384,
            &mut rec,
        )
        .unwrap();
        let mut expected = 0;
        for (level, lw, lh, bytes) in &rec.levels {
            let want = reference(&format!("{name}_L{level}_{lw}x{lh}"));
            assert_eq!(bytes, &want, "{name} level {level}");
            expected += 1;
        }
        let refs = MESA
            .lines()
            .filter(|l| l.starts_with(&format!("{name}_L")))
            .count();
        assert_eq!(expected, refs, "{name}: level count");
    }
}

#[test]
fn halving_and_scaling_by_hand() {
    let mut rec = Recorder {
        max_fit: 64,
        ..Default::default()
    };
    // 2×2 luminance: (10+20+30+41+2)/4 = 25; a 2×1 strip then 1×1 truncates (a+b)/2.
    build_2d_mipmaps(
        2,
        2,
        GL_LUMINANCE,
        GL_UNSIGNED_BYTE,
        &[10, 20, 0, 0, 30, 41],
        &PixelStore::default(),
        64,
        &mut rec,
    )
    .unwrap();
    assert_eq!(rec.levels.len(), 2);
    assert_eq!(rec.levels[1].3, vec![25, 25, 25, 255]);
    let mut rec = Recorder {
        max_fit: 64,
        ..Default::default()
    };
    build_2d_mipmaps(
        4,
        1,
        GL_LUMINANCE,
        GL_UNSIGNED_BYTE,
        &[0, 9, 100, 201],
        &PixelStore::packed(),
        64,
        &mut rec,
    )
    .unwrap();
    let l: Vec<Vec<u8>> = rec
        .levels
        .iter()
        .map(|l| l.3.iter().step_by(4).copied().collect())
        .collect();
    assert_eq!(l, vec![vec![0, 9, 100, 201], vec![4, 150], vec![77]]);
    // A proxy that accepts at most 8 at level 1: 64×40 → 64×32 → … → 16×8.
    let mut rec = Recorder {
        max_fit: 8,
        ..Default::default()
    };
    assert_eq!(closest_fit(64, 40, 1024, &mut rec), (16, 8));
    assert_eq!(closest_fit(5, 3, 1024, &mut rec), (4, 4));
    // gluScaleImage of float data: 2×1 → 1×1 averages in 16-bit steps.
    let f: Vec<u8> = [0.0f32, 1.0].iter().flat_map(|v| v.to_ne_bytes()).collect();
    let mut out = [0u8; 4];
    scale_image(
        GL_LUMINANCE,
        2,
        1,
        GL_FLOAT,
        &f,
        1,
        1,
        GL_FLOAT,
        &mut out,
        &PixelStore::default(),
        &PixelStore::default(),
    )
    .unwrap();
    let v = f32::from_ne_bytes(out);
    assert!((v - 0.5).abs() < 1e-4, "{v}");
}

#[test]
fn argument_errors() {
    let d = PixelStore::default();
    let mut out = [0u8; 16];
    let s = |fmt, wi, hi, ti, to, out: &mut [u8]| {
        scale_image(fmt, wi, hi, ti, &[0; 16], 2, 2, to, out, &d, &d)
    };
    assert_eq!(
        s(GL_RGBA, 0, 2, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, &mut out),
        Ok(()),
        "zero size: nothing, no error"
    );
    assert_eq!(
        s(GL_RGBA, -1, 2, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, &mut out),
        Err(GLU_INVALID_VALUE)
    );
    assert_eq!(
        s(
            GL_TEXTURE_2D,
            1,
            2,
            GL_UNSIGNED_BYTE,
            GL_UNSIGNED_BYTE,
            &mut out
        ),
        Err(GLU_INVALID_ENUM)
    );
    assert_eq!(
        s(GL_RGBA, 1, 2, GL_DOUBLE, GL_UNSIGNED_BYTE, &mut out),
        Err(GLU_INVALID_ENUM)
    );
    assert_eq!(
        s(
            GL_RGBA,
            1,
            2,
            GL_UNSIGNED_SHORT_5_6_5,
            GL_UNSIGNED_BYTE,
            &mut out
        ),
        Err(GLU_INVALID_OPERATION)
    );
    let mut rec = Recorder::default();
    let b =
        |fmt, ty, w, h, rec: &mut Recorder| build_2d_mipmaps(w, h, fmt, ty, &[0; 64], &d, 64, rec);
    assert_eq!(
        b(GL_RGBA, GL_UNSIGNED_BYTE, 0, 4, &mut rec),
        Err(GLU_INVALID_VALUE)
    );
    assert_eq!(
        b(GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 4, 4, &mut rec),
        Err(GLU_INVALID_ENUM)
    );
    assert_eq!(
        b(GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, 4, 4, &mut rec),
        Err(GLU_INVALID_OPERATION)
    );
    assert!(rec.levels.is_empty());
}

#[test]
fn packed_types_round_trip_through_scaling() {
    // 5_6_5 halving keeps a flat colour flat.
    let px = 0xF81Fu16; // magenta
    let data: Vec<u8> = std::iter::repeat_n(px.to_ne_bytes(), 4).flatten().collect();
    let mut rec = Recorder {
        max_fit: 64,
        ..Default::default()
    };
    build_2d_mipmaps(
        2,
        2,
        GL_RGB,
        GL_UNSIGNED_SHORT_5_6_5,
        &data,
        &PixelStore::default(),
        64,
        &mut rec,
    )
    .unwrap();
    assert_eq!(rec.levels[1].3, vec![255, 0, 255, 255]);
    let mut out = [0u8; 8];
    scale_image(
        GL_RGBA,
        2,
        1,
        GL_UNSIGNED_BYTE,
        &[255, 0, 0, 255, 0, 0, 255, 255],
        1,
        1,
        GL_UNSIGNED_SHORT_4_4_4_4,
        &mut out,
        &PixelStore::default(),
        &PixelStore::default(),
    )
    .unwrap();
    let v = u16::from_ne_bytes([out[0], out[1]]);
    // (65535 + 0 + ½)/2 = 32767 in 16 bits; 32767/65535·15 + ½ truncates to 7.
    assert_eq!(v >> 12, 7);
    assert_eq!(v & 0xf, 0xf);
}

#[test]
fn strings_and_matrices() {
    assert_eq!(error_string(GLU_INVALID_ENUM), Some(c"invalid enumerant"));
    assert_eq!(error_string(GL_OUT_OF_MEMORY), Some(c"out of memory"));
    assert_eq!(error_string(GL_NO_ERROR), Some(c"no error"));
    assert!(error_string(GLU_NURBS_ERROR37).is_some());
    assert_eq!(
        error_string(GLU_NURBS_ERROR1),
        Some(c"spline order un-supported")
    );
    assert!(error_string(GLU_TESS_ERROR1).is_some());
    assert_eq!(error_string(12345), None);
    assert_eq!(
        get_string(GLU_VERSION).map(|s| &s.to_bytes()[..3]),
        Some(&b"1.3"[..])
    );
    assert_eq!(
        get_string(GLU_EXTENSIONS),
        Some(c"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess")
    );
    assert_eq!(get_string(GL_VERSION), None);
    // Same pointer every call: static strings.
    assert_eq!(
        gluErrorString(GLU_INVALID_VALUE),
        gluErrorString(GLU_INVALID_VALUE)
    );
    assert!(gluGetString(0).is_null());
    assert!(check_extension(b"GL_ARB_a", b"GL_ARB_ab GL_ARB_a GL_X"));
    assert!(!check_extension(b"GL_ARB_a", b"GL_ARB_ab GL_X"));
    assert!(!check_extension(b"", b"GL_X"));
    let m = perspective_matrix(90.0, 2.0, 1.0, 3.0).unwrap();
    assert!((m[0] - 0.5).abs() < 1e-12 && (m[5] - 1.0).abs() < 1e-12);
    assert_eq!((m[10], m[11], m[14], m[15]), (-2.0, -1.0, -3.0, 0.0));
    assert!(perspective_matrix(90.0, 0.0, 1.0, 3.0).is_none());
    assert!(perspective_matrix(0.0, 1.0, 1.0, 3.0).is_none());
    assert!(perspective_matrix(60.0, 1.0, 2.0, 2.0).is_none());
    // Looking down −z from the origin is the identity rotation.
    let l = look_at_matrix(0.0, 0.0, 0.0, 0.0, 0.0, -5.0, 0.0, 1.0, 0.0);
    assert_eq!(
        l,
        [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0
        ]
    );
    // Looking down +x: forward (1,0,0), side (0,0,1)... column-major.
    let l = look_at_matrix(0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    assert_eq!((l[0], l[4], l[8]), (0.0, 0.0, 1.0));
    assert_eq!((l[2], l[6], l[10]), (-1.0, 0.0, 0.0));
    // Degenerate input never panics.
    let _ = look_at_matrix(1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0);
    assert_eq!(nearest_power(3), Some(4));
    assert_eq!(nearest_power(5), Some(4));
    assert_eq!(nearest_power(6), Some(8));
    assert_eq!(nearest_power(12), Some(16));
    assert_eq!(nearest_power(10), Some(8));
    assert_eq!(nearest_power(0), None);
    assert!(nearest_power(u32::MAX).is_some(), "saturates, no overflow");
    assert_eq!(
        glu_image_bytes(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &PixelStore::default()),
        Some(21)
    );
    assert_eq!(
        glu_image_bytes(10, 2, GL_RGB, GL_BITMAP, &PixelStore::packed()),
        Some(4 + 4)
    );
}

/// What Mesa's libGLU sends to the GL for gluBuild1DMipmaps and the *MipmapLevels
/// calls, logged by `testdata/glu_mipmap_log.c` (level, size, format, type, a hash of
/// each row as the unpack alignment lays it out).
const MESA_LEVELS: &str = include_str!("testdata/mesa_mipmap_levels.txt");

fn fnv(bytes: &[u8]) -> u64 {
    let mut h = 0xcbf29ce484222325u64;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

fn group_bytes(format: GLenum, type_: GLenum) -> usize {
    let c = crate::pixel::components_in_format(format).unwrap_or(1);
    let s = crate::pixel::bytes_per_element(type_).unwrap_or(1);
    if crate::pixel::is_packed_type(type_) {
        s
    } else {
        c * s
    }
}

#[derive(Default)]
struct LevelLog(Vec<String>);

impl MipmapSink for LevelLog {
    fn tex_image_2d(
        &mut self,
        level: i32,
        width: i32,
        height: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        store: &PixelStore,
    ) {
        let n = width as usize * group_bytes(format, type_);
        let row = n.next_multiple_of(store.alignment as usize);
        let mut h = 0u64;
        for y in 0..height as usize {
            h = h
                .wrapping_mul(31)
                .wrapping_add(fnv(&data[y * row..y * row + n]));
        }
        self.0.push(format!(
            "2D {level} {width} {height} {format} {type_} {h:016x}"
        ));
    }
    fn level_one_fits(&mut self, _: i32, _: i32) -> bool {
        true
    }
}

impl Mipmap1dSink for LevelLog {
    fn tex_image_1d(
        &mut self,
        level: i32,
        width: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        _store: &PixelStore,
    ) {
        let n = width as usize * group_bytes(format, type_);
        self.0.push(format!(
            "1D {level} {width} {format} {type_} {:016x}",
            fnv(&data[..n])
        ));
    }
    fn level_one_fits(&mut self, _: i32) -> bool {
        true
    }
}

#[test]
fn build_1d_mipmaps_and_levels_match_mesa_glu() {
    let img = pattern(65536);
    let d = PixelStore::default();
    let ft = [
        (GL_RGB, GL_UNSIGNED_BYTE),
        (GL_RGBA, GL_UNSIGNED_BYTE),
        (GL_LUMINANCE, GL_UNSIGNED_SHORT),
        (GL_BGRA, GL_UNSIGNED_BYTE),
        (GL_RGB, GL_UNSIGNED_SHORT_5_6_5),
        (GL_RGBA, GL_FLOAT),
    ];
    let code = |r: Result<(), GLenum>| r.err().unwrap_or(0);
    let mut log = LevelLog::default();
    for (k, &(f, t)) in ft.iter().enumerate() {
        for w in [1, 5, 8, 13, 64] {
            log.0.push(format!("# b1 {k} {w}"));
            let r = build_1d_mipmaps(w, f, t, &img, &d, &mut log);
            log.0.push(format!("= {}", code(r)));
        }
    }
    for (k, &(f, t)) in ft.iter().enumerate() {
        log.0.push(format!("# l1 {k}"));
        let lv = LevelRange {
            user: 2,
            base: 3,
            max: 5,
        };
        let r = build_1d_mipmap_levels(16, f, t, lv, &img, &d, &mut log);
        log.0.push(format!("= {}", code(r)));
        log.0.push(format!("# l2 {k}"));
        let lv = LevelRange {
            user: 1,
            base: 2,
            max: 4,
        };
        let r = build_2d_mipmap_levels(16, 4, f, t, lv, &img, &d, &mut log);
        log.0.push(format!("= {}", code(r)));
    }
    log.0.push("# bad".into());
    let lv = |user, base, max| LevelRange { user, base, max };
    for r in [
        build_1d_mipmap_levels(
            12,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            lv(0, 0, 0),
            &img,
            &d,
            &mut log,
        ),
        build_1d_mipmap_levels(
            16,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            lv(0, 1, 5),
            &img,
            &d,
            &mut log,
        ),
        build_2d_mipmap_levels(
            16,
            16,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            lv(2, 1, 3),
            &img,
            &d,
            &mut log,
        ),
        build_1d_mipmaps(0, GL_RGB, GL_UNSIGNED_BYTE, &img, &d, &mut log),
        build_1d_mipmaps(4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, &img, &d, &mut log),
    ] {
        log.0.push(format!("= {}", code(r)));
    }
    let want: Vec<&str> = MESA_LEVELS.lines().collect();
    assert_eq!(log.0.len(), want.len());
    // Two 1-D cases are compared by level, size and type only. Packed pixels: libGLU's
    // 1-D builder resizes and halves them as if they had one component
    // (elements_per_group counts a packed group as 1) and uploads uninitialised memory
    // for the others; softgl filters every component. Floats: the byte pattern makes
    // NaNs and huge values, which libGLU converts with C's undefined float-to-integer
    // cast; softgl's conversion saturates.
    let mut case = "";
    let mut mismatches = Vec::new();
    for (k, (got, want)) in log.0.iter().zip(want).enumerate() {
        if want.starts_with('#') {
            case = want;
        }
        let loose = ["# b1 4 ", "# b1 5 ", "# l1 4", "# l1 5"]
            .iter()
            .any(|c| case.starts_with(c));
        let (g, w) = if loose && want.starts_with("1D") {
            (&got[..got.len() - 17], &want[..want.len() - 17])
        } else {
            (got.as_str(), want)
        };
        if g != w {
            mismatches.push(format!("line {}: {got} != {want}", k + 1));
        }
    }
    assert!(mismatches.is_empty(), "{mismatches:#?}");
}

#[test]
fn legal_levels_rules() {
    assert!(legal_levels(0, 0, 4, 4));
    assert!(legal_levels(1, 2, 3, 5));
    assert!(!legal_levels(2, 1, 3, 5)); // base below user
    assert!(!legal_levels(0, 3, 2, 5)); // max below base
    assert!(!legal_levels(0, 0, 6, 5)); // max past the last level
    assert!(!legal_levels(-1, -1, 0, 5)); // negative base
}

#[test]
fn build_exports_refuse_bad_input_before_touching_the_gl() {
    let img = pattern(256);
    let p = img.as_ptr() as *const std::ffi::c_void;
    let null = std::ptr::null();
    let (t1, t2) = (GL_TEXTURE_1D, GL_TEXTURE_2D);
    let (rgb, ub) = (GL_RGB, GL_UNSIGNED_BYTE);
    // SAFETY: `p` points to 256 readable bytes, more than any call here reads; NULL is
    // refused before any read.
    unsafe {
        assert_eq!(
            gluBuild1DMipmaps(t1, 3, 0, rgb, ub, p),
            GLU_INVALID_VALUE as GLint
        );
        assert_eq!(
            gluBuild1DMipmaps(t1, 3, 4, rgb, ub, null),
            GLU_INVALID_VALUE as GLint
        );
        assert_eq!(
            gluBuild1DMipmaps(t1, 3, 4, 0x1234, ub, p),
            GLU_INVALID_ENUM as GLint
        );
        assert_eq!(
            gluBuild1DMipmaps(t1, 3, 4, GL_STENCIL_INDEX, ub, p),
            GLU_INVALID_ENUM as GLint
        );
        let bad = gluBuild1DMipmaps(t1, 3, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, p);
        assert_eq!(bad, GLU_INVALID_OPERATION as GLint);
        // Levels: 8 wide has levels 0..=3 above the user level.
        assert_eq!(
            gluBuild1DMipmapLevels(t1, 3, 8, rgb, ub, 0, 0, 4, p),
            GLU_INVALID_VALUE as GLint
        );
        assert_eq!(
            gluBuild1DMipmapLevels(t1, 3, 8, rgb, ub, 1, 0, 2, p),
            GLU_INVALID_VALUE as GLint
        );
        assert_eq!(
            gluBuild1DMipmapLevels(t1, 3, 6, rgb, ub, 0, 0, 0, p),
            GLU_INVALID_VALUE as GLint
        );
        let r = gluBuild2DMipmapLevels(t2, 3, 4, 4, rgb, ub, 0, 2, 1, p);
        assert_eq!(r, GLU_INVALID_VALUE as GLint);
        let r = gluBuild2DMipmapLevels(t2, 3, 4, 0, rgb, ub, 0, 0, 0, p);
        assert_eq!(r, GLU_INVALID_VALUE as GLint);
        let r = gluBuild2DMipmapLevels(t2, 3, 4, 4, rgb, GL_BITMAP + 1000, 0, 0, 0, p);
        assert_eq!(r, GLU_INVALID_ENUM as GLint);
    }
}

/// gluScaleImage by Mesa's libGLU for every GLU 1.3 type (the 1.2 packed ones
/// included) with RGB, BGR, RGBA, BGRA, LUMINANCE_ALPHA and ALPHA, 5×3 → 3×4:
/// the return code and a hash of the output buffer (`testdata/glu_scale_types.c`).
const MESA_SCALE_TYPES: &str = include_str!("testdata/mesa_scale_types.txt");

#[test]
fn scale_image_every_type_and_format_matches_mesa_glu() {
    let d = PixelStore::default();
    let mut checked = 0;
    for line in MESA_SCALE_TYPES.lines() {
        let w: Vec<&str> = line.split(' ').collect();
        let (f, t): (GLenum, GLenum) = (w[0].parse().unwrap(), w[1].parse().unwrap());
        let code: GLenum = w[2].parse().unwrap();
        let mut input = pattern(8192);
        if t == GL_FLOAT {
            for i in 0..2048 {
                let v = ((i * 37 + 11) % 256) as f32 / 255.0;
                input[4 * i..4 * i + 4].copy_from_slice(&v.to_ne_bytes());
            }
        }
        let mut out = vec![0xEEu8; 8192];
        let r = scale_image(f, 5, 3, t, &input, 3, 4, t, &mut out, &d, &d);
        assert_eq!(r.err().unwrap_or(0), code, "format {f:#x} type {t:#x}");
        assert_eq!(
            format!("{:016x}", fnv(&out[..512])),
            w[3],
            "format {f:#x} type {t:#x}"
        );
        checked += 1;
    }
    assert_eq!(checked, 19 * 6);
}

/// The builders through the GL: with a softgl context current, the levels arrive with
/// the sizes GLU chose, and the *Levels calls send only their base..=max range.
#[test]
fn build_exports_upload_the_levels_to_the_gl() {
    use crate::ffi::texture::{glBindTexture, glGenTextures, glGetTexLevelParameteriv};
    use crate::osmesa::{
        OSMESA_RGBA, OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent,
    };
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; 8 * 8 * 4];
    let width_of = |target: GLenum, level: i32| {
        let mut w = -1;
        // SAFETY: writes one GLint.
        unsafe { glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &mut w) };
        w
    };
    let img = pattern(4096);
    let p = img.as_ptr() as *const std::ffi::c_void;
    let mut tex = [0u32; 3];
    // SAFETY: `buf` outlives the context's use of it; `tex` has room for 3 names; `p`
    // points to 4096 bytes, more than any image here.
    unsafe {
        assert_eq!(
            OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
            1
        );
        glGenTextures(3, tex.as_mut_ptr());
        glBindTexture(GL_TEXTURE_1D, tex[0]);
        assert_eq!(
            gluBuild1DMipmaps(
                GL_TEXTURE_1D,
                GL_RGBA as i32,
                5,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                p
            ),
            0
        );
        let widths: Vec<i32> = (0..4).map(|l| width_of(GL_TEXTURE_1D, l)).collect();
        assert_eq!(widths, vec![4, 2, 1, 0]);
        glBindTexture(GL_TEXTURE_1D, tex[1]);
        let r = gluBuild1DMipmapLevels(
            GL_TEXTURE_1D,
            GL_RGB as i32,
            8,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            1,
            2,
            3,
            p,
        );
        assert_eq!(r, 0);
        // The image is level 1 (8 wide): levels 2 (4 wide) and 3 (2 wide) are sent.
        let widths: Vec<i32> = (0..5).map(|l| width_of(GL_TEXTURE_1D, l)).collect();
        assert_eq!(widths, vec![0, 0, 4, 2, 0]);
        glBindTexture(GL_TEXTURE_2D, tex[2]);
        let r = gluBuild2DMipmapLevels(
            GL_TEXTURE_2D,
            GL_RGBA as i32,
            4,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            0,
            1,
            2,
            p,
        );
        assert_eq!(r, 0);
        let widths: Vec<i32> = (0..3).map(|l| width_of(GL_TEXTURE_2D, l)).collect();
        assert_eq!(widths, vec![0, 2, 1]);
        // The unpack modes GLU changed are back.
        assert_eq!(get_int(GL_UNPACK_ALIGNMENT, 0), 4);
        OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    }
    OSMesaDestroyContext(ctx);
}
