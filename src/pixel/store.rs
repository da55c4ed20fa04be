//! `glPixelStore` state (table 3.1 / table 4.4). The context keeps two instances, one for
//! unpacking (client → GL) and one for packing (GL → client).

use crate::gl::*;

/// One set of pixel storage modes. `Default` is the spec's initial state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelStore {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub image_height: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub skip_images: i32,
    pub alignment: i32,
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            image_height: 0,
            skip_rows: 0,
            skip_pixels: 0,
            skip_images: 0,
            alignment: 4,
        }
    }
}

/// Which field a pname names, independent of PACK/UNPACK.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Field {
    SwapBytes,
    LsbFirst,
    RowLength,
    ImageHeight,
    SkipRows,
    SkipPixels,
    SkipImages,
    Alignment,
}

fn field(pname: GLenum, pack: bool) -> Option<Field> {
    let f = if pack {
        match pname {
            GL_PACK_SWAP_BYTES => Field::SwapBytes,
            GL_PACK_LSB_FIRST => Field::LsbFirst,
            GL_PACK_ROW_LENGTH => Field::RowLength,
            GL_PACK_IMAGE_HEIGHT => Field::ImageHeight,
            GL_PACK_SKIP_ROWS => Field::SkipRows,
            GL_PACK_SKIP_PIXELS => Field::SkipPixels,
            GL_PACK_SKIP_IMAGES => Field::SkipImages,
            GL_PACK_ALIGNMENT => Field::Alignment,
            _ => return None,
        }
    } else {
        match pname {
            GL_UNPACK_SWAP_BYTES => Field::SwapBytes,
            GL_UNPACK_LSB_FIRST => Field::LsbFirst,
            GL_UNPACK_ROW_LENGTH => Field::RowLength,
            GL_UNPACK_IMAGE_HEIGHT => Field::ImageHeight,
            GL_UNPACK_SKIP_ROWS => Field::SkipRows,
            GL_UNPACK_SKIP_PIXELS => Field::SkipPixels,
            GL_UNPACK_SKIP_IMAGES => Field::SkipImages,
            GL_UNPACK_ALIGNMENT => Field::Alignment,
            _ => return None,
        }
    };
    Some(f)
}

/// True when `pname` is one of the sixteen PixelStore names; `Some(true)` for PACK_*.
pub(crate) fn pname_is_pack(pname: GLenum) -> Option<bool> {
    if field(pname, true).is_some() {
        Some(true)
    } else if field(pname, false).is_some() {
        Some(false)
    } else {
        None
    }
}

impl PixelStore {
    /// `glPixelStore{if}` on this instance. `pack` says which names belong to it (the
    /// context routes a pname to the right instance with [`PixelStore::is_pack_pname`]).
    /// `value` is the float form; integer callers pass `v as f32` (exact below 2^24, and
    /// larger sizes are meaningless). Booleans are `value != 0`, integers round to
    /// nearest (section 3.6.1). On error nothing changes.
    pub fn set(&mut self, pname: GLenum, value: f32, pack: bool) -> Result<(), GLenum> {
        let f = field(pname, pack).ok_or(GL_INVALID_ENUM)?;
        let as_int = || -> Result<i32, GLenum> {
            if value.is_nan() {
                return Err(GL_INVALID_VALUE);
            }
            let r = value.round();
            if r < 0.0 {
                return Err(GL_INVALID_VALUE);
            }
            // Saturate: any size beyond i32 is as unusable as i32::MAX.
            Ok(if r >= i32::MAX as f32 {
                i32::MAX
            } else {
                r as i32
            })
        };
        match f {
            Field::SwapBytes => self.swap_bytes = value != 0.0,
            Field::LsbFirst => self.lsb_first = value != 0.0,
            Field::RowLength => self.row_length = as_int()?,
            Field::ImageHeight => self.image_height = as_int()?,
            Field::SkipRows => self.skip_rows = as_int()?,
            Field::SkipPixels => self.skip_pixels = as_int()?,
            Field::SkipImages => self.skip_images = as_int()?,
            Field::Alignment => {
                let a = as_int()?;
                if !matches!(a, 1 | 2 | 4 | 8) {
                    return Err(GL_INVALID_VALUE);
                }
                self.alignment = a;
            }
        }
        Ok(())
    }

    /// Integer form of `glPixelStorei`; identical rules, no float rounding involved.
    pub fn seti(&mut self, pname: GLenum, value: i32, pack: bool) -> Result<(), GLenum> {
        let f = field(pname, pack).ok_or(GL_INVALID_ENUM)?;
        match f {
            Field::SwapBytes => self.swap_bytes = value != 0,
            Field::LsbFirst => self.lsb_first = value != 0,
            Field::Alignment => {
                if !matches!(value, 1 | 2 | 4 | 8) {
                    return Err(GL_INVALID_VALUE);
                }
                self.alignment = value;
            }
            _ => {
                if value < 0 {
                    return Err(GL_INVALID_VALUE);
                }
                match f {
                    Field::RowLength => self.row_length = value,
                    Field::ImageHeight => self.image_height = value,
                    Field::SkipRows => self.skip_rows = value,
                    Field::SkipPixels => self.skip_pixels = value,
                    Field::SkipImages => self.skip_images = value,
                    _ => {}
                }
            }
        }
        Ok(())
    }

    /// Which instance a PixelStore pname belongs to: `Some(true)` for PACK_* names,
    /// `Some(false)` for UNPACK_*, `None` when it is not a PixelStore name (INVALID_ENUM).
    pub fn is_pack_pname(pname: GLenum) -> Option<bool> {
        pname_is_pack(pname)
    }

    /// The value for glGet*, for either the PACK_* or the UNPACK_* name of a field (the
    /// caller asks the instance the name belongs to). `None` if not a PixelStore name.
    pub fn get(&self, pname: GLenum) -> Option<i32> {
        let pack = pname_is_pack(pname)?;
        let f = field(pname, pack)?;
        Some(match f {
            Field::SwapBytes => self.swap_bytes as i32,
            Field::LsbFirst => self.lsb_first as i32,
            Field::RowLength => self.row_length,
            Field::ImageHeight => self.image_height,
            Field::SkipRows => self.skip_rows,
            Field::SkipPixels => self.skip_pixels,
            Field::SkipImages => self.skip_images,
            Field::Alignment => self.alignment,
        })
    }

    /// The same modes as seen by a two-dimensional command: `SKIP_IMAGES` and
    /// `IMAGE_HEIGHT` are ignored by DrawPixels, ReadPixels and TexImage1D/2D.
    pub fn for_2d(&self) -> PixelStore {
        PixelStore {
            skip_images: 0,
            image_height: 0,
            ..*self
        }
    }

    /// Tightly packed bytes (alignment 1, everything else default): what GL-internal
    /// buffers use.
    pub fn packed() -> PixelStore {
        PixelStore {
            alignment: 1,
            ..PixelStore::default()
        }
    }
}
