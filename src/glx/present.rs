//! Showing the colour buffer on an X drawable: the pixels are encoded in the visual's
//! format into an XImage and sent with XShmPutImage, or XPutImage when MIT-SHM is
//! missing or fails (a remote display).

use std::ffi::{c_char, c_int, c_uint};

use super::xlib::*;
use crate::framebuffer::{Framebuffer, Rgba8};

/// Where one channel goes in a pixel value of the visual.
#[derive(Clone, Copy)]
struct Channel {
    shift: u32,
    max: u32,
}

impl Channel {
    fn new(mask: std::ffi::c_ulong) -> Channel {
        if mask == 0 {
            return Channel { shift: 0, max: 0 };
        }
        let shift = mask.trailing_zeros();
        let bits = (mask >> shift).trailing_ones().min(16);
        Channel {
            shift,
            max: (1 << bits) - 1,
        }
    }
    #[inline]
    fn put(self, c: u8) -> u64 {
        (((c as u32 * self.max + 127) / 255) as u64) << self.shift
    }
}

/// The image a drawable is updated from, in shared memory or in client memory.
struct Image {
    ximage: *mut XImage,
    shm: Option<Box<XShmSegmentInfo>>,
    /// Client memory of a plain XImage (its `data` points here).
    data: Vec<u8>,
}

/// A GLX drawable as the context presents to it.
pub struct Target {
    pub dpy: *mut Display,
    pub drawable: Drawable,
    pub visual: XVisualInfo,
    /// Pbuffers have no X side: nothing is sent.
    pub on_screen: bool,
    pub double_buffered: bool,
    gc: GC,
    image: Option<Image>,
    /// MIT-SHM failed once on this drawable: XPutImage from now on.
    no_shm: bool,
    /// The drawable's buffers, and the context's token there (see `glx::Home`).
    pub home: std::sync::Arc<super::Home>,
    pub token: usize,
}

// SAFETY: the Display and the X resources are used only while the owning context's
// mutex is held, and GLX requires the program to serialise its use of the Display
// (XInitThreads) when contexts on several threads share it.
unsafe impl Send for Target {}

impl Target {
    pub fn new(
        dpy: *mut Display,
        drawable: Drawable,
        visual: XVisualInfo,
        on_screen: bool,
        double_buffered: bool,
    ) -> Target {
        Target {
            dpy,
            drawable,
            visual,
            on_screen,
            double_buffered,
            gc: std::ptr::null_mut(),
            image: None,
            no_shm: std::env::var_os("SOFTGL_NO_SHM").is_some(),
            home: super::Home::detached(),
            token: 0,
        }
    }

    /// Another context took the drawable's buffers since this one last drew.
    #[inline]
    pub fn evicted(&self) -> bool {
        !self.home.held_by(self.token)
    }

    /// Send the framebuffer's colour to the drawable.
    pub fn show(&mut self, fb: &Framebuffer) {
        if !self.on_screen || fb.width < 1 || fb.height < 1 {
            return;
        }
        let Some(x) = xlib() else {
            return;
        };
        if self.gc.is_null() {
            // SAFETY: dpy is the program's live Display and drawable an X drawable the
            // program gave GLX (checked with XGetGeometry at MakeCurrent).
            self.gc = unsafe { (x.XCreateGC)(self.dpy, self.drawable, 0, std::ptr::null_mut()) };
            if self.gc.is_null() {
                return;
            }
        }
        let (w, h) = (fb.width, fb.height);
        let fits = self.image.as_ref().is_some_and(|i| {
            // SAFETY: a live image made by make_image.
            let xi = unsafe { &*i.ximage };
            xi.width == w && xi.height == h
        });
        if !fits {
            self.drop_image();
            self.image = self.make_image(w, h);
        }
        let Some(img) = self.image.as_mut() else {
            return;
        };
        // SAFETY: a live image made by make_image, its data `bytes_per_line * height` bytes.
        let xi = unsafe { &mut *img.ximage };
        encode(fb, xi, &self.visual);
        if img.shm.is_some() {
            let s = xshm().expect("an SHM image implies MIT-SHM");
            // SAFETY: live Display, GC, image; the segment is attached to the server.
            unsafe {
                (s.XShmPutImage)(
                    self.dpy,
                    self.drawable,
                    self.gc,
                    img.ximage,
                    0,
                    0,
                    0,
                    0,
                    w as c_uint,
                    h as c_uint,
                    0,
                );
                // The server reads the segment later: wait, so the next frame's drawing
                // does not race it.
                (x.XSync)(self.dpy, 0);
            }
        } else {
            // SAFETY: live Display, GC and image whose data holds the pixels.
            unsafe {
                (x.XPutImage)(
                    self.dpy,
                    self.drawable,
                    self.gc,
                    img.ximage,
                    0,
                    0,
                    0,
                    0,
                    w as c_uint,
                    h as c_uint,
                );
                (x.XFlush)(self.dpy);
            }
        }
    }

    fn make_image(&mut self, w: i32, h: i32) -> Option<Image> {
        let x = xlib()?;
        if !self.no_shm
            && let Some(img) = self.make_shm_image(x, w, h)
        {
            return Some(img);
        }
        self.no_shm = true;
        // SAFETY: live Display and the visual the drawable was made with; data is set below.
        let xi = unsafe {
            (x.XCreateImage)(
                self.dpy,
                self.visual.visual,
                self.visual.depth as c_uint,
                ZPixmap,
                0,
                std::ptr::null_mut(),
                w as c_uint,
                h as c_uint,
                32,
                0,
            )
        };
        if xi.is_null() {
            return None;
        }
        // SAFETY: a fresh image; its geometry tells the size of its data.
        let len = unsafe { (*xi).bytes_per_line as usize * h as usize };
        let mut data = vec![0u8; len];
        // SAFETY: the image points at our buffer, which lives as long as the image.
        unsafe { (*xi).data = data.as_mut_ptr() as *mut c_char };
        Some(Image {
            ximage: xi,
            shm: None,
            data,
        })
    }

    fn make_shm_image(&mut self, x: &Xlib, w: i32, h: i32) -> Option<Image> {
        let s = xshm()?;
        // SAFETY: live Display.
        if unsafe { (s.XShmQueryExtension)(self.dpy) } == 0 {
            return None;
        }
        let mut info = Box::new(XShmSegmentInfo {
            shmseg: 0,
            shmid: -1,
            shmaddr: std::ptr::null_mut(),
            readOnly: 0,
        });
        // SAFETY: live Display and visual; info is filled in below before use.
        let xi = unsafe {
            (s.XShmCreateImage)(
                self.dpy,
                self.visual.visual,
                self.visual.depth as c_uint,
                ZPixmap,
                std::ptr::null_mut(),
                &mut *info,
                w as c_uint,
                h as c_uint,
            )
        };
        if xi.is_null() {
            return None;
        }
        // SAFETY: a fresh image.
        let len = unsafe { (*xi).bytes_per_line as usize * h as usize };
        // SAFETY: plain System V shared memory calls; failures are checked.
        let id = unsafe { libc::shmget(libc::IPC_PRIVATE, len, libc::IPC_CREAT | 0o600) };
        let addr = if id >= 0 {
            // SAFETY: id is a fresh segment of `len` bytes.
            unsafe { libc::shmat(id, std::ptr::null(), 0) }
        } else {
            usize::MAX as *mut libc::c_void
        };
        if id < 0 || addr as usize == usize::MAX {
            // SAFETY: the image owns no data yet; destroy_image frees the structure.
            unsafe { destroy(xi) };
            if id >= 0 {
                // SAFETY: removing the segment we made.
                unsafe { libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut()) };
            }
            return None;
        }
        info.shmid = id;
        info.shmaddr = addr as *mut c_char;
        // SAFETY: the image's data is the attached segment of its size.
        unsafe { (*xi).data = info.shmaddr };
        // The server may refuse (a remote display cannot see our memory): the error is
        // caught, not sent to the program.
        // SAFETY: live Display; info describes an attached segment.
        let (ok, err) = unsafe { trapped(x, self.dpy, || (s.XShmAttach)(self.dpy, &mut *info)) };
        // The segment goes away when both sides detach.
        // SAFETY: our segment.
        unsafe { libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut()) };
        if ok == 0 || err.is_some() {
            // SAFETY: detach our mapping, then free the image structure only.
            unsafe {
                libc::shmdt(addr);
                (*xi).data = std::ptr::null_mut();
                destroy(xi);
            }
            return None;
        }
        Some(Image {
            ximage: xi,
            shm: Some(info),
            data: Vec::new(),
        })
    }

    fn drop_image(&mut self) {
        let Some(mut img) = self.image.take() else {
            return;
        };
        if let (Some(info), Some(s), Some(x)) = (img.shm.as_mut(), xshm(), xlib()) {
            // SAFETY: the segment is attached to the server and mapped here.
            unsafe {
                (s.XShmDetach)(self.dpy, &mut **info);
                (x.XSync)(self.dpy, 0);
                libc::shmdt(info.shmaddr as *const libc::c_void);
            }
        }
        // SAFETY: a live image; its data is ours (Vec or segment), so it is unhooked first.
        unsafe {
            (*img.ximage).data = std::ptr::null_mut();
            destroy(img.ximage);
        }
        img.data.clear();
    }
}

impl Target {
    /// Free the X resources (when the context stops being current). A Target dropped
    /// without this — its context freed by a thread's exit, perhaps after the program
    /// closed the Display — leaves them alone rather than touch a closed Display; the
    /// shared memory is already marked for removal, so the kernel frees it at exit.
    pub fn release(&mut self) {
        self.drop_image();
        if !self.gc.is_null()
            && let Some(x) = xlib()
        {
            // SAFETY: a GC we created on this live Display.
            unsafe { (x.XFreeGC)(self.dpy, self.gc) };
            self.gc = std::ptr::null_mut();
        }
    }
}

/// XDestroyImage is a macro calling the image's own destroy function.
///
/// # Safety
/// `xi` is a live image whose `data` is NULL or Xlib-allocated.
pub(crate) unsafe fn destroy(xi: *mut XImage) {
    // SAFETY: per the function's contract.
    unsafe {
        if let Some(f) = (*xi).f.destroy_image {
            f(xi);
        }
    }
}

/// Write the framebuffer into the image, top row first (X's rows go down, GL's up).
fn encode(fb: &Framebuffer, xi: &mut XImage, vis: &XVisualInfo) {
    let (w, h) = (xi.width.min(fb.width), xi.height.min(fb.height));
    let bpl = xi.bytes_per_line as usize;
    let bpp = xi.bits_per_pixel;
    let lsb = xi.byte_order == LSBFirst;
    let (r, g, b) = (
        Channel::new(vis.red_mask),
        Channel::new(vis.green_mask),
        Channel::new(vis.blue_mask),
    );
    // Depth bits that are not colour are alpha (a depth-32 ARGB visual).
    let rgb = vis.red_mask | vis.green_mask | vis.blue_mask;
    let depth_mask = if vis.depth >= 64 {
        u64::MAX
    } else {
        (1u64 << vis.depth) - 1
    };
    let a = Channel::new(depth_mask & !rgb);
    let fast = bpp == 32
        && lsb
        && vis.red_mask == 0xff0000
        && vis.green_mask == 0xff00
        && vis.blue_mask == 0xff;
    let mut row: Vec<Rgba8> = vec![[0; 4]; fb.width as usize];
    let value = |px: &Rgba8| r.put(px[0]) | g.put(px[1]) | b.put(px[2]) | a.put(px[3]);
    if !matches!(bpp, 8 | 16 | 24 | 32) {
        // Odd formats: let Xlib pack each pixel.
        let Some(put) = xi.f.put_pixel else {
            return;
        };
        for y in 0..h {
            fb.color_row(y, &mut row);
            for (x_, px) in row[..w as usize].iter().enumerate() {
                // SAFETY: a live image and a pixel inside it.
                unsafe { put(xi, x_ as c_int, (h - 1 - y) as c_int, value(px) as _) };
            }
        }
        return;
    }
    let bytes = bpp as usize / 8;
    // SAFETY: the image's data holds bytes_per_line × height bytes (XCreateImage /
    // XShmCreateImage computed bytes_per_line for this width and depth).
    let data =
        unsafe { std::slice::from_raw_parts_mut(xi.data as *mut u8, bpl * xi.height as usize) };
    for y in 0..h {
        fb.color_row(y, &mut row);
        let line = &mut data[(h - 1 - y) as usize * bpl..][..bpl];
        if fast {
            let alpha = a.max > 0;
            for (px, out) in row[..w as usize].iter().zip(line.chunks_exact_mut(4)) {
                out.copy_from_slice(&[px[2], px[1], px[0], if alpha { px[3] } else { 0xff }]);
            }
            continue;
        }
        for (px, out) in row[..w as usize].iter().zip(line.chunks_exact_mut(bytes)) {
            let v = value(px);
            for (i, o) in out.iter_mut().enumerate() {
                let sh = if lsb { i } else { bytes - 1 - i } * 8;
                *o = (v >> sh) as u8;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::c_ulong;

    fn image(w: i32, h: i32, bpp: i32, byte_order: c_int, data: &mut [u8]) -> XImage {
        XImage {
            width: w,
            height: h,
            xoffset: 0,
            format: ZPixmap,
            data: data.as_mut_ptr() as *mut c_char,
            byte_order,
            bitmap_unit: 32,
            bitmap_bit_order: byte_order,
            bitmap_pad: 32,
            depth: 24,
            bytes_per_line: w * bpp / 8,
            bits_per_pixel: bpp,
            red_mask: 0,
            green_mask: 0,
            blue_mask: 0,
            obdata: std::ptr::null_mut(),
            f: XImageFuncs {
                create_image: std::ptr::null_mut(),
                destroy_image: None,
                get_pixel: std::ptr::null_mut(),
                put_pixel: None,
                sub_image: std::ptr::null_mut(),
                add_pixel: std::ptr::null_mut(),
            },
        }
    }

    fn visual(depth: c_int, masks: [c_ulong; 3]) -> XVisualInfo {
        XVisualInfo {
            visual: std::ptr::null_mut(),
            visualid: 1,
            screen: 0,
            depth,
            class: TrueColor,
            red_mask: masks[0],
            green_mask: masks[1],
            blue_mask: masks[2],
            colormap_size: 256,
            bits_per_rgb: 8,
        }
    }

    /// A 2×2 framebuffer: bottom row red, green; top row blue, white.
    fn fb() -> Framebuffer {
        let mut fb = Framebuffer::new(2, 2, 0, 0);
        fb.set_color_row(0, &[[255, 0, 0, 255], [0, 255, 0, 255]]);
        fb.set_color_row(1, &[[0, 0, 255, 255], [255, 255, 255, 255]]);
        fb
    }

    #[test]
    fn x8r8g8b8_rows_go_top_down() {
        let mut data = vec![0u8; 16];
        let mut xi = image(2, 2, 32, LSBFirst, &mut data);
        encode(&fb(), &mut xi, &visual(24, [0xff0000, 0xff00, 0xff]));
        // X's first row is GL's top row: blue, white (B, G, R, X in memory).
        assert_eq!(&data[..8], &[255, 0, 0, 0xff, 255, 255, 255, 0xff]);
        assert_eq!(&data[8..], &[0, 0, 255, 0xff, 0, 255, 0, 0xff]);
    }

    #[test]
    fn rgb565_and_msb_first_are_packed_by_the_masks() {
        let mut data = vec![0u8; 8];
        let mut xi = image(2, 2, 16, LSBFirst, &mut data);
        encode(&fb(), &mut xi, &visual(16, [0xf800, 0x07e0, 0x001f]));
        let px = |i: usize| u16::from_le_bytes([data[2 * i], data[2 * i + 1]]);
        assert_eq!(
            [px(0), px(1), px(2), px(3)],
            [0x001f, 0xffff, 0xf800, 0x07e0]
        );
        // The same pixels big-endian, 32 bits, channels in another order.
        let mut data = vec![0u8; 16];
        let mut xi = image(2, 2, 32, 1, &mut data);
        encode(&fb(), &mut xi, &visual(24, [0xff, 0xff00, 0xff0000]));
        assert_eq!(
            &data[8..12],
            &[0, 0, 0, 255],
            "red in the low byte, stored last"
        );
    }
}
