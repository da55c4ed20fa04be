//! Framebuffer and renderbuffer objects (GL_ARB_framebuffer_object, the 3.0 names, and
//! GL_EXT_framebuffer_object, whose commands call the same code): names, bindings,
//! attachments, completeness, their queries, glBlitFramebuffer and glGenerateMipmap.
//! How drawing reaches the attachments is in `framebuffer::fbo`.

use std::sync::atomic::{AtomicU64, Ordering};

use super::get::Val;
use crate::context::Context;
use crate::framebuffer::Framebuffer;
use crate::framebuffer::fbo::{
    self, Attachment, FramebufferObject, MAX_COLOR_ATTACHMENTS, MAX_RENDERBUFFER_SIZE, MAX_SAMPLES,
    Renderbuffer, RenderbufferKind, color_index,
};
use crate::gl::*;
use crate::texture::BaseFormat;

/// Renderbuffer storage generations, unique in the process.
static GENERATION: AtomicU64 = AtomicU64::new(1);

/// Which bindings a framebuffer target names: (draw, read).
fn fb_target(target: GLenum) -> Option<(bool, bool)> {
    match target {
        GL_FRAMEBUFFER => Some((true, true)),
        GL_DRAW_FRAMEBUFFER => Some((true, false)),
        GL_READ_FRAMEBUFFER => Some((false, true)),
        _ => None,
    }
}

/// The attachment points an attachment enum names: colour index, depth, stencil.
#[derive(Clone, Copy)]
enum Point {
    Color(usize),
    Depth,
    Stencil,
    DepthStencil,
}

fn point(attachment: GLenum) -> Option<Point> {
    match attachment {
        GL_DEPTH_ATTACHMENT => Some(Point::Depth),
        GL_STENCIL_ATTACHMENT => Some(Point::Stencil),
        GL_DEPTH_STENCIL_ATTACHMENT => Some(Point::DepthStencil),
        a => color_index(a).map(Point::Color),
    }
}

fn mip_levels(max: i32) -> i32 {
    32 - (max as u32).leading_zeros() as i32
}

impl Context {
    // ---- which framebuffer draws and reads go to ----

    /// The window's framebuffer, whichever framebuffer is bound.
    pub fn window_fb(&self) -> &Framebuffer {
        self.fbo.window.as_ref().unwrap_or(&self.fb)
    }

    pub fn window_fb_mut(&mut self) -> &mut Framebuffer {
        self.window_changed = true;
        match self.fbo.window.as_mut() {
            Some(w) => w,
            None => &mut self.fb,
        }
    }

    /// The object bound to `name`'s slot (draw or read), created on first bind.
    fn fbo_object(&self, name: u32) -> Option<&FramebufferObject> {
        self.fbo.objects.get(&name)
    }

    /// Make `fb` the mirror of the bound draw framebuffer object, writing the old
    /// mirror back first, when the attachments changed since it was built.
    pub(crate) fn sync_framebuffer(&mut self) {
        let name = self.fbo.draw;
        if name == 0 || self.fbo.reading {
            return;
        }
        self.store_draw_buffer();
        self.store_read_buffer();
        self.fbo.dirty = true;
        let Some(obj) = self.fbo.objects.get(&name).cloned() else {
            return;
        };
        let color = color_index(obj.draw_buffer);
        let fresh = {
            let s = self.shared();
            fbo::mirror_key(&s.textures.objects, &s.renderbuffers, name, &obj, color)
        };
        if self.fbo.mirror.as_ref() == Some(&fresh) {
            return;
        }
        self.write_back_framebuffer();
        // Lent storage must be unique to move without a copy: no snapshot of this
        // context may still hold an attached image.
        self.forget_draw_state();
        let shared = self.shared.clone();
        let mut s = shared.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *s;
        let (mut fb, key) = fbo::build_mirror(
            &mut s.textures.objects,
            &mut s.renderbuffers,
            name,
            &obj,
            color,
        );
        fb.draw = crate::framebuffer::DrawBuffers {
            front: color.is_some(),
            back: false,
        };
        self.fb = fb;
        self.fbo.mirror = Some(key);
        self.fbo.dirty = false;
    }

    /// The state primitives are drawn with: the GL state, except that a multisample
    /// framebuffer (object or window), rendered at `scale`× its size, scales the
    /// viewport, the scissor box, point sizes and line widths with it.
    pub(crate) fn render_state(&self) -> std::borrow::Cow<'_, crate::state::State> {
        let k = self.fb.scale;
        if k <= 1 {
            return std::borrow::Cow::Borrowed(&self.state);
        }
        let mut s = self.state.clone();
        let kf = k as f32;
        let v = &mut s.viewport;
        v.x = v.x.saturating_mul(k);
        v.y = v.y.saturating_mul(k);
        v.width = v.width.saturating_mul(k);
        v.height = v.height.saturating_mul(k);
        s.points.size *= kf;
        s.points.size_min *= kf;
        s.points.size_max *= kf;
        s.lines.width *= kf;
        std::borrow::Cow::Owned(s)
    }

    /// Give what was drawn into the mirror back to its attachments: lent storage
    /// moves back (the context's framebuffer keeps only its shape until the next draw
    /// lends it again), copied pixels are copied back.
    pub fn write_back_framebuffer(&mut self) {
        if self.fbo.draw == 0 || self.fbo.reading {
            return;
        }
        self.flush();
        let Some(key) = self.fbo.mirror.clone() else {
            return;
        };
        let lent = [&key.color, &key.depth, &key.stencil]
            .iter()
            .any(|m| m.is_some_and(|m| m.lent));
        if !self.fbo.dirty && !lent {
            return;
        }
        let shared = self.shared.clone();
        let mut s = shared.lock().unwrap_or_else(|e| e.into_inner());
        let s = &mut *s;
        let key = fbo::write_back(
            &mut self.fb,
            &mut s.textures.objects,
            &mut s.renderbuffers,
            &key,
            self.fbo.dirty,
        );
        self.fbo.dirty = false;
        if lent {
            self.fb = self.fb.shape_only();
            self.fbo.mirror = None;
        } else {
            self.fbo.mirror = Some(key);
        }
    }

    /// INVALID_FRAMEBUFFER_OPERATION (and false) when the draw framebuffer is an
    /// incomplete object: drawing, clearing and pixel commands check this first.
    pub(crate) fn draw_framebuffer_ready(&mut self) -> bool {
        if self.fbo.draw == 0 {
            return true;
        }
        self.sync_framebuffer();
        if self.fbo.mirror.as_ref().map(|k| k.status) == Some(GL_FRAMEBUFFER_COMPLETE) {
            return true;
        }
        self.error(GL_INVALID_FRAMEBUFFER_OPERATION);
        false
    }

    /// The read framebuffer is an object whose read buffer is NONE or names an attachment
    /// with no image: reading colour from it is INVALID_OPERATION (GL 4.1 4.3.1, which
    /// replaced the incomplete-read-buffer rule softgl no longer applies).
    pub(crate) fn read_color_missing(&self) -> bool {
        let name = self.fbo.read;
        name != 0
            && self.fbo_object(name).is_some_and(|o| {
                color_index(o.read_buffer).is_none_or(|i| o.color[i] == Attachment::None)
            })
    }

    fn status_of(&self, name: u32) -> GLenum {
        if name == 0 {
            return GL_FRAMEBUFFER_COMPLETE;
        }
        let Some(obj) = self.fbo_object(name) else {
            return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
        };
        let s = self.shared();
        fbo::status(&s.textures.objects, &s.renderbuffers, obj).0
    }

    /// True when reads go to a framebuffer other than the one `fb` holds.
    fn reads_elsewhere(&self) -> bool {
        if self.fbo.reading {
            return false;
        }
        let (d, r) = (self.fbo.draw, self.fbo.read);
        if d != r {
            return true;
        }
        // One object, but reading another colour attachment than the one drawn.
        d != 0
            && self.fbo_object(d).is_some_and(|o| {
                color_index(o.read_buffer).is_some() && o.read_buffer != o.draw_buffer
            })
    }

    /// Run a reading command (ReadPixels, CopyTexImage, the source of BlitFramebuffer)
    /// with `fb` holding the read framebuffer, then put the draw framebuffer back.
    /// INVALID_FRAMEBUFFER_OPERATION and `default` when the read framebuffer is an
    /// incomplete object.
    pub fn with_read_framebuffer<R>(&mut self, default: R, f: impl FnOnce(&mut Self) -> R) -> R {
        // The draw framebuffer's storage, given back since the last draw, is lent again.
        self.sync_framebuffer();
        let name = self.fbo.read;
        if name != 0 && self.status_of(name) != GL_FRAMEBUFFER_COMPLETE {
            self.error(GL_INVALID_FRAMEBUFFER_OPERATION);
            return default;
        }
        // Only a blit resolves an object's samples; other reads of them are errors
        // (ARB_framebuffer_object 4.3.1). A multisample window's reads resolve.
        if name != 0 && !self.fbo.blitting && !self.fbo.reading && self.samples_of(name) > 0 {
            self.error(GL_INVALID_OPERATION);
            return default;
        }
        if !self.reads_elsewhere() {
            if self.fbo.reading || self.fb.scale <= 1 || self.fbo.raw_samples {
                return f(self);
            }
            // A multisample window read while drawn to: reads see its resolve.
            self.flush();
            let resolved = self.fb.resolved();
            let draw_fb = std::mem::replace(&mut self.fb, resolved);
            return self.reading_from(draw_fb, f).0;
        }
        self.write_back_framebuffer();
        self.flush();
        let mut read_key = None;
        let read_fb = if name == 0 {
            self.fbo.window.take()
        } else {
            let obj = self.fbo.objects.get(&name).cloned().unwrap_or_default();
            self.forget_draw_state();
            let shared = self.shared.clone();
            let mut s = shared.lock().unwrap_or_else(|e| e.into_inner());
            let s = &mut *s;
            let (mut fb, key) = fbo::build_mirror(
                &mut s.textures.objects,
                &mut s.renderbuffers,
                name,
                &obj,
                color_index(obj.read_buffer),
            );
            fb.draw.front = false;
            read_key = Some(key);
            Some(fb)
        };
        let Some(read_fb) = read_fb else {
            return f(self);
        };
        // Multisample sources (a window, or an object a blit reads) are read resolved.
        let resolve = read_fb.scale > 1 && !self.fbo.raw_samples;
        let (read_fb, kept) = match resolve {
            false => (read_fb, None),
            // A blit resolves the buffers it copies; other reads, every buffer.
            true if self.fbo.blitting => {
                let m = self.fbo.blit_mask;
                let part = |bit: GLbitfield| m & bit != 0;
                let parts = [
                    GL_COLOR_BUFFER_BIT,
                    GL_DEPTH_BUFFER_BIT,
                    GL_STENCIL_BUFFER_BIT,
                ];
                (read_fb.resolved_parts(parts.map(part)), Some(read_fb))
            }
            true => (read_fb.resolved(), Some(read_fb)),
        };
        let draw_fb = std::mem::replace(&mut self.fb, read_fb);
        let (r, read_fb) = self.reading_from(draw_fb, f);
        let mut read_fb = kept.unwrap_or(read_fb);
        if name == 0 {
            self.fbo.window = Some(read_fb);
        } else if let Some(key) = read_key {
            // A read leaves the object's pixels as they were: lent storage goes back.
            let shared = self.shared.clone();
            let mut s = shared.lock().unwrap_or_else(|e| e.into_inner());
            let s = &mut *s;
            fbo::write_back(
                &mut read_fb,
                &mut s.textures.objects,
                &mut s.renderbuffers,
                &key,
                false,
            );
        }
        // The draw framebuffer's storage went back for the read: lend it again for
        // what the command draws next.
        self.sync_framebuffer();
        r
    }

    /// Run `f` on the read framebuffer now in `fb`, then put `draw_fb` back; gives
    /// `f`'s result and the read framebuffer.
    fn reading_from<R>(
        &mut self,
        draw_fb: Framebuffer,
        f: impl FnOnce(&mut Self) -> R,
    ) -> (R, Framebuffer) {
        self.fbo.reading = true;
        let r = f(self);
        self.flush();
        self.fbo.reading = false;
        (r, std::mem::replace(&mut self.fb, draw_fb))
    }

    /// Whether a read must go through `with_read_framebuffer`: it reads another
    /// framebuffer than `fb` holds, or an incomplete one (an error).
    pub(crate) fn read_needs_swap(&self) -> bool {
        // The draw framebuffer object's storage was given back: it is lent again first.
        let given_back = self.fbo.draw != 0 && !self.fbo.reading && self.fbo.mirror.is_none();
        given_back
            || self.reads_elsewhere()
            || (!self.fbo.reading && self.fbo.read == 0 && self.window_fb().scale > 1)
            || (self.fbo.read != 0
                && !self.fbo.reading
                && (self.status_of(self.fbo.read) != GL_FRAMEBUFFER_COMPLETE
                    || self.samples_of(self.fbo.read) > 0))
    }

    // ---- framebuffer object names ----

    pub fn gen_framebuffers(&mut self, n: i32) -> Option<Vec<u32>> {
        if n < 0 {
            self.error(GL_INVALID_VALUE);
            return None;
        }
        let mut out = self.name_room(n)?;
        for _ in 0..n {
            while self.fbo.reserved.contains(&self.fbo.next)
                || self.fbo.objects.contains_key(&self.fbo.next)
                || self.fbo.next == 0
            {
                self.fbo.next = self.fbo.next.wrapping_add(1);
            }
            self.fbo.reserved.insert(self.fbo.next);
            out.push(self.fbo.next);
        }
        Some(out)
    }

    pub fn bind_framebuffer(&mut self, target: GLenum, name: u32) {
        let Some((draw, read)) = fb_target(target) else {
            return self.error(GL_INVALID_ENUM);
        };
        if !self.outside_begin() {
            return;
        }
        // A name never generated is created by binding it (EXT_framebuffer_object; the
        // compatibility profile allows it for the ARB names too, as Mesa does).
        if name != 0 {
            self.fbo.objects.entry(name).or_default();
            self.fbo.reserved.remove(&name);
        }
        if read && self.fbo.read != name {
            self.write_back_framebuffer();
            self.store_read_buffer();
            self.fbo.read = name;
            self.state.pixels.read_buffer = match name {
                0 => self.fbo.window_read_buffer,
                n => self.fbo.objects[&n].read_buffer,
            };
        }
        if draw && self.fbo.draw != name {
            self.write_back_framebuffer();
            self.flush();
            self.store_draw_buffer();
            if self.fbo.draw == 0 {
                // Drawn to until now: the next present writes it.
                self.window_changed = true;
                let v = self.visual;
                let window = std::mem::replace(
                    &mut self.fb,
                    Framebuffer::new(0, 0, v.depth_bits, v.stencil_bits),
                );
                self.fbo.window = Some(window);
            }
            self.fbo.mirror = None;
            self.fbo.draw = name;
            if name == 0 {
                if let Some(w) = self.fbo.window.take() {
                    self.fb = w;
                }
                self.state.color.draw_buffer = self.fbo.window_draw_buffer;
            } else {
                self.state.color.draw_buffer = self.fbo.objects[&name].draw_buffer;
                self.sync_framebuffer();
            }
        }
        self.sync_color_buffers();
    }

    /// The state's draw buffer belongs to the bound draw framebuffer: keep it there.
    fn store_draw_buffer(&mut self) {
        let b = self.state.color.draw_buffer;
        match self.fbo.draw {
            0 => self.fbo.window_draw_buffer = b,
            n => {
                if let Some(o) = self.fbo.objects.get_mut(&n) {
                    o.draw_buffer = b;
                }
            }
        }
    }

    fn store_read_buffer(&mut self) {
        let b = self.state.pixels.read_buffer;
        match self.fbo.read {
            0 => self.fbo.window_read_buffer = b,
            n => {
                if let Some(o) = self.fbo.objects.get_mut(&n) {
                    o.read_buffer = b;
                }
            }
        }
    }

    pub fn delete_framebuffers(&mut self, n: i32, names: &[u32]) {
        if n < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin() {
            return;
        }
        for &name in names {
            if name == 0 {
                continue;
            }
            // Deleting a bound object binds 0 in its place.
            if self.fbo.draw == name {
                self.bind_framebuffer(GL_DRAW_FRAMEBUFFER, 0);
            }
            if self.fbo.read == name {
                self.bind_framebuffer(GL_READ_FRAMEBUFFER, 0);
            }
            self.fbo.objects.remove(&name);
            self.fbo.reserved.remove(&name);
        }
    }

    pub fn is_framebuffer(&mut self, name: u32) -> bool {
        if !self.outside_begin() {
            return false;
        }
        name != 0 && self.fbo.objects.contains_key(&name)
    }

    pub fn check_framebuffer_status(&mut self, target: GLenum) -> GLenum {
        let Some((draw, _)) = fb_target(target) else {
            self.error(GL_INVALID_ENUM);
            return 0;
        };
        if !self.outside_begin() {
            return 0;
        }
        self.store_draw_buffer();
        self.store_read_buffer();
        self.status_of(if draw { self.fbo.draw } else { self.fbo.read })
    }

    // ---- attachments ----

    /// The object a framebuffer target names for attaching: INVALID_ENUM for a bad
    /// target or attachment, INVALID_OPERATION when 0 is bound.
    fn attach_target(&mut self, target: GLenum, attachment: GLenum) -> Option<(u32, Point)> {
        let Some((draw, _)) = fb_target(target) else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        let Some(p) = point(attachment) else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        if !self.outside_begin() {
            return None;
        }
        let name = if draw { self.fbo.draw } else { self.fbo.read };
        if name == 0 {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        Some((name, p))
    }

    fn set_attachment(&mut self, name: u32, p: Point, att: Attachment) {
        self.write_back_framebuffer();
        self.store_draw_buffer();
        self.store_read_buffer();
        let Some(o) = self.fbo.objects.get_mut(&name) else {
            return;
        };
        match p {
            Point::Color(i) => o.color[i] = att,
            Point::Depth => o.depth = att,
            Point::Stencil => o.stencil = att,
            Point::DepthStencil => {
                o.depth = att;
                o.stencil = att;
            }
        }
        if name == self.fbo.draw {
            self.sync_framebuffer();
        }
    }

    /// glFramebufferTexture1D/2D/3D (`dims`) and glFramebufferTextureLayer (`dims` 0).
    #[allow(clippy::too_many_arguments)]
    pub fn framebuffer_texture(
        &mut self,
        dims: u8,
        target: GLenum,
        attachment: GLenum,
        textarget: GLenum,
        texture: u32,
        level: i32,
        layer: i32,
    ) {
        let Some((name, p)) = self.attach_target(target, attachment) else {
            return;
        };
        if texture == 0 {
            return self.set_attachment(name, p, Attachment::None);
        }
        let is_cube_face =
            (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&textarget);
        let textarget_ok = match dims {
            1 => textarget == GL_TEXTURE_1D,
            2 => matches!(textarget, GL_TEXTURE_2D | GL_TEXTURE_RECTANGLE_ARB) || is_cube_face,
            3 => textarget == GL_TEXTURE_3D,
            _ => true,
        };
        if !textarget_ok {
            return self.error(GL_INVALID_ENUM);
        }
        let obj_target = self
            .shared()
            .textures
            .objects
            .get(&texture)
            .map(|o| o.target);
        let Some(obj_target) = obj_target.filter(|&t| t != 0) else {
            return self.error(GL_INVALID_OPERATION);
        };
        let want = match dims {
            0 => GL_TEXTURE_3D,
            _ if is_cube_face => GL_TEXTURE_CUBE_MAP,
            _ => textarget,
        };
        if obj_target != want {
            return self.error(GL_INVALID_OPERATION);
        }
        let max = match want {
            GL_TEXTURE_3D => super::texture::MAX_3D_TEXTURE_SIZE,
            GL_TEXTURE_CUBE_MAP => super::texture::MAX_CUBE_MAP_TEXTURE_SIZE,
            _ => crate::state::MAX_TEXTURE_SIZE,
        };
        // A rectangle texture has only level 0.
        let levels = if want == GL_TEXTURE_RECTANGLE_ARB {
            1
        } else {
            mip_levels(max)
        };
        if level < 0 || level >= levels {
            return self.error(GL_INVALID_VALUE);
        }
        if want == GL_TEXTURE_3D && !(0..max).contains(&layer) {
            return self.error(GL_INVALID_VALUE);
        }
        let face = if is_cube_face {
            (textarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize
        } else {
            0
        };
        let att = Attachment::Texture {
            name: texture,
            level,
            face,
            layer: if want == GL_TEXTURE_3D { layer } else { 0 },
            textarget: if dims == 0 { 0 } else { textarget },
        };
        self.set_attachment(name, p, att);
    }

    pub fn framebuffer_renderbuffer(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        rb_target: GLenum,
        rb: u32,
    ) {
        if fb_target(target).is_none() || point(attachment).is_none() {
            return self.error(GL_INVALID_ENUM);
        }
        if rb != 0 && rb_target != GL_RENDERBUFFER {
            return self.error(GL_INVALID_ENUM);
        }
        let Some((name, p)) = self.attach_target(target, attachment) else {
            return;
        };
        if rb == 0 {
            return self.set_attachment(name, p, Attachment::None);
        }
        if !self.shared().renderbuffers.objects.contains_key(&rb) {
            return self.error(GL_INVALID_OPERATION);
        }
        self.set_attachment(name, p, Attachment::Renderbuffer(rb));
    }

    pub fn get_framebuffer_attachment_parameter(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        pname: GLenum,
    ) -> Option<i32> {
        let Some((draw, _)) = fb_target(target) else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        if !self.outside_begin() {
            return None;
        }
        self.store_draw_buffer();
        self.store_read_buffer();
        let name = if draw { self.fbo.draw } else { self.fbo.read };
        if name == 0 {
            return self.default_attachment_parameter(attachment, pname);
        }
        let Some(p) = point(attachment) else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        let obj = self.fbo.objects.get(&name)?.clone();
        let att = match p {
            Point::Color(i) => obj.color[i],
            Point::Depth => obj.depth,
            Point::Stencil => obj.stencil,
            Point::DepthStencil => {
                if obj.depth != obj.stencil {
                    self.error(GL_INVALID_OPERATION);
                    return None;
                }
                obj.depth
            }
        };
        let (ty, oname) = match att {
            Attachment::None => (GL_NONE, 0),
            Attachment::Renderbuffer(n) => (GL_RENDERBUFFER, n),
            Attachment::Texture { name, .. } => (GL_TEXTURE, name),
        };
        match pname {
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => return Some(ty as i32),
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => return Some(oname as i32),
            // ARB_framebuffer_object 6.1.3 (EXT_framebuffer_object said INVALID_ENUM).
            _ if ty == GL_NONE => {
                self.error(GL_INVALID_OPERATION);
                return None;
            }
            _ => {}
        }
        if let Attachment::Texture {
            level,
            face,
            layer,
            textarget,
            ..
        } = att
        {
            match pname {
                GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL => return Some(level),
                GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE => {
                    let cube = (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
                        .contains(&textarget);
                    return Some(if cube {
                        (GL_TEXTURE_CUBE_MAP_POSITIVE_X + face as GLenum) as i32
                    } else {
                        0
                    });
                }
                GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER => return Some(layer),
                _ => {}
            }
        }
        let r = {
            let s = self.shared();
            fbo::resolve(&s.textures.objects, &s.renderbuffers, &att)
        };
        let bits = |i: usize| -> i32 {
            let Some(r) = &r else { return 0 };
            match (i, r.color) {
                (4, _) => r.depth_bits as i32,
                (5, _) => r.stencil_bits as i32,
                (_, Some(b)) => color_size(b, i),
                _ => 0,
            }
        };
        Some(match pname {
            GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE => bits(0),
            GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE => bits(1),
            GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE => bits(2),
            GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE => bits(3),
            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE => bits(4),
            GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE => bits(5),
            GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE => {
                if matches!(p, Point::Stencil) {
                    GL_UNSIGNED_INT as i32
                } else {
                    GL_UNSIGNED_NORMALIZED as i32
                }
            }
            GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING => GL_LINEAR as i32,
            _ => {
                self.error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// The window framebuffer's attachments (ARB_framebuffer_object: FRONT_LEFT,
    /// BACK_LEFT, DEPTH, STENCIL … with object type FRAMEBUFFER_DEFAULT).
    fn default_attachment_parameter(&mut self, attachment: GLenum, pname: GLenum) -> Option<i32> {
        let w = self.window_fb();
        let (exists, what) = match attachment {
            GL_FRONT_LEFT | GL_FRONT => (true, 0),
            GL_BACK_LEFT | GL_BACK => (w.has_back(), 0),
            GL_DEPTH => (w.depth_bits > 0, 4),
            GL_STENCIL => (w.stencil_bits > 0, 5),
            GL_FRONT_RIGHT | GL_BACK_RIGHT => (false, 0),
            _ => {
                self.error(GL_INVALID_OPERATION);
                return None;
            }
        };
        let (db, sb) = (w.depth_bits as i32, w.stencil_bits as i32);
        let ty = if exists {
            GL_FRAMEBUFFER_DEFAULT
        } else {
            GL_NONE
        };
        Some(match pname {
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => ty as i32,
            _ if !exists => {
                self.error(GL_INVALID_OPERATION);
                return None;
            }
            GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE
            | GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE
            | GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE
            | GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE => (what == 0) as i32 * 8,
            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE => (what == 4) as i32 * db,
            GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE => (what == 5) as i32 * sb,
            GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE => {
                if what == 5 {
                    GL_UNSIGNED_INT as i32
                } else {
                    GL_UNSIGNED_NORMALIZED as i32
                }
            }
            GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING => GL_LINEAR as i32,
            _ => {
                self.error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    // ---- colour buffers of an object ----

    /// glDrawBuffer with an object bound: COLOR_ATTACHMENTi or NONE; the window's
    /// buffers are INVALID_OPERATION.
    pub(crate) fn fbo_draw_buffer(&mut self, buf: GLenum) {
        if let Some(r) = self.attachment_buffer(buf) {
            if let Err(e) = r {
                return self.error(e);
            }
            if self.outside_begin() {
                self.state.color.draw_buffer = buf;
                self.store_draw_buffer();
                self.sync_framebuffer();
                self.sync_color_buffers();
            }
        }
    }

    pub(crate) fn fbo_read_buffer(&mut self, buf: GLenum) {
        if let Some(r) = self.attachment_buffer(buf) {
            if let Err(e) = r {
                return self.error(e);
            }
            if self.outside_begin() {
                self.state.pixels.read_buffer = buf;
                self.store_read_buffer();
                self.sync_color_buffers();
            }
        }
    }

    fn attachment_buffer(&self, buf: GLenum) -> Option<Result<(), GLenum>> {
        Some(match buf {
            GL_NONE => Ok(()),
            b if color_index(b).is_some() => Ok(()),
            GL_FRONT | GL_BACK | GL_LEFT | GL_RIGHT | GL_FRONT_LEFT | GL_FRONT_RIGHT
            | GL_BACK_LEFT | GL_BACK_RIGHT | GL_FRONT_AND_BACK => Err(GL_INVALID_OPERATION),
            b if (GL_AUX0..GL_AUX0 + 4).contains(&b) => Err(GL_INVALID_OPERATION),
            b if (GL_COLOR_ATTACHMENT0..GL_COLOR_ATTACHMENT0 + 32).contains(&b) => {
                Err(GL_INVALID_OPERATION)
            }
            _ => Err(GL_INVALID_ENUM),
        })
    }

    // ---- renderbuffers ----

    pub fn gen_renderbuffers(&mut self, n: i32) -> Option<Vec<u32>> {
        if n < 0 {
            self.error(GL_INVALID_VALUE);
            return None;
        }
        let mut out = self.name_room(n)?;
        let mut s = self.shared();
        let r = &mut s.renderbuffers;
        for _ in 0..n {
            while r.next == 0 || r.reserved.contains(&r.next) || r.objects.contains_key(&r.next) {
                r.next = r.next.wrapping_add(1);
            }
            r.reserved.insert(r.next);
            out.push(r.next);
        }
        Some(out)
    }

    pub fn bind_renderbuffer(&mut self, target: GLenum, name: u32) {
        if target != GL_RENDERBUFFER {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin() {
            return;
        }
        if name != 0 {
            let mut s = self.shared();
            s.renderbuffers.objects.entry(name).or_default();
            s.renderbuffers.reserved.remove(&name);
        }
        self.fbo.renderbuffer = name;
    }

    pub fn delete_renderbuffers(&mut self, n: i32, names: &[u32]) {
        if n < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin() {
            return;
        }
        self.write_back_framebuffer();
        for &name in names {
            if name == 0 {
                continue;
            }
            if self.fbo.renderbuffer == name {
                self.fbo.renderbuffer = 0;
            }
            // Detached from the bound framebuffers (not from others: spec 4.4.2.3).
            for f in [self.fbo.draw, self.fbo.read] {
                if let Some(o) = self.fbo.objects.get_mut(&f) {
                    for a in o.color.iter_mut().chain([&mut o.depth, &mut o.stencil]) {
                        if *a == Attachment::Renderbuffer(name) {
                            *a = Attachment::None;
                        }
                    }
                }
            }
            let mut s = self.shared();
            s.renderbuffers.objects.remove(&name);
            s.renderbuffers.reserved.remove(&name);
        }
    }

    /// A texture about to be deleted leaves the bound framebuffers' attachment points
    /// (ARB_framebuffer_object 4.4.2.3); what was drawn into it is written back first.
    pub(crate) fn detach_texture(&mut self, name: u32) {
        let bound = [self.fbo.draw, self.fbo.read];
        let attached =
            |a: &Attachment| matches!(*a, Attachment::Texture { name: n, .. } if n == name);
        if !bound.iter().any(|f| {
            self.fbo
                .objects
                .get(f)
                .is_some_and(|o| o.color.iter().chain([&o.depth, &o.stencil]).any(attached))
        }) {
            return;
        }
        self.write_back_framebuffer();
        for f in bound {
            if let Some(o) = self.fbo.objects.get_mut(&f) {
                for a in o.color.iter_mut().chain([&mut o.depth, &mut o.stencil]) {
                    if attached(a) {
                        *a = Attachment::None;
                    }
                }
            }
        }
    }

    pub fn is_renderbuffer(&mut self, name: u32) -> bool {
        if !self.outside_begin() {
            return false;
        }
        name != 0 && self.shared().renderbuffers.objects.contains_key(&name)
    }

    /// glRenderbufferStorage(Multisample): new, cleared storage of the bound renderbuffer.
    pub fn renderbuffer_storage(
        &mut self,
        target: GLenum,
        samples: i32,
        ifmt: GLenum,
        width: i32,
        height: i32,
    ) {
        if target != GL_RENDERBUFFER {
            return self.error(GL_INVALID_ENUM);
        }
        let Some((kind, sizes)) = fbo::renderbuffer_format(ifmt) else {
            return self.error(GL_INVALID_ENUM);
        };
        if !(0..=MAX_RENDERBUFFER_SIZE).contains(&width)
            || !(0..=MAX_RENDERBUFFER_SIZE).contains(&height)
            || !(0..=MAX_SAMPLES).contains(&samples)
        {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin() {
            return;
        }
        let name = self.fbo.renderbuffer;
        if name == 0 {
            return self.error(GL_INVALID_OPERATION);
        }
        self.write_back_framebuffer();
        let k = if samples > 0 { fbo::MSAA_SCALE } else { 1 };
        let n = (width * k) as usize * (height * k) as usize;
        // Storage of up to 9 bytes a sample: refuse more than 2^25 samples (288 MiB).
        if n > (1 << 25) {
            return self.error(GL_OUT_OF_MEMORY);
        }
        // The stores, or GL_OUT_OF_MEMORY with the renderbuffer's old storage kept.
        let store = |on: bool| if on { n } else { 0 };
        let color =
            crate::framebuffer::zeroed(store(matches!(kind, RenderbufferKind::Color(_))), [0; 4]);
        let depth = crate::framebuffer::zeroed(store(sizes[4] > 0), 0);
        let stencil = crate::framebuffer::zeroed(store(sizes[5] > 0), 0);
        let (Ok(color), Ok(depth), Ok(stencil)) = (color, depth, stencil) else {
            return self.error(GL_OUT_OF_MEMORY);
        };
        let rb = Renderbuffer {
            internal_format: ifmt,
            width,
            height,
            // Any request of 1 to MAX_SAMPLES samples gets the 4 of the rotated grid, as a
            // driver reports the count it chose.
            samples: if samples > 0 { MAX_SAMPLES } else { 0 },
            kind,
            sizes,
            color,
            depth,
            stencil,
            generation: GENERATION.fetch_add(1, Ordering::Relaxed),
        };
        self.shared().renderbuffers.objects.insert(name, rb);
        self.sync_framebuffer();
    }

    pub fn get_renderbuffer_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<i32> {
        if target != GL_RENDERBUFFER {
            self.error(GL_INVALID_ENUM);
            return None;
        }
        if !self.outside_begin() {
            return None;
        }
        let name = self.fbo.renderbuffer;
        if name == 0 {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        let rb = self.shared().renderbuffers.objects.get(&name).cloned()?;
        let color_bit = |i: usize| match rb.kind {
            RenderbufferKind::Color(_) => rb.sizes[i] as i32,
            _ => 0,
        };
        Some(match pname {
            GL_RENDERBUFFER_WIDTH => rb.width,
            GL_RENDERBUFFER_HEIGHT => rb.height,
            GL_RENDERBUFFER_INTERNAL_FORMAT => rb.internal_format as i32,
            GL_RENDERBUFFER_SAMPLES => rb.samples,
            GL_RENDERBUFFER_RED_SIZE => color_bit(0),
            GL_RENDERBUFFER_GREEN_SIZE => color_bit(1),
            GL_RENDERBUFFER_BLUE_SIZE => color_bit(2),
            GL_RENDERBUFFER_ALPHA_SIZE => color_bit(3),
            GL_RENDERBUFFER_DEPTH_SIZE => rb.sizes[4] as i32,
            GL_RENDERBUFFER_STENCIL_SIZE => rb.sizes[5] as i32,
            _ => {
                self.error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    // ---- blits and mipmaps ----

    #[allow(clippy::too_many_arguments)]
    pub fn blit_framebuffer(
        &mut self,
        src: [i32; 4],
        dst: [i32; 4],
        mask: GLbitfield,
        filter: GLenum,
    ) {
        let all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT;
        if mask & !all != 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !matches!(filter, GL_NEAREST | GL_LINEAR) {
            return self.error(GL_INVALID_ENUM);
        }
        if filter == GL_LINEAR && mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) != 0 {
            return self.error(GL_INVALID_OPERATION);
        }
        if !self.outside_begin() || !self.draw_framebuffer_ready() {
            return;
        }
        let read_status = self.status_of(self.fbo.read);
        if read_status != GL_FRAMEBUFFER_COMPLETE {
            return self.error(GL_INVALID_FRAMEBUFFER_OPERATION);
        }
        let (rs, ds) = (
            self.samples_of(self.fbo.read),
            self.samples_of(self.fbo.draw),
        );
        // Multisample sources resolve only to an equal rectangle; multisample
        // destinations cannot be blitted into (ARB_framebuffer_object 4.3.2), except
        // from a source of the same samples and an equal-sized rectangle, whose
        // samples are copied as they are (OpenGL 3.2's rule, which Mesa follows).
        let size = |r: [i32; 4]| ((r[2] - r[0]).abs(), (r[3] - r[1]).abs());
        let samples_copy = rs > 0 && ds > 0;
        if samples_copy && (rs != ds || size(src) != size(dst)) {
            return self.error(GL_INVALID_OPERATION);
        }
        if !samples_copy && (ds > 0 || (rs > 0 && src != dst)) {
            return self.error(GL_INVALID_OPERATION);
        }
        self.sync_color_buffers();
        self.write_back_framebuffer();
        // A multisample read framebuffer (object or window) reaches `f` resolved,
        // unless its samples are copied.
        self.fbo.blitting = true;
        self.fbo.blit_mask = mask;
        self.fbo.raw_samples = samples_copy;
        let surface = self.with_read_framebuffer(None, |c| {
            c.sync_color_buffers();
            c.flush();
            Some(fbo::Surface::of(&c.fb, mask))
        });
        self.fbo.blitting = false;
        self.fbo.blit_mask = 0;
        self.fbo.raw_samples = false;
        // The destination's storage, given back for the read, is lent again.
        self.sync_framebuffer();
        // A samples copy works on the samples' grid, `scale` times the pixels'.
        let k = if samples_copy { self.fb.scale } else { 1 };
        let (src, dst) = (
            src.map(|v| v.saturating_mul(k)),
            dst.map(|v| v.saturating_mul(k)),
        );
        let Some(surface) = surface else {
            return;
        };
        // Depth and stencil must exist in both and have the same format.
        let dbits = |fb: &Framebuffer| fb.depth_bits;
        let read_depth = !surface.depth.is_empty();
        if mask & GL_DEPTH_BUFFER_BIT != 0
            && read_depth
            && dbits(&self.fb) > 0
            && surface.depth_max != self.fb.depth_max()
        {
            return self.error(GL_INVALID_OPERATION);
        }
        self.flush();
        let blit = fbo::Blit {
            src,
            dst,
            color: mask & GL_COLOR_BUFFER_BIT != 0,
            depth: mask & GL_DEPTH_BUFFER_BIT != 0,
            stencil: mask & GL_STENCIL_BUFFER_BIT != 0,
            linear: filter == GL_LINEAR,
            clip: self.scissor_rect(),
        };
        fbo::blit(&surface, &mut self.fb, &blit);
        self.fbo.dirty = true;
    }

    /// SAMPLES of framebuffer `name`: the window's for 0.
    pub(crate) fn samples_of(&self, name: u32) -> i32 {
        if name == 0 {
            let k = self.window_fb().scale;
            return if k > 1 { k * k } else { 0 };
        }
        let Some(o) = self.fbo_object(name) else {
            return 0;
        };
        let s = self.shared();
        o.color
            .iter()
            .chain([&o.depth, &o.stencil])
            .filter_map(|a| fbo::resolve(&s.textures.objects, &s.renderbuffers, a))
            .map(|r| r.samples)
            .max()
            .unwrap_or(0)
    }

    /// glGenerateMipmap: the mipmap of the bound texture from its level base, as
    /// GENERATE_MIPMAP would (section 3.8.8); a cube map must be cube complete.
    pub fn generate_mipmap(&mut self, target: GLenum) {
        if !matches!(
            target,
            GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP
        ) {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin() {
            return;
        }
        // What was drawn into the texture must be in it first.
        self.write_back_framebuffer();
        let r = self.with_bound(target, |obj| {
            let faces = crate::texture::faces_for_target(target);
            let base = obj.params.base_level;
            if faces == 6 {
                let first = obj.image(0, base).cloned();
                let complete = first.as_ref().is_some_and(|f| {
                    f.width == f.height
                        && (0..6).all(|i| {
                            obj.image(i, base).is_some_and(|g| {
                                g.width == f.width && g.internal_format == f.internal_format
                            })
                        })
                });
                if !complete {
                    return Err(GL_INVALID_OPERATION);
                }
            }
            for face in 0..faces {
                crate::texture::generate_mipmaps(obj, face);
            }
            Ok(())
        });
        self.check(r.unwrap_or(Ok(())));
    }

    // ---- queries ----

    pub(crate) fn get_fbo(&self, pname: GLenum) -> Option<Vec<Val>> {
        use Val::*;
        let one = |v: Val| Some(vec![v]);
        match pname {
            GL_DRAW_FRAMEBUFFER_BINDING => one(I(self.fbo.draw as i64)),
            GL_READ_FRAMEBUFFER_BINDING => one(I(self.fbo.read as i64)),
            GL_RENDERBUFFER_BINDING => one(I(self.fbo.renderbuffer as i64)),
            GL_MAX_COLOR_ATTACHMENTS => one(I(MAX_COLOR_ATTACHMENTS as i64)),
            GL_MAX_RENDERBUFFER_SIZE => one(I(MAX_RENDERBUFFER_SIZE as i64)),
            GL_MAX_SAMPLES => one(I(MAX_SAMPLES as i64)),
            _ => None,
        }
    }
}

/// Bits of colour component `i` (0–3) of an attachment of base format `b`.
fn color_size(b: BaseFormat, i: usize) -> i32 {
    let has = match b {
        BaseFormat::Alpha => i == 3,
        BaseFormat::Luminance | BaseFormat::Intensity => i == 0,
        BaseFormat::LuminanceAlpha => i == 0 || i == 3,
        BaseFormat::Rgb => i < 3,
        BaseFormat::Rgba => true,
        BaseFormat::DepthComponent => false,
        BaseFormat::Red => i == 0,
        BaseFormat::Rg => i < 2,
    };
    has as i32 * 8
}
