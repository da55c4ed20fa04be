//! A softgl OSMesa context for tests that drive the C entry points from Rust, and
//! small query helpers.
#![allow(dead_code)]

use softgl::ffi::get::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::osmesa::*;

/// An OSMesa context current on this thread, drawing into an RGBA buffer.
pub struct Ctx {
    pub ctx: OSMesaContext,
    pub buf: Vec<u8>,
    pub w: i32,
    pub h: i32,
}

impl Ctx {
    pub fn new(w: i32, h: i32) -> Ctx {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut());
        assert!(!ctx.is_null());
        let mut buf = vec![0u8; (w * h * 4) as usize];
        assert_eq!(
            OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h),
            1
        );
        Ctx { ctx, buf, w, h }
    }
    pub fn pixel(&mut self, x: i32, y: i32) -> [u8; 4] {
        glFinish();
        let o = ((y * self.w + x) * 4) as usize;
        self.buf[o..o + 4].try_into().unwrap()
    }
    /// Pixels whose red channel is non-zero.
    pub fn covered(&mut self) -> usize {
        glFinish();
        self.buf.chunks(4).filter(|p| p[0] != 0).count()
    }
}

impl Drop for Ctx {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

pub fn integer(pname: GLenum) -> Vec<i32> {
    let mut v = [i32::MIN; 16];
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|&x| x != i32::MIN).collect()
}

pub fn float(pname: GLenum) -> Vec<f32> {
    let mut v = [f32::NAN; 16];
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|x| !x.is_nan()).collect()
}

pub fn ortho(c: &Ctx) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, c.w as f64, 0.0, c.h as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/// glTexImage2D of a w×h RGBA/UNSIGNED_BYTE image into level 0 of the bound 2D texture.
pub fn rgba_image_2d(w: i32, h: i32, texels: &[u8]) {
    assert_eq!(texels.len(), (w * h * 4) as usize);
    unsafe {
        softgl::ffi::texture::glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            w,
            h,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
}
