//! GLXFBConfigs and GLX visuals. Each is an X server visual (TrueColor or DirectColor:
//! its colour channels) paired with buffers softgl provides (double buffering, depth,
//! stencil, accumulation, 4 samples a pixel: GLX_ARB_multisample); selection and
//! sorting follow GLX 1.4 section 3.3.3 (table 3.4).

use std::collections::HashMap;
use std::ffi::c_int;
use std::sync::Mutex;

use super::consts::*;
use super::xlib::*;

/// Bits per channel of the accumulation buffer a config has (as OSMesa's, 16 signed).
pub const ACCUM_BITS: i32 = 16;
/// Samples a pixel of a multisample config: the 4 (a 2×2 block in storage) of softgl's multisample
/// framebuffers (as its multisample renderbuffers; Mesa's GLX on Xvfb offers 4 too).
pub const SAMPLES: i32 = 4;
const MSAA_SCALE: i32 = crate::framebuffer::fbo::MSAA_SCALE;
/// Largest pbuffer side (as the viewport's limit).
pub const MAX_PBUFFER: i32 = crate::state::MAX_VIEWPORT;

/// One GLXFBConfig. The handles C holds point at these; they live as long as the process.
pub struct Config {
    pub dpy: usize,
    pub screen: c_int,
    pub id: c_int,
    pub visual: XVisualInfo,
    pub double_buffer: bool,
    pub depth: i32,
    pub stencil: i32,
    /// Bits per accumulation channel: 0 (none) or ACCUM_BITS.
    pub accum: i32,
    /// Samples a pixel: 0 (single-sample) or SAMPLES.
    pub samples: i32,
}

// SAFETY: the visual pointer inside XVisualInfo is only passed back to Xlib.
unsafe impl Send for Config {}
unsafe impl Sync for Config {}

/// Bits of a channel mask.
fn bits(mask: std::ffi::c_ulong) -> i32 {
    mask.count_ones() as i32
}

impl Config {
    pub fn red(&self) -> i32 {
        bits(self.visual.red_mask)
    }
    pub fn green(&self) -> i32 {
        bits(self.visual.green_mask)
    }
    pub fn blue(&self) -> i32 {
        bits(self.visual.blue_mask)
    }
    /// softgl's colour buffer keeps alpha whatever the window can show.
    pub fn alpha(&self) -> i32 {
        8
    }

    /// The value of a GLX attribute (tables 3.1 and 3.4), or None for an unknown one.
    pub fn attrib(&self, a: c_int) -> Option<c_int> {
        let visual_type = if self.visual.class == DirectColor {
            GLX_DIRECT_COLOR
        } else {
            GLX_TRUE_COLOR
        };
        Some(match a {
            GLX_FBCONFIG_ID => self.id,
            GLX_BUFFER_SIZE => self.red() + self.green() + self.blue() + self.alpha(),
            GLX_LEVEL => 0,
            GLX_DOUBLEBUFFER => self.double_buffer as c_int,
            GLX_STEREO => 0,
            GLX_AUX_BUFFERS => 0,
            GLX_RED_SIZE => self.red(),
            GLX_GREEN_SIZE => self.green(),
            GLX_BLUE_SIZE => self.blue(),
            GLX_ALPHA_SIZE => self.alpha(),
            GLX_DEPTH_SIZE => self.depth,
            GLX_STENCIL_SIZE => self.stencil,
            GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE
            | GLX_ACCUM_ALPHA_SIZE => self.accum,
            GLX_SAMPLE_BUFFERS => (self.samples > 0) as c_int,
            GLX_SAMPLES => self.samples,
            GLX_RENDER_TYPE => GLX_RGBA_BIT,
            GLX_DRAWABLE_TYPE => GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT,
            GLX_X_RENDERABLE => 1,
            GLX_X_VISUAL_TYPE => visual_type,
            GLX_VISUAL_ID => self.visual.visualid as c_int,
            GLX_SCREEN => self.screen,
            GLX_CONFIG_CAVEAT => GLX_NONE,
            GLX_TRANSPARENT_TYPE => GLX_NONE,
            GLX_TRANSPARENT_INDEX_VALUE
            | GLX_TRANSPARENT_RED_VALUE
            | GLX_TRANSPARENT_GREEN_VALUE
            | GLX_TRANSPARENT_BLUE_VALUE
            | GLX_TRANSPARENT_ALPHA_VALUE => 0,
            GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT => MAX_PBUFFER,
            GLX_MAX_PBUFFER_PIXELS => MAX_PBUFFER.saturating_mul(MAX_PBUFFER),
            // GLX 1.2's GLX_USE_GL and GLX_RGBA for glXGetConfig.
            GLX_USE_GL | GLX_RGBA => 1,
            _ => return None,
        })
    }

    pub fn visual(&self) -> crate::context::Visual {
        crate::context::Visual {
            depth_bits: self.depth as u32,
            stencil_bits: self.stencil as u32,
            accum_bits: self.accum as u32,
            scale: if self.samples > 0 { MSAA_SCALE } else { 1 },
        }
    }
}

/// The buffers softgl offers with each visual: (double buffered, depth, stencil, accum,
/// samples). Those with an accumulation buffer come after the others, so that among
/// equals (table 3.4 puts accumulation bits after depth and stencil) a program that
/// asks for none gets none; the multisample ones (no accumulation buffer, as Mesa's)
/// come last, and sort after single-sample ones (table 3.4's rules 6 and 7).
type Buffers = (bool, i32, i32, i32, i32);
const BUFFERS: [Buffers; 18] = [
    (false, 0, 0, 0, 0),
    (false, 16, 0, 0, 0),
    (false, 24, 0, 0, 0),
    (false, 24, 8, 0, 0),
    (true, 0, 0, 0, 0),
    (true, 16, 0, 0, 0),
    (true, 24, 0, 0, 0),
    (true, 24, 8, 0, 0),
    (false, 24, 8, ACCUM_BITS, 0),
    (true, 24, 8, ACCUM_BITS, 0),
    (false, 0, 0, 0, SAMPLES),
    (false, 16, 0, 0, SAMPLES),
    (false, 24, 0, 0, SAMPLES),
    (false, 24, 8, 0, SAMPLES),
    (true, 0, 0, 0, SAMPLES),
    (true, 16, 0, 0, SAMPLES),
    (true, 24, 0, 0, SAMPLES),
    (true, 24, 8, 0, SAMPLES),
];

/// BUFFERS in the order visuals of one layout are given them when each config has a
/// visual of its own: most capable first, multisample ones after the others.
const BY_VISUAL: [Buffers; 18] = [
    (true, 24, 8, ACCUM_BITS, 0),
    (true, 24, 8, 0, 0),
    (false, 24, 8, ACCUM_BITS, 0),
    (false, 24, 8, 0, 0),
    (true, 24, 0, 0, 0),
    (true, 16, 0, 0, 0),
    (true, 0, 0, 0, 0),
    (false, 24, 0, 0, 0),
    (false, 16, 0, 0, 0),
    (false, 0, 0, 0, 0),
    (true, 24, 8, 0, SAMPLES),
    (false, 24, 8, 0, SAMPLES),
    (true, 24, 0, 0, SAMPLES),
    (true, 16, 0, 0, SAMPLES),
    (true, 0, 0, 0, SAMPLES),
    (false, 24, 0, 0, SAMPLES),
    (false, 16, 0, 0, SAMPLES),
    (false, 0, 0, 0, SAMPLES),
];

/// A visual GL can draw to: true or direct colour, with up to 8 bits a channel.
pub fn usable(v: &XVisualInfo) -> bool {
    matches!(v.class, TrueColor | DirectColor)
        && v.depth >= 15
        && [v.red_mask, v.green_mask, v.blue_mask]
            .iter()
            .all(|&m| (1..=8).contains(&bits(m)))
}

struct Screen {
    /// (visual id, Visual pointer) of the X visuals the list was built from.
    key: Vec<(VisualID, usize)>,
    configs: Vec<&'static Config>,
}

static SCREENS: Mutex<Option<HashMap<(usize, c_int), Screen>>> = Mutex::new(None);
/// Every config handed out, to check handles from C.
static LIVE: Mutex<Vec<usize>> = Mutex::new(Vec::new());

/// Forget the screens of a Display that closed.
pub(crate) fn forget_display(dpy: usize) {
    if let Some(m) = SCREENS.lock().unwrap_or_else(|e| e.into_inner()).as_mut() {
        m.retain(|k, _| k.0 != dpy);
    }
}

/// The configs of a screen, in the order glXGetFBConfigs returns them. The list is
/// rebuilt when the server's visuals differ from last time (a Display closed and
/// another opened at the same address); old handles stay valid memory.
pub(crate) fn configs(x: &Xlib, dpy: *mut Display, screen: c_int) -> Vec<&'static Config> {
    // SAFETY: dpy is the program's live Display.
    if dpy.is_null() || screen < 0 || screen >= unsafe { (x.XScreenCount)(dpy) } {
        return Vec::new();
    }
    super::watch_display(x, dpy);
    // SAFETY: zeroed XVisualInfo is a valid template (only the screen is read).
    let mut tmpl: XVisualInfo = unsafe { std::mem::zeroed() };
    tmpl.screen = screen;
    let mut n: c_int = 0;
    // SAFETY: live Display; the template and count are valid pointers.
    let list = unsafe { (x.XGetVisualInfo)(dpy, VisualScreenMask, &mut tmpl, &mut n) };
    let visuals: Vec<XVisualInfo> = if list.is_null() || n <= 0 {
        Vec::new()
    } else {
        // SAFETY: Xlib returned n entries.
        let v = unsafe { std::slice::from_raw_parts(list, n as usize) }.to_vec();
        // SAFETY: the list came from XGetVisualInfo.
        unsafe { (x.XFree)(list.cast()) };
        v
    };
    let usable: Vec<XVisualInfo> = visuals.into_iter().filter(usable).collect();
    let key: Vec<(VisualID, usize)> = usable
        .iter()
        .map(|v| (v.visualid, v.visual as usize))
        .collect();
    let mut g = SCREENS.lock().unwrap_or_else(|e| e.into_inner());
    let map = g.get_or_insert_with(HashMap::new);
    if let Some(s) = map.get(&(dpy as usize, screen))
        && s.key == key
    {
        return s.configs.clone();
    }
    // Visuals of one colour layout: a server with GLX exports one per server config,
    // so there are usually enough to give each of softgl's configs a visual of its
    // own, and a visual then stands for exactly one config (glXGetConfig and
    // glXCreateContext on it agree with glXGetVisualFromFBConfig). A server with
    // fewer (no GLX, or few visuals) has its visuals shared by several configs.
    let layout = |v: &XVisualInfo| (v.class, v.depth, v.red_mask, v.green_mask, v.blue_mask);
    let mut total: HashMap<_, usize> = HashMap::new();
    for v in &usable {
        *total.entry(layout(v)).or_default() += 1;
    }
    let mut seen: HashMap<_, usize> = HashMap::new();
    let mut configs = Vec::new();
    for v in &usable {
        let i = seen.entry(layout(v)).or_default();
        let own = total[&layout(v)] >= BUFFERS.len();
        let variants: &[Buffers] = if own {
            // The first visual (often the default one) gets the most capable buffers,
            // as do those beyond the eighteen.
            let k = if *i < BY_VISUAL.len() { *i } else { 0 };
            std::slice::from_ref(&BY_VISUAL[k])
        } else {
            &BUFFERS
        };
        *i += 1;
        for &(double_buffer, depth, stencil, accum, samples) in variants {
            let c: &'static Config = Box::leak(Box::new(Config {
                dpy: dpy as usize,
                screen,
                id: configs.len() as c_int + 1,
                visual: *v,
                double_buffer,
                depth,
                stencil,
                accum,
                samples,
            }));
            configs.push(c);
        }
    }
    LIVE.lock()
        .unwrap_or_else(|e| e.into_inner())
        .extend(configs.iter().map(|c| *c as *const Config as usize));
    map.insert(
        (dpy as usize, screen),
        Screen {
            key,
            configs: configs.clone(),
        },
    );
    configs
}

/// The config behind a handle from C, if it is one softgl made for this display.
pub(crate) fn lookup(dpy: *mut Display, p: *const Config) -> Option<&'static Config> {
    if p.is_null() {
        return None;
    }
    let live = LIVE.lock().unwrap_or_else(|e| e.into_inner());
    if !live.contains(&(p as usize)) {
        return None;
    }
    // SAFETY: p is one of the leaked, never freed configs.
    let c: &'static Config = unsafe { &*p };
    (c.dpy == dpy as usize).then_some(c)
}

/// How table 3.4 matches one attribute.
#[derive(Clone, Copy, PartialEq)]
enum Criterion {
    AtLeast,
    Exact,
    Mask,
    Ignored,
}

/// (attribute, default, criterion) of table 3.4.
const TABLE: &[(c_int, c_int, Criterion)] = {
    use Criterion::*;
    &[
        (GLX_FBCONFIG_ID, GLX_DONT_CARE, Exact),
        (GLX_BUFFER_SIZE, 0, AtLeast),
        (GLX_LEVEL, 0, Exact),
        (GLX_DOUBLEBUFFER, GLX_DONT_CARE, Exact),
        (GLX_STEREO, 0, Exact),
        (GLX_AUX_BUFFERS, 0, AtLeast),
        (GLX_RED_SIZE, 0, AtLeast),
        (GLX_GREEN_SIZE, 0, AtLeast),
        (GLX_BLUE_SIZE, 0, AtLeast),
        (GLX_ALPHA_SIZE, 0, AtLeast),
        (GLX_DEPTH_SIZE, 0, AtLeast),
        (GLX_STENCIL_SIZE, 0, AtLeast),
        (GLX_ACCUM_RED_SIZE, 0, AtLeast),
        (GLX_ACCUM_GREEN_SIZE, 0, AtLeast),
        (GLX_ACCUM_BLUE_SIZE, 0, AtLeast),
        (GLX_ACCUM_ALPHA_SIZE, 0, AtLeast),
        (GLX_SAMPLE_BUFFERS, 0, AtLeast),
        (GLX_SAMPLES, 0, AtLeast),
        (GLX_RENDER_TYPE, GLX_RGBA_BIT, Mask),
        (GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, Mask),
        (GLX_X_RENDERABLE, GLX_DONT_CARE, Exact),
        (GLX_X_VISUAL_TYPE, GLX_DONT_CARE, Exact),
        (GLX_CONFIG_CAVEAT, GLX_DONT_CARE, Exact),
        (GLX_TRANSPARENT_TYPE, GLX_NONE, Exact),
        (GLX_TRANSPARENT_INDEX_VALUE, GLX_DONT_CARE, Exact),
        (GLX_TRANSPARENT_RED_VALUE, GLX_DONT_CARE, Exact),
        (GLX_TRANSPARENT_GREEN_VALUE, GLX_DONT_CARE, Exact),
        (GLX_TRANSPARENT_BLUE_VALUE, GLX_DONT_CARE, Exact),
        (GLX_TRANSPARENT_ALPHA_VALUE, GLX_DONT_CARE, Exact),
        (GLX_MAX_PBUFFER_WIDTH, GLX_DONT_CARE, Ignored),
        (GLX_MAX_PBUFFER_HEIGHT, GLX_DONT_CARE, Ignored),
        (GLX_MAX_PBUFFER_PIXELS, GLX_DONT_CARE, Ignored),
        (GLX_VISUAL_ID, GLX_DONT_CARE, Ignored),
    ]
};

/// What a program asked for: every attribute of table 3.4 with its value.
pub struct Request {
    values: HashMap<c_int, c_int>,
    /// glXChooseVisual's rule: with GLX_DEPTH_SIZE 0, no depth buffer is preferred.
    prefer_no_depth: bool,
}

impl Request {
    /// From glXChooseFBConfig's (attribute, value) pairs; None for an unknown attribute.
    pub fn from_pairs(pairs: &[(c_int, c_int)]) -> Option<Request> {
        let mut values: HashMap<c_int, c_int> = TABLE.iter().map(|&(a, d, _)| (a, d)).collect();
        for &(a, v) in pairs {
            if !values.contains_key(&a) {
                return None;
            }
            values.insert(a, v);
        }
        Some(Request {
            values,
            prefer_no_depth: false,
        })
    }

    /// From glXChooseVisual's list (GLX 1.2 rules: booleans stand alone; without
    /// GLX_RGBA a colour-index visual is asked for; without GLX_DOUBLEBUFFER a single-
    /// buffered one). None for an unknown attribute.
    pub fn from_visual_list(list: &[c_int]) -> Option<Request> {
        let mut pairs = vec![
            (GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT),
            (GLX_DOUBLEBUFFER, 0),
            (GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT),
        ];
        let mut depth = 0;
        let mut i = 0;
        while i < list.len() {
            let a = list[i];
            let value = list.get(i + 1).copied();
            i += 1;
            match a {
                GLX_USE_GL => continue,
                GLX_RGBA => pairs.push((GLX_RENDER_TYPE, GLX_RGBA_BIT)),
                GLX_DOUBLEBUFFER => pairs.push((GLX_DOUBLEBUFFER, 1)),
                GLX_STEREO => pairs.push((GLX_STEREO, 1)),
                // A colour-index size: ignored for RGBA visuals (the only kind softgl has).
                GLX_BUFFER_SIZE => i += 1,
                _ => {
                    let v = value?;
                    i += 1;
                    if a == GLX_DEPTH_SIZE {
                        depth = v;
                    }
                    pairs.push((a, v));
                }
            }
        }
        let mut r = Request::from_pairs(&pairs)?;
        r.prefer_no_depth = depth == 0;
        Some(r)
    }

    fn get(&self, a: c_int) -> c_int {
        self.values.get(&a).copied().unwrap_or(GLX_DONT_CARE)
    }

    fn matches(&self, c: &Config) -> bool {
        let drawable = self.get(GLX_DRAWABLE_TYPE);
        for &(a, _, crit) in TABLE {
            let want = self.get(a);
            if want == GLX_DONT_CARE && a != GLX_LEVEL {
                continue;
            }
            if a == GLX_X_VISUAL_TYPE && drawable & GLX_WINDOW_BIT == 0 {
                continue;
            }
            if a != GLX_TRANSPARENT_TYPE
                && (GLX_TRANSPARENT_TYPE..=GLX_TRANSPARENT_ALPHA_VALUE).contains(&a)
                && self.get(GLX_TRANSPARENT_TYPE) == GLX_NONE
            {
                continue;
            }
            let have = c.attrib(a).unwrap_or(0);
            let ok = match crit {
                Criterion::AtLeast => have >= want,
                Criterion::Exact => have == want,
                Criterion::Mask => have & want == want,
                Criterion::Ignored => true,
            };
            if !ok {
                return false;
            }
        }
        true
    }

    /// Colour bits counted by sort rule 2 (or 10 for `accum`): only components asked for.
    fn counted(&self, c: &Config, attrs: [c_int; 4]) -> i32 {
        attrs
            .iter()
            .filter(|&&a| !matches!(self.get(a), 0 | GLX_DONT_CARE))
            .map(|&a| c.attrib(a).unwrap_or(0))
            .sum()
    }

    /// The matching configs, best first (the precedence rules after table 3.4).
    pub fn choose(&self, configs: &[&'static Config]) -> Vec<&'static Config> {
        let id = self.get(GLX_FBCONFIG_ID);
        if id != GLX_DONT_CARE {
            return configs.iter().copied().filter(|c| c.id == id).collect();
        }
        let mut out: Vec<&'static Config> = configs
            .iter()
            .copied()
            .filter(|c| self.matches(c))
            .collect();
        let colour = [GLX_RED_SIZE, GLX_GREEN_SIZE, GLX_BLUE_SIZE, GLX_ALPHA_SIZE];
        let accum = [
            GLX_ACCUM_RED_SIZE,
            GLX_ACCUM_GREEN_SIZE,
            GLX_ACCUM_BLUE_SIZE,
            GLX_ACCUM_ALPHA_SIZE,
        ];
        let at = |c: &Config, a| c.attrib(a).unwrap_or(0);
        out.sort_by_key(|c| {
            let depth = if self.prefer_no_depth {
                c.depth
            } else {
                -c.depth
            };
            (
                -self.counted(c, colour),
                at(c, GLX_BUFFER_SIZE),
                c.double_buffer,
                at(c, GLX_SAMPLE_BUFFERS),
                c.samples,
                depth,
                c.stencil,
                -self.counted(c, accum),
                at(c, GLX_X_VISUAL_TYPE),
                c.id,
            )
        });
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A screen's configs for one TrueColor and one DirectColor visual.
    fn screen() -> Vec<&'static Config> {
        let mut out = Vec::new();
        for (id, class) in [(0x21, TrueColor), (0x22, DirectColor)] {
            let visual = XVisualInfo {
                visual: std::ptr::null_mut(),
                visualid: id,
                screen: 0,
                depth: 24,
                class,
                red_mask: 0xff0000,
                green_mask: 0xff00,
                blue_mask: 0xff,
                colormap_size: 256,
                bits_per_rgb: 8,
            };
            for &(double_buffer, depth, stencil, accum, samples) in &BUFFERS {
                out.push(&*Box::leak(Box::new(Config {
                    dpy: 1,
                    screen: 0,
                    id: out.len() as c_int + 1,
                    visual,
                    double_buffer,
                    depth,
                    stencil,
                    accum,
                    samples,
                })));
            }
        }
        out
    }

    fn first(list: &[c_int]) -> Option<&'static Config> {
        Request::from_visual_list(list)?
            .choose(&screen())
            .first()
            .copied()
    }

    #[test]
    fn choose_visual_follows_glx_1_2_rules() {
        // Without GLX_RGBA a colour-index visual is asked for: softgl has none.
        assert!(first(&[GLX_DOUBLEBUFFER]).is_none());
        // Single-buffered unless GLX_DOUBLEBUFFER; no depth buffer preferred for 0.
        let c = first(&[GLX_RGBA]).unwrap();
        assert!(!c.double_buffer && c.depth == 0 && c.stencil == 0);
        // The largest depth buffer, the smallest stencil buffer, TrueColor first.
        let c = first(&[GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 1]).unwrap();
        assert!(c.double_buffer && c.depth == 24 && c.stencil == 0);
        assert_eq!(c.visual.class, TrueColor);
        let c = first(&[GLX_RGBA, GLX_STENCIL_SIZE, 1, GLX_RED_SIZE, 8]).unwrap();
        assert_eq!(c.stencil, 8);
        assert_eq!(c.samples, 0);
        // GLX_ARB_multisample's attributes take values.
        let ms = [
            GLX_RGBA,
            GLX_DOUBLEBUFFER,
            GLX_DEPTH_SIZE,
            24,
            GLX_SAMPLE_BUFFERS,
            1,
        ];
        let c = first(&[&ms[..], &[GLX_SAMPLES, 2]].concat()).unwrap();
        assert!(c.samples == SAMPLES && c.double_buffer && c.depth == 24);
        assert_eq!(first(&[GLX_RGBA, GLX_SAMPLES, 0]).unwrap().samples, 0);
        // What softgl cannot give is not chosen.
        // An accumulation buffer only when asked for, then the one with depth and stencil.
        assert_eq!(
            first(&[GLX_RGBA, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8])
                .unwrap()
                .accum,
            0
        );
        let c = first(&[GLX_RGBA, GLX_ACCUM_RED_SIZE, 1]).unwrap();
        assert!(c.accum == ACCUM_BITS && c.depth == 24 && c.stencil == 8);
        assert!(first(&[GLX_RGBA, GLX_ACCUM_RED_SIZE, ACCUM_BITS + 1]).is_none());
        assert!(first(&[GLX_RGBA, GLX_RED_SIZE, 9]).is_none());
        assert!(first(&[GLX_RGBA, GLX_AUX_BUFFERS, 1]).is_none());
        assert!(first(&[GLX_RGBA, GLX_STEREO]).is_none());
        assert!(first(&[GLX_RGBA, GLX_LEVEL, 1]).is_none());
        // GLX_EXT_visual_info: the visual type.
        let c = first(&[GLX_RGBA, GLX_X_VISUAL_TYPE_EXT, GLX_DIRECT_COLOR]).unwrap();
        assert_eq!(c.visual.class, DirectColor);
        // An unknown attribute, or one missing its value, fails the request.
        assert!(Request::from_visual_list(&[GLX_RGBA, 0x7777, 1]).is_none());
        assert!(Request::from_visual_list(&[GLX_RGBA, GLX_DEPTH_SIZE]).is_none());
    }

    #[test]
    fn choose_fbconfig_selects_and_sorts_as_table_3_4() {
        let all = screen();
        let choose = |pairs: &[(c_int, c_int)]| Request::from_pairs(pairs).unwrap().choose(&all);
        // Defaults: window-capable RGBA, double buffering don't-care; rule 4 puts the
        // single-buffered first, rule 8 the larger depth, rule 9 the smaller stencil.
        let v = choose(&[]);
        assert_eq!(v.len(), all.len());
        assert!(!v[0].double_buffer && v[0].depth == 24 && v[0].stencil == 0);
        assert_eq!(v[0].visual.class, TrueColor);
        let half = v.len() / 2;
        assert!(v[..half].iter().all(|c| !c.double_buffer));
        // Exact double buffering, at-least depth.
        let v = choose(&[(GLX_DOUBLEBUFFER, 1), (GLX_DEPTH_SIZE, 16)]);
        assert!(v.iter().all(|c| c.double_buffer && c.depth >= 16));
        // Per visual: 16, 24, 24+8 and 24+8 with accumulation, and 16, 24, 24+8 with
        // samples; single-sample ones first (rules 6 and 7 before depth).
        assert_eq!(v.len(), 14);
        assert_eq!((v[0].depth, v[0].samples), (24, 0));
        assert!(v[..8].iter().all(|c| c.samples == 0));
        // GLX_DONT_CARE skips an attribute.
        assert_eq!(choose(&[(GLX_DEPTH_SIZE, GLX_DONT_CARE)]).len(), all.len());
        // GLX_FBCONFIG_ID picks exactly one, whatever else is asked.
        let v = choose(&[(GLX_FBCONFIG_ID, 5), (GLX_DOUBLEBUFFER, 1)]);
        assert_eq!(v.len(), 1);
        assert_eq!(v[0].id, 5);
        // Colour-index rendering is not offered.
        assert!(choose(&[(GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT)]).is_empty());
        // Multisampling: 4 samples, which a request of 2 gets too (at least); none
        // has more; no accumulation buffer with samples.
        let v = choose(&[(GLX_SAMPLE_BUFFERS, 1), (GLX_SAMPLES, 2)]);
        assert_eq!(v.len(), 16);
        assert!(v.iter().all(|c| c.samples == SAMPLES && c.accum == 0));
        assert_eq!(v[0].attrib(GLX_SAMPLE_BUFFERS), Some(1));
        assert_eq!(v[0].attrib(GLX_SAMPLES), Some(4));
        assert_eq!(v[0].visual().scale, 2);
        assert!(choose(&[(GLX_SAMPLES, SAMPLES + 1)]).is_empty());
        // Unasked, samples sort after none (within single buffering: rule 4 first).
        let v = choose(&[(GLX_DEPTH_SIZE, 24)]);
        let single: Vec<i32> = v
            .iter()
            .filter(|c| !c.double_buffer)
            .map(|c| c.samples)
            .collect();
        assert_eq!(single, [0, 0, 0, 0, 0, 0, 4, 4, 4, 4]);
        // Pbuffers and pixmaps are drawable types of every config.
        assert_eq!(
            choose(&[(GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT | GLX_PIXMAP_BIT)]).len(),
            all.len()
        );
        // An attribute outside table 3.4 fails the whole request.
        assert!(Request::from_pairs(&[(0x7777, 0)]).is_none());
    }

    #[test]
    fn attributes_describe_the_buffers() {
        let c = screen()[7];
        assert_eq!(c.attrib(GLX_BUFFER_SIZE), Some(32));
        assert_eq!(c.attrib(GLX_DEPTH_SIZE), Some(24));
        assert_eq!(c.attrib(GLX_STENCIL_SIZE), Some(8));
        assert_eq!(c.attrib(GLX_DOUBLEBUFFER), Some(1));
        assert_eq!(c.attrib(GLX_ACCUM_RED_SIZE), Some(0));
        assert_eq!(screen()[9].attrib(GLX_ACCUM_ALPHA_SIZE), Some(ACCUM_BITS));
        assert_eq!(screen()[9].visual().accum_bits, ACCUM_BITS as u32);
        assert_eq!(c.attrib(GLX_VISUAL_ID), Some(0x21));
        assert_eq!(c.attrib(GLX_X_VISUAL_TYPE), Some(GLX_TRUE_COLOR));
        assert_eq!(c.attrib(GLX_CONFIG_CAVEAT), Some(GLX_NONE));
        assert_eq!(c.attrib(GLX_SAMPLE_BUFFERS), Some(0));
        assert_eq!(c.attrib(GLX_SAMPLES), Some(0));
        assert_eq!(c.visual().scale, 1);
        assert_eq!(c.attrib(0x7777), None);
    }
}
