//! EXT_blend_equation_separate: glBlendEquationSeparate(EXT) sets the RGB and alpha
//! equations apart (the alpha one is GL_BLEND_EQUATION_ALPHA_EXT), glBlendEquation sets
//! both, a bad mode of either is INVALID_ENUM and changes neither, and display lists and
//! the colour-buffer attribute group keep both.

mod common;
use common::ctx::*;

use softgl::ffi::immediate::*;
use softgl::ffi::lists::*;
use softgl::ffi::primitive::*;
use softgl::ffi::*;
use softgl::gl::*;

const BLEND_EQUATION_ALPHA: GLenum = 0x883D;

fn equations() -> (i32, i32) {
    (
        integer(GL_BLEND_EQUATION)[0],
        integer(BLEND_EQUATION_ALPHA)[0],
    )
}

#[test]
fn rgb_and_alpha_blend_by_their_own_equations() {
    let mut c = Ctx::new(16, 16);
    assert_eq!(equations(), (GL_FUNC_ADD as i32, GL_FUNC_ADD as i32));
    glClearColor(0.2, 0.4, 0.6, 0.8);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    // RGB: MIN of (1, 0.5, 0.25) and the destination; alpha: REVERSE_SUBTRACT, d − s.
    glBlendEquationSeparate(GL_MIN, GL_FUNC_REVERSE_SUBTRACT);
    assert_eq!(
        equations(),
        (GL_MIN as i32, GL_FUNC_REVERSE_SUBTRACT as i32)
    );
    glColor4f(1.0, 0.5, 0.25, 0.5);
    glRectf(-1.0, -1.0, 1.0, 1.0);
    // 0.8 − 0.5 = 0.3 of alpha: 76.5, stored as 77.
    assert_eq!(c.pixel(8, 8), [51, 102, 64, 77]);
    // A bad mode of either is INVALID_ENUM and sets neither.
    glBlendEquationSeparate(GL_FUNC_ADD, GL_ONE);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glBlendEquationSeparate(GL_ZERO, GL_MAX);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(
        equations(),
        (GL_MIN as i32, GL_FUNC_REVERSE_SUBTRACT as i32)
    );
    // The attribute stack keeps both; glBlendEquation sets both.
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glBlendEquation(GL_MAX);
    assert_eq!(equations(), (GL_MAX as i32, GL_MAX as i32));
    glPopAttrib();
    assert_eq!(
        equations(),
        (GL_MIN as i32, GL_FUNC_REVERSE_SUBTRACT as i32)
    );
    // A display list records the call; the EXT name is the same command.
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBlendEquationSeparateEXT(GL_FUNC_SUBTRACT, GL_MAX);
    glEndList();
    assert_eq!(
        equations(),
        (GL_MIN as i32, GL_FUNC_REVERSE_SUBTRACT as i32)
    );
    glCallList(l);
    assert_eq!(equations(), (GL_FUNC_SUBTRACT as i32, GL_MAX as i32));
    assert_eq!(glGetError(), GL_NO_ERROR);
    let ext =
        unsafe { std::ffi::CStr::from_ptr(softgl::ffi::get::glGetString(GL_EXTENSIONS).cast()) };
    assert!(
        ext.to_str()
            .unwrap()
            .split(' ')
            .any(|e| e == "GL_EXT_blend_equation_separate")
    );
}
