//! Build script: sets the shared library's soname and keeps the generated, committed files in
//! step with their sources. Nothing here can fail the build; problems become warnings and the
//! committed files stay as they are.
//!
//! - From the Khronos registry, when it is readable at `SOFTGL_GL_XML` or else at
//!   `../shared/khronos/gl.xml` beside the crate: `src/gl/enums.rs`, `include/GL/gl.h`,
//!   `include/GL/glext.h` and `build_support/gl_commands.txt` (the GL 1.0–1.5 command list the
//!   header test uses when the registry is absent), `src/ffi/aliases.rs` (extension names of
//!   core commands), `src/ffi/es1.rs` (the OpenGL ES 1.1 entry points that convert
//!   scalar arguments for a GL 1.5 command, and their OES names), `src/ffi/stubs.rs` (a stub for every other registry command softgl does
//!   not implement) and `build_support/registry_commands.txt` (every registry command, for
//!   the export test). Without the registry they are left alone.
//! - From tables in build_support/, always: `include/GL/glu.h` and `include/GL/osmesa.h`.
//! - When `src/osmesa/mod.rs` exists, cbindgen reads that one file and any difference between
//!   its exported functions and osmesa.h's table is reported as a warning.
//!
//! Each file is written only when its content changes, so rebuilding leaves mtimes alone.

use std::path::{Path, PathBuf};

#[path = "build_support/aliases.rs"]
mod aliases;
#[path = "build_support/es1.rs"]
mod es1;
#[path = "build_support/glheaders.rs"]
mod glheaders;
#[path = "build_support/glu.rs"]
mod glu;
#[path = "build_support/glx.rs"]
mod glx;
#[path = "build_support/osmesa.rs"]
mod osmesa;
#[path = "build_support/registry.rs"]
mod registry;
#[path = "build_support/stubs.rs"]
mod stubs;

/// The text of `pub const EXTENSIONS: &str = "…\\0";` in src/commands/get.rs.
fn claimed_extensions(get_rs: &str) -> Option<String> {
    claimed_list(get_rs, "pub const EXTENSIONS: &str = \"")
}

/// The text of the constant `decl` opens (`pub const NAME: &str = "`), without its NUL.
fn claimed_list(get_rs: &str, decl: &str) -> Option<String> {
    let start = get_rs.find(decl)? + decl.len();
    let end = get_rs[start..].find('"')? + start;
    Some(get_rs[start..end].trim_end_matches("\\0").to_string())
}

/// The sources of `src/ffi` but the generated aliases, ES entry points and stubs, each
/// watched for changes.
fn ffi_sources(manifest: &Path) -> Vec<String> {
    let dir = manifest.join("src/ffi");
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return out;
    };
    let mut paths: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    paths.sort();
    for p in paths {
        let generated =
            p.ends_with("aliases.rs") || p.ends_with("stubs.rs") || p.ends_with("es1.rs");
        if p.extension().is_some_and(|e| e == "rs") && !generated {
            println!("cargo:rerun-if-changed={}", p.display());
            if let Ok(s) = std::fs::read_to_string(&p) {
                out.push(s);
            }
        }
    }
    out
}

/// The sources of the front ends beside src/ffi that may export GL names of their own
/// (src/egl, src/glx, src/osmesa, src/glu), each folder watched for changes.
fn front_end_sources(manifest: &Path) -> Vec<String> {
    fn walk(dir: &Path, out: &mut Vec<String>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for p in entries.flatten().map(|e| e.path()) {
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|e| e == "rs")
                && let Ok(s) = std::fs::read_to_string(&p)
            {
                out.push(s);
            }
        }
    }
    let mut out = Vec::new();
    for d in ["egl", "glx", "osmesa", "glu"] {
        let dir = manifest.join("src").join(d);
        if dir.exists() {
            println!("cargo:rerun-if-changed={}", dir.display());
        }
        walk(&dir, &mut out);
    }
    out
}

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    // One soname whatever name a program links by, so every name reaches one object.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libsoftgl.so.1");
    // softgl's own calls and function addresses bind to its own definitions: loaded as
    // a glvnd vendor beside libGL.so.1 / libOpenGL.so.0 (which export the same gl*
    // names as dispatch stubs), they must not reach those stubs. Only the symbols of
    // the dynamic list stay interposable: `dlopen`, so that softgl's own dlopen calls
    // reach the C library's as before, not softgl's interposer (glx/names.rs).
    println!(
        "cargo:rustc-cdylib-link-arg=-Wl,--dynamic-list={}",
        manifest.join("build_support/dynamic_list.txt").display()
    );
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=build_support");
    println!("cargo:rerun-if-env-changed=SOFTGL_GL_XML");

    let xml = std::env::var_os("SOFTGL_GL_XML")
        .map(PathBuf::from)
        .unwrap_or_else(|| manifest.join("../shared/khronos/gl.xml"));
    // A path that does not exist would make cargo rerun this script (and rebuild the crate)
    // on every build, so only an existing registry is watched.
    if xml.exists() {
        println!("cargo:rerun-if-changed={}", xml.display());
    }
    if let Ok(text) = std::fs::read_to_string(&xml) {
        match registry::Registry::parse(&text).and_then(|reg| Ok((glheaders::generate(&reg)?, reg)))
        {
            Ok((headers, reg)) => {
                write_if_changed(&manifest.join("src/gl/enums.rs"), &reg.rust_enums());
                write_if_changed(&manifest.join("include/GL/gl.h"), &headers.gl_h);
                write_if_changed(&manifest.join("include/GL/glext.h"), &headers.glext_h);
                write_if_changed(
                    &manifest.join("build_support/gl_commands.txt"),
                    &reg.core_command_list(),
                );
                for group in ["GetPName", "EnableCap"] {
                    write_if_changed(
                        &manifest.join(format!("build_support/{group}.txt")),
                        &reg.core_enum_group_list(group),
                    );
                }
                // The extensions src/commands/get.rs claims, and what each needs exported.
                let get_rs = manifest.join("src/commands/get.rs");
                println!("cargo:rerun-if-changed={}", get_rs.display());
                if let Some(list) = std::fs::read_to_string(&get_rs)
                    .ok()
                    .and_then(|t| claimed_extensions(&t))
                {
                    let names: Vec<&str> = list.split_whitespace().collect();
                    write_if_changed(
                        &manifest.join("build_support/extension_commands.txt"),
                        &reg.extension_command_list(&names),
                    );
                }
                // The same for an OpenGL ES 1.1 context's version and extensions.
                if let Some(list) = std::fs::read_to_string(&get_rs)
                    .ok()
                    .and_then(|t| claimed_list(&t, "pub const ES1_EXTENSIONS: &str = \""))
                {
                    let names: Vec<&str> = list.split_whitespace().collect();
                    write_if_changed(
                        &manifest.join("build_support/es1_commands.txt"),
                        &reg.es1_command_list(&names),
                    );
                }
                let defined = aliases::defined_commands(&ffi_sources(&manifest));
                let aliases_rs = aliases::aliases_rs(&reg, &defined);
                write_if_changed(&manifest.join("src/ffi/aliases.rs"), &aliases_rs);
                // Every other registry command gets a stub, so programs that merely
                // reference later GL names load; names the other front ends define
                // themselves are left to them.
                // The OpenGL ES 1.1 conversions and OES names of what src/ffi defines.
                let es1_rs = es1::es1_rs(&reg, &defined);
                write_if_changed(&manifest.join("src/ffi/es1.rs"), &es1_rs);
                let mut exported = defined;
                exported.extend(stubs::exported_names(&aliases_rs));
                exported.extend(stubs::exported_names(&es1_rs));
                exported.extend(stubs::extern_gl_fns(&front_end_sources(&manifest)));
                match stubs::stubs_rs(&reg, &exported) {
                    Ok(s) => write_if_changed(&manifest.join("src/ffi/stubs.rs"), &s),
                    Err(e) => println!("cargo:warning=softgl: stubs not regenerated: {e}"),
                }
                write_if_changed(
                    &manifest.join("build_support/registry_commands.txt"),
                    &stubs::registry_command_list(&reg),
                );
            }
            Err(e) => println!(
                "cargo:warning=softgl: {} not used ({e}); keeping the committed files",
                xml.display()
            ),
        }
    }

    // include/GL/glx.h from glx.xml, beside gl.xml (or at SOFTGL_GLX_XML).
    println!("cargo:rerun-if-env-changed=SOFTGL_GLX_XML");
    let glx_xml = std::env::var_os("SOFTGL_GLX_XML")
        .map(PathBuf::from)
        .unwrap_or_else(|| manifest.join("../shared/khronos/glx.xml"));
    if glx_xml.exists() {
        println!("cargo:rerun-if-changed={}", glx_xml.display());
    }
    if let Ok(text) = std::fs::read_to_string(&glx_xml) {
        match registry::Registry::parse(&text).and_then(|reg| glx::glx_h(&reg)) {
            Ok(h) => write_if_changed(&manifest.join("include/GL/glx.h"), &h),
            Err(e) => println!(
                "cargo:warning=softgl: {} not used ({e}); keeping include/GL/glx.h",
                glx_xml.display()
            ),
        }
    }

    write_if_changed(&manifest.join("include/GL/glu.h"), &glu::glu_h());
    write_if_changed(&manifest.join("include/GL/osmesa.h"), &osmesa::osmesa_h());

    let front_end = manifest.join("src/osmesa/mod.rs");
    if front_end.exists() {
        println!("cargo:rerun-if-changed={}", front_end.display());
        match check_osmesa_front_end(&front_end) {
            Ok(problems) => {
                for p in problems {
                    println!("cargo:warning=softgl osmesa.h check: {p}");
                }
            }
            Err(e) => println!("cargo:warning=softgl osmesa.h check skipped: {e}"),
        }
    } else {
        // Until the front end exists, any change under src/ may be its arrival.
        println!("cargo:rerun-if-changed={}", manifest.join("src").display());
    }
}

/// Runs cbindgen on a copy of `src/osmesa/mod.rs` alone (submodules are not followed: the copy
/// sits in an empty folder) and compares what it declares with osmesa.h's table.
fn check_osmesa_front_end(src: &Path) -> Result<Vec<String>, String> {
    let text = std::fs::read_to_string(src).map_err(|e| e.to_string())?;
    let dir =
        PathBuf::from(std::env::var("OUT_DIR").map_err(|e| e.to_string())?).join("osmesa_check");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let copy = dir.join("osmesa.rs");
    std::fs::write(&copy, text.replace("#[unsafe(no_mangle)]", "#[no_mangle]"))
        .map_err(|e| e.to_string())?;
    // A parser panic on unusual code must not fail the build either.
    let generated = std::panic::catch_unwind(|| {
        cbindgen::Builder::new()
            .with_src(&copy)
            .with_language(cbindgen::Language::C)
            .with_no_includes()
            .generate()
    });
    let bindings = generated
        .map_err(|_| "cbindgen panicked".to_string())?
        .map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    bindings.write(&mut out);
    Ok(osmesa::check_exports(&String::from_utf8_lossy(&out)))
}

fn write_if_changed(path: &Path, contents: &str) {
    if std::fs::read_to_string(path).ok().as_deref() == Some(contents) {
        return;
    }
    let written = path
        .parent()
        .map_or(Ok(()), std::fs::create_dir_all)
        .and_then(|_| std::fs::write(path, contents));
    if let Err(e) = written {
        println!("cargo:warning=softgl: cannot write {}: {e}", path.display());
    }
}
