//! `SOFTGL_HUD=fps` (src/glx/hud.rs): an OSMesa program that presents a known number of
//! frames gets them reported at exit on stderr, its own output and exit status untouched;
//! without the variable nothing is printed. Counts only, never times.

use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

#[path = "common/xvfb.rs"]
mod xvfb;
use xvfb::{build_dir, have, library, skip, text};

/// hud_frames.c built against a names folder, once for all the tests of this binary
/// (they run in parallel and would race to make the same folder).
fn program() -> Option<PathBuf> {
    static BUILT: OnceLock<Option<PathBuf>> = OnceLock::new();
    BUILT
        .get_or_init(|| {
            if !have("cc") {
                skip("no C compiler");
                return None;
            }
            let dir = build_dir("hud_tests");
            let names = dir.join("names");
            softgl::tools::lecture::make_names(&library(), &names).expect("names folder");
            let repo = xvfb::repo();
            let flags = softgl::tools::lecture::softgl_flags(&repo, &names);
            let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
            Some(
                xvfb::cc(&dir, "c_tests/hud_frames.c", "hud_frames", &flags)
                    .expect("compile hud_frames.c"),
            )
        })
        .clone()
}

#[test]
fn hud_reports_every_frame_of_an_osmesa_program() {
    let Some(bin) = program() else { return };
    let o = Command::new(&bin)
        .arg("40")
        .env("SOFTGL_HUD", "fps")
        .env_remove("SOFTGL_FRAMES")
        .env_remove("SOFTGL_DUMP_DIR")
        .output()
        .expect("run hud_frames");
    let err = String::from_utf8_lossy(&o.stderr);
    println!("{}", text(&o));
    // The program's own behaviour is unchanged.
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    assert_eq!(String::from_utf8_lossy(&o.stdout), "drew 40 frames\n");
    let total: Vec<&str> = err
        .lines()
        .filter(|l| l.starts_with("softgl hud: total: "))
        .collect();
    assert_eq!(total.len(), 1, "one summary at exit:\n{err}");
    assert!(
        total[0].starts_with("softgl hud: total: 40 frames in ")
            && total[0].contains(" fps, frame ")
            && total[0].ends_with(" ms median"),
        "{}",
        total[0]
    );
    // Every line on stderr is the HUD's.
    assert!(err.lines().all(|l| l.starts_with("softgl hud: ")), "{err}");
}

#[test]
fn without_the_variable_nothing_is_printed() {
    let Some(bin) = program() else { return };
    for hud in [None, Some(""), Some("cpu")] {
        let mut c = Command::new(&bin);
        c.arg("5");
        match hud {
            Some(v) => c.env("SOFTGL_HUD", v),
            None => c.env_remove("SOFTGL_HUD"),
        };
        let o = c.output().expect("run hud_frames");
        assert_eq!(o.status.code(), Some(3));
        assert!(o.stderr.is_empty(), "SOFTGL_HUD={hud:?}: {}", text(&o));
    }
}

#[test]
fn hud_summary_comes_before_softgl_frames_ends_the_program() {
    let Some(bin) = program() else { return };
    let o = Command::new(&bin)
        .arg("40")
        .env("SOFTGL_HUD", "fps")
        .env("SOFTGL_FRAMES", "7")
        .output()
        .expect("run hud_frames");
    let err = String::from_utf8_lossy(&o.stderr);
    // SOFTGL_FRAMES ends the process with 0 after frame 7, the summary printed first.
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(err.contains("softgl hud: total: 7 frames in "), "{err}");
}
