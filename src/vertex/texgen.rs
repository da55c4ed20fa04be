//! Texture coordinate generation (spec 2.11.4): OBJECT_LINEAR and EYE_LINEAR planes,
//! SPHERE_MAP (the lecture's sphere-map formula), and the 1.3 REFLECTION_MAP and
//! NORMAL_MAP, per coordinate s, t, r, q of a unit.

use glam::{Vec3, Vec4};

use crate::gl::*;
use crate::state::TexGenCoord;

/// One unit's generation, snapshotted at glBegin: None for a coordinate that is not
/// generated (the current texture coordinate passes through).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TexGen {
    pub coords: [Option<TexGenCoord>; 4],
}

impl TexGen {
    pub fn any(&self) -> bool {
        self.coords.iter().any(Option::is_some)
    }

    /// Whether a generated coordinate needs the eye-space normal.
    pub fn needs_normal(&self) -> bool {
        self.coords
            .iter()
            .flatten()
            .any(|c| matches!(c.mode, GL_SPHERE_MAP | GL_REFLECTION_MAP | GL_NORMAL_MAP))
    }

    /// The unit's texture coordinate for a vertex: `obj` in object coordinates, `eye`
    /// in eye coordinates, `normal` the eye-space normal (as lighting uses it), `tc`
    /// the current texture coordinate.
    pub fn generate(&self, obj: Vec4, eye: Vec4, normal: Vec3, tc: [f32; 4]) -> [f32; 4] {
        let mut out = tc;
        // The reflection vector of the sphere and reflection maps, when asked for.
        let reflect = || {
            let u = (eye.truncate() / if eye.w != 0.0 { eye.w } else { 1.0 }).normalize_or_zero();
            u - 2.0 * normal * normal.dot(u)
        };
        for (i, c) in self.coords.iter().enumerate() {
            let Some(c) = c else { continue };
            out[i] = match c.mode {
                GL_OBJECT_LINEAR => Vec4::from_array(c.object_plane).dot(obj),
                GL_EYE_LINEAR => Vec4::from_array(c.eye_plane).dot(eye),
                GL_SPHERE_MAP => {
                    let r = reflect();
                    let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
                    let v = if i == 0 { r.x } else { r.y };
                    if m != 0.0 { v / m + 0.5 } else { 0.5 }
                }
                GL_REFLECTION_MAP => reflect()[i.min(2)],
                _ => normal[i.min(2)], // GL_NORMAL_MAP
            };
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coord(mode: GLenum) -> Option<TexGenCoord> {
        Some(TexGenCoord {
            mode,
            object_plane: [1.0, 2.0, 0.0, 0.5],
            eye_plane: [0.0, 1.0, 0.0, 0.0],
        })
    }

    #[test]
    fn planes_and_maps() {
        let g = TexGen {
            coords: [coord(GL_OBJECT_LINEAR), coord(GL_EYE_LINEAR), None, None],
        };
        let out = g.generate(
            Vec4::new(1.0, 1.0, 0.0, 1.0),
            Vec4::new(0.0, 3.0, -1.0, 1.0),
            Vec3::Z,
            [9.0, 9.0, 7.0, 1.0],
        );
        assert_eq!(out, [3.5, 3.0, 7.0, 1.0]);
        // Looking straight at a surface facing the eye: the sphere map's centre.
        let g = TexGen {
            coords: [coord(GL_SPHERE_MAP), coord(GL_SPHERE_MAP), None, None],
        };
        let out = g.generate(Vec4::W, Vec4::new(0.0, 0.0, -5.0, 1.0), Vec3::Z, [0.0; 4]);
        assert_eq!(&out[..2], &[0.5, 0.5]);
        // A normal tilted towards +x reflects the view ray to the right: s > 0.5.
        let n = Vec3::new(0.3, 0.0, 1.0).normalize();
        let out = g.generate(Vec4::W, Vec4::new(0.0, 0.0, -5.0, 1.0), n, [0.0; 4]);
        assert!(out[0] > 0.5 && (out[1] - 0.5).abs() < 1e-6);
        let g = TexGen {
            coords: [
                coord(GL_REFLECTION_MAP),
                coord(GL_REFLECTION_MAP),
                coord(GL_NORMAL_MAP),
                None,
            ],
        };
        let out = g.generate(
            Vec4::W,
            Vec4::new(0.0, 0.0, -5.0, 1.0),
            Vec3::Z,
            [0.0, 0.0, 0.0, 1.0],
        );
        assert_eq!(out, [0.0, 0.0, 1.0, 1.0]);
    }
}
