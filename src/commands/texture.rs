//! Texture commands (spec 3.8): objects and binding, images, parameters and the
//! texture environment. The texture room (`crate::texture`) validates and stores the
//! images and parameters; this layer finds the object a command names.

use std::sync::Arc;

use crate::context::Context;
use crate::gl::*;
use crate::state::dirty::Dirty;
use crate::state::{MAX_TEXTURE_SIZE, MAX_TEXTURE_UNITS};
use crate::texture::{self, TextureObject};

/// Targets texture objects bind to, in the order of `Context::default_textures`.
pub const BIND_TARGETS: [GLenum; 5] = [
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_RECTANGLE_ARB,
];

/// GL_MAX_3D_TEXTURE_SIZE: a 1024³ RGBA texture is 4 GiB, as much as anyone will ask.
pub const MAX_3D_TEXTURE_SIZE: i32 = 1024;
/// GL_MAX_CUBE_MAP_TEXTURE_SIZE.
pub const MAX_CUBE_MAP_TEXTURE_SIZE: i32 = 4096;
/// GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB: as MAX_TEXTURE_SIZE (a 4096² image fits the
/// per-image storage limit of `texture::MAX_IMAGE_TEXELS`).
pub const MAX_RECTANGLE_TEXTURE_SIZE: i32 = 4096;

/// Which bind target an image target of a glTexImage{dims}D-family command belongs to;
/// None when the target does not belong to that command (INVALID_ENUM).
fn image_bind_target(target: GLenum, dims: u8) -> Option<GLenum> {
    (texture::target_dims(target) == Some(dims)).then(|| bind_target_of(target))
}

/// The bind target an image target (a cube face, a proxy) belongs to.
fn bind_target_of(target: GLenum) -> GLenum {
    match target {
        GL_PROXY_TEXTURE_1D => GL_TEXTURE_1D,
        GL_PROXY_TEXTURE_2D => GL_TEXTURE_2D,
        GL_PROXY_TEXTURE_3D => GL_TEXTURE_3D,
        GL_PROXY_TEXTURE_CUBE_MAP => GL_TEXTURE_CUBE_MAP,
        GL_PROXY_TEXTURE_RECTANGLE_ARB => GL_TEXTURE_RECTANGLE_ARB,
        t => texture::object_target(t),
    }
}

/// The largest side the images of `bind` may have.
fn max_size(bind: GLenum) -> i32 {
    match bind {
        GL_TEXTURE_3D => MAX_3D_TEXTURE_SIZE,
        GL_TEXTURE_CUBE_MAP => MAX_CUBE_MAP_TEXTURE_SIZE,
        GL_TEXTURE_RECTANGLE_ARB => MAX_RECTANGLE_TEXTURE_SIZE,
        _ => MAX_TEXTURE_SIZE,
    }
}

/// The unpack or pack modes as a command of `dims` dimensions reads them: the 3D-only
/// modes (SKIP_IMAGES, IMAGE_HEIGHT) count only for 3D images.
fn store_for(dims: u8, store: crate::pixel::PixelStore) -> crate::pixel::PixelStore {
    if dims == 3 { store } else { store.for_2d() }
}

fn bind_index(target: GLenum) -> Option<usize> {
    BIND_TARGETS.iter().position(|&t| t == target)
}

/// The texture objects of a share group, and names handed out but not yet bound.
#[derive(Default)]
pub struct TextureNames {
    pub objects: std::collections::HashMap<u32, Arc<TextureObject>>,
    pub reserved: std::collections::HashSet<u32>,
    next: u32,
}

impl Context {
    fn binding(&self, unit: usize, target: GLenum) -> u32 {
        let u = &self.state.texture.units[unit];
        match target {
            GL_TEXTURE_1D => u.binding_1d,
            GL_TEXTURE_2D => u.binding_2d,
            GL_TEXTURE_3D => u.binding_3d,
            GL_TEXTURE_RECTANGLE_ARB => u.binding_rect,
            _ => u.binding_cube,
        }
    }

    fn set_binding(&mut self, unit: usize, target: GLenum, name: u32) {
        let u = &mut self.state.texture.units[unit];
        match target {
            GL_TEXTURE_1D => u.binding_1d = name,
            GL_TEXTURE_2D => u.binding_2d = name,
            GL_TEXTURE_3D => u.binding_3d = name,
            GL_TEXTURE_RECTANGLE_ARB => u.binding_rect = name,
            _ => u.binding_cube = name,
        }
    }

    /// The object bound to `target` on `unit` (the default texture for name 0).
    pub fn bound_texture(&self, unit: usize, target: GLenum) -> Option<Arc<TextureObject>> {
        let name = self.binding(unit, target);
        if name == 0 {
            return Some(self.default_textures[bind_index(target)?].clone());
        }
        self.shared().textures.objects.get(&name).cloned()
    }

    /// Bind the default texture to `target` of `unit` (after its object was deleted).
    pub(crate) fn unbind_texture(&mut self, unit: usize, target: GLenum) {
        self.set_binding(unit, target, 0);
    }

    /// Put back an object's parameters (glPopAttrib with TEXTURE_BIT), if the object
    /// named `name` is still the one bound to `target` of `unit`.
    pub(crate) fn restore_tex_params(
        &mut self,
        unit: usize,
        target: GLenum,
        name: u32,
        params: crate::texture::TexParams,
    ) {
        if self.binding(unit, target) != name {
            return;
        }
        // Parameters that did not change are not written: writing would copy an object
        // that a queued draw still holds.
        if name == 0 {
            if let Some(i) = bind_index(target)
                && self.default_textures[i].params != params
            {
                Arc::make_mut(&mut self.default_textures[i]).params = params;
            }
            return;
        }
        if let Some(obj) = self.shared().textures.objects.get_mut(&name)
            && obj.params != params
        {
            Arc::make_mut(obj).params = params;
        }
    }

    /// Run `f` on the object bound to `target` of the active unit, copying it first if a
    /// draw still holds the old version (copy-on-write through `Arc::make_mut`).
    pub(crate) fn with_bound<R>(
        &mut self,
        target: GLenum,
        f: impl FnOnce(&mut TextureObject) -> R,
    ) -> Option<R> {
        // An image the draw framebuffer object has drawn into is lent to it: give it
        // back before the object changes.
        self.write_back_framebuffer();
        let unit = self.state.texture.active_unit;
        let name = self.binding(unit, target);
        if name == 0 {
            let i = bind_index(target)?;
            return Some(f(Arc::make_mut(&mut self.default_textures[i])));
        }
        let mut shared = self.shared();
        let obj = shared.textures.objects.get_mut(&name)?;
        Some(f(Arc::make_mut(obj)))
    }

    pub fn gen_textures(&mut self, n: i32) -> Option<Vec<u32>> {
        if n < 0 {
            self.error(GL_INVALID_VALUE);
            return None;
        }
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let mut names = self.name_room(n)?;
        let mut shared = self.shared();
        let t = &mut shared.textures;
        while names.len() < n as usize {
            t.next = t.next.wrapping_add(1).max(1);
            if !t.objects.contains_key(&t.next) && t.reserved.insert(t.next) {
                names.push(t.next);
            }
        }
        Some(names)
    }

    pub fn bind_texture(&mut self, target: GLenum, name: u32) {
        if bind_index(target).is_none() {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin_for(Dirty::TEXTURE) {
            return;
        }
        if name != 0 {
            let mut shared = self.shared();
            let t = &mut shared.textures;
            match t.objects.get(&name) {
                Some(obj) if obj.target != target => {
                    drop(shared);
                    return self.error(GL_INVALID_OPERATION);
                }
                Some(_) => {}
                None => {
                    t.reserved.remove(&name);
                    t.objects
                        .insert(name, Arc::new(TextureObject::with_target(name, target)));
                }
            }
        }
        let unit = self.state.texture.active_unit;
        self.set_binding(unit, target, name);
    }

    pub fn delete_textures(&mut self, names: &[u32]) {
        if !self.outside_begin_for(Dirty::ALL) {
            return;
        }
        for &name in names.iter().filter(|&&n| n != 0) {
            self.detach_texture(name);
            let removed = {
                let mut shared = self.shared();
                shared.textures.reserved.remove(&name);
                shared.textures.objects.remove(&name)
            };
            if let Some(obj) = removed {
                // A deleted texture that is bound reverts to the default (spec 3.8.12).
                for unit in 0..MAX_TEXTURE_UNITS {
                    if self.binding(unit, obj.target) == name {
                        self.set_binding(unit, obj.target, 0);
                    }
                }
                // Draws still pending hold the object's images through their state
                // snapshots: draw them now, so that its storage is freed with the name
                // (a program streaming through new textures must not keep them all).
                if Arc::strong_count(&obj) > 1 && !self.raster.is_empty() {
                    self.flush();
                }
            }
        }
    }

    pub fn is_texture(&mut self, name: u32) -> bool {
        if !self.outside_begin_for(Dirty::NONE) {
            return false;
        }
        name != 0 && self.shared().textures.objects.contains_key(&name)
    }

    /// glTexImage1D/2D/3D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        internalformat: i32,
        width: i32,
        height: i32,
        depth: i32,
        border: i32,
        format: GLenum,
        type_: GLenum,
        pixels: Option<&[u8]>,
    ) {
        let Some(bind) = image_bind_target(target, dims) else {
            return self.error(GL_INVALID_ENUM);
        };
        if !self.outside_begin() {
            return;
        }
        let unpack = store_for(dims, self.state.unpack);
        let transfer = self.state.transfer.clone();
        let max = max_size(bind);
        let proxy = texture::is_proxy_target(target);
        let r = if proxy {
            let i = bind_index(bind).unwrap_or(0);
            let obj = Arc::make_mut(&mut self.proxy_textures[i]);
            texture::tex_image_transfer(
                obj,
                target,
                level,
                internalformat,
                width,
                height,
                depth,
                border,
                format,
                type_,
                pixels,
                &unpack,
                &transfer,
                max,
            )
        } else {
            self.with_bound(bind, |obj| {
                texture::tex_image_transfer(
                    obj,
                    target,
                    level,
                    internalformat,
                    width,
                    height,
                    depth,
                    border,
                    format,
                    type_,
                    pixels,
                    &unpack,
                    &transfer,
                    max,
                )
            })
            .unwrap_or(Err(GL_INVALID_OPERATION))
        };
        self.check(r);
    }

    /// glTexSubImage1D/2D/3D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        offset: [i32; 3],
        size: [i32; 3],
        format: GLenum,
        type_: GLenum,
        pixels: Option<&[u8]>,
    ) {
        let Some(bind) =
            image_bind_target(target, dims).filter(|_| !texture::is_proxy_target(target))
        else {
            return self.error(GL_INVALID_ENUM);
        };
        if !self.outside_begin() {
            return;
        }
        let unpack = store_for(dims, self.state.unpack);
        let transfer = self.state.transfer.clone();
        let max = max_size(bind);
        let r = self
            .with_bound(bind, |obj| {
                texture::tex_sub_image_transfer(
                    obj, target, level, offset[0], offset[1], offset[2], size[0], size[1], size[2],
                    format, type_, pixels, &unpack, &transfer, max,
                )
            })
            .unwrap_or(Err(GL_INVALID_OPERATION));
        self.check(r);
    }

    /// Bytes a client image of this shape spans under the unpack modes; None for a bad
    /// format, type or size (the command that uses the image records that error).
    pub fn unpack_bytes(
        &self,
        dims: u8,
        size: [i32; 3],
        format: GLenum,
        type_: GLenum,
    ) -> Option<usize> {
        crate::pixel::image_bytes(
            size[0].max(0),
            size[1].max(0),
            size[2].max(0),
            format,
            type_,
            &store_for(dims, self.state.unpack),
        )
        .ok()
    }

    /// The framebuffer's pixels in [x, x+w) × [y, y+h) for glCopyTex*, through pixel
    /// transfer, rows bottom to top; pixels outside the framebuffer read as 0 (the spec
    /// leaves them undefined). Depth needs a depth buffer (else INVALID_OPERATION).
    fn read_for_copy(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        depth: bool,
    ) -> Result<texture::CopyData, GLenum> {
        if self.read_needs_swap() {
            let e = Err(GL_INVALID_FRAMEBUFFER_OPERATION);
            return self.with_read_framebuffer(e, |c| c.read_for_copy(x, y, w, h, depth));
        }
        if !depth && self.read_color_missing() {
            return Err(GL_INVALID_OPERATION);
        }
        self.flush();
        let fb = &self.fb;
        let n = w.max(0) as usize * h.max(0) as usize;
        // In i64: x + w may pass i32::MAX (a source rectangle off the framebuffer).
        let (x, y, w, h) = (x as i64, y as i64, w as i64, h as i64);
        // Each source row: the columns inside the framebuffer, read at once, and the
        // value `outside` elsewhere (one read a row, not one allocation a pixel).
        let (fw, fh) = (fb.width as i64, fb.height as i64);
        let (x0, x1) = (x.clamp(0, fw), (x + w).clamp(0, fw));
        fn rows<T: Copy>(
            y: i64,
            h: i64,
            fh: i64,
            (x, w, x0, x1): (i64, i64, i64, i64),
            n: usize,
            outside: T,
            read: impl Fn(i32, i32, i32) -> Vec<T>,
        ) -> Vec<T> {
            let mut out = Vec::with_capacity(n);
            for yy in y..y + h {
                if yy < 0 || yy >= fh || x0 >= x1 {
                    out.extend(std::iter::repeat_n(outside, w.max(0) as usize));
                    continue;
                }
                out.extend(std::iter::repeat_n(outside, (x0 - x) as usize));
                out.extend(read(x0 as i32, yy as i32, (x1 - x0) as i32));
                out.extend(std::iter::repeat_n(outside, (x + w - x1) as usize));
            }
            out
        }
        let cols = (x, w, x0, x1);
        if depth {
            if fb.depth_bits == 0 {
                return Err(GL_INVALID_OPERATION);
            }
            let max = fb.depth_max() as f64;
            let mut z = rows(y, h, fh, cols, n, 0.0f32, |xx, yy, len| {
                let d = fb.read_depth(xx, yy, len, 1);
                d.iter().map(|&v| (v as f64 / max) as f32).collect()
            });
            self.state.transfer.apply_depth(&mut z);
            if fb.stencil_bits == 0 {
                return Ok(texture::CopyData::Depth(z));
            }
            // With a stencil buffer, its indices come too (for DEPTH_STENCIL textures).
            let tr = &self.state.transfer;
            let st = rows(y, h, fh, cols, n, 0i64, |xx, yy, len| {
                fb.read_stencil(xx, yy, len, 1)
                    .iter()
                    .map(|&v| v as i64)
                    .collect()
            });
            let st = st.into_iter().map(|v| tr.stencil(v) as u8).collect();
            return Ok(texture::CopyData::DepthStencil(z, st));
        }
        let mut px = rows(y, h, fh, cols, n, [0.0f32; 4], |xx, yy, len| {
            let c = fb.read_color(xx, yy, len, 1);
            c.iter().map(|p| p.map(|c| c as f32 / 255.0)).collect()
        });
        self.state.transfer.apply_rgba(&mut px);
        Ok(texture::CopyData::Rgba(px))
    }

    /// What every glCopyTex* command starts with: the bind target (a proxy or a target of
    /// another dimension is INVALID_ENUM), the height (1 for 1D), and the source pixels,
    /// colour and depth, read before the texture object is locked (reading flushes the
    /// rasterizer). None when the command may not go ahead (the error is recorded).
    #[allow(clippy::type_complexity)]
    fn copy_source(
        &mut self,
        dims: u8,
        target: GLenum,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) -> Option<(
        GLenum,
        i32,
        impl FnOnce(bool) -> Result<texture::CopyData, GLenum> + use<>,
    )> {
        let Some(bind) =
            image_bind_target(target, dims).filter(|_| !texture::is_proxy_target(target))
        else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        if !self.outside_begin() {
            return None;
        }
        let height = if dims == 1 { 1 } else { height };
        // A rectangle larger than any image of the target (borders included) fails the
        // size checks, which come after this read: read nothing for it rather than
        // gigabytes.
        let limit = max_size(bind).saturating_add(2);
        let (w, h) = if width > limit || height > limit {
            (0, 0)
        } else {
            (width.max(0), height.max(0))
        };
        let color = self.read_for_copy(x, y, w, h, false);
        let depth = (self.fb.depth_bits > 0).then(|| self.read_for_copy(x, y, w, h, true));
        let source = move |want_depth: bool| {
            if want_depth {
                depth.unwrap_or(Err(GL_INVALID_OPERATION))
            } else {
                color
            }
        };
        Some((bind, height, source))
    }

    /// glCopyTexImage1D/2D.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        internalformat: i32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        border: i32,
    ) {
        let Some((bind, height, source)) = self.copy_source(dims, target, x, y, width, height)
        else {
            return;
        };
        let max = max_size(bind);
        let r = self
            .with_bound(bind, |obj| {
                texture::copy_tex_image(
                    obj,
                    target,
                    level,
                    internalformat,
                    width,
                    height,
                    border,
                    max,
                    source,
                )
            })
            .unwrap_or(Err(GL_INVALID_OPERATION));
        self.check(r);
    }

    /// glCopyTexSubImage1D/2D/3D.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        offset: [i32; 3],
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        let Some((bind, height, source)) = self.copy_source(dims, target, x, y, width, height)
        else {
            return;
        };
        let max = max_size(bind);
        let r = self
            .with_bound(bind, |obj| {
                texture::copy_tex_sub_image(
                    obj, target, level, offset[0], offset[1], offset[2], width, height, max, source,
                )
            })
            .unwrap_or(Err(GL_INVALID_OPERATION));
        self.check(r);
    }

    /// glGetTexImage: `dst` gives the caller's memory once the byte count is known;
    /// with a pixel pack buffer bound the image goes there instead, at offset `pixels`.
    pub fn get_tex_image<'a>(
        &mut self,
        target: GLenum,
        level: i32,
        format: GLenum,
        type_: GLenum,
        pixels: usize,
        dst: impl FnOnce(usize) -> Option<&'a mut [u8]>,
    ) {
        let Some(bind) = texture::target_dims(target)
            .filter(|_| !texture::is_proxy_target(target))
            .map(|_| bind_target_of(target))
        else {
            return self.error(GL_INVALID_ENUM);
        };
        if !self.outside_begin_for(Dirty::NONE) {
            return;
        }
        // Pixels drawn into an attached texture reach it first.
        self.write_back_framebuffer();
        let Some(obj) = self.bound_texture(self.state.texture.active_unit, bind) else {
            return;
        };
        let dims = texture::target_dims(target).unwrap_or(2);
        let pack = store_for(dims, self.state.pack);
        let size = obj
            .image(texture::face_index(target), level.max(0))
            .map_or([0, 0, 0], |i| [i.width, i.height, i.depth]);
        let n =
            crate::pixel::image_bytes(size[0], size[1], size[2], format, type_, &pack).unwrap_or(0);
        let datum = crate::pixel::bytes_per_element(type_).unwrap_or(1);
        if n > 0 && self.pixel_pack_bound() {
            let mut r = Ok(());
            let limit = max_size(bind);
            let packed = self.pack_buffer(pixels, n, datum, |_, buf| {
                r = texture::get_tex_image(&obj, target, level, format, type_, buf, &pack, limit)
            });
            return self.check(packed.and(r));
        }
        // A NULL pointer still has its arguments validated: pack into scratch memory.
        let mut scratch = Vec::new();
        let buf = match if n > 0 { dst(n) } else { None } {
            Some(b) => b,
            None => {
                scratch.resize(n, 0u8);
                &mut scratch[..]
            }
        };
        let r = texture::get_tex_image(
            &obj,
            target,
            level,
            format,
            type_,
            buf,
            &pack,
            max_size(bind),
        );
        self.check(r);
    }

    /// glTexGen{ifd}[v] (spec 2.11.4) for the active unit, given the parameter's values
    /// (a scalar form's value comes padded with zeros, as Mesa takes it).
    pub fn tex_gen(&mut self, coord: GLenum, pname: GLenum, values: &[f32]) {
        // Inside Begin/End INVALID_OPERATION wins over a bad enum, as in Mesa.
        if !self.outside_begin_for(Dirty::TEXGEN) {
            return;
        }
        let Some(i) = (GL_S..=GL_Q)
            .contains(&coord)
            .then(|| (coord - GL_S) as usize)
        else {
            return self.error(GL_INVALID_ENUM);
        };
        let Some(&first) = values.first() else {
            return self.error(GL_INVALID_VALUE);
        };
        match pname {
            GL_TEXTURE_GEN_MODE => {
                let mode = first as GLenum;
                let ok = match mode {
                    GL_OBJECT_LINEAR | GL_EYE_LINEAR => true,
                    GL_SPHERE_MAP => i < 2,
                    GL_REFLECTION_MAP | GL_NORMAL_MAP => i < 3,
                    _ => false,
                };
                if !ok || first != mode as f32 {
                    return self.error(GL_INVALID_ENUM);
                }
                let u = self.state.texture.active_unit;
                self.state.texture.units[u].tex_gen[i].mode = mode;
            }
            GL_OBJECT_PLANE | GL_EYE_PLANE if values.len() >= 4 => {
                let p = glam::Vec4::new(values[0], values[1], values[2], values[3]);
                let u = self.state.texture.active_unit;
                if pname == GL_OBJECT_PLANE {
                    self.state.texture.units[u].tex_gen[i].object_plane = p.to_array();
                } else {
                    // Eye planes are kept as p·M⁻¹ with the modelview of this moment.
                    let inv = self.state.modelview().inverse();
                    let eye = inv.transpose() * p;
                    self.state.texture.units[u].tex_gen[i].eye_plane = eye.to_array();
                }
            }
            _ => self.error(GL_INVALID_ENUM),
        }
    }

    pub fn get_tex_gen(&mut self, coord: GLenum, pname: GLenum) -> Option<Vec<f64>> {
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let u = &self.state.texture.units[self.state.texture.active_unit];
        let Some(g) = (GL_S..=GL_Q)
            .contains(&coord)
            .then(|| &u.tex_gen[(coord - GL_S) as usize])
        else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        let v = match pname {
            GL_TEXTURE_GEN_MODE => vec![g.mode as f64],
            GL_OBJECT_PLANE => g.object_plane.map(|v| v as f64).to_vec(),
            GL_EYE_PLANE => g.eye_plane.map(|v| v as f64).to_vec(),
            _ => {
                self.error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(v)
    }

    /// glActiveTexture (spec 3.8.15 / 2.7).
    pub fn active_texture(&mut self, texture: GLenum) {
        let unit = texture.wrapping_sub(GL_TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::NONE) {
            self.state.texture.active_unit = unit;
        }
    }

    /// glMultiTexCoord: allowed between glBegin and glEnd.
    pub fn multi_tex_coord(&mut self, target: GLenum, v: [f32; 4]) {
        let unit = target.wrapping_sub(GL_TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return self.error(GL_INVALID_ENUM);
        }
        self.state.current.tex_coord[unit] = v;
    }

    pub fn tex_parameter(
        &mut self,
        target: GLenum,
        pname: GLenum,
        values: &[f32],
        ints: Option<&[i32]>,
    ) {
        if bind_index(target).is_none() {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin() {
            return;
        }
        let r = self
            .with_bound(target, |obj| match ints {
                Some(i) => texture::tex_parameter_i(obj, pname, i),
                None => texture::tex_parameter(obj, pname, values),
            })
            .unwrap_or(Err(GL_INVALID_OPERATION));
        self.check(r);
    }

    pub fn get_tex_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<Vec<f32>> {
        if bind_index(target).is_none() {
            self.error(GL_INVALID_ENUM);
            return None;
        }
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let obj = self.bound_texture(self.state.texture.active_unit, target)?;
        match texture::get_tex_parameter(&obj, pname) {
            Ok(v) => Some(v),
            Err(e) => {
                self.error(e);
                None
            }
        }
    }

    pub fn get_tex_level_parameter(
        &mut self,
        target: GLenum,
        level: i32,
        pname: GLenum,
    ) -> Option<Vec<f32>> {
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let obj = match target {
            GL_PROXY_TEXTURE_1D => Some(self.proxy_textures[0].clone()),
            GL_PROXY_TEXTURE_2D => Some(self.proxy_textures[1].clone()),
            GL_PROXY_TEXTURE_3D => Some(self.proxy_textures[2].clone()),
            GL_PROXY_TEXTURE_CUBE_MAP => Some(self.proxy_textures[3].clone()),
            GL_PROXY_TEXTURE_RECTANGLE_ARB => Some(self.proxy_textures[4].clone()),
            t if texture::target_dims(t).is_some() => {
                self.bound_texture(self.state.texture.active_unit, bind_target_of(t))
            }
            _ => None,
        };
        let Some(obj) = obj else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        let max = max_size(bind_target_of(target));
        match texture::get_tex_level_parameter(&obj, target, level, pname, max) {
            Ok(v) => Some(vec![v as f32]),
            Err(e) => {
                self.error(e);
                None
            }
        }
    }

    /// glTexEnv{if}[v] (spec 3.8.13): GL_TEXTURE_ENV's mode, colour and combine
    /// settings, GL_TEXTURE_FILTER_CONTROL's LOD bias, and GL_POINT_SPRITE_ARB's
    /// coordinate replacement of the active unit (ARB_point_sprite).
    pub fn tex_env(&mut self, target: GLenum, pname: GLenum, values: &[f32]) {
        if let Err(e) = texture::validate_tex_env(target, pname, values) {
            return self.error(e);
        }
        let e = values[0] as GLenum;
        // TEXTUREn names a unit of the crossbar: only units that exist.
        if (GL_TEXTURE0..=GL_TEXTURE31).contains(&e)
            && (e - GL_TEXTURE0) as usize >= MAX_TEXTURE_UNITS
            && matches!(
                pname,
                GL_SOURCE0_RGB
                    | GL_SOURCE1_RGB
                    | GL_SOURCE2_RGB
                    | GL_SOURCE0_ALPHA
                    | GL_SOURCE1_ALPHA
                    | GL_SOURCE2_ALPHA
            )
        {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin_for(Dirty::TEXTURE) {
            return;
        }
        let unit = self.state.texture.active_unit;
        if target == GL_POINT_SPRITE_ARB {
            self.state.points.coord_replace[unit] = values[0].trunc() == 1.0;
            return;
        }
        let u = &mut self.state.texture.units[unit];
        let c = &mut u.combine;
        match pname {
            GL_TEXTURE_ENV_MODE => u.env_mode = e,
            GL_TEXTURE_ENV_COLOR => {
                u.env_color =
                    [values[0], values[1], values[2], values[3]].map(|v| v.clamp(0.0, 1.0))
            }
            GL_TEXTURE_LOD_BIAS => u.lod_bias = values[0],
            GL_COMBINE_RGB => c.rgb = e,
            GL_COMBINE_ALPHA => c.alpha = e,
            GL_SOURCE0_RGB | GL_SOURCE1_RGB | GL_SOURCE2_RGB => {
                c.source_rgb[(pname - GL_SOURCE0_RGB) as usize] = e
            }
            GL_SOURCE0_ALPHA | GL_SOURCE1_ALPHA | GL_SOURCE2_ALPHA => {
                c.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize] = e
            }
            GL_OPERAND0_RGB | GL_OPERAND1_RGB | GL_OPERAND2_RGB => {
                c.operand_rgb[(pname - GL_OPERAND0_RGB) as usize] = e
            }
            GL_OPERAND0_ALPHA | GL_OPERAND1_ALPHA | GL_OPERAND2_ALPHA => {
                c.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize] = e
            }
            GL_RGB_SCALE => c.rgb_scale = values[0],
            _ => c.alpha_scale = values[0],
        }
    }

    pub fn get_tex_env(&mut self, target: GLenum, pname: GLenum) -> Option<Vec<f32>> {
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let u = &self.state.texture.units[self.state.texture.active_unit];
        let c = &u.combine;
        let e = |v: GLenum| Some(vec![v as f32]);
        let v = match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => e(u.env_mode),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => Some(u.env_color.to_vec()),
            (GL_TEXTURE_ENV, GL_COMBINE_RGB) => e(c.rgb),
            (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => e(c.alpha),
            (GL_TEXTURE_ENV, GL_SOURCE0_RGB..=GL_SOURCE2_RGB) => {
                e(c.source_rgb[(pname - GL_SOURCE0_RGB) as usize])
            }
            (GL_TEXTURE_ENV, GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA) => {
                e(c.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize])
            }
            (GL_TEXTURE_ENV, GL_OPERAND0_RGB..=GL_OPERAND2_RGB) => {
                e(c.operand_rgb[(pname - GL_OPERAND0_RGB) as usize])
            }
            (GL_TEXTURE_ENV, GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA) => {
                e(c.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize])
            }
            (GL_TEXTURE_ENV, GL_RGB_SCALE) => Some(vec![c.rgb_scale]),
            (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => Some(vec![c.alpha_scale]),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => Some(vec![u.lod_bias]),
            (GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB) => {
                let on = self.state.points.coord_replace[self.state.texture.active_unit];
                Some(vec![if on { 1.0 } else { 0.0 }])
            }
            _ => None,
        };
        if v.is_none() {
            self.error(GL_INVALID_ENUM);
        }
        v
    }

    /// glAreTexturesResident: a software GL keeps every texture in the memory it
    /// samples from, so each existing texture is resident (spec 3.8.12).
    pub fn are_textures_resident(&mut self, names: &[u32]) -> Option<Vec<bool>> {
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let shared = self.shared();
        if names
            .iter()
            .any(|n| *n == 0 || !shared.textures.objects.contains_key(n))
        {
            drop(shared);
            self.error(GL_INVALID_VALUE);
            return None;
        }
        Some(vec![true; names.len()])
    }

    pub fn prioritize_textures(&mut self, names: &[u32], priorities: &[f32]) {
        if !self.outside_begin_for(Dirty::NONE) {
            return;
        }
        let mut shared = self.shared();
        for (n, p) in names.iter().zip(priorities) {
            if let Some(obj) = shared.textures.objects.get_mut(n) {
                Arc::make_mut(obj).params.priority = p.clamp(0.0, 1.0);
            }
        }
    }
}
