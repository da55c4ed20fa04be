//! Helpers for tests that run C programs under an Xvfb of their own: where the build
//! is, compiling a program once per run, and the server (tests/glut.rs, glx.rs, mujoco.rs
//! and piglit.rs).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `target/<profile>`, where cargo put libsoftgl.so.
pub fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    exe.parent()
        .and_then(Path::parent)
        .expect("test executable in target/<profile>/deps")
        .to_path_buf()
}

/// The freshly built library: cargo refreshes deps/libsoftgl.so, not always the copy
/// beside it, so the newer of the two.
pub fn library() -> PathBuf {
    let d = profile_dir();
    [d.join("libsoftgl.so"), d.join("deps/libsoftgl.so")]
        .into_iter()
        .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
        .max_by_key(|(t, _)| *t)
        .map(|(_, p)| p)
        .expect("libsoftgl.so built")
}

pub fn build_dir(name: &str) -> PathBuf {
    let d = profile_dir().join(name);
    std::fs::create_dir_all(&d).expect("mkdir build dir");
    d
}

/// libglvnd's vendor file for Mesa's EGL: the reference of the EGL and ES tests.
pub const MESA_EGL_VENDOR: &str = "/usr/share/glvnd/egl_vendor.d/50_mesa.json";

/// A names folder for softgl (`lecture::make_names`) at `dir`/names.
pub fn names_in(dir: &Path) -> PathBuf {
    let d = dir.join("names");
    softgl::tools::lecture::make_names(&library(), &d).expect("names folder");
    d
}

pub fn have(tool: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {tool}")])
        .output()
        .is_ok_and(|o| o.status.success())
}

pub fn skip(why: &str) {
    println!("SKIPPED: {why}");
}

/// `cc -O1 src -o dir/out args…` (src relative to the repository), or the compiler's
/// complaint. Each `out` is built once per run: parallel tests share it.
pub fn cc(dir: &Path, src: &str, out: &str, args: &[&str]) -> Result<PathBuf, String> {
    type Built = std::collections::HashMap<PathBuf, Result<PathBuf, String>>;
    static BUILT: Mutex<Option<Built>> = Mutex::new(None);
    let out = dir.join(out);
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    let built = built.get_or_insert_with(Default::default);
    if let Some(r) = built.get(&out) {
        return r.clone();
    }
    let r = Command::new("cc")
        .arg("-O1")
        .arg(repo().join(src))
        .arg("-o")
        .arg(&out)
        .args(args)
        .output()
        .map_err(|e| format!("cc: {e}"))
        .and_then(|o| {
            if o.status.success() {
                Ok(out.clone())
            } else {
                Err(String::from_utf8_lossy(&o.stderr).into_owned())
            }
        });
    built.insert(out, r.clone());
    r
}

pub fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

// ---- an Xvfb of our own ----

pub struct Xvfb {
    child: Child,
    pub display: String,
}

impl Xvfb {
    /// Start `Xvfb :N -screen 0 640x480x24 extra…` on a free display number.
    pub fn start(extra: &[&str]) -> Option<Xvfb> {
        Xvfb::start_screen("640x480x24", extra)
    }

    /// `start` with a screen of `screen` (WxHxD). The server runs with `-noreset`: without
    /// it, it resets when its last client leaves, and a program connecting during the
    /// reset fails with "couldn't open display". It is returned once it answers a
    /// client (`xdpyinfo`), not merely once its socket exists.
    pub fn start_screen(screen: &str, extra: &[&str]) -> Option<Xvfb> {
        if !have("Xvfb") {
            skip("Xvfb is not installed (apt-get install xvfb)");
            return None;
        }
        // Parallel tests of this binary pick numbers one at a time.
        static PICK: Mutex<u32> = Mutex::new(0);
        let mut next = PICK.lock().unwrap_or_else(|e| e.into_inner());
        let base = 200 + (std::process::id() % 300) * 10;
        for _ in 0..40 {
            let n = base + *next;
            *next += 1;
            let sock = PathBuf::from(format!("/tmp/.X11-unix/X{n}"));
            if sock.exists() || Path::new(&format!("/tmp/.X{n}-lock")).exists() {
                continue;
            }
            let mut child = Command::new("Xvfb")
                .arg(format!(":{n}"))
                .args(["-screen", "0", screen, "-nolisten", "tcp", "-noreset"])
                .args(extra)
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .spawn()
                .ok()?;
            let t = Instant::now();
            while t.elapsed() < Duration::from_secs(10) {
                if let Ok(Some(_)) = child.try_wait() {
                    break; // lost a race for the number: try the next
                }
                if sock.exists() && answers(&format!(":{n}")) {
                    return Some(Xvfb {
                        child,
                        display: format!(":{n}"),
                    });
                }
                std::thread::sleep(Duration::from_millis(50));
            }
            let _ = child.kill();
            let _ = child.wait();
        }
        panic!("could not start Xvfb on any display number");
    }

    /// Whether the server still answers a client (tests that run many programs may
    /// check between them).
    pub fn ready(&self) -> bool {
        answers(&self.display)
    }

    pub fn command(&self, program: &Path) -> Command {
        let mut c = Command::new(program);
        c.env("DISPLAY", &self.display)
            .env_remove("LD_PRELOAD")
            .env_remove("LD_LIBRARY_PATH");
        c
    }

    /// Run until exit, or kill after `limit`; (output, whether it was still running).
    /// Output goes through files: a pipe nobody reads would stall a chatty program.
    pub fn run(&self, mut c: Command, limit: Duration) -> (Output, bool) {
        static RUNS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let k = RUNS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        let (out, err) = (
            build_dir("x_runs").join(format!("run{}-{k}.out", self.display[1..].to_owned())),
            build_dir("x_runs").join(format!("run{}-{k}.err", self.display[1..].to_owned())),
        );
        let mut child = c
            .stdout(std::fs::File::create(&out).expect("stdout file"))
            .stderr(std::fs::File::create(&err).expect("stderr file"))
            .spawn()
            .expect("spawn");
        let t = Instant::now();
        let mut killed = false;
        while child.try_wait().expect("wait").is_none() {
            if t.elapsed() > limit {
                let _ = child.kill();
                killed = true;
                break;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        let status = child.wait().expect("wait");
        let o = Output {
            status,
            stdout: std::fs::read(&out).unwrap_or_default(),
            stderr: std::fs::read(&err).unwrap_or_default(),
        };
        (o, killed)
    }
}

/// Whether the X server on `display` completes a connection: `xdpyinfo` when it is
/// installed (x11-utils), else a connect to its socket.
fn answers(display: &str) -> bool {
    if have("xdpyinfo") {
        return Command::new("xdpyinfo")
            .args(["-display", display])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
    }
    std::os::unix::net::UnixStream::connect(format!("/tmp/.X11-unix/X{}", &display[1..])).is_ok()
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        // SIGTERM lets the server remove its socket and lock file.
        // SAFETY: kill(2) on the pid of our own child, which has not been reaped.
        unsafe { libc::kill(self.child.id() as libc::pid_t, libc::SIGTERM) };
        let t = Instant::now();
        while matches!(self.child.try_wait(), Ok(None)) && t.elapsed() < Duration::from_secs(5) {
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
