//! Out of memory: buffers whose size comes from the caller are allocated fallibly, so a
//! request the system cannot meet is GL_FALSE (OSMesaMakeCurrent) or GL_OUT_OF_MEMORY
//! (renderbuffer storage, buffer objects) and the context goes on, instead of the
//! process aborting as `vec!` does when malloc fails.
//!
//! The cases run in a child process (this test binary re-run on the ignored test
//! below) under `ulimit -v` (RLIMIT_AS, 1 GiB), so every allocation beyond it fails at
//! once, costing no memory and no time, whatever the machine has.

use std::process::Command;

use softgl::gl::*;
use softgl::osmesa::*;
use softgl::tools::fuzz_table::*;

/// RLIMIT_AS of the child, in KiB.
const LIMIT_KIB: u64 = 1 << 20;

fn errors() -> Vec<GLenum> {
    let mut v = Vec::new();
    loop {
        let e = unsafe { glGetError() };
        if e == GL_NO_ERROR {
            return v;
        }
        v.push(e);
    }
}

/// Clears to red, draws a white triangle and reads the 16×16 image back: the context
/// still works.
fn assert_usable(what: &str, buf: &[u8]) {
    unsafe {
        glViewport(0, 0, 16, 16);
        glClearColor(1.0, 0.0, 0.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0, 1.0, 1.0);
        glVertex2f(-1.0, -1.0);
        glVertex2f(3.0, -1.0);
        glVertex2f(-1.0, 3.0);
        glEnd();
        glFinish();
    }
    assert_eq!(errors(), vec![], "{what}: errors");
    assert!(
        buf.chunks(4).all(|p| p == [255, 255, 255, 255]),
        "{what}: the image is not the white triangle"
    );
}

/// Run by `allocation_failures_leave_the_context_usable` under the address-space limit.
#[test]
#[ignore = "run in a child process under ulimit -v by allocation_failures_leave_the_context_usable"]
fn out_of_memory_cases() {
    let mut report = Vec::new();
    let mut buf = vec![0u8; 16 * 16 * 4];
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, std::ptr::null_mut());
    assert!(!ctx.is_null());
    assert_eq!(
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16),
        1
    );
    assert_usable("before", &buf);

    // The largest OSMesa size with depth, stencil and accumulation buffers: 16384² ×
    // (4 + 4 + 1 + 8) bytes = 4.25 GiB, beyond the limit. GL_FALSE; the context keeps
    // its 16×16 buffers and stays current.
    let mut maxw = 0;
    unsafe { OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mut maxw) };
    let mut tiny = [0u8; 16];
    for (w, h) in [(maxw, maxw), (maxw, maxw / 4), (maxw / 2, maxw / 2)] {
        let ok = OSMesaMakeCurrent(ctx, tiny.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h);
        assert_eq!(ok, 0, "OSMesaMakeCurrent {w} x {h} under a 1 GiB limit");
        assert_eq!(OSMesaGetCurrentContext(), ctx, "{w} x {h}: still current");
        assert_usable(&format!("after OSMesaMakeCurrent {w} x {h}"), &buf);
        report.push(format!(
            "OSMesaMakeCurrent {w}x{h} (depth, stencil, accum): GL_FALSE"
        ));
    }
    // A context of its own, with only an accumulation buffer too large: 8192² × 8
    // bytes = 512 MiB of accumulation after 320 MiB of colour and depth.
    let other = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, std::ptr::null_mut());
    let ok = OSMesaMakeCurrent(
        other,
        tiny.as_mut_ptr().cast(),
        GL_UNSIGNED_BYTE,
        maxw / 2,
        maxw / 2,
    );
    assert_eq!(ok, 0, "a fresh context at 8192² with accumulation");
    assert_eq!(
        OSMesaGetCurrentContext(),
        ctx,
        "the previous context is kept"
    );
    // … and it can be made current at a size that fits.
    let mut buf2 = vec![0u8; 16 * 16 * 4];
    assert_eq!(
        OSMesaMakeCurrent(other, buf2.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16),
        1
    );
    assert_usable("the fresh context at 16x16", &buf2);
    OSMesaDestroyContext(other);
    report.push("OSMesaMakeCurrent 8192x8192 of a new context (accum): GL_FALSE".into());
    assert_eq!(
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16),
        1
    );

    // Renderbuffer storage: 4096² RGBA8 stores (64 MiB each) until the limit is
    // reached: GL_OUT_OF_MEMORY, the renderbuffer keeps its old storage.
    let mut rbs = [0u32; 32];
    unsafe { softgl::ffi::fbo::glGenRenderbuffersEXT(32, rbs.as_mut_ptr()) };
    let mut failed_at = None;
    for (i, &rb) in rbs.iter().enumerate() {
        softgl::ffi::fbo::glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
        softgl::ffi::fbo::glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, 4096, 4096);
        let e = errors();
        if e == [GL_OUT_OF_MEMORY] {
            failed_at = Some(i);
            let mut w = -1;
            unsafe {
                softgl::ffi::fbo::glGetRenderbufferParameterivEXT(
                    GL_RENDERBUFFER_EXT,
                    GL_RENDERBUFFER_WIDTH_EXT,
                    &mut w,
                )
            };
            assert_eq!(
                w, 0,
                "a failed storage request leaves the old (empty) storage"
            );
            break;
        }
        assert_eq!(e, vec![], "renderbuffer {i}");
    }
    let failed_at = failed_at.expect("32 × 64 MiB of renderbuffers fit under 1 GiB");
    unsafe { softgl::ffi::fbo::glDeleteRenderbuffersEXT(32, rbs.as_ptr()) };
    assert_usable("after the renderbuffers", &buf);
    report.push(format!(
        "glRenderbufferStorageEXT 4096x4096 RGBA8: GL_OUT_OF_MEMORY at the {}th",
        failed_at + 1
    ));

    // Texture images: 4096² RGBA8 (64 MiB each, within the 2^25-texel cap) until the
    // limit is reached: GL_OUT_OF_MEMORY, the level keeps its old (empty) image.
    let mut texs = [0u32; 32];
    unsafe { glGenTextures(32, texs.as_mut_ptr()) };
    let mut failed_at = None;
    for (i, &t) in texs.iter().enumerate() {
        let mut w = -1;
        unsafe {
            glBindTexture(GL_TEXTURE_2D, t);
            glTexImage2D(
                GL_TEXTURE_2D,
                0,
                GL_RGBA8 as i32,
                4096,
                4096,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                std::ptr::null(),
            );
        }
        let e = errors();
        if e == [GL_OUT_OF_MEMORY] {
            failed_at = Some(i);
            unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &mut w) };
            assert_eq!(w, 0, "a failed glTexImage2D leaves the old (empty) image");
            break;
        }
        assert_eq!(e, vec![], "texture {i}");
    }
    let failed_at = failed_at.expect("32 × 64 MiB of textures fit under 1 GiB");
    unsafe {
        glBindTexture(GL_TEXTURE_2D, 0);
        glDeleteTextures(32, texs.as_ptr());
    }
    assert_usable("after the textures", &buf);
    report.push(format!(
        "glTexImage2D 4096x4096 RGBA8: GL_OUT_OF_MEMORY at the {}th",
        failed_at + 1
    ));

    // A display list's own copy of client pixels: 600 MiB of them cannot be copied
    // beside the caller's 600 MiB under the limit: GL_OUT_OF_MEMORY, nothing compiled.
    // (The caller's buffer is calloc'd and never touched, so it costs no memory.)
    let pixels = vec![0u8; 600 << 20];
    let l = unsafe { glGenLists(1) };
    unsafe {
        glNewList(l, GL_COMPILE);
        glDrawPixels(
            10240,
            15360,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            pixels.as_ptr().cast(),
        );
        glEndList();
    }
    assert_eq!(
        errors(),
        vec![GL_OUT_OF_MEMORY],
        "glDrawPixels 600 MiB in a list"
    );
    drop(pixels);
    unsafe {
        glCallList(l);
        glDeleteLists(l, 1);
    }
    assert_usable("after the display list", &buf);
    report.push("glDrawPixels of 600 MiB compiled into a list: GL_OUT_OF_MEMORY".into());

    // A buffer object of 2 GiB: within what glBufferData accepts, beyond the limit.
    let mut b = 0;
    unsafe {
        glGenBuffers(1, &mut b);
        glBindBuffer(GL_ARRAY_BUFFER, b);
        glBufferData(GL_ARRAY_BUFFER, 1 << 31, std::ptr::null(), GL_STATIC_DRAW);
    }
    assert_eq!(errors(), vec![GL_OUT_OF_MEMORY], "glBufferData 2 GiB");
    unsafe {
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glDeleteBuffers(1, &b);
    }
    assert_usable("after glBufferData", &buf);
    report.push("glBufferData 2 GiB: GL_OUT_OF_MEMORY".into());

    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
    println!("OOM-CASES {}", report.len());
    for r in &report {
        println!("  {r}");
    }
}

#[test]
fn allocation_failures_leave_the_context_usable() {
    let exe = std::env::current_exe().unwrap();
    let o = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {LIMIT_KIB} && exec \"$0\" \"$@\""))
        .arg(&exe)
        .args([
            "--ignored",
            "--exact",
            "out_of_memory_cases",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("SOFTGL_THREADS", "1")
        .output()
        .expect("the child test process");
    let out = String::from_utf8_lossy(&o.stdout);
    let err = String::from_utf8_lossy(&o.stderr);
    println!("{out}{err}");
    assert!(
        o.status.success(),
        "the child under ulimit -v {LIMIT_KIB} failed ({}), e.g. aborted on an allocation",
        o.status
    );
    assert!(
        out.contains("OOM-CASES") && out.contains("1 passed"),
        "the cases did not run"
    );
}
