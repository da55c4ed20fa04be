//! Every state of GL 1.5's tables answers glGet* without an error, and every capability
//! answers glIsEnabled and follows glEnable/glDisable (spec 6.1). The lists are the
//! registry's `GetPName` and `EnableCap` groups restricted to GL 1.0–1.5
//! (`build_support/GetPName.txt`, `EnableCap.txt`, generated from gl.xml by build.rs).

mod common;
use common::ctx::*;

use softgl::ffi::arrays::*;
use softgl::ffi::get::*;
use softgl::ffi::*;
use softgl::gl::*;

fn list(name: &str) -> Vec<(String, GLenum)> {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("build_support")
            .join(name),
    )
    .unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| {
            let (n, v) = l.split_once(' ').unwrap();
            let v = u32::from_str_radix(v.trim_start_matches("0x"), 16).unwrap();
            (n.to_string(), v)
        })
        .collect()
}

#[test]
fn every_state_answers_every_get() {
    let _c = Ctx::new(8, 8);
    let pnames = list("GetPName.txt");
    assert!(pnames.len() > 250);
    let mut failed = Vec::new();
    for (name, p) in &pnames {
        // Room for the largest answer (a matrix), with a canary after it.
        let mut i = [i32::MIN; 17];
        let mut f = [f32::NAN; 17];
        let mut d = [f64::NAN; 17];
        let mut b = [0xAAu8; 17];
        unsafe {
            glGetIntegerv(*p, i.as_mut_ptr());
            glGetFloatv(*p, f.as_mut_ptr());
            glGetDoublev(*p, d.as_mut_ptr());
            glGetBooleanv(*p, b.as_mut_ptr());
        }
        let e = glGetError();
        let n = i.iter().take_while(|&&x| x != i32::MIN).count();
        // An empty answer is right only for the list of compressed formats (none).
        if e != GL_NO_ERROR || (n == 0 && *p != GL_COMPRESSED_TEXTURE_FORMATS) || i[16] != i32::MIN
        {
            failed.push(format!("{name} (error 0x{e:04x}, {n} values)"));
        }
        let _ = (f, d, b);
    }
    assert!(
        failed.is_empty(),
        "{} of {} states fail: {failed:#?}",
        failed.len(),
        pnames.len()
    );
    unsafe { glGetIntegerv(0x1234, [0i32; 4].as_mut_ptr()) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

#[test]
fn every_capability_is_enabled_and_disabled() {
    let _c = Ctx::new(8, 8);
    let caps = list("EnableCap.txt");
    let mut failed = Vec::new();
    for (name, cap) in &caps {
        // Client-side arrays are enabled with glEnableClientState; glEnable takes them
        // too, as Mesa does (real programs rely on it; the spec says INVALID_ENUM).
        let client = name.ends_with("_ARRAY");
        let (enable, disable): (extern "C" fn(GLenum), extern "C" fn(GLenum)) = if client {
            (glEnableClientState, glDisableClientState)
        } else {
            (glEnable, glDisable)
        };
        let was = glIsEnabled(*cap);
        enable(*cap);
        let on = glIsEnabled(*cap);
        disable(*cap);
        let off = glIsEnabled(*cap);
        let mut e = glGetError();
        if client {
            glEnable(*cap);
            let by_enable = glIsEnabled(*cap);
            glDisable(*cap);
            if glGetError() != GL_NO_ERROR || by_enable != 1 || glIsEnabled(*cap) != 0 {
                e = 0xdead;
            }
        }
        if e != GL_NO_ERROR || on != 1 || off != 0 {
            failed.push(format!("{name} (error 0x{e:04x}, on {on}, off {off})"));
        }
        // Leave the context as it was (DITHER and MULTISAMPLE start enabled).
        if was == 1 {
            enable(*cap);
        }
    }
    assert!(
        failed.is_empty(),
        "{} of {} capabilities fail: {failed:#?}",
        failed.len(),
        caps.len()
    );
}
