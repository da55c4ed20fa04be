//! Pixel storage modes and reading pixels back (spec 3.6.1, 4.3.2).

use crate::context::Context;
use crate::gl::*;
use crate::pixel::{self, PixelStore};

impl Context {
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
            GL_DEPTH_COMPONENT => self.fb.depth_bits > 0,
            GL_STENCIL_INDEX => self.fb.stencil_bits > 0,
            _ => true,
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
