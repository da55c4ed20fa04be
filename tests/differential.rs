//! Differential fuzzing against Mesa (src/tools/diff): random traces replayed by
//! c_tests/diff_player.c on softgl and on Mesa 22.3's OSMesa, every difference
//! classified against Mesa's own spread and the known Mesa deviations of
//! c_tests/mesa_deviations.txt. CI's budget: SOFTGL_DIFF_VALID (default 60) valid and
//! SOFTGL_DIFF_EDGE (default 20) edge traces from SOFTGL_DIFF_SEED (default 1); any
//! unexplained difference fails, its trace reduced and kept in
//! target/<profile>/differential/. `softgl fuzz --diff --seconds N` runs more.

use softgl::tools::diff::*;
use std::path::{Path, PathBuf};

fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    exe.parent()
        .and_then(Path::parent)
        .expect("test executable in target/<profile>/deps")
        .to_path_buf()
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The harness in target/<profile>/differential/NAME, or None (and why) when Mesa's
/// OSMesa or a C compiler is missing.
fn harness(name: &str) -> Option<Harness> {
    let profile = profile_dir();
    let lib = [
        profile.join("deps/libsoftgl.so"),
        profile.join("libsoftgl.so"),
    ]
    .into_iter()
    .filter(|l| l.exists())
    .max_by_key(|l| std::fs::metadata(l).and_then(|m| m.modified()).ok())
    .expect("libsoftgl.so not built");
    match Harness::new(&repo(), &lib, &profile.join("differential").join(name)) {
        Ok(h) => Some(h),
        Err(e) => {
            println!("SKIPPED: {e}");
            None
        }
    }
}

fn env(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Every known deviation is real: its trace differs between softgl and llvmpipe and
/// between softgl and softpipe (so it is Mesa's, not one driver's), agrees with the
/// deviation's workaround, and the classifier names it.
#[test]
fn each_known_deviation_is_shown_by_its_trace() {
    let Some(h) = harness("known") else { return };
    assert!(!h.deviations.is_empty());
    for dev in &h.deviations {
        let path = repo().join(format!("c_tests/mesa_deviations/{}.trace", dev.id));
        let trace = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (each deviation needs its trace)", path.display()));
        assert!(
            dev.triggered_by(&trace),
            "{}: its trace lacks its trigger",
            dev.id
        );
        let file = h.dir.join(format!("{}.trace", dev.id));
        std::fs::write(&file, &trace).unwrap();
        let play = |d, n: &[&str]| {
            h.play(&file, d, n)
                .unwrap_or_else(|e| panic!("{}: {e}", dev.id))
        };
        let soft = play(Driver::Softgl, &[]);
        for mesa in [Driver::Llvmpipe, Driver::Softpipe] {
            let m = play(mesa, &[]);
            assert!(
                compare(&soft, &m).is_some(),
                "{}: softgl and {mesa:?} agree without the workaround",
                dev.id
            );
            let (sn, mn) = (play(Driver::Softgl, &[&dev.id]), play(mesa, &[&dev.id]));
            if let Some(d) = compare(&sn, &mn) {
                panic!("{}: with the workaround still {d} on {mesa:?}", dev.id);
            }
        }
        let v = h.classify(&dev.id, &trace).unwrap();
        assert_eq!(v.class, Class::Known(dev.id.clone()), "{}", dev.id);
        println!(
            "{}: shown ({})",
            dev.id,
            compare(&soft, &play(Driver::Llvmpipe, &[])).unwrap()
        );
    }
}

/// The reducer shrinks a trace to the lines its difference needs and keeps that
/// difference, not another one the removals uncover.
#[test]
fn the_reducer_keeps_the_same_difference() {
    let Some(h) = harness("reduce") else { return };
    // A known deviation after a random valid trace, each of its lines followed by
    // calls it does not need.
    let mut big = trace(7, Mode::Valid);
    let core = [
        "glPushAttrib GL_ENABLE_BIT",
        "glEnable GL_LIGHT1",
        "glPopAttrib",
        "glIsEnabled GL_LIGHT1",
    ];
    for l in core {
        big += &format!(
            "{l}\nglColor4f 0.5 0.25 1 1\nglRectf -0.5 -0.5 0.5 0.5\nglShadeModel GL_FLAT\n"
        );
    }
    let before = h.classify("big", &big).unwrap();
    assert_ne!(before.class, Class::Agree);
    let small = h.reduce("big", &big, 300).unwrap();
    let after = h.classify("small", &small).unwrap();
    println!(
        "reduced {} -> {} lines, {} -> {}:\n{small}",
        big.lines().count(),
        small.lines().count(),
        before.signature(),
        after.signature()
    );
    assert_eq!(after.signature(), before.signature());
    assert!(small.lines().count() <= 8, "not reduced:\n{small}");
    for l in ["glEnable GL_LIGHT1", "glPopAttrib", "glIsEnabled GL_LIGHT1"] {
        assert!(small.contains(l), "{l} went:\n{small}");
    }
}

/// CI's budget of random traces: nothing unexplained.
#[test]
fn softgl_agrees_with_mesa_on_random_traces() {
    let Some(h) = harness("ci") else { return };
    let (valid, edge, seed) = (
        env("SOFTGL_DIFF_VALID", 60) as usize,
        env("SOFTGL_DIFF_EDGE", 20) as usize,
        env("SOFTGL_DIFF_SEED", 1),
    );
    let start = std::time::Instant::now();
    let tally = run(&h, seed, valid, edge, 2, None);
    for l in &tally.report {
        println!("{l}");
    }
    println!(
        "differential: seed {seed}, {:.1} s: {}",
        start.elapsed().as_secs_f64(),
        tally.summary()
    );
    let mut failures = Vec::new();
    for (name, v) in &tally.unexplained {
        let t = std::fs::read_to_string(h.dir.join(format!("{name}.trace"))).unwrap_or_default();
        let small = h.reduce(&format!("{name}.r"), &t, 200).unwrap_or(t);
        let to = h.dir.join(format!("{name}.reduced.trace"));
        std::fs::write(&to, &small).unwrap();
        failures.push(format!(
            "{name}: {}\n  reduced to {}:\n{small}",
            v.difference
                .as_ref()
                .map_or(String::new(), |d| d.to_string()),
            to.display()
        ));
    }
    assert!(
        failures.is_empty(),
        "unexplained differences from Mesa:\n{}",
        failures.join("\n")
    );
}
