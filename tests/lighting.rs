//! Lighting (spec 2.13), colour sum (3.9), fog (3.10) and user clip planes (2.12)
//! through the C entry points: the defaults of tables 6.5, 6.9–6.11 and 6.14, every
//! class of bad input, query round trips, and rendered pixels against the equations
//! evaluated here in f64.

mod common;
use common::ctx::*;

use softgl::ffi::immediate::*;
use softgl::ffi::lighting::*;
use softgl::ffi::lists::*;
use softgl::ffi::*;
use softgl::gl::*;

fn error() -> GLenum {
    glGetError()
}

fn light(l: GLenum, pname: GLenum) -> Vec<f32> {
    let mut v = [f32::NAN; 4];
    unsafe { glGetLightfv(l, pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|x| !x.is_nan()).collect()
}

fn light_i(l: GLenum, pname: GLenum) -> Vec<i32> {
    let mut v = [i32::MIN; 4];
    unsafe { glGetLightiv(l, pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|&x| x != i32::MIN).collect()
}

fn material(face: GLenum, pname: GLenum) -> Vec<f32> {
    let mut v = [f32::NAN; 4];
    unsafe { glGetMaterialfv(face, pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|x| !x.is_nan()).collect()
}

fn clip_plane(p: GLenum) -> [f64; 4] {
    let mut v = [f64::NAN; 4];
    unsafe { glGetClipPlane(p, v.as_mut_ptr()) };
    v
}

fn close(a: &[f32], b: &[f32]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
}

fn enabled(cap: GLenum) -> bool {
    glIsEnabled(cap) != 0
}

#[test]
fn lighting_defaults_follow_tables_6_9_to_6_11() {
    let _c = Ctx::new(8, 8);
    assert!(!enabled(GL_LIGHTING));
    assert!(!enabled(GL_COLOR_MATERIAL));
    assert_eq!(integer(GL_MAX_LIGHTS), vec![8]);
    assert_eq!(integer(GL_SHADE_MODEL), vec![GL_SMOOTH as i32]);
    assert_eq!(
        integer(GL_COLOR_MATERIAL_FACE),
        vec![GL_FRONT_AND_BACK as i32]
    );
    assert_eq!(
        integer(GL_COLOR_MATERIAL_PARAMETER),
        vec![GL_AMBIENT_AND_DIFFUSE as i32]
    );
    for face in [GL_FRONT, GL_BACK] {
        assert_eq!(material(face, GL_AMBIENT), vec![0.2, 0.2, 0.2, 1.0]);
        assert_eq!(material(face, GL_DIFFUSE), vec![0.8, 0.8, 0.8, 1.0]);
        assert_eq!(material(face, GL_SPECULAR), vec![0.0, 0.0, 0.0, 1.0]);
        assert_eq!(material(face, GL_EMISSION), vec![0.0, 0.0, 0.0, 1.0]);
        assert_eq!(material(face, GL_SHININESS), vec![0.0]);
        assert_eq!(material(face, GL_COLOR_INDEXES), vec![0.0, 1.0, 1.0]);
    }
    assert!(close(&float(GL_LIGHT_MODEL_AMBIENT), &[0.2, 0.2, 0.2, 1.0]));
    assert_eq!(integer(GL_LIGHT_MODEL_LOCAL_VIEWER), vec![0]);
    assert_eq!(integer(GL_LIGHT_MODEL_TWO_SIDE), vec![0]);
    assert_eq!(
        integer(GL_LIGHT_MODEL_COLOR_CONTROL),
        vec![GL_SINGLE_COLOR as i32]
    );
    for i in 0..8 {
        let l = GL_LIGHT0 + i;
        assert!(!enabled(l));
        let c = if i == 0 {
            vec![1.0; 4]
        } else {
            vec![0.0, 0.0, 0.0, 1.0]
        };
        assert_eq!(light(l, GL_AMBIENT), vec![0.0, 0.0, 0.0, 1.0]);
        assert_eq!(light(l, GL_DIFFUSE), c);
        assert_eq!(light(l, GL_SPECULAR), c);
        assert_eq!(light(l, GL_POSITION), vec![0.0, 0.0, 1.0, 0.0]);
        assert_eq!(light(l, GL_SPOT_DIRECTION), vec![0.0, 0.0, -1.0]);
        assert_eq!(light(l, GL_SPOT_EXPONENT), vec![0.0]);
        assert_eq!(light(l, GL_SPOT_CUTOFF), vec![180.0]);
        assert_eq!(light(l, GL_CONSTANT_ATTENUATION), vec![1.0]);
        assert_eq!(light(l, GL_LINEAR_ATTENUATION), vec![0.0]);
        assert_eq!(light(l, GL_QUADRATIC_ATTENUATION), vec![0.0]);
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn fog_current_and_clip_defaults_follow_tables_6_5_6_6_6_14() {
    let _c = Ctx::new(8, 8);
    assert!(!enabled(GL_FOG));
    assert!(!enabled(GL_COLOR_SUM));
    assert_eq!(integer(GL_FOG_MODE), vec![GL_EXP as i32]);
    assert_eq!(float(GL_FOG_DENSITY), vec![1.0]);
    assert_eq!(float(GL_FOG_START), vec![0.0]);
    assert_eq!(float(GL_FOG_END), vec![1.0]);
    assert_eq!(float(GL_FOG_INDEX), vec![0.0]);
    assert_eq!(float(GL_FOG_COLOR), vec![0.0; 4]);
    assert_eq!(
        integer(GL_FOG_COORDINATE_SOURCE),
        vec![GL_FRAGMENT_DEPTH as i32]
    );
    assert_eq!(integer(GL_FOG_HINT), vec![GL_DONT_CARE as i32]);
    assert_eq!(float(GL_CURRENT_SECONDARY_COLOR), vec![0.0, 0.0, 0.0, 1.0]);
    assert_eq!(float(GL_CURRENT_FOG_COORDINATE), vec![0.0]);
    assert_eq!(float(GL_CURRENT_INDEX), vec![1.0]);
    assert_eq!(integer(GL_MAX_CLIP_PLANES), vec![6]);
    for i in 0..6 {
        assert!(!enabled(GL_CLIP_PLANE0 + i));
        assert_eq!(clip_plane(GL_CLIP_PLANE0 + i), [0.0; 4]);
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn bad_lights_parameters_and_values_are_errors() {
    let _c = Ctx::new(8, 8);
    let one = [1.0f32; 4];
    unsafe {
        glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, one.as_ptr());
        assert_eq!(error(), GL_INVALID_ENUM);
        glLightfv(GL_LIGHT0, GL_SHININESS, one.as_ptr());
        assert_eq!(error(), GL_INVALID_ENUM);
    }
    // The scalar forms of several-valued parameters are taken as Mesa takes them
    // (tests/piglit.rs); an unknown parameter is still INVALID_ENUM.
    glLightf(GL_LIGHT0, GL_SHININESS, 0.5);
    assert_eq!(error(), GL_INVALID_ENUM);
    for bad in [-1.0, 90.5, 179.0, 181.0, f32::NAN] {
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, bad);
        assert_eq!(error(), GL_INVALID_VALUE, "cutoff {bad}");
    }
    for ok in [0.0, 45.0, 90.0, 180.0] {
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, ok);
        assert_eq!(error(), GL_NO_ERROR);
        assert_eq!(light(GL_LIGHT1, GL_SPOT_CUTOFF), vec![ok]);
    }
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.5);
    assert_eq!(error(), GL_INVALID_VALUE);
    glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, -1);
    assert_eq!(error(), GL_INVALID_VALUE);
    for a in [
        GL_CONSTANT_ATTENUATION,
        GL_LINEAR_ATTENUATION,
        GL_QUADRATIC_ATTENUATION,
    ] {
        glLightf(GL_LIGHT2, a, -0.5);
        assert_eq!(error(), GL_INVALID_VALUE);
    }
    // The errors left the state alone.
    assert_eq!(light(GL_LIGHT1, GL_SPOT_EXPONENT), vec![0.0]);
    assert_eq!(light(GL_LIGHT2, GL_CONSTANT_ATTENUATION), vec![1.0]);
    assert_eq!(light(GL_LIGHT0, GL_DIFFUSE), vec![1.0; 4]);

    // Queries check their arguments too.
    let mut out = [7.0f32; 4];
    unsafe { glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, out.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGetLightfv(GL_LIGHT0, GL_FOG_DENSITY, out.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(out, [7.0; 4]);

    // Light model.
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_LINEAR as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glLightModeli(GL_FOG_MODE, 0);
    assert_eq!(error(), GL_INVALID_ENUM);
}

#[test]
fn bad_materials_and_color_material_are_errors() {
    let _c = Ctx::new(8, 8);
    let v = [0.5f32; 4];
    unsafe {
        glMaterialfv(GL_FRONT_LEFT, GL_DIFFUSE, v.as_ptr());
        assert_eq!(error(), GL_INVALID_ENUM);
        glMaterialfv(GL_FRONT, GL_POSITION, v.as_ptr());
        assert_eq!(error(), GL_INVALID_ENUM);
    }
    glMaterialf(GL_FRONT, GL_POSITION, 0.5);
    assert_eq!(error(), GL_INVALID_ENUM);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.5);
    assert_eq!(error(), GL_INVALID_VALUE);
    glMateriali(GL_BACK, GL_SHININESS, -1);
    assert_eq!(error(), GL_INVALID_VALUE);
    assert_eq!(material(GL_BACK, GL_SHININESS), vec![0.0]);
    // Only one face can be queried; AMBIENT_AND_DIFFUSE is not a query.
    let mut out = [9.0f32; 4];
    unsafe { glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, out.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, out.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(out, [9.0; 4]);
    glColorMaterial(GL_FRONT, GL_SHININESS);
    assert_eq!(error(), GL_INVALID_ENUM);
    glColorMaterial(GL_LEFT, GL_DIFFUSE);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(
        integer(GL_COLOR_MATERIAL_PARAMETER),
        vec![GL_AMBIENT_AND_DIFFUSE as i32]
    );
}

#[test]
fn bad_fog_and_clip_planes_are_errors() {
    let _c = Ctx::new(8, 8);
    glFogi(GL_FOG_MODE, GL_LINEAR_ATTENUATION as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glFogf(GL_FOG_DENSITY, -0.1);
    assert_eq!(error(), GL_INVALID_VALUE);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glFogf(GL_LIGHTING, 0.5);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(integer(GL_FOG_MODE), vec![GL_EXP as i32]);
    assert_eq!(float(GL_FOG_DENSITY), vec![1.0]);
    // Colours are clamped when specified; integers map to [-1, 1].
    let c = [i32::MAX, 0, i32::MIN, i32::MAX / 2];
    unsafe { glFogiv(GL_FOG_COLOR, c.as_ptr()) };
    let got = float(GL_FOG_COLOR);
    assert!(close(&got, &[1.0, 0.0, 0.0, 0.5]), "{got:?}");
    let p = [1.0f64, 0.0, 0.0, 0.0];
    unsafe { glClipPlane(GL_CLIP_PLANE0 + 6, p.as_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    let mut out = [3.0f64; 4];
    unsafe { glGetClipPlane(GL_CLIP_PLANE0 - 1, out.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(out, [3.0; 4]);
    glEnable(GL_CLIP_PLANE0 + 6);
    assert_eq!(error(), GL_INVALID_ENUM);
    glEnable(GL_LIGHT0 + 8);
    assert_eq!(error(), GL_INVALID_ENUM);
}

/// The error a command records between glBegin and glEnd (glGetError itself is an
/// error there, so the flag is read after glEnd).
fn inside(f: impl FnOnce()) -> GLenum {
    glBegin(GL_POINTS);
    f();
    glEnd();
    error()
}

#[test]
fn state_commands_inside_begin_end_are_errors_but_material_is_not() {
    let _c = Ctx::new(8, 8);
    let p = [1.0f64, 0.0, 0.0, 0.0];
    let red = [1.0f32, 0.0, 0.0, 1.0];
    let bad = GL_INVALID_OPERATION;
    assert_eq!(inside(|| glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0)), bad);
    assert_eq!(inside(|| glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)), bad);
    assert_eq!(inside(|| glFogf(GL_FOG_DENSITY, 2.0)), bad);
    assert_eq!(inside(|| glColorMaterial(GL_FRONT, GL_DIFFUSE)), bad);
    assert_eq!(
        inside(|| unsafe { glClipPlane(GL_CLIP_PLANE0, p.as_ptr()) }),
        bad
    );
    assert_eq!(inside(|| glEnable(GL_LIGHTING)), bad);
    let mut out = [0.0f32; 4];
    assert_eq!(
        inside(|| unsafe { glGetLightfv(GL_LIGHT0, GL_DIFFUSE, out.as_mut_ptr()) }),
        bad
    );
    assert_eq!(
        inside(|| unsafe { glGetMaterialfv(GL_FRONT, GL_DIFFUSE, out.as_mut_ptr()) }),
        bad
    );
    // glMaterial, glSecondaryColor, glFogCoord and glIndex are allowed (spec 2.6.3).
    let ok = inside(|| {
        unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, red.as_ptr()) };
        glSecondaryColor3f(0.5, 0.25, 0.0);
        glFogCoordf(3.0);
        glIndexi(4);
    });
    assert_eq!(ok, GL_NO_ERROR);
    assert!(!enabled(GL_LIGHTING));
    assert_eq!(light(GL_LIGHT0, GL_SPOT_EXPONENT), vec![0.0]);
    assert_eq!(integer(GL_LIGHT_MODEL_TWO_SIDE), vec![0]);
    assert_eq!(float(GL_FOG_DENSITY), vec![1.0]);
    assert_eq!(clip_plane(GL_CLIP_PLANE0), [0.0; 4]);
    assert_eq!(material(GL_FRONT, GL_DIFFUSE), red.to_vec());
    assert_eq!(float(GL_CURRENT_SECONDARY_COLOR), vec![0.5, 0.25, 0.0, 1.0]);
    assert_eq!(float(GL_CURRENT_FOG_COORDINATE), vec![3.0]);
    assert_eq!(float(GL_CURRENT_INDEX), vec![4.0]);
}

#[test]
fn null_pointers_and_no_context_are_harmless() {
    let _c = Ctx::new(8, 8);
    unsafe {
        glLightfv(GL_LIGHT0, GL_DIFFUSE, std::ptr::null());
        glLightiv(GL_LIGHT0, GL_DIFFUSE, std::ptr::null());
        glMaterialfv(GL_FRONT, GL_DIFFUSE, std::ptr::null());
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, std::ptr::null());
        glFogfv(GL_FOG_COLOR, std::ptr::null());
        glClipPlane(GL_CLIP_PLANE0, std::ptr::null());
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, std::ptr::null_mut());
        glGetMaterialiv(GL_FRONT, GL_DIFFUSE, std::ptr::null_mut());
        glGetClipPlane(GL_CLIP_PLANE0, std::ptr::null_mut());
        glSecondaryColor3fv(std::ptr::null());
        glFogCoordfv(std::ptr::null());
        glIndexfv(std::ptr::null());
    }
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(light(GL_LIGHT0, GL_DIFFUSE), vec![1.0; 4]);
    std::thread::spawn(|| {
        let v = [1.0f32; 4];
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 10.0);
        unsafe { glMaterialfv(GL_FRONT, GL_DIFFUSE, v.as_ptr()) };
        glFogi(GL_FOG_MODE, GL_LINEAR as i32);
        glSecondaryColor3ubEXT(1, 2, 3);
        let mut out = [5.0f32; 4];
        unsafe { glGetLightfv(GL_LIGHT0, GL_DIFFUSE, out.as_mut_ptr()) };
        assert_eq!(out, [5.0; 4]);
        assert_eq!(glGetError(), GL_NO_ERROR);
    })
    .join()
    .unwrap();
}

#[test]
fn positions_directions_and_planes_are_kept_in_eye_coordinates() {
    let _c = Ctx::new(8, 8);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1.0, 2.0, 3.0);
    glRotatef(90.0, 0.0, 0.0, 1.0); // x → y, y → −x
    let p = [1.0f32, 0.0, 0.0, 1.0];
    let d = [1.0f32, 0.0, 0.0, 0.0];
    unsafe {
        glLightfv(GL_LIGHT3, GL_POSITION, p.as_ptr());
        glLightfv(GL_LIGHT4, GL_POSITION, d.as_ptr());
        glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, d.as_ptr());
    }
    // Positional: the whole modelview; directional and spot direction: no translation.
    assert!(close(&light(GL_LIGHT3, GL_POSITION), &[1.0, 3.0, 3.0, 1.0]));
    assert!(close(&light(GL_LIGHT4, GL_POSITION), &[0.0, 1.0, 0.0, 0.0]));
    assert!(close(
        &light(GL_LIGHT3, GL_SPOT_DIRECTION),
        &[0.0, 1.0, 0.0]
    ));
    // Integer queries round positions and map colours linearly.
    assert_eq!(light_i(GL_LIGHT3, GL_POSITION), vec![1, 3, 3, 1]);
    assert_eq!(
        light_i(GL_LIGHT0, GL_DIFFUSE),
        vec![i32::MAX, i32::MAX, i32::MAX, i32::MAX]
    );
    let half = [i32::MAX / 2, 0, -i32::MAX, i32::MAX];
    unsafe { glLightiv(GL_LIGHT5, GL_AMBIENT, half.as_ptr()) };
    assert!(close(&light(GL_LIGHT5, GL_AMBIENT), &[0.5, 0.0, -1.0, 1.0]));

    // A plane x ≥ 0 in object space becomes, through the inverse modelview, y ≥ 2
    // in eye space: (0, 1, 0, −2).
    let plane = [1.0f64, 0.0, 0.0, 0.0];
    unsafe { glClipPlane(GL_CLIP_PLANE2, plane.as_ptr()) };
    let e = clip_plane(GL_CLIP_PLANE2);
    let want = [0.0, 1.0, 0.0, -2.0];
    assert!(
        e.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-6),
        "{e:?}"
    );

    // A display list transforms with the modelview of when it runs.
    glLoadIdentity();
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    unsafe { glLightfv(GL_LIGHT6, GL_POSITION, p.as_ptr()) };
    glEndList();
    assert_eq!(light(GL_LIGHT6, GL_POSITION), vec![0.0, 0.0, 1.0, 0.0]);
    glTranslatef(0.0, 0.0, -5.0);
    glCallList(l);
    assert!(close(
        &light(GL_LIGHT6, GL_POSITION),
        &[1.0, 0.0, -5.0, 1.0]
    ));
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn color_material_tracks_the_current_color() {
    let _c = Ctx::new(8, 8);
    glColor4f(0.1, 0.2, 0.3, 0.4);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    // Enabling takes the current colour at once.
    glEnable(GL_COLOR_MATERIAL);
    assert!(close(
        &material(GL_FRONT, GL_DIFFUSE),
        &[0.1, 0.2, 0.3, 0.4]
    ));
    assert_eq!(material(GL_BACK, GL_DIFFUSE), vec![0.8, 0.8, 0.8, 1.0]);
    glColor3f(0.5, 0.6, 0.7);
    assert!(close(
        &material(GL_FRONT, GL_DIFFUSE),
        &[0.5, 0.6, 0.7, 1.0]
    ));
    // glMaterial cannot change a tracked parameter, but may change the others.
    let blue = [0.0f32, 0.0, 1.0, 1.0];
    unsafe {
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, blue.as_ptr());
    }
    assert!(close(
        &material(GL_FRONT, GL_DIFFUSE),
        &[0.5, 0.6, 0.7, 1.0]
    ));
    assert_eq!(material(GL_FRONT, GL_AMBIENT), blue.to_vec());
    assert_eq!(material(GL_BACK, GL_DIFFUSE), blue.to_vec());
    // Changing the tracked parameter while enabled updates it too.
    glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION);
    assert!(close(
        &material(GL_BACK, GL_EMISSION),
        &[0.5, 0.6, 0.7, 1.0]
    ));
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(1.0, 0.0, 0.0);
    assert!(close(
        &material(GL_BACK, GL_EMISSION),
        &[0.5, 0.6, 0.7, 1.0]
    ));
    assert!(!enabled(GL_LIGHTING) && !enabled(GL_COLOR_MATERIAL));
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn current_values_of_1_4_and_their_ext_aliases() {
    let _c = Ctx::new(8, 8);
    glSecondaryColor3ub(255, 0, 51);
    assert!(close(
        &float(GL_CURRENT_SECONDARY_COLOR),
        &[1.0, 0.0, 0.2, 1.0]
    ));
    // Signed integers map by (2c + 1) / (2^16 − 1) (table 2.9).
    glSecondaryColor3sEXT(i16::MAX, 0, -i16::MAX);
    let zero = 1.0 / 65535.0;
    assert!(close(
        &float(GL_CURRENT_SECONDARY_COLOR),
        &[1.0, zero, -1.0 + 2.0 * zero, 1.0]
    ));
    let v = [0.25f64, 0.5, 0.75];
    unsafe { glSecondaryColor3dvEXT(v.as_ptr()) };
    assert!(close(
        &float(GL_CURRENT_SECONDARY_COLOR),
        &[0.25, 0.5, 0.75, 1.0]
    ));
    glFogCoordd(2.5);
    assert_eq!(float(GL_CURRENT_FOG_COORDINATE), vec![2.5]);
    glFogCoordfEXT(-1.5);
    assert_eq!(float(GL_CURRENT_FOG_COORDINATE), vec![-1.5]);
    // Colour indices are stored as given, not normalised.
    glIndexub(200);
    assert_eq!(float(GL_CURRENT_INDEX), vec![200.0]);
    glIndexd(3.5);
    assert_eq!(float(GL_CURRENT_INDEX), vec![3.5]);
    assert_eq!(error(), GL_NO_ERROR);
}

// ---- rendering ----

/// Pixel colour as floats.
fn px(c: &mut Ctx, x: i32, y: i32) -> [f64; 3] {
    let p = c.pixel(x, y);
    [
        p[0] as f64 / 255.0,
        p[1] as f64 / 255.0,
        p[2] as f64 / 255.0,
    ]
}

fn assert_near(got: [f64; 3], want: [f64; 3], what: &str) {
    for k in 0..3 {
        assert!(
            (got[k] - want[k].clamp(0.0, 1.0)).abs() <= 1.0 / 255.0 + 1e-9,
            "{what}: got {got:?}, want {want:?}"
        );
    }
}

/// A unit sphere with its poles on ±z, so that the +z pole is a vertex.
fn sphere() {
    use std::f64::consts::PI;
    let (stacks, slices) = (16, 24);
    for i in 0..stacks {
        glBegin(GL_TRIANGLE_STRIP);
        for j in 0..=slices {
            let p = 2.0 * PI * j as f64 / slices as f64;
            for k in [1, 0] {
                let t = PI * (i + k) as f64 / stacks as f64;
                let (x, y, z) = (t.sin() * p.cos(), t.sin() * p.sin(), t.cos());
                glNormal3d(x, y, z);
                glVertex3d(x, y, z);
            }
        }
        glEnd();
    }
}

type V3 = [f64; 3];
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[test]
fn lit_sphere_centre_matches_the_lighting_equation() {
    let mut c = Ctx::new(65, 65);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    // Lights given in eye space.
    let sun = [1.0f32, 1.0, 2.0, 0.0];
    let lamp = [0.5f32, 0.3, 0.0, 1.0];
    let lamp_dir = [-0.5f32, -0.3, -2.0];
    let lamp_diffuse = [0.2f32, 0.4, 0.9, 1.0];
    let lamp_specular = [1.0f32, 0.9, 0.8, 1.0];
    let sun_color = [0.5f32, 0.4, 0.3, 1.0];
    let m_amb = [0.1f32, 0.2, 0.3, 1.0];
    let m_dif = [0.4f32, 0.3, 0.2, 1.0];
    let m_spec = [0.3f32, 0.3, 0.3, 1.0];
    let m_emit = [0.05f32, 0.0, 0.0, 1.0];
    unsafe {
        glLightfv(GL_LIGHT0, GL_POSITION, sun.as_ptr());
        glLightfv(GL_LIGHT0, GL_DIFFUSE, sun_color.as_ptr());
        glLightfv(GL_LIGHT0, GL_SPECULAR, sun_color.as_ptr());
        glLightfv(GL_LIGHT1, GL_POSITION, lamp.as_ptr());
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, lamp_dir.as_ptr());
        glLightfv(GL_LIGHT1, GL_DIFFUSE, lamp_diffuse.as_ptr());
        glLightfv(GL_LIGHT1, GL_SPECULAR, lamp_specular.as_ptr());
        glMaterialfv(GL_FRONT, GL_AMBIENT, m_amb.as_ptr());
        glMaterialfv(GL_FRONT, GL_DIFFUSE, m_dif.as_ptr());
        glMaterialfv(GL_FRONT, GL_SPECULAR, m_spec.as_ptr());
        glMaterialfv(GL_FRONT, GL_EMISSION, m_emit.as_ptr());
    }
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 4.0);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glTranslatef(0.0, 0.0, -3.0);
    sphere();

    // The pole: eye position (0, 0, −2), normal (0, 0, 1).
    let v = [0.0, 0.0, -2.0];
    let n = [0.0, 0.0, 1.0];
    let f = |a: [f32; 4]| [a[0] as f64, a[1] as f64, a[2] as f64];
    let (acm, dcm, scm, ecm) = (f(m_amb), f(m_dif), f(m_spec), f(m_emit));
    let mut col = [0.0; 3];
    for k in 0..3 {
        col[k] = ecm[k] + acm[k] * 0.2;
    }
    let eye_dir = norm(sub([0.0; 3], v));
    // Light 0: directional, white, no attenuation or spot.
    let vp0 = norm([1.0, 1.0, 2.0]);
    let h0 = norm(add(vp0, eye_dir));
    let (d0, s0) = (dot(n, vp0), dot(n, h0).powf(20.0));
    // Light 1: positional spotlight with attenuation.
    let to_lamp = sub([0.5, 0.3, 0.0], v);
    let dist = dot(to_lamp, to_lamp).sqrt();
    let vp1 = norm(to_lamp);
    let att = 1.0 / (1.0 + 0.2 * dist + 0.1 * dist * dist);
    let cos_spot = dot([-vp1[0], -vp1[1], -vp1[2]], norm([-0.5, -0.3, -2.0]));
    assert!(cos_spot > 45f64.to_radians().cos());
    let spot = cos_spot.powf(4.0);
    let h1 = norm(add(vp1, eye_dir));
    let (d1, s1) = (dot(n, vp1), dot(n, h1).powf(20.0));
    let (ld, ls, sc) = (f(lamp_diffuse), f(lamp_specular), f(sun_color));
    for k in 0..3 {
        col[k] += sc[k] * (dcm[k] * d0 + scm[k] * s0);
        col[k] += att * spot * (dcm[k] * ld[k] * d1 + scm[k] * ls[k] * s1);
    }
    assert!(col.iter().all(|&v| v > 0.1 && v < 0.95), "{col:?}");
    assert_near(px(&mut c, 32, 32), col, "single colour");

    // The same with the specular colour separate: the sum is the same picture.
    glLightModeli(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        GL_SEPARATE_SPECULAR_COLOR as i32,
    );
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere();
    assert_near(px(&mut c, 32, 32), col, "separate specular");
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn rescale_and_normalize_restore_unit_normals() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    let dir = [0.0f32, 0.0, 1.0, 0.0];
    unsafe { glLightfv(GL_LIGHT0, GL_POSITION, dir.as_ptr()) };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    let quad = || {
        glBegin(GL_QUADS);
        glNormal3f(0.0, 0.0, 1.0);
        glVertex2f(0.0, 0.0);
        glVertex2f(8.0, 0.0);
        glVertex2f(8.0, 8.0);
        glVertex2f(0.0, 8.0);
        glEnd();
    };
    // Scaling by 0.5 doubles the transformed normal: the diffuse term is 2 × 0.8.
    glScalef(0.5, 0.5, 0.5);
    quad();
    // ambient 0.2·0.2 + diffuse 0.8·|n| (clamped).
    assert_near(px(&mut c, 2, 2), [1.0; 3], "unnormalised");
    glEnable(GL_RESCALE_NORMAL);
    quad();
    assert_near(px(&mut c, 2, 2), [0.84; 3], "rescaled");
    glDisable(GL_RESCALE_NORMAL);
    // A non-uniform scale needs GL_NORMALIZE.
    glLoadIdentity();
    glScalef(1.0, 1.0, 4.0);
    glEnable(GL_NORMALIZE);
    quad();
    assert_near(px(&mut c, 2, 2), [0.84; 3], "normalized");
    glDisable(GL_NORMALIZE);
    quad();
    assert_near(px(&mut c, 2, 2), [0.04 + 0.2; 3], "shrunk normal");
}

#[test]
fn two_sided_lighting_picks_the_back_material_by_facing() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    let front = [1.0f32, 0.0, 0.0, 1.0];
    let back = [0.0f32, 0.0, 1.0, 1.0];
    unsafe {
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front.as_ptr());
        glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back.as_ptr());
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    // Clockwise (back-facing) with its normal away from the viewer: the back face
    // is lit with the reversed normal, which faces the light.
    let cw = |x: f32| {
        glBegin(GL_TRIANGLES);
        glNormal3f(0.0, 0.0, -1.0);
        glVertex2f(x, 0.0);
        glVertex2f(x, 8.0);
        glVertex2f(x + 8.0, 0.0);
        glEnd();
    };
    cw(0.0);
    // Back colour: ambient 0.2·(0,0,1) + diffuse (0,0,1).
    assert_near(px(&mut c, 1, 1), [0.0, 0.0, 1.0], "back face, two-sided");
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    cw(8.0);
    // One-sided: the front material with the normal away from the light: ambient only.
    assert_near(px(&mut c, 9, 1), [0.2, 0.0, 0.0], "back face, one-sided");
    // Flat shading takes the provoking vertex's side colour as well.
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT);
    cw(0.0);
    assert_near(px(&mut c, 1, 1), [0.0, 0.0, 1.0], "flat back face");
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn flat_shading_uses_the_provoking_vertex_lit_colour() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glNormal3f(1.0, 0.0, 0.0); // unlit but for ambient
    glVertex2f(0.0, 0.0);
    glVertex2f(16.0, 0.0);
    glNormal3f(0.0, 0.0, 1.0); // the provoking (last) vertex faces the light
    glVertex2f(0.0, 16.0);
    glEnd();
    for (x, y) in [(1, 1), (8, 2), (2, 10)] {
        assert_near(px(&mut c, x, y), [0.84; 3], "flat");
    }
}

#[test]
fn color_sum_adds_the_secondary_color() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    let quad = |x: f32| {
        glBegin(GL_QUADS);
        glColor3f(0.2, 0.2, 0.2);
        glSecondaryColor3f(0.3, 0.0, 0.9);
        glVertex2f(x, 0.0);
        glVertex2f(x + 4.0, 0.0);
        glVertex2f(x + 4.0, 8.0);
        glVertex2f(x, 8.0);
        glEnd();
    };
    quad(0.0);
    glEnable(GL_COLOR_SUM);
    quad(4.0);
    assert_near(px(&mut c, 1, 1), [0.2, 0.2, 0.2], "no colour sum");
    // Clamped to 1 after the sum.
    assert_near(px(&mut c, 5, 1), [0.5, 0.2, 1.0], "colour sum");
}

#[test]
fn fog_blends_by_the_equations() {
    let mut c = Ctx::new(16, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 16.0, 0.0, 4.0, 0.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    let fog = [0.0f32, 1.0, 0.0, 0.0];
    unsafe { glFogfv(GL_FOG_COLOR, fog.as_ptr()) };
    glEnable(GL_FOG);
    let quad = |x: f32, z: f32| {
        glBegin(GL_QUADS);
        glColor4f(1.0, 0.0, 0.5, 1.0);
        glVertex3f(x, 0.0, z);
        glVertex3f(x + 4.0, 0.0, z);
        glVertex3f(x + 4.0, 4.0, z);
        glVertex3f(x, 4.0, z);
        glEnd();
    };
    let mix = |f: f64| [f, 1.0 - f, 0.5 * f];
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogf(GL_FOG_START, 2.0);
    glFogf(GL_FOG_END, 10.0);
    quad(0.0, -5.0); // eye distance 5
    glFogi(GL_FOG_MODE, GL_EXP as i32);
    glFogf(GL_FOG_DENSITY, 0.1);
    quad(4.0, -4.0);
    glFogi(GL_FOG_MODE, GL_EXP2 as i32);
    quad(8.0, -6.0);
    // The fog coordinate as the source, with the linear equation.
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as i32);
    glFogCoordf(8.0);
    quad(12.0, -1.0);
    assert_near(px(&mut c, 1, 1), mix((10.0 - 5.0) / 8.0), "linear");
    assert_near(px(&mut c, 5, 1), mix((-0.4f64).exp()), "exp");
    assert_near(px(&mut c, 9, 1), mix((-0.36f64).exp()), "exp2");
    assert_near(px(&mut c, 13, 1), mix(0.25), "fog coordinate");
    // Alpha is untouched.
    assert_eq!(c.pixel(1, 1)[3], 255);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn clip_planes_cut_points_lines_and_polygons() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    glColor3f(1.0, 1.0, 1.0);
    // Keep x ≥ 6 (object space), specified under a translation by 2: x_eye ≥ 8.
    glTranslatef(2.0, 0.0, 0.0);
    let plane = [1.0f64, 0.0, 0.0, -6.0];
    unsafe { glClipPlane(GL_CLIP_PLANE5, plane.as_ptr()) };
    glLoadIdentity();
    glEnable(GL_CLIP_PLANE5);
    glBegin(GL_QUADS);
    glVertex2f(0.0, 0.0);
    glVertex2f(16.0, 0.0);
    glVertex2f(16.0, 8.0);
    glVertex2f(0.0, 8.0);
    glEnd();
    assert_eq!(c.covered(), 8 * 8);
    assert_eq!(c.pixel(7, 2)[0], 0);
    assert_eq!(c.pixel(8, 2)[0], 255);
    // A line across the plane ends on it.
    glBegin(GL_LINES);
    glVertex2f(0.0, 10.5);
    glVertex2f(16.0, 10.5);
    glEnd();
    assert_eq!(c.covered(), 8 * 8 + 8);
    // Points: only the kept side.
    glBegin(GL_POINTS);
    glVertex2f(3.5, 13.5);
    glVertex2f(12.5, 13.5);
    glEnd();
    assert_eq!(c.pixel(3, 13)[0], 0);
    assert_eq!(c.pixel(12, 13)[0], 255);
    // Disabled, everything draws.
    glDisable(GL_CLIP_PLANE5);
    glBegin(GL_POINTS);
    glVertex2f(3.5, 13.5);
    glEnd();
    assert_eq!(c.pixel(3, 13)[0], 255);
    assert_eq!(error(), GL_NO_ERROR);
}

/// Vertices are processed when their primitive needs them, a long glBegin/glEnd on
/// the rasterizer's threads: each is still lit with the inputs of its own glVertex.
/// A long GL_POINTS batch, glColor tracked by GL_COLOR_MATERIAL and glMaterial
/// changing between its vertices, draws what the same points draw one glBegin/glEnd
/// each (processed at once, one at a time).
#[test]
fn a_long_batch_lights_each_vertex_with_its_own_inputs() {
    let (w, h) = (64, 40);
    let draw = |one_by_one: bool| -> Vec<u8> {
        let c = Ctx::new(w, h);
        ortho(&c);
        glClearColor(0.0, 0.0, 0.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_LIGHT1);
        unsafe {
            glLightfv(GL_LIGHT1, GL_POSITION, [20.0f32, 30.0, 40.0, 1.0].as_ptr());
            glLightfv(GL_LIGHT1, GL_SPECULAR, [0.9f32, 0.8, 0.3, 1.0].as_ptr());
            glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, [0.1f32, -0.2, -1.0].as_ptr());
        }
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 60.0);
        glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 3.0);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0);
        glColorMaterial(GL_FRONT, GL_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
        if !one_by_one {
            glBegin(GL_POINTS);
        }
        for i in 0..w * h {
            let (x, y) = ((i % w) as f32, (i / w) as f32);
            if one_by_one {
                glBegin(GL_POINTS);
            }
            if i % 97 == 0 {
                let s = (i % 7) as f32 / 6.0;
                unsafe {
                    glMaterialfv(GL_FRONT, GL_SPECULAR, [s, 1.0 - s, 0.5, 1.0].as_ptr());
                    glMaterialfv(GL_FRONT, GL_EMISSION, [0.0, 0.1 * s, 0.0, 1.0].as_ptr());
                }
            }
            if i % 3 == 0 {
                glColor3f(x / w as f32, y / h as f32, ((i % 11) as f32) / 10.0);
            }
            glNormal3f((x - 32.0) / 32.0, (y - 20.0) / 20.0, 1.0);
            glVertex2f(x + 0.5, y + 0.5);
            if one_by_one {
                glEnd();
            }
        }
        if !one_by_one {
            glEnd();
        }
        glFinish();
        assert_eq!(error(), GL_NO_ERROR);
        c.buf.clone()
    };
    let batch = draw(false);
    assert_eq!(batch, draw(true), "one batch against one point a batch");
    let mut colours: Vec<&[u8]> = batch.chunks(4).collect();
    colours.sort();
    colours.dedup();
    assert!(colours.len() > 500, "{} colours", colours.len());
}
