//! `softgl bench --quick` (issue 6) on two scenes: the harness builds and runs the scene
//! program on every renderer it finds, and writes a report and a chart that parse. No
//! timing is asserted; the exact references are (a flat fill is exact, a perspective
//! trilinear plane close to it).

use std::path::PathBuf;
use std::process::Command;

/// The cells of the markdown table row that starts with `| name |`, after the first
/// heading line that starts with `heading`.
fn row(md: &str, heading: &str, name: &str) -> Vec<String> {
    let start = md
        .find(heading)
        .unwrap_or_else(|| panic!("no {heading:?} in:\n{md}"));
    let line = md[start..]
        .lines()
        .find(|l| l.starts_with(&format!("| {name} |")))
        .unwrap_or_else(|| panic!("no row {name} under {heading:?} in:\n{md}"));
    line.trim_matches('|')
        .split('|')
        .map(|c| c.trim().to_string())
        .collect()
}

/// "PSNR / max / >2%" → (PSNR, max).
fn psnr_max(cell: &str) -> (f64, u32) {
    let f: Vec<&str> = cell.split(" / ").collect();
    assert_eq!(f.len(), 3, "error cell {cell:?}");
    let psnr = if f[0] == "inf" {
        f64::INFINITY
    } else {
        f[0].parse().unwrap()
    };
    (psnr, f[1].parse().unwrap())
}

#[test]
fn quick_bench_writes_report_and_chart() {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_softgl"));
    let out = exe.parent().unwrap().join("bench_test_out");
    let _ = std::fs::remove_dir_all(&out);
    let o = Command::new(&exe)
        .args([
            "bench",
            "--quick",
            "--scenes",
            "^fill_flat$|^tex_persp$",
            "--out",
        ])
        .arg(&out)
        .output()
        .expect("run softgl bench");
    assert!(
        o.status.success(),
        "softgl bench failed:\n{}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    let md = std::fs::read_to_string(out.join("bench.md")).expect("bench.md");
    for scene in ["fill_flat", "tex_persp"] {
        let r = row(&md, "## Frame time", scene);
        let softgl_ms: f64 = r[2]
            .parse()
            .unwrap_or_else(|_| panic!("frame ms {:?}", r[2]));
        assert!(softgl_ms > 0.0);
    }
    // Error table: softgl vs softpipe, llvmpipe vs softpipe, softgl vs exact, …
    let flat = row(&md, "## Error", "fill_flat");
    assert_eq!(
        psnr_max(&flat[3]).1,
        0,
        "flat fill differs from its exact colour"
    );
    let persp = row(&md, "## Error", "tex_persp");
    assert!(
        psnr_max(&persp[3]).0 > 40.0,
        "textured plane far from exact: {persp:?}"
    );
    assert!(md.contains("## Goals") && md.contains("Geometric mean"));
    let png = image::open(out.join("bench.png")).expect("bench.png");
    assert!(png.width() > 0 && png.height() > 0);
}
