//! Several OSMesa contexts in one share group rendering textured scenes on several
//! threads at once give the same images as rendering them one at a time. The textures
//! are shared objects made by the first context; each thread also creates, fills and
//! deletes its own texture in the group meanwhile, so the group's lock is contended.
//! (Race detection: run this file under valgrind --tool=helgrind, see c_tests/memory.md.)

use std::sync::{Arc, Barrier};

use softgl::gl::*;
use softgl::osmesa::*;
// The GL commands as a C program declares them (the fuzzer's generated declarations).
use softgl::tools::fuzz_table::*;

const W: i32 = 64;
const THREADS: usize = 4;
const FRAMES: usize = 6;

/// A send-able context handle.
#[derive(Clone, Copy)]
struct Handle(usize);

fn checker(seed: u8) -> Vec<u8> {
    (0..16 * 16)
        .flat_map(|i| {
            let (x, y) = (i % 16, i / 16);
            let on = (x / 4 + y / 4) % 2 == 0;
            [
                if on { 255 } else { seed },
                (x * 16) as u8,
                (y * 16) as u8,
                255,
            ]
        })
        .collect()
}

/// Frame `frame` of scene `k`: quads textured with the shared textures, a private
/// texture made and deleted meanwhile. The image, read back with glReadPixels.
fn render(k: usize, frame: usize, shared: &[GLuint]) -> Vec<u8> {
    unsafe {
        glViewport(0, 0, W, W);
        glClearColor(0.1 * k as f32, 0.0, 0.2, 1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0, 0.0, -3.0);
        glRotatef((k * 40 + frame * 15) as f32, 0.3, 1.0, 0.2);
        glEnable(GL_TEXTURE_2D);
        // A private texture, filled and deleted while other threads use the group.
        let mut own = 0;
        glGenTextures(1, &mut own);
        glBindTexture(GL_TEXTURE_2D, own);
        let img = checker((k * 50 + frame) as u8);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            16,
            16,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_ptr().cast(),
        );
        for (i, &tex) in shared.iter().chain(std::iter::once(&own)).enumerate() {
            glBindTexture(GL_TEXTURE_2D, tex);
            let z = i as f32 * 0.3 - 0.5;
            glBegin(GL_QUADS);
            glTexCoord2f(0.0, 0.0);
            glVertex3f(-1.0 + z, -1.0, z);
            glTexCoord2f(2.0, 0.0);
            glVertex3f(1.0, -1.0 + z, -z);
            glTexCoord2f(2.0, 2.0);
            glVertex3f(1.0 - z, 1.0, z);
            glTexCoord2f(0.0, 2.0);
            glVertex3f(-1.0, 1.0 - z, -z);
            glEnd();
        }
        glDeleteTextures(1, &own);
        let mut out = vec![0u8; (W * W * 4) as usize];
        glReadPixels(
            0,
            0,
            W,
            W,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        );
        out
    }
}

/// Scene `k` on its own context in the group of `share`: every frame's image.
fn scene(k: usize, share: Handle, shared: &[GLuint], start: Option<&Barrier>) -> Vec<Vec<u8>> {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, share.0 as OSMesaContext);
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; (W * W * 4) as usize];
    assert_eq!(
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, W),
        1
    );
    if let Some(b) = start {
        b.wait();
    }
    let frames = (0..FRAMES).map(|f| render(k, f, shared)).collect();
    assert_eq!(unsafe { glGetError() }, GL_NO_ERROR);
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
    frames
}

#[test]
fn shared_textures_on_several_threads_match_one_at_a_time() {
    // The first context owns the shared textures.
    let first = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, std::ptr::null_mut());
    let mut buf = vec![0u8; (W * W * 4) as usize];
    assert_eq!(
        OSMesaMakeCurrent(first, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, W),
        1
    );
    let mut shared = [0u32; 3];
    unsafe {
        glGenTextures(3, shared.as_mut_ptr());
        for (i, &t) in shared.iter().enumerate() {
            glBindTexture(GL_TEXTURE_2D, t);
            let img = checker(60 * i as u8);
            glTexImage2D(
                GL_TEXTURE_2D,
                0,
                GL_RGBA as i32,
                16,
                16,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                img.as_ptr().cast(),
            );
            let filter = [GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR][i];
            glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 1);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter as i32);
        }
        glFinish();
    }
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    let share = Handle(first as usize);

    let one_at_a_time: Vec<_> = (0..THREADS)
        .map(|k| scene(k, share, &shared, None))
        .collect();
    let barrier = Arc::new(Barrier::new(THREADS));
    let at_once: Vec<_> = (0..THREADS)
        .map(|k| {
            let b = barrier.clone();
            std::thread::spawn(move || scene(k, share, &shared, Some(&b)))
        })
        .collect::<Vec<_>>()
        .into_iter()
        .map(|h| h.join().expect("render thread"))
        .collect();
    for k in 0..THREADS {
        // Scenes differ from one another (the comparison is not vacuous) …
        if k > 0 {
            assert_ne!(one_at_a_time[k][0], one_at_a_time[0][0]);
        }
        // … and each is the same whether the others run beside it or not.
        for f in 0..FRAMES {
            assert!(
                one_at_a_time[k][f] == at_once[k][f],
                "scene {k} frame {f} differs when threads run at once"
            );
        }
    }
    OSMesaDestroyContext(first);
}
