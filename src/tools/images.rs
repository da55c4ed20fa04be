//! Images for the C tests: reading the programs' PPM output, PNG goldens, and the
//! difference metrics the manifest's thresholds are written in.

use std::fmt;
use std::path::Path;

/// An RGB image, 8 bits a channel, top row first.
#[derive(Clone, PartialEq, Eq)]
pub struct Img {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
}

impl Img {
    /// Parses a binary PPM (P6, maxval 255), as the lecture programs write it.
    pub fn from_ppm(bytes: &[u8]) -> Result<Img, String> {
        let mut pos = 0;
        let mut fields = Vec::new();
        while fields.len() < 4 {
            // Skip whitespace and comments between header fields.
            while pos < bytes.len() && (bytes[pos].is_ascii_whitespace() || bytes[pos] == b'#') {
                if bytes[pos] == b'#' {
                    while pos < bytes.len() && bytes[pos] != b'\n' {
                        pos += 1;
                    }
                } else {
                    pos += 1;
                }
            }
            let start = pos;
            while pos < bytes.len() && !bytes[pos].is_ascii_whitespace() {
                pos += 1;
            }
            if start == pos {
                return Err("truncated PPM header".into());
            }
            fields.push(String::from_utf8_lossy(&bytes[start..pos]).into_owned());
        }
        pos += 1; // the single whitespace byte before the raster
        if fields[0] != "P6" {
            return Err(format!("not a binary PPM (magic {:?})", fields[0]));
        }
        let num = |s: &str| {
            s.parse::<u32>()
                .map_err(|_| format!("bad PPM header field {s:?}"))
        };
        let (width, height, maxval) = (num(&fields[1])?, num(&fields[2])?, num(&fields[3])?);
        if maxval != 255 {
            return Err(format!("PPM maxval {maxval}, expected 255"));
        }
        let len = width as usize * height as usize * 3;
        let raster = bytes.get(pos..pos + len).ok_or_else(|| {
            format!(
                "PPM raster too short: {} bytes for {width}x{height}",
                bytes.len().saturating_sub(pos)
            )
        })?;
        Ok(Img {
            width,
            height,
            rgb: raster.to_vec(),
        })
    }

    /// Reads a PPM file.
    pub fn load_ppm(path: &Path) -> Result<Img, String> {
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Img::from_ppm(&bytes).map_err(|e| format!("{}: {e}", path.display()))
    }

    pub fn load_png(path: &Path) -> Result<Img, String> {
        let img = image::open(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?
            .to_rgb8();
        Ok(Img {
            width: img.width(),
            height: img.height(),
            rgb: img.into_raw(),
        })
    }

    pub fn save_png(&self, path: &Path) -> Result<(), String> {
        let img = image::RgbImage::from_raw(self.width, self.height, self.rgb.clone())
            .ok_or("image buffer of the wrong size")?;
        img.save(path)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }

    /// |a - b| per channel, scaled up so small errors are visible (x8, capped).
    pub fn amplified_difference(&self, other: &Img) -> Option<Img> {
        if (self.width, self.height) != (other.width, other.height) {
            return None;
        }
        let rgb = self
            .rgb
            .iter()
            .zip(&other.rgb)
            .map(|(&a, &b)| (a.abs_diff(b) as u32 * 8).min(255) as u8)
            .collect();
        Some(Img {
            width: self.width,
            height: self.height,
            rgb,
        })
    }
}

/// How far one image is from another.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diff {
    /// Largest difference of any channel of any pixel (0..=255).
    pub max: u8,
    /// Share of pixels, in percent, where some channel differs by more than 2.
    pub over2: f64,
    /// The same for more than 8.
    pub over8: f64,
    /// Peak signal-to-noise ratio over the RGB samples, in dB; infinite when equal.
    pub psnr: f64,
}

impl Diff {
    pub fn between(a: &Img, b: &Img) -> Result<Diff, String> {
        if (a.width, a.height) != (b.width, b.height) {
            return Err(format!(
                "size {}x{} vs {}x{}",
                a.width, a.height, b.width, b.height
            ));
        }
        let (mut max, mut over2, mut over8, mut sq) = (0u8, 0u64, 0u64, 0u64);
        for (pa, pb) in a.rgb.chunks_exact(3).zip(b.rgb.chunks_exact(3)) {
            let d = (0..3).map(|c| pa[c].abs_diff(pb[c])).max().unwrap_or(0);
            max = max.max(d);
            over2 += u64::from(d > 2);
            over8 += u64::from(d > 8);
            sq += (0..3)
                .map(|c| u64::from(pa[c].abs_diff(pb[c])).pow(2))
                .sum::<u64>();
        }
        let pixels = (a.width as u64 * a.height as u64).max(1);
        let mse = sq as f64 / (pixels * 3) as f64;
        let psnr = if sq == 0 {
            f64::INFINITY
        } else {
            10.0 * (255.0f64 * 255.0 / mse).log10()
        };
        Ok(Diff {
            max,
            over2: 100.0 * over2 as f64 / pixels as f64,
            over8: 100.0 * over8 as f64 / pixels as f64,
            psnr,
        })
    }
}

impl fmt::Display for Diff {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} / {:.3}% / {:.3}% / {}",
            self.max,
            self.over2,
            self.over8,
            fmt_psnr(self.psnr)
        )
    }
}

pub fn fmt_psnr(psnr: f64) -> String {
    if psnr.is_infinite() {
        "inf".into()
    } else {
        format!("{psnr:.2}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(rgb: &[u8]) -> Img {
        Img {
            width: (rgb.len() / 3) as u32,
            height: 1,
            rgb: rgb.to_vec(),
        }
    }

    #[test]
    fn identical_images_have_infinite_psnr() {
        let a = img(&[1, 2, 3, 4, 5, 6]);
        let d = Diff::between(&a, &a).unwrap();
        assert_eq!((d.max, d.over2, d.over8), (0, 0.0, 0.0));
        assert!(d.psnr.is_infinite());
    }

    #[test]
    fn metrics_count_pixels_not_channels() {
        let a = img(&[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
        let b = img(&[3, 9, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0]);
        let d = Diff::between(&a, &b).unwrap();
        assert_eq!(d.max, 9);
        assert_eq!(d.over2, 25.0);
        assert_eq!(d.over8, 25.0);
        let mse = (9.0 + 81.0 + 4.0) / 12.0;
        assert!((d.psnr - 10.0 * (65025.0f64 / mse).log10()).abs() < 1e-9);
    }

    #[test]
    fn ppm_header_with_comment_and_whitespace_raster() {
        // The raster starts with bytes that look like whitespace.
        let mut ppm = b"P6\n# made by hand\n2 1\n255\n".to_vec();
        ppm.extend_from_slice(&[b'\n', b' ', 9, 10, 11, 12]);
        let i = Img::from_ppm(&ppm).unwrap();
        assert_eq!((i.width, i.height), (2, 1));
        assert_eq!(i.rgb, vec![b'\n', b' ', 9, 10, 11, 12]);
        assert!(Img::from_ppm(b"P6\n2 2\n255\n\x00").is_err());
    }
}
