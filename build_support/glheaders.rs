//! Writes `include/GL/gl.h` and `include/GL/glext.h` from the registry.
//!
//! gl.h declares GL 1.0–1.5 (every enum and command), GL_ARB_imaging and
//! GL_ARB_multitexture, as Mesa's gl.h does, then includes glext.h unless `GL_GLEXT_LEGACY`
//! is defined. glext.h holds, each behind `#ifndef GL_name`, every GL feature from 1.2 on and
//! every extension supported by api `gl` — so it also completes a gl.h that stops at 1.1.
//! Each enum, type and command is written once, in the first block that requires it (the
//! registry's own header generator works the same way). Types are spelled with plain C and
//! `<stdint.h>` types instead of `KHR/khrplatform.h`, so `-I include` alone suffices.

use std::collections::BTreeSet;
use std::fmt::Write;

use super::registry::{Block, CORE_FEATURES, Registry};

/// `GL_GLEXT_VERSION`: the date of the registry snapshot in `shared/khronos`.
pub const GLEXT_VERSION: &str = "20260520";

/// Extensions gl.h declares itself, as Mesa's gl.h does.
pub const GL_H_EXTENSIONS: &[&str] = &["GL_ARB_imaging", "GL_ARB_multitexture"];

/// The types gl.h defines up front: Mesa's gl.h set, then the two GL 1.5 needs.
const GL_H_TYPES: &[&str] = &[
    "GLenum",
    "GLboolean",
    "GLbitfield",
    "GLvoid",
    "GLbyte",
    "GLshort",
    "GLint",
    "GLubyte",
    "GLushort",
    "GLuint",
    "GLsizei",
    "GLfloat",
    "GLclampf",
    "GLdouble",
    "GLclampd",
    "GLintptr",
    "GLsizeiptr",
];

/// How `khrplatform.h` defines its types on Linux (LP64 and ILP32 alike), spelled out so the
/// headers need no KHR header. Longest names first, so no name is a prefix of a later one.
const KHRONOS_TYPES: &[(&str, &str)] = &[
    ("khronos_uintptr_t", "unsigned long int"),
    ("khronos_intptr_t", "signed long int"),
    ("khronos_ssize_t", "signed long int"),
    ("khronos_usize_t", "unsigned long int"),
    ("khronos_uint16_t", "unsigned short int"),
    ("khronos_uint32_t", "uint32_t"),
    ("khronos_uint64_t", "uint64_t"),
    ("khronos_int16_t", "signed short int"),
    ("khronos_int32_t", "int32_t"),
    ("khronos_int64_t", "int64_t"),
    ("khronos_uint8_t", "unsigned char"),
    ("khronos_int8_t", "signed char"),
    ("khronos_float_t", "float"),
];

/// What has been written so far, so each name is written once.
#[derive(Default)]
struct Emitted {
    enums: BTreeSet<String>,
    commands: BTreeSet<String>,
    types: BTreeSet<String>,
    /// Writing glext.h (rather than gl.h).
    in_glext: bool,
}

pub struct GlHeaders {
    pub gl_h: String,
    pub glext_h: String,
}

fn c_type_text(reg: &Registry, name: &str) -> Result<String, String> {
    let t = reg
        .types
        .iter()
        .find(|t| t.name == name)
        .ok_or_else(|| format!("unknown type {name}"))?;
    let mut text = t.text.clone();
    for (k, v) in KHRONOS_TYPES {
        text = text.replace(k, v);
    }
    if text.contains("khronos_") {
        return Err(format!(
            "type {name} uses an unmapped khrplatform type: {text}"
        ));
    }
    Ok(text)
}

/// `ret name (params)` pieces for one command.
fn signature(reg: &Registry, name: &str) -> Result<(String, String), String> {
    let cmd = reg
        .commands
        .get(name)
        .ok_or_else(|| format!("unknown command {name}"))?;
    let params = if cmd.params.is_empty() {
        "void".to_string()
    } else {
        let list: Vec<String> = cmd.params.iter().map(|(ty, n)| join_decl(ty, n)).collect();
        list.join(", ")
    };
    Ok((cmd.ret.clone(), params))
}

/// `const void *` + `pixels` -> `const void *pixels`; `GLenum` + `mode` -> `GLenum mode`.
fn join_decl(ty: &str, name: &str) -> String {
    if ty.ends_with('*') {
        format!("{ty}{name}")
    } else {
        format!("{ty} {name}")
    }
}

fn pfn_name(command: &str) -> String {
    format!("PFN{}PROC", command.to_ascii_uppercase())
}

fn define(out: &mut String, name: &str, value: &str) {
    let _ = writeln!(out, "#define {name:<40} {value}");
}

impl Emitted {
    fn type_(&mut self, reg: &Registry, name: &str, out: &mut String) -> Result<(), String> {
        if name == "khrplatform" || self.types.contains(name) {
            return Ok(());
        }
        let deps = reg
            .types
            .iter()
            .find(|t| t.name == name)
            .and_then(|t| t.requires.clone());
        if let Some(dep) = deps {
            self.type_(reg, &dep, out)?;
        }
        self.types.insert(name.to_string());
        // gl.h defines GLeglImageOES itself (with GL_OES_EGL_image) when GL_GLEXT_LEGACY
        // leaves glext.h out; a program may still include glext.h afterwards.
        let late = self.in_glext && name == "GLeglImageOES";
        if late {
            out.push_str("#ifndef GL_OES_EGL_image\n");
        }
        out.push_str(&c_type_text(reg, name)?);
        out.push('\n');
        if late {
            out.push_str("#endif\n");
        }
        Ok(())
    }

    /// Writes the block's not-yet-written types, enums, PFN typedefs and prototypes.
    /// `protos`: `Some(guard)` puts prototypes under `#ifdef guard`, `None` writes them plain.
    fn block(
        &mut self,
        reg: &Registry,
        b: &Block,
        pfns: bool,
        protos: Option<&str>,
        entry: &str,
        out: &mut String,
    ) -> Result<(), String> {
        let mut commands: Vec<&String> = Vec::new();
        for c in &b.commands {
            // A block may name a command in two of its <require>s.
            if !self.commands.contains(c) && !commands.contains(&c) {
                commands.push(c);
            }
        }
        let mut types: Vec<&str> = b.types.iter().map(String::as_str).collect();
        for c in &commands {
            let cmd = reg
                .commands
                .get(*c)
                .ok_or_else(|| format!("{} requires unknown command {c}", b.name))?;
            types.extend(cmd.ptypes.iter().map(String::as_str));
        }
        for t in types {
            self.type_(reg, t, out)?;
        }
        for e in &b.enums {
            if self.enums.contains(e) {
                continue;
            }
            // A few extensions name enums the registry only defines for OpenGL ES.
            if let Some(v) = reg.c_value(e) {
                define(out, e, &v);
                self.enums.insert(e.clone());
            }
        }
        if pfns {
            for c in &commands {
                let (ret, params) = signature(reg, c)?;
                let _ = writeln!(out, "typedef {ret} (APIENTRYP {}) ({params});", pfn_name(c));
            }
        }
        if !commands.is_empty() {
            if let Some(guard) = protos {
                let _ = writeln!(out, "#ifdef {guard}");
            }
            for c in &commands {
                let (ret, params) = signature(reg, c)?;
                let ret = if ret.ends_with('*') {
                    ret
                } else {
                    format!("{ret} ")
                };
                let _ = writeln!(out, "GLAPI {ret}{entry} {c} ({params});");
            }
            if protos.is_some() {
                out.push_str("#endif\n");
            }
        }
        self.commands.extend(commands.into_iter().cloned());
        Ok(())
    }
}

const LICENSE_NOTE: &str = concat!(
    " * Generated by softgl's build.rs from the Khronos OpenGL registry (gl.xml, Apache-2.0).\n",
    " * Do not edit: change build_support/ and rebuild with the registry present.\n",
);

const APIENTRY_MACROS: &str = "\
#ifndef GLAPI
#  if defined(__GNUC__) && __GNUC__ >= 4
#    define GLAPI __attribute__((visibility(\"default\")))
#  else
#    define GLAPI extern
#  endif
#endif
#ifndef GLAPIENTRY
#  define GLAPIENTRY
#endif
#ifndef APIENTRY
#  define APIENTRY GLAPIENTRY
#endif
#ifndef APIENTRYP
#  define APIENTRYP APIENTRY *
#endif
#ifndef GLAPIENTRYP
#  define GLAPIENTRYP GLAPIENTRY *
#endif
";

const EXTERN_C_OPEN: &str = "#ifdef __cplusplus\nextern \"C\" {\n#endif\n";
const EXTERN_C_CLOSE: &str = "#ifdef __cplusplus\n}\n#endif\n";

fn block<'a>(reg: &'a Registry, name: &str) -> Result<&'a Block, String> {
    reg.block(name)
        .ok_or_else(|| format!("registry has no {name}"))
}

fn gl_h(reg: &Registry) -> Result<String, String> {
    let mut out = String::new();
    out.push_str(
        "/*\n * softgl <GL/gl.h>: OpenGL 1.0-1.5 (compatibility profile), GL_ARB_imaging and\n",
    );
    out.push_str(" * GL_ARB_multitexture, for programs written against Mesa's gl.h.\n *\n");
    out.push_str(LICENSE_NOTE);
    out.push_str(" */\n\n");
    // Mesa's guard is __gl_h_; other vendors' gl.h use __GL_H__. Honour and set both.
    out.push_str(
        "#if !defined(__gl_h_) && !defined(__GL_H__)\n#define __gl_h_\n#define __GL_H__\n\n",
    );
    out.push_str(APIENTRY_MACROS);
    out.push('\n');
    out.push_str(EXTERN_C_OPEN);
    out.push('\n');

    let mut em = Emitted::default();
    for t in GL_H_TYPES {
        em.type_(reg, t, &mut out)?;
    }
    for f in CORE_FEATURES {
        let b = block(reg, f)?;
        let _ = writeln!(out, "\n/* {f} */\n#define {f} 1");
        // Function-pointer types exist for GL 1.2 on (as in Mesa's gl.h and glext.h).
        let pfns = !matches!(*f, "GL_VERSION_1_0" | "GL_VERSION_1_1");
        em.block(reg, b, pfns, None, "GLAPIENTRY", &mut out)?;
    }
    for e in GL_H_EXTENSIONS {
        let b = block(reg, e)?;
        let _ = writeln!(out, "\n#ifndef {e}\n#define {e} 1");
        em.block(reg, b, true, None, "GLAPIENTRY", &mut out)?;
        let _ = writeln!(out, "#endif /* {e} */");
    }
    out.push('\n');
    out.push_str(EXTERN_C_CLOSE);
    out.push_str(
        "\n/* Define GL_GLEXT_LEGACY to leave out <GL/glext.h>, as with Mesa's gl.h. */\n",
    );
    out.push_str("#ifndef GL_GLEXT_LEGACY\n#include <GL/glext.h>\n#endif\n\n");
    out.push_str(EXTERN_C_OPEN);
    out.push_str(&mesa_extras(reg)?);
    out.push_str(EXTERN_C_CLOSE);
    out.push_str("\n#endif /* __gl_h_ */\n");
    Ok(out)
}

/// Three small extensions Mesa's gl.h declares after including glext.h. Two are not in the
/// registry for desktop GL, so their few names are listed here.
fn mesa_extras(reg: &Registry) -> Result<String, String> {
    let mut out = String::new();
    out.push_str(
        "\n/* Declared by Mesa's gl.h too, so programs built against it find them here. */\n",
    );
    out.push_str("\n/* Mesa's gl.h spelling of GL_CLIENT_ALL_ATTRIB_BITS. */\n");
    let all = reg
        .c_value("GL_CLIENT_ALL_ATTRIB_BITS")
        .ok_or("registry has no GL_CLIENT_ALL_ATTRIB_BITS")?;
    define(&mut out, "GL_ALL_CLIENT_ATTRIB_BITS", &all);
    out.push('\n');
    out.push_str("#ifndef GL_MESA_packed_depth_stencil\n#define GL_MESA_packed_depth_stencil 1\n");
    for e in [
        "GL_DEPTH_STENCIL_MESA",
        "GL_UNSIGNED_INT_24_8_MESA",
        "GL_UNSIGNED_INT_8_24_REV_MESA",
        "GL_UNSIGNED_SHORT_15_1_MESA",
        "GL_UNSIGNED_SHORT_1_15_REV_MESA",
    ] {
        define(
            &mut out,
            e,
            &reg.c_value(e)
                .ok_or_else(|| format!("registry has no {e}"))?,
        );
    }
    out.push_str("#endif\n\n");
    out.push_str(
        "#ifndef GL_ATI_blend_equation_separate\n#define GL_ATI_blend_equation_separate 1\n",
    );
    define(&mut out, "GL_ALPHA_BLEND_EQUATION_ATI", "0x883D");
    out.push_str(
        "GLAPI void GLAPIENTRY glBlendEquationSeparateATI (GLenum modeRGB, GLenum modeA);\n",
    );
    out.push_str("typedef void (APIENTRYP PFNGLBLENDEQUATIONSEPARATEATIPROC) (GLenum modeRGB, GLenum modeA);\n");
    out.push_str("#endif\n\n");
    out.push_str("#if !defined(GL_OES_EGL_image) && !defined(GL_EXT_EGL_image_storage)\n");
    out.push_str(&c_type_text(reg, "GLeglImageOES")?);
    out.push_str("\n#endif\n");
    out.push_str("#ifndef GL_OES_EGL_image\n#define GL_OES_EGL_image 1\n");
    let cmds = [
        "glEGLImageTargetTexture2DOES",
        "glEGLImageTargetRenderbufferStorageOES",
    ];
    out.push_str("#ifdef GL_GLEXT_PROTOTYPES\n");
    for c in cmds {
        let (ret, params) = signature(reg, c)?;
        let _ = writeln!(out, "GLAPI {ret} APIENTRY {c} ({params});");
    }
    out.push_str("#endif\n");
    for c in cmds {
        let (ret, params) = signature(reg, c)?;
        let _ = writeln!(out, "typedef {ret} (APIENTRYP {}) ({params});", pfn_name(c));
    }
    out.push_str("#endif\n\n");
    Ok(out)
}

fn glext_h(reg: &Registry) -> Result<String, String> {
    let mut out = String::new();
    out.push_str(
        "/*\n * softgl <GL/glext.h>: every OpenGL feature from 1.2 on and every extension the\n",
    );
    out.push_str(" * registry marks as supported by api \"gl\", for the compatibility profile.\n");
    out.push_str(" * Prototypes are declared when GL_GLEXT_PROTOTYPES is defined; PFN...PROC\n");
    out.push_str(" * function-pointer types always.\n *\n");
    out.push_str(LICENSE_NOTE);
    out.push_str(" */\n\n");
    out.push_str("#if !defined(__gl_glext_h_) && !defined(__glext_h_)\n#define __gl_glext_h_ 1\n#define __glext_h_ 1\n\n");
    out.push_str("#ifndef APIENTRY\n#define APIENTRY\n#endif\n");
    out.push_str("#ifndef APIENTRYP\n#define APIENTRYP APIENTRY *\n#endif\n");
    out.push_str("#ifndef GLAPI\n#define GLAPI extern\n#endif\n\n");
    let _ = writeln!(out, "#define GL_GLEXT_VERSION {GLEXT_VERSION}\n");
    out.push_str(
        "/* The 64-bit and fixed-size types below, as khrplatform.h would define them. */\n",
    );
    out.push_str("#include <stddef.h>\n#include <stdint.h>\n\n");
    out.push_str(EXTERN_C_OPEN);

    // What a gl.h providing GL 1.0 and 1.1 has declared: its types and the two features.
    let mut em = Emitted {
        in_glext: true,
        ..Emitted::default()
    };
    let mut scratch = String::new();
    for t in &GL_H_TYPES[..15] {
        em.type_(reg, t, &mut scratch)?;
    }
    for f in &CORE_FEATURES[..2] {
        em.block(reg, block(reg, f)?, false, None, "APIENTRY", &mut scratch)?;
    }
    for b in reg
        .blocks
        .iter()
        .filter(|b| !CORE_FEATURES[..2].contains(&b.name.as_str()))
    {
        let n = &b.name;
        let _ = writeln!(out, "\n#ifndef {n}\n#define {n} 1");
        em.block(
            reg,
            b,
            true,
            Some("GL_GLEXT_PROTOTYPES"),
            "APIENTRY",
            &mut out,
        )?;
        let _ = writeln!(out, "#endif /* {n} */");
    }
    out.push('\n');
    out.push_str(EXTERN_C_CLOSE);
    out.push_str("\n#endif /* __gl_glext_h_ */\n");
    Ok(out)
}

pub fn generate(reg: &Registry) -> Result<GlHeaders, String> {
    Ok(GlHeaders {
        gl_h: gl_h(reg)?,
        glext_h: glext_h(reg)?,
    })
}
