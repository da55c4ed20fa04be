//! Lighting (spec 2.13), fog (3.10), colour sum (3.9) and user clip planes (2.12): the
//! commands that set their state, their queries, and the current values of 1.4 that
//! feed them (secondary colour, fog coordinate, colour index).

use glam::{DMat4, DVec4, Mat3, Vec3, Vec4};

use crate::commands::get::Val;
use crate::context::Context;
use crate::fragment::ColorSumFog;
use crate::fragment::fog::FogStage;
use crate::gl::*;
use crate::state::Lighting;
use crate::state::dirty::Dirty;
use crate::state::lighting::{Light, MAX_CLIP_PLANES, MAX_LIGHTS};

/// How a parameter's values arrive: how many, and whether integers are colours
/// (mapped by table 2.9's signed rule) or plain numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamShape {
    pub count: usize,
    pub color: bool,
}

const fn shape(count: usize, color: bool) -> Option<ParamShape> {
    Some(ParamShape { count, color })
}

/// The values glLight*v reads for `pname`; None for a pname that is not a light's.
pub fn light_param(pname: GLenum) -> Option<ParamShape> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR => shape(4, true),
        GL_POSITION => shape(4, false),
        GL_SPOT_DIRECTION => shape(3, false),
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => shape(1, false),
        _ => None,
    }
}

/// The values glMaterial*v reads for `pname`.
pub fn material_param(pname: GLenum) -> Option<ParamShape> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => {
            shape(4, true)
        }
        GL_SHININESS => shape(1, false),
        GL_COLOR_INDEXES => shape(3, false),
        _ => None,
    }
}

/// The values glLightModel*v reads for `pname`.
pub fn light_model_param(pname: GLenum) -> Option<ParamShape> {
    match pname {
        GL_LIGHT_MODEL_AMBIENT => shape(4, true),
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => {
            shape(1, false)
        }
        _ => None,
    }
}

/// The values glFog*v reads for `pname`.
pub fn fog_param(pname: GLenum) -> Option<ParamShape> {
    match pname {
        GL_FOG_COLOR => shape(4, true),
        GL_FOG_MODE | GL_FOG_DENSITY | GL_FOG_START | GL_FOG_END | GL_FOG_INDEX
        | GL_FOG_COORD_SRC => shape(1, false),
        _ => None,
    }
}

/// The light `light` names (GL_LIGHT0 + i).
fn light_index(light: GLenum) -> Option<usize> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    (i < MAX_LIGHTS).then_some(i)
}

fn colors(c: &[f32]) -> Vec<Val> {
    c.iter().map(|&v| Val::C(v as f64)).collect()
}

fn floats(c: &[f32]) -> Vec<Val> {
    c.iter().map(|&v| Val::F(v as f64)).collect()
}

fn color4(p: &[f32]) -> [f32; 4] {
    [p[0], p[1], p[2], p[3]]
}

impl Context {
    /// glLight (spec 2.13.2), given the parameter's values (a scalar form's value comes
    /// padded with zeros: see `ffi::lighting::scalar`).
    pub fn light(&mut self, light: GLenum, pname: GLenum, p: &[f32]) {
        let Some(i) = light_index(light) else {
            return self.error(GL_INVALID_ENUM);
        };
        let Some(sh) = light_param(pname) else {
            return self.error(GL_INVALID_ENUM);
        };
        if p.len() < sh.count {
            return self.error(GL_INVALID_ENUM);
        }
        let v = p[0];
        let bad = match pname {
            GL_SPOT_EXPONENT => !(0.0..=128.0).contains(&v),
            GL_SPOT_CUTOFF => !((0.0..=90.0).contains(&v) || v == 180.0),
            GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => {
                v.is_nan() || v < 0.0
            }
            _ => false,
        };
        if bad {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin_for(Dirty::LIGHT) {
            return;
        }
        let mv = *self.state.modelview();
        let l = &mut self.state.lighting.lights[i];
        match pname {
            GL_AMBIENT => l.ambient = color4(p),
            GL_DIFFUSE => l.diffuse = color4(p),
            GL_SPECULAR => l.specular = color4(p),
            // Positions and directions are kept in eye coordinates (spec 2.13.2).
            GL_POSITION => l.position = (mv * Vec4::from_slice(p)).to_array(),
            GL_SPOT_DIRECTION => {
                l.spot_direction = (Mat3::from_mat4(mv) * Vec3::from_slice(p)).to_array()
            }
            GL_SPOT_EXPONENT => l.spot_exponent = v,
            GL_SPOT_CUTOFF => l.spot_cutoff = v,
            GL_CONSTANT_ATTENUATION => l.constant_attenuation = v,
            GL_LINEAR_ATTENUATION => l.linear_attenuation = v,
            _ => l.quadratic_attenuation = v,
        }
    }

    /// glGetLight{fv,iv}: None (the error recorded) for a bad light or pname.
    pub fn get_light(&mut self, light: GLenum, pname: GLenum) -> Option<Vec<Val>> {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        let (Some(i), Some(_)) = (light_index(light), light_param(pname)) else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        let l: &Light = &self.state.lighting.lights[i];
        Some(match pname {
            GL_AMBIENT => colors(&l.ambient),
            GL_DIFFUSE => colors(&l.diffuse),
            GL_SPECULAR => colors(&l.specular),
            GL_POSITION => floats(&l.position),
            GL_SPOT_DIRECTION => floats(&l.spot_direction),
            GL_SPOT_EXPONENT => floats(&[l.spot_exponent]),
            GL_SPOT_CUTOFF => floats(&[l.spot_cutoff]),
            GL_CONSTANT_ATTENUATION => floats(&[l.constant_attenuation]),
            GL_LINEAR_ATTENUATION => floats(&[l.linear_attenuation]),
            _ => floats(&[l.quadratic_attenuation]),
        })
    }

    /// glMaterial (spec 2.13.2). Legal between glBegin and glEnd: vertices that follow
    /// are lit with the new material.
    pub fn material(&mut self, face: GLenum, pname: GLenum, p: &[f32]) {
        if !matches!(face, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK) {
            return self.error(GL_INVALID_ENUM);
        }
        let Some(sh) = material_param(pname) else {
            return self.error(GL_INVALID_ENUM);
        };
        if p.len() < sh.count {
            return self.error(GL_INVALID_ENUM);
        }
        if pname == GL_SHININESS && !(0.0..=128.0).contains(&p[0]) {
            return self.error(GL_INVALID_VALUE);
        }
        if self.begin.is_none() {
            self.outside_begin_for(Dirty::NONE);
        }
        let l = &mut self.state.lighting;
        for &f in Lighting::faces(face) {
            // Parameters that track the current colour ignore glMaterial.
            let set = |param| !l.tracked(f, param);
            let (ambient, diffuse) = (set(GL_AMBIENT), set(GL_DIFFUSE));
            let (specular, emission) = (set(GL_SPECULAR), set(GL_EMISSION));
            let m = l.material_mut(f);
            match pname {
                GL_AMBIENT if ambient => m.ambient = color4(p),
                GL_DIFFUSE if diffuse => m.diffuse = color4(p),
                GL_SPECULAR if specular => m.specular = color4(p),
                GL_EMISSION if emission => m.emission = color4(p),
                GL_AMBIENT_AND_DIFFUSE => {
                    if ambient {
                        m.ambient = color4(p);
                    }
                    if diffuse {
                        m.diffuse = color4(p);
                    }
                }
                GL_SHININESS => m.shininess = p[0],
                GL_COLOR_INDEXES => m.color_indexes = [p[0], p[1], p[2]],
                _ => {}
            }
        }
    }

    /// glGetMaterial{fv,iv}: one face, FRONT or BACK.
    pub fn get_material(&mut self, face: GLenum, pname: GLenum) -> Option<Vec<Val>> {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        let f = match face {
            GL_FRONT => 0,
            GL_BACK => 1,
            _ => {
                self.error(GL_INVALID_ENUM);
                return None;
            }
        };
        if pname == GL_AMBIENT_AND_DIFFUSE || material_param(pname).is_none() {
            self.error(GL_INVALID_ENUM);
            return None;
        }
        let m = &self.state.lighting.material()[f];
        Some(match pname {
            GL_AMBIENT => colors(&m.ambient),
            GL_DIFFUSE => colors(&m.diffuse),
            GL_SPECULAR => colors(&m.specular),
            GL_EMISSION => colors(&m.emission),
            GL_SHININESS => floats(&[m.shininess]),
            _ => floats(&m.color_indexes),
        })
    }

    /// glLightModel (spec 2.13.2).
    pub fn light_model(&mut self, pname: GLenum, p: &[f32]) {
        // Inside Begin/End INVALID_OPERATION wins over a bad pname, as in Mesa.
        if !self.outside_begin_for(Dirty::LIGHT) {
            return;
        }
        let Some(sh) = light_model_param(pname) else {
            return self.error(GL_INVALID_ENUM);
        };
        if p.len() < sh.count {
            return self.error(GL_INVALID_ENUM);
        }
        if pname == GL_LIGHT_MODEL_COLOR_CONTROL {
            let mode = p[0] as GLenum;
            if p[0] != mode as f32 || !matches!(mode, GL_SINGLE_COLOR | GL_SEPARATE_SPECULAR_COLOR)
            {
                return self.error(GL_INVALID_ENUM);
            }
        }
        let l = &mut self.state.lighting;
        match pname {
            GL_LIGHT_MODEL_AMBIENT => l.model_ambient = color4(p),
            GL_LIGHT_MODEL_LOCAL_VIEWER => l.local_viewer = p[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => l.two_side = p[0] != 0.0,
            _ => l.color_control = p[0] as GLenum,
        }
    }

    /// glColorMaterial (spec 2.13.3).
    pub fn color_material(&mut self, face: GLenum, mode: GLenum) {
        if !matches!(face, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK)
            || !matches!(
                mode,
                GL_EMISSION | GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE
            )
        {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin_for(Dirty::LIGHT) {
            return;
        }
        let l = &mut self.state.lighting;
        l.color_material_face = face;
        l.color_material_param = mode;
        l.track_color(self.state.current.color);
    }

    /// glEnable/glDisable of GL_COLOR_MATERIAL: enabling it makes the material take
    /// the current colour at once.
    pub(crate) fn enable_color_material(&mut self, on: bool) {
        let l = &mut self.state.lighting;
        l.color_material = on;
        l.track_color(self.state.current.color);
    }

    /// glColor: the current colour, which the material tracks under GL_COLOR_MATERIAL.
    pub fn set_color(&mut self, c: [f32; 4]) {
        self.state.current.color = c;
        self.state.lighting.track_color(c);
    }

    /// glSecondaryColor3: alpha stays 1 (table 6.5 keeps four components).
    pub fn set_secondary_color(&mut self, c: [f32; 3]) {
        self.state.current.secondary_color = [c[0], c[1], c[2], 1.0];
    }

    pub fn set_fog_coord(&mut self, f: f32) {
        self.state.current.fog_coord = f;
    }

    pub fn set_index(&mut self, i: f32) {
        self.state.current.index = i;
    }

    /// glFog (spec 3.10).
    pub fn fog(&mut self, pname: GLenum, p: &[f32]) {
        let Some(sh) = fog_param(pname) else {
            return self.error(GL_INVALID_ENUM);
        };
        if p.len() < sh.count {
            return self.error(GL_INVALID_ENUM);
        }
        let v = p[0];
        let e = v as GLenum;
        match pname {
            GL_FOG_MODE if v != e as f32 || !matches!(e, GL_LINEAR | GL_EXP | GL_EXP2) => {
                return self.error(GL_INVALID_ENUM);
            }
            GL_FOG_COORD_SRC if v != e as f32 || !matches!(e, GL_FOG_COORD | GL_FRAGMENT_DEPTH) => {
                return self.error(GL_INVALID_ENUM);
            }
            GL_FOG_DENSITY if v.is_nan() || v < 0.0 => return self.error(GL_INVALID_VALUE),
            _ => {}
        }
        if !self.outside_begin_for(Dirty::FOG) {
            return;
        }
        let f = &mut self.state.fog;
        match pname {
            GL_FOG_MODE => f.mode = e,
            GL_FOG_COORD_SRC => f.coord_src = e,
            GL_FOG_DENSITY => f.density = v,
            GL_FOG_START => f.start = v,
            GL_FOG_END => f.end = v,
            GL_FOG_INDEX => f.index = v,
            _ => f.color = color4(p).map(|c| c.clamp(0.0, 1.0)),
        }
    }

    /// glClipPlane (spec 2.12): the plane is kept in eye coordinates, p · M⁻¹.
    pub fn clip_plane(&mut self, plane: GLenum, eq: [f64; 4]) {
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if i >= MAX_CLIP_PLANES {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin_for(Dirty::TRANSFORM) {
            return;
        }
        let inv = self.state.modelview().as_dmat4().inverse();
        let p: DVec4 = DMat4::transpose(&inv) * DVec4::from_array(eq);
        self.state.transform.clip.planes[i] = p.to_array();
    }

    pub fn get_clip_plane(&mut self, plane: GLenum) -> Option<[f64; 4]> {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if i >= MAX_CLIP_PLANES {
            self.error(GL_INVALID_ENUM);
            return None;
        }
        Some(self.state.transform.clip.planes[i])
    }

    /// The capabilities of this room, for glEnable/glDisable; false when `cap` is not one.
    pub(crate) fn enable_lighting_cap(&mut self, cap: GLenum, on: bool) -> bool {
        let s = &mut self.state;
        match cap {
            GL_LIGHTING => s.lighting.enabled = on,
            GL_COLOR_MATERIAL => self.enable_color_material(on),
            GL_FOG => s.fog.enabled = on,
            GL_COLOR_SUM => s.fog.color_sum = on,
            c if light_index(c).is_some() => {
                s.lighting.lights[(c - GL_LIGHT0) as usize].enabled = on
            }
            c if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + MAX_CLIP_PLANES as u32).contains(&c) => {
                s.transform.clip.enabled[(c - GL_CLIP_PLANE0) as usize] = on
            }
            _ => return false,
        }
        true
    }

    /// glIsEnabled of this room's capabilities.
    pub(crate) fn lighting_cap(&self, cap: GLenum) -> Option<bool> {
        let s = &self.state;
        Some(match cap {
            GL_LIGHTING => s.lighting.enabled,
            GL_COLOR_MATERIAL => s.lighting.color_material,
            GL_FOG => s.fog.enabled,
            GL_COLOR_SUM => s.fog.color_sum,
            c if light_index(c).is_some() => s.lighting.lights[(c - GL_LIGHT0) as usize].enabled,
            c if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + MAX_CLIP_PLANES as u32).contains(&c) => {
                s.transform.clip.enabled[(c - GL_CLIP_PLANE0) as usize]
            }
            _ => return None,
        })
    }

    /// The colour-sum and fog stages a draw runs (spec 3.9: lighting always sums, but
    /// its secondary colour is zero unless the specular colour is separate).
    pub(crate) fn sum_fog(&self) -> Option<ColorSumFog> {
        let (l, f) = (&self.state.lighting, &self.state.fog);
        let color_sum = if l.enabled {
            l.color_control == GL_SEPARATE_SPECULAR_COLOR
        } else {
            f.color_sum
        };
        let fog = f
            .enabled
            .then(|| FogStage::new(f.mode, f.density, f.start, f.end, f.color));
        (color_sum || fog.is_some()).then_some(ColorSumFog { color_sum, fog })
    }

    /// glGet of the lighting, fog and current-value state of this room (tables 6.5,
    /// 6.9, 6.11, 6.14 and the implementation limits).
    pub(crate) fn get_lighting(&self, pname: GLenum) -> Option<Vec<Val>> {
        use Val::*;
        let s = &self.state;
        let (l, f) = (&s.lighting, &s.fog);
        let one = |v: Val| Some(vec![v]);
        match pname {
            GL_CURRENT_SECONDARY_COLOR => Some(colors(&s.current.secondary_color)),
            GL_CURRENT_FOG_COORD => one(F(s.current.fog_coord as f64)),
            GL_CURRENT_INDEX => one(F(s.current.index as f64)),
            GL_LIGHT_MODEL_AMBIENT => Some(colors(&l.model_ambient)),
            GL_LIGHT_MODEL_LOCAL_VIEWER => one(B(l.local_viewer)),
            GL_LIGHT_MODEL_TWO_SIDE => one(B(l.two_side)),
            GL_LIGHT_MODEL_COLOR_CONTROL => one(E(l.color_control)),
            GL_COLOR_MATERIAL_FACE => one(E(l.color_material_face)),
            GL_COLOR_MATERIAL_PARAMETER => one(E(l.color_material_param)),
            GL_MAX_LIGHTS => one(I(MAX_LIGHTS as i64)),
            GL_MAX_CLIP_PLANES => one(I(MAX_CLIP_PLANES as i64)),
            GL_FOG_MODE => one(E(f.mode)),
            GL_FOG_DENSITY => one(F(f.density as f64)),
            GL_FOG_START => one(F(f.start as f64)),
            GL_FOG_END => one(F(f.end as f64)),
            GL_FOG_INDEX => one(F(f.index as f64)),
            GL_FOG_COLOR => Some(colors(&f.color)),
            GL_FOG_COORD_SRC => one(E(f.coord_src)),
            _ => None,
        }
    }
}
