//! Pixel rectangles and the framebuffer's extra buffers through the C entry points:
//! the raster position (2.13), bitmaps (3.7), DrawPixels with every format and type,
//! zoom and transfer (3.6), CopyPixels (4.3.3), ReadPixels (4.3.2), the draw and read
//! buffers, and the accumulation buffer (4.2.4).

mod common;
use common::ctx::*;

use softgl::ffi::immediate::*;
use softgl::ffi::lists::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::osmesa::*;

const GL_CURRENT_RASTER_SECONDARY_COLOR: GLenum = 0x845F;

fn error() -> GLenum {
    glGetError()
}

/// A context with the buffers asked for (OSMesaCreateContextExt's bits).
fn ctx_with(w: i32, h: i32, depth: i32, stencil: i32, accum: i32) -> Ctx {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, std::ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; (w * h * 4) as usize];
    assert_eq!(
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h),
        1
    );
    Ctx { ctx, buf, w, h }
}

fn read_rgba(x: i32, y: i32, w: i32, h: i32) -> Vec<[u8; 4]> {
    let mut px = vec![0u8; (w * h * 4) as usize];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe {
        glReadPixels(
            x,
            y,
            w,
            h,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    px.chunks(4).map(|c| [c[0], c[1], c[2], c[3]]).collect()
}

fn read_stencil(x: i32, y: i32, w: i32, h: i32) -> Vec<u8> {
    let mut px = vec![0u8; (w * h) as usize];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe {
        glReadPixels(
            x,
            y,
            w,
            h,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    px
}

fn read_depth(x: i32, y: i32, w: i32, h: i32) -> Vec<f32> {
    let mut px = vec![0f32; (w * h) as usize];
    unsafe {
        glReadPixels(
            x,
            y,
            w,
            h,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            px.as_mut_ptr().cast(),
        )
    };
    px
}

fn draw_rgba8(w: i32, h: i32, px: &[[u8; 4]]) {
    assert_eq!(px.len(), (w * h) as usize);
    unsafe { glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
}

fn close(a: &[f32], b: &[f32], eps: f32) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= eps)
}

#[test]
fn defaults_of_tables_6_5_and_6_17_to_6_23() {
    let _c = Ctx::new(8, 8);
    assert_eq!(float(GL_CURRENT_RASTER_POSITION), vec![0.0, 0.0, 0.0, 1.0]);
    assert_eq!(integer(GL_CURRENT_RASTER_POSITION_VALID), vec![1]);
    assert_eq!(float(GL_CURRENT_RASTER_COLOR), vec![1.0; 4]);
    assert_eq!(
        float(GL_CURRENT_RASTER_SECONDARY_COLOR),
        vec![0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(
        float(GL_CURRENT_RASTER_TEXTURE_COORDS),
        vec![0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(float(GL_CURRENT_RASTER_DISTANCE), vec![0.0]);
    assert_eq!(float(GL_CURRENT_RASTER_INDEX), vec![1.0]);
    assert_eq!(float(GL_ZOOM_X), vec![1.0]);
    assert_eq!(float(GL_ZOOM_Y), vec![1.0]);
    assert_eq!(integer(GL_READ_BUFFER), vec![GL_FRONT as i32]);
    assert_eq!(integer(GL_DRAW_BUFFER), vec![GL_FRONT as i32]);
    assert_eq!(integer(GL_DOUBLEBUFFER), vec![0]);
    assert_eq!(float(GL_ACCUM_CLEAR_VALUE), vec![0.0; 4]);
    for p in [
        GL_ACCUM_RED_BITS,
        GL_ACCUM_GREEN_BITS,
        GL_ACCUM_BLUE_BITS,
        GL_ACCUM_ALPHA_BITS,
    ] {
        assert_eq!(integer(p), vec![0], "no accumulation buffer was asked for");
    }
    // Pixel transfer (table 6.17/6.18 in 1.5: the pixel group).
    assert_eq!(integer(GL_MAP_COLOR), vec![0]);
    assert_eq!(integer(GL_MAP_STENCIL), vec![0]);
    assert_eq!(integer(GL_INDEX_SHIFT), vec![0]);
    assert_eq!(integer(GL_INDEX_OFFSET), vec![0]);
    for p in [
        GL_RED_SCALE,
        GL_GREEN_SCALE,
        GL_BLUE_SCALE,
        GL_ALPHA_SCALE,
        GL_DEPTH_SCALE,
    ] {
        assert_eq!(float(p), vec![1.0]);
    }
    for p in [
        GL_RED_BIAS,
        GL_GREEN_BIAS,
        GL_BLUE_BIAS,
        GL_ALPHA_BIAS,
        GL_DEPTH_BIAS,
    ] {
        assert_eq!(float(p), vec![0.0]);
    }
    // Pixel storage (table 6.21).
    for (p, v) in [
        (GL_UNPACK_SWAP_BYTES, 0),
        (GL_UNPACK_LSB_FIRST, 0),
        (GL_UNPACK_IMAGE_HEIGHT, 0),
        (GL_UNPACK_SKIP_IMAGES, 0),
        (GL_UNPACK_ROW_LENGTH, 0),
        (GL_UNPACK_SKIP_ROWS, 0),
        (GL_UNPACK_SKIP_PIXELS, 0),
        (GL_UNPACK_ALIGNMENT, 4),
        (GL_PACK_SWAP_BYTES, 0),
        (GL_PACK_LSB_FIRST, 0),
        (GL_PACK_IMAGE_HEIGHT, 0),
        (GL_PACK_SKIP_IMAGES, 0),
        (GL_PACK_ROW_LENGTH, 0),
        (GL_PACK_SKIP_ROWS, 0),
        (GL_PACK_SKIP_PIXELS, 0),
        (GL_PACK_ALIGNMENT, 4),
    ] {
        assert_eq!(integer(p), vec![v], "{p:#x}");
    }
    assert!(integer(GL_MAX_PIXEL_MAP_TABLE)[0] >= 32);
    for i in 0..10 {
        assert_eq!(integer(GL_PIXEL_MAP_I_TO_I_SIZE + i), vec![1]);
        let mut v = [7.0f32; 2];
        unsafe { glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I + i, v.as_mut_ptr()) };
        assert_eq!(v, [0.0, 7.0], "one entry, 0");
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn accumulation_bits_are_mesas_sixteen() {
    let _c = ctx_with(4, 4, 24, 8, 16);
    for p in [
        GL_ACCUM_RED_BITS,
        GL_ACCUM_GREEN_BITS,
        GL_ACCUM_BLUE_BITS,
        GL_ACCUM_ALPHA_BITS,
    ] {
        assert_eq!(integer(p), vec![16]);
    }
}

#[test]
fn raster_position_is_transformed_and_clipped() {
    let c = Ctx::new(16, 16);
    ortho(&c);
    glColor4f(1.0, 0.5, 0.25, 0.75);
    glTexCoord4f(1.0, 2.0, 3.0, 4.0);
    glRasterPos2f(3.0, 4.0);
    assert_eq!(float(GL_CURRENT_RASTER_POSITION), vec![3.0, 4.0, 0.5, 1.0]);
    assert_eq!(integer(GL_CURRENT_RASTER_POSITION_VALID), vec![1]);
    assert_eq!(float(GL_CURRENT_RASTER_COLOR), vec![1.0, 0.5, 0.25, 0.75]);
    assert_eq!(
        float(GL_CURRENT_RASTER_TEXTURE_COORDS),
        vec![1.0, 2.0, 3.0, 4.0]
    );
    // The texture matrix applies; the eye distance is the modelview-space length.
    glMatrixMode(GL_TEXTURE);
    glScalef(2.0, 2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0, 0.0, -0.5);
    glRasterPos3f(3.0, 4.0, 0.0);
    assert_eq!(
        float(GL_CURRENT_RASTER_TEXTURE_COORDS),
        vec![2.0, 4.0, 6.0, 4.0]
    );
    let d = float(GL_CURRENT_RASTER_DISTANCE)[0];
    assert!((d - (9.0f32 + 16.0 + 0.25).sqrt()).abs() < 1e-5, "{d}");
    assert!((float(GL_CURRENT_RASTER_POSITION)[2] - 0.75).abs() < 1e-6);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    // Outside the clip volume: invalid, and the position keeps its old value.
    glRasterPos2f(20.0, 4.0);
    assert_eq!(integer(GL_CURRENT_RASTER_POSITION_VALID), vec![0]);
    glRasterPos2f(5.0, 5.0);
    assert_eq!(integer(GL_CURRENT_RASTER_POSITION_VALID), vec![1]);
    glRasterPos4f(5.0, 5.0, 0.0, -1.0);
    assert_eq!(integer(GL_CURRENT_RASTER_POSITION_VALID), vec![0]);
    // All forms agree.
    let v = [6i32, 7];
    unsafe { glRasterPos2iv(v.as_ptr()) };
    assert_eq!(float(GL_CURRENT_RASTER_POSITION)[..2], [6.0, 7.0]);
    let v = [1.0f64, 2.0, 0.0, 1.0];
    unsafe { glRasterPos4dv(v.as_ptr()) };
    assert_eq!(float(GL_CURRENT_RASTER_POSITION)[..2], [1.0, 2.0]);
    glRasterPos3s(2, 3, 0);
    assert_eq!(float(GL_CURRENT_RASTER_POSITION)[..2], [2.0, 3.0]);
    unsafe { glRasterPos2fv(std::ptr::null()) };
    assert_eq!(error(), GL_NO_ERROR);
    glBegin(GL_POINTS);
    glRasterPos2f(1.0, 1.0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
}

#[test]
fn window_position_skips_the_transform() {
    let _c = Ctx::new(16, 16);
    glMatrixMode(GL_PROJECTION);
    glScalef(0.5, 0.5, 0.5);
    glColor3f(0.0, 1.0, 0.0);
    glTexCoord2f(0.5, 0.25);
    glWindowPos2i(5, 6);
    assert_eq!(float(GL_CURRENT_RASTER_POSITION), vec![5.0, 6.0, 0.0, 1.0]);
    assert_eq!(float(GL_CURRENT_RASTER_COLOR), vec![0.0, 1.0, 0.0, 1.0]);
    glColor4f(2.0, -1.0, 0.5, 1.5);
    glWindowPos2i(5, 6);
    assert_eq!(
        float(GL_CURRENT_RASTER_COLOR),
        vec![1.0, 0.0, 0.5, 1.0],
        "clamped"
    );
    glColor3f(0.0, 1.0, 0.0);
    glWindowPos2i(5, 6);
    assert_eq!(
        float(GL_CURRENT_RASTER_TEXTURE_COORDS),
        vec![0.5, 0.25, 0.0, 1.0]
    );
    assert_eq!(float(GL_CURRENT_RASTER_DISTANCE), vec![0.0]);
    glDepthRange(0.2, 0.8);
    glWindowPos3f(-100.0, 2.5, 0.5);
    assert_eq!(
        float(GL_CURRENT_RASTER_POSITION),
        vec![-100.0, 2.5, 0.5, 1.0]
    );
    assert_eq!(
        integer(GL_CURRENT_RASTER_POSITION_VALID),
        vec![1],
        "never clipped"
    );
    glWindowPos3dARB(1.0, 1.0, 2.0);
    assert!((float(GL_CURRENT_RASTER_POSITION)[2] - 0.8).abs() < 1e-6);
    glWindowPos3sMESA(1, 1, -1);
    assert!((float(GL_CURRENT_RASTER_POSITION)[2] - 0.2).abs() < 1e-6);
    let v = [3.0f32, 4.0];
    unsafe { glWindowPos2fvARB(v.as_ptr()) };
    assert_eq!(float(GL_CURRENT_RASTER_POSITION)[..2], [3.0, 4.0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn bitmaps_draw_set_bits_and_advance() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    glColor3f(1.0, 0.0, 0.0);
    glRasterPos2i(2, 3);
    glColor3f(0.0, 1.0, 0.0); // the raster colour was fixed by glRasterPos
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Two rows of 10 bits: row 0 = 1010000011, row 1 = 0100000001 (MSB first).
    let bits: [u8; 4] = [0b1010_0000, 0b1100_0000, 0b0100_0000, 0b0100_0000];
    unsafe { glBitmap(10, 2, 1.0, 0.0, 11.0, 1.0, bits.as_ptr()) };
    let row0: Vec<bool> = (0..12).map(|x| c.pixel(x, 3)[0] == 255).collect();
    let row1: Vec<bool> = (0..12).map(|x| c.pixel(x, 4)[0] == 255).collect();
    let expect0 = [0, 1, 0, 1, 0, 0, 0, 0, 0, 1, 1, 0].map(|b| b == 1);
    let expect1 = [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0].map(|b| b == 1);
    assert_eq!(row0, expect0);
    assert_eq!(row1, expect1);
    assert_eq!(c.pixel(1, 3), [255, 0, 0, 255]);
    assert_eq!(float(GL_CURRENT_RASTER_POSITION)[..2], [13.0, 4.0]);
    // LSB_FIRST, SKIP_PIXELS and ROW_LENGTH.
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
    glRasterPos2i(0, 0);
    let bits: [u8; 4] = [0b0000_0100, 0, 0b0000_1000, 0];
    unsafe { glBitmap(4, 2, 0.0, 0.0, 0.0, 0.0, bits.as_ptr()) };
    // The raster colour is now the current green.
    assert_eq!(
        c.pixel(0, 0),
        [0, 255, 0, 255],
        "bit 2 of byte 0 is column 0 after 2 skipped"
    );
    assert_eq!(c.pixel(1, 1), [0, 255, 0, 255], "row 1 starts 16 bits on");
    assert_eq!(c.buf.chunks(4).filter(|p| p[1] != 0).count(), 2);
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    // A NULL bitmap still advances the raster position...
    glRasterPos2i(1, 1);
    unsafe { glBitmap(0, 0, 0.0, 0.0, 2.0, 3.0, std::ptr::null()) };
    assert_eq!(float(GL_CURRENT_RASTER_POSITION)[..2], [3.0, 4.0]);
    // ...an invalid raster position ignores the whole bitmap (3.7), as Mesa does.
    glRasterPos2i(100, 1);
    unsafe { glBitmap(1, 1, 0.0, 0.0, 2.0, 0.0, [0xffu8].as_ptr()) };
    assert_eq!(integer(GL_CURRENT_RASTER_POSITION_VALID), vec![0]);
    assert_eq!(float(GL_CURRENT_RASTER_POSITION)[..2], [3.0, 4.0]);
    unsafe { glBitmap(-1, 1, 0.0, 0.0, 0.0, 0.0, std::ptr::null()) };
    assert_eq!(error(), GL_INVALID_VALUE);
}

#[test]
fn bitmap_fragments_pass_the_fragment_pipeline() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0, 0.0, 0.0, 0.5);
    glRasterPos2i(0, 0);
    unsafe { glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, [0xffu8, 0, 0, 0].as_ptr()) };
    assert_eq!(c.pixel(3, 0), [128, 0, 128, 191]);
    glDisable(GL_BLEND);
    // The depth test uses the raster position's depth (0.5 here).
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.0, 1.0, 0.0);
    glRasterPos3f(0.0, 2.0, 0.5); // window z 0.25
    unsafe { glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, [0xffu8, 0, 0, 0].as_ptr()) };
    assert_eq!(c.pixel(0, 2), [0, 255, 0, 255]);
    glColor3f(1.0, 1.0, 1.0);
    glRasterPos3f(0.0, 2.0, 0.0); // window z 0.5 is behind
    unsafe { glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, [0xffu8, 0, 0, 0].as_ptr()) };
    assert_eq!(c.pixel(0, 2), [0, 255, 0, 255]);
    // Scissor.
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 0, 2, 8);
    glRasterPos2i(0, 4);
    unsafe { glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, [0xffu8, 0, 0, 0].as_ptr()) };
    glDisable(GL_SCISSOR_TEST);
    let row: Vec<u8> = (0..8).map(|x| c.pixel(x, 4)[1]).collect();
    assert_eq!(row, [0, 0, 255, 255, 0, 0, 0, 0]);
}

#[test]
fn draw_pixels_zoom_follows_the_centre_rule() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    let img = [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 0, 255],
    ];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(1, 1);
    glPixelZoom(2.0, 3.0);
    draw_rgba8(2, 2, &img);
    let expect = |x: i32, y: i32| -> [u8; 4] {
        if !(1..5).contains(&x) || !(1..7).contains(&y) {
            return [0; 4];
        }
        img[((y - 1) / 3 * 2 + (x - 1) / 2) as usize]
    };
    for y in 0..8 {
        for x in 0..6 {
            assert_eq!(c.pixel(x, y), expect(x, y), "({x}, {y})");
        }
    }
    // Negative zoom mirrors to the left of and below the raster position.
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(10, 10);
    glPixelZoom(-1.0, -2.0);
    draw_rgba8(2, 2, &img);
    assert_eq!(c.pixel(9, 9), img[0]);
    assert_eq!(c.pixel(8, 9), img[1]);
    assert_eq!(c.pixel(9, 8), img[0]);
    assert_eq!(c.pixel(9, 7), img[2]);
    assert_eq!(c.pixel(8, 6), img[3]);
    assert_eq!(c.pixel(10, 9), [0; 4]);
    glFinish();
    assert_eq!(c.buf.chunks(4).filter(|p| p != &[0; 4]).count(), 8);
    // Fractional zoom 1.5 from 0: group 0 covers centres in [0, 1.5), group 1 [1.5, 3).
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(0, 0);
    glPixelZoom(1.5, 1.0);
    draw_rgba8(2, 1, &img[..2]);
    assert_eq!(c.pixel(0, 0), img[0]);
    assert_eq!(
        c.pixel(1, 0),
        img[1],
        "centre 1.5 sits on group 1's left edge"
    );
    assert_eq!(c.pixel(2, 0), img[1]);
    assert_eq!(c.pixel(3, 0), [0; 4]);
    assert_eq!(float(GL_ZOOM_X), vec![1.5]);
    glPixelZoom(1.0, 1.0);
    // An invalid raster position draws nothing.
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(-5, 0);
    draw_rgba8(2, 1, &img[..2]);
    assert_eq!(c.covered(), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

/// Every format of GL 1.5 with every type its components allow: draw an image whose
/// values are exact in 8 bits and read it back as RGBA bytes.
#[test]
fn draw_pixels_every_format_and_type() {
    let _c = Ctx::new(8, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glWindowPos2i(0, 0);
    let k: Vec<u8> = (0..16u32).map(|i| ((i * 97 + 13) % 256) as u8).collect();
    let unorm = |v: u8, max: f64| ((v as f64 / 255.0) * max).round() as u64;
    let types: [(GLenum, usize); 8] = [
        (GL_UNSIGNED_BYTE, 1),
        (GL_BYTE, 1),
        (GL_UNSIGNED_SHORT, 2),
        (GL_SHORT, 2),
        (GL_UNSIGNED_INT, 4),
        (GL_INT, 4),
        (GL_FLOAT, 4),
        (GL_UNSIGNED_BYTE, 1),
    ];
    let encode = |t: GLenum, v: u8| -> Vec<u8> {
        match t {
            GL_UNSIGNED_BYTE => vec![v],
            // Signed types keep to values ≥ 0: negative ones clamp to 0.
            GL_BYTE => vec![(v / 2) as i8 as u8],
            GL_UNSIGNED_SHORT => (unorm(v, 65535.0) as u16).to_ne_bytes().to_vec(),
            GL_SHORT => (((unorm(v, 65535.0) as i64 - 1) / 2) as i16)
                .to_ne_bytes()
                .to_vec(),
            GL_UNSIGNED_INT => (unorm(v, 4294967295.0) as u32).to_ne_bytes().to_vec(),
            GL_INT => (((unorm(v, 4294967295.0) as i64 - 1) / 2) as i32)
                .to_ne_bytes()
                .to_vec(),
            _ => (v as f32 / 255.0).to_ne_bytes().to_vec(),
        }
    };
    let formats: [(GLenum, &[usize]); 10] = [
        (GL_RED, &[0]),
        (GL_GREEN, &[1]),
        (GL_BLUE, &[2]),
        (GL_ALPHA, &[3]),
        (GL_RGB, &[0, 1, 2]),
        (GL_BGR, &[2, 1, 0]),
        (GL_RGBA, &[0, 1, 2, 3]),
        (GL_BGRA, &[2, 1, 0, 3]),
        (GL_LUMINANCE, &[0]),
        (GL_LUMINANCE_ALPHA, &[0, 3]),
    ];
    for &(format, slots) in &formats {
        for &(t, _) in &types {
            let n = slots.len();
            let mut data = Vec::new();
            let mut expect = Vec::new();
            for p in 0..4 {
                let mut px = [0u8, 0, 0, 255];
                for (e, &slot) in slots.iter().enumerate() {
                    let v = k[(p * n + e) % 16];
                    data.extend(encode(t, v));
                    let v = if t == GL_BYTE {
                        ((v / 2) as f32 * 2.0 + 1.0).round() as u8
                    } else {
                        v
                    };
                    px[slot] = v;
                    if format == GL_LUMINANCE || (format == GL_LUMINANCE_ALPHA && e == 0) {
                        px = [v, v, v, px[3]];
                    }
                }
                expect.push(px);
            }
            glClear(GL_COLOR_BUFFER_BIT);
            unsafe { glDrawPixels(4, 1, format, t, data.as_ptr().cast()) };
            assert_eq!(error(), GL_NO_ERROR, "{format:#x} {t:#x}");
            let got = read_rgba(0, 0, 4, 1);
            for (g, e) in got.iter().zip(&expect) {
                for ch in 0..4 {
                    let tol = if matches!(t, GL_SHORT | GL_INT) { 1 } else { 0 };
                    assert!(
                        (g[ch] as i32 - e[ch] as i32).abs() <= tol,
                        "{format:#x} {t:#x}: {got:?} vs {expect:?}"
                    );
                }
            }
        }
    }
    // The packed types: values exact in their fields.
    type Packed = (GLenum, GLenum, u32, [u32; 4], [u32; 4]);
    let packed: [Packed; 12] = [
        (
            GL_RGB,
            GL_UNSIGNED_BYTE_3_3_2,
            1,
            [5, 2, 0, 0],
            [3, 3, 2, 0],
        ),
        (
            GL_RGB,
            GL_UNSIGNED_BYTE_2_3_3_REV,
            1,
            [0, 3, 6, 0],
            [3, 3, 2, 0],
        ),
        (
            GL_RGB,
            GL_UNSIGNED_SHORT_5_6_5,
            2,
            [11, 5, 0, 0],
            [5, 6, 5, 0],
        ),
        (
            GL_RGB,
            GL_UNSIGNED_SHORT_5_6_5_REV,
            2,
            [0, 5, 11, 0],
            [5, 6, 5, 0],
        ),
        (GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2, [12, 8, 4, 0], [4; 4]),
        (
            GL_RGBA,
            GL_UNSIGNED_SHORT_4_4_4_4_REV,
            2,
            [0, 4, 8, 12],
            [4; 4],
        ),
        (
            GL_RGBA,
            GL_UNSIGNED_SHORT_5_5_5_1,
            2,
            [11, 6, 1, 0],
            [5, 5, 5, 1],
        ),
        (
            GL_RGBA,
            GL_UNSIGNED_SHORT_1_5_5_5_REV,
            2,
            [0, 5, 10, 15],
            [5, 5, 5, 1],
        ),
        (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4, [24, 16, 8, 0], [8; 4]),
        (
            GL_RGBA,
            GL_UNSIGNED_INT_8_8_8_8_REV,
            4,
            [0, 8, 16, 24],
            [8; 4],
        ),
        (
            GL_RGBA,
            GL_UNSIGNED_INT_10_10_10_2,
            4,
            [22, 12, 2, 0],
            [10, 10, 10, 2],
        ),
        (
            GL_BGRA,
            GL_UNSIGNED_INT_2_10_10_10_REV,
            4,
            [0, 10, 20, 30],
            [10, 10, 10, 2],
        ),
    ];
    for &(format, t, size, shifts, bits) in &packed {
        let comps = if format == GL_RGB { 3 } else { 4 };
        let mut data = Vec::new();
        let mut expect = Vec::new();
        for p in 0..4u32 {
            let mut word = 0u32;
            let mut px = [0u8, 0, 0, 255];
            for c in 0..comps {
                let max = (1u32 << bits[c]) - 1;
                let v = (p * 5 + c as u32 * 3 + 1) % (max + 1);
                word |= v << shifts[c];
                let slot = if format == GL_BGRA {
                    [2, 1, 0, 3][c]
                } else {
                    c
                };
                px[slot] = (v as f64 / max as f64 * 255.0).round() as u8;
            }
            data.extend_from_slice(&word.to_ne_bytes()[..size as usize]);
            if size == 2 {
                let w = (word as u16).to_ne_bytes();
                let l = data.len();
                data[l - 2..].copy_from_slice(&w);
            }
            expect.push(px);
        }
        glClear(GL_COLOR_BUFFER_BIT);
        unsafe { glDrawPixels(4, 1, format, t, data.as_ptr().cast()) };
        assert_eq!(error(), GL_NO_ERROR, "{t:#x}");
        assert_eq!(read_rgba(0, 0, 4, 1), expect, "{t:#x}");
    }
}

#[test]
fn draw_pixels_transfer_scale_bias_and_maps() {
    let _c = Ctx::new(8, 8);
    glWindowPos2i(0, 0);
    glPixelTransferf(GL_RED_SCALE, 0.5);
    glPixelTransferf(GL_GREEN_BIAS, 0.25);
    glPixelTransferi(GL_BLUE_SCALE, 2);
    draw_rgba8(1, 1, &[[200, 100, 100, 255]]);
    // (ReadPixels would apply the transfer again.)
    glPixelTransferf(GL_RED_SCALE, 1.0);
    glPixelTransferf(GL_GREEN_BIAS, 0.0);
    glPixelTransferf(GL_BLUE_SCALE, 1.0);
    assert_eq!(read_rgba(0, 0, 1, 1)[0], [100, 164, 200, 255]);
    // MAP_COLOR: R_TO_R inverts.
    glPixelTransferi(GL_MAP_COLOR, 1);
    let inv = [1.0f32, 0.0];
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, inv.as_ptr()) };
    draw_rgba8(1, 1, &[[255, 10, 20, 30]]);
    glPixelTransferi(GL_MAP_COLOR, 0);
    assert_eq!(
        read_rgba(0, 0, 1, 1)[0],
        [0, 0, 0, 0],
        "1-entry maps hold 0"
    );
    // COLOR_INDEX in an RGBA context: shift, offset, then the I_TO_* maps.
    let r = [0.0f32, 0.2, 0.4, 0.6, 0.8, 1.0, 0.1, 0.3];
    let g: Vec<u16> = (0..8).map(|i| (i * 8191) as u16).collect();
    let a = [u32::MAX; 8];
    unsafe {
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 8, r.as_ptr());
        glPixelMapusv(GL_PIXEL_MAP_I_TO_G, 8, g.as_ptr());
        glPixelMapuiv(GL_PIXEL_MAP_I_TO_A, 8, a.as_ptr());
    }
    assert_eq!(integer(GL_PIXEL_MAP_I_TO_R_SIZE), vec![8]);
    let mut back = [0u16; 8];
    unsafe { glGetPixelMapusv(GL_PIXEL_MAP_I_TO_G, back.as_mut_ptr()) };
    assert_eq!(back.to_vec(), g);
    let mut back = [0u32; 8];
    unsafe { glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_A, back.as_mut_ptr()) };
    assert_eq!(back, [u32::MAX; 8]);
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    let idx = [1u8, 2, 7];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    unsafe { glDrawPixels(3, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx.as_ptr().cast()) };
    // 1 → 3, 2 → 5, 7 → 15 & 7 = 7.
    let got = read_rgba(0, 0, 3, 1);
    assert_eq!(got[0], [153, 96, 0, 255]);
    assert_eq!(got[1], [255, 159, 0, 255]);
    // 0.3 · 255 is 76.5 in f32: the tie rounds to even, 76, as in both Mesa drivers.
    assert_eq!(got[2], [76, 223, 0, 255]);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    // ReadPixels applies the transfer too.
    glPixelTransferf(GL_ALPHA_SCALE, 0.0);
    glPixelTransferf(GL_ALPHA_BIAS, 0.5);
    assert_eq!(read_rgba(0, 0, 1, 1)[0][3], 128);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn stencil_and_depth_draw_pixels() {
    let _c = Ctx::new(8, 8);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glWindowPos2i(1, 1);
    glStencilMask(0x0f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let s = [0x12u8, 0xff, 0x07];
    unsafe { glDrawPixels(3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.as_ptr().cast()) };
    assert_eq!(read_stencil(0, 1, 5, 1), [0, 0x02, 0x0f, 0x07, 0]);
    glStencilMask(0xff);
    // Index offset and the S_TO_S map apply to stencil.
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    glPixelTransferi(GL_MAP_STENCIL, 1);
    let m = [9.0f32, 8.0, 7.0, 6.0];
    unsafe { glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, m.as_ptr()) };
    let s = [0u8, 1, 6];
    unsafe { glDrawPixels(3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.as_ptr().cast()) };
    assert_eq!(read_stencil(1, 1, 3, 1), [8, 7, 6]);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferi(GL_MAP_STENCIL, 0);
    // Stencil index bitmaps.
    glWindowPos2i(0, 3);
    unsafe {
        glDrawPixels(
            8,
            1,
            GL_STENCIL_INDEX,
            GL_BITMAP,
            [0b1000_0001u8].as_ptr().cast(),
        )
    };
    assert_eq!(read_stencil(0, 3, 8, 1), [1, 0, 0, 0, 0, 0, 0, 1]);
    // Depth through the depth test, with the raster colour.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.0, 0.0, 1.0);
    glWindowPos2i(0, 5);
    let z = [0.25f32, 0.5, 0.75, 1.0];
    unsafe { glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z.as_ptr().cast()) };
    assert!(close(
        &read_depth(0, 5, 4, 1),
        &[0.25, 0.5, 0.75, 1.0],
        1e-6
    ));
    assert_eq!(
        read_rgba(0, 5, 4, 1),
        [
            [0, 0, 255, 255],
            [0, 0, 255, 255],
            [0, 0, 255, 255],
            [0, 0, 0, 0]
        ]
    );
    let z = [0.5f32, 0.25, 0.8, 0.8];
    glColor3f(1.0, 0.0, 0.0);
    glWindowPos2i(0, 5); // the raster colour comes from here
    glPixelTransferf(GL_DEPTH_SCALE, 0.5);
    glPixelTransferf(GL_DEPTH_BIAS, 0.1);
    unsafe { glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z.as_ptr().cast()) };
    glPixelTransferf(GL_DEPTH_SCALE, 1.0);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0);
    let d = read_depth(0, 5, 4, 1);
    assert!(close(&d, &[0.25, 0.225, 0.5, 0.5], 1e-6), "{d:?}");
    assert_eq!(read_rgba(0, 5, 4, 1)[1], [255, 0, 0, 255]);
    assert_eq!(read_rgba(0, 5, 4, 1)[0], [0, 0, 255, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn copy_pixels_handles_overlap_zoom_and_every_buffer() {
    let _c = Ctx::new(16, 8);
    let row: Vec<[u8; 4]> = (0..8).map(|i| [i * 30, 255 - i * 30, i, 255]).collect();
    glWindowPos2i(0, 0);
    draw_rgba8(8, 1, &row);
    // Overlapping: copy [0, 8) to [2, 10): the source is read whole first.
    glWindowPos2i(2, 0);
    glCopyPixels(0, 0, 8, 1, GL_COLOR);
    let got = read_rgba(0, 0, 10, 1);
    assert_eq!(got[..2], row[..2]);
    assert_eq!(got[2..], row[..]);
    // And backwards.
    glWindowPos2i(0, 0);
    glCopyPixels(2, 0, 8, 1, GL_COLOR);
    assert_eq!(read_rgba(0, 0, 8, 1), row);
    // Zoomed copy with transfer.
    glWindowPos2i(0, 2);
    glPixelZoom(2.0, 2.0);
    glPixelTransferf(GL_RED_SCALE, 0.0);
    glCopyPixels(1, 0, 2, 1, GL_COLOR);
    glPixelZoom(1.0, 1.0);
    glPixelTransferf(GL_RED_SCALE, 1.0);
    let z = read_rgba(0, 2, 5, 2);
    let mut a = row[1];
    a[0] = 0;
    let mut b = row[2];
    b[0] = 0;
    assert_eq!(z[..5], [a, a, b, b, [0; 4]]);
    assert_eq!(z[5..], [a, a, b, b, [0; 4]]);
    // Source partly outside the window: only the inside part is copied.
    glWindowPos2i(5, 6);
    glCopyPixels(-2, 0, 4, 1, GL_COLOR);
    let got = read_rgba(5, 6, 4, 1);
    assert_eq!(got, [[0; 4], [0; 4], row[0], row[1]]);
    // Stencil and depth.
    glClearStencil(3);
    glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glWindowPos2i(0, 0);
    unsafe {
        glDrawPixels(
            2,
            1,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_BYTE,
            [5u8, 6].as_ptr().cast(),
        )
    };
    glWindowPos2i(1, 0);
    glCopyPixels(0, 0, 2, 1, GL_STENCIL);
    assert_eq!(read_stencil(0, 0, 4, 1), [5, 5, 6, 3]);
    // Depth is written only with the depth test on.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glWindowPos2i(0, 0);
    let d = [0.25f32, 0.75];
    unsafe { glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d.as_ptr().cast()) };
    glWindowPos2i(4, 4);
    glCopyPixels(0, 0, 2, 1, GL_DEPTH);
    assert!(close(&read_depth(4, 4, 3, 1), &[0.25, 0.75, 1.0], 1e-6));
    assert_eq!(error(), GL_NO_ERROR);
}

/// RGBA and BGRA bytes are copied from the colour buffer row by row: across tiles, with
/// the pack modes, clipped to the window, and with rows that overlap (ROW_LENGTH below
/// the width, where later rows win).
#[test]
fn read_pixels_byte_rows_with_pack_modes() {
    let (w, h) = (150, 90);
    let _c = Ctx::new(w, h);
    let px: Vec<[u8; 4]> = (0..w * h)
        .map(|i| [i as u8, (i / 7) as u8, (i / w) as u8, (i * 3 + 1) as u8])
        .collect();
    glWindowPos2i(0, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    draw_rgba8(w, h, &px);
    let at = |x: i32, y: i32| px[(y * w + x) as usize];
    // (x, y, width, height, row length, skip pixels, skip rows, alignment)
    for (x, y, rw, rh, row_length, skip_px, skip_rows, align) in [
        (0, 0, w, h, 0, 0, 0, 1),
        (5, 3, 130, 70, 141, 3, 2, 8),
        (-4, -2, 70, 20, 0, 1, 0, 4),
        (100, 60, 80, 40, 0, 0, 1, 2),
        (7, 1, 40, 5, 17, 0, 0, 1),
    ] {
        for format in [GL_RGBA, GL_BGRA] {
            let len = if row_length > 0 { row_length } else { rw } as usize;
            let stride = (len * 4).next_multiple_of(align as usize);
            let size = (skip_rows + rh) as usize * stride + (skip_px + rw) as usize * 4;
            let mut out = vec![0xEEu8; size + 64];
            let mut want = out.clone();
            for j in 0..rh {
                for i in 0..rw {
                    let (wx, wy) = (x + i, y + j);
                    if wx < 0 || wy < 0 || wx >= w || wy >= h {
                        continue;
                    }
                    let mut p = at(wx, wy);
                    if format == GL_BGRA {
                        p.swap(0, 2);
                    }
                    let o = (skip_rows + j) as usize * stride + (skip_px + i) as usize * 4;
                    want[o..o + 4].copy_from_slice(&p);
                }
            }
            glPixelStorei(GL_PACK_ROW_LENGTH, row_length);
            glPixelStorei(GL_PACK_SKIP_PIXELS, skip_px);
            glPixelStorei(GL_PACK_SKIP_ROWS, skip_rows);
            glPixelStorei(GL_PACK_ALIGNMENT, align);
            unsafe {
                glReadPixels(
                    x,
                    y,
                    rw,
                    rh,
                    format,
                    GL_UNSIGNED_BYTE,
                    out.as_mut_ptr().cast(),
                )
            };
            assert_eq!(error(), GL_NO_ERROR);
            assert!(
                out == want,
                "{format:#x} at {x},{y} {rw}x{rh} row {row_length}"
            );
        }
    }
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
}

#[test]
fn read_pixels_formats_and_types() {
    let _c = Ctx::new(4, 4);
    glWindowPos2i(0, 0);
    draw_rgba8(2, 1, &[[255, 128, 0, 64], [0, 255, 51, 255]]);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    let read = |format: GLenum, t: GLenum, n: usize| {
        let mut out = vec![0u8; n];
        unsafe { glReadPixels(0, 0, 2, 1, format, t, out.as_mut_ptr().cast()) };
        assert_eq!(error(), GL_NO_ERROR, "{format:#x} {t:#x}");
        out
    };
    assert_eq!(
        read(GL_BGRA, GL_UNSIGNED_BYTE, 8),
        [0, 128, 255, 64, 51, 255, 0, 255]
    );
    assert_eq!(read(GL_BGR, GL_UNSIGNED_BYTE, 6), [0, 128, 255, 51, 255, 0]);
    assert_eq!(read(GL_ALPHA, GL_UNSIGNED_BYTE, 2), [64, 255]);
    assert_eq!(read(GL_GREEN, GL_UNSIGNED_BYTE, 2), [128, 255]);
    // Luminance is R + G + B, clamped (4.3.2).
    assert_eq!(read(GL_LUMINANCE, GL_UNSIGNED_BYTE, 2), [255, 255]);
    assert_eq!(
        read(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 4),
        [255, 64, 255, 255]
    );
    let w = read(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 4);
    let p0 = u16::from_ne_bytes([w[0], w[1]]);
    assert_eq!(p0, (31 << 11) | (32 << 5));
    let w = read(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 8);
    assert_eq!(u32::from_ne_bytes([w[0], w[1], w[2], w[3]]), 0xff80_0040);
    let f = read(GL_RED, GL_FLOAT, 8);
    assert_eq!(f32::from_ne_bytes([f[0], f[1], f[2], f[3]]), 1.0);
    let b = read(GL_RED, GL_BYTE, 2);
    assert_eq!(b[0] as i8, 127);
    let s = read(GL_BLUE, GL_SHORT, 4);
    assert_eq!(
        i16::from_ne_bytes([s[2], s[3]]),
        ((51 * 257 - 1) / 2) as i16
    );
    let u = read(GL_ALPHA, GL_UNSIGNED_INT, 8);
    assert_eq!(u32::from_ne_bytes([u[4], u[5], u[6], u[7]]), u32::MAX);
    // Errors.
    let mut out = [0u8; 16];
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_COLOR_INDEX,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION, "no colour indices in RGBA");
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_RGB,
            GL_UNSIGNED_SHORT_4_4_4_4,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, out.as_mut_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe {
        glReadPixels(
            0,
            0,
            -1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_VALUE);
}

#[test]
fn pixel_command_errors() {
    let _c = ctx_with(4, 4, 0, 0, 0);
    let px = [0u8; 64];
    unsafe { glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_OPERATION, "no stencil buffer");
    unsafe { glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_OPERATION, "no depth buffer");
    glCopyPixels(0, 0, 1, 1, GL_DEPTH);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_STENCIL);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    assert_eq!(error(), GL_INVALID_ENUM);
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glDrawPixels(1, 1, GL_RGBA, 0x1234, px.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glDrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glDrawPixels(1, 1, GL_RGB, GL_BITMAP, px.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, px.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, std::ptr::null()) };
    assert_eq!(error(), GL_NO_ERROR, "NULL draws nothing");
    glPixelTransferf(0x1234, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    let m = [0.0f32; 3];
    unsafe { glPixelMapfv(0x1234, 2, m.as_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, m.as_ptr()) };
    assert_eq!(
        error(),
        GL_INVALID_VALUE,
        "I_TO_R's size must be a power of two"
    );
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, m.as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR, "R_TO_R's need not");
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, m.as_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, m.as_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    let mut out = [0.0f32; 4];
    unsafe { glGetPixelMapfv(0x1234, out.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, out.as_mut_ptr()) };
    assert_eq!(out[..3], [0.0; 3]);
    glAccum(GL_ACCUM, 1.0);
    assert_eq!(error(), GL_INVALID_OPERATION, "no accumulation buffer");
    glAccum(0x1234, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    // Colour buffers of a single-buffered context.
    glDrawBuffer(GL_BACK);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glDrawBuffer(GL_AUX0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glDrawBuffer(GL_RIGHT);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glDrawBuffer(0x1234);
    assert_eq!(error(), GL_INVALID_ENUM);
    glDrawBuffer(GL_FRONT_AND_BACK);
    assert_eq!(error(), GL_NO_ERROR, "names the front buffer, which exists");
    glDrawBuffer(GL_LEFT);
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_DRAW_BUFFER), vec![GL_LEFT as i32]);
    glReadBuffer(GL_BACK);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glReadBuffer(GL_NONE);
    assert_eq!(error(), GL_INVALID_ENUM);
    glReadBuffer(GL_FRONT_AND_BACK);
    assert_eq!(error(), GL_INVALID_ENUM);
    glReadBuffer(GL_FRONT_LEFT);
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_READ_BUFFER), vec![GL_FRONT_LEFT as i32]);
    // Inside glBegin/glEnd.
    glBegin(GL_POINTS);
    unsafe { glBitmap(0, 0, 0.0, 0.0, 1.0, 0.0, std::ptr::null()) };
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    for f in [
        || glPixelZoom(2.0, 2.0),
        || glPixelTransferf(GL_RED_SCALE, 2.0),
        || glCopyPixels(0, 0, 1, 1, GL_COLOR),
        || glWindowPos2f(1.0, 1.0),
        || glReadBuffer(GL_FRONT),
        || glClearAccum(1.0, 1.0, 1.0, 1.0),
    ] {
        glBegin(GL_POINTS);
        f();
        glEnd();
        assert_eq!(error(), GL_INVALID_OPERATION);
    }
    assert_eq!(float(GL_ZOOM_X), vec![1.0]);
    assert_eq!(float(GL_RED_SCALE), vec![1.0]);
    assert_eq!(float(GL_ACCUM_CLEAR_VALUE), vec![0.0; 4]);
}

#[test]
fn no_current_context_is_harmless() {
    // This thread has no context.
    unsafe {
        glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, [0u8; 4].as_ptr().cast());
        glBitmap(1, 1, 0.0, 0.0, 0.0, 0.0, [0u8].as_ptr());
        glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, [0f32; 1].as_mut_ptr());
    }
    glRasterPos2f(0.0, 0.0);
    glAccum(GL_LOAD, 1.0);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn draw_buffer_none_writes_no_colour() {
    let _c = Ctx::new(4, 4);
    glDrawBuffer(GL_NONE);
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glWindowPos2i(0, 0);
    draw_rgba8(1, 1, &[[9, 9, 9, 9]]);
    glDrawBuffer(GL_FRONT);
    assert_eq!(read_rgba(0, 0, 2, 1), [[0; 4], [0; 4]]);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(read_rgba(0, 0, 1, 1), [[255; 4]]);
}

#[test]
fn display_lists_keep_bitmaps_and_images_of_compile_time() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    let list = glGenLists(1);
    let mut bits = [0b1100_0000u8, 0, 0, 0];
    let mut img = [[0u8, 255, 0, 255]];
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    glNewList(list, GL_COMPILE);
    glColor3f(1.0, 0.0, 0.0);
    glRasterPos2i(0, 0);
    unsafe { glBitmap(8, 1, 0.0, 0.0, 0.0, 1.0, bits.as_ptr()) };
    draw_rgba8(1, 1, &img);
    glEndList();
    assert_eq!(c.covered(), 0, "GL_COMPILE draws nothing");
    // Changing the client memory and the unpack modes afterwards changes nothing.
    bits[0] = 0;
    img[0] = [0; 4];
    assert_eq!((bits[0], img[0]), (0, [0; 4]));
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
    glCallList(list);
    assert_eq!(c.pixel(0, 0), [255, 0, 0, 255]);
    assert_eq!(c.pixel(1, 0), [255, 0, 0, 255]);
    assert_eq!(c.pixel(2, 0), [0; 4]);
    assert_eq!(
        c.pixel(0, 1),
        [0, 255, 0, 255],
        "drawn after the bitmap's ymove"
    );
    assert_eq!(error(), GL_NO_ERROR);
}

/// Mesa's 16-bit accumulation arithmetic, written in f64 to check softgl against.
fn accum_model(ops: &[(GLenum, f32)], color: &[u8; 4], clear: f32) -> ([f64; 4], [u8; 4]) {
    let mut acc = [((65535.0 * clear as f64) as i64 - 1) / 2; 4].map(|v| v as f64);
    let mut out = *color;
    for &(op, value) in ops {
        let v = value as f64;
        for ch in 0..4 {
            let c = color[ch] as f64 / 255.0;
            acc[ch] = match op {
                GL_LOAD => (c * v * 32767.0).trunc(),
                GL_ACCUM => acc[ch] + (c * v * 32767.0).trunc(),
                GL_ADD => acc[ch] + (v * 32767.0).trunc(),
                GL_MULT => (acc[ch] * v).trunc(),
                _ => acc[ch],
            };
            if op == GL_RETURN {
                out[ch] = ((acc[ch] * v / 32767.0).clamp(0.0, 1.0) * 255.0).round() as u8;
            }
        }
    }
    (acc.map(|a| a / 32767.0), out)
}

#[test]
fn accumulation_sequences_match_f64_arithmetic() {
    let mut c = ctx_with(8, 8, 24, 8, 16);
    let color = [200u8, 100, 50, 255];
    let seqs: [&[(GLenum, f32)]; 4] = [
        &[
            (GL_LOAD, 0.25),
            (GL_ACCUM, 0.25),
            (GL_ACCUM, 0.5),
            (GL_RETURN, 1.0),
        ],
        &[
            (GL_ACCUM, 0.125),
            (GL_MULT, 2.0),
            (GL_ADD, 0.1),
            (GL_RETURN, 1.5),
        ],
        &[
            (GL_LOAD, 1.0),
            (GL_ADD, -0.5),
            (GL_MULT, 0.5),
            (GL_RETURN, 2.0),
        ],
        &[(GL_LOAD, 0.9), (GL_RETURN, 0.5)],
    ];
    for (i, seq) in seqs.iter().enumerate() {
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClearAccum(0.25, 0.25, 0.25, 0.25);
        glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
        glWindowPos2i(0, 0);
        draw_rgba8(1, 1, &[color]);
        for &(op, v) in seq.iter() {
            glAccum(op, v);
        }
        let (_, expect) = accum_model(seq, &color, 0.25);
        assert_eq!(c.pixel(0, 0), expect, "sequence {i}");
        // The rest of the window got the cleared accumulation value back.
        let (_, rest) = accum_model(seq, &[0; 4], 0.25);
        assert_eq!(c.pixel(5, 5), rest, "sequence {i}, cleared pixel");
    }
    assert_eq!(float(GL_ACCUM_CLEAR_VALUE), vec![0.25; 4]);
    glClearAccum(2.0, -3.0, 0.5, 0.0);
    assert_eq!(float(GL_ACCUM_CLEAR_VALUE), vec![1.0, -1.0, 0.5, 0.0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn accumulation_respects_scissor_and_colour_mask() {
    let mut c = ctx_with(8, 8, 24, 8, 16);
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 0.5);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 2, 2, 2);
    glColorMask(1, 0, 1, 1);
    glAccum(GL_RETURN, 1.0);
    glColorMask(1, 1, 1, 1);
    glDisable(GL_SCISSOR_TEST);
    // 0.5 is 16383 in the buffer; 16383/32767·255 = 127.496.
    assert_eq!(c.pixel(2, 2), [127, 0, 127, 127]);
    assert_eq!(c.pixel(3, 3), [127, 0, 127, 127]);
    assert_eq!(c.pixel(1, 2), [0; 4]);
    assert_eq!(c.pixel(4, 4), [0; 4]);
    // A scissored accum clear.
    glClearAccum(1.0, 0.0, 0.0, 1.0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    glClear(GL_ACCUM_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glAccum(GL_RETURN, 1.0);
    assert_eq!(c.pixel(0, 0), [255, 0, 0, 255]);
    assert_eq!(c.pixel(1, 1), [127, 127, 127, 127]);
}

/// ReadPixels of what DrawPixels wrote gives the client's bytes back, for every
/// format without luminance and every type, when the values are exact in 8 bits.
#[test]
fn draw_then_read_round_trips_every_format_and_type() {
    let _c = Ctx::new(8, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    let k = |i: usize| ((i * 61 + 7) % 256) as u8;
    // (type, bytes per element, encode of an 8-bit value, tolerance in code units)
    type Enc = fn(u8) -> u64;
    let types: [(GLenum, usize, Enc, u64); 7] = [
        (GL_UNSIGNED_BYTE, 1, |v| v as u64, 0),
        (GL_UNSIGNED_SHORT, 2, |v| v as u64 * 257, 0),
        (GL_UNSIGNED_INT, 4, |v| v as u64 * 16843009, 0),
        (GL_BYTE, 1, |v| (v / 2) as u64, 0),
        (GL_SHORT, 2, |v| (v as u64 * 257).saturating_sub(1) / 2, 1),
        (
            GL_INT,
            4,
            |v| (v as u64 * 16843009).saturating_sub(1) / 2,
            1,
        ),
        (GL_FLOAT, 4, |v| (v as f32 / 255.0).to_bits() as u64, 0),
    ];
    let formats = [
        GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_BGR, GL_RGBA, GL_BGRA,
    ];
    for format in formats {
        let n = match format {
            GL_RGB | GL_BGR => 3,
            GL_RGBA | GL_BGRA => 4,
            _ => 1,
        };
        for &(t, size, enc, tol) in &types {
            let codes: Vec<u64> = (0..4 * n).map(|i| enc(k(i))).collect();
            let data: Vec<u8> = codes
                .iter()
                .flat_map(|&c| c.to_ne_bytes()[..size].to_vec())
                .collect();
            glWindowPos2i(0, 0);
            unsafe { glDrawPixels(4, 1, format, t, data.as_ptr().cast()) };
            let mut back = vec![0u8; data.len()];
            unsafe { glReadPixels(0, 0, 4, 1, format, t, back.as_mut_ptr().cast()) };
            assert_eq!(error(), GL_NO_ERROR);
            for (i, (a, b)) in data.chunks(size).zip(back.chunks(size)).enumerate() {
                let mut x = [0u8; 8];
                let mut y = [0u8; 8];
                x[..size].copy_from_slice(a);
                y[..size].copy_from_slice(b);
                let (x, y) = (u64::from_ne_bytes(x), u64::from_ne_bytes(y));
                assert!(
                    x.abs_diff(y) <= tol,
                    "{format:#x} {t:#x} element {i}: wrote {x:#x}, read {y:#x}"
                );
            }
        }
    }
    // The packed types: every field value of the small fields, 8-bit-exact ones of
    // the 10-bit fields.
    let packed: [(GLenum, GLenum, usize); 12] = [
        (GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1),
        (GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, 1),
        (GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2),
        (GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 2),
        (GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2),
        (GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2),
        (GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 2),
        (GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2),
        (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4),
        (GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 4),
        (GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, 4),
        (GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, 4),
    ];
    for (format, t, size) in packed {
        let ten = matches!(
            t,
            GL_UNSIGNED_INT_10_10_10_2 | GL_UNSIGNED_INT_2_10_10_10_REV
        );
        let data: Vec<u8> = (0..8u32)
            .flat_map(|i| {
                let mut w = i.wrapping_mul(0x9E37_79B9) >> (32 - 8 * size as u32);
                if ten {
                    // 10-bit fields holding round(k·1023/255): exact through 8 bits.
                    let f = |k: u32| (k * 1023 + 127) / 255;
                    let (a, b, c) = (f(i * 37 % 256), f(i * 91 % 256), f(i * 13 % 256));
                    w = if t == GL_UNSIGNED_INT_10_10_10_2 {
                        (a << 22) | (b << 12) | (c << 2) | (i % 4)
                    } else {
                        a | (b << 10) | (c << 20) | ((i % 4) << 30)
                    };
                }
                w.to_ne_bytes()[..size].to_vec()
            })
            .collect();
        let data: Vec<u8> = if size == 2 {
            data.chunks(2)
                .map(|c| u16::from_ne_bytes([c[0], c[1]]))
                .flat_map(|v| v.to_ne_bytes())
                .collect()
        } else {
            data
        };
        glWindowPos2i(0, 0);
        unsafe { glDrawPixels(8, 1, format, t, data.as_ptr().cast()) };
        let mut back = vec![0u8; data.len()];
        unsafe { glReadPixels(0, 0, 8, 1, format, t, back.as_mut_ptr().cast()) };
        assert_eq!(error(), GL_NO_ERROR);
        assert_eq!(back, data, "{t:#x}");
    }
}

#[test]
fn extreme_positions_and_zooms_are_harmless() {
    let mut c = Ctx::new(8, 8);
    let px = [[255u8, 0, 0, 255]; 4];
    for (x, y, zx, zy) in [
        (1e30f32, 0.0f32, 1.0f32, 1.0f32),
        (-1e30, -1e30, 1.0, 1.0),
        (0.0, 0.0, 1e30, -1e30),
        (4.0, 4.0, f32::NAN, 1.0),
        (f32::INFINITY, 0.0, 1.0, 1.0),
        (0.0, 0.0, 0.0, 0.0),
    ] {
        glWindowPos2f(x, y);
        glPixelZoom(zx, zy);
        draw_rgba8(2, 2, &px);
        glCopyPixels(0, 0, 8, 8, GL_COLOR);
        unsafe { glBitmap(8, 1, 1e30, -1e30, 1e30, 0.0, [0xffu8].as_ptr()) };
    }
    glPixelZoom(1.0, 1.0);
    glCopyPixels(i32::MAX - 1, i32::MIN, i32::MAX, i32::MAX, GL_COLOR);
    assert_eq!(error(), GL_NO_ERROR);
    // A huge zoom from inside the window fills what is right of and above it.
    glClear(GL_COLOR_BUFFER_BIT);
    glWindowPos2i(4, 4);
    glPixelZoom(1e30, 1e30);
    draw_rgba8(1, 1, &px[..1]);
    glPixelZoom(1.0, 1.0);
    assert_eq!(c.covered(), 16);
}

#[test]
fn draw_pixels_honours_swap_bytes_and_skip_rows() {
    let _c = Ctx::new(4, 4);
    glWindowPos2i(0, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
    // 0x00ff byte-swapped is 0xff00 (65280/65535 -> 254); unswapped it would be 1.
    let v: [u16; 4] = [0x00ff, 0xffff, 0x0000, 0x00ff];
    unsafe { glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT, v.as_ptr().cast()) };
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    assert_eq!(read_rgba(0, 0, 1, 1)[0], [254, 255, 0, 254]);
    // SKIP_ROWS and ROW_LENGTH pick a sub-rectangle.
    let img: Vec<[u8; 4]> = (0..12).map(|i| [i as u8 * 20, 0, 0, 255]).collect();
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    unsafe { glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.as_ptr().cast()) };
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    let got: Vec<u8> = read_rgba(0, 0, 2, 2).iter().map(|p| p[0]).collect();
    assert_eq!(got, [100, 120, 180, 200]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn pixel_rectangles_are_fogged_by_the_raster_distance() {
    use softgl::ffi::lighting::*;
    let mut c = ctx_with(16, 16, 24, 8, 0);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogf(GL_FOG_START, 0.0);
    glFogf(GL_FOG_END, 10.0);
    let blue = [0.0f32, 0.0, 1.0, 1.0];
    unsafe { glFogfv(GL_FOG_COLOR, blue.as_ptr()) };
    // Eye distance 4 (spec 3.6.4: the fog coordinate is the raster distance): f = 0.6.
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos3f(0.0, 0.0, -4.0);
    assert_eq!(float(GL_CURRENT_RASTER_DISTANCE), vec![4.0]);
    draw_rgba8(2, 2, &[[255; 4]; 4]);
    assert_eq!(c.pixel(8, 8), [153, 153, 255, 255]);
    // A bitmap's fragments take the raster colour, then fog.
    glColor3f(1.0, 1.0, 0.0);
    glRasterPos3f(-1.0, -1.0, -4.0);
    let d = 18f32.sqrt();
    let bits = [0xffu8; 8];
    unsafe { glBitmap(8, 1, 0.0, 0.0, 0.0, 0.0, bits.as_ptr()) };
    let f = (10.0 - d) / 10.0;
    let want = [
        (255.0 * f).round() as u8,
        (255.0 * f).round() as u8,
        (255.0 * (1.0 - f)).round() as u8,
    ];
    let p = c.pixel(6, 6);
    assert!(
        p[..3].iter().zip(want).all(|(a, b)| a.abs_diff(b) <= 1),
        "{p:?} {want:?}"
    );
    // With the fog coordinate as source, the raster distance is that coordinate.
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD as i32);
    glFogCoordf(2.0);
    glRasterPos3f(0.5, 0.5, -4.0);
    draw_rgba8(1, 1, &[[255; 4]]);
    assert_eq!(c.pixel(9, 9), [204, 204, 255, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn accum_does_nothing_in_selection_or_feedback() {
    use softgl::ffi::select::*;
    let mut c = ctx_with(4, 4, 0, 0, 16);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    let mut sel = [0u32; 8];
    glSelectBuffer(8, sel.as_mut_ptr());
    glRenderMode(GL_SELECT);
    glAccum(GL_LOAD, 1.0);
    glRenderMode(GL_RENDER);
    glAccum(GL_RETURN, 1.0);
    // The accumulation buffer kept its clear value 0 (Mesa: the same).
    assert_eq!(c.pixel(1, 1), [0, 0, 0, 0]);
    // Errors are still given.
    glRenderMode(GL_SELECT);
    glAccum(0x1234, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    glRenderMode(GL_RENDER);
}

#[test]
fn accum_clear_value_as_integers_follows_table_4_6() {
    let _c = ctx_with(4, 4, 0, 0, 16);
    glClearAccum(-1.0, 0.5, 1.0, -0.5);
    // i = ((2^32 - 1) c - 1) / 2 (spec 6.1.2, table 4.6); Mesa gives c * (2^31 - 1)
    // truncated instead: -2147483647 1073741823 2147483647 -1073741823.
    let mut v = [0i32; 4];
    unsafe { softgl::ffi::get::glGetIntegerv(GL_ACCUM_CLEAR_VALUE, v.as_mut_ptr()) };
    assert_eq!(v, [i32::MIN, 1073741823, i32::MAX, -1073741824]);
}
