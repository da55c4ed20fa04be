//! Per-vertex lighting (spec 2.13.1): the lighting equation evaluated in eye
//! coordinates for the enabled lights, snapshotted at glBegin. The material is read per
//! vertex, since glMaterial and GL_COLOR_MATERIAL may change it between vertices.

use glam::{Mat3, Vec3, Vec4};

use crate::gl::*;
use crate::state::State;
use crate::state::lighting::Material;

/// One enabled light, in eye coordinates.
#[derive(Clone, Debug, PartialEq)]
struct EyeLight {
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
    /// The light's position divided by its w, for positional lights.
    position: Option<Vec3>,
    /// The unit vector towards a directional light.
    direction: Vec3,
    /// Unit spot direction and cos(cutoff); None for a cutoff of 180°.
    spot: Option<(Vec3, f32, f32)>,
    attenuation: [f32; 3],
    /// The attenuation factor of a positional light at any finite distance, when the
    /// linear and quadratic attenuations are +0: 1 / (k0 + 0 + 0), as the lighting
    /// equation gives it then (`shade` computes it per vertex otherwise).
    constant_attenuation: Option<f32>,
    /// The half vector of a directional light seen by a viewer at infinity, the same
    /// at every vertex: (direction + (0, 0, 1)) normalized.
    half: Option<Vec3>,
}

/// The light sources and light model of one glBegin/glEnd.
#[derive(Clone, Debug, PartialEq)]
pub struct LightProgram {
    lights: Vec<EyeLight>,
    /// The inverse transpose of the modelview's upper 3×3 (spec 2.11.3), times the
    /// rescale factor when GL_RESCALE_NORMAL is on.
    normal_matrix: Mat3,
    normalize: bool,
    model_ambient: Vec4,
    local_viewer: bool,
    pub two_side: bool,
    separate_specular: bool,
    /// The eye position of the vertex is needed (positional lights or a local viewer).
    pub needs_eye: bool,
}

/// The lit colours of one face: primary RGBA and the separate specular RGB.
pub struct Lit {
    pub primary: [f32; 4],
    pub secondary: [f32; 3],
}

/// The inverse transpose of the modelview's upper 3×3 (spec 2.11.3), times the rescale
/// factor when GL_RESCALE_NORMAL is on.
fn normal_matrix(state: &State) -> Mat3 {
    let mv = Mat3::from_mat4(*state.modelview());
    let inv = mv.inverse();
    let mut normal_matrix = inv.transpose();
    if state.transform.rescale_normal {
        // f = 1 / |third row of M⁻¹| (spec 2.11.3).
        let row3 = inv.row(2);
        let len = row3.length();
        if len > 0.0 && len.is_finite() {
            normal_matrix *= 1.0 / len;
        }
    }
    normal_matrix
}

fn v4(c: [f32; 4]) -> Vec4 {
    Vec4::from_array(c)
}

impl LightProgram {
    pub fn new(state: &State) -> Option<LightProgram> {
        let l = &state.lighting;
        if !l.enabled {
            return None;
        }
        let lights: Vec<EyeLight> = l
            .lights
            .iter()
            .filter(|li| li.enabled)
            .map(|li| {
                let p = Vec4::from_array(li.position);
                let positional = p.w != 0.0;
                let spot = (li.spot_cutoff != 180.0).then(|| {
                    (
                        Vec3::from_array(li.spot_direction).normalize_or_zero(),
                        li.spot_cutoff.to_radians().cos(),
                        li.spot_exponent,
                    )
                });
                let direction = p.truncate().normalize_or_zero();
                let (k0, k1, k2) = (
                    li.constant_attenuation,
                    li.linear_attenuation,
                    li.quadratic_attenuation,
                );
                EyeLight {
                    ambient: v4(li.ambient),
                    diffuse: v4(li.diffuse),
                    specular: v4(li.specular),
                    position: positional.then(|| p.truncate() / p.w),
                    direction,
                    spot,
                    attenuation: [k0, k1, k2],
                    // k1·d and k2·d·d are +0 for every finite d ≥ 0 when k1 and k2 are +0.
                    constant_attenuation: (k1.to_bits() == 0 && k2.to_bits() == 0)
                        .then(|| 1.0 / (k0 + 0.0 + 0.0)),
                    half: (!positional && !l.local_viewer)
                        .then(|| (direction + Vec3::Z).normalize_or_zero()),
                }
            })
            .collect();
        let normal_matrix = normal_matrix(state);
        let needs_eye = l.local_viewer || lights.iter().any(|li| li.position.is_some());
        Some(LightProgram {
            lights,
            normal_matrix,
            normalize: state.transform.normalize,
            model_ambient: v4(l.model_ambient),
            local_viewer: l.local_viewer,
            two_side: l.two_side,
            separate_specular: l.color_control == GL_SEPARATE_SPECULAR_COLOR,
            needs_eye,
        })
    }

    /// Follow a change of the modelview matrix (the lights are stored in eye
    /// coordinates already): as `new` would with the same lights.
    pub fn set_matrices(&mut self, state: &State) {
        self.normal_matrix = normal_matrix(state);
    }

    /// The normal in eye coordinates.
    pub fn eye_normal(&self, n: [f32; 3]) -> Vec3 {
        let n = self.normal_matrix * Vec3::from_array(n);
        if self.normalize {
            n.normalize_or_zero()
        } else {
            n
        }
    }

    /// The lighting equation for one face with normal `n` at eye position `eye`
    /// (spec 2.13.1), clamped to [0, 1] (2.13.6).
    pub fn shade(&self, m: &Material, n: Vec3, eye: Vec3) -> Lit {
        let (acm, dcm, scm) = (v4(m.ambient), v4(m.diffuse), v4(m.specular));
        let mut color = v4(m.emission) + acm * self.model_ambient;
        let mut spec = Vec4::ZERO;
        // The direction to the viewer, for the half vector.
        let to_eye = if self.local_viewer {
            (-eye).normalize_or_zero()
        } else {
            Vec3::Z
        };
        for li in &self.lights {
            let (vp, att) = match li.position {
                Some(p) => {
                    let d = p - eye;
                    let dist = d.length();
                    let [k0, k1, k2] = li.attenuation;
                    let vp = if dist > 0.0 { d / dist } else { Vec3::ZERO };
                    let att = match li.constant_attenuation {
                        Some(a) if dist.is_finite() => a,
                        _ => 1.0 / (k0 + k1 * dist + k2 * dist * dist),
                    };
                    (vp, att)
                }
                None => (li.direction, 1.0),
            };
            let spot = match li.spot {
                Some((dir, cos_cutoff, exponent)) => {
                    let c = (-vp).dot(dir);
                    if c >= cos_cutoff {
                        pow0(c.max(0.0), exponent)
                    } else {
                        0.0
                    }
                }
                None => 1.0,
            };
            let k = att * spot;
            if k == 0.0 || !k.is_finite() {
                continue;
            }
            let n_dot_vp = n.dot(vp);
            let mut term = acm * li.ambient;
            if n_dot_vp > 0.0 {
                term += dcm * li.diffuse * n_dot_vp;
                // Specular only where the surface faces the light (as Mesa; f_i of 2.13.1).
                let h = match li.half {
                    Some(h) => h,
                    None => (vp + to_eye).normalize_or_zero(),
                };
                let n_dot_h = n.dot(h);
                if n_dot_h > 0.0 {
                    let s = scm * li.specular * pow0(n_dot_h, m.shininess);
                    spec += s * k;
                }
            }
            color += term * k;
        }
        if !self.separate_specular {
            color += spec;
        }
        let c = color.clamp(Vec4::ZERO, Vec4::ONE);
        Lit {
            // Alpha is the material's diffuse alpha.
            primary: [c.x, c.y, c.z, dcm.w.clamp(0.0, 1.0)],
            secondary: if self.separate_specular {
                spec.truncate().clamp(Vec3::ZERO, Vec3::ONE).to_array()
            } else {
                [0.0; 3]
            },
        }
    }
}

/// x^e, with the exponent 0 (GL's default shininess and spot exponent) as 1 without a
/// call: powf(x, 0) is 1 for every x.
#[inline(always)]
fn pow0(x: f32, e: f32) -> f32 {
    if e == 0.0 { 1.0 } else { x.powf(e) }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The half vectors and attenuations found once per light give exactly what
    /// `shade` computes per vertex without them: positional and directional lights,
    /// spots, default and other attenuations, both viewers, vertices at every distance
    /// (zero, huge, infinite, NaN) and normals of every length.
    #[test]
    fn per_light_constants_shade_as_per_vertex_work() {
        let mut s = State::new();
        s.lighting.enabled = true;
        s.lighting.two_side = true;
        let lights = &mut s.lighting.lights;
        lights[0].enabled = true;
        lights[0].position = [0.3, 0.5, 1.0, 0.0];
        lights[0].specular = [0.8, 0.7, 0.6, 1.0];
        lights[1].enabled = true;
        lights[1].position = [1.0, 2.0, 3.0, 1.0];
        lights[1].specular = [0.5, 0.5, 0.9, 1.0];
        lights[2].enabled = true;
        lights[2].position = [-2.0, 1.0, 0.5, 0.5];
        lights[2].constant_attenuation = 0.5;
        lights[3].enabled = true;
        lights[3].position = [0.0, 0.0, 4.0, 1.0];
        lights[3].linear_attenuation = 0.25;
        lights[3].quadratic_attenuation = 0.125;
        lights[3].spot_cutoff = 40.0;
        lights[3].spot_exponent = 3.0;
        lights[3].spot_direction = [0.0, 0.0, -1.0];
        lights[4].enabled = true;
        lights[4].position = [0.0, -1.0, 0.0, 0.0];
        lights[4].constant_attenuation = -0.0;
        let m = Material {
            shininess: 40.0,
            specular: [0.9, 0.8, 0.7, 1.0],
            emission: [0.05, 0.0, 0.1, 1.0],
            ..Default::default()
        };
        let normals = [
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::new(0.3, -0.5, 0.8),
            Vec3::new(2.0, 1.0, -3.0),
            Vec3::ZERO,
        ];
        let eyes = [
            Vec3::new(0.5, 0.25, -2.0),
            Vec3::new(1.0, 2.0, 3.0),
            Vec3::ZERO,
            Vec3::new(1e30, -1e30, 1e30),
            Vec3::new(f32::INFINITY, 0.0, -1.0),
            Vec3::new(f32::NAN, 0.0, 0.0),
        ];
        for local_viewer in [false, true] {
            s.lighting.local_viewer = local_viewer;
            let fast = LightProgram::new(&s).unwrap();
            let mut general = fast.clone();
            for li in &mut general.lights {
                li.constant_attenuation = None;
                li.half = None;
            }
            assert!(fast.lights.iter().any(|l| l.constant_attenuation.is_some()));
            assert_eq!(fast.lights.iter().any(|l| l.half.is_some()), !local_viewer);
            for n in normals {
                for eye in eyes {
                    let (a, b) = (fast.shade(&m, n, eye), general.shade(&m, n, eye));
                    let bits = |l: &Lit| {
                        let p: Vec<u32> = l.primary.iter().map(|c| c.to_bits()).collect();
                        let q: Vec<u32> = l.secondary.iter().map(|c| c.to_bits()).collect();
                        (p, q)
                    };
                    assert_eq!(bits(&a), bits(&b), "n {n} eye {eye} local {local_viewer}");
                }
            }
        }
    }

    #[test]
    fn pow0_is_powf() {
        let xs = [
            0.0f32,
            -0.0,
            0.5,
            1.0,
            2.0,
            -3.0,
            f32::INFINITY,
            f32::NAN,
            1e-30,
        ];
        for x in xs {
            for e in [0.0f32, -0.0, 1.0, 2.0, 76.8, 128.0] {
                let (a, b) = (pow0(x, e), x.powf(e));
                assert!(
                    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                    "{x}^{e}"
                );
            }
        }
    }
}
