//! The lighting group (tables 6.9–6.11), the fog group (table 6.14) and the user clip
//! planes of the transform group (table 6.6), as plain data with the spec's defaults.

use crate::gl::*;

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;
/// GL_MAX_CLIP_PLANES.
pub const MAX_CLIP_PLANES: usize = 6;

/// One light source (table 6.10). Position and spot direction are kept in eye
/// coordinates: the modelview transforms them when they are specified (spec 2.13.2).
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    pub enabled: bool,
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub position: [f32; 4],
    pub spot_direction: [f32; 3],
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    pub constant_attenuation: f32,
    pub linear_attenuation: f32,
    pub quadratic_attenuation: f32,
}

impl Light {
    /// Light 0 is white; the others are black (table 6.10).
    pub fn new(i: usize) -> Light {
        let c = if i == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        Light {
            enabled: false,
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: c,
            specular: c,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }
}

/// The material of one face (table 6.9).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
    /// Ambient, diffuse and specular colour indices (kept for colour-index contexts).
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}

/// The lighting attribute group.
#[derive(Clone, Debug)]
pub struct Lighting {
    pub shade_model: GLenum,
    pub enabled: bool,
    pub lights: [Light; MAX_LIGHTS],
    /// Front and back materials; written through `material_mut` only.
    material: [Material; 2],
    /// A number no other material state of the process has had: a deferred vertex
    /// knows by it that the materials it will be lit with are still these.
    material_serial: u64,
    pub model_ambient: [f32; 4],
    pub local_viewer: bool,
    pub two_side: bool,
    pub color_control: GLenum,
    pub color_material: bool,
    pub color_material_face: GLenum,
    pub color_material_param: GLenum,
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting {
            shade_model: GL_SMOOTH,
            enabled: false,
            lights: std::array::from_fn(Light::new),
            material: [Material::default(), Material::default()],
            material_serial: 0,
            model_ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            color_control: GL_SINGLE_COLOR,
            color_material: false,
            color_material_face: GL_FRONT_AND_BACK,
            color_material_param: GL_AMBIENT_AND_DIFFUSE,
        }
    }
}

/// The last serial number given to a material state (0: the defaults').
static MATERIAL_SERIAL: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

impl Lighting {
    /// Front (0) and back (1) materials.
    pub fn material(&self) -> &[Material; 2] {
        &self.material
    }

    /// Face `f`'s material, to be changed: the materials get a new serial number.
    pub fn material_mut(&mut self, f: usize) -> &mut Material {
        use std::sync::atomic::Ordering;
        self.material_serial = MATERIAL_SERIAL.fetch_add(1, Ordering::Relaxed) + 1;
        &mut self.material[f]
    }

    /// Equal serials mean equal materials: every change takes a fresh number.
    pub fn material_serial(&self) -> u64 {
        self.material_serial
    }

    /// The material indices (0 front, 1 back) a face enum names.
    pub fn faces(face: GLenum) -> &'static [usize] {
        match face {
            GL_FRONT => &[0],
            GL_BACK => &[1],
            _ => &[0, 1],
        }
    }

    /// Whether material parameter `param` (AMBIENT, DIFFUSE, SPECULAR or EMISSION) of
    /// face `f` follows the current colour, which glMaterial then cannot change
    /// (spec 2.14.3, figure 2.10).
    pub fn tracked(&self, f: usize, param: GLenum) -> bool {
        self.color_material
            && Self::faces(self.color_material_face).contains(&f)
            && (self.color_material_param == param
                || (self.color_material_param == GL_AMBIENT_AND_DIFFUSE
                    && matches!(param, GL_AMBIENT | GL_DIFFUSE)))
    }

    /// With GL_COLOR_MATERIAL on, the current colour replaces the tracked material
    /// parameters (spec 2.13.3).
    pub fn track_color(&mut self, color: [f32; 4]) {
        if !self.color_material {
            return;
        }
        for &f in Self::faces(self.color_material_face) {
            let param = self.color_material_param;
            let m = self.material_mut(f);
            match param {
                GL_AMBIENT => m.ambient = color,
                GL_DIFFUSE => m.diffuse = color,
                GL_SPECULAR => m.specular = color,
                GL_EMISSION => m.emission = color,
                _ => {
                    m.ambient = color;
                    m.diffuse = color;
                }
            }
        }
    }
}

/// The fog attribute group (table 6.14).
#[derive(Clone, Debug)]
pub struct Fog {
    pub enabled: bool,
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: [f32; 4],
    pub index: f32,
    pub coord_src: GLenum,
    pub color_sum: bool,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            enabled: false,
            mode: GL_EXP,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: [0.0; 4],
            index: 0.0,
            coord_src: GL_FRAGMENT_DEPTH,
            color_sum: false,
        }
    }
}

/// User clip planes (table 6.6): eye-space planes, transformed by the inverse
/// modelview when specified (spec 2.12), and their enables.
#[derive(Clone, Debug, Default)]
pub struct ClipPlanes {
    pub planes: [[f64; 4]; MAX_CLIP_PLANES],
    pub enabled: [bool; MAX_CLIP_PLANES],
}
