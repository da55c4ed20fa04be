//! `softgl bench --programs` (src/tools/programs.rs) reads frame rates from three kinds
//! of output: glxgears' own counts, SOFTGL_HUD=fps lines (possibly sharing a line with
//! the program's own stderr) and GALLIUM_HUD_DUMP_DIR's fps file. Parsing only: the
//! benchmark itself is never a test.

use softgl::tools::programs::*;

#[test]
fn glxgears_counts_are_read() {
    let out = "Running synchronized to the vertical refresh.\n\
               1690 frames in 5.0 seconds = 337.874 FPS\n\
               2000 frames in 5.0 seconds = 399.960 FPS\n\
               XIO:  fatal IO error 11\n";
    assert_eq!(parse_glxgears(out), vec![337.874, 399.96]);
    assert!(parse_glxgears("no counts here\n").is_empty());
}

#[test]
fn softgl_hud_lines_are_read() {
    let err = "softgl hud: 1.00 s: 252 frames, 251.6 fps, frame 0.70 ms median (min 0.50, max 20.00)\n\
               Expressisoftgl hud: 2.02 s: 106 frames, 103.6 fps, frame 10.00 ms median (min 0.80, max 23.50)\n\
               some program's own line\n\
               softgl hud: total: 358 frames in 2.02 s, 177.2 fps, frame 1.00 ms median\n";
    assert_eq!(parse_hud(err), vec![(1.0, 251.6), (2.02, 103.6)]);
}

#[test]
fn gallium_hud_dump_is_read() {
    assert_eq!(
        parse_gallium_dump("317.395138\n106.506025\n\n359.947808\n"),
        vec![317.395138, 106.506025, 359.947808]
    );
}

#[test]
fn steady_rate_is_the_median_after_the_warm_up() {
    // The first two (start-up) rates are skipped.
    assert_eq!(steady(&[1.0, 2.0, 10.0, 30.0, 20.0], 2), Some(20.0));
    assert_eq!(steady(&[1.0, 2.0, 10.0, 20.0], 2), Some(15.0));
    // Fewer rates than the warm-up: all of them.
    assert_eq!(steady(&[4.0, 8.0], 5), Some(6.0));
    assert_eq!(steady(&[], 1), None);
}

#[test]
fn options_parse() {
    let a = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let o = parse(&a(&[
        "--programs",
        "--seconds",
        "9",
        "--only",
        "glxgears",
        "--no-install",
    ]))
    .unwrap();
    assert_eq!(
        (o.seconds, o.only.as_deref(), o.install, o.profile),
        (9, Some("glxgears"), false, false)
    );
    assert!(parse(&a(&["--seconds", "2"])).is_err());
    assert!(parse(&a(&["--bogus"])).is_err());
    // Every program the issue names is in the list.
    for name in [
        "glxgears",
        "armagetronad",
        "neverball",
        "chromium-bsu",
        "extremetuxracer",
        "endgame",
        "glblur",
        "queens",
    ] {
        assert!(PROGRAMS.iter().any(|p| p.name == name), "{name}");
    }
}

#[test]
fn profile_symbols_are_shortened() {
    assert_eq!(
        short_symbol(
            "softgl::raster::program::<impl softgl::raster::program::Program>::shade_span_in"
        ),
        "raster::program::Program::shade_span_in"
    );
    assert_eq!(
        short_symbol("softgl::raster::program::fused::<3, true>"),
        "raster::program::fused"
    );
    assert_eq!(
        short_symbol(
            "<softgl::texture::sample::FastPick as softgl::texture::sample::Pick>::sample"
        ),
        "texture::sample::FastPick::sample"
    );
    assert_eq!(
        short_symbol("__memmove_avx512_unaligned_erms"),
        "__memmove_avx512_unaligned_erms"
    );
}
