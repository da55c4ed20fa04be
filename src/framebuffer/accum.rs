//! The accumulation buffer (spec 4.2.4). Each channel holds a signed 16-bit value
//! standing for [-1, 1] (32767 = 1), the layout and arithmetic of Mesa's SNORM16
//! accumulation buffer: products are truncated towards zero, sums wrap. The operations
//! touch the scissored rectangle only.

use super::{Framebuffer, Rgba8};
use crate::fragment::to_unorm8;
use crate::gl::*;

/// One accumulation-buffer pixel: R, G, B, A.
pub type Accum16 = [i16; 4];

/// A float in [-1, 1] to the buffer's fixed point, as glClearAccum stores it.
pub fn clear_value(c: f32) -> i16 {
    // (65535·c − 1) / 2 with the integer division truncating towards zero.
    (((65535.0 * c.clamp(-1.0, 1.0)) as i32 - 1) / 2) as i16
}

/// A float product to a channel: truncate, then keep the low 16 bits as C's short does.
fn to_accum(v: f32) -> i16 {
    v as i32 as i16
}

impl Framebuffer {
    /// Offsets of the pixels of `rect` = [x0, y0, x1, y1), clipped to the buffer.
    fn rect_offsets(&self, rect: [i32; 4]) -> Vec<usize> {
        let x0 = rect[0].max(0);
        let y0 = rect[1].max(0);
        let x1 = rect[2].min(self.width);
        let y1 = rect[3].min(self.height);
        let mut out = Vec::with_capacity(((x1 - x0).max(0) * (y1 - y0).max(0)) as usize);
        for y in y0..y1 {
            for x in x0..x1 {
                out.push(self.index(x, y));
            }
        }
        out
    }

    /// glClear's accumulation part.
    pub fn clear_accum(&mut self, rect: [i32; 4], value: [f32; 4]) {
        if !self.has_accum() {
            return;
        }
        let v = value.map(clear_value);
        for o in self.rect_offsets(rect) {
            self.accum[o] = v;
        }
    }

    /// glAccum(op, value) on `rect`; RETURN writes the draw buffers through `mask`.
    /// The caller has checked `op` and that the buffer exists.
    pub fn accum_op(&mut self, op: GLenum, value: f32, rect: [i32; 4], mask: [bool; 4]) {
        if !self.has_accum() {
            return;
        }
        let offsets = self.rect_offsets(rect);
        match op {
            GL_ACCUM | GL_LOAD => {
                let scale = value * 32767.0;
                let load = op == GL_LOAD;
                let read: Vec<Rgba8> = {
                    let buf = self.read_buffer();
                    offsets.iter().map(|&o| buf[o]).collect()
                };
                for (&o, c) in offsets.iter().zip(read) {
                    let a = &mut self.accum[o];
                    for ch in 0..4 {
                        let v = to_accum(c[ch] as f32 / 255.0 * scale);
                        a[ch] = if load { v } else { a[ch].wrapping_add(v) };
                    }
                }
            }
            GL_ADD => {
                let incr = to_accum(value * 32767.0);
                for o in offsets {
                    let a = &mut self.accum[o];
                    *a = a.map(|v| v.wrapping_add(incr));
                }
            }
            GL_MULT => {
                for o in offsets {
                    let a = &mut self.accum[o];
                    *a = a.map(|v| to_accum(v as f32 * value));
                }
            }
            GL_RETURN => {
                let scale = value / 32767.0;
                let targets = [self.draw.front, self.draw.back && self.has_back()];
                for o in offsets {
                    let c = self.accum[o].map(|v| to_unorm8(v as f32 * scale));
                    for (t, &on) in targets.iter().enumerate() {
                        if !on {
                            continue;
                        }
                        let buf = if t == 0 {
                            &mut self.color
                        } else {
                            &mut self.back
                        };
                        let p = &mut buf[o];
                        for ch in 0..4 {
                            if mask[ch] {
                                p[ch] = c[ch];
                            }
                        }
                    }
                }
            }
            _ => {}
        }
    }

    /// Accumulation values of [x, x+w) × [y, y+h) as floats (for tests and debugging).
    pub fn read_accum(&self, x: i32, y: i32, w: i32, h: i32) -> Vec<[f32; 4]> {
        let mut out = Vec::new();
        if !self.has_accum() {
            return out;
        }
        for o in self.rect_offsets([x, y, x.saturating_add(w), y.saturating_add(h)]) {
            out.push(self.accum[o].map(|v| v as f32 / 32767.0));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clear_values_match_mesas_short_conversion() {
        assert_eq!(clear_value(1.0), 32767);
        assert_eq!(clear_value(-1.0), -32768);
        assert_eq!(clear_value(0.0), 0);
        assert_eq!(clear_value(0.5), 16383);
        assert_eq!(clear_value(2.0), 32767);
    }

    #[test]
    fn load_mult_return_round_trip() {
        let mut fb = Framebuffer::new(4, 4, 0, 0).with_accum(16);
        fb.color.iter_mut().for_each(|p| *p = [255, 128, 0, 255]);
        let all = [0, 0, 4, 4];
        fb.accum_op(GL_LOAD, 0.5, all, [true; 4]);
        assert_eq!(fb.accum[0], [16383, 8223, 0, 16383]);
        fb.accum_op(GL_MULT, 2.0, all, [true; 4]);
        fb.accum_op(GL_RETURN, 1.0, all, [true, true, true, false]);
        assert_eq!(fb.color[0], [255, 128, 0, 255]);
        fb.accum_op(GL_ADD, -1.0, all, [true; 4]);
        assert_eq!(fb.accum[0][2], -32767);
    }
}
