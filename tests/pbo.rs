//! ARB_pixel_buffer_object and ARB_map_buffer_range through the C entry points: every
//! pixel command reading the pixel unpack buffer or writing the pixel pack buffer, the
//! bounds, mapped and alignment errors, display lists, the client attribute stack, and
//! MapBufferRange / FlushMappedBufferRange with their errors.

mod common;
use common::ctx::*;

use std::ffi::c_void;
use std::ptr::null;

use softgl::ffi::arrays::*;
use softgl::ffi::buffers::*;
use softgl::ffi::get::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lists::*;
use softgl::ffi::primitive::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

const GL_BUFFER_ACCESS_FLAGS: GLenum = 0x911F;
const GL_BUFFER_MAP_LENGTH: GLenum = 0x9120;
const GL_BUFFER_MAP_OFFSET: GLenum = 0x9121;

const PACK: GLenum = GL_PIXEL_PACK_BUFFER_ARB;
const UNPACK: GLenum = GL_PIXEL_UNPACK_BUFFER_ARB;

/// A pointer argument that is an offset into the bound pixel buffer.
fn at(offset: usize) -> *mut c_void {
    offset as *mut c_void
}

fn buffer_param(target: GLenum, pname: GLenum) -> i32 {
    let mut v = -7;
    unsafe { glGetBufferParameteriv(target, pname, &mut v) };
    v
}

/// A new buffer bound to `target` holding `data`.
fn buffer(target: GLenum, data: &[u8]) -> GLuint {
    let mut b = 0;
    unsafe { glGenBuffers(1, &mut b) };
    glBindBuffer(target, b);
    glBufferData(
        target,
        data.len() as isize,
        data.as_ptr().cast(),
        GL_STREAM_DRAW,
    );
    b
}

/// The bytes of the buffer bound to `target`.
fn contents(target: GLenum) -> Vec<u8> {
    let n = buffer_param(target, GL_BUFFER_SIZE) as usize;
    let mut v = vec![0u8; n];
    glGetBufferSubData(target, 0, n as isize, v.as_mut_ptr().cast());
    v
}

fn delete(b: GLuint) {
    unsafe { glDeleteBuffers(1, &b) };
}

/// An opaque RGBA image of `n` pixels whose bytes are all distinct from zero.
fn rgba(n: usize) -> Vec<u8> {
    (0..n)
        .flat_map(|i| [10 + i as u8, 100 + i as u8, 200 - i as u8, 255])
        .collect()
}

#[test]
fn pixel_buffer_targets_bind_query_and_unbind() {
    let _c = Ctx::new(8, 8);
    assert_eq!(integer(GL_PIXEL_PACK_BUFFER_BINDING_ARB), [0]);
    assert_eq!(integer(GL_PIXEL_UNPACK_BUFFER_BINDING_ARB), [0]);
    let ext = unsafe { std::ffi::CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext = ext.to_str().unwrap();
    for name in [
        "GL_ARB_pixel_buffer_object",
        "GL_EXT_pixel_buffer_object",
        "GL_ARB_map_buffer_range",
    ] {
        assert!(ext.split(' ').any(|e| e == name), "{name} claimed");
    }

    let p = buffer(PACK, &[1, 2, 3, 4]);
    let u = buffer(UNPACK, &[5, 6]);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(integer(GL_PIXEL_PACK_BUFFER_BINDING_ARB), [p as i32]);
    assert_eq!(integer(GL_PIXEL_UNPACK_BUFFER_BINDING_ARB), [u as i32]);
    assert_eq!(buffer_param(PACK, GL_BUFFER_SIZE), 4);
    assert_eq!(buffer_param(UNPACK, GL_BUFFER_SIZE), 2);
    glBufferSubData(PACK, 1, 2, [9u8, 9].as_ptr().cast());
    assert_eq!(contents(PACK), [1, 9, 9, 4]);
    let m = glMapBuffer(UNPACK, GL_READ_ONLY) as *const u8;
    assert!(!m.is_null());
    let mut q: *mut c_void = null::<c_void>() as *mut c_void;
    unsafe { glGetBufferPointerv(UNPACK, GL_BUFFER_MAP_POINTER, &mut q) };
    assert_eq!(q as *const u8, m);
    assert_eq!(unsafe { *m.add(1) }, 6);
    assert_eq!(glUnmapBuffer(UNPACK), 1);

    // CLIENT_PIXEL_STORE_BIT holds both bindings; the vertex-array bit does not.
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glBindBuffer(PACK, 0);
    glBindBuffer(UNPACK, 0);
    glPopClientAttrib();
    assert_eq!(integer(GL_PIXEL_PACK_BUFFER_BINDING_ARB), [p as i32]);
    assert_eq!(integer(GL_PIXEL_UNPACK_BUFFER_BINDING_ARB), [u as i32]);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(PACK, 0);
    glPopClientAttrib();
    assert_eq!(integer(GL_PIXEL_PACK_BUFFER_BINDING_ARB), [0]);

    // Deleting a bound buffer unbinds it; zero bound makes buffer commands errors.
    delete(u);
    assert_eq!(integer(GL_PIXEL_UNPACK_BUFFER_BINDING_ARB), [0]);
    glBufferData(UNPACK, 4, null(), GL_STREAM_DRAW);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB + 100, p);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    delete(p);
}

#[test]
fn draw_pixels_and_bitmap_unpack_from_the_buffer_at_an_offset() {
    // SAFETY: pointers are offsets into bound pixel buffers or point to live arrays.
    unsafe {
        let mut c = Ctx::new(8, 8);
        ortho(&c);
        let img = rgba(4);
        let mut data = vec![0xEEu8; 8];
        data.extend_from_slice(&img);
        let b = buffer(UNPACK, &data);
        glRasterPos2i(1, 1);
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, at(8));
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(c.pixel(1, 1), img[0..4]);
        assert_eq!(c.pixel(2, 1), img[4..8]);
        assert_eq!(c.pixel(1, 2), img[8..12]);
        assert_eq!(c.pixel(2, 2), img[12..16]);

        // A bitmap is byte-addressed: any offset is aligned. Rows of one byte, alignment 1.
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glBufferData(UNPACK, 3, [0u8, 0x80, 0x80].as_ptr().cast(), GL_STREAM_DRAW);
        glColor3f(1.0, 1.0, 1.0);
        glRasterPos2i(5, 5);
        glBitmap(1, 2, 0.0, 0.0, 0.0, 0.0, at(1).cast());
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(c.pixel(5, 5), [255; 4]);
        assert_eq!(c.pixel(5, 6), [255; 4]);
        assert_eq!(c.pixel(6, 5), [0; 4]);
        delete(b);
    }
}

#[test]
fn read_pixels_packs_into_the_buffer_leaving_other_bytes() {
    // SAFETY: pointers are offsets into bound pixel buffers or point to live arrays.
    unsafe {
        let _c = Ctx::new(4, 4);
        glClearColor(1.0, 0.0, 0.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        let b = buffer(PACK, &[7u8; 24]);
        glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, at(4));
        assert_eq!(glGetError(), GL_NO_ERROR);
        let v = contents(PACK);
        assert_eq!(v[..4], [7; 4]);
        for px in v[4..20].chunks(4) {
            assert_eq!(px, [255, 0, 0, 255]);
        }
        assert_eq!(v[20..], [7; 4]);

        // GL_FLOAT needs a multiple of 4; a read past the end or into a mapped store fails
        // and writes nothing.
        glReadPixels(0, 0, 1, 1, GL_RED, GL_FLOAT, at(2));
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, at(12));
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glReadPixels(0, 0, 1, 1, GL_RED, GL_FLOAT, at(20));
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(contents(PACK)[20..], 1.0f32.to_ne_bytes());
        assert!(!glMapBuffer(PACK, GL_READ_ONLY).is_null());
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, at(0));
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glUnmapBuffer(PACK);
        assert_eq!(contents(PACK)[..4], [7; 4]);
        delete(b);
    }
}

#[test]
fn texture_images_unpack_from_and_pack_to_buffers() {
    // SAFETY: pointers are offsets into bound pixel buffers or point to live arrays.
    unsafe {
        let _c = Ctx::new(4, 4);
        let mut tex = 0;
        glGenTextures(1, &mut tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        let img = rgba(4);
        let mut data = vec![0u8; 4];
        data.extend_from_slice(&img);
        let u = buffer(UNPACK, &data);
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            at(4),
        );
        assert_eq!(glGetError(), GL_NO_ERROR);
        // TexSubImage2D replaces the top-right texel from offset 0 (the buffer's zeros).
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            1,
            1,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            at(0),
        );
        assert_eq!(glGetError(), GL_NO_ERROR);
        let p = buffer(PACK, &[0xAB; 20]);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, at(4));
        assert_eq!(glGetError(), GL_NO_ERROR);
        let v = contents(PACK);
        assert_eq!(v[..4], [0xAB; 4]);
        assert_eq!(v[4..16], img[..12]);
        assert_eq!(v[16..], [0; 4]);

        // 1D and 3D images take the same path.
        glTexImage1D(
            GL_TEXTURE_1D,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            at(4),
        );
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as i32,
            1,
            1,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            at(8),
        );
        assert_eq!(glGetError(), GL_NO_ERROR);
        glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, at(0));
        assert_eq!(contents(PACK)[..8], img[..8]);
        glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, at(12));
        assert_eq!(contents(PACK)[12..20], img[4..12]);
        assert_eq!(glGetError(), GL_NO_ERROR);

        // Past the end, misaligned for the type, or mapped: INVALID_OPERATION, no image.
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            at(8),
        );
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_SHORT,
            at(1),
        );
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, at(8));
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, at(2));
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glMapBuffer(UNPACK, GL_WRITE_ONLY);
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            at(0),
        );
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glUnmapBuffer(UNPACK);
        // A proxy reads no image, so the offset is no error.
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            at(99),
        );
        assert_eq!(glGetError(), GL_NO_ERROR);
        // A bad enum is still the command's own error.
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            0x1234,
            at(0),
        );
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        delete(u);
        delete(p);
    }
}

#[test]
fn stipple_and_pixel_maps_go_through_the_buffers() {
    // SAFETY: pointers are offsets into bound pixel buffers or point to live arrays.
    unsafe {
        let _c = Ctx::new(4, 4);
        // PolygonStipple from the unpack buffer, GetPolygonStipple into the pack buffer.
        let pattern: Vec<u8> = (0..128).map(|i| (i * 7 + 1) as u8).collect();
        let mut data = vec![0u8; 3];
        data.extend_from_slice(&pattern);
        let u = buffer(UNPACK, &data);
        glPolygonStipple(at(3).cast());
        assert_eq!(glGetError(), GL_NO_ERROR);
        let p = buffer(PACK, &[0u8; 131]);
        glGetPolygonStipple(at(3).cast());
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(contents(PACK)[3..], pattern[..]);
        glPolygonStipple(at(4).cast());
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glGetPolygonStipple(at(4).cast());
        assert_eq!(glGetError(), GL_INVALID_OPERATION);

        // PixelMapfv / usv from the unpack buffer, GetPixelMap* into the pack buffer.
        let vals = [0.0f32, 0.25, 0.5, 1.0];
        let bytes: Vec<u8> = vals.iter().flat_map(|v| v.to_ne_bytes()).collect();
        glBufferData(UNPACK, 16, bytes.as_ptr().cast(), GL_STREAM_DRAW);
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, at(0).cast());
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(integer(GL_PIXEL_MAP_R_TO_R_SIZE), [4]);
        glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, at(4).cast());
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(contents(PACK)[4..20], bytes[..]);
        glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, at(0).cast());
        let v = contents(PACK);
        let us: Vec<u16> = v[..8]
            .chunks(2)
            .map(|c| u16::from_ne_bytes([c[0], c[1]]))
            .collect();
        assert_eq!(us, [0, 16384, 32768, 65535]);
        // Misaligned for the datum, or past the end.
        glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, at(2).cast());
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, at(4).cast());
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glPixelMapusv(GL_PIXEL_MAP_G_TO_G, 2, at(2).cast());
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(integer(GL_PIXEL_MAP_G_TO_G_SIZE), [2]);
        glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, at(2).cast());
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, at(128).cast());
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        delete(u);
        delete(p);
    }
}

#[test]
fn lists_read_the_unpack_buffer_at_compile_time() {
    // SAFETY: pointers are offsets into bound pixel buffers or point to live arrays.
    unsafe {
        let mut c = Ctx::new(4, 4);
        ortho(&c);
        let b = buffer(UNPACK, &[0, 255, 0, 255]);
        let list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glRasterPos2i(0, 0);
        glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, at(0));
        glEndList();
        // New contents and no buffer bound: the list still draws what it read.
        glBufferSubData(UNPACK, 0, 4, [255u8, 0, 0, 255].as_ptr().cast());
        glBindBuffer(UNPACK, 0);
        glCallList(list);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(c.pixel(0, 0), [0, 255, 0, 255]);
        // An access the buffer cannot give is an error at compile time.
        glBindBuffer(UNPACK, b);
        glNewList(list, GL_COMPILE);
        glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, at(0));
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glEndList();
        delete(b);
    }
}

#[test]
fn map_buffer_range_maps_part_of_the_store() {
    let _c = Ctx::new(4, 4);
    let b = buffer(GL_ARRAY_BUFFER, &[0u8; 16]);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_FLAGS), 0);
    let flags = GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT | GL_MAP_INVALIDATE_RANGE_BIT;
    let p = glMapBufferRange(GL_ARRAY_BUFFER, 4, 8, flags) as *mut u8;
    assert!(!p.is_null());
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 1);
    assert_eq!(
        buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS),
        GL_WRITE_ONLY as i32
    );
    assert_eq!(
        buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_FLAGS),
        flags as i32
    );
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAP_OFFSET), 4);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAP_LENGTH), 8);
    let mut q: *mut c_void = std::ptr::null_mut();
    unsafe { glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut q) };
    assert_eq!(q as *mut u8, p);
    unsafe { p.add(1).write(42) };
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 8);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Flushing past the mapping, negative, or mapping again.
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 4, 5);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, -1, 1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert!(glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT).is_null());
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), 1);
    assert_eq!(contents(GL_ARRAY_BUFFER)[5], 42);
    for pname in [
        GL_BUFFER_ACCESS_FLAGS,
        GL_BUFFER_MAP_OFFSET,
        GL_BUFFER_MAP_LENGTH,
    ] {
        assert_eq!(buffer_param(GL_ARRAY_BUFFER, pname), 0);
    }
    // Not mapped, or mapped without FLUSH_EXPLICIT: flushing is INVALID_OPERATION.
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 1);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    let r = glMapBufferRange(GL_ARRAY_BUFFER, 0, 16, GL_MAP_READ_BIT) as *const u8;
    assert_eq!(unsafe { *r.add(5) }, 42);
    assert_eq!(
        buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS),
        GL_READ_ONLY as i32
    );
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 1);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    // MapBuffer fills in the range state for the whole store.
    assert!(!glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE).is_null());
    let rw = (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) as i32;
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_FLAGS), rw);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAP_LENGTH), 16);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    // UNSYNCHRONIZED with WRITE is legal, on the pixel targets too.
    glBindBuffer(PACK, b);
    let w = GL_MAP_WRITE_BIT | GL_MAP_UNSYNCHRONIZED_BIT | GL_MAP_INVALIDATE_BUFFER_BIT;
    assert!(!glMapBufferRange(PACK, 8, 8, w).is_null());
    assert_eq!(glGetError(), GL_NO_ERROR);
    glUnmapBuffer(PACK);
    delete(b);
}

#[test]
fn map_buffer_range_rejects_what_the_spec_lists() {
    let _c = Ctx::new(4, 4);
    let b = buffer(GL_ARRAY_BUFFER, &[0u8; 16]);
    let cases: [(GLenum, isize, isize, GLbitfield, GLenum); 11] = [
        (GL_TEXTURE_2D, 0, 4, GL_MAP_READ_BIT, GL_INVALID_ENUM),
        (GL_ARRAY_BUFFER, -1, 4, GL_MAP_READ_BIT, GL_INVALID_VALUE),
        (GL_ARRAY_BUFFER, 0, -4, GL_MAP_READ_BIT, GL_INVALID_VALUE),
        (GL_ARRAY_BUFFER, 0, 0, GL_MAP_READ_BIT, GL_INVALID_VALUE),
        (GL_ARRAY_BUFFER, 12, 8, GL_MAP_READ_BIT, GL_INVALID_VALUE),
        (
            GL_ARRAY_BUFFER,
            0,
            4,
            GL_MAP_READ_BIT | 0x40,
            GL_INVALID_VALUE,
        ),
        (
            GL_ARRAY_BUFFER,
            0,
            4,
            GL_MAP_FLUSH_EXPLICIT_BIT,
            GL_INVALID_OPERATION,
        ),
        (
            GL_ARRAY_BUFFER,
            0,
            4,
            GL_MAP_READ_BIT | GL_MAP_INVALIDATE_RANGE_BIT,
            GL_INVALID_OPERATION,
        ),
        (
            GL_ARRAY_BUFFER,
            0,
            4,
            GL_MAP_READ_BIT | GL_MAP_INVALIDATE_BUFFER_BIT,
            GL_INVALID_OPERATION,
        ),
        (
            GL_ARRAY_BUFFER,
            0,
            4,
            GL_MAP_READ_BIT | GL_MAP_UNSYNCHRONIZED_BIT,
            GL_INVALID_OPERATION,
        ),
        (
            GL_ARRAY_BUFFER,
            0,
            4,
            GL_MAP_READ_BIT | GL_MAP_FLUSH_EXPLICIT_BIT,
            GL_INVALID_OPERATION,
        ),
    ];
    for (target, offset, length, access, e) in cases {
        let p = glMapBufferRange(target, offset, length, access);
        assert!(p.is_null());
        assert_eq!(glGetError(), e, "{target:#x} {offset} {length} {access:#x}");
        assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 0);
    }
    // Zero bound: INVALID_OPERATION.
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    assert!(glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT).is_null());
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glFlushMappedBufferRange(GL_TEXTURE_2D, 0, 4);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    delete(b);
}
