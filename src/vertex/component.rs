//! Conversion of vertex attribute components to floating point (spec 2.7, table 2.9),
//! shared by the immediate-mode commands and the vertex arrays.

use crate::gl::*;

/// One component of a vertex attribute: `norm` maps integers to [-1, 1] or [0, 1] as
/// colours and normals do (table 2.9); `plain` converts the value as is (positions,
/// texture coordinates, colour indices, fog coordinates).
pub trait Component: Copy {
    fn norm(self) -> f32;
    fn plain(self) -> f32;
}
macro_rules! signed {
    ($t:ty, $max:expr) => {
        impl Component for $t {
            fn norm(self) -> f32 {
                ((2.0 * self as f64 + 1.0) / (2.0 * $max as f64 + 1.0)) as f32
            }
            fn plain(self) -> f32 {
                self as f32
            }
        }
    };
}
macro_rules! unsigned {
    ($t:ty) => {
        impl Component for $t {
            fn norm(self) -> f32 {
                (self as f64 / <$t>::MAX as f64) as f32
            }
            fn plain(self) -> f32 {
                self as f32
            }
        }
    };
}
signed!(i8, i8::MAX);
signed!(i16, i16::MAX);
signed!(i32, i32::MAX);
unsigned!(u8);
unsigned!(u16);
unsigned!(u32);
impl Component for f32 {
    fn norm(self) -> f32 {
        self
    }
    fn plain(self) -> f32 {
        self
    }
}
impl Component for f64 {
    fn norm(self) -> f32 {
        self as f32
    }
    fn plain(self) -> f32 {
        self as f32
    }
}

/// Bytes of one component of array type `type_` (spec table 2.4's types); None for a
/// type no array takes.
pub fn type_size(type_: GLenum) -> Option<usize> {
    Some(match type_ {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_FIXED => 4,
        GL_DOUBLE => 8,
        _ => return None,
    })
}

/// Component `b` (native byte order, `type_size(type_)` bytes at its start) as a
/// float, normalised when `norm` (colours, normals). Inlined into the array fetch, the
/// match is one well-predicted branch per component.
#[inline(always)]
pub fn decode(type_: GLenum, b: &[u8], norm: bool) -> f32 {
    fn conv<T: Component>(v: T, norm: bool) -> f32 {
        if norm { v.norm() } else { v.plain() }
    }
    match type_ {
        GL_BYTE => conv(b[0] as i8, norm),
        GL_UNSIGNED_BYTE => conv(b[0], norm),
        GL_SHORT => conv(i16::from_ne_bytes([b[0], b[1]]), norm),
        GL_UNSIGNED_SHORT => conv(u16::from_ne_bytes([b[0], b[1]]), norm),
        GL_INT => conv(i32::from_ne_bytes([b[0], b[1], b[2], b[3]]), norm),
        GL_UNSIGNED_INT => conv(u32::from_ne_bytes([b[0], b[1], b[2], b[3]]), norm),
        GL_DOUBLE => f64::from_ne_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]) as f32,
        // OpenGL ES 16.16 fixed point: never normalised (ES 1.1 section 2.8).
        GL_FIXED => (i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as f64 / 65536.0) as f32,
        _ => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_2_9_conversions() {
        assert_eq!(decode(GL_UNSIGNED_BYTE, &[255], true), 1.0);
        assert_eq!(decode(GL_UNSIGNED_BYTE, &[255], false), 255.0);
        assert_eq!(decode(GL_BYTE, &[0x7f], true), 1.0);
        assert_eq!(decode(GL_BYTE, &[0x80], true), -1.0);
        assert_eq!(decode(GL_SHORT, &(-3i16).to_ne_bytes(), false), -3.0);
        assert_eq!(decode(GL_FIXED, &(-0x18000i32).to_ne_bytes(), true), -1.5);
        assert_eq!(
            decode(GL_UNSIGNED_SHORT, &u16::MAX.to_ne_bytes(), true),
            1.0
        );
        assert_eq!(decode(GL_UNSIGNED_INT, &0u32.to_ne_bytes(), true), 0.0);
        assert_eq!(decode(GL_FLOAT, &0.25f32.to_ne_bytes(), true), 0.25);
        assert_eq!(decode(GL_DOUBLE, &(-2.5f64).to_ne_bytes(), false), -2.5);
    }
}
