//! Clipping in homogeneous clip coordinates (spec 2.12), before the divide by w.
//! The near and far planes clip exactly; x and y clip against a guard band wide enough
//! that most primitives never need it, yet narrow enough that window coordinates stay
//! well inside the rasterizer's fixed-point range. The user clip planes clip by the
//! eye-space distances the vertex stage put in the clip-distance slots: they vary
//! linearly along edges, so they are interpolated like the other attributes.

use glam::Vec4;

use crate::raster::{ATTR_CLIP_DIST, NATTR};
use crate::state::lighting::MAX_CLIP_PLANES;

/// The view volume's six planes, then the user planes.
const PLANES: usize = 6 + MAX_CLIP_PLANES;

#[derive(Clone, Copy, Debug)]
pub struct ClipVertex {
    pub clip: Vec4,
    pub attr: [f32; NATTR],
    /// The edge flag (spec 2.6.2): a boundary edge of the polygon starts here.
    pub edge: bool,
    /// The derived point size (spec 3.3), attenuated by the eye distance.
    pub point_size: f32,
}

impl ClipVertex {
    /// Every field zero (and no edge flag).
    pub const ZERO: ClipVertex = ClipVertex {
        clip: Vec4::ZERO,
        attr: [0.0; NATTR],
        edge: false,
        point_size: 0.0,
    };

    fn lerp(&self, other: &ClipVertex, t: f32, nattr: usize) -> ClipVertex {
        let mut attr = self.attr;
        for (a, o) in attr.iter_mut().zip(&other.attr).take(nattr) {
            *a += t * (o - *a);
        }
        ClipVertex {
            clip: self.clip + (other.clip - self.clip) * t,
            attr,
            edge: self.edge,
            point_size: self.point_size + t * (other.point_size - self.point_size),
        }
    }
}

/// Signed distances to the planes: x, y within ±guard·w; z within ±w; then the user
/// planes (0, inside, for a disabled plane).
fn distances(v: &ClipVertex, guard: f32) -> [f32; PLANES] {
    let c = v.clip;
    let mut d = [0.0; PLANES];
    d[..6].copy_from_slice(&[
        guard * c.w + c.x,
        guard * c.w - c.x,
        guard * c.w + c.y,
        guard * c.w - c.y,
        c.w + c.z,
        c.w - c.z,
    ]);
    d[6..].copy_from_slice(&v.attr[ATTR_CLIP_DIST..ATTR_CLIP_DIST + MAX_CLIP_PLANES]);
    d
}

/// Bit k set when the vertex is outside plane k.
pub fn outcode(v: &ClipVertex, guard: f32) -> u16 {
    let d = distances(v, guard);
    let mut code = 0;
    for (k, v) in d.iter().enumerate() {
        // NaN counts as outside, so it never reaches the rasterizer: not `>= 0` is
        // `v.is_nan() || v < 0`, without a branch a plane.
        let inside = *v >= 0.0;
        code |= (!inside as u16) << k;
    }
    code
}

/// Clip a convex polygon against the planes its vertices' outcodes name.
/// Returns the clipped polygon (empty when wholly outside).
pub fn clip_polygon(poly: &[ClipVertex], guard: f32, nattr: usize) -> Vec<ClipVertex> {
    let all = poly.iter().fold(0u16, |acc, v| acc | outcode(v, guard));
    let mut cur: Vec<ClipVertex> = poly.to_vec();
    for plane in 0..PLANES {
        if all & (1 << plane) == 0 {
            continue;
        }
        let mut next = Vec::with_capacity(cur.len() + 2);
        for i in 0..cur.len() {
            let a = &cur[i];
            let b = &cur[(i + 1) % cur.len()];
            let da = distances(a, guard)[plane];
            let db = distances(b, guard)[plane];
            if da >= 0.0 {
                next.push(*a);
            }
            if (da >= 0.0) != (db >= 0.0) && (da - db).is_finite() && da != db {
                // Interpolate from the inside vertex, so shared edges clip identically.
                let (inside, outside, di, dout) = if da >= 0.0 {
                    (a, b, da, db)
                } else {
                    (b, a, db, da)
                };
                let t = di / (di - dout);
                let mut v = inside.lerp(outside, t, nattr);
                // Edge flags as spec 2.12 sets them: the new edge along the clip plane
                // is a boundary; where the polygon comes back in, the rest of the cut
                // original edge keeps its flag. (Mesa flags the new edge non-boundary.)
                v.edge = da >= 0.0 || a.edge;
                next.push(v);
            }
        }
        cur = next;
        if cur.len() < 3 {
            return Vec::new();
        }
    }
    cur
}

/// Clip a segment; None when wholly outside.
pub fn clip_line(
    a: &ClipVertex,
    b: &ClipVertex,
    guard: f32,
    nattr: usize,
) -> Option<(ClipVertex, ClipVertex)> {
    let (ca, cb) = (outcode(a, guard), outcode(b, guard));
    if ca & cb != 0 {
        return None;
    }
    if ca | cb == 0 {
        return Some((*a, *b));
    }
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    let da = distances(a, guard);
    let db = distances(b, guard);
    for k in 0..PLANES {
        if !(da[k].is_finite() && db[k].is_finite()) {
            return None;
        }
        if da[k] < 0.0 && db[k] < 0.0 {
            return None;
        }
        if da[k] < 0.0 {
            t0 = t0.max(da[k] / (da[k] - db[k]));
        } else if db[k] < 0.0 {
            t1 = t1.min(da[k] / (da[k] - db[k]));
        }
    }
    if t0 > t1 {
        return None;
    }
    Some((a.lerp(b, t0, nattr), a.lerp(b, t1, nattr)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32) -> ClipVertex {
        ClipVertex {
            clip: Vec4::new(x, y, z, w),
            attr: [0.0; NATTR],
            edge: true,
            point_size: 1.0,
        }
    }

    #[test]
    fn inside_triangle_is_untouched() {
        let p = [
            v(0.0, 0.0, 0.0, 1.0),
            v(0.5, 0.0, 0.0, 1.0),
            v(0.0, 0.5, 0.0, 1.0),
        ];
        assert_eq!(clip_polygon(&p, 1.0, 4).len(), 3);
    }

    #[test]
    fn triangle_crossing_near_plane_becomes_quad() {
        // One vertex behind the eye (w < 0): its z < -w.
        let p = [
            v(0.0, 0.0, 0.5, 1.0),
            v(0.5, 0.0, 0.5, 1.0),
            v(0.0, 0.5, -3.0, -1.0),
        ];
        let out = clip_polygon(&p, 1.0, 4);
        assert_eq!(out.len(), 4);
        for c in &out {
            assert!(c.clip.z >= -c.clip.w - 1e-5);
            assert!(c.clip.w > 0.0);
        }
    }

    #[test]
    fn clipping_keeps_edge_flags_and_flags_new_edges_boundary() {
        // Edge 0→1 leaves through x = −w, 1→2 is not a boundary, 2→0 comes back in.
        let mut p = [
            v(0.0, 0.0, 0.0, 1.0),
            v(-3.0, 0.0, 0.0, 1.0),
            v(0.0, 0.5, 0.0, 1.0),
        ];
        p[1].edge = false;
        p[2].edge = false;
        let out = clip_polygon(&p, 1.0, 4);
        let flags: Vec<(f32, bool)> = out.iter().map(|c| (c.clip.x, c.edge)).collect();
        // v0 keeps its flag; the vertex leaving at x = −1 begins the new edge along
        // the plane (a boundary); the one coming back in continues the cut edge
        // 1→2 (not a boundary); v2 keeps its flag.
        assert_eq!(flags.len(), 4);
        assert_eq!(flags[0], (0.0, true));
        assert_eq!(flags[1], (-1.0, true));
        assert_eq!(flags[2], (-1.0, false));
        assert_eq!(flags[3], (0.0, false));
    }

    #[test]
    fn user_plane_distances_clip_and_interpolate() {
        // A user plane distance of x − 0.25 in slot 0: the triangle is cut at x = 0.25.
        let mut p = [
            v(0.0, 0.0, 0.0, 1.0),
            v(1.0, 0.0, 0.0, 1.0),
            v(0.0, 1.0, 0.0, 1.0),
        ];
        for c in &mut p {
            c.attr[ATTR_CLIP_DIST] = c.clip.x - 0.25;
            c.attr[0] = c.clip.x; // an attribute to follow
        }
        assert_eq!(outcode(&p[0], 1.0), 1 << 6);
        // Two vertices are outside: a smaller triangle remains.
        let out = clip_polygon(&p, 1.0, NATTR);
        assert_eq!(out.len(), 3);
        for c in &out {
            assert!(c.clip.x >= 0.25 - 1e-6);
            assert!((c.attr[0] - c.clip.x).abs() < 1e-6);
            assert!(c.attr[ATTR_CLIP_DIST] >= -1e-6);
        }
        let (a, b) = clip_line(&p[0], &p[1], 1.0, NATTR).unwrap();
        assert!((a.clip.x - 0.25).abs() < 1e-6 && b.clip.x == 1.0);
        // Wholly outside.
        for c in &mut p {
            c.attr[ATTR_CLIP_DIST + 5] = -1.0;
        }
        assert!(clip_polygon(&p, 1.0, NATTR).is_empty());
        assert!(clip_line(&p[0], &p[1], 1.0, NATTR).is_none());
    }

    #[test]
    fn nan_vertex_is_dropped() {
        let p = [
            v(f32::NAN, 0.0, 0.0, 1.0),
            v(0.5, 0.0, 0.0, 1.0),
            v(0.0, 0.5, 0.0, 1.0),
        ];
        let out = clip_polygon(&p, 1.0, 4);
        assert!(out.iter().all(|c| c.clip.x.is_finite()));
    }
}
