//! Pixel rectangles and the framebuffer's extra buffers: the raster position (spec
//! 2.13), pixel storage, transfer, maps and zoom (3.6), bitmaps (3.7), the draw and
//! read buffers (4.2.1, 4.3.2), the accumulation buffer (4.2.4), and drawing, reading
//! and copying pixels (4.3).

use glam::Vec4;

use crate::commands::get::Val;
use crate::context::Context;
use crate::fragment::texturing::TexCoord;
use crate::gl::*;
use crate::pixel::{self, PixelMapName, PixelStore};
use crate::raster::pixels::{PixelData, PixelRect, zoom_span};
use crate::raster::{ATTR_COLOR, ATTR_SECONDARY, ATTR_TEX0};
use crate::state::MAX_TEXTURE_UNITS;
use crate::state::pixels::RasterPos;

/// GL_CURRENT_RASTER_SECONDARY_COLOR (GL 1.4, table 6.5).
pub const GL_CURRENT_RASTER_SECONDARY_COLOR: GLenum = 0x845F;

/// The ten pixel maps in the order of their enums and of their _SIZE queries.
const PIXEL_MAPS: [GLenum; 10] = [
    GL_PIXEL_MAP_I_TO_I,
    GL_PIXEL_MAP_S_TO_S,
    GL_PIXEL_MAP_I_TO_R,
    GL_PIXEL_MAP_I_TO_G,
    GL_PIXEL_MAP_I_TO_B,
    GL_PIXEL_MAP_I_TO_A,
    GL_PIXEL_MAP_R_TO_R,
    GL_PIXEL_MAP_G_TO_G,
    GL_PIXEL_MAP_B_TO_B,
    GL_PIXEL_MAP_A_TO_A,
];

/// What a pixel rectangle drew, for feedback and selection to hook (spec 5.3 tokens
/// BITMAP_TOKEN, DRAW_PIXEL_TOKEN, COPY_PIXEL_TOKEN).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelCommand {
    Bitmap,
    DrawPixels,
    CopyPixels,
}

/// Which colour buffers a draw-buffer constant names: (front, back), or None when it
/// is not a colour buffer constant of DrawBuffer (INVALID_ENUM). Stereo right buffers
/// and the auxiliary buffers never exist in softgl: they name neither.
fn named_buffers(buf: GLenum) -> Option<(bool, bool)> {
    Some(match buf {
        GL_NONE => (false, false),
        GL_FRONT | GL_FRONT_LEFT => (true, false),
        GL_BACK | GL_BACK_LEFT => (false, true),
        GL_LEFT | GL_FRONT_AND_BACK => (true, true),
        GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_RIGHT => (false, false),
        b if (GL_AUX0..GL_AUX0 + 4).contains(&b) => (false, false),
        _ => return None,
    })
}

impl Context {
    // ---- the raster position (2.13) ----

    /// glRasterPos: `obj` goes through the vertex stage as a vertex would (so lighting
    /// and the texture matrices apply), then the clip volume decides validity.
    pub fn raster_pos(&mut self, obj: Vec4) {
        if !self.outside_begin() {
            return;
        }
        let program = crate::vertex::VertexProgram::new(&self.state, MAX_TEXTURE_UNITS);
        let v = program.vertex(&self.state, obj);
        let c = v.clip;
        // The point's clip test: the view volume and the enabled user clip planes.
        let inside = crate::vertex::clip::outcode(&v, 1.0) == 0 && c.w > 0.0;
        let eye = *self.state.modelview() * obj;
        if !inside {
            self.state.pixels.raster.valid = false;
            return;
        }
        let win = program.window(&v);
        // A valid raster position is a hit in selection mode (spec 5.2).
        self.raster_pos_hit(win.z);
        let lit = self.state.lighting.enabled;
        let fog_coord =
            (self.state.fog.coord_src == GL_FOG_COORDINATE).then_some(self.state.current.fog_coord);
        let rp = &mut self.state.pixels.raster;
        rp.position = [win.x, win.y, win.z, c.w];
        rp.valid = true;
        rp.index = self.state.current.index;
        // Colours are clamped after lighting (2.14.6), as a vertex's would be.
        rp.color
            .copy_from_slice(&v.attr[ATTR_COLOR..ATTR_COLOR + 4]);
        rp.color = clamp4(rp.color);
        // Lighting's secondary colour (separate specular), or the current one.
        rp.secondary_color = if lit {
            let mut sc = [0.0, 0.0, 0.0, 1.0];
            sc[..3].copy_from_slice(&v.attr[ATTR_SECONDARY..ATTR_SECONDARY + 3]);
            clamp4(sc)
        } else {
            clamp4(self.state.current.secondary_color)
        };
        for u in 0..MAX_TEXTURE_UNITS {
            rp.tex_coords[u].copy_from_slice(&v.attr[ATTR_TEX0 + 4 * u..ATTR_TEX0 + 4 * u + 4]);
        }
        // The fog coordinate of 3.10: the eye distance, or the current fog coordinate
        // when that is the fog source.
        rp.distance = fog_coord.unwrap_or_else(|| eye.truncate().length());
    }

    /// glWindowPos (2.13, GL 1.4): window coordinates as given, depth from the depth
    /// range, the current values untransformed.
    pub fn window_pos(&mut self, x: f32, y: f32, z: f32) {
        if !self.outside_begin() {
            return;
        }
        let v = &self.state.viewport;
        let (n, f) = (v.near as f32, v.far as f32);
        let zw = if z <= 0.0 {
            n
        } else if z >= 1.0 {
            f
        } else {
            n + z * (f - n)
        };
        self.raster_pos_hit(zw);
        let from_coord = self.state.fog.coord_src == GL_FOG_COORDINATE;
        let cur = &self.state.current;
        self.state.pixels.raster = RasterPos {
            position: [x, y, zw, 1.0],
            valid: true,
            color: clamp4(cur.color),
            secondary_color: clamp4(cur.secondary_color),
            tex_coords: cur.tex_coord,
            // The fog coordinate when that is the fog source, else 0 (2.13).
            distance: if from_coord { cur.fog_coord } else { 0.0 },
            index: cur.index,
        };
    }

    // ---- pixel transfer, maps and zoom (3.6.3, 3.6.4) ----

    pub fn pixel_zoom(&mut self, zx: f32, zy: f32) {
        if self.outside_begin() {
            self.state.pixels.zoom = [zx, zy];
        }
    }

    /// glPixelTransfer{if}.
    pub fn pixel_transfer(&mut self, pname: GLenum, value: f32) {
        if self.state.transfer.get(pname).is_none() {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin() {
            let r = self.state.transfer.set(pname, value);
            self.check(r);
        }
    }

    /// glPixelMap{f,ui,us}v with the values already converted to floats; `size` is the
    /// caller's mapsize (the values are only read when it is in range).
    pub fn pixel_map(&mut self, map: GLenum, size: i32, values: &[f32]) {
        if PixelMapName::from_enum(map).is_none() {
            return self.error(GL_INVALID_ENUM);
        }
        if size < 1 || size as usize > pixel::MAX_PIXEL_MAP_TABLE || values.len() != size as usize {
            return self.error(GL_INVALID_VALUE);
        }
        if self.outside_begin() {
            let r = self.state.transfer.set_map(map, values);
            self.check(r);
        }
    }

    /// glGetPixelMap*: the map's values, or None with INVALID_ENUM.
    pub fn get_pixel_map(&mut self, map: GLenum) -> Option<Vec<f32>> {
        let Some(m) = PixelMapName::from_enum(map) else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        Some(self.state.transfer.map(m).to_vec())
    }

    // ---- fragments of pixel rectangles ----

    /// The raster position's texture coordinates after the divide by q (3.6.4).
    fn raster_tex_coords(&self) -> [TexCoord; MAX_TEXTURE_UNITS] {
        let rp = &self.state.pixels.raster;
        std::array::from_fn(|u| {
            let [s, t, r, q] = rp.tex_coords[u];
            let inv_q = if q != 0.0 { 1.0 / q } else { 0.0 };
            TexCoord {
                s: s * inv_q,
                t: t * inv_q,
                r: r * inv_q,
                ..Default::default()
            }
        })
    }

    /// Every glBitmap, glDrawPixels and glCopyPixels that gets past its errors with a
    /// valid raster position passes here once, before any fragment: the one place
    /// feedback and selection hook in (spec 5.3: they record `what`'s token with the
    /// raster position and return false, so no fragments are made). In GL_RENDER mode
    /// the fragments follow.
    pub(crate) fn pixel_rect_at_raster_pos(&mut self, what: PixelCommand) -> bool {
        let token = match what {
            PixelCommand::Bitmap => GL_BITMAP_TOKEN,
            PixelCommand::DrawPixels => GL_DRAW_PIXEL_TOKEN,
            PixelCommand::CopyPixels => GL_COPY_PIXEL_TOKEN,
        };
        let rp = &self.state.pixels.raster;
        let (pos, color, tex) = (rp.position, rp.color, rp.tex_coords[0]);
        self.feedback_pixel_token(token, pos, color, tex)
    }

    /// Send a rectangle of `width` × `height` groups to the rasterizer, zoomed by `zoom`
    /// from window position `origin`.
    fn emit_pixel_rect(
        &mut self,
        origin: [f32; 2],
        zoom: [f32; 2],
        (width, height): (usize, usize),
        data: PixelData,
    ) {
        if width == 0 || height == 0 {
            return;
        }
        // A multisample framebuffer renders at `scale`× its size: so do the raster
        // position and the zoom (each pixel covers its k×k samples).
        let k = self.fb.scale as f32;
        let (origin, zoom) = (origin.map(|v| v * k), zoom.map(|v| v * k));
        let [cx0, cy0, cx1, cy1] = self.scissor_rect();
        let (x0, cols) = zoom_span(origin[0], zoom[0], width, cx0, cx1);
        let (y0, rows) = zoom_span(origin[1], zoom[1], height, cy0, cy1);
        if cols.is_empty() || rows.is_empty() {
            return;
        }
        let rp = &self.state.pixels.raster;
        let dmax = self.fb.depth_max() as f64;
        let rect = PixelRect {
            rect: [x0, y0, x0 + cols.len() as i32, y0 + rows.len() as i32],
            cols,
            rows,
            width,
            data,
            color: rp.color,
            depth: (rp.position[2].clamp(0.0, 1.0) as f64 * dmax).round() as u32,
            tex: self.raster_tex_coords(),
            fog_coord: rp.distance,
        };
        let ds = self.draw_state();
        self.raster.pixels(&mut self.fb, &ds, rect);
    }

    /// glBitmap (3.7): the set bits become fragments at the raster position less the
    /// origin, and the raster position moves by (xmove, ymove), also for a NULL or
    /// empty bitmap. With an invalid raster position "the bitmap is ignored": nothing
    /// moves either (measured: Mesa agrees).
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        w: i32,
        h: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        data: Option<&[u8]>,
    ) {
        if w < 0 || h < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin() {
            return;
        }
        if !self.state.pixels.raster.valid {
            return;
        }
        let draw = self.pixel_rect_at_raster_pos(PixelCommand::Bitmap);
        let rp = &self.state.pixels.raster;
        if let (true, Some(data)) = (draw, data) {
            let store = self.state.unpack.for_2d();
            match pixel::unpack_indices(w, h, 1, GL_COLOR_INDEX, GL_BITMAP, data, &store) {
                Ok(bits) => {
                    // Mesa's (and SGI's) rule: floor with a small epsilon, so that a raster
                    // position computed as 9.99999 still lands on pixel 10.
                    const EPSILON: f32 = 1e-4;
                    let x = (rp.position[0] + EPSILON - xorig).floor();
                    let y = (rp.position[1] + EPSILON - yorig).floor();
                    let bits = bits.into_iter().map(|b| b != 0).collect();
                    self.emit_pixel_rect(
                        [x, y],
                        [1.0, 1.0],
                        (w as usize, h as usize),
                        PixelData::Bitmap(bits),
                    );
                }
                Err(e) => return self.error(e),
            }
        }
        let rp = &mut self.state.pixels.raster;
        rp.position[0] += xmove;
        rp.position[1] += ymove;
    }

    /// glDrawPixels (3.6.4, 4.3.1): unpack, transfer, then fragments through the zoom.
    pub fn draw_pixels(
        &mut self,
        w: i32,
        h: i32,
        format: GLenum,
        type_: GLenum,
        data: Option<&[u8]>,
    ) {
        if w < 0 || h < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if let Err(e) = pixel::validate_format_type(format, type_) {
            return self.error(e);
        }
        if !self.outside_begin() || !self.draw_framebuffer_ready() {
            return;
        }
        let missing = match format {
            GL_DEPTH_COMPONENT => self.fb.depth_bits == 0,
            GL_STENCIL_INDEX => self.fb.stencil_bits == 0,
            // EXT_packed_depth_stencil: both buffers are needed.
            GL_DEPTH_STENCIL => self.fb.depth_bits == 0 || self.fb.stencil_bits == 0,
            _ => false,
        };
        if missing {
            return self.error(GL_INVALID_OPERATION);
        }
        if !self.state.pixels.raster.valid
            || !self.pixel_rect_at_raster_pos(PixelCommand::DrawPixels)
        {
            return;
        }
        let Some(data) = data else {
            return;
        };
        if w == 0 || h == 0 {
            return;
        }
        let store = self.state.unpack.for_2d();
        let tr = &self.state.transfer;
        let unpacked = match format {
            GL_DEPTH_COMPONENT => pixel::unpack_depth(w, h, 1, type_, data, &store).map(|mut z| {
                tr.apply_depth(&mut z);
                PixelData::Depth(z.into_iter().map(|v| v.clamp(0.0, 1.0)).collect())
            }),
            GL_DEPTH_STENCIL => {
                pixel::unpack_depth(w, h, 1, type_, data, &store).and_then(|mut z| {
                    tr.apply_depth(&mut z);
                    let s = pixel::unpack_packed_stencil(w, h, 1, data, &store)?;
                    Ok(PixelData::DepthStencil {
                        depth: z.into_iter().map(|v| v.clamp(0.0, 1.0)).collect(),
                        stencil: s.into_iter().map(|i| tr.stencil(i) as u8).collect(),
                        write_mask: self.state.stencil.write_mask as u8,
                        depth_write: self.state.depth.mask,
                    })
                })
            }
            GL_STENCIL_INDEX => {
                pixel::unpack_indices(w, h, 1, format, type_, data, &store).map(|s| {
                    PixelData::Stencil {
                        values: s.into_iter().map(|i| tr.stencil(i) as u8).collect(),
                        write_mask: self.state.stencil.write_mask as u8,
                    }
                })
            }
            _ => pixel::unpack_rgba_with(w, h, 1, format, type_, data, &store, tr)
                .map(|c| PixelData::Color(c.into_iter().map(clamp4).collect())),
        };
        match unpacked {
            Ok(d) => {
                let rp = &self.state.pixels.raster;
                let origin = [rp.position[0], rp.position[1]];
                let zoom = self.state.pixels.zoom;
                let size = (w as usize, h as usize);
                self.emit_pixel_rect(origin, zoom, size, d);
            }
            Err(e) => self.error(e),
        }
    }

    /// glCopyPixels (4.3.3): read a rectangle of the read buffer (or depth, stencil) as
    /// ReadPixels would, then draw it as DrawPixels would. The whole source is read
    /// before anything is written, so overlapping rectangles copy correctly.
    pub fn copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, type_: GLenum) {
        if !matches!(type_, GL_COLOR | GL_DEPTH | GL_STENCIL | GL_DEPTH_STENCIL) {
            return self.error(GL_INVALID_ENUM);
        }
        if w < 0 || h < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin() {
            return;
        }
        if !self.draw_framebuffer_ready() {
            return;
        }
        let (no_depth, no_stencil) = (self.fb.depth_bits == 0, self.fb.stencil_bits == 0);
        if (type_ == GL_DEPTH && no_depth)
            || (type_ == GL_STENCIL && no_stencil)
            || (type_ == GL_DEPTH_STENCIL && (no_depth || no_stencil))
            || (type_ == GL_COLOR && self.read_color_missing())
        {
            return self.error(GL_INVALID_OPERATION);
        }
        if !self.state.pixels.raster.valid
            || !self.pixel_rect_at_raster_pos(PixelCommand::CopyPixels)
        {
            return;
        }
        self.sync_color_buffers();
        self.flush();
        // The source is the read framebuffer, which may not be the one drawn into.
        let source = if self.read_needs_swap() {
            self.with_read_framebuffer(None, |c| c.copy_pixels_source(x, y, w, h, type_))
        } else {
            self.copy_pixels_source(x, y, w, h, type_)
        };
        let Some((sx0, sy0, cw, ch, data)) = source else {
            return;
        };
        let rp = &self.state.pixels.raster;
        let zoom = self.state.pixels.zoom;
        let origin = [
            rp.position[0] + zoom[0] * (sx0 - x) as f32,
            rp.position[1] + zoom[1] * (sy0 - y) as f32,
        ];
        let size = (cw as usize, ch as usize);
        self.emit_pixel_rect(origin, zoom, size, data);
    }

    /// CopyPixels' source rectangle from the framebuffer `fb` holds, read as
    /// ReadPixels would: its corner, size and pixels. None when nothing is inside.
    fn copy_pixels_source(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        type_: GLenum,
    ) -> Option<(i32, i32, i32, i32, PixelData)> {
        let (no_depth, no_stencil) = (self.fb.depth_bits == 0, self.fb.stencil_bits == 0);
        if (type_ == GL_DEPTH && no_depth)
            || (type_ == GL_STENCIL && no_stencil)
            || (type_ == GL_DEPTH_STENCIL && (no_depth || no_stencil))
        {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        self.sync_color_buffers();
        self.flush();
        // Source pixels outside the window are undefined: copy only those inside,
        // keeping each where it belongs relative to the raster position.
        let (sx0, sy0) = (x.max(0), y.max(0));
        let sx1 = x.saturating_add(w).min(self.fb.width);
        let sy1 = y.saturating_add(h).min(self.fb.height);
        if sx0 >= sx1 || sy0 >= sy1 {
            return None;
        }
        let (cw, ch) = (sx1 - sx0, sy1 - sy0);
        let fb = &self.fb;
        let tr = &self.state.transfer;
        // The rectangle's depths in [0, 1] after the depth transfer (spec 4.3.2).
        let depth = || -> Vec<f32> {
            let max = fb.depth_max() as f64;
            let mut z: Vec<f32> = fb
                .read_depth(sx0, sy0, cw, ch)
                .iter()
                .map(|&d| (d as f64 / max) as f32)
                .collect();
            tr.apply_depth(&mut z);
            z.into_iter().map(|v| v.clamp(0.0, 1.0)).collect()
        };
        let data = match type_ {
            GL_DEPTH => PixelData::Depth(depth()),
            GL_DEPTH_STENCIL => PixelData::DepthStencil {
                depth: depth(),
                stencil: fb
                    .read_stencil(sx0, sy0, cw, ch)
                    .iter()
                    .map(|&s| tr.stencil(s as i64) as u8)
                    .collect(),
                write_mask: self.state.stencil.write_mask as u8,
                depth_write: self.state.depth.mask,
            },
            GL_STENCIL => PixelData::Stencil {
                values: fb
                    .read_stencil(sx0, sy0, cw, ch)
                    .iter()
                    .map(|&s| tr.stencil(s as i64) as u8)
                    .collect(),
                write_mask: self.state.stencil.write_mask as u8,
            },
            _ => {
                let mut c: Vec<[f32; 4]> = fb
                    .read_color(sx0, sy0, cw, ch)
                    .iter()
                    .map(|p| p.map(|v| v as f32 / 255.0))
                    .collect();
                tr.apply_rgba(&mut c);
                PixelData::Color(c.into_iter().map(clamp4).collect())
            }
        };
        Some((sx0, sy0, cw, ch, data))
    }

    // ---- colour buffers (4.2.1, 4.3.2) ----

    /// Point the framebuffer's draw and read selections at the buffers the state names,
    /// drawing what is pending into the old ones first.
    pub(crate) fn sync_color_buffers(&mut self) {
        self.sync_framebuffer();
        let (front, back) = named_buffers(self.state.color.draw_buffer).unwrap_or((true, false));
        let draw = crate::framebuffer::DrawBuffers { front, back };
        let read_back = named_buffers(self.state.pixels.read_buffer) == Some((false, true));
        if self.fb.draw != draw || self.fb.read_back != read_back {
            self.flush();
            self.fb.draw = draw;
            self.fb.read_back = read_back;
        }
    }

    /// Give this context a back buffer (a double-buffered visual, as GLX will make):
    /// drawing and reading then start on BACK (spec 4.2.1, 4.3.2).
    /// Without the memory for it the context stays single-buffered and records
    /// GL_OUT_OF_MEMORY.
    pub fn make_double_buffered(&mut self) {
        self.flush();
        let window = self.window_fb_mut();
        let Some(back) = crate::framebuffer::zeroed(window.color.len(), [0; 4]).ok() else {
            return self.error(GL_OUT_OF_MEMORY);
        };
        *window = std::mem::replace(window, crate::framebuffer::Framebuffer::new(0, 0, 0, 0))
            .double_buffered_with(back);
        self.state.color.draw_buffer = GL_BACK;
        self.state.pixels.read_buffer = GL_BACK;
        self.sync_color_buffers();
    }

    /// Swap the front and back buffers of a double-buffered context (glXSwapBuffers).
    pub fn swap_buffers(&mut self) {
        self.flush();
        self.window_fb_mut().swap();
    }

    /// glDrawBuffer: INVALID_OPERATION when the constant names none of the colour
    /// buffers this context has (a single-buffered context has no BACK).
    pub fn draw_buffer(&mut self, buf: GLenum) {
        if self.fbo.draw != 0 {
            return self.fbo_draw_buffer(buf);
        }
        let Some((front, back)) = named_buffers(buf) else {
            return self.error(GL_INVALID_ENUM);
        };
        let exists = front || (back && self.fb.has_back());
        if buf != GL_NONE && !exists {
            return self.error(GL_INVALID_OPERATION);
        }
        if self.outside_begin() {
            self.state.color.draw_buffer = buf;
            self.sync_color_buffers();
        }
    }

    /// glReadBuffer: one existing buffer; NONE and FRONT_AND_BACK are not sources.
    pub fn read_buffer(&mut self, buf: GLenum) {
        if self.fbo.read != 0 {
            return self.fbo_read_buffer(buf);
        }
        if matches!(buf, GL_NONE | GL_FRONT_AND_BACK) {
            return self.error(GL_INVALID_ENUM);
        }
        let Some((front, back)) = named_buffers(buf) else {
            return self.error(GL_INVALID_ENUM);
        };
        // LEFT names the front left buffer here (FRONT and LEFT both mean front left).
        let exists = front || (back && self.fb.has_back());
        if !exists {
            return self.error(GL_INVALID_OPERATION);
        }
        if self.outside_begin() {
            self.state.pixels.read_buffer = buf;
            self.sync_color_buffers();
        }
    }

    // ---- the accumulation buffer (4.2.4) ----

    /// glAccum: on the scissored window; RETURN writes through the colour masks.
    pub fn accum(&mut self, op: GLenum, value: f32) {
        if !matches!(op, GL_ACCUM | GL_LOAD | GL_RETURN | GL_MULT | GL_ADD) {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin() {
            return;
        }
        if !self.fb.has_accum() {
            return self.error(GL_INVALID_OPERATION);
        }
        if self.render.mode != GL_RENDER {
            // Selection and feedback touch no buffer, as glClear there (as Mesa).
            return;
        }
        self.sync_color_buffers();
        self.flush();
        let rect = self.scissor_rect();
        let mask = self.state.color.color_mask;
        self.fb.accum_op(op, value, rect, mask);
    }

    /// glClearAccum: each value clamped to [-1, 1].
    pub fn clear_accum(&mut self, c: [f32; 4]) {
        if self.outside_begin() {
            self.state.pixels.accum_clear = c.map(|v| v.clamp(-1.0, 1.0));
        }
    }

    /// glClear's GL_ACCUM_BUFFER_BIT, on the scissored window.
    pub(crate) fn clear_accum_buffer(&mut self) {
        if self.fb.has_accum() {
            self.flush();
            let rect = self.scissor_rect();
            let v = self.state.pixels.accum_clear;
            self.fb.clear_accum(rect, v);
        }
    }

    // ---- queries ----

    /// glGet of the raster position, pixel transfer, maps, zoom, buffers and accum.
    pub(crate) fn get_pixels(&self, pname: GLenum) -> Option<Vec<Val>> {
        use Val::*;
        let p = &self.state.pixels;
        let rp = &p.raster;
        let colors = |c: &[f32; 4]| c.iter().map(|&v| C(v as f64)).collect();
        let floats = |c: &[f32]| c.iter().map(|&v| F(v as f64)).collect();
        let one = |v: Val| Some(vec![v]);
        let accum_bits = if self.fb.has_accum() { 16 } else { 0 };
        match pname {
            GL_CURRENT_RASTER_POSITION => Some(floats(&rp.position)),
            GL_CURRENT_RASTER_POSITION_VALID => one(B(rp.valid)),
            GL_CURRENT_RASTER_COLOR => Some(colors(&rp.color)),
            GL_CURRENT_RASTER_SECONDARY_COLOR => Some(colors(&rp.secondary_color)),
            GL_CURRENT_RASTER_TEXTURE_COORDS => {
                Some(floats(&rp.tex_coords[self.state.texture.active_unit]))
            }
            GL_CURRENT_RASTER_DISTANCE => one(F(rp.distance as f64)),
            GL_CURRENT_RASTER_INDEX => one(F(rp.index as f64)),
            GL_ZOOM_X => one(F(p.zoom[0] as f64)),
            GL_ZOOM_Y => one(F(p.zoom[1] as f64)),
            GL_READ_BUFFER => one(E(p.read_buffer)),
            GL_DOUBLEBUFFER => one(B(self.fb.has_back())),
            GL_ACCUM_CLEAR_VALUE => Some(colors(&p.accum_clear)),
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                one(I(accum_bits))
            }
            GL_MAX_PIXEL_MAP_TABLE => one(I(pixel::MAX_PIXEL_MAP_TABLE as i64)),
            GL_MAP_COLOR | GL_MAP_STENCIL => one(B(self.state.transfer.get(pname)? != 0.0)),
            GL_INDEX_SHIFT | GL_INDEX_OFFSET => one(I(self.state.transfer.get(pname)? as i64)),
            _ if (GL_PIXEL_MAP_I_TO_I_SIZE..GL_PIXEL_MAP_I_TO_I_SIZE + 10).contains(&pname) => {
                let map = PIXEL_MAPS[(pname - GL_PIXEL_MAP_I_TO_I_SIZE) as usize];
                let m = PixelMapName::from_enum(map)?;
                one(I(self.state.transfer.map(m).len() as i64))
            }
            _ => self.state.transfer.get(pname).map(|v| vec![F(v as f64)]),
        }
    }

    /// glPixelStore{if}.
    pub fn pixel_store(&mut self, pname: GLenum, value: f32) {
        let Some(pack) = PixelStore::is_pack_pname(pname) else {
            return self.error(GL_INVALID_ENUM);
        };
        if !self.outside_begin() {
            return;
        }
        let store = if pack {
            &mut self.state.pack
        } else {
            &mut self.state.unpack
        };
        let r = store.set(pname, value, pack);
        self.check(r);
    }

    /// glReadPixels, first half: validate and say how many bytes the destination spans.
    /// None when an error was recorded or nothing is to be written.
    pub fn read_pixels_size(
        &mut self,
        w: i32,
        h: i32,
        format: GLenum,
        type_: GLenum,
    ) -> Option<usize> {
        if w < 0 || h < 0 {
            self.error(GL_INVALID_VALUE);
            return None;
        }
        if let Err(e) = pixel::validate_format_type(format, type_) {
            self.error(e);
            return None;
        }
        if !self.outside_begin() {
            return None;
        }
        let ok = match format {
            GL_COLOR_INDEX => false, // an RGBA context has no colour indices
            GL_DEPTH_STENCIL => self.fb.depth_bits > 0 && self.fb.stencil_bits > 0,
            GL_DEPTH_COMPONENT => self.fb.depth_bits > 0,
            GL_STENCIL_INDEX => self.fb.stencil_bits > 0,
            _ => !self.read_color_missing(),
        };
        if !ok {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        match pixel::image_bytes(w, h, 1, format, type_, &self.state.pack.for_2d()) {
            Ok(n) => Some(n),
            Err(e) => {
                self.error(e);
                None
            }
        }
    }

    /// glReadPixels, second half: pack the window rectangle into `dst` (which spans
    /// what `read_pixels_size` said). Pixels outside the window are left untouched.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: GLenum,
        type_: GLenum,
        dst: &mut [u8],
    ) {
        self.sync_color_buffers();
        self.flush();
        let (x0, y0) = (x.max(0), y.max(0));
        let x1 = x.saturating_add(w).min(self.fb.width);
        let y1 = y.saturating_add(h).min(self.fb.height);
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        // Pack only the part inside the window, placed where it belongs in the image.
        let mut store = self.state.pack.for_2d();
        if store.row_length == 0 {
            store.row_length = w;
        }
        store.skip_pixels += x0 - x;
        store.skip_rows += y0 - y;
        let (cw, ch) = (x1 - x0, y1 - y0);
        let fb = &self.fb;
        let r = match format {
            GL_DEPTH_COMPONENT => {
                let max = fb.depth_max() as f64;
                let z: Vec<f32> = fb
                    .read_depth(x0, y0, cw, ch)
                    .iter()
                    .map(|&d| (d as f64 / max) as f32)
                    .collect();
                let mut z = z;
                self.state.transfer.apply_depth(&mut z);
                pixel::pack_depth(cw, ch, type_, &z, dst, &store)
            }
            GL_STENCIL_INDEX => {
                let s: Vec<u32> = fb
                    .read_stencil(x0, y0, cw, ch)
                    .iter()
                    .map(|&s| s as u32)
                    .collect();
                pixel::pack_stencil(cw, ch, type_, &s, dst, &store)
            }
            GL_DEPTH_STENCIL => {
                // EXT_packed_depth_stencil: depth in the upper 24 bits, stencil below.
                let max = fb.depth_max() as f64;
                let mut z: Vec<f32> = fb
                    .read_depth(x0, y0, cw, ch)
                    .iter()
                    .map(|&d| (d as f64 / max) as f32)
                    .collect();
                self.state.transfer.apply_depth(&mut z);
                let s = fb.read_stencil(x0, y0, cw, ch);
                let tr = &self.state.transfer;
                let packed: Vec<u32> = z
                    .iter()
                    .zip(&s)
                    .map(|(&z, &s)| {
                        let d = (z.clamp(0.0, 1.0) as f64 * 16777215.0).round() as u32;
                        d << 8 | (tr.stencil(s as i64) as u32 & 0xff)
                    })
                    .collect();
                pixel::pack_stencil(cw, ch, GL_UNSIGNED_INT, &packed, dst, &store)
            }
            GL_RGBA | GL_BGRA | GL_RGB | GL_BGR
                if type_ == GL_UNSIGNED_BYTE && self.state.transfer.is_rgba_identity() =>
            {
                // The colour buffer's bytes, row by row into the caller's memory.
                pixel::pack_rgba8_rows(cw, ch, format, dst, &store, |r, out| {
                    fb.read_color_row(x0, y0 + r as i32, out)
                })
            }
            _ => {
                let c = fb.read_color(x0, y0, cw, ch);
                if self.state.transfer.is_rgba_identity() {
                    pixel::pack_rgba8(cw, ch, format, type_, &c, dst, &store)
                } else {
                    let mut f: Vec<[f32; 4]> =
                        c.iter().map(|p| p.map(|v| v as f32 / 255.0)).collect();
                    self.state.transfer.apply_rgba(&mut f);
                    pixel::pack_rgba(cw, ch, format, type_, &f, dst, &store)
                }
            }
        };
        self.check(r);
    }
}

fn clamp4(c: [f32; 4]) -> [f32; 4] {
    c.map(|v| v.clamp(0.0, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::Visual;

    fn context() -> Context {
        let visual = Visual {
            depth_bits: 24,
            stencil_bits: 8,
            accum_bits: 16,
            scale: 1,
        };
        let mut c = Context::new(visual, None);
        c.resize(8, 8).unwrap();
        c
    }

    fn front_and_back(c: &mut Context) -> (crate::framebuffer::Rgba8, crate::framebuffer::Rgba8) {
        c.flush();
        let o = c.fb.index(1, 1);
        (c.fb.color[o], c.fb.back[o])
    }

    #[test]
    fn a_double_buffered_context_draws_to_back_and_swaps() {
        let mut c = context();
        c.make_double_buffered();
        assert_eq!(c.get(GL_DRAW_BUFFER), Some(vec![Val::E(GL_BACK)]));
        assert_eq!(c.get(GL_READ_BUFFER), Some(vec![Val::E(GL_BACK)]));
        assert_eq!(c.get(GL_DOUBLEBUFFER), Some(vec![Val::B(true)]));
        c.clear_color([1.0, 0.0, 0.0, 1.0]);
        c.clear(GL_COLOR_BUFFER_BIT);
        assert_eq!(front_and_back(&mut c), ([0, 0, 0, 0], [255, 0, 0, 255]));
        c.draw_buffer(GL_FRONT_AND_BACK);
        c.clear_color([0.0, 1.0, 0.0, 1.0]);
        c.clear(GL_COLOR_BUFFER_BIT);
        assert_eq!(front_and_back(&mut c), ([0, 255, 0, 255], [0, 255, 0, 255]));
        c.draw_buffer(GL_FRONT);
        c.window_pos(1.0, 1.0, 0.0);
        c.draw_pixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, Some(&[9, 9, 9, 9]));
        assert_eq!(front_and_back(&mut c), ([9; 4], [0, 255, 0, 255]));
        // CopyPixels and Accum read the read buffer (BACK) and write the draw buffer.
        c.window_pos(1.0, 1.0, 0.0);
        c.copy_pixels(1, 1, 1, 1, GL_COLOR);
        assert_eq!(front_and_back(&mut c), ([0, 255, 0, 255], [0, 255, 0, 255]));
        c.read_buffer(GL_FRONT);
        c.draw_buffer(GL_BACK);
        c.accum(GL_LOAD, 1.0);
        c.accum(GL_RETURN, 0.5);
        assert_eq!(front_and_back(&mut c), ([0, 255, 0, 255], [0, 128, 0, 128]));
        c.swap_buffers();
        assert_eq!(front_and_back(&mut c), ([0, 128, 0, 128], [0, 255, 0, 255]));
        assert_eq!(c.error, GL_NO_ERROR);
        c.draw_buffer(GL_BACK_RIGHT);
        assert_eq!(c.error, GL_INVALID_OPERATION);
    }
}
