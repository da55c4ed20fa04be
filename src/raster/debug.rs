//! `SOFTGL_DEBUG=program`: each fragment program the rasterizer builds, printed once to
//! stderr the first time its stage list is seen, so a user can see which path a scene's
//! primitives take (the fused single-texture paths, the span stages of `units.rs`, the
//! fragment operations) without a profiler.

use std::collections::HashSet;
use std::sync::{Mutex, OnceLock};

use super::DrawState;
use super::program::{Program, TexStage};
use crate::gl::*;

/// Whether `SOFTGL_DEBUG` names `program` (a comma-separated list).
pub fn programs_on() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| {
        std::env::var("SOFTGL_DEBUG").is_ok_and(|v| {
            v.split(',')
                .any(|w| w.trim() == "program" || w.trim() == "all")
        })
    })
}

/// Print `p`'s stage list under `state` if it is new.
pub fn note(p: &Program, state: &DrawState, flat: bool, perspective: bool) {
    let text = stages(p, state, flat, perspective);
    static SEEN: OnceLock<Mutex<HashSet<String>>> = OnceLock::new();
    let seen = SEEN.get_or_init(|| Mutex::new(HashSet::new()));
    let new = seen.lock().is_ok_and(|mut s| s.insert(text.clone()));
    if new {
        eprintln!("softgl program: {text}");
    }
}

/// The stages in pipeline order, one `→` apart.
pub fn stages(p: &Program, state: &DrawState, flat: bool, perspective: bool) -> String {
    let mut v: Vec<String> = Vec::new();
    if p.depth {
        v.push("depth z".into());
    }
    if perspective && !p.color_unused {
        v.push("1/w".into());
    }
    v.push(
        if p.color_unused {
            "no colour (every channel masked)"
        } else if flat {
            "flat colour"
        } else {
            "smooth colour"
        }
        .into(),
    );
    let units = &state.texturing.units;
    let unit_list = || {
        units
            .iter()
            .map(|u| {
                let env = if u.env_mode == GL_COMBINE {
                    let c = &u.combine;
                    format!("COMBINE {}/{}", name(c.rgb), name(c.alpha))
                } else {
                    name(u.env_mode)
                };
                let sw = if u.swizzle.is_some() { " swizzled" } else { "" };
                format!("unit {}: {} {env}{sw}", u.unit, u.sampler.describe(name))
            })
            .collect::<Vec<_>>()
            .join("; ")
    };
    match p.tex {
        TexStage::None => {}
        TexStage::Single { .. } => v.push(format!("texture, one λ [{}]", unit_list())),
        TexStage::PerFragment => v.push(format!("texture, λ per fragment [{}]", unit_list())),
        TexStage::General { lambdas } => v.push(format!(
            "texture span stages, {} [{}]",
            if lambdas.is_some() {
                "one λ a unit"
            } else {
                "λ per fragment"
            },
            unit_list()
        )),
    }
    if let Some(sf) = state.sum_fog.as_ref().filter(|_| !p.color_unused) {
        if sf.color_sum {
            v.push("colour sum".into());
        }
        if let Some(f) = &sf.fog {
            v.push(format!("fog {}", name(f.mode)));
        }
    }
    let ops = &state.ops;
    if state.multisample.is_some() {
        v.push("multisample ops".into());
    }
    if let Some((func, r)) = ops.alpha_test {
        v.push(format!("alpha {} {r}", name(func)));
    }
    if let Some(s) = &ops.stencil {
        v.push(format!("stencil {}", name(s.func)));
    }
    if let Some(f) = ops.depth_func {
        let w = if ops.depth_write { " write" } else { "" };
        v.push(format!("depth test {}{w}", name(f)));
    }
    if let Some(b) = &ops.blend {
        v.push(format!(
            "blend {} {} {}",
            name(b.eq_rgb),
            name(b.src_rgb),
            name(b.dst_rgb)
        ));
    }
    if let Some(l) = ops.logic_op {
        v.push(format!("logic op {l:#06x}"));
    }
    if ops.color_mask != [true; 4] {
        v.push(format!("colour mask {:?}", ops.color_mask));
    }
    if p.plain_ops {
        v.push("(plain write)".into());
    }
    v.join(" → ")
}

/// The names of the enums a program shows.
fn name(e: GLenum) -> String {
    let s = match e {
        GL_NEVER => "NEVER",
        GL_LESS => "LESS",
        GL_EQUAL => "EQUAL",
        GL_LEQUAL => "LEQUAL",
        GL_GREATER => "GREATER",
        GL_NOTEQUAL => "NOTEQUAL",
        GL_GEQUAL => "GEQUAL",
        GL_ALWAYS => "ALWAYS",
        GL_NEAREST => "NEAREST",
        GL_LINEAR => "LINEAR",
        GL_NEAREST_MIPMAP_NEAREST => "NEAREST_MIPMAP_NEAREST",
        GL_LINEAR_MIPMAP_NEAREST => "LINEAR_MIPMAP_NEAREST",
        GL_NEAREST_MIPMAP_LINEAR => "NEAREST_MIPMAP_LINEAR",
        GL_LINEAR_MIPMAP_LINEAR => "LINEAR_MIPMAP_LINEAR",
        GL_REPEAT => "REPEAT",
        GL_CLAMP => "CLAMP",
        GL_CLAMP_TO_EDGE => "CLAMP_TO_EDGE",
        GL_CLAMP_TO_BORDER => "CLAMP_TO_BORDER",
        GL_MIRRORED_REPEAT => "MIRRORED_REPEAT",
        GL_REPLACE => "REPLACE",
        GL_MODULATE => "MODULATE",
        GL_DECAL => "DECAL",
        GL_BLEND => "BLEND",
        GL_ADD => "ADD",
        GL_ADD_SIGNED => "ADD_SIGNED",
        GL_INTERPOLATE => "INTERPOLATE",
        GL_SUBTRACT => "SUBTRACT",
        GL_DOT3_RGB => "DOT3_RGB",
        GL_DOT3_RGBA => "DOT3_RGBA",
        GL_EXP => "EXP",
        GL_EXP2 => "EXP2",
        GL_FUNC_ADD => "FUNC_ADD",
        GL_FUNC_SUBTRACT => "FUNC_SUBTRACT",
        GL_FUNC_REVERSE_SUBTRACT => "FUNC_REVERSE_SUBTRACT",
        GL_MIN => "MIN",
        GL_MAX => "MAX",
        GL_ZERO => "ZERO",
        GL_ONE => "ONE",
        GL_SRC_COLOR => "SRC_COLOR",
        GL_ONE_MINUS_SRC_COLOR => "ONE_MINUS_SRC_COLOR",
        GL_SRC_ALPHA => "SRC_ALPHA",
        GL_ONE_MINUS_SRC_ALPHA => "ONE_MINUS_SRC_ALPHA",
        GL_DST_ALPHA => "DST_ALPHA",
        GL_ONE_MINUS_DST_ALPHA => "ONE_MINUS_DST_ALPHA",
        GL_DST_COLOR => "DST_COLOR",
        GL_ONE_MINUS_DST_COLOR => "ONE_MINUS_DST_COLOR",
        GL_SRC_ALPHA_SATURATE => "SRC_ALPHA_SATURATE",
        GL_CONSTANT_COLOR => "CONSTANT_COLOR",
        GL_ONE_MINUS_CONSTANT_COLOR => "ONE_MINUS_CONSTANT_COLOR",
        GL_CONSTANT_ALPHA => "CONSTANT_ALPHA",
        GL_ONE_MINUS_CONSTANT_ALPHA => "ONE_MINUS_CONSTANT_ALPHA",
        _ => return format!("{e:#06x}"),
    };
    s.into()
}
