//! Texture commands (spec 3.8): objects and binding, images, parameters and the
//! texture environment. The texture room (`crate::texture`) validates and stores the
//! images and parameters; this layer finds the object a command names.

use std::sync::Arc;

use crate::context::Context;
use crate::gl::*;
use crate::state::{MAX_TEXTURE_SIZE, MAX_TEXTURE_UNITS};
use crate::texture::{self, TextureObject};

/// Targets texture objects bind to, in the order of `Context::default_textures`.
pub const BIND_TARGETS: [GLenum; 4] = [
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
];

/// Which bind target an image target of a command enabled in this build belongs to.
fn image_bind_target(target: GLenum, dims: u8) -> Option<GLenum> {
    match (target, dims) {
        (GL_TEXTURE_1D | GL_PROXY_TEXTURE_1D, 1) => Some(GL_TEXTURE_1D),
        (GL_TEXTURE_2D | GL_PROXY_TEXTURE_2D, 2) => Some(GL_TEXTURE_2D),
        _ => None,
    }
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
            _ => u.binding_cube,
        }
    }

    fn set_binding(&mut self, unit: usize, target: GLenum, name: u32) {
        let u = &mut self.state.texture.units[unit];
        match target {
            GL_TEXTURE_1D => u.binding_1d = name,
            GL_TEXTURE_2D => u.binding_2d = name,
            GL_TEXTURE_3D => u.binding_3d = name,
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
        if name == 0 {
            if let Some(i) = bind_index(target) {
                Arc::make_mut(&mut self.default_textures[i]).params = params;
            }
            return;
        }
        if let Some(obj) = self.shared().textures.objects.get_mut(&name) {
            Arc::make_mut(obj).params = params;
        }
    }

    /// Run `f` on the object bound to `target` of the active unit, copying it first if a
    /// draw still holds the old version (copy-on-write through `Arc::make_mut`).
    fn with_bound<R>(
        &mut self,
        target: GLenum,
        f: impl FnOnce(&mut TextureObject) -> R,
    ) -> Option<R> {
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
        if !self.outside_begin() {
            return None;
        }
        let mut shared = self.shared();
        let t = &mut shared.textures;
        let mut names = Vec::with_capacity(n as usize);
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
        if !self.outside_begin() {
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
        if !self.outside_begin() {
            return;
        }
        for &name in names.iter().filter(|&&n| n != 0) {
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
            }
        }
    }

    pub fn is_texture(&mut self, name: u32) -> bool {
        if !self.outside_begin() {
            return false;
        }
        name != 0 && self.shared().textures.objects.contains_key(&name)
    }

    /// glTexImage1D/2D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        internalformat: i32,
        width: i32,
        height: i32,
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
        let unpack = self.state.unpack;
        let transfer = self.state.transfer.clone();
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
                1,
                border,
                format,
                type_,
                pixels,
                &unpack,
                &transfer,
                MAX_TEXTURE_SIZE,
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
                    1,
                    border,
                    format,
                    type_,
                    pixels,
                    &unpack,
                    &transfer,
                    MAX_TEXTURE_SIZE,
                )
            })
            .unwrap_or(Err(GL_INVALID_OPERATION))
        };
        self.check(r);
    }

    /// glTexSubImage1D/2D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image(
        &mut self,
        dims: u8,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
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
        let unpack = self.state.unpack;
        let transfer = self.state.transfer.clone();
        let r = self
            .with_bound(bind, |obj| {
                texture::tex_sub_image_transfer(
                    obj,
                    target,
                    level,
                    xoffset,
                    yoffset,
                    0,
                    width,
                    height,
                    1,
                    format,
                    type_,
                    pixels,
                    &unpack,
                    &transfer,
                    MAX_TEXTURE_SIZE,
                )
            })
            .unwrap_or(Err(GL_INVALID_OPERATION));
        self.check(r);
    }

    /// Bytes a client image of this shape spans under the unpack modes; None for a bad
    /// format, type or size (the command that uses the image records that error).
    pub fn unpack_bytes(
        &self,
        width: i32,
        height: i32,
        format: GLenum,
        type_: GLenum,
    ) -> Option<usize> {
        crate::pixel::image_bytes(
            width.max(0),
            height.max(0),
            1,
            format,
            type_,
            &self.state.unpack.for_2d(),
        )
        .ok()
    }

    pub fn tex_parameter(
        &mut self,
        target: GLenum,
        pname: GLenum,
        values: &[f32],
        ints: Option<&[i32]>,
    ) {
        if bind_index(target).is_none() || matches!(target, GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP) {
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
        if bind_index(target).is_none() || matches!(target, GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP) {
            self.error(GL_INVALID_ENUM);
            return None;
        }
        if !self.outside_begin() {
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
        if !self.outside_begin() {
            return None;
        }
        let obj = match target {
            GL_TEXTURE_1D | GL_TEXTURE_2D => {
                self.bound_texture(self.state.texture.active_unit, target)
            }
            GL_PROXY_TEXTURE_1D => Some(self.proxy_textures[0].clone()),
            GL_PROXY_TEXTURE_2D => Some(self.proxy_textures[1].clone()),
            _ => None,
        };
        let Some(obj) = obj else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        match texture::get_tex_level_parameter(&obj, target, level, pname, MAX_TEXTURE_SIZE) {
            Ok(v) => Some(vec![v as f32]),
            Err(e) => {
                self.error(e);
                None
            }
        }
    }

    /// glTexEnv{if}[v] for GL_TEXTURE_ENV (COMBINE is not offered yet: INVALID_ENUM).
    pub fn tex_env(&mut self, target: GLenum, pname: GLenum, values: &[f32]) {
        let combine =
            values.first().is_some_and(|&v| v == GL_COMBINE as f32) && pname == GL_TEXTURE_ENV_MODE;
        let supported = matches!(
            pname,
            GL_TEXTURE_ENV_MODE | GL_TEXTURE_ENV_COLOR | GL_TEXTURE_LOD_BIAS
        );
        if let Err(e) = texture::validate_tex_env(target, pname, values) {
            return self.error(e);
        }
        if combine || !supported {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin() {
            return;
        }
        let u = &mut self.state.texture.units[self.state.texture.active_unit];
        match pname {
            GL_TEXTURE_ENV_MODE => u.env_mode = values[0] as GLenum,
            GL_TEXTURE_ENV_COLOR => {
                u.env_color =
                    [values[0], values[1], values[2], values[3]].map(|v| v.clamp(0.0, 1.0))
            }
            _ => u.lod_bias = values[0],
        }
    }

    pub fn get_tex_env(&mut self, target: GLenum, pname: GLenum) -> Option<Vec<f32>> {
        if !self.outside_begin() {
            return None;
        }
        let u = &self.state.texture.units[self.state.texture.active_unit];
        let v = match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => vec![u.env_mode as f32],
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => u.env_color.to_vec(),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => vec![u.lod_bias],
            _ => {
                self.error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(v)
    }

    /// glAreTexturesResident: a software GL keeps every texture in the memory it
    /// samples from, so each existing texture is resident (spec 3.8.12).
    pub fn are_textures_resident(&mut self, names: &[u32]) -> Option<Vec<bool>> {
        if !self.outside_begin() {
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
        if !self.outside_begin() {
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
