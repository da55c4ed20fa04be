//! Every GL 1.0–1.5 command is exported by the shared library, and the extension names of
//! core commands (glBindBufferARB, glBlendEquationEXT, …) resolve to the same code. Every
//! other command of the registry is exported too, as a stub (src/ffi/stubs.rs) that
//! records GL_INVALID_OPERATION, so programs that merely reference later names load; no
//! stub stands for a command of GL 1.0–1.5 or of a claimed extension.
//!
//! The commands not exported yet are named in `NOT_YET` below, exactly: the test fails
//! when one more is missing, and also when one on the list has arrived (so the list, and
//! the README that cites it, only ever shrink).

use std::collections::BTreeSet;
use std::ffi::CString;
use std::path::{Path, PathBuf};

mod common;
use common::ctx::Ctx;
use softgl::gl::*;

/// GL 1.0–1.5 commands softgl does not export yet.
const NOT_YET: &[&str] = &[];

fn library() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let profile = exe
        .parent()
        .and_then(Path::parent)
        .expect("test executable in target/<profile>/deps")
        .to_path_buf();
    [
        profile.join("deps/libsoftgl.so"),
        profile.join("libsoftgl.so"),
    ]
    .into_iter()
    .find(|p| p.exists())
    .expect("libsoftgl.so is built beside the tests")
}

struct Lib(*mut libc::c_void);

impl Lib {
    fn open() -> Lib {
        let path = CString::new(library().to_str().unwrap()).unwrap();
        // SAFETY: a NUL-terminated path; the handle is checked below.
        let h = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!h.is_null(), "dlopen {}", library().display());
        Lib(h)
    }
    fn sym(&self, name: &str) -> usize {
        let n = CString::new(name).unwrap();
        // SAFETY: a live handle and a NUL-terminated name.
        unsafe { libc::dlsym(self.0, n.as_ptr()) as usize }
    }
}

fn core_commands() -> Vec<String> {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("build_support/gl_commands.txt"),
    )
    .unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(str::to_string)
        .collect()
}

#[test]
fn every_gl_1_x_command_is_exported() {
    let lib = Lib::open();
    let commands = core_commands();
    assert_eq!(commands.len(), 452);
    let missing: Vec<&str> = commands
        .iter()
        .map(String::as_str)
        .filter(|c| lib.sym(c) == 0)
        .collect();
    let arrived: Vec<&&str> = NOT_YET.iter().filter(|c| !missing.contains(c)).collect();
    let unlisted: Vec<&&str> = missing.iter().filter(|c| !NOT_YET.contains(c)).collect();
    assert!(
        unlisted.is_empty() && arrived.is_empty(),
        "{} of {} GL 1.0-1.5 commands are not exported.\nmissing but not in NOT_YET: {unlisted:?}\nin NOT_YET but exported now (remove them): {arrived:?}",
        missing.len(),
        commands.len()
    );
}

#[test]
fn extension_names_reach_the_core_commands() {
    let lib = Lib::open();
    for (alias, core) in [
        ("glBlendEquationEXT", "glBlendEquation"),
        ("glBlendColorEXT", "glBlendColor"),
        ("glBlendFuncSeparateEXT", "glBlendFuncSeparate"),
        ("glBindTextureEXT", "glBindTexture"),
    ] {
        assert_ne!(lib.sym(alias), 0, "{alias} is not exported");
        assert_ne!(lib.sym(core), 0, "{core} is not exported");
    }
    // Every generated alias names an exported core command.
    let src =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/ffi/aliases.rs"))
            .unwrap();
    let mut n = 0;
    for line in src.lines() {
        if let Some(rest) = line.strip_prefix("pub unsafe extern \"C\" fn ") {
            let name: String = rest.chars().take_while(|c| c.is_alphanumeric()).collect();
            assert_ne!(lib.sym(&name), 0, "{name} is generated but not exported");
            n += 1;
        }
    }
    assert!(n >= 4);
}

#[test]
fn every_claimed_extension_exports_its_commands() {
    let lib = Lib::open();
    let claimed: Vec<&str> = softgl::commands::get::EXTENSIONS
        .trim_end_matches('\0')
        .split_whitespace()
        .collect();
    assert!(claimed.len() >= 20);
    let table = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("build_support/extension_commands.txt"),
    )
    .unwrap();
    let mut missing = Vec::new();
    for ext in &claimed {
        // build.rs writes the line of every claimed extension (from gl.xml).
        let line = table
            .lines()
            .find(|l| l.split(':').next() == Some(ext))
            .unwrap_or_else(|| {
                panic!("{ext} has no line in extension_commands.txt: rebuild with gl.xml")
            });
        for cmd in line.split(':').nth(1).unwrap().split_whitespace() {
            if lib.sym(cmd) == 0 {
                missing.push(format!("{ext}: {cmd}"));
            }
        }
    }
    assert!(missing.is_empty(), "claimed but not exported: {missing:?}");
}

fn repo_file(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// The names src/ffi/stubs.rs stubs.
fn stubs() -> BTreeSet<String> {
    repo_file("src/ffi/stubs.rs")
        .lines()
        .filter_map(|l| {
            l.strip_prefix("pub unsafe extern \"C\" fn ")
                .or_else(|| l.strip_prefix("pub extern \"C\" fn "))
        })
        .map(|r| {
            r.chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect()
        })
        .collect()
}

#[test]
fn every_registry_command_is_exported() {
    let lib = Lib::open();
    let all: Vec<String> = repo_file("build_support/registry_commands.txt")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(str::to_string)
        .collect();
    // gl.xml of 2024 has 3,301 commands (GL 1.0-4.6, GL ES and every extension).
    assert!(all.len() > 3000, "{} registry commands", all.len());
    let missing: Vec<&String> = all.iter().filter(|c| lib.sym(c) == 0).collect();
    assert!(
        missing.is_empty(),
        "{} not exported: {missing:?}",
        missing.len()
    );
    // Every stub is a registry command, and the rest of the registry is implemented.
    let stubs = stubs();
    let registry: BTreeSet<&str> = all.iter().map(String::as_str).collect();
    assert!(stubs.len() > 2000 && stubs.len() < all.len());
    for s in &stubs {
        assert!(
            registry.contains(s.as_str()),
            "{s} is stubbed but not in gl.xml"
        );
    }
    println!(
        "{} registry commands exported: {} implemented, {} stubs",
        all.len(),
        all.len() - stubs.len(),
        stubs.len()
    );
}

#[test]
fn no_stub_stands_for_a_1_x_command_or_a_claimed_extension() {
    let stubs = stubs();
    for c in core_commands() {
        assert!(!stubs.contains(&c), "GL 1.x command {c} is only a stub");
    }
    let table = repo_file("build_support/extension_commands.txt");
    let claimed = softgl::commands::get::EXTENSIONS.trim_end_matches('\0');
    for ext in claimed.split_whitespace() {
        let line = table
            .lines()
            .find(|l| l.split(':').next() == Some(ext))
            .unwrap_or_else(|| panic!("{ext} has no line in extension_commands.txt"));
        for cmd in line.split(':').nth(1).unwrap().split_whitespace() {
            assert!(!stubs.contains(cmd), "{ext} is claimed but {cmd} is a stub");
        }
    }
    // Nor does the version claim what the stubs stand for.
    assert!(stubs.contains("glCreateShader") && stubs.contains("glUniform4fv"));
}

/// OpenGL ES 1.1 (GL_VERSION_ES_CM_1_0) and every extension an ES context claims: each
/// command is implemented, none a stub (build_support/es1_commands.txt, from gl.xml).
#[test]
fn no_stub_stands_for_an_es_1_1_command_or_a_claimed_es_extension() {
    let stubs = stubs();
    let lib = Lib::open();
    let table = repo_file("build_support/es1_commands.txt");
    let claimed = softgl::commands::get::ES1_EXTENSIONS.trim_end_matches('\0');
    let mut n = 0;
    for block in std::iter::once("GL_VERSION_ES_CM_1_0").chain(claimed.split_whitespace()) {
        let line = table
            .lines()
            .find(|l| l.split(':').next() == Some(block))
            .unwrap_or_else(|| panic!("{block} has no line in es1_commands.txt"));
        for cmd in line.split(':').nth(1).unwrap().split_whitespace() {
            assert!(!stubs.contains(cmd), "{block}: {cmd} is a stub");
            assert!(lib.sym(cmd) != 0, "{block}: {cmd} is not exported");
            n += 1;
        }
    }
    // ES 1.1 has 144 commands; the OES extensions add their suffixed names.
    assert!(n >= 190, "{n} ES commands");
}

#[test]
fn a_stub_records_invalid_operation_and_returns_null_values() {
    use softgl::ffi::glGetError;
    use softgl::ffi::stubs::*;
    const GL_VERTEX_SHADER: GLenum = 0x8B31;
    // Without a current context a stub does nothing.
    assert_eq!(glCreateShader(GL_VERTEX_SHADER), 0);
    let _c = Ctx::new(4, 4);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(glCreateShader(GL_VERTEX_SHADER), 0);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(glIsProgram(1), GL_FALSE_B);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // Pointers nobody may read: the stub leaves them alone.
    let poison = 16usize as *const GLfloat;
    // SAFETY: the stub reads none of its arguments (that is what is tested).
    unsafe { glUniform4fv(0, 1, poison) };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert!(glFenceSync(0x9117, 0).is_null());
    assert!(glMapBufferRangeEXT(0, 0, 0, 0).is_null());
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
}
