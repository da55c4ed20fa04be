//! The multisample fragment operations (spec 4.1.3) on softgl's sample grid.
//!
//! A multisample framebuffer stores k × k samples a pixel (k = 2: 4 samples), sample
//! s = (x mod k) + k·(y mod k) at sample-grid position (x, y). Triangles are shaded
//! once a pixel and the operations narrow that pixel's coverage mask
//! ([`Coverage::pixel_mask`], `Triangle::shade_pixels`); points, lines and pixel
//! rectangles still draw each sample of the grid as its own fragment
//! ([`Coverage::apply`]). SAMPLE_ALPHA_TO_COVERAGE keeps the samples s with
//! alpha > s / n (n = k² samples), as llvmpipe's `lp_build_sample_alpha_to_coverage`
//! does: ⌈alpha·n⌉ samples, the first ones, not dithered across pixels.
//! SAMPLE_COVERAGE keeps the first ⌊value·n⌋ samples (all but them when inverted), as
//! Mesa's `update_sample_mask` does; the two masks are ANDed, and SAMPLE_ALPHA_TO_ONE
//! then sets alpha to 1. The spec leaves both mappings to the implementation; with a
//! box-filter resolve only the number of samples kept shows.

use crate::state::Multisample;

/// The multisample fragment operations of a draw; built only when one of them runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Coverage {
    /// Samples along each axis of a pixel (k).
    k: i32,
    /// Bit s keeps sample s: SAMPLE_COVERAGE's mask, every sample without it.
    mask: u32,
    alpha_to_coverage: bool,
    alpha_to_one: bool,
}

impl Coverage {
    /// The operations for a framebuffer of `k` × `k` samples a pixel: None unless it
    /// is multisample, MULTISAMPLE is enabled and one of the three enables is on.
    pub fn new(ms: &Multisample, k: i32) -> Option<Coverage> {
        if k <= 1 || k > 4 || !ms.enabled {
            return None;
        }
        if !(ms.alpha_to_coverage || ms.alpha_to_one || ms.sample_coverage) {
            return None;
        }
        let n = (k * k) as u32;
        let all = first_samples(n, n);
        let mask = if ms.sample_coverage {
            let m = first_samples((ms.coverage_value * n as f32) as u32, n);
            if ms.coverage_invert { !m & all } else { m }
        } else {
            all
        };
        Some(Coverage {
            k,
            mask,
            alpha_to_coverage: ms.alpha_to_coverage,
            alpha_to_one: ms.alpha_to_one,
        })
    }

    /// Whether the fragment at sample-grid position (x, y) survives; ALPHA_TO_ONE sets
    /// its alpha to 1.
    #[inline]
    pub fn apply(&self, x: i32, y: i32, color: &mut [f32; 4]) -> bool {
        let s = x.rem_euclid(self.k) + self.k * y.rem_euclid(self.k);
        (self.pixel_mask(color) >> s) & 1 != 0
    }

    /// The samples of its pixel a fragment of this colour keeps (bit s: sample s), for
    /// a pixel shaded once and written to its covered samples; ALPHA_TO_ONE sets its
    /// alpha to 1.
    #[inline]
    /// Whether the coverage depends on the fragment's colour (SAMPLE_ALPHA_TO_COVERAGE).
    pub fn reads_color(&self) -> bool {
        self.alpha_to_coverage
    }

    pub fn pixel_mask(&self, color: &mut [f32; 4]) -> u32 {
        let n = (self.k * self.k) as u32;
        let mut mask = self.mask;
        if self.alpha_to_coverage {
            // Samples s with alpha > s/n: ⌈alpha·n⌉ of them (NaN keeps none).
            let a = color[3] * n as f32;
            let count = if a > 0.0 {
                a.ceil().min(n as f32) as u32
            } else {
                0
            };
            mask &= first_samples(count, n);
        }
        if self.alpha_to_one {
            color[3] = 1.0;
        }
        mask
    }

    /// [`Coverage::apply`] over the fragments xa, xa + 1, … of row y: bit i of the
    /// result keeps fragment i.
    pub fn span(&self, xa: i32, y: i32, colors: &mut [[f32; 4]]) -> u64 {
        debug_assert!(colors.len() <= 64);
        let mut keep = 0u64;
        for (i, c) in colors.iter_mut().enumerate() {
            keep |= (self.apply(xa + i as i32, y, c) as u64) << i;
        }
        keep
    }
}

/// The mask of samples 0..count of n.
fn first_samples(count: u32, n: u32) -> u32 {
    let count = count.min(n);
    if count >= 32 {
        u32::MAX
    } else {
        (1 << count) - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ms(f: impl FnOnce(&mut Multisample)) -> Multisample {
        let mut m = Multisample::default();
        f(&mut m);
        m
    }

    /// Samples of a pixel a fragment of this alpha keeps.
    fn kept(c: &Coverage, alpha: f32) -> usize {
        let mut n = 0;
        for (x, y) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let mut col = [0.0, 0.0, 0.0, alpha];
            n += c.apply(x + 6, y - 4, &mut col) as usize;
        }
        n
    }

    #[test]
    fn nothing_runs_single_sample_or_disabled_or_with_no_enable() {
        let on = ms(|m| m.alpha_to_coverage = true);
        assert!(Coverage::new(&on, 1).is_none());
        assert!(Coverage::new(&ms(|_| {}), 2).is_none());
        let off = ms(|m| {
            m.alpha_to_coverage = true;
            m.enabled = false;
        });
        assert!(Coverage::new(&off, 2).is_none());
        assert!(Coverage::new(&on, 2).is_some());
    }

    #[test]
    fn alpha_to_coverage_keeps_ceil_alpha_times_four_samples() {
        let c = Coverage::new(&ms(|m| m.alpha_to_coverage = true), 2).unwrap();
        for (alpha, want) in [
            (0.0, 0),
            (0.1, 1),
            (0.25, 1),
            (0.3, 2),
            (0.5, 2),
            (0.75, 3),
            (0.8, 4),
            (1.0, 4),
            (2.0, 4),
            (-1.0, 0),
            (f32::NAN, 0),
        ] {
            assert_eq!(kept(&c, alpha), want, "alpha {alpha}");
        }
    }

    #[test]
    fn sample_coverage_truncates_and_inverts_and_ands_with_alpha() {
        let c = |value: f32, invert: bool| {
            Coverage::new(
                &ms(|m| {
                    m.sample_coverage = true;
                    m.coverage_value = value;
                    m.coverage_invert = invert;
                }),
                2,
            )
            .unwrap()
        };
        assert_eq!(kept(&c(0.25, false), 1.0), 1);
        assert_eq!(kept(&c(0.25, true), 1.0), 3);
        assert_eq!(kept(&c(0.6, false), 1.0), 2);
        assert_eq!(kept(&c(1.0, true), 1.0), 0);
        let both = Coverage::new(
            &ms(|m| {
                m.sample_coverage = true;
                m.coverage_value = 0.5;
                m.coverage_invert = true;
                m.alpha_to_coverage = true;
            }),
            2,
        )
        .unwrap();
        // Samples 2, 3 by the coverage, 0..3 by alpha 0.75: sample 2 is left.
        assert_eq!(kept(&both, 0.75), 1);
    }

    #[test]
    fn alpha_to_one_sets_alpha_and_keeps_every_sample() {
        let c = Coverage::new(&ms(|m| m.alpha_to_one = true), 2).unwrap();
        let mut col = [0.2, 0.4, 0.6, 0.3];
        assert!(c.apply(3, 5, &mut col));
        assert_eq!(col, [0.2, 0.4, 0.6, 1.0]);
        let mut cols = [[0.0, 0.0, 0.0, 0.5]; 5];
        assert_eq!(c.span(1, 1, &mut cols), 0b11111);
    }
}
