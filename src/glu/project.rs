//! GLU's coordinate helpers (GLU 1.3, sections 4.2-4.3): gluPickMatrix, gluProject,
//! gluUnProject and gluUnProject4. The maths are plain functions on column-major f64
//! matrices, as GL stores them; the entry points only read the caller's arrays.

use glam::{DMat4, DVec4};

use crate::gl::*;

unsafe extern "C" {
    fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble);
    fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble);
}

/// gluPickMatrix's translate and scale: the deltax × deltay window around (x, y) grows
/// to fill the viewport. None (GLU does nothing) unless both deltas are positive.
pub fn pick_matrix(x: f64, y: f64, dx: f64, dy: f64, vp: [i32; 4]) -> Option<([f64; 3], [f64; 3])> {
    if !(dx > 0.0 && dy > 0.0) {
        return None;
    }
    let (w, h) = (vp[2] as f64, vp[3] as f64);
    let translate = [
        (w - 2.0 * (x - vp[0] as f64)) / dx,
        (h - 2.0 * (y - vp[1] as f64)) / dy,
        0.0,
    ];
    Some((translate, [w / dx, h / dy, 1.0]))
}

/// gluProject: object coordinates through the modelview and projection matrices and
/// the viewport (the GL's own transform, in f64). None when the clip w is 0.
pub fn project(
    obj: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    vp: [i32; 4],
) -> Option<[f64; 3]> {
    let clip = DMat4::from_cols_array(proj)
        * (DMat4::from_cols_array(model) * DVec4::new(obj[0], obj[1], obj[2], 1.0));
    if clip.w == 0.0 {
        return None;
    }
    let ndc = clip.truncate() / clip.w;
    Some([
        vp[0] as f64 + (ndc.x * 0.5 + 0.5) * vp[2] as f64,
        vp[1] as f64 + (ndc.y * 0.5 + 0.5) * vp[3] as f64,
        ndc.z * 0.5 + 0.5,
    ])
}

/// gluUnProject4: window coordinates (and clip w) back to object coordinates through
/// the inverse of projection × modelview; `near`, `far` are the depth range the window
/// z was made with. None when that product is singular or the result's w is 0.
#[allow(clippy::too_many_arguments)]
pub fn unproject4(
    win: [f64; 3],
    clip_w: f64,
    model: &[f64; 16],
    proj: &[f64; 16],
    vp: [i32; 4],
    near: f64,
    far: f64,
) -> Option<[f64; 4]> {
    let m = DMat4::from_cols_array(proj) * DMat4::from_cols_array(model);
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() || vp[2] == 0 || vp[3] == 0 || far == near {
        return None;
    }
    let ndc = DVec4::new(
        (win[0] - vp[0] as f64) / vp[2] as f64 * 2.0 - 1.0,
        (win[1] - vp[1] as f64) / vp[3] as f64 * 2.0 - 1.0,
        (win[2] - near) / (far - near) * 2.0 - 1.0,
        clip_w,
    );
    let obj = m.inverse() * ndc;
    obj.is_finite().then_some(obj.to_array())
}

/// gluUnProject: unproject4 with clip w 1 and depth range [0, 1], then the divide by w.
pub fn unproject(
    win: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    vp: [i32; 4],
) -> Option<[f64; 3]> {
    let o = unproject4(win, 1.0, model, proj, vp, 0.0, 1.0)?;
    (o[3] != 0.0).then(|| [o[0] / o[3], o[1] / o[3], o[2] / o[3]])
}

/// The caller's 16 doubles and 4 ints, or None for a NULL pointer.
///
/// # Safety
/// Non-NULL pointers must point at 16 readable doubles (matrices) and 4 ints (viewport).
unsafe fn read_args(
    model: *const GLdouble,
    proj: *const GLdouble,
    vp: *const GLint,
) -> Option<([f64; 16], [f64; 16], [i32; 4])> {
    if model.is_null() || proj.is_null() || vp.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and by the GLU contract 16 doubles, 16 doubles and 4 ints.
    unsafe {
        Some((
            *model.cast::<[f64; 16]>(),
            *proj.cast::<[f64; 16]>(),
            *vp.cast::<[i32; 4]>(),
        ))
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluPickMatrix(
    x: GLdouble,
    y: GLdouble,
    deltax: GLdouble,
    deltay: GLdouble,
    viewport: *const GLint,
) {
    super::guard((), || {
        if viewport.is_null() {
            return;
        }
        // SAFETY: non-NULL; GLU's viewport argument is 4 ints.
        let vp = unsafe { *viewport.cast::<[i32; 4]>() };
        if let Some((t, s)) = pick_matrix(x, y, deltax, deltay, vp) {
            // SAFETY: plain value calls into the GL.
            unsafe {
                glTranslated(t[0], t[1], t[2]);
                glScaled(s[0], s[1], s[2]);
            }
        }
    })
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
/// # Safety
/// The matrices are 16 doubles, the viewport 4 ints, the results doubles (GLU 4.2).
pub unsafe extern "C" fn gluProject(
    objx: GLdouble,
    objy: GLdouble,
    objz: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    winx: *mut GLdouble,
    winy: *mut GLdouble,
    winz: *mut GLdouble,
) -> GLint {
    super::guard(GL_FALSE as GLint, || {
        // SAFETY: see read_args; NULL is refused.
        let Some((m, p, vp)) = (unsafe { read_args(model, proj, viewport) }) else {
            return GL_FALSE as GLint;
        };
        let Some(w) = project([objx, objy, objz], &m, &p, vp) else {
            return GL_FALSE as GLint;
        };
        if winx.is_null() || winy.is_null() || winz.is_null() {
            return GL_FALSE as GLint;
        }
        // SAFETY: non-NULL pointers to the caller's doubles.
        unsafe {
            (*winx, *winy, *winz) = (w[0], w[1], w[2]);
        }
        GL_TRUE as GLint
    })
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
/// # Safety
/// The matrices are 16 doubles, the viewport 4 ints, the results doubles (GLU 4.2).
pub unsafe extern "C" fn gluUnProject(
    winx: GLdouble,
    winy: GLdouble,
    winz: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    objx: *mut GLdouble,
    objy: *mut GLdouble,
    objz: *mut GLdouble,
) -> GLint {
    super::guard(GL_FALSE as GLint, || {
        // SAFETY: see read_args; NULL is refused.
        let Some((m, p, vp)) = (unsafe { read_args(model, proj, viewport) }) else {
            return GL_FALSE as GLint;
        };
        let Some(o) = unproject([winx, winy, winz], &m, &p, vp) else {
            return GL_FALSE as GLint;
        };
        if objx.is_null() || objy.is_null() || objz.is_null() {
            return GL_FALSE as GLint;
        }
        // SAFETY: non-NULL pointers to the caller's doubles.
        unsafe {
            (*objx, *objy, *objz) = (o[0], o[1], o[2]);
        }
        GL_TRUE as GLint
    })
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
/// # Safety
/// The matrices are 16 doubles, the viewport 4 ints, the results doubles (GLU 4.2).
pub unsafe extern "C" fn gluUnProject4(
    winx: GLdouble,
    winy: GLdouble,
    winz: GLdouble,
    clipw: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    near: GLdouble,
    far: GLdouble,
    objx: *mut GLdouble,
    objy: *mut GLdouble,
    objz: *mut GLdouble,
    objw: *mut GLdouble,
) -> GLint {
    super::guard(GL_FALSE as GLint, || {
        // SAFETY: see read_args; NULL is refused.
        let Some((m, p, vp)) = (unsafe { read_args(model, proj, viewport) }) else {
            return GL_FALSE as GLint;
        };
        let Some(o) = unproject4([winx, winy, winz], clipw, &m, &p, vp, near, far) else {
            return GL_FALSE as GLint;
        };
        if objx.is_null() || objy.is_null() || objz.is_null() || objw.is_null() {
            return GL_FALSE as GLint;
        }
        // SAFETY: non-NULL pointers to the caller's doubles.
        unsafe {
            (*objx, *objy, *objz, *objw) = (o[0], o[1], o[2], o[3]);
        }
        GL_TRUE as GLint
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const IDENTITY: [f64; 16] = [
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];

    #[test]
    fn project_and_unproject_invert_each_other() {
        let proj = crate::glu::perspective_matrix(60.0, 4.0 / 3.0, 1.0, 10.0).unwrap();
        let mut model = IDENTITY;
        model[12] = 0.5; // translate x by 0.5
        model[14] = -4.0;
        let vp = [10, 20, 320, 240];
        let w = project([0.25, -0.5, 0.75], &model, &proj, vp).unwrap();
        let o = unproject(w, &model, &proj, vp).unwrap();
        for (a, b) in o.iter().zip([0.25, -0.5, 0.75]) {
            assert!((a - b).abs() < 1e-9, "{o:?}");
        }
        // The viewport centre at depth 0.5 under identity matrices is the origin.
        let c = project([0.0; 3], &IDENTITY, &IDENTITY, vp).unwrap();
        assert_eq!(c, [170.0, 140.0, 0.5]);
        // A singular matrix unprojects to nothing; w = 0 projects to nothing.
        assert!(unproject([1.0; 3], &[0.0; 16], &IDENTITY, vp).is_none());
        let mut flat = IDENTITY;
        flat[15] = 0.0;
        assert!(project([0.0; 3], &flat, &IDENTITY, vp).is_none());
    }

    #[test]
    fn unproject4_honours_clip_w_and_depth_range() {
        let vp = [0, 0, 100, 100];
        let o = unproject4([50.0, 50.0, 0.75], 2.0, &IDENTITY, &IDENTITY, vp, 0.5, 1.0).unwrap();
        assert_eq!(o, [0.0, 0.0, 0.0, 2.0]);
        assert!(unproject4([0.0; 3], 1.0, &IDENTITY, &IDENTITY, vp, 1.0, 1.0).is_none());
    }

    #[test]
    fn pick_matrix_maps_the_pick_box_to_the_viewport() {
        let vp = [0, 0, 200, 100];
        let (t, s) = pick_matrix(50.0, 25.0, 10.0, 5.0, vp).unwrap();
        // The box centre (50, 25) is at NDC (-0.5, -0.5): it must land on 0.
        assert_eq!(s, [20.0, 20.0, 1.0]);
        assert_eq!(t, [10.0, 10.0, 0.0]);
        assert_eq!(t[0] + s[0] * -0.5, 0.0);
        assert!(pick_matrix(1.0, 1.0, 0.0, 5.0, vp).is_none());
        assert!(pick_matrix(1.0, 1.0, 5.0, -1.0, vp).is_none());
    }
}
