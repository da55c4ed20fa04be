//! `c_tests/manifest.txt`: per program, the thresholds softgl must meet against the
//! golden, and the spread Mesa itself shows (llvmpipe vs softpipe) on that program.
//! The format is described at the top of the file itself.

use softgl::tools::images::{Diff, fmt_psnr};

/// One manifest line.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub name: String,
    /// Thresholds for softgl vs the golden.
    pub limit: Diff,
    /// Measured llvmpipe vs softpipe.
    pub spread: Diff,
    /// Free text after `--`; required when a threshold is looser than the spread.
    pub why: Option<String>,
}

#[derive(Clone, Debug, Default)]
pub struct Manifest {
    /// The comment block at the top, kept when the file is rewritten.
    pub header: Vec<String>,
    pub entries: Vec<Entry>,
}

pub const HEADER: &str = "\
# c_tests/manifest.txt -- one line per lecture program (examples/<name>.c).
#
# Columns, separated by whitespace:
#   name
#   thresholds, softgl vs the golden (c_tests/goldens/<name>.png, Mesa llvmpipe):
#     max    largest channel difference allowed (0..255)
#     p2     largest share of pixels, in percent, with some channel off by more than 2
#     p8     the same, off by more than 8
#     psnr   lowest PSNR allowed, in dB over RGB (\"inf\": must be identical)
#   spread, Mesa llvmpipe vs Mesa softpipe, measured by c_tests/regen_goldens.sh:
#     s_max  s_p2  s_p8  s_psnr   (same units)
#   -- why   optional: free text to the end of the line
#
# Rule (enforced by tests/c_tests.rs): a line without a why has no threshold looser
# than the spread, allowing for rounding:
#   max <= max(s_max, 1);  p2 <= 1.1*s_p2 + 0.01;  p8 <= 1.1*s_p8 + 0.01;
#   psnr >= min(s_psnr, 60) - 1.1
# regen_goldens.sh rewrites the spread columns, keeps thresholds and whys, and gives
# a new program thresholds at the spread: max(s_max,1), shares*1.05 rounded up,
# min(s_psnr,60)-1 rounded down.
#
# name              max      p2      p8    psnr    s_max    s_p2    s_p8  s_psnr";

impl Manifest {
    pub fn parse(text: &str) -> Result<Manifest, String> {
        let mut m = Manifest::default();
        for (n, raw) in text.lines().enumerate() {
            let (cols, why) = match raw.split_once("--") {
                Some((c, w)) => (c, Some(w.trim().to_string()).filter(|w| !w.is_empty())),
                None => (raw, None),
            };
            let cols = cols.split('#').next().unwrap_or("");
            let f: Vec<&str> = cols.split_whitespace().collect();
            if f.is_empty() {
                if m.entries.is_empty() && raw.trim_start().starts_with('#') {
                    m.header.push(raw.to_string());
                }
                continue;
            }
            let bad = |what: &str| format!("manifest line {}: {what}: {raw:?}", n + 1);
            if f.len() != 9 {
                return Err(bad(&format!("{} columns, expected 9", f.len())));
            }
            let num = |s: &str| {
                s.parse::<f64>()
                    .map_err(|_| bad(&format!("bad number {s:?}")))
            };
            let int = |s: &str| {
                s.parse::<u8>()
                    .map_err(|_| bad(&format!("bad 0..255 {s:?}")))
            };
            m.entries.push(Entry {
                name: f[0].to_string(),
                limit: Diff {
                    max: int(f[1])?,
                    over2: num(f[2])?,
                    over8: num(f[3])?,
                    psnr: num(f[4])?,
                },
                spread: Diff {
                    max: int(f[5])?,
                    over2: num(f[6])?,
                    over8: num(f[7])?,
                    psnr: num(f[8])?,
                },
                why,
            });
        }
        Ok(m)
    }

    pub fn get(&self, name: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.name == name)
    }

    pub fn render(&self) -> String {
        let mut s = String::new();
        if self.header.is_empty() {
            s.push_str(HEADER);
            s.push('\n');
        } else {
            for l in &self.header {
                s.push_str(l);
                s.push('\n');
            }
        }
        for e in &self.entries {
            let line = format!(
                "{:<16} {:>5} {:>7} {:>7} {:>7}    {:>5} {:>7} {:>7} {:>7}",
                e.name,
                e.limit.max,
                fmt_share(e.limit.over2),
                fmt_share(e.limit.over8),
                fmt_psnr(e.limit.psnr),
                e.spread.max,
                fmt_share(e.spread.over2),
                fmt_share(e.spread.over8),
                fmt_psnr(e.spread.psnr),
            );
            s.push_str(&line);
            if let Some(w) = &e.why {
                s.push_str("  -- ");
                s.push_str(w);
            }
            s.push('\n');
        }
        s
    }
}

/// Shares are written with three decimals (percent), rounded up so a threshold
/// written from a measurement never ends up below the measurement.
pub fn fmt_share(p: f64) -> String {
    format!("{:.3}", ceil3(p))
}

fn ceil3(p: f64) -> f64 {
    // The epsilon keeps 0.1 from becoming 0.101 through binary rounding.
    ((p * 1000.0) - 1e-6).ceil().max(0.0) / 1000.0
}

/// Thresholds for a new program: at the measured spread, rounded outward.
pub fn initial_limit(spread: &Diff) -> Diff {
    let spread = written(spread);
    Diff {
        max: spread.max.max(1),
        over2: ceil3(spread.over2 * 1.05),
        over8: ceil3(spread.over8 * 1.05),
        psnr: ((spread.psnr.min(60.0) - 1.0) * 10.0).floor() / 10.0,
    }
}

/// A measurement as the manifest stores it (so checks agree with the file).
pub fn written(d: &Diff) -> Diff {
    let psnr = if d.psnr.is_infinite() {
        d.psnr
    } else {
        (d.psnr * 100.0).round() / 100.0
    };
    Diff {
        max: d.max,
        over2: ceil3(d.over2),
        over8: ceil3(d.over8),
        psnr,
    }
}

/// The manifest rule: what in `e` is looser than its spread, and has no why.
pub fn looser_than_spread(e: &Entry) -> Vec<String> {
    let (l, s) = (&e.limit, &e.spread);
    let mut v = Vec::new();
    if l.max > s.max.max(1) {
        v.push(format!("max {} > max(s_max {}, 1)", l.max, s.max));
    }
    for (what, lim, sp) in [("p2", l.over2, s.over2), ("p8", l.over8, s.over8)] {
        if lim > 1.1 * sp + 0.01 + 1e-9 {
            v.push(format!("{what} {lim} > 1.1 * spread {sp} + 0.01"));
        }
    }
    let floor = s.psnr.min(60.0) - 1.1;
    if l.psnr < floor - 1e-9 {
        v.push(format!(
            "psnr {} < min(s_psnr {}, 60) - 1.1",
            fmt_psnr(l.psnr),
            fmt_psnr(s.psnr)
        ));
    }
    if e.why.is_some() { Vec::new() } else { v }
}

/// What in a measured difference passes the thresholds, as sentences.
pub fn violations(d: &Diff, limit: &Diff) -> Vec<String> {
    let mut v = Vec::new();
    if d.max > limit.max {
        v.push(format!("max channel diff {} > {}", d.max, limit.max));
    }
    if d.over2 > limit.over2 {
        v.push(format!(
            "pixels off by >2 {:.3}% > {:.3}%",
            d.over2, limit.over2
        ));
    }
    if d.over8 > limit.over8 {
        v.push(format!(
            "pixels off by >8 {:.3}% > {:.3}%",
            d.over8, limit.over8
        ));
    }
    if d.psnr < limit.psnr {
        v.push(format!(
            "PSNR {} dB < {} dB",
            fmt_psnr(d.psnr),
            fmt_psnr(limit.psnr)
        ));
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_what_it_renders_and_keeps_whys() {
        let spread = Diff {
            max: 40,
            over2: 1.23456,
            over8: 0.5,
            psnr: 37.126,
        };
        let m = Manifest {
            header: vec![],
            entries: vec![
                Entry {
                    name: "a".into(),
                    limit: initial_limit(&spread),
                    spread: written(&spread),
                    why: None,
                },
                Entry {
                    name: "b".into(),
                    limit: Diff {
                        max: 255,
                        over2: 100.0,
                        over8: 100.0,
                        psnr: 0.0,
                    },
                    spread: written(&Diff {
                        max: 0,
                        over2: 0.0,
                        over8: 0.0,
                        psnr: f64::INFINITY,
                    }),
                    why: Some("undefined in the spec -- anything goes".into()),
                },
            ],
        };
        let back = Manifest::parse(&m.render()).unwrap();
        assert_eq!(back.entries, m.entries);
        assert!(looser_than_spread(&back.entries[0]).is_empty());
        assert!(looser_than_spread(&back.entries[1]).is_empty()); // has a why
        let mut no_why = back.entries[1].clone();
        no_why.why = None;
        assert_eq!(looser_than_spread(&no_why).len(), 4);
    }

    #[test]
    fn initial_limit_of_identical_spread() {
        let l = initial_limit(&Diff {
            max: 0,
            over2: 0.0,
            over8: 0.0,
            psnr: f64::INFINITY,
        });
        assert_eq!(
            l,
            Diff {
                max: 1,
                over2: 0.0,
                over8: 0.0,
                psnr: 59.0
            }
        );
    }
}
