//! SIMD levels chosen at run time: the one module outside the C boundary that holds
//! `unsafe`, because calling a function compiled for a CPU feature is only sound once
//! the CPU is known to have it.
//!
//! The span stages are written once, as plain Rust loops that LLVM vectorizes. A hot
//! stage gets a twin compiled with AVX2 enabled ([`avx2_twin!`]: the same body inlined
//! into a `#[target_feature(enable = "avx2")]` function), and [`dispatch`] calls the
//! twin when the level is AVX2. The twins enable AVX2 alone, never FMA, and LLVM never
//! contracts a multiply and an add without fast-math flags, so every level performs the
//! same IEEE operations in the same order: images are byte-identical at every level
//! (`tests/simd_levels.rs` renders the lecture programs at each one).
//!
//! `SOFTGL_SIMD=sse2` or `avx2` forces a level (`avx2` where the CPU lacks it falls back
//! to SSE2 with a warning); by default the best the CPU has. SSE2 is the x86-64
//! baseline the library is compiled for, and the only level on other architectures.

use std::sync::OnceLock;

/// A SIMD level the span stages run at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// The baseline build (SSE2 on x86-64).
    Sse2,
    /// 256-bit AVX2 twins of the hot stages.
    Avx2,
}

impl Level {
    pub fn name(self) -> &'static str {
        match self {
            Level::Sse2 => "sse2",
            Level::Avx2 => "avx2",
        }
    }
}

/// Whether this CPU can run the AVX2 twins.
pub fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The process's level: `SOFTGL_SIMD`, else the best the CPU has. Read once.
pub fn level() -> Level {
    static LEVEL: OnceLock<Level> = OnceLock::new();
    *LEVEL.get_or_init(|| {
        let best = if has_avx2() { Level::Avx2 } else { Level::Sse2 };
        match std::env::var("SOFTGL_SIMD").as_deref() {
            Err(_) | Ok("") | Ok("auto") => best,
            Ok("sse2") => Level::Sse2,
            Ok("avx2") if best == Level::Avx2 => Level::Avx2,
            Ok(other) => {
                eprintln!(
                    "softgl: SOFTGL_SIMD={other} is not available here (sse2, avx2 where the \
                     CPU has it, or auto); using {}",
                    best.name()
                );
                best
            }
        }
    })
}

/// `base(args)`, or `avx2(args)` at the AVX2 level. `avx2` must be an [`avx2_twin!`]
/// (a function whose only requirement is the AVX2 feature).
#[inline(always)]
pub fn dispatch<A, R>(args: A, base: fn(A) -> R, avx2: unsafe fn(A) -> R) -> R {
    if level() == Level::Avx2 {
        // SAFETY: the level is AVX2 only when `has_avx2()` found the feature on this
        // CPU, and `avx2` requires nothing but that feature (it is an `avx2_twin!`).
        unsafe { avx2(args) }
    } else {
        base(args)
    }
}

/// `avx2_twin!(fn NAME(ARGS: TYPE) -> RET = BODY);` defines `NAME`, which runs `BODY`
/// (an `#[inline(always)]` function of one argument) compiled with AVX2 enabled, for
/// [`dispatch`]. Generic parameters go in brackets after the name:
/// `avx2_twin!(fn NAME[const K: bool](a: T) -> R = BODY::<K>);`.
#[macro_export]
macro_rules! avx2_twin {
    (fn $name:ident $([$($g:tt)*])? ($arg:ident: $ty:ty) -> $ret:ty = $body:expr;) => {
        #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
        fn $name $(<$($g)*>)? ($arg: $ty) -> $ret {
            $body($arg)
        }
    };
}

/// Loads and stores between arrays and AVX registers, for kernels written with explicit
/// intrinsics (value intrinsics are safe inside `#[target_feature]` functions; moving
/// memory in and out is not). Each helper requires AVX2 like its callers, so it is only
/// ever called where the level is AVX2.
#[cfg(target_arch = "x86_64")]
pub mod x86 {
    use std::arch::x86_64::*;

    /// Eight f32s from `a`.
    ///
    /// # Safety
    /// Callable where AVX2 is enabled (an AVX2 kernel); nothing else is required.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn load_ps(a: &[f32; 8]) -> __m256 {
        // SAFETY: `a` is eight readable f32s; loadu has no alignment requirement.
        unsafe { _mm256_loadu_ps(a.as_ptr()) }
    }

    /// `v`'s eight f32s into `a`.
    ///
    /// # Safety
    /// Callable where AVX2 is enabled (an AVX2 kernel); nothing else is required.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn store_ps(a: &mut [f32; 8], v: __m256) {
        // SAFETY: `a` is eight writable f32s; storeu has no alignment requirement.
        unsafe { _mm256_storeu_ps(a.as_mut_ptr(), v) }
    }

    /// Eight u32s from `a`.
    ///
    /// # Safety
    /// Callable where AVX2 is enabled (an AVX2 kernel); nothing else is required.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn load_epi32(a: &[u32; 8]) -> __m256i {
        // SAFETY: `a` is 32 readable bytes; loadu has no alignment requirement.
        unsafe { _mm256_loadu_si256(a.as_ptr().cast()) }
    }

    /// `v`'s eight u32s into `a`.
    ///
    /// # Safety
    /// Callable where AVX2 is enabled (an AVX2 kernel); nothing else is required.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn store_epi32(a: &mut [u32; 8], v: __m256i) {
        // SAFETY: `a` is 32 writable bytes; storeu has no alignment requirement.
        unsafe { _mm256_storeu_si256(a.as_mut_ptr().cast(), v) }
    }

    /// The texels `table[k]` of the eight indices `idx` as little-endian u32s, each
    /// index clamped to the last texel (an empty table gives zeros): one gather.
    ///
    /// # Safety
    /// Callable where AVX2 is enabled (an AVX2 kernel); nothing else is required.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn gather_texels(table: &[[u8; 4]], idx: __m256i) -> __m256i {
        let Some(last) = table.len().checked_sub(1) else {
            return _mm256_setzero_si256();
        };
        let last = _mm256_set1_epi32(last.min(i32::MAX as usize) as i32);
        let k = _mm256_min_epu32(idx, last);
        // SAFETY: every index of `k` is at most `last` < table.len() (and below 2^31,
        // so positive as the gather's signed indices), each texel 4 readable bytes.
        unsafe { _mm256_i32gather_epi32::<4>(table.as_ptr().cast(), k) }
    }

    /// The texel pairs `table[k]`, `table[k + 1]` of the eight indices `idx`, as the
    /// eight first texels and the eight second ones (little-endian u32s), each index
    /// clamped to the last pair (a table of fewer than two texels gives zeros): two
    /// gathers of four 8-byte elements, where the texels one at a time take four.
    ///
    /// # Safety
    /// Callable where AVX2 is enabled (an AVX2 kernel); nothing else is required.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn gather_texel_pairs(table: &[[u8; 4]], idx: __m256i) -> (__m256i, __m256i) {
        let Some(last) = table.len().checked_sub(2) else {
            return (_mm256_setzero_si256(), _mm256_setzero_si256());
        };
        let last = _mm256_set1_epi32(last.min(i32::MAX as usize) as i32);
        let k = _mm256_min_epu32(idx, last);
        let (k0, k1) = (_mm256_castsi256_si128(k), _mm256_extracti128_si256::<1>(k));
        // SAFETY: every index of `k` is at most `last`, so texels k and k + 1 (the 8
        // bytes read at 4·k) lie in the table, and below 2^31 (positive as the
        // gather's signed indices).
        let (g0, g1) = unsafe {
            (
                _mm256_i32gather_epi64::<4>(table.as_ptr().cast(), k0),
                _mm256_i32gather_epi64::<4>(table.as_ptr().cast(), k1),
            )
        };
        // (lo0 hi0 lo1 hi1 | lo2 hi2 lo3 hi3), (lo4 … | …) → lo0..lo7 and hi0..hi7.
        let (a, b) = (_mm256_castsi256_ps(g0), _mm256_castsi256_ps(g1));
        let lo = _mm256_castps_si256(_mm256_shuffle_ps::<0x88>(a, b));
        let hi = _mm256_castps_si256(_mm256_shuffle_ps::<0xdd>(a, b));
        (
            _mm256_permute4x64_epi64::<0xd8>(lo),
            _mm256_permute4x64_epi64::<0xd8>(hi),
        )
    }
}
