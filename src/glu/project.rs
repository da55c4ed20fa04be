//! gluProject, gluUnProject, gluUnProject4 and gluPickMatrix arithmetic (GLU 1.3
//! §4.1–4.3), in f64 with the operation order of SGI's libGLU so results agree to the
//! bit with Mesa's GLU. Matrices are column-major, as glGetDoublev returns them.

/// `m · v` for a column-major 4×4 matrix.
pub fn mat_vec(m: &[f64; 16], v: [f64; 4]) -> [f64; 4] {
    std::array::from_fn(|r| m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3])
}

/// The product GLU inverts for unprojection: `proj · model` (column-major), formed by
/// treating the arrays as row-major `model × proj`, as libGLU does.
pub fn proj_times_model(model: &[f64; 16], proj: &[f64; 16]) -> [f64; 16] {
    std::array::from_fn(|k| {
        let (i, j) = (k / 4, k % 4);
        (0..4).fold(0.0, |acc, n| {
            if n == 0 {
                model[i * 4] * proj[j]
            } else {
                acc + model[i * 4 + n] * proj[n * 4 + j]
            }
        })
    })
}

/// One cofactor term of [`invert`]: sign and the three element indices of the product.
type Term = (f64, usize, usize, usize);

/// The cofactor expansion for each element of the adjugate (index = output element),
/// six signed triple products each, summed in this order.
const COFACTORS: [[Term; 6]; 16] = {
    const P: f64 = 1.0;
    const N: f64 = -1.0;
    [
        [
            (P, 5, 10, 15),
            (N, 5, 11, 14),
            (N, 9, 6, 15),
            (P, 9, 7, 14),
            (P, 13, 6, 11),
            (N, 13, 7, 10),
        ],
        [
            (N, 1, 10, 15),
            (P, 1, 11, 14),
            (P, 9, 2, 15),
            (N, 9, 3, 14),
            (N, 13, 2, 11),
            (P, 13, 3, 10),
        ],
        [
            (P, 1, 6, 15),
            (N, 1, 7, 14),
            (N, 5, 2, 15),
            (P, 5, 3, 14),
            (P, 13, 2, 7),
            (N, 13, 3, 6),
        ],
        [
            (N, 1, 6, 11),
            (P, 1, 7, 10),
            (P, 5, 2, 11),
            (N, 5, 3, 10),
            (N, 9, 2, 7),
            (P, 9, 3, 6),
        ],
        [
            (N, 4, 10, 15),
            (P, 4, 11, 14),
            (P, 8, 6, 15),
            (N, 8, 7, 14),
            (N, 12, 6, 11),
            (P, 12, 7, 10),
        ],
        [
            (P, 0, 10, 15),
            (N, 0, 11, 14),
            (N, 8, 2, 15),
            (P, 8, 3, 14),
            (P, 12, 2, 11),
            (N, 12, 3, 10),
        ],
        [
            (N, 0, 6, 15),
            (P, 0, 7, 14),
            (P, 4, 2, 15),
            (N, 4, 3, 14),
            (N, 12, 2, 7),
            (P, 12, 3, 6),
        ],
        [
            (P, 0, 6, 11),
            (N, 0, 7, 10),
            (N, 4, 2, 11),
            (P, 4, 3, 10),
            (P, 8, 2, 7),
            (N, 8, 3, 6),
        ],
        [
            (P, 4, 9, 15),
            (N, 4, 11, 13),
            (N, 8, 5, 15),
            (P, 8, 7, 13),
            (P, 12, 5, 11),
            (N, 12, 7, 9),
        ],
        [
            (N, 0, 9, 15),
            (P, 0, 11, 13),
            (P, 8, 1, 15),
            (N, 8, 3, 13),
            (N, 12, 1, 11),
            (P, 12, 3, 9),
        ],
        [
            (P, 0, 5, 15),
            (N, 0, 7, 13),
            (N, 4, 1, 15),
            (P, 4, 3, 13),
            (P, 12, 1, 7),
            (N, 12, 3, 5),
        ],
        [
            (N, 0, 5, 11),
            (P, 0, 7, 9),
            (P, 4, 1, 11),
            (N, 4, 3, 9),
            (N, 8, 1, 7),
            (P, 8, 3, 5),
        ],
        [
            (N, 4, 9, 14),
            (P, 4, 10, 13),
            (P, 8, 5, 14),
            (N, 8, 6, 13),
            (N, 12, 5, 10),
            (P, 12, 6, 9),
        ],
        [
            (P, 0, 9, 14),
            (N, 0, 10, 13),
            (N, 8, 1, 14),
            (P, 8, 2, 13),
            (P, 12, 1, 10),
            (N, 12, 2, 9),
        ],
        [
            (N, 0, 5, 14),
            (P, 0, 6, 13),
            (P, 4, 1, 14),
            (N, 4, 2, 13),
            (N, 12, 1, 6),
            (P, 12, 2, 5),
        ],
        [
            (P, 0, 5, 10),
            (N, 0, 6, 9),
            (N, 4, 1, 10),
            (P, 4, 2, 9),
            (P, 8, 1, 6),
            (N, 8, 2, 5),
        ],
    ]
};

/// The inverse by cofactors, `None` when the determinant is exactly 0 (GLU then
/// returns GL_FALSE).
pub fn invert(m: &[f64; 16]) -> Option<[f64; 16]> {
    let inv: [f64; 16] = std::array::from_fn(|k| {
        COFACTORS[k]
            .iter()
            .enumerate()
            .fold(0.0, |acc, (n, &(s, a, b, c))| {
                // A leading negative term is a negated first factor, as written in C.
                let t = (s * m[a]) * m[b] * m[c];
                if n == 0 { t } else { acc + t }
            })
    });
    let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if det == 0.0 {
        return None;
    }
    let r = 1.0 / det;
    Some(inv.map(|v| v * r))
}

/// gluProject: window coordinates of an object-space point, `None` when w = 0.
pub fn project(
    obj: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
) -> Option<[f64; 3]> {
    let eye = mat_vec(model, [obj[0], obj[1], obj[2], 1.0]);
    let c = mat_vec(proj, eye);
    if c[3] == 0.0 {
        return None;
    }
    let n = [c[0] / c[3], c[1] / c[3], c[2] / c[3]].map(|v| v * 0.5 + 0.5);
    Some([
        n[0] * viewport[2] as f64 + viewport[0] as f64,
        n[1] * viewport[3] as f64 + viewport[1] as f64,
        n[2],
    ])
}

/// gluUnProject4's core: object coordinates of window point `win` with clip w `w`,
/// depth range [near, far]; `None` for a singular matrix or a resulting w of 0.
#[allow(clippy::too_many_arguments)]
fn unproject_raw(
    win: [f64; 3],
    w: f64,
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    near: f64,
    far: f64,
    depth_mapped: bool,
) -> Option<[f64; 4]> {
    let inv = invert(&proj_times_model(model, proj))?;
    let x = (win[0] - viewport[0] as f64) / viewport[2] as f64;
    let y = (win[1] - viewport[1] as f64) / viewport[3] as f64;
    let z = if depth_mapped {
        (win[2] - near) / (far - near)
    } else {
        win[2]
    };
    let out = mat_vec(&inv, [x * 2.0 - 1.0, y * 2.0 - 1.0, z * 2.0 - 1.0, w]);
    if out[3] == 0.0 {
        return None;
    }
    Some(out)
}

/// gluUnProject: object coordinates of a window point (depth range [0, 1]).
pub fn unproject(
    win: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
) -> Option<[f64; 3]> {
    let o = unproject_raw(win, 1.0, model, proj, viewport, 0.0, 1.0, false)?;
    Some([o[0] / o[3], o[1] / o[3], o[2] / o[3]])
}

/// gluUnProject4: homogeneous object coordinates (not divided by w).
#[allow(clippy::too_many_arguments)]
pub fn unproject4(
    win: [f64; 3],
    clip_w: f64,
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    near: f64,
    far: f64,
) -> Option<[f64; 4]> {
    unproject_raw(win, clip_w, model, proj, viewport, near, far, true)
}

/// gluPickMatrix's translate and scale, as the floats libGLU passes to glTranslatef
/// and glScalef; `None` (nothing is done) unless both deltas are positive.
pub fn pick_matrix(
    x: f64,
    y: f64,
    dx: f64,
    dy: f64,
    viewport: &[i32; 4],
) -> Option<([f32; 3], [f32; 3])> {
    if dx <= 0.0 || dy <= 0.0 {
        return None;
    }
    let (vx, vy, vw, vh) = (
        viewport[0] as f64,
        viewport[1] as f64,
        viewport[2] as f64,
        viewport[3] as f64,
    );
    Some((
        [
            ((vw - 2.0 * (x - vx)) / dx) as f32,
            ((vh - 2.0 * (y - vy)) / dy) as f32,
            0.0,
        ],
        [(vw / dx) as f32, (vh / dy) as f32, 1.0],
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mesa's libGLU outputs for the inputs below, made by `testdata/glu_project_ref.c`
    /// (doubles as their bit patterns).
    const MESA: &str = include_str!("testdata/mesa_project.txt");

    const MODEL: [f64; 16] = [
        0.9, 0.1, -0.3, 0.0, -0.2, 1.1, 0.25, 0.0, 0.35, -0.15, 0.8, 0.0, 1.5, -2.25, -7.0, 1.0,
    ];
    const PROJ: [f64; 16] = [
        1.2, 0.0, 0.0, 0.0, 0.0, 1.6, 0.0, 0.0, 0.1, -0.05, -1.02, -1.0, 0.0, 0.0, -0.202, 0.0,
    ];
    const VP: [i32; 4] = [10, 20, 300, 200];

    fn mesa(tag: &str) -> Vec<(i32, Vec<f64>)> {
        MESA.lines()
            .filter_map(|l| {
                let mut w = l.split(' ');
                (w.next() == Some(tag)).then(|| {
                    let r = w.next().unwrap().parse().unwrap();
                    let v = w
                        .map(|h| f64::from_bits(u64::from_str_radix(h, 16).unwrap()))
                        .collect();
                    (r, v)
                })
            })
            .collect()
    }

    #[test]
    fn project_matches_mesa_bits() {
        let pts = [
            [0.0, 0.0, 0.0],
            [1.0, 2.0, 3.0],
            [-0.5, 0.25, 1.5],
            [3.3, -1.1, 0.7],
        ];
        let want = mesa("P");
        assert_eq!(want.len(), 4);
        for (p, (r, w)) in pts.iter().zip(want) {
            assert_eq!(r, 1);
            let got = project(*p, &MODEL, &PROJ, &VP).unwrap();
            assert_eq!(
                got.map(f64::to_bits).to_vec(),
                w.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
            );
        }
    }

    #[test]
    fn unproject_matches_mesa_bits() {
        let wins = [[100.0, 120.0, 0.5], [10.0, 20.0, 0.0], [299.5, 0.25, 0.999]];
        let (u, u4) = (mesa("U"), mesa("U4"));
        assert_eq!((u.len(), u4.len()), (3, 3));
        for (i, win) in wins.iter().enumerate() {
            let got = unproject(*win, &MODEL, &PROJ, &VP).unwrap();
            assert_eq!(got.to_vec(), u[i].1, "gluUnProject {i}");
            let got4 = unproject4(*win, 0.75, &MODEL, &PROJ, &VP, 0.1, 0.9).unwrap();
            assert_eq!(got4.to_vec(), u4[i].1, "gluUnProject4 {i}");
        }
        assert_eq!(mesa("S")[0].0, 0);
        assert_eq!(unproject([1.0, 2.0, 3.0], &[0.0; 16], &PROJ, &VP), None);
    }

    #[test]
    fn invert_is_an_inverse_and_refuses_singular() {
        let m = proj_times_model(&MODEL, &PROJ);
        let inv = invert(&m).unwrap();
        for c in 0..4 {
            let col = mat_vec(
                &m,
                [inv[c * 4], inv[c * 4 + 1], inv[c * 4 + 2], inv[c * 4 + 3]],
            );
            for (r, v) in col.iter().enumerate() {
                let want = if r == c { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-12, "{c},{r}: {v}");
            }
        }
        let mut rank3 = MODEL;
        rank3[2] = 0.0;
        rank3[6] = 0.0;
        rank3[10] = 0.0;
        rank3[14] = 0.0;
        assert_eq!(invert(&rank3), None);
    }

    #[test]
    fn round_trip_and_w_zero() {
        for p in [[0.3, -0.7, 1.9], [-2.0, 1.0, -1.0]] {
            let w = project(p, &MODEL, &PROJ, &VP).unwrap();
            let back = unproject(w, &MODEL, &PROJ, &VP).unwrap();
            for k in 0..3 {
                assert!((back[k] - p[k]).abs() < 1e-9, "{p:?} -> {w:?} -> {back:?}");
            }
        }
        // A point on the eye plane has clip w = 0 under a perspective projection.
        let ident = [
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        assert_eq!(project([1.0, 1.0, 0.0], &ident, &PROJ, &VP), None);
    }

    #[test]
    fn pick_matrix_values_and_bad_deltas() {
        let (t, s) = pick_matrix(60.0, 70.0, 5.0, 4.0, &VP).unwrap();
        assert_eq!(
            t,
            [
                ((300.0 - 2.0 * 50.0) / 5.0) as f32,
                ((200.0 - 2.0 * 50.0) / 4.0) as f32,
                0.0
            ]
        );
        assert_eq!(s, [60.0, 50.0, 1.0]);
        assert_eq!(pick_matrix(1.0, 1.0, 0.0, 4.0, &VP), None);
        assert_eq!(pick_matrix(1.0, 1.0, 3.0, -4.0, &VP), None);
    }

    #[test]
    fn exports_refuse_null_pointers() {
        // SAFETY: every pointer is NULL or points to live locals of the right size.
        unsafe {
            use crate::glu::{gluProject, gluUnProject, gluUnProject4};
            let null = std::ptr::null_mut::<f64>();
            let (mut x, mut y, mut z, mut w) = (0.0, 0.0, 0.0, 0.0);
            let (m, p, v) = (MODEL.as_ptr(), PROJ.as_ptr(), VP.as_ptr());
            assert_eq!(
                gluProject(
                    1.0,
                    2.0,
                    3.0,
                    std::ptr::null(),
                    p,
                    v,
                    &mut x,
                    &mut y,
                    &mut z
                ),
                0
            );
            assert_eq!(gluProject(1.0, 2.0, 3.0, m, p, v, null, &mut y, &mut z), 0);
            assert_eq!(
                gluProject(1.0, 2.0, 3.0, m, p, v, &mut x, &mut y, &mut z),
                1
            );
            assert_eq!(
                [x, y, z],
                project([1.0, 2.0, 3.0], &MODEL, &PROJ, &VP).unwrap()
            );
            assert_eq!(
                gluUnProject(
                    1.0,
                    2.0,
                    0.5,
                    m,
                    p,
                    std::ptr::null(),
                    &mut x,
                    &mut y,
                    &mut z
                ),
                0
            );
            assert_eq!(
                gluUnProject(1.0, 2.0, 0.5, m, p, v, &mut x, &mut y, &mut z),
                1
            );
            let r = gluUnProject4(
                1.0, 2.0, 0.5, 1.0, m, p, v, 0.0, 1.0, &mut x, &mut y, &mut z, null,
            );
            assert_eq!(r, 0);
            let r = gluUnProject4(
                1.0, 2.0, 0.5, 1.0, m, p, v, 0.0, 1.0, &mut x, &mut y, &mut z, &mut w,
            );
            assert_eq!(r, 1);
        }
    }
}
