//! Stubs for every `gl*` command of the registry that softgl does not implement: every
//! version and extension of gl.xml, as the system's libGL exports them. Programs built
//! against Mesa reference later names (GL 2.0's glCreateShader, glUniform4fv, …) that
//! they call only where the context offers them; with `-z now` or at the first call the
//! loader must find each one. A stub records GL_INVALID_OPERATION on the current context
//! (nothing without one), reads none of its arguments and returns the null value of its
//! type (0, NULL, GL_FALSE). The output is `src/ffi/stubs.rs`, committed, so a build
//! without the registry still has it.
//!
//! The generator is a pure function of the registry and the set of names softgl already
//! exports, so it can move out of build.rs unchanged.

use std::collections::BTreeSet;

use super::registry::Registry;

/// The Rust spelling of a registry base type (without pointers), as its C ABI has it on
/// LP64 Linux; None for a type this table does not know (the generator then fails, so a
/// new registry type is noticed instead of mistyped).
fn base_type(c: &str) -> Option<&'static str> {
    Some(match c {
        "void" | "GLvoid" => "GLvoid",
        "GLenum" => "GLenum",
        "GLboolean" => "GLboolean",
        "GLbitfield" => "GLbitfield",
        "GLbyte" => "GLbyte",
        "GLshort" => "GLshort",
        "GLint" => "GLint",
        "GLubyte" => "GLubyte",
        "GLushort" => "GLushort",
        "GLuint" => "GLuint",
        "GLsizei" => "GLsizei",
        "GLfloat" => "GLfloat",
        "GLclampf" => "GLclampf",
        "GLdouble" => "GLdouble",
        "GLclampd" => "GLclampd",
        "GLchar" | "GLcharARB" => "GLchar",
        "GLintptr" | "GLintptrARB" | "GLvdpauSurfaceNV" => "GLintptr",
        "GLsizeiptr" | "GLsizeiptrARB" => "GLsizeiptr",
        "GLint64" | "GLint64EXT" => "i64",
        "GLuint64" | "GLuint64EXT" => "u64",
        // unsigned int on every platform but Apple's.
        "GLhandleARB" => "GLuint",
        "GLfixed" | "GLclampx" => "i32",
        "GLhalfNV" | "GLhalf" => "u16",
        // Opaque pointers and callbacks: one pointer wide.
        "GLsync"
        | "GLeglImageOES"
        | "GLeglClientBufferEXT"
        | "GLDEBUGPROC"
        | "GLDEBUGPROCARB"
        | "GLDEBUGPROCKHR"
        | "GLDEBUGPROCAMD"
        | "GLVULKANPROCNV" => "*mut GLvoid",
        "struct _cl_context" | "struct _cl_event" => "GLvoid",
        _ => return None,
    })
}

/// `const GLfloat *` → `*const GLfloat`, `GLsync` → `*mut GLvoid`.
pub fn rust_type(c: &str) -> Option<String> {
    let mut ptrs = Vec::new();
    let mut rest = c.trim().to_string();
    while let Some(i) = rest.rfind('*') {
        let before = rest[..i].trim_end().to_string();
        let pointee_const =
            before.ends_with("const") || (!before.contains('*') && before.starts_with("const "));
        ptrs.push(if pointee_const { "*const " } else { "*mut " });
        rest = before.trim_end_matches("const").trim_end().to_string();
    }
    let base = base_type(rest.trim().trim_start_matches("const ").trim())?;
    let mut out: String = ptrs.iter().rev().copied().collect();
    out.push_str(base);
    Some(out)
}

/// The spec's null value of a return type: NULL for pointers, 0.0 for floats, else 0
/// (GL_FALSE, GL_NONE, the name 0).
fn null_value(ty: &str) -> &'static str {
    if ty.starts_with("*const") {
        "core::ptr::null()"
    } else if ty.starts_with("*mut") {
        "core::ptr::null_mut()"
    } else if matches!(ty, "GLfloat" | "GLclampf" | "GLdouble" | "GLclampd") {
        "0.0"
    } else {
        "0"
    }
}

/// The `gl*` names a generated file (aliases.rs, stubs.rs) exports.
pub fn exported_names(generated: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in generated.lines() {
        let rest = line
            .strip_prefix("pub unsafe extern \"C\" fn ")
            .or_else(|| line.strip_prefix("pub extern \"C\" fn "));
        if let Some(rest) = rest {
            out.insert(
                rest.chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect(),
            );
        }
    }
    out
}

/// `gl*` functions defined by an `extern "C" fn gl…` line anywhere in `sources` (the
/// front ends outside src/ffi: EGL, GLX, OSMesa may define GL names of their own).
pub fn extern_gl_fns(sources: &[String]) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for src in sources {
        for (i, _) in src.match_indices("extern \"C\" fn gl") {
            let name: String = src[i + "extern \"C\" fn ".len()..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if name.len() > 2 && name.as_bytes()[2].is_ascii_uppercase() {
                out.insert(name);
            }
        }
    }
    out
}

/// `src/ffi/stubs.rs`: one stub for each registry command not in `exported`.
pub fn stubs_rs(reg: &Registry, exported: &BTreeSet<String>) -> Result<String, String> {
    let mut body = String::new();
    let mut n = 0;
    for (name, cmd) in &reg.commands {
        if exported.contains(name) || !name.starts_with("gl") {
            continue;
        }
        let mut params = Vec::new();
        let mut takes_pointer = false;
        for (ty, pname) in &cmd.params {
            let t = rust_type(ty).ok_or_else(|| format!("{name}: unknown type {ty:?}"))?;
            takes_pointer |= t.starts_with('*');
            // Unused: the leading underscore also keeps C names clear of Rust keywords.
            params.push(format!("_{pname}: {t}"));
        }
        let (ret, value) = if cmd.ret.trim() == "void" {
            (String::new(), String::new())
        } else {
            let t = rust_type(&cmd.ret)
                .ok_or_else(|| format!("{name}: unknown return type {:?}", cmd.ret))?;
            (format!(" -> {t}"), format!("\n    {}", null_value(&t)))
        };
        // An export that takes a pointer is unsafe to call, though the stub reads none.
        let unsafety = if takes_pointer { "unsafe " } else { "" };
        body.push_str(&format!(
            "#[unsafe(no_mangle)]\npub {unsafety}extern \"C\" fn {name}({}){ret} {{\n    \
             super::unimplemented_command();{value}\n}}\n",
            params.join(", ")
        ));
        n += 1;
    }
    Ok(format!(
        "//! Generated by build.rs from gl.xml (build_support/stubs.rs): the {n} registry\n\
         //! commands softgl does not implement. Each records GL_INVALID_OPERATION on the\n\
         //! current context and returns its type's null value. Do not edit.\n\
         #![allow(clippy::missing_safety_doc, clippy::too_many_arguments, non_snake_case)]\n\n\
         use crate::gl::*;\n\n{body}"
    ))
}

/// Every command of the registry, one a line, for the test that each is exported.
pub fn registry_command_list(reg: &Registry) -> String {
    let mut out = String::from(
        "# Every command of gl.xml (all versions and extensions), generated by build.rs. Do not edit.\n",
    );
    for name in reg.commands.keys() {
        out.push_str(name);
        out.push('\n');
    }
    out
}
