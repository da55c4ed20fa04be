//! Occlusion queries (spec 4.1.6, 6.1.12): a query object counts the fragments that
//! pass the depth and stencil tests between BeginQuery and EndQuery. The counter is an
//! atomic the fragment stage increments from the rasterizer's tile threads; the
//! result is read after the rasterizer has drawn everything pending.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::context::Context;
use crate::gl::*;

/// GL_QUERY_COUNTER_BITS: the counter is 64 bits wide, as llvmpipe's.
pub const QUERY_COUNTER_BITS: i64 = 64;

/// A query object: its sample counter (the result once the draws it counted are done).
#[derive(Clone, Debug, Default)]
pub struct QueryObject {
    pub samples: Arc<AtomicU64>,
}

/// The query objects of a context (they are not shared, appendix D), the names
/// GenQueries handed out, and the active SAMPLES_PASSED query.
#[derive(Debug, Default)]
pub struct QueryState {
    objects: BTreeMap<u32, QueryObject>,
    reserved: BTreeSet<u32>,
    active: Option<(u32, QueryObject)>,
}

impl QueryState {
    /// The counter the fragment stage adds to while a query is active.
    pub fn active_counter(&self) -> Option<Arc<AtomicU64>> {
        self.active.as_ref().map(|(_, q)| q.samples.clone())
    }
}

impl Context {
    pub fn gen_queries(&mut self, n: i32) -> Option<Vec<u32>> {
        if n < 0 {
            self.error(GL_INVALID_VALUE);
            return None;
        }
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        let mut names = self.name_room(n)?;
        let q = &mut self.queries;
        let mut next: u32 = 1;
        while names.len() < n as usize {
            while q.objects.contains_key(&next) || q.reserved.contains(&next) {
                next = next.checked_add(1)?;
            }
            q.reserved.insert(next);
            names.push(next);
        }
        Some(names)
    }

    /// glDeleteQueries: unused names and zero are ignored. Deleting the active query
    /// ends it (its name becomes unused at once), as Mesa does.
    pub fn delete_queries(&mut self, n: i32, names: &[u32]) {
        if n < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if self.begin.is_some() {
            return self.error(GL_INVALID_OPERATION);
        }
        if let Some((active, _)) = self.queries.active
            && names.contains(&active)
        {
            self.queries.active = None;
            self.outside_begin();
        }
        for name in names {
            self.queries.objects.remove(name);
            self.queries.reserved.remove(name);
        }
    }

    /// glIsQuery: a name becomes a query object at its first BeginQuery.
    pub fn is_query(&mut self, name: u32) -> bool {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return false;
        }
        self.queries.objects.contains_key(&name)
    }

    pub fn begin_query(&mut self, target: GLenum, id: u32) {
        if target != GL_SAMPLES_PASSED {
            return self.error(GL_INVALID_ENUM);
        }
        if id == 0 || self.queries.active.is_some() {
            return self.error(GL_INVALID_OPERATION);
        }
        // Also marks the draw state stale: its fragments count from here on.
        if !self.outside_begin() {
            return;
        }
        self.queries.reserved.remove(&id);
        let q = QueryObject::default();
        self.queries.objects.insert(id, q.clone());
        self.queries.active = Some((id, q));
    }

    pub fn end_query(&mut self, target: GLenum) {
        if target != GL_SAMPLES_PASSED {
            return self.error(GL_INVALID_ENUM);
        }
        if self.queries.active.is_none() {
            return self.error(GL_INVALID_OPERATION);
        }
        if self.outside_begin() {
            self.queries.active = None;
        }
    }

    /// glGetQueryiv.
    pub fn get_query(&mut self, target: GLenum, pname: GLenum) -> Option<i64> {
        if target != GL_SAMPLES_PASSED {
            self.error(GL_INVALID_ENUM);
            return None;
        }
        let v = match pname {
            GL_CURRENT_QUERY => self.queries.active.as_ref().map_or(0, |(n, _)| *n as i64),
            GL_QUERY_COUNTER_BITS => QUERY_COUNTER_BITS,
            _ => {
                self.error(GL_INVALID_ENUM);
                return None;
            }
        };
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        Some(v)
    }

    /// glGetQueryObject{i,ui}v: QUERY_RESULT waits for the rasterizer; since softgl
    /// draws everything pending to answer, the result is then always available.
    pub fn get_query_object(&mut self, id: u32, pname: GLenum) -> Option<u64> {
        if !matches!(pname, GL_QUERY_RESULT | GL_QUERY_RESULT_AVAILABLE) {
            self.error(GL_INVALID_ENUM);
            return None;
        }
        let active = self.queries.active.as_ref().is_some_and(|(n, _)| *n == id);
        let Some(q) = self.queries.objects.get(&id).filter(|_| !active).cloned() else {
            self.error(GL_INVALID_OPERATION);
            return None;
        };
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        self.flush();
        Some(match pname {
            GL_QUERY_RESULT => q.samples.load(Ordering::Relaxed),
            _ => 1,
        })
    }
}
