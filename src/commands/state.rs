//! Enables and the simple state-setting commands of chapters 2–4.

use crate::context::Context;
use crate::gl::*;
use crate::state::MAX_VIEWPORT;
use crate::state::dirty::Dirty;

fn is_compare_func(f: GLenum) -> bool {
    (GL_NEVER..=GL_ALWAYS).contains(&f)
}

fn is_blend_src(f: GLenum) -> bool {
    matches!(
        f,
        GL_ZERO
            | GL_ONE
            | GL_SRC_COLOR
            | GL_ONE_MINUS_SRC_COLOR
            | GL_DST_COLOR
            | GL_ONE_MINUS_DST_COLOR
            | GL_SRC_ALPHA
            | GL_ONE_MINUS_SRC_ALPHA
            | GL_DST_ALPHA
            | GL_ONE_MINUS_DST_ALPHA
            | GL_SRC_ALPHA_SATURATE
            | GL_CONSTANT_COLOR
            | GL_ONE_MINUS_CONSTANT_COLOR
            | GL_CONSTANT_ALPHA
            | GL_ONE_MINUS_CONSTANT_ALPHA
    )
}

fn is_blend_dst(f: GLenum) -> bool {
    // GL 1.4 allows SRC_COLOR/ONE_MINUS_SRC_COLOR as destination factors; SRC_ALPHA_SATURATE is source-only.
    is_blend_src(f) && f != GL_SRC_ALPHA_SATURATE
}

fn is_stencil_op(op: GLenum) -> bool {
    matches!(
        op,
        GL_KEEP
            | GL_ZERO
            | GL_REPLACE
            | GL_INCR
            | GL_DECR
            | GL_INVERT
            | GL_INCR_WRAP
            | GL_DECR_WRAP
    )
}

impl Context {
    /// glEnable / glDisable (spec 2.8 and the sections of each capability).
    pub fn enable(&mut self, cap: GLenum, on: bool) {
        if !self.outside_begin_for(cap_group(cap)) || self.enable_lighting_cap(cap, on) {
            return;
        }
        if let Some(flag) = crate::commands::primitive::cap_flag(&mut self.state, cap) {
            *flag = on;
            return;
        }
        let s = &mut self.state;
        let unit = s.texture.active_unit;
        match cap {
            GL_ALPHA_TEST => s.color.alpha_test = on,
            GL_BLEND => s.color.blend = on,
            GL_COLOR_LOGIC_OP => s.color.logic_op_enabled = on,
            GL_DITHER => s.color.dither = on,
            GL_CULL_FACE => s.polygon.cull_face_enabled = on,
            GL_DEPTH_TEST => s.depth.test = on,
            GL_STENCIL_TEST => s.stencil.test = on,
            GL_SCISSOR_TEST => s.scissor.enabled = on,
            GL_NORMALIZE => s.transform.normalize = on,
            GL_RESCALE_NORMAL => s.transform.rescale_normal = on,
            GL_TEXTURE_1D => s.texture.units[unit].enabled_1d = on,
            GL_TEXTURE_2D => s.texture.units[unit].enabled_2d = on,
            GL_TEXTURE_3D => s.texture.units[unit].enabled_3d = on,
            GL_TEXTURE_GEN_S..=GL_TEXTURE_GEN_Q => {
                s.texture.units[unit].gen_enabled[(cap - GL_TEXTURE_GEN_S) as usize] = on
            }
            GL_TEXTURE_CUBE_MAP => s.texture.units[unit].enabled_cube = on,
            GL_TEXTURE_RECTANGLE_ARB => s.texture.units[unit].enabled_rect = on,
            GL_MULTISAMPLE => s.multisample.enabled = on,
            GL_SAMPLE_ALPHA_TO_COVERAGE => s.multisample.alpha_to_coverage = on,
            GL_SAMPLE_ALPHA_TO_ONE => s.multisample.alpha_to_one = on,
            GL_SAMPLE_COVERAGE => s.multisample.sample_coverage = on,
            GL_INDEX_LOGIC_OP => s.index.logic_op = on,
            c if s.eval.is_enabled(c).is_some() => s.eval.set(c, on),
            // The client arrays are not server capabilities in the spec (INVALID_ENUM),
            // but Mesa's compatibility contexts take glEnable(GL_VERTEX_ARRAY) as
            // glEnableClientState, and programs (piglit's among them) rely on it.
            c if self.client_array_enabled(c).is_some() => {
                if let Some(p) = self.client.arrays.by_cap(c) {
                    p.enabled = on;
                }
            }
            _ => self.error(GL_INVALID_ENUM),
        }
    }

    /// glIsEnabled; None (with the error recorded) for an unknown capability.
    pub fn is_enabled(&mut self, cap: GLenum) -> Option<bool> {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        let v = self.enabled(cap);
        if v.is_none() {
            self.error(GL_INVALID_ENUM);
        }
        v
    }

    /// The flag of capability `cap`; None when `cap` is not one.
    pub fn enabled(&self, cap: GLenum) -> Option<bool> {
        if let Some(on) = self.lighting_cap(cap) {
            return Some(on);
        }
        let s = &self.state;
        if let Some(on) = crate::commands::primitive::cap_value(s, cap) {
            return Some(on);
        }
        let u = &s.texture.units[s.texture.active_unit];
        Some(match cap {
            GL_ALPHA_TEST => s.color.alpha_test,
            GL_BLEND => s.color.blend,
            GL_COLOR_LOGIC_OP => s.color.logic_op_enabled,
            GL_DITHER => s.color.dither,
            GL_CULL_FACE => s.polygon.cull_face_enabled,
            GL_DEPTH_TEST => s.depth.test,
            GL_STENCIL_TEST => s.stencil.test,
            GL_SCISSOR_TEST => s.scissor.enabled,
            GL_NORMALIZE => s.transform.normalize,
            GL_RESCALE_NORMAL => s.transform.rescale_normal,
            GL_TEXTURE_1D => u.enabled_1d,
            GL_TEXTURE_2D => u.enabled_2d,
            GL_TEXTURE_3D => u.enabled_3d,
            GL_TEXTURE_GEN_S..=GL_TEXTURE_GEN_Q => u.gen_enabled[(cap - GL_TEXTURE_GEN_S) as usize],
            GL_TEXTURE_CUBE_MAP => u.enabled_cube,
            GL_TEXTURE_RECTANGLE_ARB => u.enabled_rect,
            GL_MULTISAMPLE => s.multisample.enabled,
            GL_SAMPLE_ALPHA_TO_COVERAGE => s.multisample.alpha_to_coverage,
            GL_SAMPLE_ALPHA_TO_ONE => s.multisample.alpha_to_one,
            GL_SAMPLE_COVERAGE => s.multisample.sample_coverage,
            GL_INDEX_LOGIC_OP => s.index.logic_op,
            c if s.eval.is_enabled(c).is_some() => s.eval.is_enabled(c) == Some(true),
            _ => return self.client_array_enabled(cap),
        })
    }

    pub fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if w < 0 || h < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if self.outside_begin_for(Dirty::VIEWPORT) {
            let v = &mut self.state.viewport;
            // Silently clamped to the implementation's maximum (spec 2.11.1).
            v.x = x;
            v.y = y;
            v.width = w.min(MAX_VIEWPORT);
            v.height = h.min(MAX_VIEWPORT);
        }
    }

    pub fn depth_range(&mut self, near: f64, far: f64) {
        if self.outside_begin_for(Dirty::VIEWPORT) {
            let v = &mut self.state.viewport;
            v.near = near.clamp(0.0, 1.0);
            v.far = far.clamp(0.0, 1.0);
        }
    }

    pub fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if w < 0 || h < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if self.outside_begin_for(Dirty::SCISSOR) {
            let s = &mut self.state.scissor;
            (s.x, s.y, s.width, s.height) = (x, y, w, h);
        }
    }

    pub fn clear_color(&mut self, c: [f32; 4]) {
        if self.outside_begin_for(Dirty::NONE) {
            self.state.color.clear_color = c.map(|v| v.clamp(0.0, 1.0));
        }
    }

    pub fn clear_depth(&mut self, d: f64) {
        if self.outside_begin_for(Dirty::NONE) {
            self.state.depth.clear = d.clamp(0.0, 1.0);
        }
    }

    /// glSampleCoverage (spec 3.2.1): the value is clamped to [0, 1].
    pub fn sample_coverage(&mut self, value: f32, invert: bool) {
        if self.outside_begin_for(Dirty::MULTISAMPLE) {
            let m = &mut self.state.multisample;
            m.coverage_value = value.clamp(0.0, 1.0);
            m.coverage_invert = invert;
        }
    }

    /// glClearIndex and glIndexMask: kept for queries; an RGBA context has no index buffer.
    pub fn clear_index(&mut self, c: f32) {
        if self.outside_begin_for(Dirty::NONE) {
            self.state.index.clear = c;
        }
    }

    pub fn index_mask(&mut self, mask: u32) {
        if self.outside_begin_for(Dirty::NONE) {
            self.state.index.write_mask = mask;
        }
    }

    pub fn clear_stencil(&mut self, s: i32) {
        if self.outside_begin_for(Dirty::NONE) {
            self.state.stencil.clear = s;
        }
    }

    pub fn shade_model(&mut self, mode: GLenum) {
        if mode != GL_FLAT && mode != GL_SMOOTH {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::LIGHT) {
            self.state.lighting.shade_model = mode;
        }
    }

    pub fn cull_face(&mut self, mode: GLenum) {
        if !matches!(mode, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK) {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::POLYGON) {
            self.state.polygon.cull_face = mode;
        }
    }

    pub fn front_face(&mut self, mode: GLenum) {
        if mode != GL_CW && mode != GL_CCW {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::POLYGON) {
            self.state.polygon.front_face = mode;
        }
    }

    pub fn depth_func(&mut self, func: GLenum) {
        if !is_compare_func(func) {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::DEPTH) {
            self.state.depth.func = func;
        }
    }

    pub fn depth_mask(&mut self, on: bool) {
        if self.outside_begin_for(Dirty::DEPTH) {
            self.state.depth.mask = on;
        }
    }

    pub fn color_mask(&mut self, m: [bool; 4]) {
        if self.outside_begin_for(Dirty::COLOR) {
            self.state.color.color_mask = m;
        }
    }

    pub fn blend_func_separate(
        &mut self,
        src_rgb: GLenum,
        dst_rgb: GLenum,
        src_a: GLenum,
        dst_a: GLenum,
    ) {
        if !(is_blend_src(src_rgb)
            && is_blend_dst(dst_rgb)
            && is_blend_src(src_a)
            && is_blend_dst(dst_a))
        {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::COLOR) {
            let c = &mut self.state.color;
            (
                c.blend_src_rgb,
                c.blend_dst_rgb,
                c.blend_src_alpha,
                c.blend_dst_alpha,
            ) = (src_rgb, dst_rgb, src_a, dst_a);
        }
    }

    pub fn blend_equation(&mut self, mode: GLenum) {
        self.blend_equation_separate(mode, mode)
    }

    /// glBlendEquationSeparateEXT: the RGB and alpha equations apart (EXT_blend_equation_
    /// separate; an unknown mode of either is INVALID_ENUM and sets neither).
    pub fn blend_equation_separate(&mut self, rgb: GLenum, alpha: GLenum) {
        let known = |m| {
            matches!(
                m,
                GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX
            )
        };
        if !known(rgb) || !known(alpha) {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::COLOR) {
            self.state.color.blend_equation_rgb = rgb;
            self.state.color.blend_equation_alpha = alpha;
        }
    }

    pub fn blend_color(&mut self, c: [f32; 4]) {
        if self.outside_begin_for(Dirty::COLOR) {
            self.state.color.blend_color = c.map(|v| v.clamp(0.0, 1.0));
        }
    }

    pub fn alpha_func(&mut self, func: GLenum, reference: f32) {
        if !is_compare_func(func) {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::COLOR) {
            self.state.color.alpha_func = func;
            self.state.color.alpha_ref = reference.clamp(0.0, 1.0);
        }
    }

    pub fn logic_op(&mut self, op: GLenum) {
        if !(GL_CLEAR..=GL_SET).contains(&op) {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::COLOR) {
            self.state.color.logic_op = op;
        }
    }

    pub fn stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) {
        if !is_compare_func(func) {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::STENCIL) {
            let s = &mut self.state.stencil;
            let max = (1i32 << self.fb.stencil_bits.min(30)) - 1;
            (s.func, s.reference, s.value_mask) = (func, reference.clamp(0, max.max(0)), mask);
        }
    }

    pub fn stencil_op(&mut self, fail: GLenum, zfail: GLenum, zpass: GLenum) {
        if !(is_stencil_op(fail) && is_stencil_op(zfail) && is_stencil_op(zpass)) {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::STENCIL) {
            let s = &mut self.state.stencil;
            (s.fail, s.zfail, s.zpass) = (fail, zfail, zpass);
        }
    }

    pub fn stencil_mask(&mut self, mask: u32) {
        if self.outside_begin_for(Dirty::STENCIL) {
            self.state.stencil.write_mask = mask;
        }
    }

    pub fn hint(&mut self, target: GLenum, mode: GLenum) {
        if !matches!(mode, GL_FASTEST | GL_NICEST | GL_DONT_CARE) {
            return self.error(GL_INVALID_ENUM);
        }
        let h = &mut self.state.hints;
        let slot = match target {
            GL_PERSPECTIVE_CORRECTION_HINT => &mut h.perspective_correction,
            GL_POINT_SMOOTH_HINT => &mut h.point_smooth,
            GL_LINE_SMOOTH_HINT => &mut h.line_smooth,
            GL_POLYGON_SMOOTH_HINT => &mut h.polygon_smooth,
            GL_FOG_HINT => &mut h.fog,
            GL_GENERATE_MIPMAP_HINT => &mut h.generate_mipmap,
            GL_TEXTURE_COMPRESSION_HINT => &mut h.texture_compression,
            _ => return self.error(GL_INVALID_ENUM),
        };
        if self.begin.is_some() {
            return self.error(GL_INVALID_OPERATION);
        }
        *slot = mode;
    }
}

/// The state group a capability belongs to, for the snapshots it invalidates.
fn cap_group(cap: GLenum) -> Dirty {
    let lights = GL_LIGHT0..GL_LIGHT0 + crate::state::lighting::MAX_LIGHTS as u32;
    let planes = GL_CLIP_PLANE0..GL_CLIP_PLANE0 + crate::state::lighting::MAX_CLIP_PLANES as u32;
    match cap {
        GL_LIGHTING | GL_COLOR_MATERIAL => Dirty::LIGHT,
        c if lights.contains(&c) => Dirty::LIGHT,
        c if planes.contains(&c) => Dirty::TRANSFORM,
        GL_NORMALIZE | GL_RESCALE_NORMAL => Dirty::TRANSFORM,
        GL_FOG | GL_COLOR_SUM => Dirty::FOG,
        GL_ALPHA_TEST | GL_BLEND | GL_COLOR_LOGIC_OP | GL_DITHER | GL_INDEX_LOGIC_OP => {
            Dirty::COLOR
        }
        GL_CULL_FACE
        | GL_POLYGON_SMOOTH
        | GL_POLYGON_STIPPLE
        | GL_POLYGON_OFFSET_POINT
        | GL_POLYGON_OFFSET_LINE
        | GL_POLYGON_OFFSET_FILL => Dirty::POLYGON,
        GL_POINT_SMOOTH | GL_POINT_SPRITE_ARB => Dirty::POINT,
        GL_LINE_SMOOTH | GL_LINE_STIPPLE => Dirty::LINE,
        GL_DEPTH_TEST => Dirty::DEPTH,
        GL_STENCIL_TEST => Dirty::STENCIL,
        GL_SCISSOR_TEST => Dirty::SCISSOR,
        GL_TEXTURE_1D
        | GL_TEXTURE_2D
        | GL_TEXTURE_3D
        | GL_TEXTURE_CUBE_MAP
        | GL_TEXTURE_RECTANGLE_ARB => Dirty::TEXTURE,
        GL_TEXTURE_GEN_S..=GL_TEXTURE_GEN_Q => Dirty::TEXGEN,
        GL_MULTISAMPLE
        | GL_SAMPLE_ALPHA_TO_COVERAGE
        | GL_SAMPLE_ALPHA_TO_ONE
        | GL_SAMPLE_COVERAGE => Dirty::MULTISAMPLE,
        // Evaluators, client arrays, and bad enums (which change nothing, but are
        // rare).
        _ => Dirty::ALL,
    }
}
