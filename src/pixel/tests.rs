use super::*;
use crate::gl::*;

#[test]
fn store_defaults_and_set() {
    let mut s = PixelStore::default();
    assert_eq!(s.alignment, 4);
    assert_eq!(s.get(GL_UNPACK_ALIGNMENT), Some(4));
    assert_eq!(s.get(GL_PACK_ROW_LENGTH), Some(0));
    s.set(GL_UNPACK_ROW_LENGTH, 7.4, false).unwrap();
    assert_eq!(s.row_length, 7);
    s.set(GL_UNPACK_SWAP_BYTES, 2.0, false).unwrap();
    assert!(s.swap_bytes);
    assert_eq!(s.get(GL_UNPACK_SWAP_BYTES), Some(1));
    // The wrong instance's names are unknown to it.
    assert_eq!(s.set(GL_PACK_ALIGNMENT, 1.0, false), Err(GL_INVALID_ENUM));
    assert_eq!(s.set(GL_TEXTURE_2D, 1.0, false), Err(GL_INVALID_ENUM));
    assert_eq!(
        s.set(GL_UNPACK_ALIGNMENT, 3.0, false),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(s.seti(GL_UNPACK_ALIGNMENT, 0, false), Err(GL_INVALID_VALUE));
    assert_eq!(
        s.set(GL_UNPACK_SKIP_ROWS, -1.0, false),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        s.seti(GL_UNPACK_SKIP_IMAGES, -5, false),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        s.set(GL_UNPACK_SKIP_ROWS, f32::NAN, false),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(s.alignment, 4, "errors change nothing");
    s.seti(GL_UNPACK_ALIGNMENT, 8, false).unwrap();
    assert_eq!(s.alignment, 8);
    let mut p = PixelStore::default();
    p.seti(GL_PACK_SKIP_PIXELS, 3, true).unwrap();
    assert_eq!(p.get(GL_PACK_SKIP_PIXELS), Some(3));
    assert_eq!(PixelStore::is_pack_pname(GL_PACK_LSB_FIRST), Some(true));
    assert_eq!(PixelStore::is_pack_pname(GL_UNPACK_LSB_FIRST), Some(false));
    assert_eq!(PixelStore::is_pack_pname(GL_BLEND), None);
}

#[test]
fn byte_sizes() {
    let d = PixelStore::default();
    // 3×2 RGB ubyte: rows of 9 bytes padded to 12.
    assert_eq!(image_bytes(3, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, &d), Ok(21));
    let a1 = PixelStore::packed();
    assert_eq!(image_bytes(3, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, &a1), Ok(18));
    // Row length 5, skips: start = 1*3 + 2*16, span = start + 16 + 9.
    let s = PixelStore {
        row_length: 5,
        skip_pixels: 1,
        skip_rows: 2,
        ..d
    };
    assert_eq!(
        image_bytes(3, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, &s),
        Ok(35 + 16 + 9)
    );
    // Shorts with alignment 8: 3 RGB shorts = 18 bytes -> 24.
    let a8 = PixelStore { alignment: 8, ..d };
    assert_eq!(image_bytes(3, 2, 1, GL_RGB, GL_SHORT, &a8), Ok(24 + 18));
    // Element larger than alignment: no padding (k = nl).
    let a2 = PixelStore { alignment: 2, ..d };
    assert_eq!(image_bytes(3, 2, 1, GL_RGB, GL_FLOAT, &a2), Ok(72));
    // Packed: one element per group.
    assert_eq!(
        image_bytes(3, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &d),
        Ok(6)
    );
    assert_eq!(
        image_bytes(3, 2, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &d),
        Ok(8 + 6)
    );
    // Bitmap: ceil(10/8)=2 bytes, aligned to 4 per row.
    assert_eq!(
        image_bytes(10, 2, 1, GL_COLOR_INDEX, GL_BITMAP, &d),
        Ok(4 + 2)
    );
    assert_eq!(
        image_bytes(10, 2, 1, GL_COLOR_INDEX, GL_BITMAP, &a1),
        Ok(2 + 2)
    );
    let bs = PixelStore {
        skip_pixels: 7,
        ..a1
    };
    // Row stride stays 2 bytes (row length = width); the last row needs ceil(17/8) = 3.
    assert_eq!(
        image_bytes(10, 2, 1, GL_STENCIL_INDEX, GL_BITMAP, &bs),
        Ok(2 + 3)
    );
    // 3D: image height and skip images.
    let s3 = PixelStore {
        image_height: 4,
        skip_images: 1,
        ..a1
    };
    assert_eq!(
        image_bytes(2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, &s3),
        Ok(32 + 32 + 8 + 8)
    );
    assert_eq!(
        image_bytes(2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, &s3.for_2d()),
        Ok(16 + 8 + 8)
    );
    // Empty images span nothing.
    assert_eq!(image_bytes(0, 5, 1, GL_RGBA, GL_UNSIGNED_BYTE, &s), Ok(0));
}

#[test]
fn byte_size_errors() {
    let d = PixelStore::default();
    assert_eq!(
        image_bytes(-1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &d),
        Err(GL_INVALID_VALUE)
    );
    assert_eq!(
        image_bytes(i32::MAX, i32::MAX, i32::MAX, GL_RGBA, GL_FLOAT, &d),
        Err(GL_OUT_OF_MEMORY)
    );
    let huge = PixelStore {
        skip_images: i32::MAX,
        skip_rows: i32::MAX,
        row_length: i32::MAX,
        image_height: i32::MAX,
        ..d
    };
    assert_eq!(
        image_bytes(1, 1, 1, GL_RGBA, GL_FLOAT, &huge),
        Err(GL_OUT_OF_MEMORY)
    );
    assert_eq!(
        validate_format_type(GL_RGBA, GL_BITMAP),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(validate_format_type(GL_RGBA, 0x1234), Err(GL_INVALID_ENUM));
    assert_eq!(
        validate_format_type(GL_TEXTURE_2D, GL_FLOAT),
        Err(GL_INVALID_ENUM)
    );
    assert_eq!(
        validate_format_type(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        validate_format_type(GL_BGR, GL_UNSIGNED_BYTE_3_3_2),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        validate_format_type(GL_RGB, GL_UNSIGNED_INT_8_8_8_8),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        validate_format_type(GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV),
        Ok(())
    );
    assert_eq!(validate_format_type(GL_STENCIL_INDEX, GL_BITMAP), Ok(()));
}

#[test]
fn unpack_basic_formats() {
    let d = PixelStore::packed();
    let px = unpack_rgba(1, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &[51], &d).unwrap();
    assert_eq!(px, vec![[0.2, 0.2, 0.2, 1.0]]);
    let px = unpack_rgba(1, 1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, &[255, 0], &d).unwrap();
    assert_eq!(px, vec![[1.0, 1.0, 1.0, 0.0]]);
    let px = unpack_rgba(1, 1, 1, GL_BGR, GL_UNSIGNED_BYTE, &[255, 0, 51], &d).unwrap();
    assert_eq!(px, vec![[0.2, 0.0, 1.0, 1.0]]);
    let px = unpack_rgba(1, 1, 1, GL_GREEN, GL_UNSIGNED_BYTE, &[255], &d).unwrap();
    assert_eq!(px, vec![[0.0, 1.0, 0.0, 1.0]]);
    let px = unpack_rgba(1, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, &[0], &d).unwrap();
    assert_eq!(px, vec![[0.0, 0.0, 0.0, 0.0]]);
    // Signed: (2c+1)/255.
    let px = unpack_rgba(1, 1, 1, GL_RED, GL_BYTE, &[127], &d).unwrap();
    assert_eq!(px[0][0], 1.0);
    let px = unpack_rgba(1, 1, 1, GL_RED, GL_BYTE, &[0x80], &d).unwrap();
    assert_eq!(px[0][0], -1.0);
    // Floats unclamped.
    let px = unpack_rgba(1, 1, 1, GL_RED, GL_FLOAT, &2.5f32.to_ne_bytes(), &d).unwrap();
    assert_eq!(px[0][0], 2.5);
    // Unsigned int extremes.
    let px = unpack_rgba(
        1,
        1,
        1,
        GL_RED,
        GL_UNSIGNED_INT,
        &u32::MAX.to_ne_bytes(),
        &d,
    )
    .unwrap();
    assert_eq!(px[0][0], 1.0);
}

#[test]
fn unpack_swap_bytes_and_skips() {
    let s = PixelStore {
        swap_bytes: true,
        ..PixelStore::packed()
    };
    let v: u16 = 0x1234;
    let bytes = v.swap_bytes().to_ne_bytes();
    let px = unpack_rgba(1, 1, 1, GL_RED, GL_UNSIGNED_SHORT, &bytes, &s).unwrap();
    assert_eq!(px[0][0], 0x1234 as f32 / 65535.0);
    // Swap happens before packed fields are extracted.
    let v: u16 = 0xF800; // 565: red full
    let bytes = v.swap_bytes().to_ne_bytes();
    let px = unpack_rgba(1, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &bytes, &s).unwrap();
    assert_eq!(px[0], [1.0, 0.0, 0.0, 1.0]);
    // Sub-rectangle: a 2×2 window at (1,1) of a 4-wide RGBA image.
    let img: Vec<u8> = (0..4 * 3 * 4).map(|i| i as u8).collect();
    let sub = PixelStore {
        row_length: 4,
        skip_pixels: 1,
        skip_rows: 1,
        ..PixelStore::default()
    };
    let px = unpack_rgba(2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, &img, &sub).unwrap();
    assert_eq!(px[0][0] * 255.0, 20.0);
    assert_eq!(px[1][0] * 255.0, 24.0);
    assert_eq!(px[2][0] * 255.0, 36.0);
    // Too short.
    assert_eq!(
        unpack_rgba(2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, &img[..30], &sub),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        unpack_rgba(1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &[0; 4], &sub),
        Err(GL_INVALID_OPERATION)
    );
}

/// Every packed type: pack values k/(2^b − 1), unpack, get them back exactly.
#[test]
fn packed_round_trip() {
    let types = [
        (GL_UNSIGNED_BYTE_3_3_2, GL_RGB),
        (GL_UNSIGNED_BYTE_2_3_3_REV, GL_RGB),
        (GL_UNSIGNED_SHORT_5_6_5, GL_RGB),
        (GL_UNSIGNED_SHORT_5_6_5_REV, GL_RGB),
        (GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA),
        (GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_BGRA),
        (GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA),
        (GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_BGRA),
        (GL_UNSIGNED_INT_8_8_8_8, GL_RGBA),
        (GL_UNSIGNED_INT_8_8_8_8_REV, GL_BGRA),
        (GL_UNSIGNED_INT_10_10_10_2, GL_RGBA),
        (GL_UNSIGNED_INT_2_10_10_10_REV, GL_BGRA),
    ];
    for swap in [false, true] {
        let store = PixelStore {
            swap_bytes: swap,
            ..PixelStore::default()
        };
        for (ty, fmt) in types {
            let fields = format::packed_fields(ty);
            let slots = unpack::packed_slots(fmt);
            let mut src = Vec::new();
            for k in 0..5u32 {
                let mut p = [0.0, 0.0, 0.0, 1.0];
                for (c, &(_, bits)) in fields.iter().enumerate() {
                    let max = (1u32 << bits) - 1;
                    p[slots[c]] = ((k * 7 + c as u32 * 3) % (max + 1)) as f32 / max as f32;
                }
                src.push(p);
            }
            let n = image_bytes(5, 1, 1, fmt, ty, &store).unwrap();
            let mut buf = vec![0u8; n];
            pack_rgba(5, 1, fmt, ty, &src, &mut buf, &store).unwrap();
            let back = unpack_rgba(5, 1, 1, fmt, ty, &buf, &store).unwrap();
            for (a, b) in src.iter().zip(&back) {
                for c in 0..4 {
                    assert!((a[c] - b[c]).abs() < 1e-6, "{ty:#x} {fmt:#x} {a:?} {b:?}");
                }
            }
        }
    }
    // A known bit pattern: 5_6_5 pure green, 4_4_4_4_REV as BGRA.
    let mut b = [0u8; 2];
    pack_rgba(
        1,
        1,
        GL_RGB,
        GL_UNSIGNED_SHORT_5_6_5,
        &[[0.0, 1.0, 0.0, 1.0]],
        &mut b,
        &PixelStore::default(),
    )
    .unwrap();
    assert_eq!(u16::from_ne_bytes(b), 0x07E0);
    pack_rgba(
        1,
        1,
        GL_BGRA,
        GL_UNSIGNED_SHORT_4_4_4_4_REV,
        &[[1.0, 0.0, 0.0, 0.0]],
        &mut b,
        &PixelStore::default(),
    )
    .unwrap();
    // BGRA: 1st component (bits 3..0) is blue, 3rd (bits 11..8) is red.
    assert_eq!(u16::from_ne_bytes(b), 0x0F00);
}

#[test]
fn pack_types_and_luminance() {
    let d = PixelStore::packed();
    let src = [[0.5, 0.25, 0.5, 0.2]];
    let mut b = [0u8; 2];
    pack_rgba(1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, &src, &mut b, &d).unwrap();
    assert_eq!(b, [255, 51], "L = R+G+B clamped");
    let mut b = [0u8; 3];
    pack_rgba(1, 1, GL_BGR, GL_UNSIGNED_BYTE, &src, &mut b, &d).unwrap();
    assert_eq!(b, [128, 64, 128]);
    let mut b = [0u8; 1];
    pack_rgba(1, 1, GL_RED, GL_BYTE, &[[1.0, 0.0, 0.0, 0.0]], &mut b, &d).unwrap();
    assert_eq!(b[0] as i8, 127);
    let mut b = [0u8; 4];
    pack_rgba(1, 1, GL_RED, GL_FLOAT, &[[-3.0, 0.0, 0.0, 0.0]], &mut b, &d).unwrap();
    assert_eq!(f32::from_ne_bytes(b), 0.0, "clamped");
    pack_rgba(
        1,
        1,
        GL_RED,
        GL_UNSIGNED_INT,
        &[[1.0, 0.0, 0.0, 0.0]],
        &mut b,
        &d,
    )
    .unwrap();
    assert_eq!(u32::from_ne_bytes(b), u32::MAX);
    let mut b = [0u8; 2];
    pack_rgba(
        1,
        1,
        GL_ALPHA,
        GL_UNSIGNED_SHORT,
        &[[0.0, 0.0, 0.0, f32::NAN]],
        &mut b,
        &d,
    )
    .unwrap();
    assert_eq!(u16::from_ne_bytes(b), 0);
    // Swap bytes on packing.
    let sw = PixelStore {
        swap_bytes: true,
        ..d
    };
    pack_rgba(
        1,
        1,
        GL_RED,
        GL_UNSIGNED_SHORT,
        &[[1.0, 0.0, 0.0, 0.0]],
        &mut b,
        &sw,
    )
    .unwrap();
    assert_eq!(b, [255, 255]);
    assert_eq!(
        pack_rgba(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &src, &mut b, &d),
        Err(GL_INVALID_OPERATION)
    );
    assert_eq!(
        pack_rgba(1, 1, GL_RGBA, GL_FLOAT, &src, &mut b, &d),
        Err(GL_INVALID_OPERATION)
    );
}

#[test]
fn pack_leaves_padding_and_fast_paths_agree() {
    // 3×2 RGB with alignment 4: byte 9..12 of row 0 is padding and must survive.
    let src: Vec<[f32; 4]> = (0..6).map(|i| [i as f32 / 10.0, 0.5, 1.0, 1.0]).collect();
    let d = PixelStore::default();
    let mut buf = vec![0xAAu8; 21];
    pack_rgba(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &src, &mut buf, &d).unwrap();
    assert_eq!(&buf[9..12], &[0xAA; 3]);
    assert_eq!(buf[12], 77); // 0.3 * 255 = 76.5 -> 77
    // RGBA8 fast path equals the float path.
    let src8: Vec<[u8; 4]> = (0..12).map(|i| [i * 20, 255 - i, i, 7]).collect();
    let s = PixelStore {
        row_length: 5,
        skip_rows: 1,
        skip_pixels: 2,
        ..d
    };
    let n = image_bytes(4, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, &s).unwrap();
    let mut a = vec![1u8; n];
    let mut b = vec![1u8; n];
    pack_rgba8(4, 3, GL_RGBA, GL_UNSIGNED_BYTE, &src8, &mut a, &s).unwrap();
    let f: Vec<[f32; 4]> = src8.iter().map(|p| p.map(|c| c as f32 / 255.0)).collect();
    pack_rgba(4, 3, GL_RGBA, GL_UNSIGNED_BYTE, &f, &mut b, &s).unwrap();
    assert_eq!(a, b);
    // And unpacking gives back the bytes exactly.
    let back = unpack_rgba(4, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, &a, &s).unwrap();
    let back8: Vec<[u8; 4]> = back
        .iter()
        .map(|p| p.map(|c| (c * 255.0).round() as u8))
        .collect();
    assert_eq!(back8, src8);
}

#[test]
fn depth_and_stencil() {
    let d = PixelStore::packed();
    let mut b = [0u8; 8];
    pack_depth(2, 1, GL_UNSIGNED_SHORT, &[1.0, 0.5], &mut b[..4], &d).unwrap();
    assert_eq!(u16::from_ne_bytes([b[0], b[1]]), 65535);
    assert_eq!(u16::from_ne_bytes([b[2], b[3]]), 32768);
    let z = unpack_depth(2, 1, 1, GL_UNSIGNED_SHORT, &b[..4], &d).unwrap();
    assert_eq!(z[0], 1.0);
    pack_depth(2, 1, GL_FLOAT, &[2.0, -1.0], &mut b, &d).unwrap();
    assert_eq!(f32::from_ne_bytes([b[0], b[1], b[2], b[3]]), 1.0);
    assert_eq!(f32::from_ne_bytes([b[4], b[5], b[6], b[7]]), 0.0);
    pack_depth(1, 1, GL_UNSIGNED_INT, &[1.0], &mut b, &d).unwrap();
    assert_eq!(u32::from_ne_bytes([b[0], b[1], b[2], b[3]]), u32::MAX);
    // Stencil masks and bitmaps.
    let mut s = [0u8; 2];
    pack_stencil(2, 1, GL_BYTE, &[0xff, 0x80], &mut s, &d).unwrap();
    assert_eq!(s, [0x7f, 0x00]);
    let mut bits = [0xF0u8; 1];
    pack_stencil(3, 1, GL_BITMAP, &[1, 0, 1], &mut bits, &d).unwrap();
    assert_eq!(bits[0], 0b1011_0000);
    let lsb = PixelStore {
        lsb_first: true,
        ..d
    };
    let mut bits = [0u8; 1];
    pack_stencil(3, 1, GL_BITMAP, &[1, 0, 1], &mut bits, &lsb).unwrap();
    assert_eq!(bits[0], 0b0000_0101);
    let idx = unpack_indices(3, 1, 1, GL_STENCIL_INDEX, GL_BITMAP, &bits, &lsb).unwrap();
    assert_eq!(idx, vec![1, 0, 1]);
    let idx = unpack_indices(2, 1, 1, GL_COLOR_INDEX, GL_SHORT, &[0xff, 0xff, 5, 0], &d).unwrap();
    assert_eq!(idx, vec![-1, 5]);
}

#[test]
fn transfer_scale_bias_and_maps() {
    let mut t = PixelTransfer::default();
    assert!(t.is_identity());
    t.set(GL_RED_SCALE, 2.0).unwrap();
    t.set(GL_ALPHA_BIAS, -0.5).unwrap();
    let px = unpack_rgba_with(
        1,
        1,
        1,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        &[51, 0, 0, 255],
        &PixelStore::packed(),
        &t,
    )
    .unwrap();
    assert!((px[0][0] - 0.4).abs() < 1e-6);
    assert_eq!(px[0][3], 0.5);
    assert_eq!(t.set(GL_TEXTURE_2D, 1.0), Err(GL_INVALID_ENUM));
    assert_eq!(
        t.set_map(GL_PIXEL_MAP_I_TO_R, &[0.0, 1.0, 0.5]),
        Err(GL_INVALID_VALUE)
    );
    t.set_map(GL_PIXEL_MAP_I_TO_R, &[0.0, 1.0]).unwrap();
    assert_eq!(t.index_to_rgba(3)[0], 1.0);
    // Default maps send every index to 0.
    assert_eq!(PixelTransfer::default().index_to_rgba(9), [0.0; 4]);
    t.set(GL_INDEX_SHIFT, -1.0).unwrap();
    assert_eq!(t.shift_offset(6), 3);
}

#[test]
fn zero_sized_images_never_index() {
    let s = PixelStore {
        skip_rows: 1000,
        skip_pixels: 1000,
        ..PixelStore::default()
    };
    for (w, h) in [(0, 5), (5, 0), (0, 0)] {
        assert_eq!(
            unpack_rgba(w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE, &[], &s),
            Ok(vec![])
        );
        assert_eq!(
            pack_rgba(w, h, GL_RGBA, GL_UNSIGNED_BYTE, &[], &mut [], &s),
            Ok(())
        );
        assert_eq!(
            pack_rgba8(w, h, GL_RGBA, GL_UNSIGNED_BYTE, &[], &mut [], &s),
            Ok(())
        );
        assert_eq!(pack_rgba(w, h, GL_RGB, GL_FLOAT, &[], &mut [], &s), Ok(()));
        assert_eq!(pack_depth(w, h, GL_FLOAT, &[], &mut [], &s), Ok(()));
        assert_eq!(unpack_depth(w, h, 1, GL_FLOAT, &[], &s), Ok(vec![]));
    }
}

/// `pack_rgba8_rows` (glReadPixels' row-by-row path) packs what `pack_rgba8` packs for
/// every format it takes, under every alignment, row length (overlapping rows
/// included), skip and swap setting, and leaves the bytes between rows alone.
#[test]
fn pack_rows_match_the_image_pack() {
    let (w, h) = (7, 5);
    let src: Vec<[u8; 4]> = (0..w * h)
        .map(|k| {
            let k = k as u8;
            [k, k.wrapping_mul(3), k.wrapping_mul(7) ^ 0x55, 255 - k]
        })
        .collect();
    for format in [GL_RGBA, GL_BGRA, GL_RGB, GL_BGR] {
        for alignment in [1, 2, 4, 8] {
            for row_length in [0, 3, 9] {
                for (skip_rows, skip_pixels) in [(0, 0), (1, 2)] {
                    for swap_bytes in [false, true] {
                        let store = PixelStore {
                            alignment,
                            row_length,
                            skip_rows,
                            skip_pixels,
                            swap_bytes,
                            ..PixelStore::default()
                        };
                        let mut a = vec![0xa5u8; 1024];
                        let mut b = a.clone();
                        let ra = pack_rgba8(w, h, format, GL_UNSIGNED_BYTE, &src, &mut a, &store);
                        let rb = pack_rgba8_rows(w, h, format, &mut b, &store, |y, out| {
                            out.copy_from_slice(&src[y * w as usize..(y + 1) * w as usize])
                        });
                        let what = format!(
                            "{format:#x} align {alignment} row length {row_length} skips {skip_rows},{skip_pixels} swap {swap_bytes}"
                        );
                        assert_eq!(ra, rb, "{what}");
                        assert_eq!(a, b, "{what}");
                    }
                }
            }
        }
    }
}
