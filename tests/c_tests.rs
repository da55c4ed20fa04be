//! C tests: the lecture's programs (`examples/*.c`) compiled with the system C
//! compiler against softgl, rendered, and compared with Mesa.
//!
//! * The library is `target/<profile>/libsoftgl.so` (cargo builds the cdylib for
//!   integration tests), or `SOFTGL_LIB`. With `SOFTGL_LIB` pointing at Mesa's
//!   `libOSMesa.so.8` Mesa stands in for softgl (its GLU then comes from the
//!   system): every image must then equal its golden exactly — a check of the
//!   harness itself.
//! * A names folder `target/<profile>/softgl-names/` holds `libOSMesa.so.8`,
//!   `libGL.so.1`, `libGLU.so.1` (and the `.so` link names) all naming the library.
//! * Three ways to reach softgl are tested: linked through the names folder; by
//!   `LD_PRELOAD` into the program built against Mesa; and `c_tests/one_copy.c`
//!   (one mapped copy, one pointer per function) by every route.
//! * Goldens are Mesa 22.3 llvmpipe renders in `c_tests/goldens/`; thresholds and
//!   Mesa's own spread (llvmpipe vs softpipe) are in `c_tests/manifest.txt`. When
//!   Mesa's OSMesa is installed it is also rendered live and reported.
//! * `SOFTGL_REGEN_GOLDENS=1` (see `c_tests/regen_goldens.sh`) rewrites the goldens
//!   and the spread columns from live Mesa.
//!
//! Outputs: `target/<profile>/c_tests_report.md`, images in `target/<profile>/c_tests_out/`.

#[path = "common/c_manifest.rs"]
mod manifest;

use manifest::{Entry, Manifest};
use softgl::tools::images::{Diff, Img, fmt_psnr};
use std::collections::{BTreeMap, BTreeSet};
use std::ffi::{CString, OsString};
use std::fmt::Write as _;
use std::fs::{self, File};
use std::os::unix::ffi::OsStrExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

// ---------------------------------------------------------------------------------
// Where things are
// ---------------------------------------------------------------------------------

struct Paths {
    repo: PathBuf,
    /// `target/<profile>`.
    profile: PathBuf,
    /// Binaries and raw PPM output.
    build: PathBuf,
    /// Images for people to look at.
    out: PathBuf,
}

fn paths() -> &'static Paths {
    static P: OnceLock<Paths> = OnceLock::new();
    P.get_or_init(|| {
        let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        // The test executable is target/<profile>/deps/c_tests-<hash>.
        let exe = std::env::current_exe().expect("current_exe");
        let profile = exe
            .parent()
            .and_then(Path::parent)
            .expect("test executable in target/<profile>/deps")
            .to_path_buf();
        let build = profile.join("c_tests_build");
        let out = profile.join("c_tests_out");
        for d in [&build, &out] {
            fs::create_dir_all(d).unwrap_or_else(|e| panic!("mkdir {}: {e}", d.display()));
        }
        Paths {
            repo,
            profile,
            build,
            out,
        }
    })
}

/// The lecture programs: every `examples/*.c`, sorted.
fn programs() -> Vec<String> {
    let dir = paths().repo.join("examples");
    let mut v: Vec<String> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "c").then(|| p.file_stem().unwrap().to_string_lossy().into_owned())
        })
        .collect();
    v.sort();
    v
}

fn example_src(name: &str) -> PathBuf {
    paths().repo.join("examples").join(format!("{name}.c"))
}

fn one_copy_src() -> PathBuf {
    paths().repo.join("c_tests/one_copy.c")
}

fn golden_path(name: &str) -> PathBuf {
    paths().repo.join(format!("c_tests/goldens/{name}.png"))
}

fn manifest_path() -> PathBuf {
    paths().repo.join("c_tests/manifest.txt")
}

fn regen_requested() -> bool {
    std::env::var("SOFTGL_REGEN_GOLDENS").is_ok_and(|v| !v.is_empty() && v != "0")
}

// ---------------------------------------------------------------------------------
// The library under test and its names folder
// ---------------------------------------------------------------------------------

struct Softgl {
    /// Canonical path of the library.
    lib: PathBuf,
    /// Mesa (or another library without GLU) standing in for softgl.
    stand_in: bool,
    names: PathBuf,
    /// `-I<repo>/include` when softgl's headers are on this branch.
    cflags: Vec<String>,
    notes: Vec<String>,
    /// What one_copy looks for in mapped file names, e.g. "libsoftgl.so".
    needle: String,
}

const LINK_NAMES: [&str; 6] = [
    "libOSMesa.so.8",
    "libOSMesa.so",
    "libGL.so.1",
    "libGL.so",
    "libGLU.so.1",
    "libGLU.so",
];

fn softgl() -> &'static Softgl {
    static S: OnceLock<Result<Softgl, String>> = OnceLock::new();
    match S.get_or_init(find_softgl) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    }
}

fn find_softgl() -> Result<Softgl, String> {
    let p = paths();
    let overridden = std::env::var_os("SOFTGL_LIB").map(PathBuf::from);
    // `cargo test` builds the cdylib next to the test executable, in deps/; it does
    // not refresh target/<profile>/libsoftgl.so, which only `cargo build` writes (and
    // which goes stale under `cargo test`), so deps/ comes first.
    let built = [
        p.profile.join("deps/libsoftgl.so"),
        p.profile.join("libsoftgl.so"),
    ];
    let lib = match &overridden {
        Some(l) => l.clone(),
        None => built
            .iter()
            .find(|l| l.exists())
            .unwrap_or(&built[0])
            .clone(),
    };
    if !lib.exists() {
        return Err(match overridden {
            Some(_) => format!("SOFTGL_LIB={} does not exist", lib.display()),
            None => format!(
                "softgl's library not found (looked for {} and {}). `cargo test` builds \
                 it when Cargo.toml's [lib] has crate-type = [\"cdylib\", \"rlib\"]; \
                 or point SOFTGL_LIB at a libsoftgl.so",
                built[0].display(),
                built[1].display()
            ),
        });
    }
    let lib = lib
        .canonicalize()
        .map_err(|e| format!("{}: {e}", lib.display()))?;
    let mut notes = vec![format!("library: {}", lib.display())];

    // A library without GLU can only be a stand-in (Mesa's libOSMesa): take GLU from
    // the system for it. softgl itself must carry GLU, so no fallback without SOFTGL_LIB.
    let stand_in = overridden.is_some() && !exports(&lib, "gluPerspective");
    let system_glu = if stand_in {
        let glu = system_glu().ok_or(
            "SOFTGL_LIB has no GLU (a stand-in such as Mesa's libOSMesa) and no system \
             libGLU.so.1 was found to go with it",
        )?;
        notes.push(format!(
            "STAND-IN MODE: {} has no gluPerspective; libGLU.so.1 in the names folder is {}",
            lib.display(),
            glu.display()
        ));
        Some(glu)
    } else {
        None
    };

    let names = p.profile.join(if stand_in {
        "softgl-names-standin"
    } else {
        "softgl-names"
    });
    fs::create_dir_all(&names).map_err(|e| format!("mkdir {}: {e}", names.display()))?;
    // The linker records the soname, so the folder must answer to it as well.
    let soname = if stand_in {
        None
    } else {
        Some("libsoftgl.so.1")
    };
    for name in LINK_NAMES.iter().copied().chain(soname) {
        let target = match &system_glu {
            Some(glu) if name.starts_with("libGLU") => glu.clone(),
            _ => lib.clone(),
        };
        replace_symlink(&target, &names.join(name))?;
    }
    notes.push(format!(
        "names folder: {} ({}{} -> the library)",
        names.display(),
        LINK_NAMES.join(", "),
        soname.map_or(String::new(), |s| format!(", {s} (the soname ld records)"))
    ));

    let include = p.repo.join("include");
    let mut cflags = Vec::new();
    if include.join("GL/gl.h").exists() {
        let have: Vec<&str> = ["gl.h", "glu.h", "osmesa.h"]
            .into_iter()
            .filter(|h| include.join("GL").join(h).exists())
            .collect();
        notes.push(format!(
            "headers: softgl's include/GL/{{{}}}, the rest from the system",
            have.join(",")
        ));
        cflags.push(format!("-I{}", include.display()));
    } else {
        notes.push(
            "headers: include/GL/gl.h is not on this branch yet: compiling against the \
             system's GL headers"
                .into(),
        );
    }

    let file = lib.file_name().unwrap().to_string_lossy().into_owned();
    let needle = match file.find(".so") {
        Some(i) => file[..i + 3].to_string(),
        None => file,
    };
    Ok(Softgl {
        lib,
        stand_in,
        names,
        cflags,
        notes,
        needle,
    })
}

/// Whether the shared library at `lib` defines `sym` (loaded locally to ask).
fn exports(lib: &Path, sym: &str) -> bool {
    let path = CString::new(lib.as_os_str().as_bytes()).unwrap();
    let sym = CString::new(sym).unwrap();
    // SAFETY: both strings are NUL-terminated and outlive the calls; the handle is
    // only used for the lookup and deliberately never closed (unloading a library
    // that pulls in LLVM can crash at exit).
    unsafe {
        let h = libc::dlopen(path.as_ptr(), libc::RTLD_LAZY | libc::RTLD_LOCAL);
        !h.is_null() && !libc::dlsym(h, sym.as_ptr()).is_null()
    }
}

fn system_glu() -> Option<PathBuf> {
    let mut dirs = Vec::new();
    if let Ok(o) = Command::new("pkg-config")
        .args(["--variable=libdir", "glu"])
        .output()
    {
        dirs.push(PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    }
    dirs.extend(
        ["/usr/lib/x86_64-linux-gnu", "/usr/lib64", "/usr/lib"]
            .iter()
            .map(PathBuf::from),
    );
    dirs.into_iter()
        .map(|d| d.join("libGLU.so.1"))
        .find(|p| p.exists())
        .and_then(|p| p.canonicalize().ok())
}

fn replace_symlink(target: &Path, link: &Path) -> Result<(), String> {
    if fs::read_link(link).ok().as_deref() == Some(target) {
        return Ok(());
    }
    softgl::tools::lecture::link_atomically(target, link)
}

// ---------------------------------------------------------------------------------
// Mesa, when installed
// ---------------------------------------------------------------------------------

/// `pkg-config --cflags --libs osmesa glu`, when Mesa's OSMesa and GLU are installed.
fn mesa_flags() -> Option<&'static Vec<String>> {
    static F: OnceLock<Option<Vec<String>>> = OnceLock::new();
    F.get_or_init(|| {
        let o = Command::new("pkg-config")
            .args(["--cflags", "--libs", "osmesa", "glu"])
            .output()
            .ok()?;
        o.status.success().then(|| {
            String::from_utf8_lossy(&o.stdout)
                .split_whitespace()
                .map(String::from)
                .collect()
        })
    })
    .as_ref()
}

struct MesaRuns {
    bins: BTreeMap<String, Result<PathBuf, String>>,
    llvmpipe: BTreeMap<String, Result<Img, String>>,
    softpipe: BTreeMap<String, Result<Img, String>>,
    /// Problems while regenerating (only with SOFTGL_REGEN_GOLDENS).
    regen_errors: Vec<String>,
}

/// Every program built against Mesa and rendered with llvmpipe and softpipe, or None
/// without Mesa. With SOFTGL_REGEN_GOLDENS this also rewrites goldens and manifest.
fn mesa_runs() -> Option<&'static MesaRuns> {
    static M: OnceLock<Option<MesaRuns>> = OnceLock::new();
    M.get_or_init(|| {
        let flags = mesa_flags()?;
        let p = paths();
        let names = programs();
        let bins: BTreeMap<_, _> = par_map(&names, |n| {
            let bin = p.build.join(format!("{n}.mesa"));
            let mut post = flags.clone();
            post.push("-lm".into());
            (n.clone(), cc(&example_src(n), &bin, &[], &post))
        })
        .into_iter()
        .collect();
        let jobs: Vec<(String, &str)> = names
            .iter()
            .flat_map(|n| [(n.clone(), "llvmpipe"), (n.clone(), "softpipe")])
            .collect();
        let rendered = par_map(&jobs, |(n, driver)| {
            let img = bins[n].clone().and_then(|bin| {
                render(
                    &bin,
                    &format!("{n}.{driver}"),
                    &[("GALLIUM_DRIVER", (*driver).into())],
                )
            });
            if let Ok(i) = &img {
                let _ = i.save_png(&p.out.join(format!("{n}.{driver}.png")));
            }
            (n.clone(), *driver, img)
        });
        let (mut llvmpipe, mut softpipe) = (BTreeMap::new(), BTreeMap::new());
        for (n, driver, img) in rendered {
            if driver == "llvmpipe" {
                &mut llvmpipe
            } else {
                &mut softpipe
            }
            .insert(n, img);
        }
        let mut runs = MesaRuns {
            bins,
            llvmpipe,
            softpipe,
            regen_errors: Vec::new(),
        };
        if regen_requested() {
            runs.regen_errors = regenerate(&names, &runs);
        }
        Some(runs)
    })
    .as_ref()
}

/// Writes goldens from llvmpipe and the llvmpipe-vs-softpipe spread into the manifest,
/// keeping thresholds and whys. Returns what went wrong.
fn regenerate(names: &[String], runs: &MesaRuns) -> Vec<String> {
    let mut errors = Vec::new();
    let old = fs::read_to_string(manifest_path())
        .map_err(|e| e.to_string())
        .and_then(|t| Manifest::parse(&t));
    let old = match old {
        Ok(m) => m,
        Err(e) => {
            println!("regen: starting a new manifest ({e})");
            Manifest::default()
        }
    };
    let mut new = Manifest {
        header: old.header.clone(),
        entries: Vec::new(),
    };
    fs::create_dir_all(paths().repo.join("c_tests/goldens")).unwrap();
    println!("\nregenerated (llvmpipe vs softpipe: max / >2 / >8 / PSNR):");
    for n in names {
        let (l, s) = (&runs.llvmpipe[n], &runs.softpipe[n]);
        let (l, s) = match (l, s) {
            (Ok(l), Ok(s)) => (l, s),
            (l, s) => {
                for (d, r) in [("llvmpipe", l), ("softpipe", s)] {
                    if let Err(e) = r {
                        errors.push(format!("{n} on {d}: {e}"));
                    }
                }
                if let Some(e) = old.get(n) {
                    new.entries.push(e.clone()); // keep what we had
                }
                continue;
            }
        };
        if let Err(e) = l.save_png(&golden_path(n)) {
            errors.push(e);
        }
        let spread = match Diff::between(l, s) {
            Ok(d) => d,
            Err(e) => {
                errors.push(format!("{n}: llvmpipe vs softpipe: {e}"));
                continue;
            }
        };
        let entry = match old.get(n) {
            Some(e) => Entry {
                spread: manifest::written(&spread),
                ..e.clone()
            },
            None => Entry {
                name: n.clone(),
                limit: manifest::initial_limit(&spread),
                spread: manifest::written(&spread),
                why: None,
            },
        };
        println!("  {n:<16} {spread}");
        new.entries.push(entry);
    }
    for e in &old.entries {
        if !names.contains(&e.name) {
            println!(
                "regen: dropping manifest line of {}: no examples/{}.c",
                e.name, e.name
            );
        }
    }
    if let Err(e) = fs::write(manifest_path(), new.render()) {
        errors.push(format!("writing {}: {e}", manifest_path().display()));
    }
    errors
}

fn load_manifest() -> Result<Manifest, String> {
    if regen_requested() {
        let _ = mesa_runs(); // rewrites the manifest first
    }
    let path = manifest_path();
    let text = fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    Manifest::parse(&text)
}

// ---------------------------------------------------------------------------------
// Compiling and running C programs
// ---------------------------------------------------------------------------------

/// Every symbol some program failed to link with, for the report.
static UNDEFINED: Mutex<BTreeSet<String>> = Mutex::new(BTreeSet::new());

/// `cc -O1 <pre> <src> -o <out> <post>`; on failure a short account of why.
fn cc(src: &Path, out: &Path, pre: &[String], post: &[String]) -> Result<PathBuf, String> {
    let o = Command::new("cc")
        .arg("-O1")
        .args(pre)
        .arg(src)
        .arg("-o")
        .arg(out)
        .args(post)
        .output()
        .map_err(|e| format!("cannot run cc (is a C compiler on PATH?): {e}"))?;
    if o.status.success() {
        return Ok(out.to_path_buf());
    }
    let err = String::from_utf8_lossy(&o.stderr);
    let mut undefined: Vec<&str> = err
        .lines()
        .filter_map(|l| {
            l.split_once("undefined reference to `")?
                .1
                .split('\'')
                .next()
        })
        .collect();
    undefined.sort_unstable();
    undefined.dedup();
    if !undefined.is_empty() {
        let mut all = UNDEFINED.lock().unwrap_or_else(|e| e.into_inner());
        all.extend(undefined.iter().map(|u| u.to_string()));
        let shown = undefined
            .iter()
            .take(12)
            .copied()
            .collect::<Vec<_>>()
            .join(", ");
        let more = if undefined.len() > 12 { ", ..." } else { "" };
        return Err(format!(
            "link failed: {} undefined symbols: {shown}{more}",
            undefined.len()
        ));
    }
    Err(format!("cc failed: {}", tail(&err, 1200)))
}

fn tail(s: &str, n: usize) -> String {
    let s = s.trim();
    match s.char_indices().rev().nth(n) {
        Some((i, _)) => format!("...{}", &s[i..]),
        None => s.to_string(),
    }
}

fn timeout() -> Duration {
    let secs = std::env::var("SOFTGL_CTEST_TIMEOUT")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(120);
    Duration::from_secs(secs)
}

struct Ran {
    ok: bool,
    status: String,
    stdout: String,
    stderr: String,
}

/// Runs `bin args` with a clean loader environment plus `env`; output kept in files
/// named after `tag` so a hung or crashing program is easy to inspect.
fn run(bin: &Path, args: &[&Path], env: &[(&str, OsString)], tag: &str) -> Result<Ran, String> {
    let build = &paths().build;
    let (out_path, err_path) = (
        build.join(format!("{tag}.stdout")),
        build.join(format!("{tag}.stderr")),
    );
    let mut cmd = Command::new(bin);
    cmd.args(args)
        .stdin(Stdio::null())
        .stdout(File::create(&out_path).map_err(|e| e.to_string())?)
        .stderr(File::create(&err_path).map_err(|e| e.to_string())?);
    for v in [
        "LD_PRELOAD",
        "LD_LIBRARY_PATH",
        "GALLIUM_DRIVER",
        "LIBGL_ALWAYS_SOFTWARE",
    ] {
        cmd.env_remove(v);
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    let mut child = cmd
        .spawn()
        .map_err(|e| format!("cannot start {}: {e}", bin.display()))?;
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s;
        }
        if start.elapsed() > timeout() {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!(
                "timed out after {:?} (SOFTGL_CTEST_TIMEOUT to change)",
                timeout()
            ));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let read = |p: &Path| String::from_utf8_lossy(&fs::read(p).unwrap_or_default()).into_owned();
    let status_text = match (
        status.code(),
        std::os::unix::process::ExitStatusExt::signal(&status),
    ) {
        (Some(c), _) => format!("exit status {c}"),
        (None, Some(sig)) => format!("killed by signal {sig}"),
        _ => format!("{status}"),
    };
    Ok(Ran {
        ok: status.success(),
        status: status_text,
        stdout: read(&out_path),
        stderr: read(&err_path),
    })
}

/// Runs a lecture program, which writes its picture to argv[1].
fn render(bin: &Path, tag: &str, env: &[(&str, OsString)]) -> Result<Img, String> {
    let ppm = paths().build.join(format!("{tag}.ppm"));
    let _ = fs::remove_file(&ppm);
    let ran = run(bin, &[&ppm], env, tag)?;
    if !ran.ok {
        return Err(format!(
            "{}; stderr: {}",
            ran.status,
            tail(&ran.stderr, 600)
        ));
    }
    let bytes = fs::read(&ppm).map_err(|e| format!("no picture written ({e})"))?;
    Img::from_ppm(&bytes)
}

/// Maps `f` over `items` on as many threads as there are cores, keeping order.
fn par_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = std::thread::available_parallelism()
        .map_or(2, |n| n.get())
        .min(items.len())
        .max(1);
    let next = AtomicUsize::new(0);
    let mut out: Vec<(usize, R)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        let Some(item) = items.get(i) else { break };
                        mine.push((i, f(item)));
                    }
                    mine
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("worker panicked"))
            .collect()
    });
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, r)| r).collect()
}

/// Flags to link through the names folder.
fn names_link_flags(s: &Softgl, extra: &[&str]) -> Vec<String> {
    let mut v = vec![
        format!("-L{}", s.names.display()),
        "-lOSMesa".into(),
        "-lGLU".into(),
        "-lGL".into(),
    ];
    v.extend(extra.iter().map(|e| e.to_string()));
    v.push(format!("-Wl,-rpath,{}", s.names.display()));
    v
}

// ---------------------------------------------------------------------------------
// Rendering everything through softgl, and the report
// ---------------------------------------------------------------------------------

struct Row {
    name: String,
    golden: Result<Img, String>,
    entry: Option<Entry>,
    linked: Result<Img, String>,
    preload: Option<Result<Img, String>>,
}

struct Results {
    rows: Vec<Row>,
    /// Per program, why it fails (linked through the names folder).
    linked_failures: Vec<String>,
    /// The same under LD_PRELOAD (None: Mesa not installed).
    preload_failures: Option<Vec<String>>,
}

fn results() -> &'static Results {
    static R: OnceLock<Results> = OnceLock::new();
    R.get_or_init(compute_results)
}

fn compute_results() -> Results {
    let s = softgl();
    let p = paths();
    let mesa = mesa_runs();
    let manifest = load_manifest();
    let names = programs();
    let _ = one_copy_bins(); // so the report's list of missing symbols includes its needs

    let rendered = par_map(&names, |n| {
        let bin = p.build.join(format!("{n}.softgl"));
        let linked = cc(
            &example_src(n),
            &bin,
            &s.cflags,
            &names_link_flags(s, &["-lm"]),
        )
        .and_then(|bin| {
            render(
                &bin,
                &format!("{n}.softgl"),
                &[("GALLIUM_DRIVER", "llvmpipe".into())],
            )
        });
        let preload = mesa.map(|m| {
            m.bins[n].clone().and_then(|bin| {
                render(
                    &bin,
                    &format!("{n}.preload"),
                    &[
                        ("LD_PRELOAD", s.lib.clone().into()),
                        ("GALLIUM_DRIVER", "llvmpipe".into()),
                    ],
                )
            })
        });
        (linked, preload)
    });

    let mut rows = Vec::new();
    let mut linked_failures = Vec::new();
    let mut preload_failures = mesa.map(|_| Vec::new());
    for (n, (linked, preload)) in names.iter().zip(rendered) {
        let golden = Img::load_png(&golden_path(n))
            .map_err(|e| format!("{e} (make it with c_tests/regen_goldens.sh)"));
        let entry = manifest.as_ref().ok().and_then(|m| m.get(n)).cloned();
        let judge = |img: &Result<Img, String>| -> Vec<String> {
            let img = match img {
                Ok(i) => i,
                Err(e) => return vec![e.clone()],
            };
            let golden = match &golden {
                Ok(g) => g,
                Err(e) => return vec![e.clone()],
            };
            let Some(entry) = &entry else {
                return vec![match &manifest {
                    Ok(_) => format!("no line in {}", manifest_path().display()),
                    Err(e) => e.clone(),
                }];
            };
            match Diff::between(img, golden) {
                Ok(d) => manifest::violations(&d, &entry.limit),
                Err(e) => vec![format!("vs golden: {e}")],
            }
        };
        if let Ok(img) = &linked {
            let _ = img.save_png(&p.out.join(format!("{n}.png")));
            if let Some(d) = golden
                .as_ref()
                .ok()
                .and_then(|g| img.amplified_difference(g))
            {
                if d.rgb.iter().any(|&v| v != 0) {
                    let _ = d.save_png(&p.out.join(format!("{n}.diff.png")));
                } else {
                    let _ = fs::remove_file(p.out.join(format!("{n}.diff.png")));
                }
            }
        }
        let v = judge(&linked);
        if !v.is_empty() {
            linked_failures.push(format!("{n}: {}", v.join("; ")));
        }
        if let (Some(pre), Some(fails)) = (&preload, preload_failures.as_mut()) {
            let mut v = judge(pre);
            match (pre, &linked) {
                (Ok(a), Ok(b)) if a != b => {
                    let d = Diff::between(a, b).map_or_else(|e| e, |d| d.to_string());
                    v.push(format!("differs from the linked run ({d})"));
                    let _ = a.save_png(&p.out.join(format!("{n}.preload.png")));
                }
                (Ok(_), Err(_)) => v.push(
                    "the linked run failed, so nothing shows the preload reached softgl".into(),
                ),
                _ => {}
            }
            if !v.is_empty() {
                fails.push(format!("{n}: {}", v.join("; ")));
            }
        }
        rows.push(Row {
            name: n.clone(),
            golden,
            entry,
            linked,
            preload,
        });
    }

    let results = Results {
        rows,
        linked_failures,
        preload_failures,
    };
    let report = report(s, mesa, &results);
    println!("{report}");
    let path = p.profile.join("c_tests_report.md");
    if let Err(e) = fs::write(&path, &report) {
        println!("cannot write {}: {e}", path.display());
    }
    results
}

fn cell(a: Option<&Result<Img, String>>, b: Option<&Result<Img, String>>) -> String {
    match (a, b) {
        (Some(Ok(a)), Some(Ok(b))) => Diff::between(a, b).map_or_else(|e| e, |d| d.to_string()),
        (Some(Err(_)), _) | (_, Some(Err(_))) => "failed".into(),
        _ => "-".into(),
    }
}

fn report(s: &Softgl, mesa: Option<&MesaRuns>, r: &Results) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "# softgl C tests\n");
    for n in &s.notes {
        let _ = writeln!(t, "- {n}");
    }
    let _ = writeln!(
        t,
        "- live Mesa: {}",
        if mesa.is_some() {
            "installed (pkg-config osmesa glu): llvmpipe and softpipe rendered too"
        } else {
            "not installed: goldens only, no LD_PRELOAD run"
        }
    );
    let _ = writeln!(
        t,
        "- cells are max channel diff / % pixels off by >2 / % off by >8 / PSNR dB\n"
    );
    let _ = writeln!(
        t,
        "| program | softgl vs golden | limit | verdict | softgl vs llvmpipe | softgl vs softpipe | llvmpipe vs softpipe | llvmpipe vs golden | LD_PRELOAD |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|---|---|---|---|");
    for row in &r.rows {
        let n = &row.name;
        let golden = Some(&row.golden);
        let linked = Some(&row.linked);
        let (llvm, soft) = (mesa.map(|m| &m.llvmpipe[n]), mesa.map(|m| &m.softpipe[n]));
        let vs_golden = match (&row.linked, &row.golden) {
            (Err(e), _) => format!("**{}**", e.replace('|', "\\|").replace('\n', " ")),
            _ => cell(linked, golden),
        };
        let limit = row.entry.as_ref().map_or("no manifest line".into(), |e| {
            format!(
                "{} / {:.3}% / {:.3}% / {}",
                e.limit.max,
                e.limit.over2,
                e.limit.over8,
                fmt_psnr(e.limit.psnr)
            )
        });
        let failed = r
            .linked_failures
            .iter()
            .any(|f| f.starts_with(&format!("{n}:")));
        let preload = match (&row.preload, &r.preload_failures) {
            (None, _) => "-".to_string(),
            (Some(_), Some(f)) if f.iter().any(|f| f.starts_with(&format!("{n}:"))) => {
                "FAIL".into()
            }
            (Some(_), _) => "ok (same as linked)".into(),
        };
        let _ = writeln!(
            t,
            "| {n} | {vs_golden} | {limit} | {} | {} | {} | {} | {} | {preload} |",
            if failed { "FAIL" } else { "pass" },
            cell(linked, llvm),
            cell(linked, soft),
            cell(llvm, soft),
            cell(llvm, golden),
        );
    }
    if mesa.is_some_and(|m| {
        r.rows
            .iter()
            .any(|row| match (&m.llvmpipe[&row.name], &row.golden) {
                (Ok(l), Ok(g)) => l != g,
                _ => false,
            })
    }) {
        let _ = writeln!(
            t,
            "\nNote: live llvmpipe differs from some goldens: this Mesa (or CPU) is not the \
             one the goldens were made with; the goldens still rule."
        );
    }
    for (what, list) in [
        ("linked through the names folder", Some(&r.linked_failures)),
        ("under LD_PRELOAD", r.preload_failures.as_ref()),
    ] {
        if let Some(list) = list.filter(|l| !l.is_empty()) {
            let _ = writeln!(t, "\nFailures, {what}:");
            for f in list {
                let _ = writeln!(t, "- {f}");
            }
        }
    }
    let undefined = UNDEFINED.lock().unwrap_or_else(|e| e.into_inner());
    if !undefined.is_empty() {
        let list: Vec<&str> = undefined.iter().map(String::as_str).collect();
        let _ = writeln!(
            t,
            "\nSymbols the programs need that the library lacks ({}): {}",
            list.len(),
            list.join(", ")
        );
    }
    let _ = writeln!(
        t,
        "\nImages: {} (<name>.png softgl, .diff.png |softgl-golden|x8, .llvmpipe/.softpipe.png live Mesa)",
        paths().out.display()
    );
    t
}

// ---------------------------------------------------------------------------------
// one_copy.c by every route
// ---------------------------------------------------------------------------------

struct OneCopyBins {
    linked: Result<PathBuf, String>,
    /// Built against Mesa when installed, else against the names folder without rpath;
    /// either way it finds softgl only through LD_LIBRARY_PATH or LD_PRELOAD.
    plain: Result<PathBuf, String>,
    plain_how: &'static str,
}

fn one_copy_bins() -> &'static OneCopyBins {
    static B: OnceLock<OneCopyBins> = OnceLock::new();
    B.get_or_init(|| {
        let s = softgl();
        let build = &paths().build;
        let linked = cc(
            &one_copy_src(),
            &build.join("one_copy.softgl"),
            &s.cflags,
            &names_link_flags(s, &["-ldl"]),
        );
        let (plain, plain_how) = match mesa_flags() {
            Some(flags) => {
                let mut post = flags.clone();
                post.push("-ldl".into());
                (
                    cc(&one_copy_src(), &build.join("one_copy.mesa"), &[], &post),
                    "built against Mesa",
                )
            }
            None => (
                cc(
                    &one_copy_src(),
                    &build.join("one_copy.plain"),
                    &s.cflags,
                    &[
                        format!("-L{}", s.names.display()),
                        "-lOSMesa".into(),
                        "-lGLU".into(),
                        "-ldl".into(),
                    ],
                ),
                "built against the names folder without rpath (Mesa not installed)",
            ),
        };
        OneCopyBins {
            linked,
            plain,
            plain_how,
        }
    })
}

fn check_one_copy(bin: &Result<PathBuf, String>, how: &str, env: &[(&str, OsString)], tag: &str) {
    let s = softgl();
    let bin = match bin {
        Ok(b) => b,
        Err(e) => panic!("one_copy ({how}): {e}"),
    };
    let ran = run(bin, &[Path::new(&s.needle)], env, tag)
        .unwrap_or_else(|e| panic!("one_copy ({how}): {e}"));
    println!("one_copy, {how}:\n{}{}", ran.stdout, ran.stderr);
    // Mesa's OSMesaGetProcAddress hands out its dispatch stubs, not its exported
    // entry points; a stand-in is excused that one line, nothing else.
    let excused = s.stand_in
        && ran.stdout.contains(": 1 (want 1)")
        && ran
            .stdout
            .lines()
            .filter(|l| l.contains("DIFFERENT"))
            .all(|l| l.contains("OSMesaGetProcAddress"));
    if excused && !ran.ok {
        println!("(stand-in: OSMesaGetProcAddress difference excused)");
    }
    assert!(
        ran.ok || excused,
        "one_copy ({how}) failed, {}:\n{}{}",
        ran.status,
        ran.stdout,
        ran.stderr
    );
}

// ---------------------------------------------------------------------------------
// The tests
// ---------------------------------------------------------------------------------

/// Route (a): each lecture program linked with -lOSMesa -lGLU -lGL through the names
/// folder, compared with its golden under the manifest's thresholds.
#[test]
fn lecture_programs_match_goldens() {
    let r = results();
    assert!(!r.rows.is_empty(), "no programs in examples/");
    assert!(
        r.linked_failures.is_empty(),
        "{} of {} lecture programs fail (linked through {}):\n  {}\nreport: {}",
        r.linked_failures.len(),
        r.rows.len(),
        softgl().names.display(),
        r.linked_failures.join("\n  "),
        paths().profile.join("c_tests_report.md").display()
    );
}

/// Every lecture program draws the same bytes at every SIMD level (`SOFTGL_SIMD`: the
/// SSE2 baseline, and the AVX2 twins of the span stages where the CPU has them) and
/// thread count (`SOFTGL_THREADS` 1 and 3) as the linked run (the default level, every
/// core).
#[test]
fn lecture_programs_identical_at_every_simd_level_and_thread_count() {
    let r = results();
    let mut levels = vec!["sse2"];
    if std::is_x86_feature_detected!("avx2") {
        levels.push("avx2");
    } else {
        println!("no AVX2 on this CPU: the SSE2 level only");
    }
    let mut runs = Vec::new();
    for level in &levels {
        for threads in ["1", "3"] {
            runs.push((*level, threads));
        }
    }
    let p = paths();
    let rows: Vec<&Row> = r.rows.iter().filter(|row| row.linked.is_ok()).collect();
    assert!(!rows.is_empty(), "no lecture program rendered");
    let fails: Vec<String> = par_map(&rows, |row| {
        let bin = p.build.join(format!("{}.softgl", row.name));
        let mut out = Vec::new();
        for (level, threads) in &runs {
            let tag = format!("{}.simd-{level}-t{threads}", row.name);
            let env = [
                ("SOFTGL_SIMD", OsString::from(level)),
                ("SOFTGL_THREADS", OsString::from(threads)),
            ];
            match (render(&bin, &tag, &env), &row.linked) {
                (Ok(img), Ok(linked)) if &img == linked => {}
                (Ok(img), Ok(linked)) => {
                    let d = Diff::between(&img, linked).map_or_else(|e| e, |d| d.to_string());
                    out.push(format!(
                        "{}: SOFTGL_SIMD={level} SOFTGL_THREADS={threads}: {d}",
                        row.name
                    ));
                }
                (Err(e), _) => out.push(format!("{}: {level} t{threads}: {e}", row.name)),
                _ => {}
            }
        }
        out
    })
    .into_iter()
    .flatten()
    .collect();
    assert!(
        fails.is_empty(),
        "{} runs differ from the linked run:\n  {}",
        fails.len(),
        fails.join("\n  ")
    );
    println!(
        "{} programs identical at {} level/thread settings",
        rows.len(),
        runs.len()
    );
}

/// Route (b): the programs built against Mesa, with softgl LD_PRELOADed: each must
/// render exactly what the linked build renders.
#[test]
fn lecture_programs_under_ld_preload() {
    let r = results();
    let Some(fails) = &r.preload_failures else {
        println!("Mesa's OSMesa is not installed (pkg-config osmesa glu): nothing to preload over");
        return;
    };
    assert!(
        fails.is_empty(),
        "{} of {} lecture programs fail under LD_PRELOAD={}:\n  {}",
        fails.len(),
        r.rows.len(),
        softgl().lib.display(),
        fails.join("\n  ")
    );
}

/// Route (c), linked: one_copy.c linked through the names folder.
#[test]
fn one_copy_linked_through_names() {
    let b = one_copy_bins();
    check_one_copy(
        &b.linked,
        "linked through the names folder",
        &[],
        "one_copy.linked",
    );
}

/// Route (c), by name: one_copy.c finds softgl through LD_LIBRARY_PATH only.
#[test]
fn one_copy_via_ld_library_path() {
    let (s, b) = (softgl(), one_copy_bins());
    let how = format!("{}, LD_LIBRARY_PATH=names", b.plain_how);
    check_one_copy(
        &b.plain,
        &how,
        &[("LD_LIBRARY_PATH", s.names.clone().into())],
        "one_copy.ld_library_path",
    );
}

/// Route (c), preloaded: LD_PRELOAD=the library plus LD_LIBRARY_PATH=names.
#[test]
fn one_copy_via_ld_preload() {
    let (s, b) = (softgl(), one_copy_bins());
    let how = format!("{}, LD_PRELOAD + LD_LIBRARY_PATH=names", b.plain_how);
    check_one_copy(
        &b.plain,
        &how,
        &[
            ("LD_PRELOAD", s.lib.clone().into()),
            ("LD_LIBRARY_PATH", s.names.clone().into()),
        ],
        "one_copy.ld_preload",
    );
}

/// The manifest is complete, and no threshold is looser than Mesa's own spread on
/// that program unless the line says why.
#[test]
fn manifest_thresholds_not_looser_than_mesa_spread() {
    let m = load_manifest().unwrap_or_else(|e| panic!("{e}"));
    let names = programs();
    let mut problems = Vec::new();
    for e in &m.entries {
        let v = manifest::looser_than_spread(e);
        if !v.is_empty() {
            problems.push(format!(
                "{}: looser than the llvmpipe-vs-softpipe spread without a `-- why`: {}",
                e.name,
                v.join("; ")
            ));
        }
        if !names.contains(&e.name) {
            problems.push(format!(
                "{}: in the manifest but no examples/{}.c",
                e.name, e.name
            ));
        }
        if m.entries.iter().filter(|o| o.name == e.name).count() > 1 {
            problems.push(format!("{}: more than one line", e.name));
        }
    }
    for n in &names {
        if m.get(n).is_none() {
            problems.push(format!(
                "{n}: no manifest line (run c_tests/regen_goldens.sh)"
            ));
        }
        if !golden_path(n).exists() {
            problems.push(format!("{n}: no golden {}", golden_path(n).display()));
        }
    }
    problems.dedup();
    assert!(
        problems.is_empty(),
        "{}:\n  {}",
        manifest_path().display(),
        problems.join("\n  ")
    );
}

/// With SOFTGL_REGEN_GOLDENS=1: rewrite goldens and spreads from live Mesa.
#[test]
fn regenerate_goldens() {
    if !regen_requested() {
        println!("set SOFTGL_REGEN_GOLDENS=1 (or run c_tests/regen_goldens.sh) to regenerate");
        return;
    }
    let m = mesa_runs().expect(
        "regenerating needs Mesa's OSMesa and GLU (pkg-config osmesa glu): \
         apt-get install -y libosmesa6-dev libglu1-mesa-dev",
    );
    let broken: Vec<String> = m
        .bins
        .iter()
        .filter_map(|(n, b)| b.as_ref().err().map(|e| format!("{n}: {e}")))
        .chain(m.regen_errors.iter().cloned())
        .collect();
    assert!(
        broken.is_empty(),
        "regeneration problems:\n  {}",
        broken.join("\n  ")
    );
    println!(
        "goldens in {}, spread in {}",
        paths().repo.join("c_tests/goldens").display(),
        manifest_path().display()
    );
}
