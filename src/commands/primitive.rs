//! Point, line and polygon rasterization commands (spec 3.3–3.5) and the edge flag
//! (2.6.2): glPointSize, glPointParameter, glLineWidth, glLineStipple, glPolygonMode,
//! glPolygonOffset, glPolygonStipple, glGetPolygonStipple, glEdgeFlag, their queries
//! and their capabilities.

use crate::commands::get::Val;
use crate::context::Context;
use crate::gl::*;
use crate::pixel::PixelStore;
use crate::state::State;
use crate::state::dirty::Dirty;
use crate::state::polygon::{MAX_LINE_WIDTH, MAX_POINT_SIZE, SIZE_GRANULARITY};

/// The flag behind a capability of this room, or None when `cap` is not one.
pub(crate) fn cap_flag(s: &mut State, cap: GLenum) -> Option<&mut bool> {
    Some(match cap {
        GL_POINT_SMOOTH => &mut s.points.smooth,
        GL_POINT_SPRITE_ARB => &mut s.points.sprite,
        GL_LINE_SMOOTH => &mut s.lines.smooth,
        GL_LINE_STIPPLE => &mut s.lines.stipple,
        GL_POLYGON_SMOOTH => &mut s.polygon.smooth,
        GL_POLYGON_STIPPLE => &mut s.polygon.stipple,
        GL_POLYGON_OFFSET_POINT => &mut s.polygon.offset_point,
        GL_POLYGON_OFFSET_LINE => &mut s.polygon.offset_line,
        GL_POLYGON_OFFSET_FILL => &mut s.polygon.offset_fill,
        _ => return None,
    })
}

/// The value of a capability of this room, or None when `cap` is not one.
pub(crate) fn cap_value(s: &State, cap: GLenum) -> Option<bool> {
    Some(match cap {
        GL_POINT_SMOOTH => s.points.smooth,
        GL_POINT_SPRITE_ARB => s.points.sprite,
        GL_LINE_SMOOTH => s.lines.smooth,
        GL_LINE_STIPPLE => s.lines.stipple,
        GL_POLYGON_SMOOTH => s.polygon.smooth,
        GL_POLYGON_STIPPLE => s.polygon.stipple,
        GL_POLYGON_OFFSET_POINT => s.polygon.offset_point,
        GL_POLYGON_OFFSET_LINE => s.polygon.offset_line,
        GL_POLYGON_OFFSET_FILL => s.polygon.offset_fill,
        _ => return None,
    })
}

/// The 32×32 stipple as one bit per pixel, row 0 first, for the pixel (un)packers.
fn stipple_bits(rows: &[u32; 32]) -> Vec<u32> {
    rows.iter()
        .flat_map(|r| (0..32).map(move |x| (r >> (31 - x)) & 1))
        .collect()
}

impl Context {
    pub fn point_size(&mut self, size: f32) {
        if size.is_nan() || size <= 0.0 {
            return self.error(GL_INVALID_VALUE);
        }
        if self.outside_begin_for(Dirty::POINT) {
            self.state.points.size = size;
        }
    }

    /// glPointParameter{if}{,v}: `v` holds what the caller passed (one value for the
    /// scalar forms, three for a vector of POINT_DISTANCE_ATTENUATION).
    pub fn point_parameter(&mut self, pname: GLenum, v: &[f32]) {
        let first = v.first().copied().unwrap_or(0.0);
        match pname {
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE => {
                if first < 0.0 || first.is_nan() {
                    return self.error(GL_INVALID_VALUE);
                }
            }
            // The scalar commands cannot carry the three coefficients.
            GL_POINT_DISTANCE_ATTENUATION if v.len() == 3 => {}
            _ => return self.error(GL_INVALID_ENUM),
        }
        if !self.outside_begin_for(Dirty::POINT) {
            return;
        }
        let p = &mut self.state.points;
        match pname {
            GL_POINT_SIZE_MIN => p.size_min = first,
            GL_POINT_SIZE_MAX => p.size_max = first,
            GL_POINT_FADE_THRESHOLD_SIZE => p.fade_threshold = first,
            _ => p.attenuation = [v[0], v[1], v[2]],
        }
    }

    pub fn line_width(&mut self, width: f32) {
        if width.is_nan() || width <= 0.0 {
            return self.error(GL_INVALID_VALUE);
        }
        if self.outside_begin_for(Dirty::LINE) {
            self.state.lines.width = width;
        }
    }

    pub fn line_stipple(&mut self, factor: i32, pattern: u16) {
        if self.outside_begin_for(Dirty::LINE) {
            let l = &mut self.state.lines;
            l.stipple_repeat = factor.clamp(1, 256) as u32;
            l.stipple_pattern = pattern;
        }
    }

    pub fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        if !matches!(face, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK)
            || !matches!(mode, GL_POINT | GL_LINE | GL_FILL)
        {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::POLYGON) {
            let p = &mut self.state.polygon;
            if face != GL_BACK {
                p.mode_front = mode;
            }
            if face != GL_FRONT {
                p.mode_back = mode;
            }
        }
    }

    pub fn polygon_offset(&mut self, factor: f32, units: f32) {
        if self.outside_begin_for(Dirty::POLYGON) {
            self.state.polygon.offset_factor = factor;
            self.state.polygon.offset_units = units;
        }
    }

    /// glPolygonStipple: `data` is the client's 32×32 bitmap, read with `store` (the
    /// unpack modes when the command was issued), like glBitmap's (spec 3.5.2).
    pub fn polygon_stipple(&mut self, data: &[u8], store: &PixelStore) {
        if !self.outside_begin_for(Dirty::POLYGON) {
            return;
        }
        let bits = match crate::pixel::unpack_indices(
            32,
            32,
            1,
            GL_COLOR_INDEX,
            GL_BITMAP,
            data,
            &store.for_2d(),
        ) {
            Ok(b) => b,
            Err(e) => return self.error(e),
        };
        let mut rows = [0u32; 32];
        for (y, row) in rows.iter_mut().enumerate() {
            for x in 0..32 {
                if bits[y * 32 + x] & 1 != 0 {
                    *row |= 1 << (31 - x);
                }
            }
        }
        self.state.polygon_stipple.rows = rows;
    }

    /// Bytes the stipple spans in client memory under the pack modes.
    pub fn polygon_stipple_bytes(&self) -> Result<usize, GLenum> {
        crate::pixel::image_bytes(
            32,
            32,
            1,
            GL_COLOR_INDEX,
            GL_BITMAP,
            &self.state.pack.for_2d(),
        )
    }

    /// glGetPolygonStipple: pack the pattern into `dst` with the pack modes.
    pub fn get_polygon_stipple(&mut self, dst: &mut [u8]) {
        if self.begin.is_some() {
            return self.error(GL_INVALID_OPERATION);
        }
        let bits = stipple_bits(&self.state.polygon_stipple.rows);
        let store = self.state.pack;
        if let Err(e) = crate::pixel::pack_stencil(32, 32, GL_BITMAP, &bits, dst, &store) {
            self.error(e);
        }
    }

    /// glEdgeFlag: a current value, legal between glBegin and glEnd.
    pub fn edge_flag(&mut self, flag: bool) {
        self.state.current.edge_flag = flag;
    }

    /// The queries of tables 6.5 (edge flag), 6.8–6.10 and the implementation limits.
    pub(crate) fn get_primitive(&self, pname: GLenum) -> Option<Vec<Val>> {
        use Val::*;
        let s = &self.state;
        let (pt, ln, pg) = (&s.points, &s.lines, &s.polygon);
        let one = |v: Val| Some(vec![v]);
        let f = |v: f32| F(v as f64);
        match pname {
            GL_EDGE_FLAG => one(B(s.current.edge_flag)),
            GL_POINT_SIZE => one(f(pt.size)),
            GL_POINT_SMOOTH => one(B(pt.smooth)),
            GL_POINT_SPRITE_ARB => one(B(pt.sprite)),
            GL_POINT_SIZE_MIN => one(f(pt.size_min)),
            GL_POINT_SIZE_MAX => one(f(pt.size_max)),
            GL_POINT_FADE_THRESHOLD_SIZE => one(f(pt.fade_threshold)),
            GL_POINT_DISTANCE_ATTENUATION => Some(pt.attenuation.iter().map(|&v| f(v)).collect()),
            GL_POINT_SIZE_RANGE | GL_ALIASED_POINT_SIZE_RANGE => {
                Some(vec![f(1.0), f(MAX_POINT_SIZE)])
            }
            GL_POINT_SIZE_GRANULARITY => one(f(SIZE_GRANULARITY)),
            GL_LINE_WIDTH => one(f(ln.width)),
            GL_LINE_SMOOTH => one(B(ln.smooth)),
            GL_LINE_STIPPLE => one(B(ln.stipple)),
            GL_LINE_STIPPLE_PATTERN => one(I(ln.stipple_pattern as i64)),
            GL_LINE_STIPPLE_REPEAT => one(I(ln.stipple_repeat as i64)),
            GL_LINE_WIDTH_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => {
                Some(vec![f(1.0), f(MAX_LINE_WIDTH)])
            }
            GL_LINE_WIDTH_GRANULARITY => one(f(SIZE_GRANULARITY)),
            GL_POLYGON_MODE => Some(vec![E(pg.mode_front), E(pg.mode_back)]),
            GL_POLYGON_SMOOTH => one(B(pg.smooth)),
            GL_POLYGON_STIPPLE => one(B(pg.stipple)),
            GL_POLYGON_OFFSET_FACTOR => one(f(pg.offset_factor)),
            GL_POLYGON_OFFSET_UNITS => one(f(pg.offset_units)),
            GL_POLYGON_OFFSET_POINT => one(B(pg.offset_point)),
            GL_POLYGON_OFFSET_LINE => one(B(pg.offset_line)),
            GL_POLYGON_OFFSET_FILL => one(B(pg.offset_fill)),
            _ => None,
        }
    }
}
