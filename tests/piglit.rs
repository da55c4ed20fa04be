//! Conformance: the piglit tests listed in c_tests/piglit_pass.txt, run on softgl through
//! GLX under an Xvfb this test starts, each with its own timeout; any result other than
//! pass (fail, skip, crash, timeout) fails the run, so a regression is caught. Without
//! piglit (apt-get install piglit) or Xvfb the test says so and passes; CI installs both.
//! Also the fixes piglit's runs led to, checked through the C entry points.

mod common;
use common::ctx::*;
#[path = "common/xvfb.rs"]
mod xvfb;
use xvfb::{Xvfb, have, library, profile_dir, repo};

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use softgl::ffi::arrays::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lighting::*;
use softgl::ffi::pixels::glPixelStorei;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

// ---- what piglit's gl-1.0-beginend-coverage found ----

/// Runs `f` between glBegin and glEnd and returns the error it left.
fn error_inside_begin(f: impl FnOnce()) -> GLenum {
    glBegin(GL_POINTS);
    f();
    glEnd();
    let e = glGetError();
    assert_eq!(glGetError(), GL_NO_ERROR, "only one error is recorded");
    e
}

/// When a command is both illegal inside Begin/End and has a bad argument, the spec
/// records one of the two errors; softgl records INVALID_OPERATION, as Mesa does (piglit
/// expects it). Outside Begin/End the bad argument still gives INVALID_ENUM.
#[test]
fn begin_end_error_wins_over_a_bad_enum() {
    let _c = Ctx::new(4, 4);
    let junk = [0u8; 64];
    // Scalar forms with a vector pname, and an index type IndexPointer does not take.
    assert_eq!(
        error_inside_begin(|| glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.0)),
        GL_INVALID_OPERATION
    );
    assert_eq!(
        error_inside_begin(|| glLightModeli(GL_LIGHT_MODEL_AMBIENT, 0)),
        GL_INVALID_OPERATION
    );
    assert_eq!(
        error_inside_begin(|| glTexGenf(GL_S, GL_OBJECT_PLANE, 0.0)),
        GL_INVALID_OPERATION
    );
    assert_eq!(
        error_inside_begin(|| glTexGeni(GL_S, GL_OBJECT_PLANE, 0)),
        GL_INVALID_OPERATION
    );
    assert_eq!(
        error_inside_begin(|| glIndexPointer(GL_BYTE, 0, junk.as_ptr().cast())),
        GL_INVALID_OPERATION
    );
    // The same calls outside Begin/End.
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexGenf(GL_S, GL_OBJECT_PLANE, 0.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glIndexPointer(GL_BYTE, 0, junk.as_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // And legal ones still work inside Begin/End where allowed, outside where not.
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as GLint);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glIndexPointer(GL_SHORT, 0, junk.as_ptr().cast());
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(integer(GL_LIGHT_MODEL_TWO_SIDE), vec![1]);
    assert_eq!(integer(GL_INDEX_ARRAY_TYPE), vec![GL_SHORT as i32]);
    assert_eq!(
        error_inside_begin(|| glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0)),
        GL_INVALID_OPERATION
    );
    assert_eq!(integer(GL_LIGHT_MODEL_TWO_SIDE), vec![1], "left unchanged");
}

// ---- what gl-1.1-color-material-array, line-flat-clip-color and others needed ----

/// Mesa's compatibility contexts take glEnable(GL_VERTEX_ARRAY) and the other client
/// arrays as glEnableClientState (the spec says INVALID_ENUM); programs rely on it, and so
/// does softgl. TEXTURE_COORD_ARRAY is the client active unit's.
#[test]
fn enable_takes_the_client_arrays() {
    let _c = Ctx::new(4, 4);
    for cap in [
        GL_VERTEX_ARRAY,
        GL_COLOR_ARRAY,
        GL_NORMAL_ARRAY,
        GL_EDGE_FLAG_ARRAY,
    ] {
        glEnable(cap);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(glIsEnabled(cap), 1);
        glDisable(cap);
        assert_eq!(glIsEnabled(cap), 0);
    }
    glClientActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_COORD_ARRAY);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 1);
    glClientActiveTexture(GL_TEXTURE0);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 0);
    // Still INVALID_ENUM for what is neither.
    glEnable(GL_VERTEX_ARRAY_SIZE);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

/// EXT_vertex_array's pointer commands set the GL 1.1 arrays; a negative count is
/// INVALID_VALUE and changes nothing.
#[test]
fn ext_vertex_array_pointers() {
    let _c = Ctx::new(4, 4);
    let v = [0.0f32; 12];
    glVertexPointerEXT(3, GL_FLOAT, 12, -1, v.as_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![4], "unchanged");
    glVertexPointerEXT(3, GL_FLOAT, 12, 4, v.as_ptr().cast());
    glColorPointerEXT(4, GL_UNSIGNED_BYTE, 0, 4, v.as_ptr().cast());
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![3]);
    assert_eq!(integer(GL_VERTEX_ARRAY_STRIDE), vec![12]);
    assert_eq!(integer(GL_COLOR_ARRAY_TYPE), vec![GL_UNSIGNED_BYTE as i32]);
    let mut p: *mut GLvoid = std::ptr::null_mut();
    unsafe { glGetPointerv(GL_VERTEX_ARRAY_POINTER, &mut p) };
    assert_eq!(p as usize, v.as_ptr() as usize);
}

/// ARB_texture_non_power_of_two: a 3×1 texture is accepted and each texel lands on its
/// own pixel with NEAREST; a size smaller than its border is still INVALID_VALUE.
#[test]
fn npot_texture_draws_each_texel() {
    let mut c = Ctx::new(3, 1);
    ortho(&c);
    let texels: [u8; 9] = [255, 0, 0, 0, 255, 0, 0, 0, 255];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB as i32,
            3,
            1,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        );
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGB as i32,
            1,
            3,
            1,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        );
    }
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 0.0);
    glTexCoord2f(1.0, 0.0);
    glVertex2f(3.0, 0.0);
    glTexCoord2f(1.0, 1.0);
    glVertex2f(3.0, 1.0);
    glTexCoord2f(0.0, 1.0);
    glVertex2f(0.0, 1.0);
    glEnd();
    assert_eq!(c.pixel(0, 0), [255, 0, 0, 255]);
    assert_eq!(c.pixel(1, 0), [0, 255, 0, 255]);
    assert_eq!(c.pixel(2, 0), [0, 0, 255, 255]);
}

// ---- piglit under Xvfb ----

/// Where Debian's piglit package puts its tests (PIGLIT_DIR overrides it).
fn piglit_dir() -> PathBuf {
    std::env::var_os("PIGLIT_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/lib/x86_64-linux-gnu/piglit"))
}

/// One line of c_tests/piglit_pass.txt.
struct Listed {
    timeout: Duration,
    name: String,
    command: Vec<String>,
}

fn listed_tests() -> Vec<Listed> {
    let path = repo().join("c_tests/piglit_pass.txt");
    let text = std::fs::read_to_string(&path).expect("c_tests/piglit_pass.txt");
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split(" | ").collect();
            assert_eq!(f.len(), 3, "bad line in piglit_pass.txt: {l}");
            Listed {
                timeout: Duration::from_secs(f[0].parse().expect("timeout in seconds")),
                name: f[1].to_string(),
                command: f[2].split_whitespace().map(String::from).collect(),
            }
        })
        .collect()
}

/// What a run of a piglit binary came to: piglit's last reported result, or how the
/// process ended without one.
fn run_piglit(x: &Xvfb, names: &Path, command: &[String], limit: Duration) -> (String, String) {
    let dir = piglit_dir();
    let out_path = profile_dir().join(format!("piglit_run_{}.txt", std::process::id()));
    let out = std::fs::File::create(&out_path).expect("output file");
    let mut child = Command::new(dir.join("bin").join(&command[0]))
        .args(&command[1..])
        .arg("-auto")
        .current_dir(&dir)
        .env("DISPLAY", &x.display)
        .env("PIGLIT_PLATFORM", "glx")
        .env("LD_LIBRARY_PATH", names)
        .env_remove("LD_PRELOAD")
        .stdin(Stdio::null())
        .stdout(out.try_clone().expect("dup"))
        .stderr(out)
        .spawn()
        .expect("spawn piglit test");
    let t = Instant::now();
    let mut timed_out = false;
    while child.try_wait().expect("wait").is_none() {
        if t.elapsed() > limit {
            let _ = child.kill();
            timed_out = true;
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    let status = child.wait().expect("wait");
    let text = std::fs::read_to_string(&out_path).unwrap_or_default();
    let result = if timed_out {
        format!("timeout after {} s", limit.as_secs())
    } else if let Some(r) = text
        .rsplit("PIGLIT: {\"result\": \"")
        .next()
        .filter(|_| text.contains("PIGLIT: {\"result\": \""))
        .and_then(|r| r.split('"').next())
    {
        r.to_string()
    } else {
        format!("no result ({status})")
    };
    (result, text)
}

#[test]
fn listed_piglit_tests_pass_on_softgl() {
    let tests = listed_tests();
    assert!(!tests.is_empty(), "piglit_pass.txt lists no test");
    if !piglit_dir().join("bin").is_dir() {
        return println!("SKIPPED: piglit is not installed (apt-get install piglit)");
    }
    if !have("Xvfb") {
        return println!("SKIPPED: Xvfb is not installed (apt-get install xvfb)");
    }
    let names = profile_dir().join("piglit_names");
    softgl::tools::lecture::make_names(&library(), &names).expect("names folder");
    // piglit's windows reach 1024 pixels (the helper's -noreset keeps the server up
    // between the tests' connections).
    let Some(x) = Xvfb::start_screen("1024x768x24", &[]) else {
        return;
    };

    // First make sure the GL piglit gets is softgl, not the system's libGL.
    let (r, text) = run_piglit(&x, &names, &["glinfo".into()], Duration::from_secs(30));
    assert!(
        text.contains("GL_RENDERER = softgl"),
        "piglit's glinfo did not reach softgl ({r}):\n{text}"
    );

    let started = Instant::now();
    let mut failed = Vec::new();
    for t in &tests {
        let (mut r, mut text) = run_piglit(&x, &names, &t.command, t.timeout);
        // A connection refused by a busy X server (or another hiccup of the shared
        // machine) is not softgl's doing: a test fails only when it fails twice.
        if r != "pass" {
            (r, text) = run_piglit(&x, &names, &t.command, t.timeout);
        }
        if r != "pass" {
            let tail: String = text
                .lines()
                .rev()
                .take(15)
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect::<Vec<_>>()
                .join("\n");
            failed.push(format!("{}: {r}\n{tail}", t.name));
        }
    }
    println!(
        "piglit: {} of {} listed tests passed in {:.1} s",
        tests.len() - failed.len(),
        tests.len(),
        started.elapsed().as_secs_f64()
    );
    assert!(
        failed.is_empty(),
        "{} piglit test(s) no longer pass:\n\n{}",
        failed.len(),
        failed.join("\n\n")
    );
}
