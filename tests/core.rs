//! The core driven from Rust through its C entry points: state defaults from the spec's
//! tables, each class of bad input, and rendering checks (fill rule, clipping, threads).

use softgl::ffi::get::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lighting::glFogf;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::osmesa::*;

mod common;
use common::ctx::*;

#[test]
fn defaults_follow_the_state_tables() {
    let _c = Ctx::new(64, 32);
    assert_eq!(integer(GL_VIEWPORT), vec![0, 0, 64, 32]);
    assert_eq!(integer(GL_SCISSOR_BOX), vec![0, 0, 64, 32]);
    assert_eq!(integer(GL_MATRIX_MODE), vec![GL_MODELVIEW as i32]);
    assert_eq!(float(GL_CURRENT_COLOR), vec![1.0; 4]);
    assert_eq!(float(GL_CURRENT_TEXTURE_COORDS), vec![0.0, 0.0, 0.0, 1.0]);
    assert_eq!(float(GL_CURRENT_NORMAL), vec![0.0, 0.0, 1.0]);
    assert_eq!(float(GL_DEPTH_RANGE), vec![0.0, 1.0]);
    assert_eq!(integer(GL_DEPTH_FUNC), vec![GL_LESS as i32]);
    assert_eq!(integer(GL_SHADE_MODEL), vec![GL_SMOOTH as i32]);
    assert_eq!(integer(GL_CULL_FACE_MODE), vec![GL_BACK as i32]);
    assert_eq!(integer(GL_FRONT_FACE), vec![GL_CCW as i32]);
    assert_eq!(integer(GL_BLEND_SRC), vec![GL_ONE as i32]);
    assert_eq!(integer(GL_BLEND_DST), vec![GL_ZERO as i32]);
    assert_eq!(integer(GL_ALPHA_TEST_FUNC), vec![GL_ALWAYS as i32]);
    assert_eq!(integer(GL_STENCIL_FUNC), vec![GL_ALWAYS as i32]);
    // "1's" of the 8 stencil bits, as Mesa 22.3 answers (the differential fuzzer).
    assert_eq!(integer(GL_STENCIL_VALUE_MASK), vec![255]);
    assert_eq!(integer(GL_UNPACK_ALIGNMENT), vec![4]);
    assert_eq!(integer(GL_PACK_ALIGNMENT), vec![4]);
    assert_eq!(integer(GL_DEPTH_BITS), vec![24]);
    assert_eq!(integer(GL_STENCIL_BITS), vec![8]);
    assert_eq!(integer(GL_MODELVIEW_STACK_DEPTH), vec![1]);
    assert!(integer(GL_MAX_MODELVIEW_STACK_DEPTH)[0] >= 32);
    assert!(integer(GL_MAX_PROJECTION_STACK_DEPTH)[0] >= 2);
    assert!(integer(GL_MAX_TEXTURE_STACK_DEPTH)[0] >= 2);
    assert_eq!(float(GL_MODELVIEW_MATRIX), Mat::IDENTITY.to_vec());
    assert_eq!(glIsEnabled(GL_DITHER), 1);
    for cap in [
        GL_DEPTH_TEST,
        GL_BLEND,
        GL_ALPHA_TEST,
        GL_CULL_FACE,
        GL_SCISSOR_TEST,
        GL_STENCIL_TEST,
        GL_TEXTURE_2D,
        GL_LIGHTING,
    ] {
        assert_eq!(glIsEnabled(cap), 0, "{cap:#x}");
    }
    let mut b = [9u8; 4];
    unsafe { glGetBooleanv(GL_COLOR_WRITEMASK, b.as_mut_ptr()) };
    assert_eq!(b, [1; 4]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

struct Mat;
impl Mat {
    const IDENTITY: [f32; 16] = [
        1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.,
    ];
}

#[test]
fn errors_for_bad_enums_values_and_begin_end() {
    let _c = Ctx::new(8, 8);
    // Unknown enums.
    glEnable(0x1234);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glDepthFunc(GL_ZERO);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glMatrixMode(GL_COLOR);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glBegin(GL_POLYGON + 1);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert!(glGetString(0x42).is_null());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // Negative sizes and bad values.
    glViewport(0, 0, -1, 4);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glScissor(0, 0, 4, -4);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glClear(0x8000_0000);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glOrtho(0.0, 0.0, 0.0, 1.0, 0.0, 1.0);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 0.0, 1.0);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 3);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    // The first error sticks until read.
    glEnable(0x1234);
    glViewport(0, 0, -1, -1);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // glEnd without glBegin, and commands the spec forbids between them.
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glEnable(GL_DEPTH_TEST);
    glVertex2f(0.0, 0.0);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glIsEnabled(GL_DEPTH_TEST), 0);
    glBegin(GL_POINTS);
    glBegin(GL_POINTS);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glBegin(GL_LINES);
    assert_eq!(
        glGetError(),
        GL_NO_ERROR,
        "glGetError inside glBegin returns 0"
    );
    glEnd();
    assert_eq!(
        glGetError(),
        GL_INVALID_OPERATION,
        "...and records INVALID_OPERATION"
    );
    // NULL pointers where GL expects arrays are ignored, not followed.
    unsafe {
        glVertex3fv(std::ptr::null());
        glLoadMatrixf(std::ptr::null());
        glGetIntegerv(GL_VIEWPORT, std::ptr::null_mut());
        glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, std::ptr::null_mut());
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn matrix_stacks_overflow_and_underflow() {
    let _c = Ctx::new(4, 4);
    glPopMatrix();
    assert_eq!(glGetError(), GL_STACK_UNDERFLOW);
    let max = integer(GL_MAX_MODELVIEW_STACK_DEPTH)[0];
    for _ in 1..max {
        glPushMatrix();
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    glTranslatef(1.0, 2.0, 3.0);
    glPushMatrix();
    assert_eq!(glGetError(), GL_STACK_OVERFLOW);
    assert_eq!(integer(GL_MODELVIEW_STACK_DEPTH), vec![max]);
    assert_eq!(float(GL_MODELVIEW_MATRIX)[12..15], [1.0, 2.0, 3.0]);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glPopMatrix();
    glPopMatrix();
    assert_eq!(glGetError(), GL_STACK_UNDERFLOW);
}

#[test]
fn no_current_context_is_harmless() {
    std::thread::spawn(|| {
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glVertex2f(0.0, 0.0);
        glEnd();
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert!(glGetString(GL_VERSION).is_null());
        assert!(OSMesaGetCurrentContext().is_null());
        // A forged handle is refused.
        let mut buf = [0u8; 16];
        assert_eq!(
            OSMesaMakeCurrent(
                8 as OSMesaContext,
                buf.as_mut_ptr().cast(),
                GL_UNSIGNED_BYTE,
                2,
                2
            ),
            0
        );
        OSMesaDestroyContext(8 as OSMesaContext);
    })
    .join()
    .unwrap();
}

#[test]
fn osmesa_rejects_bad_attributes_and_buffers() {
    assert!(OSMesaCreateContextExt(0x9999, 24, 8, 0, std::ptr::null_mut()).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, std::ptr::null_mut()).is_null());
    let core = [OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0];
    assert!(unsafe { OSMesaCreateContextAttribs(core.as_ptr(), std::ptr::null_mut()) }.is_null());
    let v3 = [OSMESA_CONTEXT_MAJOR_VERSION, 3, 0];
    assert!(unsafe { OSMesaCreateContextAttribs(v3.as_ptr(), std::ptr::null_mut()) }.is_null());
    let unknown = [0x7777, 1, 0];
    assert!(
        unsafe { OSMesaCreateContextAttribs(unknown.as_ptr(), std::ptr::null_mut()) }.is_null()
    );
    let good = [OSMESA_FORMAT, OSMESA_BGRA as i32, OSMESA_DEPTH_BITS, 16, 0];
    let ctx = unsafe { OSMesaCreateContextAttribs(good.as_ptr(), std::ptr::null_mut()) };
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; 4 * 4 * 4];
    let p = buf.as_mut_ptr().cast();
    assert_eq!(
        OSMesaMakeCurrent(ctx, p, GL_FLOAT, 4, 4),
        0,
        "BGRA takes only unsigned bytes"
    );
    assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 0, 4), 0);
    assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 4, -4), 0);
    assert_eq!(
        OSMesaMakeCurrent(ctx, std::ptr::null_mut(), GL_UNSIGNED_BYTE, 4, 4),
        0
    );
    assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 4, 4), 1);
    assert_eq!(OSMesaGetCurrentContext(), ctx);
    assert_eq!(integer(GL_DEPTH_BITS), vec![16]);
    let mut v = 0;
    unsafe { OSMesaGetIntegerv(OSMESA_FORMAT, &mut v) };
    assert_eq!(v as GLenum, OSMESA_BGRA);
    unsafe { OSMesaGetIntegerv(0x99, &mut v) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -2);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    // BGRA order lands in the caller's buffer.
    glClearColor(1.0, 0.5, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(&buf[..4], &[0, 128, 255, 255]);
    assert_eq!(
        OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0),
        1
    );
    assert!(OSMesaGetCurrentContext().is_null());
    OSMesaDestroyContext(ctx);
    OSMesaDestroyContext(ctx); // a second destroy is ignored
}

#[test]
fn y_up_and_row_length_place_rows() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, std::ptr::null_mut());
    let (w, h, row) = (3, 2, 5);
    let mut buf = vec![7u8; (row * h * 3) as usize];
    assert_eq!(
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h),
        1
    );
    OSMesaPixelStore(OSMESA_ROW_LENGTH, row);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1); // the bottom-left pixel
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    // Y down: the bottom row is the buffer's second row, at offset row*3.
    assert_eq!(
        &buf[(row * 3) as usize..(row * 3 + 3) as usize],
        &[255, 255, 255]
    );
    assert_eq!(&buf[0..3], &[0, 0, 0]);
    // Bytes past the width of a row are the caller's: untouched.
    assert_eq!(buf[(w * 3) as usize], 7);
    OSMesaDestroyContext(ctx);
}

#[test]
fn shared_edges_are_hit_exactly_once() {
    // A fan of thin triangles around an off-grid centre, additively blended: any pixel
    // hit twice would read 2, a gap would read 0.
    let mut c = Ctx::new(97, 89);
    ortho(&c);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    let unit = 1.0 / 255.0;
    glColor4f(unit, unit, unit, unit);
    let (cx, cy) = (48.37f32, 44.61f32);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(cx, cy);
    let n = 37;
    for i in 0..=n {
        let a = i as f32 / n as f32 * std::f32::consts::TAU;
        glVertex2f(cx + 200.0 * a.cos(), cy + 200.0 * a.sin());
    }
    glEnd();
    glFinish();
    let mut counts = [0usize; 4];
    for p in c.buf.chunks(4) {
        counts[p[0].min(3) as usize] += 1;
    }
    assert_eq!(counts[0], 0, "gaps");
    assert_eq!(counts[2] + counts[3], 0, "pixels hit twice");
    assert_eq!(counts[1], (c.w * c.h) as usize);
    let _ = c.pixel(0, 0);
}

#[test]
fn pixel_centres_and_the_top_left_rule() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    glColor3f(1.0, 0.0, 0.0);
    // A rectangle on integer edges covers exactly the pixels whose centres it contains.
    glRecti(2, 3, 7, 11);
    assert_eq!(c.covered(), 5 * 8);
    assert_eq!(c.pixel(2, 3)[0], 255);
    assert_eq!(c.pixel(6, 10)[0], 255);
    assert_eq!(c.pixel(7, 10)[0], 0);
    assert_eq!(c.pixel(6, 11)[0], 0);
    // A right triangle whose hypotenuse passes exactly through pixel centres.
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.5, 0.5);
    glVertex2f(8.5, 0.5);
    glVertex2f(0.5, 8.5);
    glEnd();
    // As llvmpipe: centres on the left edge (x = 0.5) and the bottom edge (y = 0.5) are
    // in, on the hypotenuse x + y = 9 (a right edge) out.
    assert_eq!(c.pixel(0, 4)[0], 255);
    assert_eq!(c.pixel(4, 0)[0], 255);
    assert_eq!(c.pixel(4, 4)[0], 0); // centre (4.5, 4.5) lies on x + y = 9
    assert_eq!(c.pixel(3, 4)[0], 255);
    // The mirror image: top and right edges are out.
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(8.5, 8.5);
    glVertex2f(0.5, 8.5);
    glVertex2f(8.5, 0.5);
    glEnd();
    assert_eq!(c.pixel(4, 8)[0], 0);
    assert_eq!(c.pixel(8, 4)[0], 0);
    assert_eq!(c.pixel(4, 4)[0], 255);
}

#[test]
fn clipping_near_plane_and_behind_the_eye() {
    let mut c = Ctx::new(32, 32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0, 0.0, 0.0);
    // A floor quad running from behind the eye to far in front.
    glBegin(GL_QUADS);
    glVertex3f(-1.0, -1.0, 5.0);
    glVertex3f(1.0, -1.0, 5.0);
    glVertex3f(1.0, -1.0, -50.0);
    glVertex3f(-1.0, -1.0, -50.0);
    glEnd();
    let n = c.covered();
    // Only the lower half of the view shows the floor.
    assert!(n > 0 && n <= 32 * 16, "{n}");
    assert_eq!(c.pixel(16, 20)[0], 0);
    assert_eq!(c.pixel(16, 2)[0], 255);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn extreme_coordinates_do_not_crash() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    for v in [1e30f32, -1e30, f32::NAN, f32::INFINITY, 1e-40, 3e9] {
        glBegin(GL_TRIANGLES);
        glVertex2f(0.0, 0.0);
        glVertex2f(v, 1.0);
        glVertex2f(1.0, v);
        glEnd();
        glBegin(GL_LINES);
        glVertex4f(0.0, 0.0, 0.0, v);
        glVertex2f(v, v);
        glEnd();
        glBegin(GL_POINTS);
        glVertex2f(v, 3.0);
        glEnd();
    }
    let _ = c.covered();
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn depth_test_and_read_pixels() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)] {
        glVertex3f(x, y, 0.5); // window z = 0.25
    }
    glEnd();
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (4.0, 0.0), (4.0, 8.0), (0.0, 8.0)] {
        glVertex3f(x, y, -0.5); // window z = 0.75: behind
    }
    glEnd();
    assert_eq!(c.pixel(1, 1), [0, 255, 0, 255]);
    let mut px = [0u8; 8 * 8 * 3];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe { glReadPixels(0, 0, 8, 8, GL_RGB, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
    assert_eq!(&px[..3], &[0, 255, 0]);
    let mut z = [0f32; 4];
    unsafe {
        glReadPixels(
            2,
            2,
            2,
            2,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            z.as_mut_ptr().cast(),
        )
    };
    assert!((z[0] - 0.25).abs() < 1e-6, "{z:?}");
    // Reading partly outside the window writes only the inside part.
    let mut out = [9u8; 4 * 4 * 4];
    unsafe {
        glReadPixels(
            6,
            6,
            4,
            4,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&out[..4], &[0, 255, 0, 255]);
    assert_eq!(&out[8..12], &[9; 4]);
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
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE_3_3_2,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
}

fn render_fan(threads: usize) -> Vec<u8> {
    let mut c = Ctx::new(300, 200);
    softgl::context::with_current((), |ctx| ctx.raster.threads = threads);
    ortho(&c);
    glBegin(GL_TRIANGLES);
    for i in 0..500 {
        let f = i as f32;
        glColor3f((f * 0.37).fract(), (f * 0.11).fract(), (f * 0.73).fract());
        glVertex2f((f * 7.3) % 300.0, (f * 3.1) % 200.0);
        glVertex2f((f * 13.7) % 300.0, (f * 5.9) % 200.0);
        glVertex2f((f * 2.9) % 300.0, (f * 11.3) % 200.0);
    }
    glEnd();
    glFinish();
    std::mem::take(&mut c.buf)
}

#[test]
fn images_are_identical_for_any_thread_count() {
    let one = render_fan(1);
    assert_eq!(one, render_fan(2));
    assert_eq!(one, render_fan(5));
}

/// A perspective, depth-tested, mipmapped, fogged and blended scene at one quality.
fn render_textured(threads: usize, quality: softgl::raster::quality::Quality) -> Vec<u8> {
    let mut c = Ctx::new(150, 130);
    softgl::context::with_current((), |ctx| {
        ctx.raster.threads = threads;
        ctx.quality = quality;
    });
    let tex: Vec<u8> = (0..64 * 64 * 4).map(|i| (i * 37 % 251) as u8).collect();
    unsafe {
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE as i32);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            64,
            64,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            tex.as_ptr().cast(),
        );
    }
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_LINEAR_MIPMAP_LINEAR as i32,
    );
    glEnable(GL_TEXTURE_2D);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glFogf(GL_FOG_DENSITY, 0.2);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    for i in 0..60 {
        let f = i as f32;
        glColor4f(
            (f * 0.37).fract(),
            (f * 0.11).fract(),
            (f * 0.73).fract(),
            0.8,
        );
        for k in 0..3 {
            let g = f * 3.0 + k as f32;
            glTexCoord2f((g * 0.71).fract() * 4.0, (g * 0.29).fract() * 4.0);
            glVertex3f(
                (g * 1.37).fract() * 4.0 - 2.0,
                (g * 0.53).fract() * 4.0 - 2.0,
                -1.5 - (g * 0.17).fract() * 6.0,
            );
        }
    }
    glEnd();
    glFinish();
    std::mem::take(&mut c.buf)
}

#[test]
fn textured_images_are_identical_for_any_thread_count_at_every_quality() {
    use softgl::raster::quality::Quality;
    for q in [Quality::Exact, Quality::Balanced, Quality::Fast] {
        let one = render_textured(1, q);
        assert!(one.iter().any(|&b| b != 0), "{q:?} drew nothing");
        assert_eq!(one, render_textured(3, q), "{q:?}");
    }
}

#[test]
fn contexts_render_on_several_threads_at_once() {
    let handles: Vec<_> = (0..4)
        .map(|_| std::thread::spawn(|| render_fan(2)))
        .collect();
    let images: Vec<_> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    for img in &images {
        assert_eq!(img, &images[0]);
    }
}

#[test]
fn texture_commands_reject_bad_input() {
    let _c = Ctx::new(8, 8);
    let img = [255u8; 4 * 4 * 4];
    let p = img.as_ptr().cast();
    unsafe {
        glTexImage2D(
            GL_TEXTURE_1D,
            0,
            GL_RGBA as i32,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        assert_eq!(glGetError(), GL_INVALID_ENUM, "2D image into a 1D target");
        glTexImage2D(
            GL_TEXTURE_2D,
            3, // level 0 stays undefined for the glTexSubImage2D check below
            GL_RGBA as i32,
            3,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        // ARB_texture_non_power_of_two (claimed) lifts the power-of-two rule.
        assert_eq!(glGetError(), GL_NO_ERROR, "a 3×4 image is accepted");
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            -4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            1 << 30,
            1 << 30,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        );
        assert_ne!(glGetError(), GL_NO_ERROR, "larger than MAX_TEXTURE_SIZE");
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            4,
            4,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        assert_eq!(glGetError(), GL_INVALID_VALUE, "border 2");
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            0x1234,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        assert_eq!(glGetError(), GL_INVALID_VALUE, "unknown internal format");
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            4,
            4,
            0,
            0x1234,
            GL_UNSIGNED_BYTE,
            p,
        );
        assert_eq!(glGetError(), GL_INVALID_ENUM, "unknown format");
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, p);
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "level never defined");
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            p,
        );
        assert_eq!(glGetError(), GL_NO_ERROR);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, p);
        assert_eq!(glGetError(), GL_INVALID_VALUE, "region outside the image");
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexParameteri(0x1234, GL_TEXTURE_MIN_FILTER, GL_LINEAR as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DOT3_RGB as i32);
    assert_eq!(
        glGetError(),
        GL_INVALID_ENUM,
        "DOT3_RGB is a combiner, not a mode"
    );
    let mut names = [0u32; 2];
    unsafe { glGenTextures(-1, names.as_mut_ptr()) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    unsafe { glGenTextures(2, names.as_mut_ptr()) };
    assert!(names[0] != 0 && names[0] != names[1]);
    assert_eq!(
        glIsTexture(names[0]),
        0,
        "a name is a texture only once bound"
    );
    glBindTexture(GL_TEXTURE_2D, names[0]);
    assert_eq!(glIsTexture(names[0]), 1);
    glBindTexture(GL_TEXTURE_1D, names[0]);
    assert_eq!(
        glGetError(),
        GL_INVALID_OPERATION,
        "bound before to another target"
    );
    unsafe { glDeleteTextures(1, names.as_ptr()) };
    assert_eq!(
        integer(GL_TEXTURE_BINDING_2D),
        vec![0],
        "deleting a bound texture binds 0"
    );
    assert_eq!(glIsTexture(names[0]), 0);
    unsafe { glDeleteTextures(-1, names.as_ptr()) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
}

// ---- derived snapshots: rebuilt only for the state groups that changed ----

use softgl::ffi::lighting::*;
use softgl::ffi::lists::*;
use softgl::ffi::primitive::*;
use softgl::state::dirty::{Dirty, Rebuilds};

fn rebuilds() -> Rebuilds {
    softgl::context::with_current(Rebuilds::default(), |c| c.rebuilds)
}

/// A 2×2 RGBA texture, bound to TEXTURE_2D, NEAREST.
fn snapshot_texture(texels: [[u8; 4]; 4]) -> u32 {
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_flattened().as_ptr().cast(),
        )
    };
    t
}

/// A lit, textured quad over the window's x range [x0, x1), z 0.
fn snapshot_quad(x0: f32, x1: f32) {
    // Normals that differ, so that smooth and flat shading differ when lit.
    glBegin(GL_QUADS);
    glNormal3f(0.0, 0.0, 1.0);
    glTexCoord2f(0.0, 0.0);
    glVertex3f(x0, 2.0, 0.0);
    glNormal3f(0.6, 0.0, 0.8);
    glTexCoord2f(1.0, 0.0);
    glVertex3f(x1, 2.0, 0.0);
    glNormal3f(0.0, 0.6, 0.8);
    glTexCoord2f(1.0, 1.0);
    glVertex3f(x1, 30.0, 0.0);
    glNormal3f(-0.6, 0.0, 0.8);
    glTexCoord2f(0.0, 1.0);
    glVertex3f(x0, 30.0, 0.0);
    glEnd();
}

#[test]
fn a_matrix_change_rebuilds_no_sampler() {
    let mut c = Ctx::new(32, 32);
    ortho(&c);
    let green = snapshot_texture([[0, 255, 0, 255]; 4]);
    snapshot_texture([[255, 0, 0, 255]; 4]);
    glEnable(GL_TEXTURE_2D);
    snapshot_quad(0.0, 4.0);
    let r0 = rebuilds();
    // glPushMatrix, glTranslate, glPopMatrix between batches: only the vertex
    // program's matrices are brought up to date.
    for k in 1..4 {
        glPushMatrix();
        glTranslatef(8.0 * k as f32, 0.0, 0.0);
        snapshot_quad(0.0, 4.0);
        glPopMatrix();
    }
    let r1 = rebuilds();
    assert_eq!(r1.samplers, r0.samplers, "{r0:?} {r1:?}");
    assert_eq!(r1.draw_states, r0.draw_states, "{r0:?} {r1:?}");
    assert_eq!(r1.vertex_programs, r0.vertex_programs, "{r0:?} {r1:?}");
    assert_eq!(r1.vertex_matrices, r0.vertex_matrices + 3, "{r0:?} {r1:?}");
    // The last glPopMatrix, then a batch with no change between: nothing derived again.
    snapshot_quad(0.0, 4.0);
    let r1 = rebuilds();
    assert_eq!(r1.vertex_matrices, r0.vertex_matrices + 4, "{r0:?} {r1:?}");
    snapshot_quad(0.0, 4.0);
    assert_eq!(rebuilds(), r1);
    // Blending is fragment state: the snapshot again, its samplers kept.
    glEnable(GL_BLEND);
    snapshot_quad(0.0, 4.0);
    let r2 = rebuilds();
    assert_eq!(r2.draw_states, r1.draw_states + 1);
    assert_eq!(r2.samplers, r1.samplers);
    // A binding: the samplers again.
    glBindTexture(GL_TEXTURE_2D, green);
    glDisable(GL_BLEND);
    snapshot_quad(0.0, 4.0);
    let r3 = rebuilds();
    assert_eq!(r3.samplers, r2.samplers + 1);
    // Neither touched the vertex program.
    assert_eq!(r3.vertex_programs, r1.vertex_programs);
    // Every change took effect: a quad at each translation, the last one green.
    assert_eq!(c.pixel(2, 16), [0, 255, 0, 255]);
    for k in 1..4 {
        assert_eq!(c.pixel(8 * k + 2, 16), [255, 0, 0, 255], "quad {k}");
        assert_eq!(c.pixel(8 * k + 6, 16), [0, 0, 0, 0], "gap {k}");
    }
}

#[test]
fn display_lists_replay_without_rebuilding_unchanged_state() {
    let mut c = Ctx::new(32, 32);
    ortho(&c);
    snapshot_texture([[0, 0, 255, 255]; 4]);
    glEnable(GL_TEXTURE_2D);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTranslatef(8.0, 0.0, 0.0);
    snapshot_quad(0.0, 4.0);
    glEndList();
    glCallList(list);
    let r0 = rebuilds();
    glCallList(list);
    glCallList(list);
    let r1 = rebuilds();
    assert_eq!(r1.samplers, r0.samplers);
    assert_eq!(r1.draw_states, r0.draw_states);
    assert_eq!(r1.vertex_programs, r0.vertex_programs);
    assert_eq!(r1.vertex_matrices, r0.vertex_matrices + 2);
    for k in 1..4 {
        assert_eq!(c.pixel(8 * k + 2, 16), [0, 0, 255, 255], "quad {k}");
    }
}

/// Draws a lit, textured, depth-tested batch, makes `change`, draws three more batches
/// (a quad, a line, a point), optionally throwing every snapshot away after the change
/// (what every state command did before the snapshots had groups). The image.
fn draw_around_change(change: &dyn Fn(), invalidate_all: bool) -> Vec<u8> {
    let c = Ctx::new(32, 32);
    ortho(&c);
    let white = [1.0f32, 1.0, 1.0, 1.0];
    let pos = [0.3f32, 0.4, 1.0, 0.0];
    unsafe {
        glLightfv(GL_LIGHT0, GL_POSITION, pos.as_ptr());
        glLightfv(GL_LIGHT0, GL_DIFFUSE, white.as_ptr());
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    snapshot_texture([
        [255, 128, 0, 255],
        [0, 255, 128, 200],
        [128, 0, 255, 100],
        [255, 255, 255, 50],
    ]);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
    glClearColor(0.1, 0.2, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    snapshot_quad(1.0, 9.0);
    change();
    if invalidate_all {
        softgl::context::with_current((), |c| c.invalidate(Dirty::ALL));
    }
    snapshot_quad(4.0, 20.0);
    glBegin(GL_LINES);
    glTexCoord2f(0.3, 0.6);
    glVertex3f(2.0, 5.5, 0.0);
    glVertex3f(30.0, 27.5, 0.0);
    glEnd();
    glBegin(GL_POINTS);
    glTexCoord2f(0.7, 0.2);
    glVertex3f(25.5, 8.5, 0.0);
    glEnd();
    glFinish();
    c.buf.clone()
}

/// A state command (or a few) made between two batches.
type StateChange = Box<dyn Fn()>;

#[test]
fn each_state_group_change_takes_effect_between_batches() {
    let changes: Vec<(&str, StateChange)> = vec![
        ("glTranslate", Box::new(|| glTranslatef(3.0, 1.0, 0.0))),
        ("glRotate", Box::new(|| glRotatef(10.0, 0.0, 0.0, 1.0))),
        (
            "glLoadIdentity of the projection",
            Box::new(|| {
                glMatrixMode(GL_PROJECTION);
                glLoadIdentity();
                glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
                glMatrixMode(GL_MODELVIEW);
            }),
        ),
        (
            "the texture matrix",
            Box::new(|| {
                glMatrixMode(GL_TEXTURE);
                glTranslatef(0.5, 0.0, 0.0);
                glMatrixMode(GL_MODELVIEW);
            }),
        ),
        (
            "glPopMatrix",
            Box::new(|| {
                glPushMatrix();
                glTranslatef(5.0, 0.0, 0.0);
                glPushMatrix();
                glPopMatrix();
            }),
        ),
        ("glViewport", Box::new(|| glViewport(4, 4, 20, 20))),
        ("glDepthRange", Box::new(|| glDepthRange(0.5, 1.0))),
        (
            "glScissor",
            Box::new(|| {
                glScissor(6, 6, 12, 12);
                glEnable(GL_SCISSOR_TEST);
            }),
        ),
        ("glShadeModel", Box::new(|| glShadeModel(GL_FLAT))),
        (
            "glCullFace",
            Box::new(|| {
                glEnable(GL_CULL_FACE);
                glCullFace(GL_FRONT);
            }),
        ),
        (
            "glFrontFace",
            Box::new(|| {
                glEnable(GL_CULL_FACE);
                glFrontFace(GL_CW);
            }),
        ),
        ("glDepthFunc", Box::new(|| glDepthFunc(GL_GREATER))),
        (
            "glDepthMask",
            Box::new(|| {
                glDepthMask(0);
                glDepthFunc(GL_LESS);
            }),
        ),
        (
            "glBlendFunc",
            Box::new(|| {
                glEnable(GL_BLEND);
                glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            }),
        ),
        (
            "glAlphaFunc",
            Box::new(|| {
                glEnable(GL_ALPHA_TEST);
                glAlphaFunc(GL_GREATER, 0.5);
            }),
        ),
        ("glColorMask", Box::new(|| glColorMask(1, 0, 1, 1))),
        (
            "glLogicOp",
            Box::new(|| {
                glEnable(GL_COLOR_LOGIC_OP);
                glLogicOp(GL_XOR);
            }),
        ),
        (
            "glTexEnv",
            Box::new(|| glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32)),
        ),
        (
            "glDisable(TEXTURE_2D)",
            Box::new(|| glDisable(GL_TEXTURE_2D)),
        ),
        (
            "glBindTexture",
            Box::new(|| {
                snapshot_texture([[40, 80, 120, 255]; 4]);
            }),
        ),
        (
            "glTexParameter",
            Box::new(|| glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as i32)),
        ),
        (
            "glTexGen",
            Box::new(|| {
                glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as i32);
                glEnable(GL_TEXTURE_GEN_S);
            }),
        ),
        (
            "glLight",
            Box::new(|| {
                let red = [1.0f32, 0.0, 0.0, 1.0];
                unsafe { glLightfv(GL_LIGHT0, GL_DIFFUSE, red.as_ptr()) };
            }),
        ),
        (
            "glLightModel",
            Box::new(|| {
                let a = [0.8f32, 0.1, 0.1, 1.0];
                unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a.as_ptr()) };
            }),
        ),
        (
            "glMaterial",
            Box::new(|| {
                let m = [0.2f32, 0.9, 0.2, 1.0];
                unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, m.as_ptr()) };
            }),
        ),
        ("glDisable(LIGHTING)", Box::new(|| glDisable(GL_LIGHTING))),
        (
            "glColorMaterial",
            Box::new(|| {
                glColor4f(0.0, 0.0, 1.0, 1.0);
                glEnable(GL_COLOR_MATERIAL);
            }),
        ),
        (
            "glFog",
            Box::new(|| {
                glFogi(GL_FOG_MODE, GL_LINEAR as i32);
                glFogf(GL_FOG_START, -1.0);
                glFogf(GL_FOG_END, 1.0);
                glEnable(GL_FOG);
            }),
        ),
        (
            "glClipPlane",
            Box::new(|| {
                let p = [1.0f64, 0.0, 0.0, -12.0];
                unsafe { glClipPlane(GL_CLIP_PLANE0, p.as_ptr()) };
                glEnable(GL_CLIP_PLANE0);
            }),
        ),
        ("glPointSize", Box::new(|| glPointSize(5.0))),
        // The enables of point, line and polygon rasterization alone: their other
        // state set, and a batch drawn, before them.
        (
            "glEnable(POINT_SMOOTH)",
            Box::new(|| {
                glPointSize(6.0);
                snapshot_quad(26.0, 28.0);
                glEnable(GL_POINT_SMOOTH);
            }),
        ),
        (
            "glEnable(LINE_STIPPLE)",
            Box::new(|| {
                glLineStipple(1, 0x0f0f);
                snapshot_quad(26.0, 28.0);
                glEnable(GL_LINE_STIPPLE);
            }),
        ),
        (
            "glEnable(LINE_SMOOTH)",
            Box::new(|| {
                glLineWidth(3.0);
                snapshot_quad(26.0, 28.0);
                glEnable(GL_LINE_SMOOTH);
            }),
        ),
        (
            "glEnable(POLYGON_STIPPLE)",
            Box::new(|| {
                let pattern: Vec<u8> = (0..128)
                    .map(|i| if i % 8 < 4 { 0xaa } else { 0x55 })
                    .collect();
                unsafe { glPolygonStipple(pattern.as_ptr()) };
                snapshot_quad(26.0, 28.0);
                glEnable(GL_POLYGON_STIPPLE);
            }),
        ),
        (
            "glEnable(POLYGON_OFFSET_FILL)",
            Box::new(|| {
                glPolygonOffset(0.0, 1000.0);
                snapshot_quad(26.0, 28.0);
                glEnable(GL_POLYGON_OFFSET_FILL);
            }),
        ),
        ("glLineWidth", Box::new(|| glLineWidth(4.0))),
        (
            "glPolygonMode",
            Box::new(|| glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)),
        ),
        (
            "glPolygonOffset",
            Box::new(|| {
                glPolygonOffset(0.0, 1000.0);
                glEnable(GL_POLYGON_OFFSET_FILL);
            }),
        ),
        (
            "glStencilFunc",
            Box::new(|| {
                glEnable(GL_STENCIL_TEST);
                glStencilFunc(GL_EQUAL, 1, 0xff);
            }),
        ),
        (
            "glPopAttrib",
            Box::new(|| {
                glPushAttrib(GL_ALL_ATTRIB_BITS);
                glDisable(GL_DEPTH_TEST);
                glDisable(GL_LIGHTING);
                glPushAttrib(GL_ENABLE_BIT);
                glEnable(GL_LIGHTING);
                glPopAttrib();
            }),
        ),
    ];
    let unchanged = draw_around_change(&|| {}, false);
    for (name, change) in &changes {
        let kept = draw_around_change(change.as_ref(), false);
        let rebuilt = draw_around_change(change.as_ref(), true);
        assert!(kept == rebuilt, "{name}: differs from a full rebuild");
        assert!(kept != unchanged, "{name}: changed nothing drawn");
    }
}

/// glPopAttrib marks stale only the snapshots that read the groups it restores: for
/// each attribute group, a push, changes of its state, a batch drawn with them and the
/// pop between two batches draw what a full rebuild after the pop draws.
#[test]
fn each_attrib_pop_takes_effect_between_batches() {
    let within = |mask: GLbitfield, change: fn()| -> StateChange {
        Box::new(move || {
            glPushAttrib(mask);
            change();
            snapshot_quad(10.0, 26.0);
            glPopAttrib();
        })
    };
    let pops: Vec<(&str, StateChange)> = vec![
        (
            "DEPTH_BUFFER_BIT",
            within(GL_DEPTH_BUFFER_BIT, || {
                glDepthFunc(GL_ALWAYS);
                glDepthMask(0);
            }),
        ),
        (
            "COLOR_BUFFER_BIT",
            within(GL_COLOR_BUFFER_BIT, || {
                glEnable(GL_BLEND);
                glBlendFunc(GL_SRC_ALPHA, GL_ONE);
                glColorMask(1, 0, 1, 1);
                glEnable(GL_ALPHA_TEST);
                glAlphaFunc(GL_GREATER, 0.5);
            }),
        ),
        (
            "ENABLE_BIT",
            within(GL_ENABLE_BIT, || {
                glDisable(GL_DEPTH_TEST);
                glDisable(GL_LIGHTING);
                glDisable(GL_TEXTURE_2D);
                glEnable(GL_BLEND);
                glEnable(GL_CULL_FACE);
            }),
        ),
        (
            "ENABLE_BIT with COLOR_MATERIAL on throughout",
            within(GL_ENABLE_BIT | GL_LIGHTING_BIT, || {
                glEnable(GL_COLOR_MATERIAL);
                glColor4f(0.9, 0.1, 0.1, 1.0);
            }),
        ),
        (
            "LIGHTING_BIT",
            within(GL_LIGHTING_BIT, || {
                let red = [1.0f32, 0.0, 0.0, 1.0];
                let m = [0.2f32, 0.9, 0.2, 1.0];
                unsafe {
                    glLightfv(GL_LIGHT0, GL_DIFFUSE, red.as_ptr());
                    glMaterialfv(GL_FRONT, GL_DIFFUSE, m.as_ptr());
                }
                glShadeModel(GL_FLAT);
            }),
        ),
        (
            "TEXTURE_BIT",
            within(GL_TEXTURE_BIT, || {
                snapshot_texture([[40, 80, 120, 255]; 4]);
                glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
                glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as i32);
                glEnable(GL_TEXTURE_GEN_S);
            }),
        ),
        (
            "TEXTURE_BIT, the bound object's parameters",
            within(GL_TEXTURE_BIT, || {
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as i32);
            }),
        ),
        (
            "POLYGON_BIT",
            within(GL_POLYGON_BIT, || {
                glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
                glPolygonOffset(0.0, 1000.0);
                glEnable(GL_POLYGON_OFFSET_LINE);
            }),
        ),
        (
            "POINT_BIT and LINE_BIT",
            within(GL_POINT_BIT | GL_LINE_BIT, || {
                glPointSize(5.0);
                glLineWidth(4.0);
            }),
        ),
        (
            "FOG_BIT",
            within(GL_FOG_BIT, || {
                glFogi(GL_FOG_MODE, GL_LINEAR as i32);
                glFogf(GL_FOG_START, -1.0);
                glFogf(GL_FOG_END, 1.0);
                glEnable(GL_FOG);
            }),
        ),
        (
            "STENCIL_BUFFER_BIT",
            within(GL_STENCIL_BUFFER_BIT, || {
                glEnable(GL_STENCIL_TEST);
                glStencilFunc(GL_NOTEQUAL, 1, 0xff);
                glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
            }),
        ),
        (
            "VIEWPORT_BIT",
            within(GL_VIEWPORT_BIT, || {
                glViewport(12, 4, 20, 20);
                glDepthRange(0.5, 1.0);
            }),
        ),
        (
            "TRANSFORM_BIT",
            within(GL_TRANSFORM_BIT, || {
                let p = [1.0f64, 0.0, 0.0, -12.0];
                unsafe { glClipPlane(GL_CLIP_PLANE0, p.as_ptr()) };
                glEnable(GL_CLIP_PLANE0);
                glDisable(GL_NORMALIZE);
            }),
        ),
        (
            "SCISSOR_BIT",
            within(GL_SCISSOR_BIT, || {
                glScissor(20, 6, 12, 12);
                glEnable(GL_SCISSOR_TEST);
            }),
        ),
        (
            "CURRENT_BIT",
            within(GL_CURRENT_BIT, || {
                glColor4f(0.2, 0.4, 0.9, 0.5);
                glNormal3f(0.0, 1.0, 0.0);
            }),
        ),
        (
            "ALL_ATTRIB_BITS, nested",
            within(GL_ALL_ATTRIB_BITS, || {
                glDisable(GL_DEPTH_TEST);
                glDisable(GL_LIGHTING);
                glPushAttrib(GL_ENABLE_BIT);
                glEnable(GL_LIGHTING);
                glPopAttrib();
                glEnable(GL_BLEND);
                glBlendFunc(GL_ONE, GL_ONE);
            }),
        ),
    ];
    let unchanged = draw_around_change(&|| {}, false);
    for (name, change) in &pops {
        let kept = draw_around_change(change.as_ref(), false);
        let rebuilt = draw_around_change(change.as_ref(), true);
        assert!(kept == rebuilt, "{name}: differs from a full rebuild");
        assert!(kept != unchanged, "{name}: changed nothing drawn");
    }
}

/// A glPushAttrib/glPopAttrib around a blend and depth-mask change between batches
/// rebuilds the fragment snapshot alone: no sampler, no vertex program.
#[test]
fn an_attrib_pop_rebuilds_only_what_its_groups_feed() {
    let mut c = Ctx::new(32, 32);
    ortho(&c);
    snapshot_texture([[0, 255, 0, 255]; 4]);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    snapshot_quad(0.0, 4.0);
    let r0 = rebuilds();
    glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glDepthMask(0);
    snapshot_quad(8.0, 12.0);
    glPopAttrib();
    snapshot_quad(16.0, 20.0);
    let r1 = rebuilds();
    assert_eq!(r1.samplers, r0.samplers, "{r0:?} {r1:?}");
    assert_eq!(r1.vertex_programs, r0.vertex_programs, "{r0:?} {r1:?}");
    assert_eq!(r1.draw_states, r0.draw_states + 2, "{r0:?} {r1:?}");
    // A pop of a group no snapshot reads rebuilds nothing.
    glPushAttrib(GL_CURRENT_BIT | GL_LIST_BIT | GL_ACCUM_BUFFER_BIT);
    glColor4f(1.0, 0.0, 0.0, 1.0);
    glPopAttrib();
    snapshot_quad(24.0, 28.0);
    assert_eq!(rebuilds(), r1);
    assert_eq!(glGetError(), GL_NO_ERROR);
    for x in [2, 10, 18, 26] {
        assert_ne!(c.pixel(x, 16), [0, 0, 0, 0], "quad at {x}");
    }
}
