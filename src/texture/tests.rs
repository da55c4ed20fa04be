use std::sync::Arc;

use super::sample::{general_only, is_fast};
use super::*;
use crate::gl::*;
use crate::pixel::PixelStore;
use crate::raster::quality::Quality;

const MAX: i32 = 2048;

fn packed() -> PixelStore {
    PixelStore::packed()
}

/// A 2D texture with level 0 from RGBA bytes.
fn tex2d(w: i32, h: i32, px: &[[u8; 4]]) -> TextureObject {
    let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
    let bytes: Vec<u8> = px.iter().flatten().copied().collect();
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        GL_RGBA as i32,
        w,
        h,
        1,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        Some(&bytes),
        &packed(),
        MAX,
    )
    .unwrap();
    o
}

fn set(o: &mut TextureObject, pname: GLenum, v: GLenum) {
    tex_parameter(o, pname, &[v as f32]).unwrap();
}

fn sampler(o: &TextureObject) -> Sampler {
    Sampler::new(&Arc::new(o.clone()), 0.0).expect("complete")
}

fn close(a: [f32; 4], b: [f32; 4], eps: f32) -> bool {
    (0..4).all(|c| (a[c] - b[c]).abs() <= eps)
}

#[track_caller]
fn assert_close(a: [f32; 4], b: [f32; 4]) {
    assert!(close(a, b, 1e-5), "{a:?} != {b:?}");
}

#[test]
fn internal_formats() {
    assert_eq!(base_internal_format(1), Some(BaseFormat::Luminance));
    assert_eq!(base_internal_format(4), Some(BaseFormat::Rgba));
    assert_eq!(
        base_internal_format(GL_RGB5_A1 as i32),
        Some(BaseFormat::Rgba)
    );
    assert_eq!(
        base_internal_format(GL_LUMINANCE6_ALPHA2 as i32),
        Some(BaseFormat::LuminanceAlpha)
    );
    assert_eq!(
        base_internal_format(GL_INTENSITY12 as i32),
        Some(BaseFormat::Intensity)
    );
    assert_eq!(
        base_internal_format(GL_R3_G3_B2 as i32),
        Some(BaseFormat::Rgb)
    );
    assert_eq!(
        base_internal_format(GL_DEPTH_COMPONENT24 as i32),
        Some(BaseFormat::DepthComponent)
    );
    assert_eq!(
        base_internal_format(GL_COMPRESSED_ALPHA as i32),
        Some(BaseFormat::Alpha)
    );
    assert_eq!(base_internal_format(0), None);
    assert_eq!(base_internal_format(5), None);
    assert_eq!(base_internal_format(-1), None);
    assert_eq!(base_internal_format(GL_BGRA as i32), None);
    assert_eq!(base_internal_format_for_copy(3), None);
    assert_eq!(
        recorded_internal_format(GL_COMPRESSED_RGB as i32),
        GL_RGB as i32
    );
}

#[test]
fn tex_image_errors() {
    let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
    let p = packed();
    let data = [0u8; 64];
    let mut call = |target, level, ifmt: GLenum, w, h, border, format, type_| {
        tex_image(
            &mut o,
            target,
            level,
            ifmt as i32,
            w,
            h,
            1,
            border,
            format,
            type_,
            Some(&data),
            &p,
            MAX,
        )
    };
    let (rgba, ub) = (GL_RGBA, GL_UNSIGNED_BYTE);
    assert_eq!(
        call(GL_TEXTURE_1D_ARRAY_LIKE, 0, rgba, 2, 2, 0, rgba, ub),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, -1, rgba, 2, 2, 0, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 12, rgba, 1, 1, 0, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 0, 0, 2, 2, 0, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, 2, 2, 2, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    // ARB_texture_non_power_of_two: any size of at least the border texels.
    assert_eq!(call(GL_TEXTURE_2D, 0, rgba, 3, 2, 0, rgba, ub), Ok(()));
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, 1, 3, 1, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, -2, 2, 0, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(call(GL_TEXTURE_2D, 0, rgba, 2, 2, 1, rgba, ub), Ok(()));
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, 4096, 1, 0, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 1, rgba, 2048, 1, 0, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, 2, 2, 0, rgba, GL_BITMAP),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, 2, 2, 0, GL_STENCIL_INDEX, ub),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        call(
            GL_TEXTURE_2D,
            0,
            rgba,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_SHORT_5_6_5
        ),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, rgba, ub),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, 2, 2, 0, GL_DEPTH_COMPONENT, ub),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        call(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, rgba, 2, 4, 0, rgba, ub),
        Err(GL_INVALID_VALUE)
    );
    // Too little data for the layout.
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, 8, 4, 0, rgba, ub),
        Err(GL_INVALID_OPERATION)
    );
    // Good ones: sizes with a border, and the null texture.
    assert_eq!(
        call(GL_TEXTURE_2D, 0, rgba, 4, 3, 1, GL_LUMINANCE, ub),
        Ok(())
    );
    assert_eq!(call(GL_TEXTURE_2D, 0, rgba, 0, 0, 0, rgba, ub), Ok(()));
    assert_eq!(call(GL_TEXTURE_2D, 11, rgba, 1, 1, 0, rgba, ub), Ok(()));
    // 1D ignores height, 3D needs depth within MAX.
    let mut o1 = TextureObject::with_target(2, GL_TEXTURE_1D);
    assert_eq!(
        tex_image(
            &mut o1,
            GL_TEXTURE_1D,
            0,
            3,
            4,
            77,
            9,
            0,
            GL_RGB,
            ub,
            None,
            &p,
            MAX
        ),
        Ok(())
    );
    assert_eq!(o1.image(0, 0).unwrap().height, 1);
    let mut o3 = TextureObject::with_target(3, GL_TEXTURE_3D);
    assert_eq!(
        tex_image(
            &mut o3,
            GL_TEXTURE_3D,
            0,
            3,
            2,
            2,
            -3,
            0,
            GL_RGB,
            ub,
            None,
            &p,
            256
        ),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        tex_image(
            &mut o3,
            GL_TEXTURE_3D,
            0,
            GL_DEPTH_COMPONENT as i32,
            2,
            2,
            2,
            0,
            GL_DEPTH_COMPONENT,
            ub,
            None,
            &p,
            256
        ),
        Err(GL_INVALID_OPERATION)
    );
}

// Not a target softgl has (EXT_texture_array's TEXTURE_1D_ARRAY; the rectangle
// target this test once used is ARB_texture_rectangle's now).
const GL_TEXTURE_1D_ARRAY_LIKE: GLenum = 0x8C18;

#[test]
fn proxies() {
    let mut px = TextureObject::with_target(0, GL_PROXY_TEXTURE_2D);
    let p = packed();
    let ub = GL_UNSIGNED_BYTE;
    tex_image(
        &mut px,
        GL_PROXY_TEXTURE_2D,
        0,
        GL_RGB5 as i32,
        64,
        32,
        1,
        0,
        GL_RGB,
        ub,
        None,
        &p,
        MAX,
    )
    .unwrap();
    let q = |o: &TextureObject, pname| {
        get_tex_level_parameter(o, GL_PROXY_TEXTURE_2D, 0, pname, MAX).unwrap()
    };
    assert_eq!(q(&px, GL_TEXTURE_WIDTH), 64);
    assert_eq!(q(&px, GL_TEXTURE_RED_SIZE), 5);
    assert_eq!(q(&px, GL_TEXTURE_INTERNAL_FORMAT), GL_RGB5 as i32);
    // Does not fit: no error, state zeroed.
    tex_image(
        &mut px,
        GL_PROXY_TEXTURE_2D,
        0,
        GL_RGB as i32,
        4096,
        32,
        1,
        0,
        GL_RGB,
        ub,
        None,
        &p,
        MAX,
    )
    .unwrap();
    assert_eq!(q(&px, GL_TEXTURE_WIDTH), 0);
    assert_eq!(q(&px, GL_TEXTURE_RED_SIZE), 0);
    // Level 1 must fit in max >> 1 (what GLU's closestFit probes).
    tex_image(
        &mut px,
        GL_PROXY_TEXTURE_2D,
        1,
        4,
        1024,
        1024,
        1,
        0,
        GL_RGBA,
        ub,
        None,
        &p,
        MAX,
    )
    .unwrap();
    assert_eq!(
        get_tex_level_parameter(&px, GL_PROXY_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, MAX),
        Ok(1024)
    );
    tex_image(
        &mut px,
        GL_PROXY_TEXTURE_2D,
        1,
        4,
        2048,
        2048,
        1,
        0,
        GL_RGBA,
        ub,
        None,
        &p,
        MAX,
    )
    .unwrap();
    assert_eq!(
        get_tex_level_parameter(&px, GL_PROXY_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, MAX),
        Ok(0)
    );
    // Bad arguments are still errors for proxies.
    assert_eq!(
        tex_image(
            &mut px,
            GL_PROXY_TEXTURE_2D,
            0,
            4,
            -3,
            4,
            1,
            0,
            GL_RGBA,
            ub,
            None,
            &p,
            MAX
        ),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        tex_sub_image(
            &mut px,
            GL_PROXY_TEXTURE_2D,
            0,
            0,
            0,
            0,
            1,
            1,
            1,
            GL_RGBA,
            ub,
            None,
            &p,
            MAX
        ),
        Err(GL_INVALID_ENUM)
    );
}

#[test]
fn stored_values_by_format() {
    let p = packed();
    let ub = GL_UNSIGNED_BYTE;
    let texel = |ifmt: GLenum, format, data: &[u8]| {
        let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
        tex_image(
            &mut o,
            GL_TEXTURE_2D,
            0,
            ifmt as i32,
            1,
            1,
            1,
            0,
            format,
            ub,
            Some(data),
            &p,
            MAX,
        )
        .unwrap();
        o.image(0, 0).unwrap().texel(0, 0, 0).unwrap()
    };
    assert_close(
        texel(GL_LUMINANCE, GL_LUMINANCE, &[51]),
        [0.2, 0.2, 0.2, 1.0],
    );
    // RGBA data into LUMINANCE takes R (table 3.15).
    assert_close(texel(1, GL_RGBA, &[51, 255, 255, 0]), [0.2, 0.2, 0.2, 1.0]);
    assert_close(
        texel(GL_ALPHA, GL_RGBA, &[51, 255, 255, 102]),
        [0.0, 0.0, 0.0, 0.4],
    );
    assert_close(texel(GL_INTENSITY, GL_LUMINANCE, &[102]), [0.4; 4]);
    assert_close(
        texel(2, GL_LUMINANCE_ALPHA, &[51, 102]),
        [0.2, 0.2, 0.2, 0.4],
    );
    assert_close(
        texel(GL_RGB, GL_BGRA, &[51, 102, 153, 0]),
        [0.6, 0.4, 0.2, 1.0],
    );
    // LUMINANCE data into RGB: L copied to R, G, B.
    assert_close(texel(GL_RGB, GL_LUMINANCE, &[51]), [0.2, 0.2, 0.2, 1.0]);
    // Quantised storage: RGBA4 keeps 4 bits (0.5 -> 8/15).
    let t = texel(GL_RGBA4, GL_RGBA, &[128, 0, 255, 255]);
    assert_close(t, [136.0 / 255.0, 0.0, 1.0, 1.0]);
    let t = texel(GL_R3_G3_B2, GL_RGB, &[255, 128, 128]);
    assert_close(t, [1.0, 146.0 / 255.0, 170.0 / 255.0, 1.0]);
    // Floats are clamped.
    let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
    let f: Vec<u8> = [2.0f32, -1.0, 0.5, 1.0]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        4,
        1,
        1,
        1,
        0,
        GL_RGBA,
        GL_FLOAT,
        Some(&f),
        &p,
        MAX,
    )
    .unwrap();
    assert_close(
        o.image(0, 0).unwrap().texel(0, 0, 0).unwrap(),
        [1.0, 0.0, 128.0 / 255.0, 1.0],
    );
    // Depth.
    let z: Vec<u8> = [0.25f32].iter().flat_map(|v| v.to_ne_bytes()).collect();
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        GL_DEPTH_COMPONENT16 as i32,
        1,
        1,
        1,
        0,
        GL_DEPTH_COMPONENT,
        GL_FLOAT,
        Some(&z),
        &p,
        MAX,
    )
    .unwrap();
    let d = o.image(0, 0).unwrap().depth_texel(0, 0, 0).unwrap();
    assert_eq!(d, (0.25f32 * 65535.0).round() / 65535.0);
    assert_eq!(
        get_tex_level_parameter(&o, GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, MAX),
        Ok(16)
    );
}

#[test]
fn fast_upload_equals_float_upload() {
    // Unsigned bytes through the byte path and the same values as floats.
    let bytes: Vec<u8> = (0..48u32).map(|i| (i * 37 % 256) as u8).collect();
    let floats: Vec<u8> = bytes
        .iter()
        .flat_map(|&b| (b as f32 / 255.0).to_ne_bytes())
        .collect();
    for (ifmt, format) in [
        (GL_RGBA, GL_RGBA),
        (GL_RGB, GL_BGR),
        (GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA),
        (GL_INTENSITY, GL_LUMINANCE),
        (GL_RGB8, GL_RGB),
    ] {
        let n = crate::pixel::components_in_format(format).unwrap();
        let w = 4;
        let h = (48 / n / 4).min(2) as i32;
        let mut a = TextureObject::with_target(1, GL_TEXTURE_2D);
        let mut b = a.clone();
        let s = PixelStore::default();
        tex_image(
            &mut a,
            GL_TEXTURE_2D,
            0,
            ifmt as i32,
            w,
            h,
            1,
            0,
            format,
            GL_UNSIGNED_BYTE,
            Some(&bytes),
            &s,
            MAX,
        )
        .unwrap();
        tex_image(
            &mut b,
            GL_TEXTURE_2D,
            0,
            ifmt as i32,
            w,
            h,
            1,
            0,
            format,
            GL_FLOAT,
            Some(&floats),
            &s,
            MAX,
        )
        .unwrap();
        assert_eq!(a.image(0, 0), b.image(0, 0), "{ifmt:#x}");
    }
}

#[test]
fn sub_image_and_copy_on_write() {
    let red = [255, 0, 0, 255];
    let mut o = tex2d(2, 2, &[red; 4]);
    let snapshot = Arc::new(o.clone());
    let p = packed();
    let ub = GL_UNSIGNED_BYTE;
    tex_sub_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        1,
        1,
        0,
        1,
        1,
        1,
        GL_RGB,
        ub,
        Some(&[0, 255, 0]),
        &p,
        MAX,
    )
    .unwrap();
    assert_close(
        o.image(0, 0).unwrap().texel(1, 1, 0).unwrap(),
        [0.0, 1.0, 0.0, 1.0],
    );
    assert_close(
        o.image(0, 0).unwrap().texel(0, 1, 0).unwrap(),
        [1.0, 0.0, 0.0, 1.0],
    );
    // The snapshot still sees red.
    assert_close(
        snapshot.image(0, 0).unwrap().texel(1, 1, 0).unwrap(),
        [1.0, 0.0, 0.0, 1.0],
    );
    let sub = |o: &mut TextureObject, level, x, y, w, h, fmt| {
        tex_sub_image(
            o,
            GL_TEXTURE_2D,
            level,
            x,
            y,
            0,
            w,
            h,
            1,
            fmt,
            ub,
            Some(&[0; 64]),
            &p,
            MAX,
        )
    };
    assert_eq!(
        sub(&mut o, 1, 0, 0, 1, 1, GL_RGBA),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(sub(&mut o, 0, 1, 0, 2, 1, GL_RGBA), Err(GL_INVALID_VALUE));
    assert_eq!(sub(&mut o, 0, -1, 0, 1, 1, GL_RGBA), Err(GL_INVALID_VALUE));
    assert_eq!(sub(&mut o, 0, 0, 0, -1, 1, GL_RGBA), Err(GL_INVALID_VALUE));
    assert_eq!(
        sub(&mut o, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(sub(&mut o, -1, 0, 0, 1, 1, GL_RGBA), Err(GL_INVALID_VALUE));
    assert_eq!(sub(&mut o, 0, 0, 0, 0, 0, GL_RGBA), Ok(()));
    // Border texels are addressable at −1 when there is a border.
    let mut b = TextureObject::with_target(1, GL_TEXTURE_2D);
    tex_image(
        &mut b,
        GL_TEXTURE_2D,
        0,
        3,
        4,
        4,
        1,
        1,
        GL_RGB,
        ub,
        None,
        &p,
        MAX,
    )
    .unwrap();
    assert_eq!(sub(&mut b, 0, -1, -1, 4, 4, GL_RGBA), Ok(()));
    assert_eq!(sub(&mut b, 0, -1, -1, 5, 4, GL_RGBA), Err(GL_INVALID_VALUE));
    // Copy variants take their data from a callback, only once checks pass.
    let mut called = false;
    let r = copy_tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        GL_RGB as i32,
        1,
        3,
        1,
        MAX,
        |_| {
            called = true;
            Ok(CopyData::Rgba(vec![[0.0; 4]; 6]))
        },
    );
    assert_eq!(r, Err(GL_INVALID_VALUE));
    assert!(!called);
    assert_eq!(
        copy_tex_image(&mut o, GL_TEXTURE_2D, 0, 3, 2, 2, 0, MAX, |_| Ok(
            CopyData::Rgba(vec![[0.0; 4]; 6])
        )),
        Err(GL_INVALID_ENUM),
        "1..4 are not copy formats"
    );
    copy_tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        GL_RGB as i32,
        2,
        2,
        0,
        MAX,
        |depth| {
            assert!(!depth);
            Ok(CopyData::Rgba(vec![[0.0, 0.0, 1.0, 0.0]; 4]))
        },
    )
    .unwrap();
    assert_close(
        o.image(0, 0).unwrap().texel(1, 0, 0).unwrap(),
        [0.0, 0.0, 1.0, 1.0],
    );
    copy_tex_sub_image(&mut o, GL_TEXTURE_2D, 0, 1, 0, 0, 1, 1, MAX, |_| {
        Ok(CopyData::Rgba(vec![[1.0; 4]]))
    })
    .unwrap();
    assert_close(o.image(0, 0).unwrap().texel(1, 0, 0).unwrap(), [1.0; 4]);
    assert_eq!(
        copy_tex_sub_image(&mut o, GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, MAX, |_| Err(
            GL_INVALID_OPERATION
        )),
        Err(GL_INVALID_OPERATION)
    );
}

#[test]
fn parameters() {
    let mut o = TextureObject::new(7);
    let g = |o: &TextureObject, p| get_tex_parameter(o, p).unwrap();
    assert_eq!(
        g(&o, GL_TEXTURE_MIN_FILTER),
        vec![GL_NEAREST_MIPMAP_LINEAR as f32]
    );
    assert_eq!(g(&o, GL_TEXTURE_MAG_FILTER), vec![GL_LINEAR as f32]);
    assert_eq!(g(&o, GL_TEXTURE_WRAP_R), vec![GL_REPEAT as f32]);
    assert_eq!(g(&o, GL_TEXTURE_MIN_LOD), vec![-1000.0]);
    assert_eq!(g(&o, GL_TEXTURE_MAX_LEVEL), vec![1000.0]);
    assert_eq!(g(&o, GL_TEXTURE_RESIDENT), vec![1.0]);
    assert_eq!(g(&o, GL_DEPTH_TEXTURE_MODE), vec![GL_LUMINANCE as f32]);
    assert_eq!(g(&o, GL_TEXTURE_COMPARE_FUNC), vec![GL_LEQUAL as f32]);
    assert_eq!(g(&o, GL_TEXTURE_BORDER_COLOR), vec![0.0; 4]);
    let e = |o: &mut TextureObject, p, v: f32| tex_parameter(o, p, &[v]);
    assert_eq!(
        e(
            &mut o,
            GL_TEXTURE_MAG_FILTER,
            GL_LINEAR_MIPMAP_LINEAR as f32
        ),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        e(&mut o, GL_TEXTURE_WRAP_S, GL_LINEAR as f32),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        e(&mut o, GL_TEXTURE_WRAP_S, GL_REPEAT as f32 + 0.5),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        e(&mut o, GL_TEXTURE_BASE_LEVEL, -1.0),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(e(&mut o, GL_TEXTURE_RESIDENT, 1.0), Err(GL_INVALID_ENUM));
    assert_eq!(
        e(&mut o, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL as f32),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(e(&mut o, GL_TEXTURE_2D, 1.0), Err(GL_INVALID_ENUM));
    e(&mut o, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT as f32).unwrap();
    e(&mut o, GL_TEXTURE_PRIORITY, 3.0).unwrap();
    e(&mut o, GL_GENERATE_MIPMAP, 1.0).unwrap();
    assert_eq!(g(&o, GL_TEXTURE_PRIORITY), vec![1.0]);
    assert_eq!(g(&o, GL_GENERATE_MIPMAP), vec![1.0]);
    tex_parameter(&mut o, GL_TEXTURE_BORDER_COLOR, &[2.0, 0.5, -1.0, 0.25]).unwrap();
    assert_eq!(g(&o, GL_TEXTURE_BORDER_COLOR), vec![1.0, 0.5, 0.0, 0.25]);
    assert_eq!(
        tex_parameter(&mut o, GL_TEXTURE_BORDER_COLOR, &[1.0]),
        Err(GL_INVALID_VALUE)
    );
    tex_parameter_i(
        &mut o,
        GL_TEXTURE_BORDER_COLOR,
        &[i32::MAX, 0, i32::MIN, i32::MAX / 2],
    )
    .unwrap();
    let bc = g(&o, GL_TEXTURE_BORDER_COLOR);
    assert_eq!(bc[0], 1.0);
    assert!(bc[1] > 0.0 && bc[1] < 1e-9);
    assert_eq!(bc[2], 0.0);
    assert!((bc[3] - 0.5).abs() < 1e-6);
    assert_eq!(
        get_tex_parameter_i(&o, GL_TEXTURE_BORDER_COLOR).unwrap()[0],
        i32::MAX
    );
    tex_parameter_i(&mut o, GL_TEXTURE_MAX_LEVEL, &[5]).unwrap();
    assert_eq!(get_tex_parameter_i(&o, GL_TEXTURE_MAX_LEVEL), Ok(vec![5]));
    assert_eq!(
        tex_parameter_i(&mut o, GL_TEXTURE_MAX_LEVEL, &[-5]),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        get_tex_parameter(&o, GL_TEXTURE_WIDTH),
        Err(GL_INVALID_ENUM)
    );
}

#[test]
fn level_parameters() {
    let o = tex2d(4, 2, &[[0; 4]; 8]);
    let q = |level, pname| get_tex_level_parameter(&o, GL_TEXTURE_2D, level, pname, MAX);
    assert_eq!(q(0, GL_TEXTURE_WIDTH), Ok(4));
    assert_eq!(q(0, GL_TEXTURE_HEIGHT), Ok(2));
    assert_eq!(q(0, GL_TEXTURE_DEPTH), Ok(1));
    assert_eq!(q(0, GL_TEXTURE_BORDER), Ok(0));
    assert_eq!(q(0, GL_TEXTURE_INTERNAL_FORMAT), Ok(GL_RGBA as i32));
    assert_eq!(q(0, GL_TEXTURE_ALPHA_SIZE), Ok(8));
    assert_eq!(q(0, GL_TEXTURE_LUMINANCE_SIZE), Ok(0));
    assert_eq!(q(3, GL_TEXTURE_WIDTH), Ok(0));
    assert_eq!(q(3, GL_TEXTURE_INTERNAL_FORMAT), Ok(1));
    assert_eq!(q(-1, GL_TEXTURE_WIDTH), Err(GL_INVALID_VALUE));
    assert_eq!(q(12, GL_TEXTURE_WIDTH), Err(GL_INVALID_VALUE));
    assert_eq!(q(0, GL_TEXTURE_MIN_FILTER), Err(GL_INVALID_ENUM));
    assert_eq!(q(0, GL_TEXTURE_COMPRESSED), Ok(0));
}

/// A 4×2 texture with a full mipmap chain, each level a solid colour.
fn mip_chain() -> TextureObject {
    let mut o = tex2d(4, 2, &[[255, 0, 0, 255]; 8]);
    let p = packed();
    let ub = GL_UNSIGNED_BYTE;
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        1,
        4,
        2,
        1,
        1,
        0,
        GL_RGBA,
        ub,
        Some(&[0, 255, 0, 255].repeat(2)),
        &p,
        MAX,
    )
    .unwrap();
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        2,
        4,
        1,
        1,
        1,
        0,
        GL_RGBA,
        ub,
        Some(&[0, 0, 255, 255]),
        &p,
        MAX,
    )
    .unwrap();
    o
}

#[test]
fn completeness() {
    let mut o = tex2d(4, 2, &[[0; 4]; 8]);
    assert!(
        !is_complete(&o),
        "default NEAREST_MIPMAP_LINEAR needs a mipmap"
    );
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    assert!(
        is_complete(&o),
        "non-mipmap filter needs only the base level"
    );
    let mut m = mip_chain();
    assert!(is_complete(&m));
    // Wrong size at level 1.
    let p = packed();
    let ub = GL_UNSIGNED_BYTE;
    let mut bad = m.clone();
    tex_image(
        &mut bad,
        GL_TEXTURE_2D,
        1,
        4,
        2,
        2,
        1,
        0,
        GL_RGBA,
        ub,
        None,
        &p,
        MAX,
    )
    .unwrap();
    assert!(!is_complete(&bad));
    // Different internal format at level 2.
    let mut bad = m.clone();
    tex_image(
        &mut bad,
        GL_TEXTURE_2D,
        2,
        3,
        1,
        1,
        1,
        0,
        GL_RGBA,
        ub,
        None,
        &p,
        MAX,
    )
    .unwrap();
    assert!(!is_complete(&bad));
    // MAX_LEVEL 1: level 2 no longer needed.
    tex_parameter(&mut bad, GL_TEXTURE_MAX_LEVEL, &[1.0]).unwrap();
    assert!(is_complete(&bad));
    // BASE_LEVEL beyond MAX_LEVEL.
    tex_parameter(&mut bad, GL_TEXTURE_BASE_LEVEL, &[2.0]).unwrap();
    assert!(!is_complete(&bad));
    // BASE_LEVEL 1: levels 1.. form their own chain.
    tex_parameter(&mut m, GL_TEXTURE_BASE_LEVEL, &[1.0]).unwrap();
    assert!(is_complete(&m));
    // A zero-sized base is incomplete; unbound objects are never complete.
    let mut z = TextureObject::with_target(1, GL_TEXTURE_2D);
    tex_image(
        &mut z,
        GL_TEXTURE_2D,
        0,
        4,
        0,
        0,
        1,
        0,
        GL_RGBA,
        ub,
        None,
        &p,
        MAX,
    )
    .unwrap();
    set(&mut z, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    assert!(!is_complete(&z));
    assert!(!is_complete(&TextureObject::new(3)));
    assert!(Sampler::new(&Arc::new(z), 0.0).is_none());
}

#[test]
fn cube_maps() {
    let mut o = TextureObject::with_target(1, GL_TEXTURE_CUBE_MAP);
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    let p = packed();
    for f in 0..6u8 {
        assert!(!is_complete(&o));
        let px = [f * 40, 0, 0, 255].repeat(4);
        tex_image(
            &mut o,
            GL_TEXTURE_CUBE_MAP_POSITIVE_X + f as u32,
            0,
            4,
            2,
            2,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            Some(&px),
            &p,
            MAX,
        )
        .unwrap();
    }
    assert!(is_complete(&o));
    let s = sampler(&o);
    assert!(s.is_cube());
    let red = |v: [f32; 4]| (v[0] * 255.0).round() as u8;
    assert_eq!(red(s.sample(1.0, 0.1, 0.2, 0.0)), 0);
    assert_eq!(red(s.sample(-1.0, 0.1, 0.2, 0.0)), 40);
    assert_eq!(red(s.sample(0.1, 1.0, 0.2, 0.0)), 80);
    assert_eq!(red(s.sample(0.1, -1.0, 0.2, 0.0)), 120);
    assert_eq!(red(s.sample(0.1, 0.2, 1.0, 0.0)), 160);
    assert_eq!(red(s.sample(0.1, 0.2, -1.0, 0.0)), 200);
    let _ = s.sample(0.0, 0.0, 0.0, 0.0);

    // λ of a cube map comes from the face's s = ½(sc/|ma| + 1), t = ½(tc/|ma| + 1)
    // (2-texel faces here): on +Z at (0, 0, 1), dx = 0.5 per pixel moves s by 0.25,
    // half a texel: ρ = 0.5, λ = −1, not the −0 the raw direction's dx would give.
    let l = s.cube_lambda([0.0, 0.0, 1.0], [0.5, 0.0], [0.0, 0.0], [0.0, 0.0]);
    assert!((l + 1.0).abs() < 1e-6, "{l}");
    // Off the face's centre the major axis's change counts (quotient rule): at
    // (0.5, 0, 1) moving r_z by dz changes s by −½·0.5·dz.
    let l = s.cube_lambda([0.5, 0.0, 1.0], [0.0, 0.0], [0.0, 0.0], [2.0, 0.0]);
    assert!((l - 0.0).abs() < 1e-6, "{l}");
    // −X: sc = +rz, so the same rule applies on other faces; no direction gives MIN_LOD.
    let l = s.cube_lambda([-1.0, 0.0, 0.0], [0.0, 0.0], [0.0, 4.0], [0.0, 0.0]);
    assert!((l - 2.0).abs() < 1e-6, "{l}");
    assert_eq!(
        s.cube_lambda([0.0; 3], [1.0; 2], [1.0; 2], [1.0; 2]),
        -1000.0
    );
}

/// 4×1 texture with texels 0, 1/3·255.., distinct per channel.
fn ramp() -> TextureObject {
    let px: Vec<[u8; 4]> = (0..4).map(|i| [i * 60, 255 - i * 60, 10, 255]).collect();
    let mut o = tex2d(4, 1, &px);
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    o
}

/// Red in 0..255 units, rounded to 1/1000 so exact texel values compare equal.
fn r255(v: [f32; 4]) -> f32 {
    (v[0] * 255000.0).round() / 1000.0
}

#[test]
fn nearest_and_wrap_modes() {
    let mut o = ramp();
    let s = sampler(&o);
    // Texel i covers s in [i/4, (i+1)/4).
    assert_eq!(r255(s.sample(0.0, 0.5, 0.0, 0.0)), 0.0);
    assert_eq!(r255(s.sample(0.2499, 0.5, 0.0, 0.0)), 0.0);
    assert_eq!(r255(s.sample(0.25, 0.5, 0.0, 0.0)), 60.0);
    assert_eq!(r255(s.sample(0.99, 0.5, 0.0, 0.0)), 180.0);
    // REPEAT: 1.0 wraps to 0, negatives wrap from the end.
    assert_eq!(r255(s.sample(1.0, 0.5, 0.0, 0.0)), 0.0);
    assert_eq!(r255(s.sample(-0.1, 0.5, 0.0, 0.0)), 180.0);
    assert_eq!(r255(s.sample(-1.9, 0.5, 0.0, 0.0)), 0.0);
    // CLAMP / CLAMP_TO_EDGE with NEAREST: s = 1 is the last texel, beyond clamps.
    for m in [GL_CLAMP, GL_CLAMP_TO_EDGE] {
        set(&mut o, GL_TEXTURE_WRAP_S, m);
        let s = sampler(&o);
        assert_eq!(r255(s.sample(1.0, 0.5, 0.0, 0.0)), 180.0);
        assert_eq!(r255(s.sample(7.0, 0.5, 0.0, 0.0)), 180.0);
        assert_eq!(r255(s.sample(-7.0, 0.5, 0.0, 0.0)), 0.0);
    }
    // CLAMP_TO_BORDER: far outside is the border colour.
    set(&mut o, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    tex_parameter(&mut o, GL_TEXTURE_BORDER_COLOR, &[0.0, 0.0, 1.0, 0.5]).unwrap();
    let s = sampler(&o);
    assert_close(s.sample(1.5, 0.5, 0.0, 0.0), [0.0, 0.0, 1.0, 0.5]);
    assert_close(s.sample(-0.5, 0.5, 0.0, 0.0), [0.0, 0.0, 1.0, 0.5]);
    assert_eq!(r255(s.sample(1.0, 0.5, 0.0, 0.0)), 180.0);
    assert_eq!(r255(s.sample(0.0, 0.5, 0.0, 0.0)), 0.0);
    // MIRRORED_REPEAT: 1.1 mirrors to 0.9, 2.1 to 0.1.
    set(&mut o, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    let s = sampler(&o);
    assert_eq!(r255(s.sample(1.1, 0.5, 0.0, 0.0)), 180.0);
    assert_eq!(r255(s.sample(2.1, 0.5, 0.0, 0.0)), 0.0);
    assert_eq!(r255(s.sample(-0.1, 0.5, 0.0, 0.0)), 0.0);
}

#[test]
fn linear_exact_values() {
    let mut o = ramp();
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    let s = sampler(&o);
    // Texel centres are exact; halfway between centres is the mean.
    assert!((r255(s.sample(0.375, 0.5, 0.0, 0.0)) - 60.0).abs() < 1e-4);
    assert!((r255(s.sample(0.5, 0.5, 0.0, 0.0)) - 90.0).abs() < 1e-4);
    // REPEAT at s = 0 blends the last and the first texel.
    assert!((r255(s.sample(0.0, 0.5, 0.0, 0.0)) - 90.0).abs() < 1e-4);
    // CLAMP_TO_EDGE at s = 0 is the first texel alone.
    set(&mut o, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    set(&mut o, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    let s = sampler(&o);
    assert!(r255(s.sample(0.0, 0.5, 0.0, 0.0)).abs() < 1e-4);
    assert!((r255(s.sample(1.0, 0.5, 0.0, 0.0)) - 180.0).abs() < 1e-4);
    // GL 1.x CLAMP: at s = 0, half texel 0 and half the border colour.
    set(&mut o, GL_TEXTURE_WRAP_S, GL_CLAMP);
    tex_parameter(&mut o, GL_TEXTURE_BORDER_COLOR, &[1.0, 1.0, 1.0, 1.0]).unwrap();
    let s = sampler(&o);
    let v = s.sample(0.0, 0.5, 0.0, 0.0);
    assert!((r255(v) - 127.5).abs() < 1e-3, "{v:?}");
    let v = s.sample(-3.0, 0.5, 0.0, 0.0);
    assert!((r255(v) - 127.5).abs() < 1e-3, "clamped to 0 first");
    // A border image supplies the border texels instead of the colour.
    let mut b = TextureObject::with_target(1, GL_TEXTURE_2D);
    let row: Vec<u8> = [9u8, 0, 60, 120, 180, 200]
        .iter()
        .flat_map(|&r| [r, 0, 0, 255])
        .collect();
    let img: Vec<u8> = row.repeat(3);
    tex_image(
        &mut b,
        GL_TEXTURE_2D,
        0,
        4,
        6,
        3,
        1,
        1,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        Some(&img),
        &packed(),
        MAX,
    )
    .unwrap();
    set(&mut b, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    set(&mut b, GL_TEXTURE_WRAP_S, GL_CLAMP);
    set(&mut b, GL_TEXTURE_WRAP_T, GL_CLAMP);
    let s = sampler(&b);
    assert!(!is_fast(&s));
    assert!((r255(s.sample(0.0, 0.5, 0.0, 0.0)) - 4.5).abs() < 1e-3);
    assert!((r255(s.sample(1.0, 0.5, 0.0, 0.0)) - 190.0).abs() < 1e-3);
}

#[test]
fn level_selection() {
    let mut o = mip_chain(); // red, green, blue
    let chan = |v: [f32; 4]| {
        let m = (0..3).max_by(|&a, &b| v[a].total_cmp(&v[b])).unwrap();
        (m, v[m])
    };
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    let s = sampler(&o);
    assert_eq!(chan(s.sample(0.3, 0.3, 0.0, -1.0)).0, 0);
    assert_eq!(
        chan(s.sample(0.3, 0.3, 0.0, 0.4)).0,
        0,
        "λ ≤ ½ stays on the base"
    );
    assert_eq!(chan(s.sample(0.3, 0.3, 0.0, 0.6)).0, 1);
    assert_eq!(chan(s.sample(0.3, 0.3, 0.0, 1.4)).0, 1);
    assert_eq!(chan(s.sample(0.3, 0.3, 0.0, 1.6)).0, 2);
    assert_eq!(chan(s.sample(0.3, 0.3, 0.0, 50.0)).0, 2, "clamped to q");
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    let s = sampler(&o);
    let v = s.sample(0.3, 0.3, 0.0, 0.25);
    assert!(
        (v[0] - 0.75).abs() < 1e-5 && (v[1] - 0.25).abs() < 1e-5,
        "{v:?}"
    );
    let v = s.sample(0.3, 0.3, 0.0, 1.5);
    assert!(
        (v[1] - 0.5).abs() < 1e-5 && (v[2] - 0.5).abs() < 1e-5,
        "{v:?}"
    );
    let v = s.sample(0.3, 0.3, 0.0, 2.5);
    assert_close(v, [0.0, 0.0, 1.0, 1.0]);
    // NEAREST_MIPMAP_LINEAR blends levels too.
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
    let s = sampler(&o);
    let v = s.sample(0.3, 0.3, 0.0, 0.5);
    assert!((v[0] - 0.5).abs() < 1e-5, "{v:?}");
    // c = 0.5 for LINEAR mag with NEAREST_MIPMAP_*: λ = 0.4 is magnification.
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    let s = sampler(&o);
    assert_eq!(s.switch_over(), 0.5);
    assert_close(s.sample(0.3, 0.3, 0.0, 0.4), [1.0, 0.0, 0.0, 1.0]);
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    assert_eq!(sampler(&o).switch_over(), 0.0);
    // BASE_LEVEL shifts the chain.
    tex_parameter(&mut o, GL_TEXTURE_BASE_LEVEL, &[1.0]).unwrap();
    let s = sampler(&o);
    assert_eq!(chan(s.sample(0.3, 0.3, 0.0, 0.0)).0, 1);
    assert_eq!(chan(s.sample(0.3, 0.3, 0.0, 0.7)).0, 2);
}

#[test]
fn lambda_from_derivatives() {
    let px = vec![[0u8; 4]; 64 * 32];
    let mut o = tex2d(64, 32, &px);
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    let s = sampler(&o);
    assert_eq!(s.base_size(), [64.0, 32.0, 0.0]);
    // One screen pixel covers 4 texels in u: ρ = 4, λ = 2.
    assert!((s.lambda(4.0 / 64.0, 0.0, 0.0, 0.0, 0.0, 0.0) - 2.0).abs() < 1e-6);
    // ρ takes the larger of the x and y lengths; v uses the height.
    assert!((s.lambda(0.0, 0.0, 0.0, 8.0 / 32.0, 0.0, 0.0) - 3.0).abs() < 1e-6);
    let l = s.lambda(3.0 / 64.0, 0.0, 4.0 / 32.0, 0.0, 0.0, 0.0);
    assert!((l - 5.0f32.log2()).abs() < 1e-6);
    // r derivatives do not count for 2D textures.
    assert!((s.lambda(1.0 / 64.0, 0.0, 0.0, 0.0, 100.0, 0.0)).abs() < 1e-6);
    // Biases add, and LOD clamps.
    tex_parameter(&mut o, GL_TEXTURE_LOD_BIAS, &[1.0]).unwrap();
    tex_parameter(&mut o, GL_TEXTURE_MAX_LOD, &[2.5]).unwrap();
    let s = Sampler::new(&Arc::new(o.clone()), 0.25).unwrap();
    assert!((s.lambda(1.0 / 64.0, 0.0, 0.0, 0.0, 0.0, 0.0) - 1.25).abs() < 1e-6);
    assert_eq!(s.lambda(1.0, 0.0, 0.0, 0.0, 0.0, 0.0), 2.5);
    assert_eq!(s.lambda(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), -1000.0);
    assert_eq!(s.lambda(f32::NAN, 0.0, 0.0, 0.0, 0.0, 0.0), -1000.0);
    let s = Sampler::new(&Arc::new(o), 100.0).unwrap();
    assert_eq!(
        s.lambda(1.0 / 64.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        2.5,
        "bias clamped to 16, then max lod"
    );
}

#[test]
fn huge_and_invalid_coordinates() {
    let mut o = ramp();
    let s = sampler(&o);
    // 2^20 + 0.25 is exact in f32; REPEAT keeps the fraction.
    let big = (1u32 << 20) as f32 + 0.25;
    assert_eq!(r255(s.sample(big, 0.5, 0.0, 0.0)), 60.0);
    assert_eq!(r255(s.sample(-big, 0.5, 0.0, 0.0)), 180.0);
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    let mut s = sampler(&o);
    // Texel centre 1 at fraction 0.375: exact, on both paths.
    let v = (1u32 << 20) as f32 + 0.375;
    assert!((r255(s.sample(v, 0.5, 0.0, 0.0)) - 60.0).abs() < 1e-3);
    general_only(&mut s);
    assert!((r255(s.sample(v, 0.5, 0.0, 0.0)) - 60.0).abs() < 1e-3);
    // 1e6 itself: the general path is within 1/16 texel of exact (frac 0 → blend 3,0).
    let x = s.sample(1.0e6, 0.5, 0.0, 0.0);
    assert!((r255(x) - 90.0).abs() < 1e-3);
    for wrap in [
        GL_REPEAT,
        GL_CLAMP,
        GL_CLAMP_TO_EDGE,
        GL_CLAMP_TO_BORDER,
        GL_MIRRORED_REPEAT,
    ] {
        for f in [
            GL_NEAREST,
            GL_LINEAR,
            GL_LINEAR_MIPMAP_LINEAR,
            GL_NEAREST_MIPMAP_NEAREST,
        ] {
            let mut m = mip_chain();
            set(&mut m, GL_TEXTURE_WRAP_S, wrap);
            set(&mut m, GL_TEXTURE_WRAP_T, wrap);
            set(&mut m, GL_TEXTURE_MIN_FILTER, f);
            let s = sampler(&m);
            for v in [
                f32::NAN,
                f32::INFINITY,
                f32::NEG_INFINITY,
                f32::MAX,
                -f32::MAX,
                1e30,
                -1e-30,
            ] {
                for l in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.7, 1e9] {
                    let out = s.sample(v, -v, v, l);
                    assert!(
                        out.iter().all(|c| c.is_finite()),
                        "{wrap:#x} {f:#x} {v} {l} {out:?}"
                    );
                }
                let _ = s.lambda(v, v, v, v, v, v);
            }
        }
    }
}

/// Deterministic pseudo-random numbers for comparisons.
fn lcg(seed: &mut u64) -> f32 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*seed >> 40) as f32) / (1u64 << 24) as f32
}

#[test]
fn fast_path_matches_general_path() {
    let px: Vec<[u8; 4]> = (0..32u32)
        .map(|i| {
            [
                (i * 53 % 256) as u8,
                (i * 97 % 256) as u8,
                (i * 11) as u8,
                200,
            ]
        })
        .collect();
    let mut seed = 7u64;
    for ws in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
        for wt in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
            for f in [GL_NEAREST, GL_LINEAR] {
                let mut o = tex2d(8, 4, &px);
                set(&mut o, GL_TEXTURE_WRAP_S, ws);
                set(&mut o, GL_TEXTURE_WRAP_T, wt);
                set(&mut o, GL_TEXTURE_MIN_FILTER, f);
                set(&mut o, GL_TEXTURE_MAG_FILTER, f);
                let fast = sampler(&o);
                assert!(is_fast(&fast));
                let mut slow = fast.clone();
                general_only(&mut slow);
                for _ in 0..2000 {
                    let s = lcg(&mut seed) * 6.0 - 3.0;
                    let t = lcg(&mut seed) * 6.0 - 3.0;
                    let a = fast.sample(s, t, 0.0, 0.0);
                    let b = slow.sample(s, t, 0.0, 0.0);
                    // Nearest can differ only exactly on a texel edge (f32 vs f64).
                    let ok = close(a, b, 1e-4);
                    let on_edge = f == GL_NEAREST
                        && ((s * 8.0).fract().abs() < 1e-4 || (t * 4.0).fract().abs() < 1e-4);
                    assert!(
                        ok || on_edge,
                        "{ws:#x} {wt:#x} {f:#x} s={s} t={t} {a:?} {b:?}"
                    );
                }
            }
        }
    }
}

/// A w×h 2D depth texture of `internal` format from float depths.
fn depth_texture(w: i32, h: i32, internal: GLenum, depths: &[f32]) -> TextureObject {
    let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
    let z: Vec<u8> = depths.iter().flat_map(|v| v.to_ne_bytes()).collect();
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        internal as i32,
        w,
        h,
        1,
        0,
        GL_DEPTH_COMPONENT,
        GL_FLOAT,
        Some(&z),
        &packed(),
        MAX,
    )
    .unwrap();
    o
}

#[test]
fn depth_textures() {
    let mut o = depth_texture(2, 2, GL_DEPTH_COMPONENT, &[0.2, 0.4, 0.6, 0.8]);
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    let s = sampler(&o);
    assert_eq!(s.env_base(), BaseFormat::Luminance);
    let v = s.sample(0.25, 0.25, 0.0, 0.0);
    assert!((v[0] - 0.2).abs() < 1e-6 && v[3] == 1.0);
    set(&mut o, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    set(&mut o, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    let s = sampler(&o);
    assert_eq!(s.env_base(), BaseFormat::Alpha);
    assert_eq!(
        s.sample(0.25, 0.25, 0.1, 0.0),
        [0.0, 0.0, 0.0, 1.0],
        "R ≤ D passes"
    );
    assert_eq!(s.sample(0.25, 0.25, 0.3, 0.0), [0.0, 0.0, 0.0, 0.0]);
    set(&mut o, GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    set(&mut o, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    let s = sampler(&o);
    // At the centre, R = 0.5 is greater than two of the four texels.
    assert_eq!(s.sample(0.5, 0.5, 0.5, 0.0), [0.5; 4]);
}

#[test]
fn generate_mipmap_box_filter() {
    let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
    tex_parameter(&mut o, GL_GENERATE_MIPMAP, &[1.0]).unwrap();
    let px: Vec<u8> = [
        [0u8, 10, 255, 255],
        [255, 20, 255, 255],
        [0, 30, 0, 255],
        [255, 41, 0, 0],
    ]
    .concat();
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        4,
        2,
        2,
        1,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        Some(&px),
        &packed(),
        MAX,
    )
    .unwrap();
    let l1 = o.image(0, 1).expect("generated");
    assert_eq!((l1.width, l1.height), (1, 1));
    assert_close(
        l1.texel(0, 0, 0).unwrap(),
        [128.0 / 255.0, 25.0 / 255.0, 128.0 / 255.0, 191.0 / 255.0],
    );
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    assert!(is_complete(&o));
    // Sub-image updates regenerate.
    tex_sub_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        0,
        0,
        0,
        2,
        2,
        1,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        Some(&[0; 16]),
        &packed(),
        MAX,
    )
    .unwrap();
    assert_close(o.image(0, 1).unwrap().texel(0, 0, 0).unwrap(), [0.0; 4]);
    // A 4×1 strip halves along s only.
    let mut s = TextureObject::with_target(1, GL_TEXTURE_1D);
    tex_parameter(&mut s, GL_GENERATE_MIPMAP, &[1.0]).unwrap();
    tex_image(
        &mut s,
        GL_TEXTURE_1D,
        0,
        GL_LUMINANCE as i32,
        4,
        1,
        1,
        0,
        GL_LUMINANCE,
        GL_UNSIGNED_BYTE,
        Some(&[0, 100, 200, 255]),
        &packed(),
        MAX,
    )
    .unwrap();
    assert_eq!(s.image(0, 2).map(|i| i.width), Some(1));
    assert_close(
        s.image(0, 1).unwrap().texel(1, 0, 0).unwrap(),
        [228.0 / 255.0, 228.0 / 255.0, 228.0 / 255.0, 1.0],
    );
}

#[test]
fn three_d_and_one_d_sampling() {
    let mut o = TextureObject::with_target(1, GL_TEXTURE_3D);
    let px: Vec<u8> = (0..8u8).flat_map(|i| [i * 30, 0, 0, 255]).collect();
    tex_image(
        &mut o,
        GL_TEXTURE_3D,
        0,
        4,
        2,
        2,
        2,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        Some(&px),
        &packed(),
        256,
    )
    .unwrap();
    set(&mut o, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    let s = sampler(&o);
    assert_eq!(r255(s.sample(0.75, 0.25, 0.75, 0.0)), 150.0); // i=1,j=0,k=1 -> 5
    set(&mut o, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    let s = sampler(&o);
    set(&mut o, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    let v = sampler(&o).sample(0.25, 0.25, 0.5, 0.0);
    assert!((r255(v) - 60.0).abs() < 1e-3, "{v:?}"); // mean of 0 and 4 (k blend)
    let _ = s;
    let mut l = TextureObject::with_target(1, GL_TEXTURE_1D);
    tex_image(
        &mut l,
        GL_TEXTURE_1D,
        0,
        GL_ALPHA as i32,
        2,
        1,
        1,
        0,
        GL_ALPHA,
        GL_UNSIGNED_BYTE,
        Some(&[0, 255]),
        &packed(),
        MAX,
    )
    .unwrap();
    set(&mut l, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    let s = sampler(&l);
    assert_close(s.sample(0.5, 123.0, 9.0, 0.0), [0.0, 0.0, 0.0, 0.5]);
    assert_eq!(s.env_base(), BaseFormat::Alpha);
}

#[test]
fn texture_functions() {
    use BaseFormat::*;
    let cf = [0.5, 0.4, 0.2, 0.8];
    let cc = [1.0, 0.0, 0.5, 0.25];
    // Source colours as the sampler returns them (table 3.21).
    let lum = [0.6, 0.6, 0.6, 1.0];
    let la = [0.6, 0.6, 0.6, 0.5];
    let int = [0.6, 0.6, 0.6, 0.6];
    let alp = [0.0, 0.0, 0.0, 0.5];
    let rgb = [0.1, 0.2, 0.3, 1.0];
    let rgba = [0.1, 0.2, 0.3, 0.5];
    let t = |mode, base, ct| tex_env(mode, base, cf, ct, cc);
    // REPLACE
    assert_close(t(GL_REPLACE, Alpha, alp), [0.5, 0.4, 0.2, 0.5]);
    assert_close(t(GL_REPLACE, Luminance, lum), [0.6, 0.6, 0.6, 0.8]);
    assert_close(t(GL_REPLACE, LuminanceAlpha, la), [0.6, 0.6, 0.6, 0.5]);
    assert_close(t(GL_REPLACE, Intensity, int), [0.6; 4]);
    assert_close(t(GL_REPLACE, Rgb, rgb), [0.1, 0.2, 0.3, 0.8]);
    assert_close(t(GL_REPLACE, Rgba, rgba), [0.1, 0.2, 0.3, 0.5]);
    // MODULATE
    assert_close(t(GL_MODULATE, Alpha, alp), [0.5, 0.4, 0.2, 0.4]);
    assert_close(t(GL_MODULATE, Luminance, lum), [0.3, 0.24, 0.12, 0.8]);
    assert_close(t(GL_MODULATE, LuminanceAlpha, la), [0.3, 0.24, 0.12, 0.4]);
    assert_close(t(GL_MODULATE, Intensity, int), [0.3, 0.24, 0.12, 0.48]);
    assert_close(t(GL_MODULATE, Rgb, rgb), [0.05, 0.08, 0.06, 0.8]);
    assert_close(t(GL_MODULATE, Rgba, rgba), [0.05, 0.08, 0.06, 0.4]);
    // DECAL (undefined cases pass the fragment through, like Mesa).
    assert_close(t(GL_DECAL, Rgb, rgb), [0.1, 0.2, 0.3, 0.8]);
    assert_close(t(GL_DECAL, Rgba, rgba), [0.3, 0.3, 0.25, 0.8]);
    for (b, c) in [
        (Alpha, alp),
        (Luminance, lum),
        (LuminanceAlpha, la),
        (Intensity, int),
    ] {
        assert_close(t(GL_DECAL, b, c), cf);
    }
    // BLEND: Cf(1 − Cs) + Cc·Cs.
    let bl = [0.5 * 0.4 + 0.6, 0.4 * 0.4, 0.2 * 0.4 + 0.3];
    assert_close(t(GL_BLEND, Alpha, alp), [0.5, 0.4, 0.2, 0.4]);
    assert_close(t(GL_BLEND, Luminance, lum), [bl[0], bl[1], bl[2], 0.8]);
    assert_close(t(GL_BLEND, LuminanceAlpha, la), [bl[0], bl[1], bl[2], 0.4]);
    assert_close(
        t(GL_BLEND, Intensity, int),
        [bl[0], bl[1], bl[2], 0.8 * 0.4 + 0.25 * 0.6],
    );
    let blr = [0.5 * 0.9 + 0.1, 0.4 * 0.8, 0.2 * 0.7 + 0.15];
    assert_close(t(GL_BLEND, Rgb, rgb), [blr[0], blr[1], blr[2], 0.8]);
    assert_close(t(GL_BLEND, Rgba, rgba), [blr[0], blr[1], blr[2], 0.4]);
    // ADD clamps.
    assert_close(t(GL_ADD, Alpha, alp), [0.5, 0.4, 0.2, 0.4]);
    assert_close(t(GL_ADD, Luminance, lum), [1.0, 1.0, 0.8, 0.8]);
    assert_close(t(GL_ADD, LuminanceAlpha, la), [1.0, 1.0, 0.8, 0.4]);
    assert_close(t(GL_ADD, Intensity, int), [1.0, 1.0, 0.8, 1.0]);
    assert_close(t(GL_ADD, Rgb, rgb), [0.6, 0.6, 0.5, 0.8]);
    assert_close(t(GL_ADD, Rgba, rgba), [0.6, 0.6, 0.5, 0.4]);
    assert_close(t(GL_COMBINE, Rgba, rgba), cf);
    // Validation.
    assert_eq!(
        validate_tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_ADD as f32]),
        Ok(())
    );
    assert_eq!(
        validate_tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_LINEAR as f32]),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        validate_tex_env(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, &[GL_ADD as f32]),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        validate_tex_env(GL_TEXTURE_ENV, GL_RGB_SCALE, &[3.0]),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        validate_tex_env(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &[-2.0]),
        Ok(())
    );
    assert_eq!(
        validate_tex_env(GL_TEXTURE_ENV, GL_SOURCE1_RGB, &[GL_TEXTURE3 as f32]),
        Ok(())
    );
    assert_eq!(
        validate_tex_env(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, &[GL_SRC_COLOR as f32]),
        Err(GL_INVALID_ENUM)
    );
}

#[test]
fn zero_sized_uploads_never_index() {
    let s = PixelStore {
        skip_rows: 1000,
        ..PixelStore::default()
    };
    let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
    for (w, h) in [(0, 4), (4, 0)] {
        tex_image(
            &mut o,
            GL_TEXTURE_2D,
            0,
            4,
            w,
            h,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            Some(&[]),
            &s,
            MAX,
        )
        .unwrap();
        tex_image(
            &mut o,
            GL_TEXTURE_2D,
            0,
            4,
            w,
            h,
            1,
            0,
            GL_RGBA,
            GL_FLOAT,
            Some(&[]),
            &s,
            MAX,
        )
        .unwrap();
    }
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        4,
        4,
        4,
        1,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        None,
        &s,
        MAX,
    )
    .unwrap();
    tex_sub_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        4,
        4,
        0,
        0,
        0,
        1,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        Some(&[]),
        &s,
        MAX,
    )
    .unwrap();
}

#[test]
fn get_tex_image_round_trip() {
    let p = packed();
    let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        GL_LUMINANCE_ALPHA as i32,
        2,
        1,
        1,
        0,
        GL_LUMINANCE_ALPHA,
        GL_UNSIGNED_BYTE,
        Some(&[10, 20, 30, 40]),
        &p,
        MAX,
    )
    .unwrap();
    let mut out = [0u8; 8];
    get_tex_image(
        &o,
        GL_TEXTURE_2D,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        &mut out,
        &p,
        MAX,
    )
    .unwrap();
    assert_eq!(out, [10, 0, 0, 20, 30, 0, 0, 40], "L goes to R (table 6.1)");
    let mut out = [0u8; 4];
    get_tex_image(
        &o,
        GL_TEXTURE_2D,
        0,
        GL_LUMINANCE_ALPHA,
        GL_UNSIGNED_BYTE,
        &mut out,
        &p,
        MAX,
    )
    .unwrap();
    assert_eq!(out, [10, 20, 30, 40]);
    assert_eq!(
        get_tex_image(
            &o,
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &mut out,
            &p,
            MAX
        ),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        get_tex_image(
            &o,
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            &mut out,
            &p,
            MAX
        ),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        get_tex_image(
            &o,
            GL_TEXTURE_2D,
            0,
            GL_COLOR_INDEX,
            GL_UNSIGNED_BYTE,
            &mut out,
            &p,
            MAX
        ),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        get_tex_image(
            &o,
            GL_TEXTURE_2D,
            5,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &mut out,
            &p,
            MAX
        ),
        Ok(())
    );
}

/// `mip_chain()` with an RGBA 4×2 base level of distinct texels.
fn rgba_mip_chain() -> TextureObject {
    let mut o = mip_chain();
    let px: Vec<[u8; 4]> = (0..8u8)
        .map(|i| [i * 30, 255 - i * 20, i * 7, 100 + i])
        .collect();
    tex_image(
        &mut o,
        GL_TEXTURE_2D,
        0,
        GL_RGBA as i32,
        4,
        2,
        1,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        Some(px.as_flattened()),
        &packed(),
        MAX,
    )
    .unwrap();
    o
}

/// A pick's samples at every (s, t), one fragment at a time and as one span, with its
/// filter and wraps as the constants the rasterizer gives them.
fn pick_samples(pick: &FastPick<'_>, st: &[(f32, f32)]) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let (ss, ts): (Vec<f32>, Vec<f32>) = st.iter().copied().unzip();
    let mut span = vec![[0.0f32; 4]; st.len()];
    macro_rules! run {
        ($l:literal, $rs:literal, $rt:literal) => {{
            pick.sample_span::<$l, $rs, $rt>(&ss, &ts, &mut span);
            st.iter()
                .map(|&(s, t)| pick.sample::<$l, $rs, $rt>(s, t))
                .collect::<Vec<_>>()
        }};
    }
    let got = match (pick.linear, pick.repeat) {
        (false, [true, true]) => run!(false, true, true),
        (false, [true, false]) => run!(false, true, false),
        (false, [false, true]) => run!(false, false, true),
        (false, [false, false]) => run!(false, false, false),
        (true, [true, true]) => run!(true, true, true),
        (true, [true, false]) => run!(true, true, false),
        (true, [false, true]) => run!(true, false, true),
        (true, [false, false]) => run!(true, false, false),
    };
    (got, span)
}

#[test]
fn fast_pick_samples_as_sample_does() {
    // Every filter, wrap pair and λ region the fused single-texture loop takes must give
    // the bits Sampler::sample gives (the images must not depend on the path).
    let mut o = rgba_mip_chain();
    fast_pick_matches_sample(&mut o);
    // CLAMP reaches the fast levels through the pick's edge test; a 3D texture or a
    // texture with a border does not.
    set(&mut o, GL_TEXTURE_WRAP_S, GL_CLAMP);
    assert!(sampler(&o).fast_pick(0.0).is_some());
    assert!(!is_fast(&sampler(&o)) || sampler(&o).fast_levels().is_some());
}

/// CLAMP, CLAMP_TO_BORDER and MIRRORED_REPEAT on the fast levels (folded coordinates,
/// the general path where the border weighs in) give the general path's values to
/// within f32's rounding of the coordinates (the border band too, whose wrap rules run in
/// f32 with the border colour for texels outside the level), one fragment at a time and
/// as spans alike.
#[test]
fn special_wraps_on_the_fast_levels_match_the_general_path() {
    let mut o = rgba_mip_chain();
    tex_parameter(&mut o, GL_TEXTURE_BORDER_COLOR, &[0.2, 0.4, 0.6, 0.8]).unwrap();
    let wraps = [
        GL_CLAMP,
        GL_CLAMP_TO_BORDER,
        GL_MIRRORED_REPEAT,
        GL_REPEAT,
        GL_CLAMP_TO_EDGE,
    ];
    let mut seed = 11u64;
    let mut compared = 0;
    for ws in wraps {
        for wt in wraps {
            for (min, mag) in [
                (GL_NEAREST, GL_NEAREST),
                (GL_LINEAR, GL_LINEAR),
                (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
                (GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST),
            ] {
                set(&mut o, GL_TEXTURE_WRAP_S, ws);
                set(&mut o, GL_TEXTURE_WRAP_T, wt);
                set(&mut o, GL_TEXTURE_MIN_FILTER, min);
                set(&mut o, GL_TEXTURE_MAG_FILTER, mag);
                let smp = sampler(&o);
                let mut slow = smp.clone();
                general_only(&mut slow);
                for l in [0.0f32, 0.7, 1.5] {
                    let pick = smp.fast_pick(l).expect("on the fast levels");
                    let st: Vec<(f32, f32)> = (0..400)
                        .map(|_| (lcg(&mut seed) * 6.0 - 3.0, lcg(&mut seed) * 6.0 - 3.0))
                        .collect();
                    let (got, span) = pick_samples(&pick, &st);
                    for (k, &(s, t)) in st.iter().enumerate() {
                        let want = slow.sample(s, t, 0.0, l);
                        assert_eq!(got[k].map(f32::to_bits), span[k].map(f32::to_bits));
                        // Nearest may differ exactly on a texel edge (f32 vs f64); the
                        // level sizes are 4×2, 2×1, 1×1.
                        let on_edge = !pick.linear
                            && [s, t, 1.0 - s, 1.0 - t]
                                .iter()
                                .any(|v| (v * 4.0).fract().abs() < 1e-4);
                        assert!(
                            close(got[k], want, 1e-4) || on_edge,
                            "wrap {ws:#x}/{wt:#x} min {min:#x} λ {l} at ({s}, {t}): {:?} vs {want:?}",
                            got[k]
                        );
                        compared += 1;
                    }
                }
            }
        }
    }
    assert_eq!(compared, 25 * 4 * 3 * 400);
}

#[test]
fn luminance_intensity_alpha_textures_take_the_fast_pick() {
    // The fps-overlay fonts: LUMINANCE, INTENSITY, ALPHA and LUMINANCE_ALPHA textures
    // are on the fast path (their texels are stored expanded), with Sampler::sample's bits.
    for (internal, comps) in [
        (GL_LUMINANCE, 1usize),
        (GL_INTENSITY, 1),
        (GL_ALPHA, 1),
        (GL_LUMINANCE_ALPHA, 2),
    ] {
        let format = match internal {
            GL_ALPHA => GL_ALPHA,
            GL_LUMINANCE_ALPHA => GL_LUMINANCE_ALPHA,
            _ => GL_LUMINANCE,
        };
        let mut o = TextureObject::with_target(1, GL_TEXTURE_2D);
        for (level, (w, h)) in [(4, 2), (2, 1), (1, 1)].into_iter().enumerate() {
            let data: Vec<u8> = (0..w * h * comps)
                .map(|i| (i * 67 + level * 41 + 13) as u8)
                .collect();
            tex_image(
                &mut o,
                GL_TEXTURE_2D,
                level as i32,
                internal as i32,
                w as i32,
                h as i32,
                1,
                0,
                format,
                GL_UNSIGNED_BYTE,
                Some(&data),
                &packed(),
                MAX,
            )
            .unwrap();
        }
        let n = fast_pick_matches_sample(&mut o);
        assert!(n > 0, "{internal:#x}");
    }
}

/// Asserts that the fast pick of `o` (a complete 2D colour texture with mipmaps), one
/// fragment at a time and as spans, gives `Sampler::sample`'s bits for every filter,
/// wrap pair, quality and λ region; returns the picks compared.
fn fast_pick_matches_sample(o: &mut TextureObject) -> usize {
    let coords = [
        -1.3f32,
        -0.01,
        0.0,
        0.12,
        0.5,
        0.77,
        1.0,
        2.6,
        1e7,
        f32::NAN,
    ];
    let lambdas = [
        -1.0f32,
        0.0,
        1e-30,
        0.25,
        0.5,
        0.6,
        0.99999994,
        1.0,
        1.4,
        1.6,
        2.0,
        3.0f32.next_down(),
        3.0,
        50.0,
        f32::INFINITY,
        f32::NAN,
    ];
    let filters = [
        GL_NEAREST,
        GL_LINEAR,
        GL_NEAREST_MIPMAP_NEAREST,
        GL_LINEAR_MIPMAP_NEAREST,
        GL_NEAREST_MIPMAP_LINEAR,
        GL_LINEAR_MIPMAP_LINEAR,
    ];
    let mut picked = 0;
    for min in filters {
        for mag in [GL_NEAREST, GL_LINEAR] {
            for (ws, wt) in [
                (GL_REPEAT, GL_REPEAT),
                (GL_REPEAT, GL_CLAMP_TO_EDGE),
                (GL_CLAMP_TO_EDGE, GL_REPEAT),
                (GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE),
            ] {
                set(o, GL_TEXTURE_MIN_FILTER, min);
                set(o, GL_TEXTURE_MAG_FILTER, mag);
                set(o, GL_TEXTURE_WRAP_S, ws);
                set(o, GL_TEXTURE_WRAP_T, wt);
                for quality in [Quality::Balanced, Quality::Fast] {
                    let smp = sampler(o).with_quality(quality);
                    for &l in &lambdas {
                        let pick = smp.fast_pick(l).expect("fast path");
                        assert_eq!(pick.repeat, [ws == GL_REPEAT, wt == GL_REPEAT]);
                        picked += 1;
                        // Every (s, t) pair, one at a time and as spans.
                        let st: Vec<(f32, f32)> = coords
                            .iter()
                            .flat_map(|&s| coords.iter().map(move |&t| (s, t)))
                            .collect();
                        let (got, span) = pick_samples(&pick, &st);
                        for (k, &(s, t)) in st.iter().enumerate() {
                            let want = smp.sample(s, t, 0.0, l).map(f32::to_bits);
                            let what = format!(
                                "{quality:?} min {min:#x} mag {mag:#x} wrap {ws:#x}/{wt:#x} λ {l} at ({s}, {t})"
                            );
                            assert_eq!(got[k].map(f32::to_bits), want, "{what}");
                            assert_eq!(span[k].map(f32::to_bits), want, "span {what}");
                        }
                    }
                }
            }
        }
    }
    assert_eq!(picked, 2 * 6 * 2 * 4 * lambdas.len());
    picked
}

/// The NEAREST depth-texture span (`Sampler::depth_nearest_span`) gives what
/// `Sampler::sample` gives at each fragment: every compare function and mode, both
/// wraps, coordinates outside [0, 1], NaN and infinities, references outside [0, 1].
#[test]
fn nearest_depth_span_matches_the_per_fragment_sample() {
    let (w, h) = (5, 3);
    let z: Vec<f32> = (0..w * h).map(|k| k as f32 / (w * h) as f32).collect();
    let mut seed = 7u64;
    let mut coords: Vec<(f32, f32, f32)> = (0..400)
        .map(|_| {
            let mut v = || lcg(&mut seed) * 3.0 - 1.0;
            (v(), v(), v())
        })
        .collect();
    coords.extend([
        (f32::NAN, 0.5, 0.5),
        (0.5, f32::INFINITY, 0.5),
        (1.0, 1.0, f32::NEG_INFINITY),
        (0.0, 0.0, f32::NAN),
    ]);
    let (s, t, r): (Vec<f32>, Vec<f32>, Vec<f32>) = (
        coords.iter().map(|c| c.0).collect(),
        coords.iter().map(|c| c.1).collect(),
        coords.iter().map(|c| c.2).collect(),
    );
    let lambda = vec![0.0f32; coords.len()];
    for internal in [GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24] {
        let mut o = depth_texture(w, h, internal, &z);
        set(&mut o, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        set(&mut o, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        for wrap in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
            set(&mut o, GL_TEXTURE_WRAP_S, wrap);
            set(&mut o, GL_TEXTURE_WRAP_T, wrap);
            for compare in [GL_NONE, GL_COMPARE_R_TO_TEXTURE] {
                set(&mut o, GL_TEXTURE_COMPARE_MODE, compare);
                for func in [
                    GL_LEQUAL,
                    GL_GEQUAL,
                    GL_LESS,
                    GL_GREATER,
                    GL_EQUAL,
                    GL_NOTEQUAL,
                    GL_ALWAYS,
                    GL_NEVER,
                ] {
                    set(&mut o, GL_TEXTURE_COMPARE_FUNC, func);
                    for mode in [GL_LUMINANCE, GL_INTENSITY, GL_ALPHA] {
                        set(&mut o, GL_DEPTH_TEXTURE_MODE, mode);
                        let smp = sampler(&o);
                        let mut out = vec![[9.0f32; 4]; coords.len()];
                        smp.sample_span(&s, &t, &r, &lambda, &mut out);
                        for (k, &(a, b, c)) in coords.iter().enumerate() {
                            let want = smp.sample(a, b, c, 0.0);
                            assert_eq!(
                                out[k].map(f32::to_bits),
                                want.map(f32::to_bits),
                                "{internal:#x} wrap {wrap:#x} compare {compare:#x} func {func:#x} mode {mode:#x} at {:?}",
                                (a, b, c)
                            );
                        }
                    }
                }
            }
        }
    }
}
