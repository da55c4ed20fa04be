//! Sampler objects (ARB_sampler_objects): named sets of sampling state (wrap modes,
//! filters, LOD clamps and bias, border colour, depth comparison) that, bound to a texture
//! unit, replace the bound texture's own. The names live in the share group; the
//! bindings are per context and not part of any glPushAttrib group.

use std::collections::HashMap;
use std::sync::Arc;

use crate::context::Context;
use crate::gl::*;
use crate::state::MAX_TEXTURE_UNITS;
use crate::state::dirty::Dirty;
use crate::texture::{self, SAMPLER_PNAMES, TexParams};

/// One sampler object: a texture's parameters of which only the sampling state
/// ([`SAMPLER_PNAMES`]) is ever set or read, with table 6.23's initial values.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SamplerObject {
    pub params: TexParams,
    /// TEXTURE_BORDER_COLOR as SamplerParameterI{i,ui}v gave it ("stored unmodified",
    /// returned by GetSamplerParameterI{i,ui}v); the float forms set it to the
    /// rounded colour (the spec leaves a query of the other type undefined).
    pub border_int: [i32; 4],
}

/// The sampler objects of a share group.
#[derive(Default)]
pub struct SamplerNames {
    pub objects: HashMap<u32, Arc<SamplerObject>>,
    next: u32,
}

/// How SamplerParameter's values were given.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamKind {
    /// SamplerParameter{f,fv}.
    Float,
    /// SamplerParameter{i,iv}: the border colour maps by equation 2.2.
    Int,
    /// SamplerParameterI{i,ui}v: the border colour is stored as given.
    PureInt,
}

impl Context {
    /// glGenSamplers: `n` unused names, each a sampler object with the initial state at
    /// once (the spec lets a name acquire state on first use; creating it now makes
    /// IsSampler and the parameter commands accept it, as Mesa does).
    pub fn gen_samplers(&mut self, n: i32) -> Option<Vec<u32>> {
        if n < 0 {
            self.error(GL_INVALID_VALUE);
            return None;
        }
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let mut names = self.name_room(n)?;
        let mut shared = self.shared();
        let s = &mut shared.samplers;
        while names.len() < n as usize {
            s.next = s.next.wrapping_add(1).max(1);
            if let std::collections::hash_map::Entry::Vacant(e) = s.objects.entry(s.next) {
                e.insert(Arc::default());
                names.push(s.next);
            }
        }
        Some(names)
    }

    /// glDeleteSamplers: unused names and 0 are ignored; a deleted sampler bound to a
    /// unit of this context is unbound from it (as BindSampler(unit, 0)).
    pub fn delete_samplers(&mut self, n: i32, names: &[u32]) {
        if n < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin_for(Dirty::TEXTURE) {
            return;
        }
        for &name in names.iter().filter(|&&n| n != 0) {
            if self.shared().samplers.objects.remove(&name).is_some() {
                for b in self.sampler_bindings.iter_mut().filter(|b| **b == name) {
                    *b = 0;
                }
            }
        }
    }

    pub fn is_sampler(&mut self, name: u32) -> bool {
        if !self.outside_begin_for(Dirty::NONE) {
            return false;
        }
        name != 0 && self.shared().samplers.objects.contains_key(&name)
    }

    /// glBindSampler: INVALID_VALUE for a unit past MAX_TEXTURE_UNITS (this GL's
    /// MAX_COMBINED_TEXTURE_IMAGE_UNITS), INVALID_OPERATION for a name GenSamplers did
    /// not return (or since deleted).
    pub fn bind_sampler(&mut self, unit: u32, name: u32) {
        if unit as usize >= MAX_TEXTURE_UNITS {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin_for(Dirty::TEXTURE) {
            return;
        }
        if name != 0 && !self.shared().samplers.objects.contains_key(&name) {
            return self.error(GL_INVALID_OPERATION);
        }
        self.sampler_bindings[unit as usize] = name;
    }

    /// glSamplerParameter*: INVALID_OPERATION for a name that is not a sampler object,
    /// INVALID_ENUM for a pname outside the sampler state, and TexParameter's errors
    /// for the values. Changes every unit the sampler is bound to.
    pub fn sampler_parameter(
        &mut self,
        name: u32,
        pname: GLenum,
        floats: &[f32],
        ints: &[i32],
        kind: ParamKind,
    ) {
        if !self.outside_begin_for(Dirty::TEXTURE) {
            return;
        }
        let r = {
            let mut shared = self.shared();
            match shared.samplers.objects.get_mut(&name) {
                None => Err(GL_INVALID_OPERATION),
                Some(_) if !SAMPLER_PNAMES.contains(&pname) => Err(GL_INVALID_ENUM),
                Some(obj) => {
                    let mut s = (**obj).clone();
                    let r = set_sampler_param(&mut s, pname, floats, ints, kind);
                    if r.is_ok() {
                        *obj = Arc::new(s);
                    }
                    r
                }
            }
        };
        self.check(r);
    }

    /// glGetSamplerParameter{iv,fv} (floats; the entry point converts for iv) and, with
    /// `pure_int`, the border colour of GetSamplerParameterI{i,ui}v as stored.
    pub fn get_sampler_parameter(
        &mut self,
        name: u32,
        pname: GLenum,
        pure_int: bool,
    ) -> Option<Result<Vec<f32>, Vec<i32>>> {
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let r = {
            let shared = self.shared();
            match shared.samplers.objects.get(&name) {
                None => Err(GL_INVALID_OPERATION),
                Some(_) if !SAMPLER_PNAMES.contains(&pname) => Err(GL_INVALID_ENUM),
                Some(s) if pure_int && pname == GL_TEXTURE_BORDER_COLOR => {
                    Ok(Err(s.border_int.to_vec()))
                }
                Some(s) => texture::get_param(&s.params, pname).map(Ok),
            }
        };
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.error(e);
                None
            }
        }
    }

    /// The sampler object bound to `unit`, if any (one deleted by another context of
    /// the share group counts as unbound).
    pub fn bound_sampler(&self, unit: usize) -> Option<Arc<SamplerObject>> {
        let name = *self.sampler_bindings.get(unit)?;
        if name == 0 {
            return None;
        }
        self.shared().samplers.objects.get(&name).cloned()
    }
}

/// One SamplerParameter on `s` (pname already known to be sampler state).
fn set_sampler_param(
    s: &mut SamplerObject,
    pname: GLenum,
    floats: &[f32],
    ints: &[i32],
    kind: ParamKind,
) -> Result<(), GLenum> {
    if pname == GL_TEXTURE_BORDER_COLOR && kind == ParamKind::PureInt {
        let v: [i32; 4] = ints
            .get(..4)
            .and_then(|v| v.try_into().ok())
            .ok_or(GL_INVALID_VALUE)?;
        // No integer textures here: for sampling, the integers as colour values.
        let f = v.map(|c| c as f32);
        texture::set_param(&mut s.params, pname, &f)?;
        s.border_int = v;
        return Ok(());
    }
    match kind {
        ParamKind::Float => texture::set_param(&mut s.params, pname, floats)?,
        ParamKind::Int | ParamKind::PureInt => texture::set_param_i(&mut s.params, pname, ints)?,
    }
    if pname == GL_TEXTURE_BORDER_COLOR {
        s.border_int = s.params.border_color.map(|c| c.round() as i32);
    }
    Ok(())
}
