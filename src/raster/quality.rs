//! `SOFTGL_QUALITY`: how much error the rasterizer may trade for time, read once when a
//! context is created.
//!
//! | setting | perspective divide | level of detail | texture filter |
//! |---|---|---|---|
//! | `exact` | per pixel | per pixel | the spec's formulas in f64 for every texture |
//! | `balanced` (default) | per pixel | per pixel | f32 for 2D colour textures without border, REPEAT or CLAMP_TO_EDGE |
//! | `fast` | per 8-pixel span (1/w linear between exact ends) | per 8-pixel span | as balanced, bilinear weights in 8-bit fixed point |
//!
//! Every setting skips what cannot change the image (no 1/w when every w of a triangle
//! is equal, one λ per triangle when its derivatives are constant, no attribute nobody
//! reads); those shortcuts give the same bits as the per-pixel formulas.

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Quality {
    Exact,
    #[default]
    Balanced,
    Fast,
}

/// Pixels per exact perspective divide (and per λ) at [`Quality::Fast`].
pub const FAST_SPAN: usize = 8;

impl Quality {
    /// The setting named by `SOFTGL_QUALITY` (`exact`, `balanced`, `fast`; anything
    /// else, or unset, is the default).
    pub fn from_env() -> Quality {
        match std::env::var("SOFTGL_QUALITY").as_deref() {
            Ok("exact") => Quality::Exact,
            Ok("fast") => Quality::Fast,
            _ => Quality::Balanced,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Quality::Exact => "exact",
            Quality::Balanced => "balanced",
            Quality::Fast => "fast",
        }
    }
}
