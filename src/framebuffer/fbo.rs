//! Framebuffer objects and renderbuffers (GL_ARB_framebuffer_object,
//! GL_EXT_framebuffer_object, GL_EXT_packed_depth_stencil).
//!
//! **One storage for what is drawn and what is sampled.** A texture image, a
//! renderbuffer and a window buffer hold pixels the same way: a linear image, rows
//! bottom to top (`Vec<[u8; 4]>` colour, `Vec<u32>` depth at the buffer's bits,
//! `Vec<u8>` stencil). While an object is the draw framebuffer, the context draws with
//! a [`Framebuffer`] whose buffers *are* the attachments' storage: `build_mirror`
//! moves each attachment's `Vec` into it (lends it), `write_back` moves it back, so
//! binding, unbinding, switching objects, attaching, glGenerateMipmap and sampling what
//! was just drawn copy no pixel, whatever the size (`tests/fbo_bind_cost.rs` counts
//! the bytes copied, [`bytes_copied`]). Storage goes back whenever the attachment may be
//! looked at through it (a binding or attachment change, a texture command, glFlush,
//! a read of another framebuffer); the next draw lends it again, O(1). While lent an
//! image is empty and counts as incomplete to the sampler (a feedback loop, whose
//! results GL leaves undefined).
//!
//! Attachments whose stored form differs from the drawn one — luminance, intensity,
//! alpha, RGB and fewer-than-8-bit colour formats (stored expanded or quantised),
//! images with a border or 3D slices, attachments larger than the framebuffer — are
//! still copied in and out, converted as before.
//!
//! Why linear storage rather than tiled: the sampler has a dozen fetch paths (fast
//! 2D, per-fragment λ, 3D, cube maps, the general path), glTexSubImage, glGetTexImage,
//! mipmap generation and every pixel read assume rows; a tiled layout for renderable
//! images would have needed a tiled address in each of them. The rasterizer needed one
//! change instead: a thread takes a band of 64 whole rows (disjoint `chunks_mut`
//! slices, no `unsafe`) and draws its 64×64 tiles as rectangles of the band with the
//! buffer's row stride. Multisample storage keeps its 4 samples a pixel as a 2 × 2
//! block of a `scale`× larger image (sample s in column s mod 2, row s div 2), so a
//! pixel row's samples are two contiguous rows of the band: the per-sample operations
//! run over them as spans, the tile and band cuts stay whole pixels, and the resolve
//! reads two rows for one. (Interleaving the samples of a pixel, or a plane a sample,
//! would have needed another address in every reader of the buffers.) Where the
//! samples lie inside the pixel is the rasterizer's business: the rotated grid of
//! `raster::setup::SAMPLE_POS_16`.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use super::{Framebuffer, Rgba8};
use crate::gl::*;
use crate::texture::TextureObject;
use crate::texture::{BaseFormat, ComponentSizes, base_internal_format, component_sizes};
use crate::texture::{TexImage, Texels, depth_bits, store_color};

/// Colour attachment points (COLOR_ATTACHMENT0 … 3); one of them is drawn at a time.
pub const MAX_COLOR_ATTACHMENTS: usize = 4;
pub const MAX_RENDERBUFFER_SIZE: i32 = 4096;
/// Samples a multisample renderbuffer may ask for.
pub const MAX_SAMPLES: i32 = 4;
/// A multisample renderbuffer stores MSAA_SCALE × MSAA_SCALE samples a pixel (a 2 × 2
/// block each; triangles cover them at the rotated-grid positions of
/// `raster::setup::SAMPLE_POS_16`): its buffers are that many times its size, resolved by a box
/// filter (glBlitFramebuffer; `Framebuffer::resolved`). A multisample window is the same.
pub const MSAA_SCALE: i32 = 2;

/// What a renderbuffer holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RenderbufferKind {
    Color(BaseFormat),
    Depth,
    Stencil,
    DepthStencil,
}

/// A renderbuffer (shared between contexts): its storage, rows bottom to top.
#[derive(Clone, Debug)]
pub struct Renderbuffer {
    pub internal_format: GLenum,
    pub width: i32,
    pub height: i32,
    pub samples: i32,
    pub kind: RenderbufferKind,
    /// Red, green, blue, alpha, depth, stencil bits.
    pub sizes: [u8; 6],
    pub color: Vec<Rgba8>,
    pub depth: Vec<u32>,
    pub stencil: Vec<u8>,
    /// Changes with every storage change and write-back, so a mirror knows it is stale.
    pub generation: u64,
}

impl Renderbuffer {
    /// Samples along each axis of a pixel: the storage is `scale`× the size.
    pub fn scale(&self) -> i32 {
        if self.samples > 0 { MSAA_SCALE } else { 1 }
    }
    /// Storage row length and row count.
    pub fn stored(&self) -> (i32, i32) {
        (self.width * self.scale(), self.height * self.scale())
    }
}

impl Default for Renderbuffer {
    fn default() -> Self {
        Renderbuffer {
            internal_format: GL_RGBA,
            width: 0,
            height: 0,
            samples: 0,
            kind: RenderbufferKind::Color(BaseFormat::Rgba),
            sizes: [0; 6],
            color: Vec::new(),
            depth: Vec::new(),
            stencil: Vec::new(),
            generation: 0,
        }
    }
}

/// The kind and bit sizes of a renderbuffer internal format (ARB_framebuffer_object
/// table 4.x: colour-, depth- and stencil-renderable formats); None → INVALID_ENUM.
pub fn renderbuffer_format(ifmt: GLenum) -> Option<(RenderbufferKind, [u8; 6])> {
    Some(match ifmt {
        GL_STENCIL_INDEX | GL_STENCIL_INDEX1 | GL_STENCIL_INDEX4 | GL_STENCIL_INDEX8
        | GL_STENCIL_INDEX16 => (RenderbufferKind::Stencil, [0, 0, 0, 0, 0, 8]),
        GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => {
            (RenderbufferKind::DepthStencil, [0, 0, 0, 0, 24, 8])
        }
        GL_DEPTH_COMPONENT16 => (RenderbufferKind::Depth, [0, 0, 0, 0, 16, 0]),
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => {
            (RenderbufferKind::Depth, [0, 0, 0, 0, 24, 0])
        }
        // 1–4 are texture-only spellings; compressed formats are not renderable.
        1..=4 => return None,
        _ => {
            let base = base_internal_format(ifmt as i32)?;
            if base == BaseFormat::DepthComponent || is_compressed(ifmt) {
                return None;
            }
            let s = component_sizes(ifmt as i32, base);
            (RenderbufferKind::Color(base), color_bits(base, &s))
        }
    })
}

fn is_compressed(ifmt: GLenum) -> bool {
    matches!(
        ifmt,
        GL_COMPRESSED_ALPHA
            | GL_COMPRESSED_LUMINANCE
            | GL_COMPRESSED_LUMINANCE_ALPHA
            | GL_COMPRESSED_INTENSITY
            | GL_COMPRESSED_RGB
            | GL_COMPRESSED_RGBA
            | crate::texture::GL_COMPRESSED_RED
            | crate::texture::GL_COMPRESSED_RG
    )
}

/// Red, green, blue, alpha bits of a colour format (luminance and intensity count as red).
fn color_bits(base: BaseFormat, s: &ComponentSizes) -> [u8; 6] {
    match base {
        BaseFormat::Luminance | BaseFormat::LuminanceAlpha => [s[4], 0, 0, s[3], 0, 0],
        BaseFormat::Intensity => [s[5], 0, 0, 0, 0, 0],
        _ => [s[0], s[1], s[2], s[3], 0, 0],
    }
}

/// What an attachment point holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Attachment {
    #[default]
    None,
    Renderbuffer(u32),
    /// A level of a texture; `face` 0–5 for cube maps, `layer` the 3D slice.
    Texture {
        name: u32,
        level: i32,
        face: usize,
        layer: i32,
        /// The textarget given (TEXTURE_2D, a cube face …), 0 for FramebufferTextureLayer.
        textarget: GLenum,
    },
}

/// A framebuffer object (per context, not shared).
#[derive(Clone, Debug)]
pub struct FramebufferObject {
    pub color: [Attachment; MAX_COLOR_ATTACHMENTS],
    pub depth: Attachment,
    pub stencil: Attachment,
    pub draw_buffer: GLenum,
    pub read_buffer: GLenum,
}

impl Default for FramebufferObject {
    fn default() -> Self {
        FramebufferObject {
            color: [Attachment::None; MAX_COLOR_ATTACHMENTS],
            depth: Attachment::None,
            stencil: Attachment::None,
            draw_buffer: GL_COLOR_ATTACHMENT0,
            read_buffer: GL_COLOR_ATTACHMENT0,
        }
    }
}

/// The colour attachment index a draw or read buffer names.
pub fn color_index(buf: GLenum) -> Option<usize> {
    let i = buf.checked_sub(GL_COLOR_ATTACHMENT0)? as usize;
    (i < MAX_COLOR_ATTACHMENTS).then_some(i)
}

/// Renderbuffer names, shared like textures.
#[derive(Default)]
pub struct RenderbufferNames {
    pub objects: HashMap<u32, Renderbuffer>,
    pub reserved: HashSet<u32>,
    pub next: u32,
}

/// One attachment as the mirror was filled from it: the attachment and the identity of
/// its storage then (image pointer or renderbuffer generation), and whether its
/// storage is lent to the mirror (moved, not copied; not part of the identity).
#[derive(Clone, Copy, Debug, Eq)]
pub struct Mirrored {
    pub att: Attachment,
    pub ident: u64,
    pub lent: bool,
}

impl PartialEq for Mirrored {
    fn eq(&self, o: &Mirrored) -> bool {
        self.att == o.att && self.ident == o.ident
    }
}

/// What the mirror in `Context::fb` was built from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MirrorKey {
    pub fbo: u32,
    pub color: Option<Mirrored>,
    pub depth: Option<Mirrored>,
    pub stencil: Option<Mirrored>,
    pub status: GLenum,
    /// Samples along each axis: the mirror is this many times the object's size.
    pub scale: i32,
}

/// The context's framebuffer-object state.
pub struct FboState {
    pub objects: HashMap<u32, FramebufferObject>,
    pub reserved: HashSet<u32>,
    pub next: u32,
    pub draw: u32,
    pub read: u32,
    pub renderbuffer: u32,
    /// The window's framebuffer while an object is the draw framebuffer.
    pub window: Option<Framebuffer>,
    /// The window's draw and read buffers while objects own the state's.
    pub window_draw_buffer: GLenum,
    pub window_read_buffer: GLenum,
    pub mirror: Option<MirrorKey>,
    /// The mirror may hold pixels its attachments do not yet.
    pub dirty: bool,
    /// A read of another framebuffer is under way (its framebuffer is in `fb`).
    pub reading: bool,
    /// glBlitFramebuffer is reading: multisample sources are allowed.
    pub blitting: bool,
    /// The buffers that blit reads (its mask): a multisample source resolves only them.
    pub blit_mask: GLbitfield,
    /// A blit between multisample framebuffers: reads take the samples unresolved.
    pub raw_samples: bool,
}

impl Default for FboState {
    fn default() -> Self {
        FboState {
            objects: HashMap::new(),
            reserved: HashSet::new(),
            next: 1,
            draw: 0,
            read: 0,
            renderbuffer: 0,
            window: None,
            window_draw_buffer: GL_FRONT,
            window_read_buffer: GL_FRONT,
            mirror: None,
            dirty: false,
            reading: false,
            blitting: false,
            blit_mask: 0,
            raw_samples: false,
        }
    }
}

/// An attachment's image resolved: its size, format and samples.
pub struct Resolved {
    pub width: i32,
    pub height: i32,
    pub samples: i32,
    pub scale: i32,
    pub color: Option<BaseFormat>,
    pub depth_bits: u8,
    pub stencil_bits: u8,
    pub ident: u64,
}

/// The image a texture attachment names, if the texture and level exist.
pub fn texture_image(
    textures: &HashMap<u32, Arc<TextureObject>>,
    att: &Attachment,
) -> Option<Arc<TexImage>> {
    let Attachment::Texture {
        name, level, face, ..
    } = *att
    else {
        return None;
    };
    textures.get(&name)?.image(face, level).cloned()
}

/// Resolve an attachment against the texture and renderbuffer names.
pub fn resolve(
    textures: &HashMap<u32, Arc<TextureObject>>,
    rbs: &RenderbufferNames,
    att: &Attachment,
) -> Option<Resolved> {
    match *att {
        Attachment::None => None,
        Attachment::Renderbuffer(n) => {
            let rb = rbs.objects.get(&n)?;
            Some(Resolved {
                width: rb.width,
                height: rb.height,
                samples: rb.samples,
                scale: rb.scale(),
                color: match rb.kind {
                    RenderbufferKind::Color(b) => Some(b),
                    _ => None,
                },
                depth_bits: rb.sizes[4],
                stencil_bits: rb.sizes[5],
                ident: rb.generation,
            })
        }
        Attachment::Texture { layer, .. } => {
            let img = texture_image(textures, att)?;
            if matches!(img.texels, Texels::None) || layer >= img.inner_depth().max(1) {
                return None;
            }
            let depth = img.base == BaseFormat::DepthComponent;
            Some(Resolved {
                width: img.inner_width(),
                height: img.inner_height(),
                samples: 0,
                scale: 1,
                color: (!depth).then_some(img.base),
                depth_bits: if depth { depth_bits(&img.sizes) } else { 0 },
                stencil_bits: if img.has_stencil() { 8 } else { 0 },
                ident: Arc::as_ptr(&img) as usize as u64,
            })
        }
    }
}

/// Framebuffer completeness (ARB_framebuffer_object 4.4.4): the status of `fbo`, and
/// the size the mirror gets (the intersection of the attachments).
pub fn status(
    textures: &HashMap<u32, Arc<TextureObject>>,
    rbs: &RenderbufferNames,
    fbo: &FramebufferObject,
) -> (GLenum, i32, i32) {
    let mut any = false;
    let (mut w, mut h) = (i32::MAX, i32::MAX);
    let mut samples = None;
    let points = fbo
        .color
        .iter()
        .map(|a| (a, 0))
        .chain([(&fbo.depth, 1), (&fbo.stencil, 2)]);
    for (att, point) in points {
        if *att == Attachment::None {
            continue;
        }
        let Some(r) = resolve(textures, rbs, att) else {
            return (GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT, 0, 0);
        };
        // The image must be renderable at its attachment point and not empty.
        let renderable = match point {
            0 => r.color.is_some(),
            1 => r.depth_bits > 0,
            _ => r.stencil_bits > 0,
        };
        if !renderable || r.width < 1 || r.height < 1 {
            return (GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT, 0, 0);
        }
        if *samples.get_or_insert(r.samples) != r.samples {
            return (GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE, 0, 0);
        }
        any = true;
        w = w.min(r.width);
        h = h.min(r.height);
    }
    if !any {
        return (GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT, 0, 0);
    }
    // No draw- or read-buffer rule (ARB_framebuffer_object's INCOMPLETE_DRAW_BUFFER and
    // INCOMPLETE_READ_BUFFER): GL 4.1 dropped it, every Mesa driver drops it (they claim
    // ARB_ES2_compatibility), and programs and piglit rely on that — a depth-only object
    // (a shadow map) is complete with the default draw buffer COLOR_ATTACHMENT0. Fragments
    // for a draw buffer with no image are discarded; reading colour from a read buffer
    // with no image is INVALID_OPERATION (GL 4.1 4.3.1).
    (GL_FRAMEBUFFER_COMPLETE, w, h)
}

/// What a mirror of `fbo` drawing to colour attachment `color` is built from now.
pub fn mirror_key(
    textures: &HashMap<u32, Arc<TextureObject>>,
    rbs: &RenderbufferNames,
    name: u32,
    fbo: &FramebufferObject,
    color: Option<usize>,
) -> MirrorKey {
    let (status, _, _) = status(textures, rbs, fbo);
    let ok = status == GL_FRAMEBUFFER_COMPLETE;
    let mirrored = |att: &Attachment| {
        resolve(textures, rbs, att)
            .filter(|_| ok)
            .map(|r| Mirrored {
                att: *att,
                ident: r.ident,
                lent: false,
            })
    };
    let color_att = color.map(|i| fbo.color[i]).unwrap_or_default();
    // Complete attachments share one sample count, so any gives the scale.
    let scale = [&color_att, &fbo.depth, &fbo.stencil]
        .iter()
        .filter_map(|a| resolve(textures, rbs, a))
        .map(|r| r.scale)
        .max()
        .unwrap_or(1);
    MirrorKey {
        fbo: name,
        color: mirrored(&color_att),
        depth: mirrored(&fbo.depth),
        stencil: mirrored(&fbo.stencil),
        status,
        scale: if ok { scale } else { 1 },
    }
}

/// Bytes of attachment pixels copied between an attachment's storage and the
/// framebuffer a context draws with, in this process: what binding costs beyond O(1).
/// Lent storage moves without a copy, so this stays still for the formats drawn in
/// place (`tests/fbo_bind_cost.rs` checks it).
static COPIED: AtomicU64 = AtomicU64::new(0);

pub fn bytes_copied() -> u64 {
    COPIED.load(Ordering::Relaxed)
}

fn count_copy(bytes: usize) {
    COPIED.fetch_add(bytes as u64, Ordering::Relaxed);
}

/// Whether a colour of this format and these sizes is stored exactly as the
/// framebuffer holds it (RGBA of 8 bits a channel): the attachment can then be drawn
/// where it lies. Other formats quantise or expand on every store and go through a
/// copy.
fn color_in_place(base: BaseFormat, sizes: [u8; 4]) -> bool {
    base == BaseFormat::Rgba && sizes.iter().all(|&b| b == 0 || b >= 8)
}

/// The storage of a texture attachment's image, made unique (copied only when another
/// holder still has the image) so it can be lent or given back.
fn image_mut<'a>(
    textures: &'a mut HashMap<u32, Arc<TextureObject>>,
    att: &Attachment,
) -> Option<&'a mut TexImage> {
    let Attachment::Texture {
        name, level, face, ..
    } = *att
    else {
        return None;
    };
    let obj = textures.get_mut(&name)?;
    if Arc::strong_count(obj) > 1 {
        count_copy(0);
    }
    let obj = Arc::make_mut(obj);
    let img = obj
        .face_levels_mut(face)
        .get_mut(usize::try_from(level).ok()?)?
        .as_mut()?;
    if Arc::strong_count(img) > 1 {
        count_copy(img.texel_count() * 4);
    }
    Some(Arc::make_mut(img))
}

/// Which buffers of a framebuffer an attachment fills.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Slot {
    Color,
    Depth,
    Stencil,
}

/// Take the storage of attachment `att` for `slot` out of it, when it is laid out as
/// the framebuffer (`n` = its pixel count, samples included) and stored as drawn.
/// The attachment keeps its size and format; its pixels are in the framebuffer until
/// `give_back`.
fn lend(
    textures: &mut HashMap<u32, Arc<TextureObject>>,
    rbs: &mut RenderbufferNames,
    att: &Attachment,
    slot: Slot,
    size: (i32, i32),
    fb: &mut Framebuffer,
) -> bool {
    let n = size.0 as usize * size.1 as usize;
    match *att {
        Attachment::Renderbuffer(name) => {
            let Some(rb) = rbs.objects.get_mut(&name) else {
                return false;
            };
            if rb.stored() != size {
                return false;
            }
            match slot {
                Slot::Color => {
                    let [r, g, b, a, ..] = rb.sizes;
                    let RenderbufferKind::Color(base) = rb.kind else {
                        return false;
                    };
                    if !color_in_place(base, [r, g, b, a]) || rb.color.len() != n {
                        return false;
                    }
                    fb.color = std::mem::take(&mut rb.color);
                }
                Slot::Depth if rb.depth.len() == n => fb.depth = std::mem::take(&mut rb.depth),
                Slot::Stencil if rb.stencil.len() == n => {
                    fb.stencil = std::mem::take(&mut rb.stencil)
                }
                _ => return false,
            }
            true
        }
        Attachment::Texture { layer, .. } => {
            // Only a whole 2D image (no border, not a slice of a 3D one) is laid out as
            // the framebuffer; look before making the image unique.
            let fits = texture_image(textures, att).is_some_and(|img| {
                img.border == 0
                    && layer == 0
                    && img.depth == 1
                    && (img.width, img.height) == size
                    && match (&img.texels, slot) {
                        (Texels::Color(t), Slot::Color) => {
                            let [r, g, b, a, ..] = img.sizes;
                            t.len() == n && color_in_place(img.base, [r, g, b, a])
                        }
                        (Texels::Depth(t), Slot::Depth) => {
                            t.len() == n && depth_bits(&img.sizes) as u32 == fb.depth_bits
                        }
                        (_, Slot::Stencil) => img.stencil.len() == n,
                        _ => false,
                    }
            });
            if !fits {
                return false;
            }
            let Some(img) = image_mut(textures, att) else {
                return false;
            };
            match (&mut img.texels, slot) {
                (Texels::Color(t), Slot::Color) => fb.color = std::mem::take(t),
                (Texels::Depth(t), Slot::Depth) => fb.depth = std::mem::take(t),
                (_, Slot::Stencil) => fb.stencil = std::mem::take(&mut img.stencil),
                _ => return false,
            }
            true
        }
        Attachment::None => false,
    }
}

/// Put lent storage back into its attachment, if the attachment still has the storage
/// it was lent from (same image or renderbuffer generation, still empty); else the
/// attachment was respecified or deleted meanwhile and the pixels are dropped.
fn give_back(
    textures: &mut HashMap<u32, Arc<TextureObject>>,
    rbs: &mut RenderbufferNames,
    m: &Mirrored,
    slot: Slot,
    fb: &mut Framebuffer,
) {
    let current = resolve(textures, rbs, &m.att).is_some_and(|r| r.ident == m.ident);
    if !current {
        return;
    }
    match m.att {
        Attachment::Renderbuffer(name) => {
            let Some(rb) = rbs.objects.get_mut(&name) else {
                return;
            };
            match slot {
                Slot::Color if rb.color.is_empty() => rb.color = std::mem::take(&mut fb.color),
                Slot::Depth if rb.depth.is_empty() => rb.depth = std::mem::take(&mut fb.depth),
                Slot::Stencil if rb.stencil.is_empty() => {
                    rb.stencil = std::mem::take(&mut fb.stencil)
                }
                _ => {}
            }
        }
        Attachment::Texture { .. } => {
            let Some(img) = image_mut(textures, &m.att) else {
                return;
            };
            match (&mut img.texels, slot) {
                (Texels::Color(t), Slot::Color) if t.is_empty() => {
                    *t = std::mem::take(&mut fb.color)
                }
                (Texels::Depth(t), Slot::Depth) if t.is_empty() => {
                    *t = std::mem::take(&mut fb.depth)
                }
                (_, Slot::Stencil) if img.stencil.is_empty() => {
                    img.stencil = std::mem::take(&mut fb.stencil)
                }
                _ => {}
            }
        }
        Attachment::None => {}
    }
}

/// Build the framebuffer that stands for `fbo`, with colour from attachment `color`
/// and the depth and stencil attachments. Attachments laid out and stored as the
/// framebuffer holds pixels (RGBA8 colour, depth, stencil, of the framebuffer's size)
/// are *lent*: their storage moves into the framebuffer, no pixel is copied, and
/// `write_back` moves it back. Others (luminance, 16-bit or RGB colour, borders, 3D
/// slices, attachments larger than the framebuffer) are copied in, converted. An
/// incomplete object gives an empty framebuffer (nothing can be drawn into it).
pub fn build_mirror(
    textures: &mut HashMap<u32, Arc<TextureObject>>,
    rbs: &mut RenderbufferNames,
    name: u32,
    fbo: &FramebufferObject,
    color: Option<usize>,
) -> (Framebuffer, MirrorKey) {
    let (status, w, h) = status(textures, rbs, fbo);
    let mut key = mirror_key(textures, rbs, name, fbo, color);
    if status != GL_FRAMEBUFFER_COMPLETE {
        return (Framebuffer::new(0, 0, 0, 0), key);
    }
    let color_att = color.map(|i| fbo.color[i]).unwrap_or_default();
    let k = key.scale;
    let depth_bits = resolve(textures, rbs, &fbo.depth).map_or(0, |r| r.depth_bits as u32);
    let stencil_bits = resolve(textures, rbs, &fbo.stencil).map_or(0, |r| r.stencil_bits as u32);
    let mut fb = Framebuffer::new(0, 0, depth_bits, stencil_bits);
    (fb.width, fb.height) = (w * k, h * k);
    fb.tiles_x = (fb.width.max(1) as usize).div_ceil(super::TILE);
    fb.tiles_y = (fb.height.max(1) as usize).div_ceil(super::TILE);
    fb.scale = k;
    let size = (fb.width, fb.height);
    let n = size.0 as usize * size.1 as usize;
    // Lend what can be drawn in place; the rest is copied below.
    let slots = [
        (color_att, Slot::Color, color.is_some()),
        (fbo.depth, Slot::Depth, depth_bits > 0),
        (fbo.stencil, Slot::Stencil, stencil_bits > 0),
    ];
    let mut lent = [false; 3];
    for (i, &(att, slot, wanted)) in slots.iter().enumerate() {
        lent[i] = wanted && lend(textures, rbs, &att, slot, size, &mut fb);
    }
    // Lending may have made an image unique (a new identity): key what it is now.
    key = mirror_key(textures, rbs, name, fbo, color);
    for (m, l) in [&mut key.color, &mut key.depth, &mut key.stencil]
        .into_iter()
        .zip(lent)
    {
        if let Some(m) = m {
            m.lent = l;
        }
    }
    if !lent[0] && color.is_some() {
        fb.color = vec![[0; 4]; n];
        copy_color_in(textures, rbs, &color_att, &mut fb, (w, h));
        if let Some(base) = color_base(textures, rbs, &color_att) {
            fb.channels = stored_channels(base);
        }
    }
    if !lent[1] && depth_bits > 0 {
        fb.depth = vec![0; n];
        copy_depth_in(textures, rbs, &fbo.depth, &mut fb, (w, h));
    }
    if !lent[2] && stencil_bits > 0 {
        fb.stencil = vec![0; n];
        copy_stencil_in(textures, rbs, &fbo.stencil, &mut fb, (w, h));
    }
    (fb, key)
}

/// The base format of a colour attachment's image.
fn color_base(
    textures: &HashMap<u32, Arc<TextureObject>>,
    rbs: &RenderbufferNames,
    att: &Attachment,
) -> Option<BaseFormat> {
    match *att {
        Attachment::Renderbuffer(n) => match rbs.objects.get(&n)?.kind {
            RenderbufferKind::Color(base) => Some(base),
            _ => None,
        },
        Attachment::Texture { .. } => texture_image(textures, att).map(|img| img.base),
        Attachment::None => None,
    }
}

/// The channels of the framebuffer, as drawn (`as_drawn`), that an image of `base`
/// stores: the others keep what reading the image gives (0, or 1 for alpha) however
/// fragments are written, as they do on Mesa's drivers.
fn stored_channels(base: BaseFormat) -> [bool; 4] {
    match base {
        BaseFormat::Alpha => [false, false, false, true],
        BaseFormat::Luminance | BaseFormat::Intensity | BaseFormat::Red => {
            [true, false, false, false]
        }
        BaseFormat::LuminanceAlpha => [true, false, false, true],
        BaseFormat::Rg => [true, true, false, false],
        BaseFormat::Rgb => [true, true, true, false],
        BaseFormat::Rgba | BaseFormat::DepthComponent => [true; 4],
    }
}

/// Copy a colour attachment's pixels into `fb` (converted as drawn).
fn copy_color_in(
    textures: &HashMap<u32, Arc<TextureObject>>,
    rbs: &RenderbufferNames,
    att: &Attachment,
    fb: &mut Framebuffer,
    (w, h): (i32, i32),
) {
    let k = fb.scale;
    match *att {
        Attachment::Renderbuffer(n) => {
            if let Some(rb) = rbs.objects.get(&n) {
                let (rw, _) = rb.stored();
                for y in 0..h * k {
                    for x in 0..w * k {
                        if let Some(&p) = rb.color.get((y * rw + x) as usize) {
                            let i = fb.index(x, y);
                            fb.color[i] = as_drawn(rb.kind, p);
                        }
                    }
                }
                count_copy((w * k * h * k) as usize * 4);
            }
        }
        Attachment::Texture { layer, .. } => {
            if let Some(img) = texture_image(textures, att)
                && let Texels::Color(t) = &img.texels
            {
                for y in 0..h {
                    for x in 0..w {
                        if let Some(&p) = img.index(x, y, layer).and_then(|n| t.get(n)) {
                            let i = fb.index(x, y);
                            fb.color[i] = as_drawn(RenderbufferKind::Color(img.base), p);
                        }
                    }
                }
                count_copy((w * h) as usize * 4);
            }
        }
        Attachment::None => {}
    }
}

/// Copy a depth attachment's values into `fb` (the image's stored values are the
/// framebuffer's: the same bits).
fn copy_depth_in(
    textures: &HashMap<u32, Arc<TextureObject>>,
    rbs: &RenderbufferNames,
    att: &Attachment,
    fb: &mut Framebuffer,
    (w, h): (i32, i32),
) {
    let k = fb.scale;
    match *att {
        Attachment::Renderbuffer(n) => {
            if let Some(rb) = rbs.objects.get(&n) {
                let (rw, _) = rb.stored();
                for y in 0..h * k {
                    for x in 0..w * k {
                        if let Some(&d) = rb.depth.get((y * rw + x) as usize) {
                            let i = fb.index(x, y);
                            fb.depth[i] = d;
                        }
                    }
                }
                count_copy((w * k * h * k) as usize * 4);
            }
        }
        Attachment::Texture { layer, .. } => {
            if let Some(img) = texture_image(textures, att)
                && let Texels::Depth(t) = &img.texels
            {
                for y in 0..h {
                    for x in 0..w {
                        if let Some(&d) = img.index(x, y, layer).and_then(|n| t.get(n)) {
                            let i = fb.index(x, y);
                            fb.depth[i] = d;
                        }
                    }
                }
                count_copy((w * h) as usize * 4);
            }
        }
        Attachment::None => {}
    }
}

fn copy_stencil_in(
    textures: &HashMap<u32, Arc<TextureObject>>,
    rbs: &RenderbufferNames,
    att: &Attachment,
    fb: &mut Framebuffer,
    (w, h): (i32, i32),
) {
    let k = fb.scale;
    match *att {
        Attachment::Renderbuffer(n) => {
            if let Some(rb) = rbs.objects.get(&n) {
                let (rw, _) = rb.stored();
                for y in 0..h * k {
                    for x in 0..w * k {
                        if let Some(&s) = rb.stencil.get((y * rw + x) as usize) {
                            let i = fb.index(x, y);
                            fb.stencil[i] = s;
                        }
                    }
                }
                count_copy((w * k * h * k) as usize);
            }
        }
        // A DEPTH_STENCIL texture's stencil indices.
        Attachment::Texture { layer, .. } => {
            if let Some(img) = texture_image(textures, att) {
                for y in 0..h {
                    for x in 0..w {
                        if let Some(&s) = img.index(x, y, layer).and_then(|n| img.stencil.get(n)) {
                            let i = fb.index(x, y);
                            fb.stencil[i] = s;
                        }
                    }
                }
                count_copy((w * h) as usize);
            }
        }
        Attachment::None => {}
    }
}

/// Put the mirror's pixels back into the attachments it was built from, where their
/// storage is still what it was built from: lent storage moves back (leaving `fb`
/// without it), copied pixels are copied back when `dirty`. Returns the key with the
/// new identities.
pub fn write_back(
    fb: &mut Framebuffer,
    textures: &mut HashMap<u32, Arc<TextureObject>>,
    rbs: &mut RenderbufferNames,
    key: &MirrorKey,
    dirty: bool,
) -> MirrorKey {
    for (m, slot) in [
        (&key.color, Slot::Color),
        (&key.depth, Slot::Depth),
        (&key.stencil, Slot::Stencil),
    ] {
        if let Some(m) = m
            && m.lent
        {
            give_back(textures, rbs, m, slot, fb);
        }
    }
    let mut copied = key.clone();
    for m in [&mut copied.color, &mut copied.depth, &mut copied.stencil] {
        if m.is_some_and(|m| m.lent) {
            *m = None;
        }
    }
    if !dirty
        || [&copied.color, &copied.depth, &copied.stencil]
            .iter()
            .all(|m| m.is_none())
    {
        return key.clone();
    }
    let mut out = copy_back(fb, textures, rbs, &copied);
    for (o, k) in [
        (&mut out.color, &key.color),
        (&mut out.depth, &key.depth),
        (&mut out.stencil, &key.stencil),
    ] {
        if k.is_some_and(|m| m.lent) {
            *o = *k;
        }
    }
    out
}

/// Copy the mirror's pixels into the attachments it copied them from, where their
/// storage is still what it was built from; returns the key with the new identities.
fn copy_back(
    fb: &Framebuffer,
    textures: &mut HashMap<u32, Arc<TextureObject>>,
    rbs: &mut RenderbufferNames,
    key: &MirrorKey,
) -> MirrorKey {
    let mut out = key.clone();
    let (w, h) = (fb.width, fb.height);
    let current =
        |textures: &HashMap<u32, Arc<TextureObject>>, rbs: &RenderbufferNames, m: &Mirrored| {
            resolve(textures, rbs, &m.att).is_some_and(|r| r.ident == m.ident)
        };
    // One DEPTH_STENCIL texture in both slots is written once, depth and stencil
    // together, since each write gives the texture a new image.
    let shared_texture = matches!(
        out.depth,
        Some(Mirrored {
            att: Attachment::Texture { .. },
            ..
        })
    ) && out.depth.map(|m| m.att) == out.stencil.map(|m| m.att);
    for (slot, what) in [
        (&mut out.color, 0),
        (&mut out.depth, 1),
        (&mut out.stencil, 2),
    ] {
        let Some(m) = slot.as_mut() else {
            continue;
        };
        if !current(textures, rbs, m) {
            continue;
        }
        match m.att {
            Attachment::Renderbuffer(n) => {
                let Some(rb) = rbs.objects.get_mut(&n) else {
                    continue;
                };
                let (rw, rh) = rb.stored();
                for y in 0..h.min(rh) {
                    for x in 0..w.min(rw) {
                        let i = fb.index(x, y);
                        let o = (y * rw + x) as usize;
                        match what {
                            0 => {
                                let p = restore(rb.kind, &rb.sizes, fb.color[i]);
                                if let Some(d) = rb.color.get_mut(o) {
                                    *d = p;
                                }
                            }
                            1 => {
                                if let Some(d) = rb.depth.get_mut(o) {
                                    *d = fb.depth[i];
                                }
                            }
                            _ => {
                                if let Some(d) = rb.stencil.get_mut(o) {
                                    *d = fb.stencil[i];
                                }
                            }
                        }
                    }
                }
                count_copy((w.min(rw) * h.min(rh)) as usize * if what == 2 { 1 } else { 4 });
                // Depth and stencil of a packed renderbuffer are one storage: bump once
                // per write-back pass is enough for either slot to stay current.
                if what != 1 || rb.kind != RenderbufferKind::DepthStencil {
                    rb.generation += 1;
                }
                m.ident = rb.generation;
            }
            Attachment::Texture {
                name,
                level,
                face,
                layer,
                ..
            } => {
                if shared_texture && what == 2 {
                    continue;
                }
                let Some(obj) = textures.get_mut(&name) else {
                    continue;
                };
                let Some(old) = obj.image(face, level) else {
                    continue;
                };
                let mut img: TexImage = (**old).clone();
                let (base, sizes) = (img.base, img.sizes);
                for y in 0..h {
                    for x in 0..w {
                        let Some(n) = img.index(x, y, layer) else {
                            continue;
                        };
                        let i = fb.index(x, y);
                        match &mut img.texels {
                            Texels::Color(t) if what == 0 => {
                                let p = fb.color[i].map(|c| c as f32 / 255.0);
                                if let Some(d) = t.get_mut(n) {
                                    *d = store_color(base, &sizes, p);
                                }
                            }
                            Texels::Depth(t) if what == 1 => {
                                if let Some(d) = t.get_mut(n) {
                                    *d = fb.depth[i];
                                }
                            }
                            _ => {}
                        }
                        let stencil = what == 2 || (what == 1 && shared_texture);
                        if stencil && let Some(s) = img.stencil.get_mut(n) {
                            *s = fb.stencil.get(i).copied().unwrap_or(0);
                        }
                    }
                }
                count_copy(img.texel_count() * 4);
                let img = Arc::new(img);
                m.ident = Arc::as_ptr(&img) as usize as u64;
                Arc::make_mut(obj).set_image(face, level as usize, Some(img));
            }
            Attachment::None => {}
        }
    }
    if shared_texture && let (Some(d), Some(s)) = (out.depth, out.stencil.as_mut()) {
        s.ident = d.ident;
    }
    // A packed depth-stencil renderbuffer in both slots: both carry the last generation.
    if let (Some(d), Some(s)) = (out.depth.as_mut(), out.stencil.as_mut())
        && d.att == s.att
        && let Attachment::Renderbuffer(n) = d.att
        && let Some(rb) = rbs.objects.get(&n)
    {
        d.ident = rb.generation;
        s.ident = rb.generation;
    }
    out
}

/// A stored colour as the framebuffer holds it: luminance (and luminance-alpha) buffers
/// read back as (L, 0, 0, A), as Mesa's glReadPixels gives them (piglit's
/// getteximage-luminance and fbo-luminance-alpha check it); textures keep L expanded
/// to (L, L, L) for sampling.
fn as_drawn(kind: RenderbufferKind, p: Rgba8) -> Rgba8 {
    match kind {
        RenderbufferKind::Color(BaseFormat::Luminance | BaseFormat::LuminanceAlpha) => {
            [p[0], 0, 0, p[3]]
        }
        // Drawn as red alone, as Mesa's drivers draw an intensity image (its one value
        // stored from red, read back as (I, 0, 0, 1)).
        RenderbufferKind::Color(BaseFormat::Intensity) => [p[0], 0, 0, 255],
        _ => p,
    }
}

/// A colour as a renderbuffer of `kind` stores it (components it lacks read as 0, a
/// missing alpha as 1; luminance and intensity are taken from red).
fn restore(kind: RenderbufferKind, sizes: &[u8; 6], p: Rgba8) -> Rgba8 {
    let RenderbufferKind::Color(base) = kind else {
        return p;
    };
    let s: ComponentSizes = match base {
        BaseFormat::Luminance | BaseFormat::LuminanceAlpha => [0, 0, 0, sizes[3], sizes[0], 0, 0],
        BaseFormat::Intensity => [0, 0, 0, 0, 0, sizes[0], 0],
        _ => [sizes[0], sizes[1], sizes[2], sizes[3], 0, 0, 0],
    };
    store_color(base, &s, p.map(|c| c as f32 / 255.0))
}

/// A snapshot of one framebuffer's read buffer, depth and stencil, for glBlitFramebuffer.
pub struct Surface {
    pub width: i32,
    pub height: i32,
    pub color: Vec<Rgba8>,
    pub depth: Vec<u32>,
    pub depth_max: u32,
    pub stencil: Vec<u8>,
}

impl Surface {
    /// The buffers of `fb` a blit of `mask` reads (the others stay empty).
    pub fn of(fb: &Framebuffer, mask: GLbitfield) -> Surface {
        let (w, h) = (fb.width.max(0), fb.height.max(0));
        let n = w as usize * h as usize;
        let whole = |on: bool, len: usize| on && len >= n;
        Surface {
            width: w,
            height: h,
            // A read buffer with no image (a missing attachment) is a placeholder of one
            // pixel: a blit from it writes no colour (spec 4.3.2).
            color: if whole(mask & GL_COLOR_BUFFER_BIT != 0, fb.read_buffer().len()) {
                fb.read_color(0, 0, w, h)
            } else {
                Vec::new()
            },
            depth: if whole(mask & GL_DEPTH_BUFFER_BIT != 0, fb.depth.len()) {
                fb.depth[..n].to_vec()
            } else {
                Vec::new()
            },
            depth_max: fb.depth_max(),
            stencil: if whole(mask & GL_STENCIL_BUFFER_BIT != 0, fb.stencil.len()) {
                fb.stencil[..n].to_vec()
            } else {
                Vec::new()
            },
        }
    }
}

/// What one glBlitFramebuffer copies.
pub struct Blit {
    pub src: [i32; 4],
    pub dst: [i32; 4],
    pub color: bool,
    pub depth: bool,
    pub stencil: bool,
    pub linear: bool,
    /// The scissor box the destination is cut by: [x0, y0, x1, y1).
    pub clip: [i32; 4],
}

/// glBlitFramebuffer's copy (ARB_framebuffer_object 4.3.2): each destination pixel
/// centre maps linearly into the source rectangle (flips when the corners are
/// reversed); NEAREST takes the texel it lands in, LINEAR filters colour bilinearly,
/// clamped to the source rectangle. Source pixels outside the read framebuffer leave
/// the destination untouched (the spec leaves them undefined).
pub fn blit(src: &Surface, dst: &mut Framebuffer, b: &Blit) {
    let [sx0, sy0, sx1, sy1] = b.src.map(|v| v as f64);
    let [dx0, dy0, dx1, dy1] = b.dst;
    if dx0 == dx1 || dy0 == dy1 || sx0 == sx1 || sy0 == sy1 {
        return;
    }
    let (xa, xb) = (dx0.min(dx1), dx0.max(dx1));
    let (ya, yb) = (dy0.min(dy1), dy0.max(dy1));
    let x_lo = xa.max(b.clip[0]).max(0);
    let x_hi = xb.min(b.clip[2]).min(dst.width);
    let y_lo = ya.max(b.clip[1]).max(0);
    let y_hi = yb.min(b.clip[3]).min(dst.height);
    let sx_scale = (sx1 - sx0) / (dx1 as f64 - dx0 as f64);
    let sy_scale = (sy1 - sy0) / (dy1 as f64 - dy0 as f64);
    let ddmax = dst.depth_max() as f64;
    let sdmax = src.depth_max.max(1) as f64;
    let draw_front = dst.draw.front;
    let draw_back = dst.draw.back && dst.has_back();
    // The source rectangle, for LINEAR's clamp.
    let (rx_lo, rx_hi) = (sx0.min(sx1), sx0.max(sx1) - 1.0);
    let (ry_lo, ry_hi) = (sy0.min(sy1), sy0.max(sy1) - 1.0);
    let at = |x: i32, y: i32| -> Option<usize> {
        (x >= 0 && y >= 0 && x < src.width && y < src.height).then(|| (y * src.width + x) as usize)
    };
    // One source pixel a destination pixel, neither flipped (a resolve, a copy):
    // NEAREST and LINEAR both take the pixel the centre lands on, a row at a time.
    if sx_scale == 1.0 && sy_scale == 1.0 {
        let (ox, oy) = (b.src[0] - dx0, b.src[1] - dy0);
        let same_depth = sdmax == ddmax;
        for y in y_lo..y_hi {
            let sy = y + oy;
            if sy < 0 || sy >= src.height {
                continue;
            }
            // The destination columns whose source lies inside the read framebuffer.
            let xa = x_lo.max(-ox);
            let xb = x_hi.min(src.width - ox);
            if xa >= xb {
                continue;
            }
            let (s0, d0, n) = (
                (sy * src.width + xa + ox) as usize,
                dst.index(xa, y),
                (xb - xa) as usize,
            );
            if b.color && !src.color.is_empty() {
                let row = &src.color[s0..s0 + n];
                if draw_front && !dst.color.is_empty() {
                    dst.color[d0..d0 + n].copy_from_slice(row);
                }
                if draw_back {
                    dst.back[d0..d0 + n].copy_from_slice(row);
                }
            }
            if b.depth && !dst.depth.is_empty() && !src.depth.is_empty() {
                let (from, to) = (&src.depth[s0..s0 + n], &mut dst.depth[d0..d0 + n]);
                if same_depth {
                    to.copy_from_slice(from);
                } else {
                    for (t, &f) in to.iter_mut().zip(from) {
                        *t = ((f as f64 / sdmax) * ddmax).round() as u32;
                    }
                }
            }
            if b.stencil && !dst.stencil.is_empty() && !src.stencil.is_empty() {
                dst.stencil[d0..d0 + n].copy_from_slice(&src.stencil[s0..s0 + n]);
            }
        }
        return;
    }
    for y in y_lo..y_hi {
        let sy = sy0 + (y as f64 + 0.5 - dy0 as f64) * sy_scale;
        for x in x_lo..x_hi {
            let sx = sx0 + (x as f64 + 0.5 - dx0 as f64) * sx_scale;
            let (nx, ny) = (sx.floor() as i32, sy.floor() as i32);
            let i = dst.index(x, y);
            if b.color {
                let c = if b.linear {
                    bilinear(src, sx, sy, [rx_lo, rx_hi, ry_lo, ry_hi])
                } else {
                    at(nx, ny).map(|o| src.color[o])
                };
                if let Some(c) = c {
                    if draw_front && !dst.color.is_empty() {
                        dst.color[i] = c;
                    }
                    if draw_back {
                        dst.back[i] = c;
                    }
                }
            }
            let Some(o) = at(nx, ny) else {
                continue;
            };
            if b.depth && !dst.depth.is_empty() && !src.depth.is_empty() {
                dst.depth[i] = ((src.depth[o] as f64 / sdmax) * ddmax).round() as u32;
            }
            if b.stencil && !dst.stencil.is_empty() && !src.stencil.is_empty() {
                dst.stencil[i] = src.stencil[o];
            }
        }
    }
}

fn bilinear(src: &Surface, sx: f64, sy: f64, r: [f64; 4]) -> Option<[u8; 4]> {
    // A sample centre outside the read framebuffer is left alone (as NEAREST does);
    // inside, taps clamp to the source rectangle and to the framebuffer's edge.
    let (cx, cy) = (sx.floor(), sy.floor());
    if cx < 0.0 || cy < 0.0 || cx >= src.width as f64 || cy >= src.height as f64 {
        return None;
    }
    let r = [
        r[0].max(0.0),
        r[1].min(src.width as f64 - 1.0),
        r[2].max(0.0),
        r[3].min(src.height as f64 - 1.0),
    ];
    let (u, v) = (sx - 0.5, sy - 0.5);
    let clamp = |p: f64, lo: f64, hi: f64| p.max(lo).min(hi.max(lo));
    let (x0, y0) = (u.floor(), v.floor());
    let (fx, fy) = (u - x0, v - y0);
    let fetch = |x: f64, y: f64| -> Option<[f64; 4]> {
        let (x, y) = (clamp(x, r[0], r[1]) as i32, clamp(y, r[2], r[3]) as i32);
        if x < 0 || y < 0 || x >= src.width || y >= src.height {
            return None;
        }
        Some(src.color[(y * src.width + x) as usize].map(|c| c as f64))
    };
    let (a, b, c, d) = (
        fetch(x0, y0)?,
        fetch(x0 + 1.0, y0)?,
        fetch(x0, y0 + 1.0)?,
        fetch(x0 + 1.0, y0 + 1.0)?,
    );
    let mut out = [0u8; 4];
    for k in 0..4 {
        let top = a[k] * (1.0 - fx) + b[k] * fx;
        let bot = c[k] * (1.0 - fx) + d[k] * fx;
        out[k] = (top * (1.0 - fy) + bot * fy).round().clamp(0.0, 255.0) as u8;
    }
    Some(out)
}
