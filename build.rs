//! Build script: regenerates the GL enum table (and, through `build_support`, the C
//! headers) from the Khronos registry when it is present beside the repository
//! (`../shared/khronos/gl.xml`, or `SOFTGL_GL_XML`). The generated files are committed,
//! so a clone without the registry still builds.

use std::path::{Path, PathBuf};

#[path = "build_support/registry.rs"]
mod registry;

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let xml = std::env::var_os("SOFTGL_GL_XML")
        .map(PathBuf::from)
        .unwrap_or_else(|| manifest.join("../shared/khronos/gl.xml"));
    println!("cargo:rerun-if-env-changed=SOFTGL_GL_XML");
    println!("cargo:rerun-if-changed=build_support");
    println!("cargo:rerun-if-changed={}", xml.display());
    // One soname whatever name a program links by, so every name reaches one object.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libsoftgl.so.1");
    if let Ok(text) = std::fs::read_to_string(&xml) {
        let reg = registry::Registry::parse(&text);
        write_if_changed(&manifest.join("src/gl/enums.rs"), &reg.rust_enums());
    }
}

fn write_if_changed(path: &Path, contents: &str) {
    if std::fs::read_to_string(path).ok().as_deref() != Some(contents) {
        std::fs::write(path, contents).unwrap();
    }
}
