//! Quadrics (GLU 1.3 §6): spheres, cylinders, disks and partial disks as GL
//! primitives. The geometry is generated through [`Emit`], so tests record it without
//! a context; the exports in `super` send it to the GL.
//!
//! The primitives, vertex order, normals and texture coordinates follow SGI's libGLU
//! (Mesa's GLU 9.0) exactly, down to the float/double rounding of each step: angles
//! are rounded to f32 before their sine and cosine are taken in f64, caches hold f32,
//! radii interpolate in f32. Where libGLU reads a cache it never filled (flat normals
//! with the point or silhouette style) softgl uses the smooth normals instead.

// Loops index several parallel caches by the same slice/stack number, as libGLU does.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::PI;

use super::GLU_INVALID_VALUE;
use crate::gl::*;

pub const GLU_SMOOTH: GLenum = 100000;
pub const GLU_FLAT: GLenum = 100001;
pub const GLU_NONE: GLenum = 100002;
pub const GLU_POINT: GLenum = 100010;
pub const GLU_LINE: GLenum = 100011;
pub const GLU_FILL: GLenum = 100012;
pub const GLU_SILHOUETTE: GLenum = 100013;
pub const GLU_OUTSIDE: GLenum = 100020;
pub const GLU_INSIDE: GLenum = 100021;
pub const GLU_ERROR: GLenum = 100103;

/// libGLU's cache holds 240 entries: slices (and sphere stacks) are clamped to 239.
const MAX_SLICES: i32 = 239;

/// Receives the GL commands a quadric draws.
pub trait Emit {
    fn begin(&mut self, mode: GLenum);
    fn end(&mut self);
    fn vertex(&mut self, x: f32, y: f32, z: f32);
    fn normal(&mut self, x: f32, y: f32, z: f32);
    fn tex_coord(&mut self, s: f32, t: f32);
}

/// A quadric's state (gluNewQuadric's defaults: smooth normals, no texture
/// coordinates, outside orientation, fill style, no error callback).
#[derive(Clone, Copy, Debug)]
pub struct Quadric {
    pub normals: GLenum,
    pub texture: bool,
    pub orientation: GLenum,
    pub draw_style: GLenum,
    pub error_callback: Option<unsafe extern "C" fn(GLenum)>,
}

impl Default for Quadric {
    fn default() -> Self {
        Quadric {
            normals: GLU_SMOOTH,
            texture: false,
            orientation: GLU_OUTSIDE,
            draw_style: GLU_FILL,
            error_callback: None,
        }
    }
}

/// sin and cos of an angle first rounded to f32, as f32 (libGLU's `GLfloat angle`).
fn sc(angle: f64) -> (f32, f32) {
    let a = angle as f32 as f64;
    (a.sin() as f32, a.cos() as f32)
}

/// `k / n` in f32, as C's `(float) k / n`.
fn ratio(k: i32, n: i32) -> f32 {
    k as f32 / n as f32
}

impl Quadric {
    fn outside(&self) -> bool {
        self.orientation != GLU_INSIDE
    }

    /// `Err(code)` is reported through the error callback by the caller.
    pub fn cylinder(
        &self,
        e: &mut dyn Emit,
        base: f64,
        top: f64,
        height: f64,
        slices: i32,
        stacks: i32,
    ) -> Result<(), GLenum> {
        let slices = slices.min(MAX_SLICES);
        if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
            return Err(GLU_INVALID_VALUE);
        }
        let dr = (base - top) as f32;
        let length = (((dr * dr) as f64) + height * height).sqrt() as f32;
        if length == 0.0 {
            return Err(GLU_INVALID_VALUE);
        }
        let z_normal = dr / length;
        let xy = (height / length as f64) as f32;
        let sign = if self.outside() { 1.0 } else { -1.0 };
        let n = slices as usize;
        // Vertex directions, smooth (vertex) normals and flat (face) normals.
        let mut pos = vec![(0.0f32, 0.0f32); n + 1];
        let mut smooth = vec![(0.0f32, 0.0f32); n + 1];
        let mut flat = vec![(0.0f32, 0.0f32); n + 1];
        for i in 0..n {
            let a = (2.0 * PI * i as f64 / slices as f64) as f32 as f64;
            let k = sign * xy as f64;
            pos[i] = (a.sin() as f32, a.cos() as f32);
            smooth[i] = ((k * a.sin()) as f32, (k * a.cos()) as f32);
            let b = (2.0 * PI * (i as f64 - 0.5) / slices as f64) as f32 as f64;
            flat[i] = ((k * b.sin()) as f32, (k * b.cos()) as f32);
        }
        pos[n] = pos[0];
        smooth[n] = smooth[0];
        flat[n] = flat[0];
        let z_at = |j: i32| (j as f64 * height / stacks as f64) as f32;
        let r_at = |j: i32| (base - (dr * ratio(j, stacks)) as f64) as f32;
        let s_at = |i: usize| 1.0 - ratio(i as i32, slices);
        let ring_normal = |e: &mut dyn Emit, i: usize| match self.normals {
            GLU_FLAT => e.normal(flat[i].0, flat[i].1, z_normal),
            GLU_SMOOTH => e.normal(smooth[i].0, smooth[i].1, z_normal),
            _ => {}
        };
        let has_normals = matches!(self.normals, GLU_FLAT | GLU_SMOOTH);
        // One ring (a line strip around the axis at stack j).
        let ring = |e: &mut dyn Emit, j: i32| {
            let (z, r) = (z_at(j), r_at(j));
            e.begin(GL_LINE_STRIP);
            for i in 0..=n {
                ring_normal(e, i);
                if self.texture {
                    e.tex_coord(s_at(i), ratio(j, stacks));
                }
                e.vertex(r * pos[i].0, r * pos[i].1, z);
            }
            e.end();
        };
        match self.draw_style {
            GLU_FILL => {
                for j in 0..stacks {
                    let (z0, z1) = (z_at(j), z_at(j + 1));
                    let (r0, r1) = (r_at(j), r_at(j + 1));
                    e.begin(GL_QUAD_STRIP);
                    for i in 0..=n {
                        ring_normal(e, i);
                        let low = (ratio(j, stacks), r0, z0);
                        let high = (ratio(j + 1, stacks), r1, z1);
                        let order = if self.outside() {
                            [low, high]
                        } else {
                            [high, low]
                        };
                        for (t, r, z) in order {
                            if self.texture {
                                e.tex_coord(s_at(i), t);
                            }
                            e.vertex(r * pos[i].0, r * pos[i].1, z);
                        }
                    }
                    e.end();
                }
            }
            GLU_POINT => {
                e.begin(GL_POINTS);
                for i in 0..n {
                    if has_normals {
                        e.normal(smooth[i].0, smooth[i].1, z_normal);
                    }
                    for j in 0..=stacks {
                        let (z, r) = (z_at(j), r_at(j));
                        if self.texture {
                            e.tex_coord(s_at(i), ratio(j, stacks));
                        }
                        e.vertex(r * pos[i].0, r * pos[i].1, z);
                    }
                }
                e.end();
            }
            GLU_LINE | GLU_SILHOUETTE => {
                if self.draw_style == GLU_LINE {
                    for j in 1..stacks {
                        ring(e, j);
                    }
                }
                ring(e, 0);
                ring(e, stacks);
                for i in 0..n {
                    if has_normals {
                        e.normal(smooth[i].0, smooth[i].1, 0.0);
                    }
                    e.begin(GL_LINE_STRIP);
                    for j in 0..=stacks {
                        let (z, r) = (z_at(j), r_at(j));
                        if self.texture {
                            e.tex_coord(s_at(i), ratio(j, stacks));
                        }
                        e.vertex(r * pos[i].0, r * pos[i].1, z);
                    }
                    e.end();
                }
            }
            _ => {}
        }
        Ok(())
    }

    pub fn disk(
        &self,
        e: &mut dyn Emit,
        inner: f64,
        outer: f64,
        slices: i32,
        loops: i32,
    ) -> Result<(), GLenum> {
        self.partial_disk(e, inner, outer, slices, loops, 0.0, 360.0)
    }

    #[allow(clippy::too_many_arguments)]
    pub fn partial_disk(
        &self,
        e: &mut dyn Emit,
        inner: f64,
        outer: f64,
        slices: i32,
        loops: i32,
        start: f64,
        sweep: f64,
    ) -> Result<(), GLenum> {
        let slices = slices.min(MAX_SLICES);
        if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
            return Err(GLU_INVALID_VALUE);
        }
        // libGLU draws the full disk for sweeps beyond ±360 (below −360 included); a NaN
        // sweep it keeps, so every vertex is NaN and nothing is drawn (the differential
        // fuzzer's edge traces).
        let (mut start, mut sweep) = (start, sweep);
        if sweep.abs() > 360.0 {
            sweep = 360.0;
        }
        if sweep < 0.0 {
            start += sweep;
            sweep = -sweep;
        }
        let full = sweep == 360.0;
        let spokes = if full { slices } else { slices + 1 } as usize;
        let dr = (outer - inner) as f32;
        let offset = (start / 180.0 * PI) as f32 as f64;
        let n = slices as usize;
        let mut dir: Vec<(f32, f32)> = (0..=n)
            .map(|i| sc(offset + PI * sweep / 180.0 * i as f64 / slices as f64))
            .collect();
        if full {
            dir[n] = dir[0];
        }
        let r_at = |j: i32| (outer - (dr * ratio(j, loops)) as f64) as f32;
        let tex_scale = |r: f32| (r as f64 / outer / 2.0) as f32;
        let put = |e: &mut dyn Emit, r: f32, i: usize| {
            let (s, c) = dir[i];
            if self.texture {
                let t = tex_scale(r);
                e.tex_coord(((t * s) as f64 + 0.5) as f32, ((t * c) as f64 + 0.5) as f32);
            }
            e.vertex(r * s, r * c, 0.0);
        };
        if matches!(self.normals, GLU_FLAT | GLU_SMOOTH) {
            let z = if self.outside() { 1.0 } else { -1.0 };
            e.normal(0.0, 0.0, z);
        }
        match self.draw_style {
            GLU_FILL => {
                let rings = if inner == 0.0 {
                    e.begin(GL_TRIANGLE_FAN);
                    if self.texture {
                        e.tex_coord(0.5, 0.5);
                    }
                    e.vertex(0.0, 0.0, 0.0);
                    let r = r_at(loops - 1);
                    if self.outside() {
                        for i in (0..=n).rev() {
                            put(e, r, i);
                        }
                    } else {
                        for i in 0..=n {
                            put(e, r, i);
                        }
                    }
                    e.end();
                    loops - 1
                } else {
                    loops
                };
                for j in 0..rings {
                    let (r0, r1) = (r_at(j), r_at(j + 1));
                    let pair = if self.outside() { [r0, r1] } else { [r1, r0] };
                    e.begin(GL_QUAD_STRIP);
                    for i in 0..=n {
                        put(e, pair[0], i);
                        put(e, pair[1], i);
                    }
                    e.end();
                }
            }
            GLU_POINT => {
                e.begin(GL_POINTS);
                for i in 0..spokes {
                    for j in 0..=loops {
                        put(e, r_at(j), i);
                    }
                }
                e.end();
            }
            GLU_LINE => {
                if inner == outer {
                    e.begin(GL_LINE_STRIP);
                    for &(s, c) in &dir {
                        if self.texture {
                            e.tex_coord(
                                ((s / 2.0) as f64 + 0.5) as f32,
                                ((c / 2.0) as f64 + 0.5) as f32,
                            );
                        }
                        e.vertex((inner * s as f64) as f32, (inner * c as f64) as f32, 0.0);
                    }
                    e.end();
                    return Ok(());
                }
                for j in 0..=loops {
                    let r = r_at(j);
                    e.begin(GL_LINE_STRIP);
                    for i in 0..=n {
                        put(e, r, i);
                    }
                    e.end();
                }
                for i in 0..spokes {
                    e.begin(GL_LINE_STRIP);
                    for j in 0..=loops {
                        put(e, r_at(j), i);
                    }
                    e.end();
                }
            }
            GLU_SILHOUETTE => {
                if sweep < 360.0 {
                    for i in [0, n] {
                        e.begin(GL_LINE_STRIP);
                        for j in 0..=loops {
                            put(e, r_at(j), i);
                        }
                        e.end();
                    }
                }
                for j in [0, loops] {
                    let r = r_at(j);
                    e.begin(GL_LINE_STRIP);
                    for i in 0..=n {
                        put(e, r, i);
                    }
                    e.end();
                    if inner == outer {
                        break;
                    }
                }
            }
            _ => {}
        }
        Ok(())
    }

    pub fn sphere(
        &self,
        e: &mut dyn Emit,
        radius: f64,
        slices: i32,
        stacks: i32,
    ) -> Result<(), GLenum> {
        let slices = slices.min(MAX_SLICES);
        let stacks = stacks.min(MAX_SLICES);
        if slices < 2 || stacks < 1 || radius < 0.0 {
            return Err(GLU_INVALID_VALUE);
        }
        let (n, m) = (slices as usize, stacks as usize);
        let sign = if self.outside() { 1.0f64 } else { -1.0 };
        // Around the axis (a): vertex directions and face-centre directions. libGLU
        // indexes the around cache by `stacks` once (the far pole's normal), so it is
        // long enough for either count.
        let len = n.max(m) + 1;
        let around = |k: usize| sc(2.0 * PI * k as f64 / slices as f64);
        let mut a1: Vec<(f32, f32)> = (0..len).map(around).collect();
        a1[n] = a1[0];
        let mut a3: Vec<(f32, f32)> = (0..=n)
            .map(|i| sc(2.0 * PI * (i as f64 - 0.5) / slices as f64))
            .collect();
        a3[n] = a3[0];
        let a2 = &a1;
        // Down the axis (b): radius-scaled positions, vertex normals, face normals.
        let mut b1 = Vec::with_capacity(m + 1);
        let mut b2 = Vec::with_capacity(m + 1);
        let mut b3 = Vec::with_capacity(m + 1);
        for j in 0..=m {
            let a = (PI * j as f64 / stacks as f64) as f32 as f64;
            b1.push(((radius * a.sin()) as f32, (radius * a.cos()) as f32));
            b2.push(((sign * a.sin()) as f32, (sign * a.cos()) as f32));
            let f = (PI * (j as f64 - 0.5) / stacks as f64) as f32 as f64;
            b3.push(((sign * f.sin()) as f32, (sign * f.cos()) as f32));
        }
        b1[0].0 = 0.0;
        b1[m].0 = 0.0;
        let smooth = self.normals == GLU_SMOOTH;
        let flat = self.normals == GLU_FLAT;
        let tex_s = |i: usize| 1.0 - ratio(i as i32, slices);
        let tex_t = |j: usize| 1.0 - ratio(j as i32, stacks);
        match self.draw_style {
            GLU_FILL => {
                let (first, last) = if self.texture {
                    (0, m)
                } else {
                    // The poles as triangle fans (no texture coordinates to respecify).
                    for (pole, ring, z) in [(0usize, 1usize, radius), (m, m - 1, -radius)] {
                        let (rs, rz) = b1[ring];
                        // The fan's face (flat) or ring (smooth) normal factors.
                        let (ns, nc) = if flat {
                            b3[if pole == 0 { 1 } else { m }]
                        } else {
                            b2[ring]
                        };
                        if smooth {
                            e.normal(a2[pole].0 * b2[pole].0, a2[pole].1 * b2[pole].0, b2[pole].1);
                        }
                        e.begin(GL_TRIANGLE_FAN);
                        e.vertex(0.0, 0.0, z as f32);
                        // Clockwise seen from the pole's outside when the fan runs
                        // from the last slice back.
                        let backwards = (pole == 0) == self.outside();
                        let order: Vec<usize> = if backwards {
                            (0..=n).rev().collect()
                        } else {
                            (0..=n).collect()
                        };
                        for i in order {
                            if smooth {
                                e.normal(a2[i].0 * ns, a2[i].1 * ns, nc);
                            } else if flat {
                                if !backwards {
                                    e.normal(a3[i].0 * ns, a3[i].1 * ns, nc);
                                } else if i != n {
                                    e.normal(a3[i + 1].0 * ns, a3[i + 1].1 * ns, nc);
                                }
                            }
                            e.vertex(rs * a1[i].0, rs * a1[i].1, rz);
                        }
                        e.end();
                    }
                    (1, m.saturating_sub(1))
                };
                for j in first..last {
                    let (s0, z0) = b1[j];
                    let (s1, z1) = b1[j + 1];
                    // Normal factors for the first and second vertex of each pair.
                    let (n_first, n_second) = if flat {
                        (None, b3[j + 1])
                    } else if self.outside() {
                        (Some(b2[j + 1]), b2[j])
                    } else {
                        (Some(b2[j]), b2[j + 1])
                    };
                    let high = (s1, z1, tex_t(j + 1));
                    let low = (s0, z0, tex_t(j));
                    let (v_first, v_second) = if self.outside() {
                        (high, low)
                    } else {
                        (low, high)
                    };
                    e.begin(GL_QUAD_STRIP);
                    for i in 0..=n {
                        for (k, (s, z, t)) in [(0, v_first), (1, v_second)] {
                            if smooth || (flat && k == 1) {
                                let (ns, nc) = if k == 0 {
                                    n_first.unwrap_or(n_second)
                                } else {
                                    n_second
                                };
                                let dir = if flat { a3[i] } else { a2[i] };
                                e.normal(dir.0 * ns, dir.1 * ns, nc);
                            }
                            if self.texture {
                                e.tex_coord(tex_s(i), t);
                            }
                            e.vertex(s * a1[i].0, s * a1[i].1, z);
                        }
                    }
                    e.end();
                }
            }
            GLU_POINT => {
                e.begin(GL_POINTS);
                for j in 0..=m {
                    let (s, z) = b1[j];
                    for i in 0..n {
                        if smooth || flat {
                            e.normal(a2[i].0 * b2[j].0, a2[i].1 * b2[j].0, b2[j].1);
                        }
                        if self.texture {
                            e.tex_coord(tex_s(i), tex_t(j));
                        }
                        e.vertex(s * a1[i].0, s * a1[i].1, z);
                    }
                }
                e.end();
            }
            GLU_LINE | GLU_SILHOUETTE => {
                for j in 1..m {
                    let (s, z) = b1[j];
                    e.begin(GL_LINE_STRIP);
                    for i in 0..=n {
                        if smooth || flat {
                            let dir = if flat { a3[i] } else { a2[i] };
                            e.normal(dir.0 * b2[j].0, dir.1 * b2[j].0, b2[j].1);
                        }
                        if self.texture {
                            e.tex_coord(tex_s(i), tex_t(j));
                        }
                        e.vertex(s * a1[i].0, s * a1[i].1, z);
                    }
                    e.end();
                }
                for i in 0..n {
                    e.begin(GL_LINE_STRIP);
                    for j in 0..=m {
                        if smooth || flat {
                            let b = if flat { b3[j] } else { b2[j] };
                            e.normal(a2[i].0 * b.0, a2[i].1 * b.0, b.1);
                        }
                        if self.texture {
                            e.tex_coord(tex_s(i), tex_t(j));
                        }
                        e.vertex(a1[i].0 * b1[j].0, a1[i].1 * b1[j].0, b1[j].1);
                    }
                    e.end();
                }
            }
            _ => {}
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Records the commands as the text `testdata/glu_quadric_log.c` prints.
    #[derive(Default)]
    struct Log(Vec<String>);

    impl Emit for Log {
        fn begin(&mut self, mode: GLenum) {
            self.0.push(format!("B {mode}"));
        }
        fn end(&mut self) {
            self.0.push("E".into());
        }
        fn vertex(&mut self, x: f32, y: f32, z: f32) {
            let (x, y, z) = (x.to_bits(), y.to_bits(), z.to_bits());
            self.0.push(format!("V {x:08x} {y:08x} {z:08x}"));
        }
        fn normal(&mut self, x: f32, y: f32, z: f32) {
            let (x, y, z) = (x.to_bits(), y.to_bits(), z.to_bits());
            self.0.push(format!("N {x:08x} {y:08x} {z:08x}"));
        }
        fn tex_coord(&mut self, s: f32, t: f32) {
            let (s, t) = (s.to_bits(), t.to_bits());
            self.0.push(format!("T {s:08x} {t:08x}"));
        }
    }

    fn fnv(lines: &[&String]) -> u64 {
        let mut h = 0xcbf29ce484222325u64;
        for l in lines {
            for b in l.bytes().chain(std::iter::once(b'\n')) {
                h ^= b as u64;
                h = h.wrapping_mul(0x100000001b3);
            }
        }
        h
    }

    const MESA: &str = include_str!("testdata/mesa_quadrics.txt");

    #[test]
    fn every_style_normal_orientation_and_texture_matches_mesa() {
        let styles = [GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT];
        let normals = [GLU_NONE, GLU_FLAT, GLU_SMOOTH];
        let orients = [GLU_OUTSIDE, GLU_INSIDE];
        let mut want = MESA.lines().filter(|l| !l.starts_with('#'));
        let mut checked = 0;
        for (s, &style) in styles.iter().enumerate() {
            for (n, &norm) in normals.iter().enumerate() {
                for (o, &orientation) in orients.iter().enumerate() {
                    for t in 0..2 {
                        let q = Quadric {
                            normals: norm,
                            texture: t == 1,
                            orientation,
                            draw_style: style,
                            error_callback: None,
                        };
                        type Draw = fn(&Quadric, &mut Log) -> Result<(), GLenum>;
                        let shapes: [(&str, Draw); 8] = [
                            ("sphere", |q, l| q.sphere(l, 1.5, 7, 5)),
                            ("cylinder", |q, l| q.cylinder(l, 1.0, 0.4, 2.0, 6, 3)),
                            ("cone", |q, l| q.cylinder(l, 1.0, 0.0, 2.0, 5, 2)),
                            ("disk", |q, l| q.disk(l, 0.3, 1.2, 6, 2)),
                            ("disk0", |q, l| q.disk(l, 0.0, 1.2, 5, 3)),
                            ("partial", |q, l| {
                                q.partial_disk(l, 0.5, 1.0, 5, 2, 30.0, 100.0)
                            }),
                            ("partialfull", |q, l| {
                                q.partial_disk(l, 0.0, 1.0, 4, 2, 10.0, 360.0)
                            }),
                            ("partialneg", |q, l| {
                                q.partial_disk(l, 0.2, 1.0, 4, 1, 45.0, -400.0)
                            }),
                        ];
                        for (name, draw) in shapes {
                            let line = want.next().expect("reference line");
                            let w: Vec<&str> = line.split(' ').collect();
                            assert_eq!(
                                &w[..5],
                                &[
                                    name,
                                    &s.to_string(),
                                    &n.to_string(),
                                    &o.to_string(),
                                    &t.to_string()
                                ]
                            );
                            let mut log = Log::default();
                            draw(&q, &mut log).unwrap();
                            let all: Vec<&String> = log.0.iter().collect();
                            let case = line.to_string();
                            assert_eq!(all.len().to_string(), w[5], "{case}: line count");
                            // libGLU reads never-filled normal caches for flat normals
                            // with these styles: compare all but the normals there.
                            let garbage = norm == GLU_FLAT
                                && matches!(style, GLU_POINT | GLU_SILHOUETTE)
                                && !name.starts_with("disk")
                                && !name.starts_with("partial");
                            if garbage {
                                let non: Vec<&String> =
                                    log.0.iter().filter(|l| !l.starts_with("N ")).collect();
                                assert_eq!(format!("{:016x}", fnv(&non)), w[7], "{case}");
                            } else {
                                assert_eq!(format!("{:016x}", fnv(&all)), w[6], "{case}");
                            }
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(checked, 384);
        assert!(want.next().is_none());
    }

    #[test]
    fn bad_values_draw_nothing() {
        let q = Quadric::default();
        let mut log = Log::default();
        assert_eq!(q.sphere(&mut log, -1.0, 8, 8), Err(GLU_INVALID_VALUE));
        assert_eq!(q.sphere(&mut log, 1.0, 1, 8), Err(GLU_INVALID_VALUE));
        assert_eq!(q.sphere(&mut log, 1.0, 8, 0), Err(GLU_INVALID_VALUE));
        assert_eq!(
            q.cylinder(&mut log, -1.0, 1.0, 1.0, 8, 1),
            Err(GLU_INVALID_VALUE)
        );
        assert_eq!(
            q.cylinder(&mut log, 1.0, 1.0, -1.0, 8, 1),
            Err(GLU_INVALID_VALUE)
        );
        assert_eq!(
            q.cylinder(&mut log, 0.0, 0.0, 0.0, 8, 1),
            Err(GLU_INVALID_VALUE)
        );
        assert_eq!(
            q.cylinder(&mut log, 1.0, 1.0, 1.0, -3, 1),
            Err(GLU_INVALID_VALUE)
        );
        assert_eq!(q.disk(&mut log, 0.5, 0.4, 8, 1), Err(GLU_INVALID_VALUE));
        assert_eq!(q.disk(&mut log, 0.0, 0.0, 8, 1), Err(GLU_INVALID_VALUE));
        assert_eq!(
            q.partial_disk(&mut log, -0.1, 1.0, 8, 1, 0.0, 90.0),
            Err(GLU_INVALID_VALUE)
        );
        assert_eq!(
            q.partial_disk(&mut log, 0.1, 1.0, 8, 0, 0.0, 90.0),
            Err(GLU_INVALID_VALUE)
        );
        assert!(log.0.is_empty());
    }

    #[test]
    fn slices_clamp_to_the_cache_size() {
        let q = Quadric {
            normals: GLU_NONE,
            ..Quadric::default()
        };
        let (mut a, mut b) = (Log::default(), Log::default());
        q.cylinder(&mut a, 1.0, 1.0, 1.0, 100000, 1).unwrap();
        q.cylinder(&mut b, 1.0, 1.0, 1.0, 239, 1).unwrap();
        assert_eq!(a.0, b.0);
        assert_eq!(a.0.len(), 2 + 2 * 240);
        let (mut a, mut b) = (Log::default(), Log::default());
        q.sphere(&mut a, 1.0, 500, 500).unwrap();
        q.sphere(&mut b, 1.0, 239, 239).unwrap();
        assert_eq!(a.0, b.0);
    }

    use std::sync::atomic::{AtomicU32, Ordering};
    static LAST_ERROR: AtomicU32 = AtomicU32::new(0);
    unsafe extern "C" fn record(code: GLenum) {
        LAST_ERROR.store(code, Ordering::SeqCst);
    }

    /// libGLU keeps a NaN sweep (its range checks are comparisons that NaN fails), so
    /// every vertex is NaN and nothing is drawn; only sweeps beyond ±360 become 360.
    #[test]
    fn a_nan_sweep_makes_nan_vertices_as_libglu() {
        let q = Quadric {
            normals: GLU_SMOOTH,
            texture: false,
            orientation: GLU_OUTSIDE,
            draw_style: GLU_FILL,
            error_callback: None,
        };
        let mut nan = Log::default();
        q.partial_disk(&mut nan, 0.2, 0.5, 7, 2, 83.0, f64::NAN)
            .unwrap();
        let vertices: Vec<&String> = nan.0.iter().filter(|l| l.starts_with("V ")).collect();
        assert!(!vertices.is_empty());
        for v in vertices {
            let x = u32::from_str_radix(&v[2..10], 16).unwrap();
            assert!(f32::from_bits(x).is_nan(), "{v}");
        }
        let (mut over, mut full) = (Log::default(), Log::default());
        q.partial_disk(&mut over, 0.2, 0.5, 7, 2, 83.0, 400.0)
            .unwrap();
        q.partial_disk(&mut full, 0.2, 0.5, 7, 2, 83.0, 360.0)
            .unwrap();
        assert_eq!(over.0, full.0);
    }

    #[test]
    fn exports_report_errors_through_the_callback_and_survive_null() {
        use crate::glu::*;
        // NULL quadrics are ignored (libGLU would crash).
        gluQuadricDrawStyle(std::ptr::null_mut(), GLU_FILL);
        gluSphere(std::ptr::null_mut(), 1.0, 8, 8);
        // SAFETY: NULL is accepted.
        unsafe { gluDeleteQuadric(std::ptr::null_mut()) };
        let q = gluNewQuadric();
        assert!(!q.is_null());
        // SAFETY: test-only cast of a fn(GLenum) to the C callback type, as C does.
        let cb: GluFuncPtr = Some(unsafe {
            std::mem::transmute::<unsafe extern "C" fn(GLenum), unsafe extern "C" fn()>(record)
        });
        gluQuadricCallback(q, GLU_ERROR, cb);
        gluQuadricNormals(q, 12345);
        assert_eq!(LAST_ERROR.swap(0, Ordering::SeqCst), GLU_INVALID_ENUM);
        gluQuadricDrawStyle(q, GL_TRIANGLES);
        assert_eq!(LAST_ERROR.swap(0, Ordering::SeqCst), GLU_INVALID_ENUM);
        gluQuadricOrientation(q, 0);
        assert_eq!(LAST_ERROR.swap(0, Ordering::SeqCst), GLU_INVALID_ENUM);
        gluQuadricCallback(q, 7, cb);
        assert_eq!(LAST_ERROR.swap(0, Ordering::SeqCst), GLU_INVALID_ENUM);
        // Bad values are refused before any GL call (no context is current here).
        gluSphere(q, -1.0, 8, 8);
        assert_eq!(LAST_ERROR.swap(0, Ordering::SeqCst), GLU_INVALID_VALUE);
        gluCylinder(q, 1.0, 1.0, 1.0, -2, 1);
        assert_eq!(LAST_ERROR.swap(0, Ordering::SeqCst), GLU_INVALID_VALUE);
        gluDisk(q, 2.0, 1.0, 8, 1);
        assert_eq!(LAST_ERROR.swap(0, Ordering::SeqCst), GLU_INVALID_VALUE);
        gluPartialDisk(q, 0.0, 1.0, 8, 0, 0.0, 90.0);
        assert_eq!(LAST_ERROR.swap(0, Ordering::SeqCst), GLU_INVALID_VALUE);
        gluQuadricNormals(q, GLU_FLAT);
        gluQuadricTexture(q, 1);
        gluQuadricOrientation(q, GLU_INSIDE);
        gluQuadricDrawStyle(q, GLU_LINE);
        assert_eq!(LAST_ERROR.load(Ordering::SeqCst), 0);
        // SAFETY: `q` is a live quadric from gluNewQuadric.
        let state = unsafe { *q };
        assert_eq!(
            (
                state.normals,
                state.texture,
                state.orientation,
                state.draw_style
            ),
            (GLU_FLAT, true, GLU_INSIDE, GLU_LINE)
        );
        // SAFETY: `q` is live and deleted once.
        unsafe { gluDeleteQuadric(q) };
    }
}
