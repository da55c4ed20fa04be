//! Memory: OSMesa contexts created, drawn with and destroyed 10 000 times leave the
//! resident set where it was; and, when valgrind is installed, a few C test programs
//! run under memcheck with no invalid access and no definite leak
//! (scripts/valgrind_c_tests.sh runs all of them; figures in c_tests/memory.md).

use std::path::{Path, PathBuf};
use std::process::Command;

use softgl::gl::*;
use softgl::osmesa::*;
use softgl::tools::fuzz_table::*;

/// Resident pages of this process (/proc/self/statm, second field), in KiB.
fn rss_kib() -> usize {
    let s = std::fs::read_to_string("/proc/self/statm").expect("statm");
    let pages: usize = s.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4
}

/// One context's life: made current, a texture, a list and a buffer object, drawn,
/// destroyed. Objects in a share group outlive the context, so with a share list they
/// are deleted first; without one, destroying the context must free them.
fn one_context(buf: &mut [u8], share: OSMesaContext) {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, share);
    assert!(!ctx.is_null());
    assert_eq!(
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16),
        1
    );
    unsafe {
        let mut tex = 0;
        glGenTextures(1, &mut tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        let img = [200u8; 8 * 8 * 4];
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            8,
            8,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_ptr().cast(),
        );
        glEnable(GL_TEXTURE_2D);
        let list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        glTexCoord2f(0.0, 0.0);
        glVertex2f(-1.0, -1.0);
        glTexCoord2f(1.0, 0.0);
        glVertex2f(1.0, -1.0);
        glTexCoord2f(0.0, 1.0);
        glVertex2f(0.0, 1.0);
        glEnd();
        glEndList();
        let mut vbo = 0;
        glGenBuffers(1, &mut vbo);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, 1024, std::ptr::null(), GL_STATIC_DRAW);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
        glCallList(list);
        glAccum(GL_ACCUM, 0.5);
        glFinish();
        if !share.is_null() {
            glDeleteTextures(1, &tex);
            glDeleteLists(list, 1);
            glDeleteBuffers(1, &vbo);
        }
        assert_eq!(glGetError(), GL_NO_ERROR);
    }
    OSMesaDestroyContext(ctx);
}

#[test]
fn ten_thousand_contexts_without_growth() {
    let mut buf = vec![0u8; 16 * 16 * 4];
    // A long-lived context some of the others share objects with.
    let keeper = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut());
    for i in 0..500 {
        one_context(
            &mut buf,
            if i % 2 == 0 {
                keeper
            } else {
                std::ptr::null_mut()
            },
        );
    }
    let before = rss_kib();
    for i in 0..10_000 {
        one_context(
            &mut buf,
            if i % 2 == 0 {
                keeper
            } else {
                std::ptr::null_mut()
            },
        );
    }
    let after = rss_kib();
    OSMesaDestroyContext(keeper);
    println!("RSS after 500 warm-up contexts {before} KiB, after 10 000 more {after} KiB");
    // A leak of even 1 KiB a context would show as 10 MB.
    assert!(
        after <= before + 2048,
        "RSS grew from {before} KiB to {after} KiB over 10 000 contexts"
    );
}

fn valgrind() -> bool {
    Command::new("valgrind")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// The freshest libsoftgl.so of this profile (cargo refreshes deps/ first).
fn library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    [
        deps.join("libsoftgl.so"),
        deps.parent().unwrap().join("libsoftgl.so"),
    ]
    .into_iter()
    .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
    .max_by_key(|(t, _)| *t)
    .map(|(_, p)| p)
    .expect("libsoftgl.so")
}

/// A CI-sized subset of scripts/valgrind_c_tests.sh (small, quick programs).
#[test]
fn c_tests_under_memcheck() {
    if !valgrind() {
        eprintln!("valgrind not installed: skipped");
        return;
    }
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let programs =
        std::env::var("SOFTGL_MEMCHECK").unwrap_or("glu_tess select_feedback vbo".into());
    let o = Command::new(repo.join("scripts/valgrind_c_tests.sh"))
        .arg(library())
        .args(programs.split_whitespace())
        .output()
        .expect("scripts/valgrind_c_tests.sh");
    let out = String::from_utf8_lossy(&o.stdout);
    println!("{out}{}", String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "memcheck found errors:\n{out}");
}
