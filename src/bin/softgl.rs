//! `softgl`: renders the texture-mapping lecture's programs through softgl to PNG files
//! and prints, per program, its run time and (when Mesa's OSMesa is installed) its run
//! time on Mesa llvmpipe and its difference from it.
//!
//! Usage: `softgl [lecture] [--out DIR]` (default DIR: `out/`).
//!
//! `softgl info` prints what glxinfo would about softgl — vendor, renderer, version and
//! extension strings, the implementation limits and the buffer bits — from an OSMesa
//! context it creates.
//!
//! `softgl run [--frames N] [--dump DIR] -- PROGRAM ARGS…` runs any program on softgl,
//! optionally writing its frames as PNG and ending it after N (`softgl::tools::run`).
//!
//! `softgl bench [--quick] [--scenes RE] [--reps N] [--out DIR]` runs the benchmark
//! scenes on softgl, llvmpipe and softpipe (see `softgl::tools::bench`).
//!
//! `softgl bench --programs [--seconds N] [--only NAMES] [--out DIR]` runs Debian's GL
//! games and demos on llvmpipe and on softgl (see `softgl::tools::programs`).

use std::path::{Path, PathBuf};

use softgl::tools::images::{Diff, Img, fmt_psnr};
use softgl::tools::lecture;

fn find_library() -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("SOFTGL_LIB") {
        return Ok(PathBuf::from(p));
    }
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let dir = exe.parent().ok_or("no folder for the executable")?;
    // `cargo run` builds the library into deps/ and refreshes the copy beside the
    // executable only when the library itself is asked for: take the newer of the two.
    let newest = [dir.join("libsoftgl.so"), dir.join("deps/libsoftgl.so")]
        .into_iter()
        .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
        .max_by_key(|(t, _)| *t);
    if let Some((_, p)) = newest {
        return Ok(p);
    }
    Err(format!(
        "libsoftgl.so not found next to {} (run `cargo build --release` first)",
        exe.display()
    ))
}

/// `softgl fuzz [--seconds N] [--seed S] [--corpus DIR] [--save] [--out DIR] [FILE…]`:
/// replays the corpus (c_tests/fuzz_corpus) and mutates it for N seconds (default 60);
/// with FILEs, replays just them. Exits 1 when softgl panicked. With `--diff`, the
/// differential fuzzer against Mesa instead (`softgl::tools::diff`).
fn fuzz(args: &[String]) -> Result<(), String> {
    use softgl::tools::fuzz;
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    if args.iter().any(|a| a == "--diff") {
        return softgl::tools::diff::cli(args, &find_library()?, repo);
    }
    let mut opt = fuzz::Options {
        seconds: 60.0,
        seed: std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64),
        corpus: repo.join("c_tests/fuzz_corpus"),
        save: false,
        out: PathBuf::from("fuzz_out"),
    };
    let mut files = Vec::new();
    let mut it = args.iter();
    let num = |v: Option<&String>, what: &str| -> Result<f64, String> {
        v.and_then(|s| s.parse().ok())
            .ok_or(format!("{what} needs a number"))
    };
    while let Some(a) = it.next() {
        match a.as_str() {
            "--seconds" => opt.seconds = num(it.next(), "--seconds")?,
            "--seed" => opt.seed = num(it.next(), "--seed")? as u64,
            "--corpus" => opt.corpus = PathBuf::from(it.next().ok_or("--corpus needs a folder")?),
            "--out" => opt.out = PathBuf::from(it.next().ok_or("--out needs a folder")?),
            "--save" => opt.save = true,
            f => files.push(PathBuf::from(f)),
        }
    }
    if !files.is_empty() {
        let mut bad = 0;
        for f in &files {
            let (n, msg) = fuzz::replay(f)?;
            println!(
                "{}: {}",
                f.display(),
                if n == 0 {
                    "ok".into()
                } else {
                    format!("{n} panic(s), last {msg}")
                }
            );
            bad += (n > 0) as usize;
        }
        return if bad == 0 {
            Ok(())
        } else {
            Err(format!("{bad} input(s) panicked"))
        };
    }
    println!("seed {}", opt.seed);
    let r = fuzz::fuzz(&opt)?;
    println!(
        "{} executions in {:.1} s ({:.0}/s), {} replayed from the corpus, corpus {} inputs, {} features, {} finding(s)",
        r.executions,
        r.seconds,
        r.executions as f64 / r.seconds,
        r.replayed,
        r.corpus,
        r.features,
        r.findings.len()
    );
    for (p, msg) in &r.findings {
        println!("panic: {} ({msg})", p.display());
    }
    if r.findings.is_empty() {
        Ok(())
    } else {
        Err("softgl panicked".into())
    }
}

fn main() {
    if let Err(e) = real_main() {
        eprintln!("softgl: {e}");
        std::process::exit(1);
    }
}

fn real_main() -> Result<(), String> {
    if std::env::args_os().nth(1).is_some_and(|a| a == "run") {
        // Program arguments need not be UTF-8.
        let rest: Vec<_> = std::env::args_os().skip(2).collect();
        if rest.first().is_some_and(|a| a == "-h" || a == "--help") {
            println!("{}", softgl::tools::run::USAGE);
            return Ok(());
        }
        let o = softgl::tools::run::parse(&rest)?;
        std::process::exit(softgl::tools::run::run(&find_library()?, &o)?);
    }
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().is_some_and(|a| a == "info") {
        if let Some(extra) = args.get(1) {
            return Err(format!("info takes no arguments, not {extra:?}"));
        }
        print!("{}", softgl::tools::info::report()?);
        return Ok(());
    }
    if args.first().is_some_and(|a| a == "bench") && args.iter().any(|a| a == "--programs") {
        return softgl::tools::programs::main(&args[1..], &find_library()?);
    }
    if args.first().is_some_and(|a| a == "bench") {
        return softgl::tools::bench::main(&args[1..], &find_library()?);
    }
    if args.first().is_some_and(|a| a == "fuzz") {
        return fuzz(&args[1..]);
    }
    let mut out = PathBuf::from("out");
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "lecture" => {}
            "--out" => out = PathBuf::from(it.next().ok_or("--out needs a folder")?),
            "-h" | "--help" => {
                println!(
                    "usage: softgl [lecture] [--out DIR]
Renders the lecture programs (examples/*.c) through softgl into DIR as PNG.

usage: softgl info
Prints softgl's GL strings, limits and buffer bits, as glxinfo does.

usage: softgl bench [--quick] [--scenes RE] [--reps N] [--threads N] [--out DIR]
Benchmarks softgl against Mesa llvmpipe and softpipe (softgl bench --help).

usage: softgl bench --programs [--seconds N] [--only NAMES] [--out DIR] [--no-install] [--profile]
Runs Debian's GL games and demos on llvmpipe and softgl (softgl bench --programs --help).

usage: softgl fuzz [--seconds N] [--seed S] [--corpus DIR] [--save] [--out DIR] [FILE...]
Runs random GL/GLU/OSMesa call sequences through softgl for N seconds (replaying the corpus first), or replays FILEs; fails on any panic.

{}

{}",
                    softgl::tools::diff::USAGE,
                    softgl::tools::run::USAGE
                );
                return Ok(());
            }
            other => return Err(format!("unknown argument {other:?} (try --help)")),
        }
    }
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib = find_library()?;
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let build = out.join("build");
    let names = build.join("names");
    std::fs::create_dir_all(&build).map_err(|e| e.to_string())?;
    lecture::make_names(&lib, &names)?;
    let soft_flags = lecture::softgl_flags(repo, &names);
    let mesa = lecture::mesa_flags();
    println!("softgl: {}", lib.display());
    println!(
        "Mesa OSMesa: {}",
        if mesa.is_some() {
            "installed: comparing with llvmpipe"
        } else {
            "not installed: softgl only"
        }
    );
    println!(
        "{:<16} {:>10} {:>12}  difference from llvmpipe (max / >2 / >8 / PSNR)",
        "program", "softgl ms", "llvmpipe ms"
    );
    let mut failed = 0;
    for src in lecture::programs(repo) {
        let name = src.file_stem().unwrap().to_string_lossy().to_string();
        let bin = build.join(&name);
        let ppm = build.join(format!("{name}.ppm"));
        let res =
            lecture::compile(&src, &bin, &soft_flags).and_then(|_| lecture::run(&bin, &ppm, &[]));
        let soft = match res.and_then(|t| Ok((t, Img::load_ppm(&ppm)?))) {
            Ok(v) => v,
            Err(e) => {
                println!("{name:<16} FAILED: {e}");
                failed += 1;
                continue;
            }
        };
        soft.1.save_png(&out.join(format!("{name}.png")))?;
        let mut line = format!("{name:<16} {:>10.1}", soft.0.as_secs_f64() * 1e3);
        if let Some(mf) = &mesa {
            let mbin = build.join(format!("{name}.mesa"));
            let mppm = build.join(format!("{name}.llvmpipe.ppm"));
            let r = lecture::compile(&src, &mbin, mf)
                .and_then(|_| lecture::run(&mbin, &mppm, &[("GALLIUM_DRIVER", "llvmpipe")]))
                .and_then(|t| Ok((t, Img::load_ppm(&mppm)?)));
            match r {
                Ok((t, img)) => {
                    let d = Diff::between(&soft.1, &img)?;
                    line += &format!(
                        " {:>12.1}  {} / {:.3}% / {:.3}% / {} dB",
                        t.as_secs_f64() * 1e3,
                        d.max,
                        d.over2,
                        d.over8,
                        fmt_psnr(d.psnr)
                    );
                }
                Err(e) => line += &format!("  (Mesa run failed: {e})"),
            }
        }
        println!("{line}");
    }
    println!("images in {}", out.display());
    if failed > 0 {
        return Err(format!("{failed} program(s) failed"));
    }
    Ok(())
}
