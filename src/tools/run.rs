//! `softgl run [--frames N] [--dump DIR] -- PROGRAM ARGS…`: run any program with softgl
//! in place of Mesa's libGL, libOSMesa and libGLU.
//!
//! The runner makes a folder where every Mesa library name is a symlink to softgl
//! (`lecture::LIBRARY_NAMES`), puts it first on `LD_LIBRARY_PATH` (programs linked with
//! `-lGL` find softgl by name) and preloads its `libGL.so.1` (programs whose rpath
//! names Mesa's folder, or that `dlopen` a GL library, still reach softgl: the preloaded
//! symbols come first, and softgl's `dlopen` answers Mesa's names with itself).
//!
//! `--dump DIR` and `--frames N` are passed to the library as `SOFTGL_DUMP_DIR` and
//! `SOFTGL_FRAMES` (see `glx::dump` for what a frame is): every presented frame goes to
//! `DIR/frame-00001.png`, …, and the library ends the program with status 0 right after
//! frame N. The runner exits with the program's status (128 + the signal when killed).

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

/// What `softgl run` was asked to do.
#[derive(Debug, Default, PartialEq)]
pub struct Options {
    pub frames: Option<u64>,
    pub dump: Option<PathBuf>,
    /// The program and its arguments.
    pub command: Vec<OsString>,
}

pub const USAGE: &str = "usage: softgl run [--frames N] [--dump DIR] [--] PROGRAM [ARGS...]
Runs PROGRAM with softgl in place of Mesa's libGL.so.1, libOSMesa.so.8 and libGLU.so.1
(a folder of those names first on LD_LIBRARY_PATH, and softgl's libGL.so.1 preloaded).
  --dump DIR   write every presented frame as DIR/frame-00001.png, ... (DIR is made;
               frame-*.png files already in it are removed first). A frame is a
               glXSwapBuffers of a double-buffered window; a glFlush/glFinish showing a
               single-buffered window (or a front-buffer drawing); a glFlush/glFinish of
               an OSMesa context.
  --frames N   end the program, with exit status 0, right after its Nth frame.
The exit status is the program's.";

/// Parse the arguments after `run`.
pub fn parse(args: &[OsString]) -> Result<Options, String> {
    let mut o = Options::default();
    let mut i = 0;
    while i < args.len() {
        let a = args[i].to_string_lossy();
        let value = |i: usize| {
            args.get(i + 1)
                .cloned()
                .ok_or_else(|| format!("{a} needs a value"))
        };
        match a.as_ref() {
            "--frames" => {
                let v = value(i)?;
                i += 1;
                let n = v
                    .to_str()
                    .and_then(|s| s.parse::<u64>().ok())
                    .filter(|&n| n > 0)
                    .ok_or_else(|| format!("--frames takes a count above 0, not {v:?}"))?;
                o.frames = Some(n);
            }
            "--dump" => {
                o.dump = Some(PathBuf::from(value(i)?));
                i += 1;
            }
            "--" => {
                o.command = args[i + 1..].to_vec();
                break;
            }
            s if s.starts_with('-') && o.command.is_empty() => {
                return Err(format!("unknown option {s:?} for run (try --help)"));
            }
            _ => {
                o.command = args[i..].to_vec();
                break;
            }
        }
        i += 1;
    }
    if o.command.is_empty() {
        return Err(format!("run needs a program\n{USAGE}"));
    }
    Ok(o)
}

/// `dir` first in a colon-separated path variable's existing value.
fn prepend(var: &str, dir: &Path) -> OsString {
    let mut v = OsString::from(dir);
    if let Some(old) = std::env::var_os(var).filter(|o| !o.is_empty()) {
        v.push(":");
        v.push(old);
    }
    v
}

/// Remove `frame-NNNNN.png` files a previous run left in `dir`.
fn clear_frames(dir: &Path) -> Result<(), String> {
    let rd = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for e in rd.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let digits = name
            .strip_prefix("frame-")
            .and_then(|n| n.strip_suffix(".png"));
        if digits.is_some_and(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit())) {
            std::fs::remove_file(e.path()).map_err(|e| format!("{name}: {e}"))?;
        }
    }
    Ok(())
}

/// Run the program on softgl (the library at `lib`); its exit status.
pub fn run(lib: &Path, o: &Options) -> Result<i32, String> {
    let names = std::env::temp_dir().join(format!("softgl-run-{}", std::process::id()));
    super::lecture::make_names(lib, &names)?;
    let mut c = Command::new(&o.command[0]);
    c.args(&o.command[1..])
        .env("LD_LIBRARY_PATH", prepend("LD_LIBRARY_PATH", &names))
        .env(
            "LD_PRELOAD",
            prepend("LD_PRELOAD", &names.join("libGL.so.1")),
        );
    if let Some(d) = &o.dump {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
        clear_frames(d)?;
        let abs = d
            .canonicalize()
            .map_err(|e| format!("{}: {e}", d.display()))?;
        c.env("SOFTGL_DUMP_DIR", abs);
    } else {
        c.env_remove("SOFTGL_DUMP_DIR");
    }
    match o.frames {
        Some(n) => c.env("SOFTGL_FRAMES", n.to_string()),
        None => c.env_remove("SOFTGL_FRAMES"),
    };
    let status = c.status();
    let _ = std::fs::remove_dir_all(&names);
    let status = status.map_err(|e| format!("{}: {e}", o.command[0].to_string_lossy()))?;
    use std::os::unix::process::ExitStatusExt;
    Ok(status
        .code()
        .unwrap_or_else(|| 128 + status.signal().unwrap_or(0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(v: &[&str]) -> Vec<OsString> {
        v.iter().map(OsString::from).collect()
    }

    #[test]
    fn parses_options_and_the_program() {
        let o = parse(&args(&[
            "--frames", "3", "--dump", "d", "--", "prog", "--frames",
        ]))
        .unwrap();
        assert_eq!(o.frames, Some(3));
        assert_eq!(o.dump, Some(PathBuf::from("d")));
        assert_eq!(o.command, args(&["prog", "--frames"]));
        // Without `--` the first word that is no option starts the program.
        let o = parse(&args(&["glxgears", "-info"])).unwrap();
        assert_eq!((o.frames, o.command), (None, args(&["glxgears", "-info"])));
        for bad in [
            &["--frames", "0", "p"][..],
            &["--frames", "x", "p"],
            &["--frames"],
            &["--bogus", "p"],
            &["--dump", "d"],
            &["--"],
        ] {
            assert!(parse(&args(bad)).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn clears_only_frame_files() {
        let d = std::env::temp_dir().join(format!("softgl-run-test-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        for f in [
            "frame-00001.png",
            "frame-12.png",
            "frame-.png",
            "frame-1.ppm",
            "a.png",
        ] {
            std::fs::write(d.join(f), b"x").unwrap();
        }
        clear_frames(&d).unwrap();
        let mut left: Vec<String> = std::fs::read_dir(&d)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        left.sort();
        assert_eq!(left, ["a.png", "frame-.png", "frame-1.ppm"]);
        std::fs::remove_dir_all(&d).unwrap();
    }
}
