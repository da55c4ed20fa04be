//! GL_ARB_point_sprite through the C entry points: the enable and each unit's
//! GL_COORD_REPLACE_ARB (defaults, queries, the errors of glTexEnv, push/pop attrib,
//! display lists), and rendered sprites: squares of the point size whatever
//! POINT_SMOOTH says, their replaced s, t by the extension's formula, the level of
//! detail of a quad of the same size, and attenuated sizes.

mod common;
use common::ctx::*;

use softgl::ffi::get::{glGetBooleanv, glGetString};
use softgl::ffi::immediate::*;
use softgl::ffi::lists::*;
use softgl::ffi::primitive::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

fn coord_replace() -> i32 {
    let mut v = -1;
    unsafe { glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &mut v) };
    v
}

fn sprite_enabled() -> bool {
    let mut b = 7u8;
    unsafe { glGetBooleanv(GL_POINT_SPRITE_ARB, &mut b) };
    assert_eq!(b, glIsEnabled(GL_POINT_SPRITE_ARB));
    b == 1
}

#[test]
fn extension_is_claimed_and_state_starts_off() {
    let _c = Ctx::new(4, 4);
    // SAFETY: GL_EXTENSIONS is a static NUL-terminated string.
    let ext = unsafe { std::ffi::CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext = ext.to_str().unwrap();
    assert!(ext.split(' ').any(|e| e == "GL_ARB_point_sprite"), "{ext}");
    assert!(!sprite_enabled());
    for unit in 0..4 {
        glActiveTexture(GL_TEXTURE0 + unit);
        assert_eq!(coord_replace(), 0);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn enable_and_coord_replace_per_unit() {
    let _c = Ctx::new(4, 4);
    glEnable(GL_POINT_SPRITE_ARB);
    assert!(sprite_enabled());
    assert_eq!(integer(GL_POINT_SPRITE_ARB), [1]);
    glDisable(GL_POINT_SPRITE_ARB);
    assert!(!sprite_enabled());
    // Each unit has its own flag; every TexEnv form sets it.
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE as i32);
    assert_eq!(coord_replace(), 1);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(coord_replace(), 0);
    glTexEnvf(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 1.0);
    assert_eq!(coord_replace(), 1);
    unsafe { glTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &0) };
    assert_eq!(coord_replace(), 0);
    unsafe { glTexEnvfv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &1.0) };
    let mut f = -1.0f32;
    unsafe { glGetTexEnvfv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &mut f) };
    assert_eq!(f, 1.0);
    // The texture environment proper is untouched.
    let mut mode = 0;
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mut mode) };
    assert_eq!(mode, GL_MODULATE as i32);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn bad_input_records_the_errors() {
    let _c = Ctx::new(4, 4);
    // A pname other than COORD_REPLACE_ARB for the POINT_SPRITE_ARB target.
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    let mut v = -1;
    unsafe { glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_TEXTURE_ENV_MODE, &mut v) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(v, -1, "a failed query writes nothing");
    // COORD_REPLACE_ARB under another target.
    glTexEnvi(GL_TEXTURE_ENV, GL_COORD_REPLACE_ARB, GL_TRUE as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, GL_COORD_REPLACE_ARB, &mut v) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // Values other than FALSE and TRUE (Mesa: INVALID_VALUE), state unchanged.
    for bad in [2, -1, GL_REPLACE as i32] {
        glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, bad);
        assert_eq!(glGetError(), GL_INVALID_VALUE, "{bad}");
    }
    glTexEnvf(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, f32::NAN);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(coord_replace(), 0);
    // Inside glBegin/glEnd.
    glBegin(GL_POINTS);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE as i32);
    glEnable(GL_POINT_SPRITE_ARB);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(coord_replace(), 0);
    assert!(!sprite_enabled());
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn point_bit_saves_everything_enable_bit_the_enable() {
    let _c = Ctx::new(4, 4);
    let set = |on: bool| {
        if on {
            glEnable(GL_POINT_SPRITE_ARB);
        } else {
            glDisable(GL_POINT_SPRITE_ARB);
        }
        for unit in [0, 2] {
            glActiveTexture(GL_TEXTURE0 + unit);
            glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, on as i32);
        }
        glActiveTexture(GL_TEXTURE0);
    };
    let replace_on = |unit: u32| {
        glActiveTexture(GL_TEXTURE0 + unit);
        let v = coord_replace();
        glActiveTexture(GL_TEXTURE0);
        v == 1
    };
    // POINT_BIT: the enable and every unit's replacement.
    glPushAttrib(GL_POINT_BIT);
    set(true);
    glPopAttrib();
    assert!(!sprite_enabled() && !replace_on(0) && !replace_on(2));
    // ENABLE_BIT: the enable only.
    glPushAttrib(GL_ENABLE_BIT);
    set(true);
    glPopAttrib();
    assert!(!sprite_enabled());
    assert!(replace_on(0) && replace_on(2));
    // TEXTURE_BIT: neither (the replacement is point state, though set by TexEnv).
    glPushAttrib(GL_TEXTURE_BIT);
    set(false);
    glPopAttrib();
    assert!(!replace_on(0) && !replace_on(2));
    glPushAttrib(GL_TEXTURE_BIT);
    set(true);
    glPopAttrib();
    assert!(sprite_enabled() && replace_on(0) && replace_on(2));
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn display_lists_record_the_enable_and_the_replacement() {
    let _c = Ctx::new(4, 4);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE as i32);
    glEndList();
    assert!(!sprite_enabled());
    assert_eq!(coord_replace(), 0);
    glCallList(list);
    assert!(sprite_enabled());
    assert_eq!(coord_replace(), 1);
    // A bad value inside a list is an error when the list runs.
    glNewList(list, GL_COMPILE);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 5);
    glEndList();
    assert_eq!(glGetError(), GL_NO_ERROR);
    glCallList(list);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(coord_replace(), 1);
}

/// A 16×16 RGB texture whose texel (i, j) is (16·i, 16·j, 0): a fragment's colour names
/// the texel its s, t chose. Nearest filtering, GL_REPLACE.
fn coordinate_texture() {
    let mut texels = Vec::new();
    for j in 0..16u8 {
        for i in 0..16u8 {
            texels.extend([16 * i, 16 * j, 0]);
        }
    }
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB as i32,
            16,
            16,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_2D);
}

fn draw_point(x: f32, y: f32) {
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glTexCoord2f(3.5 / 16.0, 5.5 / 16.0);
    glVertex2f(x, y);
    glEnd();
}

#[test]
fn a_sprite_replaces_s_and_t_by_the_extensions_formula() {
    let mut c = Ctx::new(32, 32);
    ortho(&c);
    coordinate_texture();
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE as i32);
    glPointSize(16.0);
    // Smooth or not, a sprite is the full square.
    for smooth in [false, true] {
        if smooth {
            glEnable(GL_POINT_SMOOTH);
        }
        draw_point(16.0, 16.0);
        for y in 0..32 {
            for x in 0..32 {
                let p = c.pixel(x, y);
                if (8..24).contains(&x) && (8..24).contains(&y) {
                    // s = ½ + (x + ½ − 16)/16 picks texel x − 8; t = ½ − (y + ½ − 16)/16
                    // runs top to bottom and picks texel 23 − y.
                    let want = [16 * (x - 8) as u8, 16 * (23 - y) as u8, 0, 255];
                    assert_eq!(p, want, "({x}, {y}) smooth {smooth}");
                } else {
                    assert_eq!(p, [0, 0, 255, 255], "({x}, {y}) smooth {smooth}");
                }
            }
        }
    }
    // Off the pixel grid: a 5-pixel sprite at (10.3, 20.8) covers the centres in
    // [7.8, 12.8) × [18.3, 23.3); s at pixel 8 is ½ + (8.5 − 10.3)/5 = 0.14 → texel 2.
    glPointSize(5.0);
    draw_point(10.3, 20.8);
    let lit: Vec<(i32, i32)> = (0..32)
        .flat_map(|y| (0..32).map(move |x| (x, y)))
        .filter(|&(x, y)| c.pixel(x, y)[2] == 0)
        .collect();
    let want: Vec<(i32, i32)> = (18..23)
        .flat_map(|y| (8..13).map(move |x| (x, y)))
        .collect();
    assert_eq!(lit, want);
    assert_eq!(c.pixel(8, 18)[0], 32);
    glPointSize(16.0);
    // Without COORD_REPLACE every fragment takes the vertex's coordinates: texel (3, 5).
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_FALSE as i32);
    draw_point(16.0, 16.0);
    assert_eq!(c.pixel(9, 22), [48, 80, 0, 255]);
    assert_eq!(c.pixel(22, 9), [48, 80, 0, 255]);
    // Replacement on another unit leaves unit 0 alone.
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE as i32);
    glActiveTexture(GL_TEXTURE0);
    draw_point(16.0, 16.0);
    assert_eq!(c.pixel(9, 22), [48, 80, 0, 255]);
    // Sprites off: an aliased 16-pixel point takes the vertex's coordinates too, and a
    // smooth one is round (its corner pixel stays clear).
    glDisable(GL_POINT_SPRITE_ARB);
    glDisable(GL_POINT_SMOOTH);
    draw_point(16.0, 16.0);
    assert_eq!(c.pixel(8, 8), [48, 80, 0, 255]);
    glEnable(GL_POINT_SMOOTH);
    draw_point(16.0, 16.0);
    assert_eq!(c.pixel(8, 8), [0, 0, 255, 255]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn a_sprite_picks_the_mipmap_level_of_its_size() {
    let mut c = Ctx::new(64, 64);
    ortho(&c);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    // Level k of a 32×32 texture is filled with grey 40·k.
    for (k, size) in [32i32, 16, 8, 4, 2, 1].into_iter().enumerate() {
        let texels = vec![40 * k as u8; (size * size) as usize];
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                k as i32,
                GL_LUMINANCE as i32,
                size,
                size,
                0,
                GL_LUMINANCE,
                GL_UNSIGNED_BYTE,
                texels.as_ptr().cast(),
            )
        };
    }
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_NEAREST_MIPMAP_NEAREST as i32,
    );
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE as i32);
    // λ = log2(32 / size), rounded to the nearest level.
    for (size, level) in [(32.0, 0), (16.0, 1), (8.0, 2), (6.0, 2), (4.0, 3), (2.0, 4)] {
        glPointSize(size);
        draw_point(32.0, 32.0);
        assert_eq!(c.pixel(32, 32)[0], 40 * level, "size {size}");
    }
    // Without replacement the derivatives are zero: level 0, the magnified image.
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_FALSE as i32);
    draw_point(32.0, 32.0);
    assert_eq!(c.pixel(32, 32)[0], 0);
}

#[test]
fn sprite_size_attenuates_with_eye_distance() {
    let mut c = Ctx::new(32, 32);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_POINT_SPRITE_ARB);
    glColor3f(1.0, 0.0, 0.0);
    glPointSize(40.0);
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, [0.0f32, 0.0, 1.0].as_ptr()) };
    let draw = |c: &mut Ctx, x: f32| {
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_POINTS);
        glVertex3f(x, 0.0, -10.0);
        glEnd();
        c.covered()
    };
    // 40 · √(1 / 10²) = 4: a 4 × 4 square.
    assert_eq!(draw(&mut c, 0.0), 16);
    // The distance is |z_eye| (as Mesa takes it): off the axis the size is the same.
    assert_eq!(draw(&mut c, 3.0), 16);
    // 40 / 10 · √(1 / 0.64) = 5 with attenuation c = 0.64.
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, [0.0f32, 0.0, 0.64].as_ptr()) };
    assert_eq!(draw(&mut c, 0.0), 25);
    glPointParameterf(GL_POINT_SIZE_MAX, 3.0);
    assert_eq!(draw(&mut c, 0.0), 9);
}
