//! EGLConfigs: softgl's RGBA8 colour buffer with the depth, stencil and sample counts
//! its OSMesa and GLX visuals offer (no accumulation buffer: EGL has no attribute for
//! one). Selection and sorting follow EGL 1.5 section 3.4.1 (table 3.4).

use std::ffi::c_int;

use super::consts::*;
use crate::glx::xlib::XVisualInfo;

/// Samples a pixel of a multisample config (the GLX configs' count).
pub const SAMPLES: i32 = crate::glx::config::SAMPLES;
/// Largest pbuffer side (as the viewport's limit).
pub const MAX_PBUFFER: i32 = crate::state::MAX_VIEWPORT;

/// (depth, stencil, samples) of each config, in the order eglGetConfigs returns them.
const BUFFERS: [(i32, i32, i32); 8] = [
    (0, 0, 0),
    (16, 0, 0),
    (24, 0, 0),
    (24, 8, 0),
    (0, 0, SAMPLES),
    (16, 0, SAMPLES),
    (24, 0, SAMPLES),
    (24, 8, SAMPLES),
];

/// One EGLConfig. The handles C holds point at these; they live as long as the process.
pub struct Config {
    /// The display's address, so a config of another display is refused.
    pub dpy: usize,
    pub id: i32,
    pub depth: i32,
    pub stencil: i32,
    pub samples: i32,
    /// The X visual windows of this config use (X11 displays only).
    pub visual: Option<XVisualInfo>,
}

// SAFETY: the visual pointer inside XVisualInfo is only passed back to Xlib.
unsafe impl Send for Config {}
unsafe impl Sync for Config {}

/// The configs of one display.
pub fn make(dpy: usize, visual: Option<XVisualInfo>) -> Vec<&'static Config> {
    BUFFERS
        .iter()
        .enumerate()
        .map(|(i, &(depth, stencil, samples))| {
            &*Box::leak(Box::new(Config {
                dpy,
                id: i as i32 + 1,
                depth,
                stencil,
                samples,
                visual,
            }))
        })
        .collect()
}

impl Config {
    pub fn surface_type(&self) -> i32 {
        EGL_PBUFFER_BIT
            | if self.visual.is_some() {
                EGL_WINDOW_BIT | EGL_PIXMAP_BIT
            } else {
                0
            }
    }

    /// The value of an attribute of table 3.1, or None for one that is not.
    pub fn attrib(&self, a: i32) -> Option<i32> {
        Some(match a {
            EGL_BUFFER_SIZE => 32,
            EGL_RED_SIZE | EGL_GREEN_SIZE | EGL_BLUE_SIZE | EGL_ALPHA_SIZE => 8,
            EGL_LUMINANCE_SIZE | EGL_ALPHA_MASK_SIZE => 0,
            EGL_COLOR_BUFFER_TYPE => EGL_RGB_BUFFER,
            EGL_BIND_TO_TEXTURE_RGB | EGL_BIND_TO_TEXTURE_RGBA => EGL_FALSE as i32,
            EGL_CONFIG_CAVEAT => EGL_NONE,
            EGL_CONFIG_ID => self.id,
            // OpenGL 1.5 and OpenGL ES 1.1 contexts render to every config. Only OpenGL
            // is claimed conformant, as before: no ES conformance suite has been run.
            EGL_RENDERABLE_TYPE => EGL_OPENGL_BIT | EGL_OPENGL_ES_BIT,
            EGL_CONFORMANT => EGL_OPENGL_BIT,
            EGL_DEPTH_SIZE => self.depth,
            EGL_STENCIL_SIZE => self.stencil,
            EGL_LEVEL => 0,
            EGL_MAX_PBUFFER_WIDTH | EGL_MAX_PBUFFER_HEIGHT => MAX_PBUFFER,
            EGL_MAX_PBUFFER_PIXELS => MAX_PBUFFER.saturating_mul(MAX_PBUFFER),
            // No retrace to wait for: a swap never waits (eglSwapInterval clamps to 0).
            EGL_MAX_SWAP_INTERVAL | EGL_MIN_SWAP_INTERVAL => 0,
            // X cannot draw into softgl's buffers.
            EGL_NATIVE_RENDERABLE => EGL_FALSE as i32,
            EGL_NATIVE_VISUAL_ID => self.visual.map_or(0, |v| v.visualid as i32),
            EGL_NATIVE_VISUAL_TYPE => self.visual.map_or(EGL_NONE, |v| v.class),
            EGL_SAMPLE_BUFFERS => (self.samples > 0) as i32,
            EGL_SAMPLES => self.samples,
            EGL_SURFACE_TYPE => self.surface_type(),
            EGL_TRANSPARENT_TYPE => EGL_NONE,
            EGL_TRANSPARENT_RED_VALUE
            | EGL_TRANSPARENT_GREEN_VALUE
            | EGL_TRANSPARENT_BLUE_VALUE => 0,
            _ => return None,
        })
    }

    pub fn visual(&self) -> crate::context::Visual {
        crate::context::Visual {
            depth_bits: self.depth as u32,
            stencil_bits: self.stencil as u32,
            accum_bits: 0,
            scale: if self.samples > 0 {
                crate::framebuffer::fbo::MSAA_SCALE
            } else {
                1
            },
        }
    }
}

/// How a requested value is compared (table 3.4's "selection criteria").
#[derive(Clone, Copy, PartialEq)]
enum Rule {
    AtLeast,
    Exact,
    Mask,
    /// Not used for selection (the maximum pbuffer sizes, the native visual).
    Ignored,
}

/// Table 3.4: each attribute eglChooseConfig takes, its default and its rule.
const CRITERIA: &[(i32, i32, Rule)] = &[
    (EGL_BUFFER_SIZE, 0, Rule::AtLeast),
    (EGL_RED_SIZE, 0, Rule::AtLeast),
    (EGL_GREEN_SIZE, 0, Rule::AtLeast),
    (EGL_BLUE_SIZE, 0, Rule::AtLeast),
    (EGL_LUMINANCE_SIZE, 0, Rule::AtLeast),
    (EGL_ALPHA_SIZE, 0, Rule::AtLeast),
    (EGL_ALPHA_MASK_SIZE, 0, Rule::AtLeast),
    (EGL_BIND_TO_TEXTURE_RGB, EGL_DONT_CARE, Rule::Exact),
    (EGL_BIND_TO_TEXTURE_RGBA, EGL_DONT_CARE, Rule::Exact),
    (EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER, Rule::Exact),
    (EGL_CONFIG_CAVEAT, EGL_DONT_CARE, Rule::Exact),
    (EGL_CONFIG_ID, EGL_DONT_CARE, Rule::Exact),
    (EGL_CONFORMANT, 0, Rule::Mask),
    (EGL_DEPTH_SIZE, 0, Rule::AtLeast),
    (EGL_LEVEL, 0, Rule::Exact),
    (EGL_MAX_PBUFFER_WIDTH, 0, Rule::Ignored),
    (EGL_MAX_PBUFFER_HEIGHT, 0, Rule::Ignored),
    (EGL_MAX_PBUFFER_PIXELS, 0, Rule::Ignored),
    (EGL_MAX_SWAP_INTERVAL, EGL_DONT_CARE, Rule::Exact),
    (EGL_MIN_SWAP_INTERVAL, EGL_DONT_CARE, Rule::Exact),
    (EGL_NATIVE_RENDERABLE, EGL_DONT_CARE, Rule::Exact),
    (EGL_NATIVE_VISUAL_ID, 0, Rule::Ignored),
    (EGL_NATIVE_VISUAL_TYPE, EGL_DONT_CARE, Rule::Exact),
    (EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, Rule::Mask),
    (EGL_SAMPLE_BUFFERS, 0, Rule::AtLeast),
    (EGL_SAMPLES, 0, Rule::AtLeast),
    (EGL_STENCIL_SIZE, 0, Rule::AtLeast),
    (EGL_SURFACE_TYPE, EGL_WINDOW_BIT, Rule::Mask),
    (EGL_TRANSPARENT_TYPE, EGL_NONE, Rule::Exact),
    (EGL_TRANSPARENT_RED_VALUE, EGL_DONT_CARE, Rule::Exact),
    (EGL_TRANSPARENT_GREEN_VALUE, EGL_DONT_CARE, Rule::Exact),
    (EGL_TRANSPARENT_BLUE_VALUE, EGL_DONT_CARE, Rule::Exact),
];

/// A parsed eglChooseConfig attribute list.
pub struct Request {
    values: Vec<(i32, i32)>,
    /// EGL_MATCH_NATIVE_PIXMAP was given a pixmap: softgl has no pixmap configs.
    pixmap: bool,
}

impl Request {
    /// Parse (attribute, value) pairs; Err(EGL_BAD_ATTRIBUTE) for an attribute table
    /// 3.4 does not list or a value out of its range.
    pub fn from_pairs(pairs: &[(i32, i32)]) -> Result<Request, i32> {
        let mut values: Vec<(i32, i32)> = CRITERIA.iter().map(|&(a, d, _)| (a, d)).collect();
        let mut pixmap = false;
        for &(a, v) in pairs {
            if a == EGL_MATCH_NATIVE_PIXMAP {
                pixmap = v != EGL_NONE;
                continue;
            }
            let Some(slot) = values.iter_mut().find(|(k, _)| *k == a) else {
                return Err(EGL_BAD_ATTRIBUTE);
            };
            let rule = CRITERIA
                .iter()
                .find(|c| c.0 == a)
                .map_or(Rule::Exact, |c| c.2);
            if rule == Rule::AtLeast && v < 0 && v != EGL_DONT_CARE {
                return Err(EGL_BAD_ATTRIBUTE);
            }
            slot.1 = v;
        }
        Ok(Request { values, pixmap })
    }

    fn get(&self, a: i32) -> i32 {
        self.values.iter().find(|(k, _)| *k == a).map_or(0, |v| v.1)
    }

    fn matches(&self, c: &Config) -> bool {
        if self.pixmap {
            return false;
        }
        // A config ID selects that config whatever else is asked (section 3.4.1.2).
        let id = self.get(EGL_CONFIG_ID);
        if id != EGL_DONT_CARE {
            return c.id == id;
        }
        CRITERIA.iter().all(|&(a, _, rule)| {
            let want = self.get(a);
            let have = c.attrib(a).unwrap_or(0);
            match rule {
                _ if want == EGL_DONT_CARE => true,
                Rule::AtLeast => have >= want,
                Rule::Exact => have == want,
                Rule::Mask => have & want == want,
                Rule::Ignored => true,
            }
        })
    }

    /// The matching configs, best first (section 3.4.1.2's sort order).
    pub fn choose(&self, configs: &[&'static Config]) -> Vec<&'static Config> {
        let mut out: Vec<&'static Config> = configs
            .iter()
            .copied()
            .filter(|c| self.matches(c))
            .collect();
        // Larger total colour bits of the channels asked for first: every config has
        // the same colour, so only the special caveat and the smaller-first keys
        // order them.
        let key = |c: &Config| {
            (
                c.attrib(EGL_BUFFER_SIZE),
                c.attrib(EGL_SAMPLE_BUFFERS),
                c.samples,
                c.depth,
                c.stencil,
                c.id,
            )
        };
        out.sort_by_key(|c| key(c));
        out
    }
}

/// The value pairs of an EGL_NONE-terminated EGLint list whose attributes are all
/// `known`, or Err(EGL_BAD_ATTRIBUTE) at the first that is not, before anything after
/// it is read (a list may end right after a bad attribute), or when it runs past a
/// sane length.
///
/// # Safety
/// `list` is NULL or an EGL_NONE-terminated list of pairs (up to a bad attribute).
pub unsafe fn pairs(
    list: *const c_int,
    known: impl Fn(i32) -> bool,
) -> Result<Vec<(i32, i32)>, i32> {
    let mut out = Vec::new();
    if list.is_null() {
        return Ok(out);
    }
    for i in 0.. {
        // SAFETY: the caller's contract: pairs up to EGL_NONE.
        let key = unsafe { list.add(2 * i).read_unaligned() };
        if key == EGL_NONE {
            return Ok(out);
        }
        if i > 4096 || !known(key) {
            return Err(EGL_BAD_ATTRIBUTE);
        }
        // SAFETY: a known key is followed by its value.
        let val = unsafe { list.add(2 * i + 1).read_unaligned() };
        out.push((key, val));
    }
    Ok(out)
}

/// As `pairs`, for EGL 1.5's EGLAttrib (pointer-sized) lists.
///
/// # Safety
/// `list` is NULL or an EGL_NONE-terminated list of pairs (up to a bad attribute).
pub unsafe fn attrib_pairs(
    list: *const isize,
    known: impl Fn(i32) -> bool,
) -> Result<Vec<(i32, isize)>, i32> {
    let mut out = Vec::new();
    if list.is_null() {
        return Ok(out);
    }
    for i in 0.. {
        // SAFETY: the caller's contract: pairs up to EGL_NONE.
        let key = unsafe { list.add(2 * i).read_unaligned() };
        if key == EGL_NONE as isize {
            return Ok(out);
        }
        if i > 4096 || i32::try_from(key).map_or(true, |k| !known(k)) {
            return Err(EGL_BAD_ATTRIBUTE);
        }
        // SAFETY: a known key is followed by its value.
        let val = unsafe { list.add(2 * i + 1).read_unaligned() };
        out.push((key as i32, val));
    }
    Ok(out)
}

/// The attributes eglChooseConfig takes.
pub fn is_config_attrib(a: i32) -> bool {
    a == EGL_MATCH_NATIVE_PIXMAP || CRITERIA.iter().any(|c| c.0 == a)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn list() -> Vec<&'static Config> {
        make(1, None)
    }

    #[test]
    fn default_request_wants_es_and_windows() {
        // Table 3.4's defaults ask for OpenGL ES and windows: on a display without X
        // softgl's configs are pbuffer configs, so none matches.
        let r = Request::from_pairs(&[]).unwrap();
        assert!(r.choose(&list()).is_empty());
    }

    #[test]
    fn mujoco_request_gets_depth_and_stencil() {
        let r = Request::from_pairs(&[
            (EGL_RED_SIZE, 8),
            (EGL_DEPTH_SIZE, 24),
            (EGL_STENCIL_SIZE, 8),
            (EGL_SURFACE_TYPE, EGL_PBUFFER_BIT),
            (EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT),
        ])
        .unwrap();
        let got = r.choose(&list());
        assert_eq!(got.len(), 2);
        assert_eq!((got[0].depth, got[0].stencil, got[0].samples), (24, 8, 0));
        assert_eq!(got[1].samples, SAMPLES);
    }

    #[test]
    fn smaller_buffers_sort_first() {
        let r = Request::from_pairs(&[
            (EGL_SURFACE_TYPE, EGL_PBUFFER_BIT),
            (EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT),
        ])
        .unwrap();
        let got = r.choose(&list());
        assert_eq!(got.len(), 8);
        assert_eq!((got[0].depth, got[0].samples), (0, 0));
        assert!(got.windows(2).all(|w| w[0].samples <= w[1].samples));
    }

    #[test]
    fn es_pbuffer_request_matches_every_config() {
        let r = Request::from_pairs(&[(EGL_SURFACE_TYPE, EGL_PBUFFER_BIT)]).unwrap();
        assert_eq!(r.choose(&list()).len(), 8);
        // Conformance is claimed for OpenGL only.
        let r = Request::from_pairs(&[
            (EGL_SURFACE_TYPE, EGL_PBUFFER_BIT),
            (EGL_CONFORMANT, EGL_OPENGL_ES_BIT),
        ])
        .unwrap();
        assert!(r.choose(&list()).is_empty());
    }

    #[test]
    fn config_id_overrides_the_rest() {
        let r = Request::from_pairs(&[(EGL_CONFIG_ID, 4), (EGL_DEPTH_SIZE, 32)]).unwrap();
        let got = r.choose(&list());
        assert_eq!(got.len(), 1);
        assert_eq!(got[0].id, 4);
    }

    #[test]
    fn unknown_attribute_is_refused() {
        assert_eq!(
            Request::from_pairs(&[(0x1234, 1)]).err(),
            Some(EGL_BAD_ATTRIBUTE)
        );
        assert_eq!(
            Request::from_pairs(&[(EGL_DEPTH_SIZE, -3)]).err(),
            Some(EGL_BAD_ATTRIBUTE)
        );
    }
}
