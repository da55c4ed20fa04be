//! The OpenGL ES 1.1 (common profile) entry points GL 1.5 lacks that follow from GL 1.5
//! commands by a conversion of scalar arguments alone: the fixed-point `x` forms
//! (`glAlphaFuncx` → `glAlphaFunc`, 16.16 to float), the single-precision `f` forms of
//! double commands (`glOrthof` → `glOrtho`), and the `OES`-suffixed names of
//! GL_OES_fixed_point, GL_OES_single_precision and GL_OES_point_size_array for every ES
//! command softgl has. The list comes from the registry (`<feature api="gles1">` and
//! those extensions' `gles1` requirements). Commands with pointers (`glFogxv`,
//! `glGetFixedv`, `glLoadMatrixx`, …) are written by hand in `src/ffi/fixed.rs`, which
//! this generator skips. A fixed-point `param` after a `pname` goes through
//! `fixed::param_value`, since enum-valued parameters (`GL_TEXTURE_ENV_MODE`,
//! `GL_FOG_MODE`, …) are passed as the enum itself, not as 16.16. The output is
//! `src/ffi/es1.rs`, committed, so a build without the registry still has it.

use std::collections::BTreeSet;

use super::registry::Registry;
use super::stubs::rust_type;

/// The registry blocks (api gles1) whose commands softgl exports as ES entry points.
pub const ES1_BLOCKS: &[&str] = &[
    "GL_VERSION_ES_CM_1_0",
    "GL_OES_fixed_point",
    "GL_OES_single_precision",
    "GL_OES_point_size_array",
];

fn param_name(n: &str) -> String {
    match n {
        "type" | "ref" | "in" | "fn" | "box" | "match" | "mod" | "use" | "loop" => {
            format!("{n}_")
        }
        _ => n.to_string(),
    }
}

fn is_fixed(c_ty: &str) -> bool {
    matches!(c_ty.trim(), "GLfixed" | "GLclampx")
}

fn is_double(rust_ty: &str) -> bool {
    matches!(rust_ty, "GLdouble" | "GLclampd")
}

/// A conversion wrapper for `name`, calling `target`; None when the signatures do not
/// correspond argument by argument through scalar conversions.
fn conversion(reg: &Registry, name: &str, target: &str) -> Option<(String, String)> {
    let cmd = reg.commands.get(name)?;
    let tcmd = reg.commands.get(target)?;
    if cmd.params.len() != tcmd.params.len() || cmd.ret.trim() != "void" {
        return None;
    }
    if tcmd.ret.trim() != "void" {
        return None;
    }
    let mut params = Vec::new();
    let mut args = Vec::new();
    let mut tparams = Vec::new();
    let mut after_pname = false;
    for ((ty, n), (tty, tn)) in cmd.params.iter().zip(&tcmd.params) {
        let rt = rust_type(ty)?;
        let trt = rust_type(tty)?;
        if rt.starts_with('*') || trt.starts_with('*') {
            return None;
        }
        let n = param_name(n);
        tparams.push(format!("{}: {trt}", param_name(tn)));
        let arg = if is_fixed(ty) {
            if !matches!(
                trt.as_str(),
                "GLfloat" | "GLclampf" | "GLdouble" | "GLclampd"
            ) {
                return None;
            }
            let value = if after_pname && n == "param" {
                format!("super::fixed::param_value(pname, {n})")
            } else {
                format!("super::fixed::fixed_to_f64({n})")
            };
            if is_double(&trt) {
                value
            } else {
                format!("{value} as GLfloat")
            }
        } else if matches!(rt.as_str(), "GLfloat" | "GLclampf") && is_double(&trt) {
            format!("{n} as GLdouble")
        } else if rt == trt || (rt == "GLclampf" && trt == "GLfloat") {
            n.clone()
        } else {
            return None;
        };
        after_pname |= n == "pname";
        params.push(format!("{n}: {rt}"));
        args.push(arg);
    }
    let wrapper = format!(
        "#[unsafe(no_mangle)]\npub unsafe extern \"C\" fn {name}({}) {{\n    \
         // SAFETY: scalar arguments only; {target} has the GL contract.\n    \
         unsafe {{ {target}({}) }}\n}}\n",
        params.join(", "),
        args.join(", ")
    );
    Some((
        wrapper,
        format!("    fn {target}({});\n", tparams.join(", ")),
    ))
}

/// `src/ffi/es1.rs` for the commands `defined` (by hand in src/ffi) names.
pub fn es1_rs(reg: &Registry, defined: &BTreeSet<String>) -> String {
    let core: BTreeSet<&str> = reg
        .core_features()
        .flat_map(|b| b.commands.iter().map(String::as_str))
        .collect();
    let names: BTreeSet<&str> = reg
        .es1_blocks
        .iter()
        .filter(|b| ES1_BLOCKS.contains(&b.name.as_str()))
        .flat_map(|b| b.commands.iter().map(String::as_str))
        .collect();
    let mut externs = String::new();
    let mut declared = BTreeSet::new();
    let mut wrappers = String::new();
    let mut generated = BTreeSet::new();
    // The conversions first: x forms onto the f (or unsuffixed) GL command, f forms of
    // double commands onto the double one.
    for &name in &names {
        if defined.contains(name) || name.ends_with("OES") {
            continue;
        }
        let base = &name[..name.len() - 1];
        let targets: Vec<String> = match name.as_bytes().last() {
            Some(b'x') => vec![format!("{base}f"), base.to_string()],
            Some(b'f') => vec![base.to_string()],
            _ => continue,
        };
        for t in targets {
            if !core.contains(t.as_str()) || !defined.contains(&t) {
                continue;
            }
            if let Some((w, e)) = conversion(reg, name, &t) {
                wrappers.push_str(&w);
                if declared.insert(t) {
                    externs.push_str(&e);
                }
                generated.insert(name.to_string());
                break;
            }
        }
    }
    // Then the OES names of every ES command softgl now has.
    for &name in &names {
        let Some(base) = name.strip_suffix("OES") else {
            continue;
        };
        if defined.contains(name) || !(defined.contains(base) || generated.contains(base)) {
            continue;
        }
        let (Some(cmd), Some(bcmd)) = (reg.commands.get(name), reg.commands.get(base)) else {
            continue;
        };
        let types: Option<Vec<String>> = cmd.params.iter().map(|(t, _)| rust_type(t)).collect();
        let btypes: Option<Vec<String>> = bcmd.params.iter().map(|(t, _)| rust_type(t)).collect();
        let (Some(types), Some(btypes)) = (types, btypes) else {
            continue;
        };
        // GLclampf is GLfloat (glClearDepthfOES takes one, glClearDepthf the other).
        let same = |a: &[String], b: &[String]| {
            let norm = |t: &String| t.replace("GLclampf", "GLfloat");
            a.iter().map(norm).eq(b.iter().map(norm))
        };
        if !same(&types, &btypes) || cmd.ret.trim() != "void" || bcmd.ret.trim() != "void" {
            continue;
        }
        let ns: Vec<String> = cmd.params.iter().map(|(_, n)| param_name(n)).collect();
        let params: Vec<String> = ns
            .iter()
            .zip(&types)
            .map(|(n, t)| format!("{n}: {t}"))
            .collect();
        if !generated.contains(base) && declared.insert(base.to_string()) {
            externs.push_str(&format!("    fn {base}({});\n", params.join(", ")));
        }
        wrappers.push_str(&format!(
            "#[unsafe(no_mangle)]\npub unsafe extern \"C\" fn {name}({}) {{\n    \
             // SAFETY: the same contract as {base}, which this name stands for.\n    \
             unsafe {{ {base}({}) }}\n}}\n",
            params.join(", "),
            ns.join(", ")
        ));
    }
    format!(
        "//! Generated by build.rs from gl.xml (build_support/es1.rs): the OpenGL ES 1.1\n\
         //! entry points that convert scalar arguments for a GL 1.5 command, and the OES\n\
         //! names of ES commands. Do not edit.\n\
         #![allow(clippy::missing_safety_doc, clippy::too_many_arguments, non_snake_case)]\n\n\
         use crate::gl::*;\n\n\
         // softgl's own exports, reached through the C ABI like any caller.\n\
         unsafe extern \"C\" {{\n{externs}}}\n\n{wrappers}"
    )
}
