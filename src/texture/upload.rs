//! glTexImage*, glTexSubImage*, glCopyTexImage*, glCopyTexSubImage* (sections 3.8.1,
//! 3.8.2, 3.8.11) and automatic mipmap generation (3.8.8).

use std::sync::{Arc, LazyLock};

use super::format::{
    BaseFormat, base_internal_format, base_internal_format_for_copy, component_sizes,
    recorded_internal_format,
};
use super::image::{
    TexImage, Texels, is_depth_stencil_format, restore_color, store_color, store_depth,
};
use super::object::{TextureObject, face_index, is_rectangle_target, level_limit, next_size};
use crate::gl::*;
use crate::pixel::{
    PixelStore, PixelTransfer, image_layout, unpack_depth, unpack_packed_stencil, unpack_rgba_with,
    validate_format_type,
};

static IDENTITY: LazyLock<PixelTransfer> = LazyLock::new(PixelTransfer::default);

/// Dimensionality of an image target: 1, 2 (2D, cube faces, the cube map proxy) or 3;
/// `None` when `target` is not an image target. The ffi of glTexImageND /
/// glTexSubImageND / glCopyTex*ND must check `target_dims(target) == Some(N)` and record
/// INVALID_ENUM otherwise before calling in here (the functions below cannot tell a
/// glTexImage1D(GL_TEXTURE_2D, …) from a glTexImage2D with height 1).
pub fn target_dims(target: GLenum) -> Option<u8> {
    Some(match target {
        GL_TEXTURE_1D | GL_PROXY_TEXTURE_1D => 1,
        GL_TEXTURE_2D
        | GL_PROXY_TEXTURE_2D
        | GL_TEXTURE_RECTANGLE_ARB
        | GL_PROXY_TEXTURE_RECTANGLE_ARB
        | GL_PROXY_TEXTURE_CUBE_MAP
        | GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => 2,
        GL_TEXTURE_3D | GL_PROXY_TEXTURE_3D => 3,
        _ => return None,
    })
}

/// True for the five proxy targets.
pub fn is_proxy_target(target: GLenum) -> bool {
    matches!(
        target,
        GL_PROXY_TEXTURE_1D
            | GL_PROXY_TEXTURE_2D
            | GL_PROXY_TEXTURE_3D
            | GL_PROXY_TEXTURE_CUBE_MAP
            | GL_PROXY_TEXTURE_RECTANGLE_ARB
    )
}

fn is_cube_face(target: GLenum) -> bool {
    (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target)
        || target == GL_PROXY_TEXTURE_CUBE_MAP
}

/// Checks one specified dimension. Equation 3.13 asks for 0 or 2^n + 2·border;
/// ARB_texture_non_power_of_two (claimed) lifts the power of two, leaving any size of at
/// least the two border texels (a zero inner size makes the texture incomplete).
fn valid_size(size: i32, border: i32) -> bool {
    size == 0 || size >= 2 * border
}

/// Pixel data for the texture from the framebuffer (glCopyTex*), already through pixel
/// transfer, rows bottom to top.
#[derive(Clone, Debug, PartialEq)]
pub enum CopyData {
    Rgba(Vec<[f32; 4]>),
    /// Depth from a framebuffer without a stencil buffer.
    Depth(Vec<f32>),
    /// Depth and stencil indices (after the index transfer), from one with both.
    DepthStencil(Vec<f32>, Vec<u8>),
}

enum Source<'a> {
    Client {
        format: GLenum,
        type_: GLenum,
        data: Option<&'a [u8]>,
        store: &'a PixelStore,
        transfer: &'a PixelTransfer,
    },
    Copy(CopyData),
}

/// The validated shape of a TexImage call.
struct Shape {
    dims: u8,
    face: usize,
    level: usize,
    w: i32,
    h: i32,
    d: i32,
    border: i32,
    base: BaseFormat,
    internal_format: i32,
    proxy: bool,
    fits: bool,
}

/// The most texels softgl stores for one image (one level of one face): 2^25, 128 MiB
/// of RGBA8 or 32-bit depth, so that what a proxy accepts can really be allocated and
/// filled on a machine shared with other work. A 4096² 2D texture (MAX_TEXTURE_SIZE)
/// fits; MAX_3D_TEXTURE_SIZE allows 1024³, of which a proxy accepts up to 256×256×512.
pub const MAX_IMAGE_TEXELS: u64 = 1 << 25;

#[allow(clippy::too_many_arguments)]
fn check_image(
    target: GLenum,
    level: i32,
    internalformat: i32,
    width: i32,
    height: i32,
    depth: i32,
    border: i32,
    max_size: i32,
    copy: bool,
) -> Result<Shape, GLenum> {
    let dims = target_dims(target).ok_or(GL_INVALID_ENUM)?;
    let proxy = is_proxy_target(target);
    if copy && (proxy || dims == 3) {
        return Err(GL_INVALID_ENUM);
    }
    if level < 0 || level > level_limit(target, max_size) {
        return Err(GL_INVALID_VALUE);
    }
    let base = if copy {
        base_internal_format_for_copy(internalformat).ok_or(GL_INVALID_ENUM)?
    } else {
        base_internal_format(internalformat).ok_or(GL_INVALID_VALUE)?
    };
    let h = if dims >= 2 { height } else { 1 };
    let d = if dims >= 3 { depth } else { 1 };
    // ARB_texture_rectangle: a rectangle texture has no border.
    let max_border = if is_rectangle_target(target) { 0 } else { 1 };
    if !(0..=max_border).contains(&border) {
        return Err(GL_INVALID_VALUE);
    }
    if width < 0 || h < 0 || d < 0 {
        return Err(GL_INVALID_VALUE);
    }
    if !valid_size(width, border)
        || (dims >= 2 && !valid_size(h, border))
        || (dims >= 3 && !valid_size(d, border))
    {
        return Err(GL_INVALID_VALUE);
    }
    if is_cube_face(target) && width != h {
        return Err(GL_INVALID_VALUE);
    }
    // GL 1.5 (3.8.1) takes depth images for 1D and 2D targets only; GL 3.0 added cube
    // maps, and softgl takes them too, as Mesa does at every version: programs render
    // point-light shadows into depth cube faces, and piglit's copyteximage expects them.
    // 3D depth images stay INVALID_OPERATION (they never became legal).
    if base == BaseFormat::DepthComponent && dims == 3 {
        return Err(GL_INVALID_OPERATION);
    }
    // Maximum sizes at this level: 2^(k − level) + 2·border.
    let limit = (max_size.max(1) >> level).max(1);
    let fits = width - 2 * border <= limit
        && (dims < 2 || h - 2 * border <= limit)
        && (dims < 3 || d - 2 * border <= limit);
    if !fits && !proxy {
        return Err(GL_INVALID_VALUE);
    }
    // Within the size limits but beyond the storage softgl will allocate for one image:
    // a proxy answers that it does not fit, the real target runs out of memory.
    let in_memory = width as u64 * h as u64 * d as u64 <= MAX_IMAGE_TEXELS;
    if !in_memory && !proxy {
        return Err(GL_OUT_OF_MEMORY);
    }
    let fits = fits && in_memory;
    Ok(Shape {
        dims,
        face: face_index(target),
        level: level as usize,
        w: width,
        h,
        d,
        border,
        base,
        internal_format: recorded_internal_format(internalformat),
        proxy,
        fits,
    })
}

fn check_client_format(base: BaseFormat, format: GLenum, type_: GLenum) -> Result<(), GLenum> {
    validate_format_type(format, type_)?;
    // Section 3.8.1: "the format STENCIL_INDEX is not allowed". The spec names no
    // error; no texture takes stencil indices, so this is the depth/colour mismatch
    // rule's INVALID_OPERATION, as Mesa records.
    if format == GL_STENCIL_INDEX {
        return Err(GL_INVALID_OPERATION);
    }
    // Depth textures (DEPTH_COMPONENT or DEPTH_STENCIL base) take depth or
    // depth/stencil data, all others colour data (EXT_packed_depth_stencil 3.8.1).
    let depth_data = matches!(format, GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL);
    if depth_data != (base == BaseFormat::DepthComponent) {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(())
}

/// glTexImage1D/2D/3D (1D: height and depth are ignored; 2D: depth is ignored). Does
/// every check of section 3.8.1 except the context-level ones (no context, inside
/// Begin/End, and `target_dims(target) == Some(N)` for the entry point). `max_size` is
/// MAX_TEXTURE_SIZE, MAX_3D_TEXTURE_SIZE or MAX_CUBE_MAP_TEXTURE_SIZE as the target
/// requires. `pixels == None` (a NULL pointer) defines the image with zero texels.
/// Proxy targets never fail for size: a proxy that would not fit has its level cleared
/// (all size state 0). `obj` is the object bound to the target (the context's proxy
/// object for a proxy target).
#[allow(clippy::too_many_arguments)]
pub fn tex_image(
    obj: &mut TextureObject,
    target: GLenum,
    level: i32,
    internalformat: i32,
    width: i32,
    height: i32,
    depth: i32,
    border: i32,
    format: GLenum,
    type_: GLenum,
    pixels: Option<&[u8]>,
    unpack: &PixelStore,
    max_size: i32,
) -> Result<(), GLenum> {
    tex_image_transfer(
        obj,
        target,
        level,
        internalformat,
        width,
        height,
        depth,
        border,
        format,
        type_,
        pixels,
        unpack,
        &IDENTITY,
        max_size,
    )
}

/// [`tex_image`] with the context's pixel transfer state applied to the groups.
#[allow(clippy::too_many_arguments)]
pub fn tex_image_transfer(
    obj: &mut TextureObject,
    target: GLenum,
    level: i32,
    internalformat: i32,
    width: i32,
    height: i32,
    depth: i32,
    border: i32,
    format: GLenum,
    type_: GLenum,
    pixels: Option<&[u8]>,
    unpack: &PixelStore,
    transfer: &PixelTransfer,
    max_size: i32,
) -> Result<(), GLenum> {
    let shape = check_image(
        target,
        level,
        internalformat,
        width,
        height,
        depth,
        border,
        max_size,
        false,
    )?;
    check_client_format(shape.base, format, type_)?;
    let src = Source::Client {
        format,
        type_,
        data: pixels,
        store: unpack,
        transfer,
    };
    define(obj, &shape, src)
}

/// glCopyTexImage1D/2D. `read(depth)` obtains the `width × height` framebuffer
/// rectangle after pixel transfer — depth values when `depth` is true — and may fail
/// (INVALID_OPERATION when there is no depth buffer); it is called only after every
/// argument check has passed.
#[allow(clippy::too_many_arguments)]
pub fn copy_tex_image(
    obj: &mut TextureObject,
    target: GLenum,
    level: i32,
    internalformat: i32,
    width: i32,
    height: i32,
    border: i32,
    max_size: i32,
    read: impl FnOnce(bool) -> Result<CopyData, GLenum>,
) -> Result<(), GLenum> {
    let shape = check_image(
        target,
        level,
        internalformat,
        width,
        height,
        1,
        border,
        max_size,
        true,
    )?;
    let data = read(shape.base == BaseFormat::DepthComponent)?;
    define(obj, &shape, Source::Copy(data))
}

fn define(obj: &mut TextureObject, s: &Shape, src: Source) -> Result<(), GLenum> {
    let sizes = component_sizes(s.internal_format, s.base);
    if s.proxy {
        let img = s.fits.then(|| {
            Arc::new(TexImage {
                width: s.w,
                height: s.h,
                depth: s.d,
                border: s.border,
                internal_format: s.internal_format,
                base: s.base,
                sizes,
                dims: s.dims,
                texels: Texels::None,
                stencil: Vec::new(),
            })
        });
        obj.set_image(s.face, s.level, img);
        return Ok(());
    }
    // Ask for the image's memory before converting into it: its texels, a stencil
    // index each, and a conversion's RGBA f32 intermediate. A size the system cannot
    // give (the cap of 2^25 texels still allows 2.5 GiB of it) is GL_OUT_OF_MEMORY and
    // leaves the old image, where `vec!` would abort the program.
    let count = s.w as usize * s.h as usize * s.d as usize;
    if Vec::<u8>::new()
        .try_reserve_exact(count.saturating_mul(4 + 1 + 16))
        .is_err()
    {
        return Err(GL_OUT_OF_MEMORY);
    }
    let depth_tex = s.base == BaseFormat::DepthComponent;
    // A DEPTH_STENCIL image keeps stencil indices: from DEPTH_STENCIL data or a copy,
    // 0 otherwise (the spec leaves them undefined for DEPTH_COMPONENT data).
    let stencil = if !is_depth_stencil_format(s.internal_format) {
        Vec::new()
    } else {
        match &src {
            Source::Client {
                format: GL_DEPTH_STENCIL,
                data: Some(data),
                store,
                transfer,
                ..
            } => {
                let store = if s.dims == 3 { **store } else { store.for_2d() };
                packed_stencil(s.w, s.h, s.d, data, &store, transfer)?
            }
            // A copy needs a stencil buffer to copy stencil from.
            Source::Copy(CopyData::Depth(_)) => return Err(GL_INVALID_OPERATION),
            Source::Copy(CopyData::DepthStencil(_, st)) if st.len() >= count => {
                st[..count].to_vec()
            }
            _ => vec![0; count],
        }
    };
    let texels = match src {
        Source::Client {
            format,
            type_,
            data,
            store,
            transfer,
        } => {
            let store = if s.dims == 3 { *store } else { store.for_2d() };
            match data {
                None => empty_texels(s.base, &sizes, count),
                Some(data) => convert_client(
                    s.base, &sizes, s.w, s.h, s.d, format, type_, data, &store, transfer,
                )?,
            }
        }
        Source::Copy(data) => convert_copy(s.base, &sizes, count, data)?,
    };
    debug_assert_eq!(depth_tex, matches!(texels, Texels::Depth(_)));
    let img = TexImage {
        width: s.w,
        height: s.h,
        depth: s.d,
        border: s.border,
        internal_format: s.internal_format,
        base: s.base,
        sizes,
        dims: s.dims,
        texels,
        stencil,
    };
    obj.set_image(s.face, s.level, Some(Arc::new(img)));
    if obj.params.generate_mipmap && s.level as i32 == obj.params.base_level {
        generate_mipmaps(obj, s.face);
    }
    Ok(())
}

/// DEPTH_STENCIL client data's stencil indices through the index transfer, masked to
/// the texture's 8 stencil bits.
fn packed_stencil(
    w: i32,
    h: i32,
    d: i32,
    data: &[u8],
    store: &PixelStore,
    transfer: &PixelTransfer,
) -> Result<Vec<u8>, GLenum> {
    Ok(unpack_packed_stencil(w, h, d, data, store)?
        .into_iter()
        .map(|i| transfer.stencil(i) as u8)
        .collect())
}

fn empty_texels(base: BaseFormat, sizes: &[u8; 7], count: usize) -> Texels {
    if base == BaseFormat::DepthComponent {
        Texels::Depth(vec![0; count])
    } else {
        Texels::Color(vec![store_color(base, sizes, [0.0; 4]); count])
    }
}

fn convert_copy(
    base: BaseFormat,
    sizes: &[u8; 7],
    count: usize,
    data: CopyData,
) -> Result<Texels, GLenum> {
    match (base == BaseFormat::DepthComponent, data) {
        (true, CopyData::Depth(z) | CopyData::DepthStencil(z, _)) if z.len() >= count => Ok(
            Texels::Depth(z[..count].iter().map(|&d| store_depth(sizes, d)).collect()),
        ),
        (false, CopyData::Rgba(p)) if p.len() >= count => Ok(Texels::Color(
            p[..count]
                .iter()
                .map(|&c| store_color(base, sizes, c))
                .collect(),
        )),
        _ => Err(GL_INVALID_OPERATION),
    }
}

/// 8-bit formats the fast upload path copies byte by byte: element order → RGBA slots.
fn ubyte_slots(format: GLenum) -> Option<&'static [usize]> {
    Some(match format {
        GL_RGBA => &[0, 1, 2, 3],
        GL_RGB => &[0, 1, 2],
        GL_BGRA => &[2, 1, 0, 3],
        GL_BGR => &[2, 1, 0],
        GL_LUMINANCE => &[0],
        GL_LUMINANCE_ALPHA => &[0, 3],
        GL_ALPHA => &[3],
        _ => return None,
    })
}

/// One row of 8-bit groups of `format` (one of `ubyte_slots`) as RGBA into `out` (as
/// many texels as the row has groups), L copied to R, G and B, then expanded to `base`
/// (table 3.15): the loop is chosen once per row, not per texel.
fn ubyte_row(format: GLenum, base: BaseFormat, row: &[u8], out: &mut [[u8; 4]]) {
    match format {
        GL_RGBA => out.copy_from_slice(row.as_chunks::<4>().0),
        GL_RGB => {
            for (o, g) in out.iter_mut().zip(row.as_chunks::<3>().0) {
                *o = [g[0], g[1], g[2], 255];
            }
        }
        GL_BGRA => {
            for (o, g) in out.iter_mut().zip(row.as_chunks::<4>().0) {
                *o = [g[2], g[1], g[0], g[3]];
            }
        }
        GL_BGR => {
            for (o, g) in out.iter_mut().zip(row.as_chunks::<3>().0) {
                *o = [g[2], g[1], g[0], 255];
            }
        }
        GL_LUMINANCE => {
            for (o, &l) in out.iter_mut().zip(row) {
                *o = [l, l, l, 255];
            }
        }
        GL_LUMINANCE_ALPHA => {
            for (o, g) in out.iter_mut().zip(row.as_chunks::<2>().0) {
                *o = [g[0], g[0], g[0], g[1]];
            }
        }
        GL_ALPHA => {
            for (o, &a) in out.iter_mut().zip(row) {
                *o = [0, 0, 0, a];
            }
        }
        _ => {}
    }
    // Table 3.15 with the base outside the loop (RGB groups already are RGB texels).
    fn each(out: &mut [[u8; 4]], f: impl Fn([u8; 4]) -> [u8; 4]) {
        for p in out {
            *p = f(*p);
        }
    }
    match (base, format) {
        (BaseFormat::Rgba, _) | (BaseFormat::Rgb, GL_RGB | GL_BGR) => {}
        (BaseFormat::Alpha, _) => each(out, |p| expand_u8(BaseFormat::Alpha, p)),
        (BaseFormat::Luminance, _) => each(out, |p| expand_u8(BaseFormat::Luminance, p)),
        (BaseFormat::LuminanceAlpha, _) => each(out, |p| expand_u8(BaseFormat::LuminanceAlpha, p)),
        (BaseFormat::Intensity, _) => each(out, |p| expand_u8(BaseFormat::Intensity, p)),
        (BaseFormat::Rgb, _) => each(out, |p| expand_u8(BaseFormat::Rgb, p)),
        (b, _) => each(out, |p| expand_u8(b, p)),
    }
}

#[allow(clippy::too_many_arguments)]
fn convert_client(
    base: BaseFormat,
    sizes: &[u8; 7],
    w: i32,
    h: i32,
    d: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    store: &PixelStore,
    transfer: &PixelTransfer,
) -> Result<Texels, GLenum> {
    if w == 0 || h == 0 || d == 0 {
        return Ok(empty_texels(base, sizes, 0));
    }
    if base == BaseFormat::DepthComponent {
        let mut z = unpack_depth(w, h, d, type_, data, store)?;
        transfer.apply_depth(&mut z);
        return Ok(Texels::Depth(
            z.iter().map(|&v| store_depth(sizes, v)).collect(),
        ));
    }
    let full_precision = sizes[..6].iter().all(|&b| b == 0 || b == 8);
    if type_ == GL_UNSIGNED_BYTE
        && transfer.is_rgba_identity()
        && full_precision
        && ubyte_slots(format).is_some()
    {
        // Fast path: ubyte c/255 stored at 8 bits is c again, so skip the floats.
        let l = image_layout(w, h, d, format, type_, store)?;
        if data.len() < l.span {
            return Err(GL_INVALID_OPERATION);
        }
        use rayon::prelude::*;
        let mut out = vec![[0u8; 4]; l.width * l.height * l.depth];
        let row = |(r, o): (usize, &mut [[u8; 4]])| {
            let (z, y) = (r / l.height, r % l.height);
            let row = &data[l.offset(0, y, z)..][..l.width * l.group_bytes];
            ubyte_row(format, base, row, o);
        };
        // Rows are independent: large images convert on the rasterizer's threads.
        if out.len() >= 1 << 16 {
            crate::raster::in_pool(|| out.par_chunks_mut(l.width).enumerate().for_each(row));
        } else {
            out.chunks_mut(l.width).enumerate().for_each(row);
        }
        return Ok(Texels::Color(out));
    }
    let px = unpack_rgba_with(w, h, d, format, type_, data, store, transfer)?;
    Ok(Texels::Color(
        px.into_iter()
            .map(|p| store_color(base, sizes, p))
            .collect(),
    ))
}

/// Table 3.15 then 3.21 on an 8-bit RGBA group.
#[inline]
fn expand_u8(base: BaseFormat, p: [u8; 4]) -> [u8; 4] {
    match base {
        BaseFormat::Alpha => [0, 0, 0, p[3]],
        BaseFormat::Luminance | BaseFormat::DepthComponent => [p[0], p[0], p[0], 255],
        BaseFormat::LuminanceAlpha => [p[0], p[0], p[0], p[3]],
        BaseFormat::Intensity => [p[0]; 4],
        BaseFormat::Rgb => [p[0], p[1], p[2], 255],
        BaseFormat::Rgba => p,
        BaseFormat::Red => [p[0], 0, 0, 255],
        BaseFormat::Rg => [p[0], p[1], 0, 255],
    }
}

/// The validated region of a TexSubImage call, in texel coordinates.
struct Region {
    face: usize,
    level: usize,
    x: i32,
    y: i32,
    z: i32,
    w: i32,
    h: i32,
    d: i32,
}

#[allow(clippy::too_many_arguments)]
fn check_region(
    obj: &TextureObject,
    target: GLenum,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    width: i32,
    height: i32,
    depth: i32,
    max_size: i32,
    client_format: Option<(GLenum, GLenum)>,
) -> Result<(Region, BaseFormat), GLenum> {
    let dims = target_dims(target).ok_or(GL_INVALID_ENUM)?;
    if is_proxy_target(target) {
        return Err(GL_INVALID_ENUM);
    }
    if level < 0 || level > level_limit(target, max_size) {
        return Err(GL_INVALID_VALUE);
    }
    let (y, h) = if dims >= 2 { (yoffset, height) } else { (0, 1) };
    let (z, d) = if dims >= 3 { (zoffset, depth) } else { (0, 1) };
    if width < 0 || h < 0 || d < 0 {
        return Err(GL_INVALID_VALUE);
    }
    if let Some((format, type_)) = client_format {
        validate_format_type(format, type_)?;
        if format == GL_STENCIL_INDEX {
            return Err(GL_INVALID_OPERATION);
        }
    }
    let face = face_index(target);
    let img = obj.image(face, level).ok_or(GL_INVALID_OPERATION)?;
    let b = img.border as i64;
    let out = |off: i32, len: i32, size: i32, bordered: bool| {
        let bb = if bordered { b } else { 0 };
        (off as i64) < -bb || off as i64 + len as i64 > size as i64 - bb
    };
    if out(xoffset, width, img.width, true)
        || out(y, h, img.height, dims >= 2)
        || out(z, d, img.depth, dims >= 3)
    {
        return Err(GL_INVALID_VALUE);
    }
    if let Some((format, _)) = client_format {
        let depth_data = matches!(format, GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL);
        if depth_data != (img.base == BaseFormat::DepthComponent) {
            return Err(GL_INVALID_OPERATION);
        }
    }
    Ok((
        Region {
            face,
            level: level as usize,
            x: xoffset,
            y,
            z,
            w: width,
            h,
            d,
        },
        img.base,
    ))
}

/// glTexSubImage1D/2D/3D: replaces a region of an existing image (offsets may address
/// the border, figure 3.10). Errors: INVALID_ENUM for a proxy target, INVALID_VALUE for
/// a bad level, negative size or a region outside the image, the format/type errors,
/// INVALID_OPERATION when the level was never specified or depth/colour data do not
/// match the image. `pixels == None` checks everything and changes nothing.
#[allow(clippy::too_many_arguments)]
pub fn tex_sub_image(
    obj: &mut TextureObject,
    target: GLenum,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    pixels: Option<&[u8]>,
    unpack: &PixelStore,
    max_size: i32,
) -> Result<(), GLenum> {
    tex_sub_image_transfer(
        obj, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type_, pixels,
        unpack, &IDENTITY, max_size,
    )
}

/// [`tex_sub_image`] with pixel transfer.
#[allow(clippy::too_many_arguments)]
pub fn tex_sub_image_transfer(
    obj: &mut TextureObject,
    target: GLenum,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    pixels: Option<&[u8]>,
    unpack: &PixelStore,
    transfer: &PixelTransfer,
    max_size: i32,
) -> Result<(), GLenum> {
    let (r, base) = check_region(
        obj,
        target,
        level,
        xoffset,
        yoffset,
        zoffset,
        width,
        height,
        depth,
        max_size,
        Some((format, type_)),
    )?;
    let Some(data) = pixels else {
        return Ok(());
    };
    if r.w == 0 || r.h == 0 || r.d == 0 {
        return Ok(());
    }
    let dims = target_dims(target).unwrap_or(2);
    let store = if dims == 3 { *unpack } else { unpack.for_2d() };
    let img = obj.image(r.face, level);
    let sizes = img.map(|i| i.sizes).unwrap_or([8; 7]);
    let has_stencil = img.is_some_and(|i| i.has_stencil());
    let texels = convert_client(
        base, &sizes, r.w, r.h, r.d, format, type_, data, &store, transfer,
    )?;
    // DEPTH_COMPONENT data leaves a depth/stencil image's stencil as it was.
    let stencil = if has_stencil && format == GL_DEPTH_STENCIL {
        Some(packed_stencil(r.w, r.h, r.d, data, &store, transfer)?)
    } else {
        None
    };
    write_region(obj, &r, texels, stencil);
    Ok(())
}

/// glCopyTexSubImage1D/2D/3D: `read(depth)` returns the `width × height` rectangle
/// (the 3D form writes one slice at `zoffset`).
#[allow(clippy::too_many_arguments)]
pub fn copy_tex_sub_image(
    obj: &mut TextureObject,
    target: GLenum,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    width: i32,
    height: i32,
    max_size: i32,
    read: impl FnOnce(bool) -> Result<CopyData, GLenum>,
) -> Result<(), GLenum> {
    let (r, base) = check_region(
        obj, target, level, xoffset, yoffset, zoffset, width, height, 1, max_size, None,
    )?;
    if r.w == 0 || r.h == 0 {
        return Ok(());
    }
    let data = read(base == BaseFormat::DepthComponent)?;
    let img = obj.image(r.face, level);
    let sizes = img.map(|i| i.sizes).unwrap_or([8; 7]);
    let has_stencil = img.is_some_and(|i| i.has_stencil());
    let count = r.w as usize * r.h as usize;
    let stencil = match &data {
        _ if !has_stencil => None,
        CopyData::DepthStencil(_, st) if st.len() >= count => Some(st[..count].to_vec()),
        // Stencil is required and there is no stencil buffer.
        _ => return Err(GL_INVALID_OPERATION),
    };
    let texels = convert_copy(base, &sizes, count, data)?;
    write_region(obj, &r, texels, stencil);
    Ok(())
}

fn write_region(obj: &mut TextureObject, r: &Region, texels: Texels, stencil: Option<Vec<u8>>) {
    let base_level = obj.params.base_level;
    let regen = obj.params.generate_mipmap && r.level as i32 == base_level;
    {
        let levels = obj.face_levels_mut(r.face);
        let Some(Some(arc)) = levels.get_mut(r.level) else {
            return;
        };
        let img = Arc::make_mut(arc);
        // Row by row: check_region kept the region inside the image, so each row is one
        // run of storage; a row that is not (never expected) is left out.
        let w = r.w.max(0) as usize;
        let mut n = 0usize;
        for k in 0..r.d {
            for j in 0..r.h {
                let dst = img.index(r.x, r.y + j, r.z + k);
                let last = img.index(r.x + r.w - 1, r.y + j, r.z + k);
                if let (Some(dst), Some(last)) = (dst, last)
                    && last + 1 == dst + w
                {
                    match (&mut img.texels, &texels) {
                        (Texels::Color(v), Texels::Color(s)) => {
                            if let (Some(d), Some(s)) = (v.get_mut(dst..dst + w), s.get(n..n + w)) {
                                d.copy_from_slice(s);
                            }
                        }
                        (Texels::Depth(v), Texels::Depth(s)) => {
                            if let (Some(d), Some(s)) = (v.get_mut(dst..dst + w), s.get(n..n + w)) {
                                d.copy_from_slice(s);
                            }
                        }
                        _ => {}
                    }
                    if let Some(s) = &stencil
                        && let (Some(d), Some(s)) =
                            (img.stencil.get_mut(dst..dst + w), s.get(n..n + w))
                    {
                        d.copy_from_slice(s);
                    }
                }
                n += w;
            }
        }
    }
    if regen {
        generate_mipmaps(obj, r.face);
    }
}

/// GENERATE_MIPMAP (section 3.8.8): replaces levels base+1 … p of `face` with repeated
/// 2×2(×2) box-filter reductions of the level-base image (rounding to nearest, then to
/// the storage precision). Thin dimensions of 1 average only along the others. Border
/// texels of derived levels copy the nearest interior texel.
pub fn generate_mipmaps(obj: &mut TextureObject, face: usize) {
    // A rectangle texture has only level 0 (GENERATE_MIPMAP leaves it alone, as Mesa).
    if is_rectangle_target(obj.target) {
        return;
    }
    let base_level = obj.params.base_level;
    let Some(base) = obj.image(face, base_level).cloned() else {
        return;
    };
    if matches!(base.texels, Texels::None) {
        return;
    }
    let mut cur = base;
    let mut level = base_level as usize;
    while cur.inner_width() > 1 || cur.inner_height() > 1 || cur.inner_depth() > 1 {
        let next = halve(&cur);
        level += 1;
        let next = Arc::new(next);
        obj.set_image(face, level, Some(next.clone()));
        cur = next;
    }
}

fn halve(src: &TexImage) -> TexImage {
    let (sw, sh, sd) = (src.inner_width(), src.inner_height(), src.inner_depth());
    let (nw, nh, nd) = (next_size(sw), next_size(sh), next_size(sd));
    let b = src.border;
    let by = if src.dims >= 2 { b } else { 0 };
    let bz = if src.dims >= 3 { b } else { 0 };
    let (tw, th, td) = (nw + 2 * b, nh + 2 * by, nd + 2 * bz);
    let count = (tw * th * td) as usize;
    let mut out = TexImage {
        width: tw,
        height: th,
        depth: td,
        texels: Texels::None,
        ..src.clone()
    };
    // The source texels destination texel x averages along an axis of `size` texels
    // (n destination texels): its two, or the one of a side already 1 wide. A range,
    // not a list: three allocations a texel made glGenerateMipmap slow.
    let taps = |x: i32, n: i32, size: i32| -> std::ops::Range<i32> {
        let xc = x.clamp(0, n - 1);
        if size > 1 { 2 * xc..2 * xc + 2 } else { 0..1 }
    };
    match &src.texels {
        Texels::Color(_) => {
            let mut v = vec![[0u8; 4]; count];
            for k in -bz..nd + bz {
                for j in -by..nh + by {
                    for i in -b..nw + b {
                        let mut sum = [0u32; 4];
                        let mut n = 0u32;
                        for z in taps(k, nd, sd) {
                            for y in taps(j, nh, sh) {
                                for x in taps(i, nw, sw) {
                                    if let Some(t) = src.index(x, y, z)
                                        && let Texels::Color(s) = &src.texels
                                    {
                                        for c in 0..4 {
                                            sum[c] += s[t][c] as u32;
                                        }
                                        n += 1;
                                    }
                                }
                            }
                        }
                        let n = n.max(1);
                        let avg = sum.map(|s| ((s + n / 2) / n) as u8);
                        if let Some(dst) = out.index(i, j, k) {
                            v[dst] = restore_color(src.base, &src.sizes, avg);
                        }
                    }
                }
            }
            out.texels = Texels::Color(v);
        }
        Texels::Depth(_) => {
            let mut v = vec![0u32; count];
            for k in -bz..nd + bz {
                for j in -by..nh + by {
                    for i in -b..nw + b {
                        let (mut sum, mut n) = (0.0f32, 0u32);
                        for z in taps(k, nd, sd) {
                            for y in taps(j, nh, sh) {
                                for x in taps(i, nw, sw) {
                                    if let Some(d) = src.depth_texel(x, y, z) {
                                        sum += d;
                                        n += 1;
                                    }
                                }
                            }
                        }
                        if let Some(dst) = out.index(i, j, k) {
                            v[dst] = store_depth(&src.sizes, sum / n.max(1) as f32);
                        }
                    }
                }
            }
            out.texels = Texels::Depth(v);
        }
        Texels::None => {}
    }
    // Stencil indices do not average: each texel takes its block's first.
    if !src.stencil.is_empty() {
        let mut v = vec![0u8; count];
        for k in -bz..nd + bz {
            for j in -by..nh + by {
                for i in -b..nw + b {
                    let at = |x: i32, n: i32, size: i32| taps(x, n, size).start;
                    if let (Some(dst), Some(t)) = (
                        out.index(i, j, k),
                        src.index(at(i, nw, sw), at(j, nh, sh), at(k, nd, sd)),
                    ) {
                        v[dst] = src.stencil.get(t).copied().unwrap_or(0);
                    }
                }
            }
        }
        out.stencil = v;
    }
    out
}

/// glGetTexImage: writes image `level` of `target` (a 1D/2D/3D target or a cube face)
/// into `dst` as `format`/`type_` under the pack modes (`dst` spans
/// `pixel::image_bytes(w, h, d, …)` of the image's specified sizes; 2D targets ignore
/// SKIP_IMAGES). L and I go to R as table 6.1 says. Errors: INVALID_ENUM for a proxy or
/// unknown target or COLOR_INDEX/STENCIL_INDEX, INVALID_VALUE for a bad level, the
/// format/type errors, INVALID_OPERATION for depth/colour mismatches. An unspecified
/// level writes nothing.
#[allow(clippy::too_many_arguments)]
pub fn get_tex_image(
    obj: &TextureObject,
    target: GLenum,
    level: i32,
    format: GLenum,
    type_: GLenum,
    dst: &mut [u8],
    pack: &PixelStore,
    max_size: i32,
) -> Result<(), GLenum> {
    let dims = target_dims(target).ok_or(GL_INVALID_ENUM)?;
    if is_proxy_target(target) {
        return Err(GL_INVALID_ENUM);
    }
    if level < 0 || level > level_limit(target, max_size) {
        return Err(GL_INVALID_VALUE);
    }
    validate_format_type(format, type_)?;
    if matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX) {
        return Err(GL_INVALID_ENUM);
    }
    let Some(img) = obj.image(face_index(target), level) else {
        return Ok(());
    };
    let depth_tex = img.base == BaseFormat::DepthComponent;
    // DEPTH_STENCIL needs a depth/stencil image; DEPTH_COMPONENT any depth image.
    if format == GL_DEPTH_STENCIL && !img.has_stencil() {
        return Err(GL_INVALID_OPERATION);
    }
    if matches!(format, GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL) != depth_tex {
        return Err(GL_INVALID_OPERATION);
    }
    let store = if dims == 3 { *pack } else { pack.for_2d() };
    let n = img.texel_count();
    if format == GL_DEPTH_STENCIL {
        // Depth in the upper 24 bits, the stencil index below (table 3.11).
        let packed: Vec<u32> = (0..n)
            .map(|i| {
                let z = img.texel_for_get(i)[0].clamp(0.0, 1.0) as f64;
                let d = (z * 16777215.0).round() as u32;
                d << 8 | img.stencil.get(i).copied().unwrap_or(0) as u32
            })
            .collect();
        let rows = img.height * img.depth;
        return crate::pixel::pack_stencil(img.width, rows, GL_UNSIGNED_INT, &packed, dst, &store);
    }
    if depth_tex {
        let z: Vec<f32> = (0..n).map(|i| img.texel_for_get(i)[0]).collect();
        let rows = img.height * img.depth;
        return crate::pixel::pack_depth(img.width, rows, type_, &z, dst, &store);
    }
    let mut px: Vec<[f32; 4]> = (0..n).map(|i| img.texel_for_get(i)).collect();
    // Luminance from a texture is its R (as Mesa and later GL specs say): GetTexImage
    // does no pixel transfer, so ReadPixels' L = R + G + B does not apply.
    if matches!(format, GL_LUMINANCE | GL_LUMINANCE_ALPHA) {
        for p in &mut px {
            (p[1], p[2]) = (0.0, 0.0);
        }
    }
    crate::pixel::pack_rgba_3d(
        img.width, img.height, img.depth, format, type_, &px, dst, &store,
    )
}

/// One mipmap level decoded from an OES_compressed_paletted_texture image: its size
/// and texels, each the palette entry its index names, in the palette's own layout.
pub struct PalettedLevel {
    pub width: i32,
    pub height: i32,
    pub texels: Vec<u8>,
}

/// A decoded paletted image: the uncompressed (base internal format, format, type)
/// its texels are in, and its levels 0 ..= -level.
pub struct Paletted {
    pub internal_format: GLenum,
    pub format: GLenum,
    pub type_: GLenum,
    pub levels: Vec<PalettedLevel>,
}

/// (index bits, palette entry bytes, base format, format, type) of a paletted format.
fn palette_layout(internalformat: GLenum) -> Option<(usize, usize, GLenum, GLenum, GLenum)> {
    let (bits, f) = match internalformat {
        GL_PALETTE4_RGB8_OES..=GL_PALETTE4_RGB5_A1_OES => {
            (4, internalformat - GL_PALETTE4_RGB8_OES)
        }
        GL_PALETTE8_RGB8_OES..=GL_PALETTE8_RGB5_A1_OES => {
            (8, internalformat - GL_PALETTE8_RGB8_OES)
        }
        _ => return None,
    };
    Some(match f {
        0 => (bits, 3, GL_RGB, GL_RGB, GL_UNSIGNED_BYTE),
        1 => (bits, 4, GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE),
        2 => (bits, 2, GL_RGB, GL_RGB, GL_UNSIGNED_SHORT_5_6_5),
        3 => (bits, 2, GL_RGBA, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4),
        _ => (bits, 2, GL_RGBA, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1),
    })
}

/// Whether `internalformat` is one of OES_compressed_paletted_texture's ten formats.
pub fn is_paletted_format(internalformat: GLenum) -> bool {
    palette_layout(internalformat).is_some()
}

/// Decode a glCompressedTexImage2D image of a paletted format (OES_compressed_paletted
/// _texture): the palette (16 or 256 entries), then each level's indices packed with
/// no row padding, four-bit indices high nibble first. `level` is 0 or minus the last
/// level the data holds. Err(GL_INVALID_VALUE) for a positive level, more levels than
/// the size has, a size or border out of range, or an image size other than the
/// data's; Err(GL_INVALID_ENUM) for another format.
pub fn decode_paletted(
    internalformat: GLenum,
    level: i32,
    width: i32,
    height: i32,
    border: i32,
    image_size: i32,
    data: Option<&[u8]>,
) -> Result<Paletted, GLenum> {
    let (bits, entry, internal_format, format, type_) =
        palette_layout(internalformat).ok_or(GL_INVALID_ENUM)?;
    if level > 0 || width < 0 || height < 0 || border != 0 || image_size < 0 {
        return Err(GL_INVALID_VALUE);
    }
    let max_side = crate::state::MAX_TEXTURE_SIZE;
    if width > max_side || height > max_side {
        return Err(GL_INVALID_VALUE);
    }
    let last = level.unsigned_abs() as usize;
    let most_levels = 32 - (width.max(height).max(1) as u32).leading_zeros() as usize;
    if last >= most_levels {
        return Err(GL_INVALID_VALUE);
    }
    let palette = entry << bits;
    let sizes: Vec<(i32, i32)> = (0..=last)
        .map(|i| ((width >> i).max(1), (height >> i).max(1)))
        .collect();
    let index_bytes = |w: i32, h: i32| (w as usize * h as usize * bits).div_ceil(8);
    let total = palette + sizes.iter().map(|&(w, h)| index_bytes(w, h)).sum::<usize>();
    if image_size as usize != total {
        return Err(GL_INVALID_VALUE);
    }
    let Some(data) = data.filter(|d| d.len() >= total) else {
        // No data (NULL): the levels are defined with undefined texels.
        return Ok(Paletted {
            internal_format,
            format,
            type_,
            levels: sizes
                .iter()
                .map(|&(w, h)| PalettedLevel {
                    width: w,
                    height: h,
                    texels: vec![0; w as usize * h as usize * entry],
                })
                .collect(),
        });
    };
    let (pal, mut rest) = data.split_at(palette);
    let mut levels = Vec::with_capacity(sizes.len());
    for &(w, h) in &sizes {
        let n = w as usize * h as usize;
        let (ix, next) = rest.split_at(index_bytes(w, h));
        rest = next;
        let mut texels = Vec::with_capacity(n * entry);
        for k in 0..n {
            let i = if bits == 8 {
                ix[k] as usize
            } else if k % 2 == 0 {
                (ix[k / 2] >> 4) as usize
            } else {
                (ix[k / 2] & 0xf) as usize
            };
            texels.extend_from_slice(&pal[i * entry..(i + 1) * entry]);
        }
        levels.push(PalettedLevel {
            width: w,
            height: h,
            texels,
        });
    }
    Ok(Paletted {
        internal_format,
        format,
        type_,
        levels,
    })
}

#[cfg(test)]
mod paletted_tests {
    use super::*;

    #[test]
    fn four_bit_indices_high_nibble_first() {
        // A 16-entry RGB8 palette (entry i = (i, 2i, 3i)), then a 3x1 image: 1, 2, 15.
        let mut data: Vec<u8> = (0..16u8).flat_map(|i| [i, 2 * i, 3 * i]).collect();
        data.extend([0x12, 0xf0]);
        let p = decode_paletted(
            GL_PALETTE4_RGB8_OES,
            0,
            3,
            1,
            0,
            data.len() as i32,
            Some(&data),
        )
        .unwrap();
        assert_eq!((p.format, p.type_), (GL_RGB, GL_UNSIGNED_BYTE));
        assert_eq!(p.levels[0].texels, [1, 2, 3, 2, 4, 6, 15, 30, 45]);
    }

    #[test]
    fn levels_and_sizes_are_checked() {
        // PALETTE8_RGBA8: 1024 bytes of palette, a 2x2 level 0 and a 1x1 level 1.
        let data = vec![0u8; 1024 + 4 + 1];
        let p = decode_paletted(GL_PALETTE8_RGBA8_OES, -1, 2, 2, 0, 1029, Some(&data)).unwrap();
        assert_eq!(p.levels.len(), 2);
        assert_eq!((p.levels[1].width, p.levels[1].height), (1, 1));
        let e = |lvl, size| decode_paletted(GL_PALETTE8_RGBA8_OES, lvl, 2, 2, 0, size, Some(&data));
        assert_eq!(e(0, 1029).err(), Some(GL_INVALID_VALUE));
        assert_eq!(e(1, 1029).err(), Some(GL_INVALID_VALUE));
        assert_eq!(e(-2, 1029).err(), Some(GL_INVALID_VALUE));
        assert_eq!(
            decode_paletted(GL_RGBA, 0, 2, 2, 0, 1029, Some(&data)).err(),
            Some(GL_INVALID_ENUM)
        );
    }
}
