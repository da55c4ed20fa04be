//! Random traces, valid by construction: every call is one the GL 1.5 spec accepts in
//! the state the trace has built up (Begin/End and display lists balanced, matrix and
//! attribute stacks within their depths, textures complete or deliberately not), over
//! the fixed-function pipeline — matrices, every primitive, immediate attributes,
//! vertex arrays, display lists, lighting and materials, fog, 1D/2D/3D/cube textures
//! with every filter, wrap and environment mode (COMBINE too) on two units, texgen,
//! the per-fragment operations, pixel rectangles, bitmaps, accumulation, attribute
//! stacks, queries — and GLU's quadrics, mipmap builders and tessellator. The edge mode
//! mixes in extreme numbers (NaN, ±Inf, ±1e30, INT_MIN/MAX), invalid enums and values,
//! and calls out of place, for the error comparison.

use std::fmt::Write as _;

pub struct Rng(pub u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        let mut r = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x5DEE_CE66_D1CE_4E5B | 1);
        for _ in 0..4 {
            r.next_u64();
        }
        r
    }
    pub fn next_u64(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
    pub fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
    pub fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }
    /// A number in [lo, hi] in steps of 1/64, so that it prints exactly.
    pub fn f(&mut self, lo: f64, hi: f64) -> f64 {
        let steps = ((hi - lo) * 64.0) as usize;
        lo + self.below(steps + 1) as f64 / 64.0
    }
}

/// Which traces to make.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Valid,
    Edge,
}

const CAPS: &[&str] = &[
    "GL_DEPTH_TEST",
    "GL_BLEND",
    "GL_CULL_FACE",
    "GL_FOG",
    "GL_TEXTURE_2D",
    "GL_TEXTURE_1D",
    "GL_TEXTURE_3D",
    "GL_TEXTURE_CUBE_MAP",
    "GL_ALPHA_TEST",
    "GL_STENCIL_TEST",
    "GL_SCISSOR_TEST",
    "GL_LINE_SMOOTH",
    "GL_POINT_SMOOTH",
    "GL_LINE_STIPPLE",
    "GL_POLYGON_STIPPLE",
    "GL_POLYGON_OFFSET_FILL",
    "GL_POLYGON_OFFSET_LINE",
    "GL_POLYGON_OFFSET_POINT",
    "GL_LIGHTING",
    "GL_LIGHT0",
    "GL_LIGHT1",
    "GL_LIGHT2",
    "GL_COLOR_MATERIAL",
    "GL_NORMALIZE",
    "GL_RESCALE_NORMAL",
    "GL_COLOR_LOGIC_OP",
    "GL_CLIP_PLANE0",
    "GL_CLIP_PLANE1",
    "GL_TEXTURE_GEN_S",
    "GL_TEXTURE_GEN_T",
    "GL_TEXTURE_GEN_R",
    "GL_TEXTURE_GEN_Q",
    "GL_COLOR_SUM",
    "GL_DITHER",
];
const MODES: &[&str] = &[
    "GL_POINTS",
    "GL_LINES",
    "GL_LINE_STRIP",
    "GL_LINE_LOOP",
    "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP",
    "GL_TRIANGLE_FAN",
    "GL_QUADS",
    "GL_QUAD_STRIP",
    "GL_POLYGON",
];
const FACTORS: &[&str] = &[
    "GL_ZERO",
    "GL_ONE",
    "GL_SRC_COLOR",
    "GL_ONE_MINUS_SRC_COLOR",
    "GL_DST_COLOR",
    "GL_ONE_MINUS_DST_COLOR",
    "GL_SRC_ALPHA",
    "GL_ONE_MINUS_SRC_ALPHA",
    "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA",
    "GL_SRC_ALPHA_SATURATE",
    "GL_CONSTANT_COLOR",
    "GL_ONE_MINUS_CONSTANT_COLOR",
    "GL_CONSTANT_ALPHA",
    "GL_ONE_MINUS_CONSTANT_ALPHA",
];
const EQUATIONS: &[&str] = &[
    "GL_FUNC_ADD",
    "GL_FUNC_SUBTRACT",
    "GL_FUNC_REVERSE_SUBTRACT",
    "GL_MIN",
    "GL_MAX",
];
const LOGIC_OPS: &[&str] = &[
    "GL_CLEAR",
    "GL_AND",
    "GL_AND_REVERSE",
    "GL_COPY",
    "GL_AND_INVERTED",
    "GL_NOOP",
    "GL_XOR",
    "GL_OR",
    "GL_NOR",
    "GL_EQUIV",
    "GL_INVERT",
    "GL_OR_REVERSE",
    "GL_COPY_INVERTED",
    "GL_OR_INVERTED",
    "GL_NAND",
    "GL_SET",
];
const FUNCS: &[&str] = &[
    "GL_NEVER",
    "GL_LESS",
    "GL_EQUAL",
    "GL_LEQUAL",
    "GL_GREATER",
    "GL_NOTEQUAL",
    "GL_GEQUAL",
    "GL_ALWAYS",
];
const STENCIL_OPS: &[&str] = &[
    "GL_KEEP",
    "GL_ZERO",
    "GL_REPLACE",
    "GL_INCR",
    "GL_DECR",
    "GL_INVERT",
    "GL_INCR_WRAP",
    "GL_DECR_WRAP",
];
const MIN_FILTERS: &[&str] = &[
    "GL_NEAREST",
    "GL_LINEAR",
    "GL_NEAREST_MIPMAP_NEAREST",
    "GL_LINEAR_MIPMAP_NEAREST",
    "GL_NEAREST_MIPMAP_LINEAR",
    "GL_LINEAR_MIPMAP_LINEAR",
];
const WRAPS: &[&str] = &[
    "GL_REPEAT",
    "GL_CLAMP_TO_EDGE",
    "GL_MIRRORED_REPEAT",
    "GL_CLAMP",
    "GL_CLAMP_TO_BORDER",
];
const ENV_MODES: &[&str] = &[
    "GL_MODULATE",
    "GL_REPLACE",
    "GL_DECAL",
    "GL_BLEND",
    "GL_ADD",
    "GL_COMBINE",
];
const COMBINE_RGB: &[&str] = &[
    "GL_REPLACE",
    "GL_MODULATE",
    "GL_ADD",
    "GL_ADD_SIGNED",
    "GL_INTERPOLATE",
    "GL_SUBTRACT",
    "GL_DOT3_RGB",
    "GL_DOT3_RGBA",
];
const COMBINE_SOURCES: &[&str] = &[
    "GL_TEXTURE",
    "GL_CONSTANT",
    "GL_PRIMARY_COLOR",
    "GL_PREVIOUS",
];
const FORMATS: &[(&str, usize)] = &[
    ("GL_RGBA", 4),
    ("GL_RGB", 3),
    ("GL_LUMINANCE", 1),
    ("GL_LUMINANCE_ALPHA", 2),
    ("GL_ALPHA", 1),
];
const INTERNAL: &[&str] = &[
    "GL_RGBA",
    "GL_RGB",
    "GL_RGBA8",
    "GL_RGB5_A1",
    "GL_LUMINANCE",
    "GL_LUMINANCE_ALPHA",
    "GL_ALPHA",
    "GL_INTENSITY",
    "GL_RGBA4",
    "GL_R3_G3_B2",
];
const CUBE_FACES: &[&str] = &[
    "GL_TEXTURE_CUBE_MAP_POSITIVE_X",
    "GL_TEXTURE_CUBE_MAP_NEGATIVE_X",
    "GL_TEXTURE_CUBE_MAP_POSITIVE_Y",
    "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y",
    "GL_TEXTURE_CUBE_MAP_POSITIVE_Z",
    "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z",
];
const TEXGEN_MODES: &[&str] = &[
    "GL_OBJECT_LINEAR",
    "GL_EYE_LINEAR",
    "GL_SPHERE_MAP",
    "GL_REFLECTION_MAP",
    "GL_NORMAL_MAP",
];
/// Queries whose answers the spec fixes (no implementation-dependent limits).
const GET_FLOATS: &[&str] = &[
    "GL_CURRENT_COLOR",
    "GL_CURRENT_SECONDARY_COLOR",
    "GL_CURRENT_NORMAL",
    "GL_CURRENT_TEXTURE_COORDS",
    "GL_CURRENT_RASTER_POSITION",
    "GL_CURRENT_RASTER_COLOR",
    "GL_CURRENT_RASTER_TEXTURE_COORDS",
    "GL_CURRENT_RASTER_DISTANCE",
    "GL_CURRENT_RASTER_POSITION_VALID",
    "GL_MODELVIEW_MATRIX",
    "GL_PROJECTION_MATRIX",
    "GL_TEXTURE_MATRIX",
    "GL_COLOR_CLEAR_VALUE",
    "GL_DEPTH_RANGE",
    "GL_FOG_COLOR",
    "GL_FOG_DENSITY",
    "GL_LIGHT_MODEL_AMBIENT",
    "GL_POINT_SIZE",
    "GL_LINE_WIDTH",
    "GL_BLEND_COLOR",
    "GL_ALPHA_TEST_REF",
    "GL_POLYGON_OFFSET_FACTOR",
    "GL_POLYGON_OFFSET_UNITS",
    "GL_ZOOM_X",
    "GL_ZOOM_Y",
    "GL_RED_SCALE",
    "GL_ACCUM_CLEAR_VALUE",
];
const GET_INTS: &[&str] = &[
    "GL_MATRIX_MODE",
    "GL_MODELVIEW_STACK_DEPTH",
    "GL_PROJECTION_STACK_DEPTH",
    "GL_ATTRIB_STACK_DEPTH",
    "GL_LIST_INDEX",
    "GL_LIST_MODE",
    "GL_SHADE_MODEL",
    "GL_CULL_FACE_MODE",
    "GL_FRONT_FACE",
    "GL_POLYGON_MODE",
    "GL_DEPTH_FUNC",
    "GL_DEPTH_WRITEMASK",
    "GL_BLEND_SRC",
    "GL_BLEND_DST",
    "GL_BLEND_EQUATION",
    "GL_LOGIC_OP_MODE",
    "GL_STENCIL_FUNC",
    "GL_STENCIL_REF",
    "GL_STENCIL_FAIL",
    "GL_STENCIL_PASS_DEPTH_PASS",
    "GL_SCISSOR_BOX",
    "GL_VIEWPORT",
    "GL_COLOR_WRITEMASK",
    "GL_TEXTURE_BINDING_2D",
    "GL_ACTIVE_TEXTURE",
    "GL_FOG_MODE",
    "GL_COLOR_MATERIAL_FACE",
    "GL_COLOR_MATERIAL_PARAMETER",
    "GL_LINE_STIPPLE_PATTERN",
    "GL_LINE_STIPPLE_REPEAT",
    "GL_UNPACK_ALIGNMENT",
    "GL_RENDER_MODE",
];

/// The generator's view of the GL state it has built.
struct Gen<'a> {
    rng: &'a mut Rng,
    mode: Mode,
    out: String,
    /// Matrix stack depths pushed (modelview, projection, texture).
    pushed: [usize; 3],
    matrix: usize,
    attrib: usize,
    client_attrib: usize,
    lists: Vec<u32>,
    in_list: bool,
    textures: u32,
}

impl Gen<'_> {
    fn line(&mut self, s: impl AsRef<str>) {
        self.out.push_str(s.as_ref());
        self.out.push('\n');
    }
    fn edge(&mut self, percent: usize) -> bool {
        self.mode == Mode::Edge && self.rng.chance(percent)
    }
    /// A number, in the edge mode sometimes an extreme one.
    fn num(&mut self, lo: f64, hi: f64) -> String {
        if self.edge(6) {
            return self
                .rng
                .pick(&[
                    "nan", "inf", "-inf", "1e30", "-1e30", "1e-40", "-0", "0", "3e38", "-1",
                ])
                .to_string();
        }
        fmt(self.rng.f(lo, hi))
    }
    fn int(&mut self, lo: i64, hi: i64) -> String {
        if self.edge(6) {
            return self
                .rng
                .pick(&["-1", "0", "2147483647", "-2147483648", "65536", "100000"])
                .to_string();
        }
        (lo + self.rng.below((hi - lo + 1) as usize) as i64).to_string()
    }
    /// An enum of `set`, in the edge mode sometimes one of another set or none.
    fn en(&mut self, set: &[&str]) -> String {
        if self.edge(5) {
            return self
                .rng
                .pick(&[
                    "0x1234",
                    "GL_TEXTURE_2D",
                    "GL_FRONT",
                    "0",
                    "GL_LINE",
                    "GL_RGBA",
                ])
                .to_string();
        }
        self.rng.pick(set).to_string()
    }
    fn color(&mut self) -> String {
        let c: Vec<String> = (0..4).map(|_| self.num(0.0, 1.0)).collect();
        c.join(" ")
    }
    fn array(&mut self, n: usize, lo: f64, hi: f64) -> String {
        let v: Vec<String> = (0..n).map(|_| self.num(lo, hi)).collect();
        format!("[{}]", v.join(","))
    }

    fn clear(&mut self) {
        let c = self.color();
        self.line(format!("glClearColor {c}"));
        let bits = if self.rng.chance(20) {
            "GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT|GL_STENCIL_BUFFER_BIT|GL_ACCUM_BUFFER_BIT"
        } else {
            "GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT|GL_STENCIL_BUFFER_BIT"
        };
        self.line(format!("glClear {bits}"));
    }

    fn projection(&mut self) {
        self.line("glMatrixMode GL_PROJECTION");
        self.line("glLoadIdentity");
        match self.rng.below(4) {
            0 => self.line("glOrtho -1 1 -1 1 -2 2"),
            1 => {
                self.line("glFrustum -0.5 0.5 -0.5 0.5 1 5");
            }
            2 => {
                let fovy = self.num(30.0, 90.0);
                self.line(format!("gluPerspective {fovy} 1 0.5 6"));
            }
            _ => self.line("gluOrtho2D -1 1 -1 1"),
        }
        self.line("glMatrixMode GL_MODELVIEW");
        self.line("glLoadIdentity");
        if !self.out.contains("gluOrtho2D") && !self.out.contains("glOrtho") {
            if self.rng.chance(50) {
                self.line("glTranslatef 0 0 -2");
            } else {
                let (x, y) = (self.num(-1.0, 1.0), self.num(-1.0, 1.0));
                self.line(format!("gluLookAt {x} {y} 2 0 0 0 0 1 0"));
            }
        }
        self.matrix = 0;
    }

    fn vertex_attrs(&mut self, units: usize) {
        let r = self.rng.below(100);
        if r < 55 {
            let c = self.color();
            self.line(format!("glColor4f {c}"));
        } else if r < 62 {
            let c = (0..3)
                .map(|_| self.int(0, 255))
                .collect::<Vec<_>>()
                .join(" ");
            self.line(format!("glColor3ub {c}"));
        }
        if self.rng.chance(30) {
            let n = (0..3)
                .map(|_| self.num(-1.0, 1.0))
                .collect::<Vec<_>>()
                .join(" ");
            self.line(format!("glNormal3f {n}"));
        }
        if self.rng.chance(45) {
            let (s, t) = (self.num(-1.0, 2.0), self.num(-1.0, 2.0));
            if units > 1 && self.rng.chance(50) {
                let u = self.rng.below(units);
                self.line(format!("glMultiTexCoord2f GL_TEXTURE{u} {s} {t}"));
            } else if self.rng.chance(15) {
                let r = self.num(0.0, 1.0);
                self.line(format!("glTexCoord3f {s} {t} {r}"));
            } else {
                self.line(format!("glTexCoord2f {s} {t}"));
            }
        }
        if self.rng.chance(8) {
            let c = (0..3)
                .map(|_| self.num(0.0, 1.0))
                .collect::<Vec<_>>()
                .join(" ");
            self.line(format!("glSecondaryColor3f {c}"));
        }
        if self.rng.chance(6) {
            let f = self.num(-1.0, 3.0);
            self.line(format!("glFogCoordf {f}"));
        }
        if self.rng.chance(6) {
            let e = self.rng.below(2);
            self.line(format!("glEdgeFlag {e}"));
        }
    }

    fn vertex(&mut self) {
        let (x, y, z) = (
            self.num(-1.0, 1.0),
            self.num(-1.0, 1.0),
            self.num(-0.9, 0.9),
        );
        match self.rng.below(10) {
            0 => self.line(format!("glVertex2f {x} {y}")),
            1 => {
                let w = self.num(0.5, 2.0);
                self.line(format!("glVertex4f {x} {y} {z} {w}"))
            }
            2 => self.line(format!("glVertex3fv [{x},{y},{z}]")),
            _ => self.line(format!("glVertex3f {x} {y} {z}")),
        }
    }

    fn begin_end(&mut self) {
        let mode = self.en(MODES);
        self.line(format!("glBegin {mode}"));
        let n = self.rng.below(8) + if self.rng.chance(10) { 0 } else { 3 };
        for _ in 0..n {
            self.vertex_attrs(2);
            self.vertex();
        }
        if self.edge(8) {
            // Out of place: a state call between Begin and End (INVALID_OPERATION).
            self.line("glEnable GL_BLEND");
        }
        self.line("glEnd");
    }

    /// glDrawArrays / glDrawElements / glArrayElement over inline client arrays.
    fn arrays(&mut self) {
        let n = self.rng.below(7) + 3;
        let pos = self.array(3 * n, -1.0, 1.0);
        self.line(format!("glVertexPointer 3 GL_FLOAT 0 f{pos}"));
        self.line("glEnableClientState GL_VERTEX_ARRAY");
        let col = self.rng.chance(60);
        if col {
            let c: Vec<String> = (0..4 * n)
                .map(|_| self.rng.below(256).to_string())
                .collect();
            self.line(format!(
                "glColorPointer 4 GL_UNSIGNED_BYTE 0 ub[{}]",
                c.join(",")
            ));
            self.line("glEnableClientState GL_COLOR_ARRAY");
        }
        let tex = self.rng.chance(40);
        if tex {
            let t = self.array(2 * n, -1.0, 2.0);
            self.line(format!("glTexCoordPointer 2 GL_FLOAT 0 f{t}"));
            self.line("glEnableClientState GL_TEXTURE_COORD_ARRAY");
        }
        let norm = self.rng.chance(30);
        if norm {
            let v = self.array(3 * n, -1.0, 1.0);
            self.line(format!("glNormalPointer GL_FLOAT 0 f{v}"));
            self.line("glEnableClientState GL_NORMAL_ARRAY");
        }
        let mode = self.en(MODES);
        match self.rng.below(4) {
            0 | 1 => {
                let first = self.rng.below(2);
                // Counts stay inside the arrays: a larger one reads past them.
                let count = self.rng.below(n - first + 1);
                self.line(format!("glDrawArrays {mode} {first} {count}"));
            }
            2 => {
                let k = self.rng.below(2 * n) + 1;
                let idx: Vec<String> = (0..k).map(|_| self.rng.below(n).to_string()).collect();
                let (ty, pre) = *self.rng.pick(&[
                    ("GL_UNSIGNED_BYTE", "ub"),
                    ("GL_UNSIGNED_SHORT", "us"),
                    ("GL_UNSIGNED_INT", "ui"),
                ]);
                if self.rng.chance(30) {
                    self.line(format!(
                        "glDrawRangeElements {mode} 0 {} {k} {ty} {pre}[{}]",
                        n - 1,
                        idx.join(",")
                    ));
                } else {
                    self.line(format!(
                        "glDrawElements {mode} {k} {ty} {pre}[{}]",
                        idx.join(",")
                    ));
                }
            }
            _ => {
                self.line(format!("glBegin {mode}"));
                for _ in 0..self.rng.below(n) + 1 {
                    let i = self.rng.below(n);
                    self.line(format!("glArrayElement {i}"));
                }
                self.line("glEnd");
            }
        }
        // The arrays' memory is the player's for the rest of the trace, but later
        // draws need not use them. After glDrawArrays/glDrawElements the current
        // values of the enabled arrays are indeterminate (spec 2.8): set them again.
        self.line("glDisableClientState GL_VERTEX_ARRAY");
        if col {
            self.line("glDisableClientState GL_COLOR_ARRAY");
            let c = self.color();
            self.line(format!("glColor4f {c}"));
        }
        if tex {
            self.line("glDisableClientState GL_TEXTURE_COORD_ARRAY");
            let (s, t) = (self.num(-1.0, 2.0), self.num(-1.0, 2.0));
            self.line(format!("glTexCoord2f {s} {t}"));
        }
        if norm {
            self.line("glDisableClientState GL_NORMAL_ARRAY");
            self.line("glNormal3f 0 0 1");
        }
    }

    fn texture(&mut self) {
        self.textures += 1;
        let name = self.textures;
        let seed = self.rng.below(1000);
        let (min, mag) = (self.en(MIN_FILTERS), self.en(&["GL_NEAREST", "GL_LINEAR"]));
        let (ws, wt) = (self.en(WRAPS), self.en(WRAPS));
        let (fmt, comps) = *self.rng.pick(FORMATS);
        let internal = self.en(INTERNAL);
        let mipmap = min.contains("MIPMAP");
        let kind = self.rng.below(10);
        let target = match kind {
            0 => "GL_TEXTURE_1D",
            1 => "GL_TEXTURE_3D",
            2 => "GL_TEXTURE_CUBE_MAP",
            _ => "GL_TEXTURE_2D",
        };
        self.line(format!("glBindTexture {target} {name}"));
        let sz = |rng: &mut Rng| 1usize << rng.below(6);
        match kind {
            0 => {
                let w = sz(self.rng);
                if mipmap && self.rng.chance(50) {
                    self.line(format!(
                        "gluBuild1DMipmaps GL_TEXTURE_1D {internal} {w} {fmt} GL_UNSIGNED_BYTE @img:{w}:1:1:{comps}:{seed}"
                    ));
                } else {
                    let mut w = w;
                    let mut level = 0;
                    loop {
                        self.line(format!(
                            "glTexImage1D GL_TEXTURE_1D {level} {internal} {w} 0 {fmt} GL_UNSIGNED_BYTE @img:{w}:1:1:{comps}:{}",
                            seed + level
                        ));
                        if !mipmap || w == 1 {
                            break;
                        }
                        w /= 2;
                        level += 1;
                    }
                }
            }
            1 => {
                let (w, h, d) = (
                    sz(self.rng).min(16),
                    sz(self.rng).min(16),
                    sz(self.rng).min(8),
                );
                let (mut w, mut h, mut d, mut level) = (w, h, d, 0);
                loop {
                    self.line(format!(
                        "glTexImage3D GL_TEXTURE_3D {level} {internal} {w} {h} {d} 0 {fmt} GL_UNSIGNED_BYTE @img:{w}:{h}:{d}:{comps}:{}",
                        seed + level
                    ));
                    if !mipmap || (w == 1 && h == 1 && d == 1) {
                        break;
                    }
                    (w, h, d) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1));
                    level += 1;
                }
                let wr = self.en(WRAPS);
                self.line(format!(
                    "glTexParameteri GL_TEXTURE_3D GL_TEXTURE_WRAP_R {wr}"
                ));
            }
            2 => {
                let w = sz(self.rng).min(16);
                for (i, face) in CUBE_FACES.iter().enumerate() {
                    let (mut s, mut level) = (w, 0);
                    loop {
                        self.line(format!(
                            "glTexImage2D {face} {level} {internal} {s} {s} 0 {fmt} GL_UNSIGNED_BYTE @img:{s}:{s}:1:{comps}:{}",
                            seed + 7 * i + level
                        ));
                        if !mipmap || s == 1 {
                            break;
                        }
                        s /= 2;
                        level += 1;
                    }
                }
            }
            _ => {
                let (w, h) = (sz(self.rng), sz(self.rng));
                if mipmap && self.rng.chance(40) {
                    // GLU scales a size that is not a power of two first.
                    let (w, h) = if self.rng.chance(35) {
                        (self.rng.below(20) + 1, self.rng.below(20) + 1)
                    } else {
                        (w, h)
                    };
                    self.line(format!(
                        "gluBuild2DMipmaps GL_TEXTURE_2D {internal} {w} {h} {fmt} GL_UNSIGNED_BYTE @img:{w}:{h}:1:{comps}:{seed}"
                    ));
                } else if self.rng.chance(15) && !mipmap {
                    // From the colour buffer.
                    let (x, y) = (self.rng.below(32), self.rng.below(32));
                    self.line(format!(
                        "glCopyTexImage2D GL_TEXTURE_2D 0 {internal} {x} {y} {w} {h} 0"
                    ));
                } else {
                    let (mut w, mut h, mut level) = (w, h, 0);
                    loop {
                        self.line(format!(
                            "glTexImage2D GL_TEXTURE_2D {level} {internal} {w} {h} 0 {fmt} GL_UNSIGNED_BYTE @img:{w}:{h}:1:{comps}:{}",
                            seed + level
                        ));
                        if !mipmap || (w == 1 && h == 1) {
                            break;
                        }
                        (w, h) = ((w / 2).max(1), (h / 2).max(1));
                        level += 1;
                    }
                    if self.rng.chance(25) && w >= 2 && h >= 2 {
                        self.line(format!(
                            "glTexSubImage2D GL_TEXTURE_2D 0 1 1 1 1 GL_RGBA GL_UNSIGNED_BYTE @img:1:1:1:4:{}",
                            seed + 99
                        ));
                    }
                }
            }
        }
        self.line(format!(
            "glTexParameteri {target} GL_TEXTURE_MIN_FILTER {min}"
        ));
        self.line(format!(
            "glTexParameteri {target} GL_TEXTURE_MAG_FILTER {mag}"
        ));
        self.line(format!("glTexParameteri {target} GL_TEXTURE_WRAP_S {ws}"));
        self.line(format!("glTexParameteri {target} GL_TEXTURE_WRAP_T {wt}"));
        if self.rng.chance(20) {
            let c = self.color();
            self.line(format!(
                "glTexParameterfv {target} GL_TEXTURE_BORDER_COLOR [{}]",
                c.replace(' ', ",")
            ));
        }
        if self.rng.chance(15) {
            let b = self.num(-1.0, 1.0);
            self.line(format!(
                "glTexEnvf GL_TEXTURE_FILTER_CONTROL GL_TEXTURE_LOD_BIAS {b}"
            ));
        }
        if self.rng.chance(10) {
            let (lo, hi) = (self.num(0.0, 2.0), self.num(1.0, 8.0));
            self.line(format!("glTexParameterf {target} GL_TEXTURE_MIN_LOD {lo}"));
            self.line(format!("glTexParameterf {target} GL_TEXTURE_MAX_LOD {hi}"));
        }
        self.line(format!("glEnable {target}"));
    }

    fn tex_env(&mut self) {
        let mode = self.en(ENV_MODES);
        self.line(format!(
            "glTexEnvi GL_TEXTURE_ENV GL_TEXTURE_ENV_MODE {mode}"
        ));
        if self.rng.chance(30) {
            let c = self.color().replace(' ', ",");
            self.line(format!(
                "glTexEnvfv GL_TEXTURE_ENV GL_TEXTURE_ENV_COLOR [{c}]"
            ));
        }
        if mode == "GL_COMBINE" {
            let f = self.en(COMBINE_RGB);
            self.line(format!("glTexEnvi GL_TEXTURE_ENV GL_COMBINE_RGB {f}"));
            let fa = self.en(&COMBINE_RGB[..6]);
            self.line(format!("glTexEnvi GL_TEXTURE_ENV GL_COMBINE_ALPHA {fa}"));
            for i in 0..3 {
                let s = self.en(COMBINE_SOURCES);
                self.line(format!("glTexEnvi GL_TEXTURE_ENV GL_SOURCE{i}_RGB {s}"));
                let o = self.en(&[
                    "GL_SRC_COLOR",
                    "GL_ONE_MINUS_SRC_COLOR",
                    "GL_SRC_ALPHA",
                    "GL_ONE_MINUS_SRC_ALPHA",
                ]);
                self.line(format!("glTexEnvi GL_TEXTURE_ENV GL_OPERAND{i}_RGB {o}"));
                let s = self.en(COMBINE_SOURCES);
                self.line(format!("glTexEnvi GL_TEXTURE_ENV GL_SOURCE{i}_ALPHA {s}"));
            }
            if self.rng.chance(30) {
                let sc = self.rng.pick(&["1", "2", "4"]).to_string();
                self.line(format!("glTexEnvf GL_TEXTURE_ENV GL_RGB_SCALE {sc}"));
            }
        }
    }

    fn lighting(&mut self) {
        let light = self.rng.below(3);
        match self.rng.below(8) {
            0 | 1 => {
                let w = self.rng.pick(&["0", "1"]).to_string();
                let p = self.array(3, -2.0, 2.0);
                let p = format!("{},{w}]", &p[..p.len() - 1]);
                self.line(format!("glLightfv GL_LIGHT{light} GL_POSITION {p}"));
            }
            2 => {
                let pname = self.en(&["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"]);
                let c = self.color().replace(' ', ",");
                self.line(format!("glLightfv GL_LIGHT{light} {pname} [{c}]"));
            }
            3 => {
                let d = self.array(3, -1.0, 1.0);
                let cut = self.num(10.0, 90.0);
                let e = self.num(0.0, 20.0);
                self.line(format!("glLightfv GL_LIGHT{light} GL_SPOT_DIRECTION {d}"));
                self.line(format!("glLightf GL_LIGHT{light} GL_SPOT_CUTOFF {cut}"));
                self.line(format!("glLightf GL_LIGHT{light} GL_SPOT_EXPONENT {e}"));
            }
            4 => {
                let pname = self.en(&[
                    "GL_CONSTANT_ATTENUATION",
                    "GL_LINEAR_ATTENUATION",
                    "GL_QUADRATIC_ATTENUATION",
                ]);
                let v = self.num(0.0, 2.0);
                self.line(format!("glLightf GL_LIGHT{light} {pname} {v}"));
            }
            5 => {
                let face = self.en(&["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]);
                let pname = self.en(&[
                    "GL_AMBIENT",
                    "GL_DIFFUSE",
                    "GL_SPECULAR",
                    "GL_EMISSION",
                    "GL_AMBIENT_AND_DIFFUSE",
                ]);
                let c = self.color().replace(' ', ",");
                self.line(format!("glMaterialfv {face} {pname} [{c}]"));
                if self.rng.chance(40) {
                    let s = self.num(0.0, 128.0);
                    self.line(format!("glMaterialf {face} GL_SHININESS {s}"));
                }
            }
            6 => {
                let face = self.en(&["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]);
                let pname = self.en(&[
                    "GL_AMBIENT",
                    "GL_DIFFUSE",
                    "GL_SPECULAR",
                    "GL_EMISSION",
                    "GL_AMBIENT_AND_DIFFUSE",
                ]);
                self.line(format!("glColorMaterial {face} {pname}"));
            }
            _ => match self.rng.below(4) {
                0 => {
                    let c = self.color().replace(' ', ",");
                    self.line(format!("glLightModelfv GL_LIGHT_MODEL_AMBIENT [{c}]"));
                }
                1 => {
                    let v = self.rng.below(2);
                    self.line(format!("glLightModeli GL_LIGHT_MODEL_TWO_SIDE {v}"));
                }
                2 => {
                    let v = self.rng.below(2);
                    self.line(format!("glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER {v}"));
                }
                _ => {
                    let v = self.en(&["GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR"]);
                    self.line(format!("glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL {v}"));
                }
            },
        }
    }

    fn fragment_state(&mut self) {
        match self.rng.below(16) {
            0 => {
                let (s, d) = (self.en(FACTORS), self.en(FACTORS));
                if self.rng.chance(25) {
                    let (sa, da) = (self.en(FACTORS), self.en(FACTORS));
                    self.line(format!("glBlendFuncSeparate {s} {d} {sa} {da}"));
                } else {
                    self.line(format!("glBlendFunc {s} {d}"));
                }
            }
            1 => {
                let e = self.en(EQUATIONS);
                self.line(format!("glBlendEquation {e}"));
            }
            2 => {
                let c = self.color();
                self.line(format!("glBlendColor {c}"));
            }
            3 => {
                let op = self.en(LOGIC_OPS);
                self.line(format!("glLogicOp {op}"));
            }
            4 => {
                let f = self.en(FUNCS);
                self.line(format!("glDepthFunc {f}"));
            }
            5 => {
                let (f, r) = (self.en(FUNCS), self.num(0.0, 1.0));
                self.line(format!("glAlphaFunc {f} {r}"));
            }
            6 => {
                let (f, r, m) = (self.en(FUNCS), self.int(0, 3), self.int(0, 255));
                self.line(format!("glStencilFunc {f} {r} {m}"));
            }
            7 => {
                let (a, b, c) = (
                    self.en(STENCIL_OPS),
                    self.en(STENCIL_OPS),
                    self.en(STENCIL_OPS),
                );
                self.line(format!("glStencilOp {a} {b} {c}"));
            }
            8 => {
                let (x, y, w, h) = (
                    self.int(0, 40),
                    self.int(0, 40),
                    self.int(0, 64),
                    self.int(0, 64),
                );
                self.line(format!("glScissor {x} {y} {w} {h}"));
            }
            9 => {
                let m: Vec<String> = (0..4)
                    .map(|_| if self.rng.chance(80) { "1" } else { "0" }.to_string())
                    .collect();
                self.line(format!("glColorMask {}", m.join(" ")));
            }
            10 => {
                let m = self.rng.below(2);
                self.line(format!("glDepthMask {m}"));
            }
            11 => {
                let (n, f) = (self.num(0.0, 1.0), self.num(0.0, 1.0));
                self.line(format!("glDepthRange {n} {f}"));
            }
            12 => {
                let m = self.int(0, 255);
                self.line(format!("glStencilMask {m}"));
            }
            13 => {
                let (f, u) = (self.num(-2.0, 2.0), self.num(-4.0, 4.0));
                self.line(format!("glPolygonOffset {f} {u}"));
            }
            14 => {
                let mode = self.en(&["GL_EXP", "GL_EXP2", "GL_LINEAR"]);
                self.line(format!("glFogi GL_FOG_MODE {mode}"));
                let (d, s, e) = (self.num(0.0, 2.0), self.num(-1.0, 2.0), self.num(2.0, 5.0));
                self.line(format!("glFogf GL_FOG_DENSITY {d}"));
                self.line(format!("glFogf GL_FOG_START {s}"));
                self.line(format!("glFogf GL_FOG_END {e}"));
                let c = self.color().replace(' ', ",");
                self.line(format!("glFogfv GL_FOG_COLOR [{c}]"));
                if self.rng.chance(25) {
                    let src = self.en(&["GL_FOG_COORDINATE", "GL_FRAGMENT_DEPTH"]);
                    self.line(format!("glFogi GL_FOG_COORDINATE_SOURCE {src}"));
                }
            }
            _ => {
                let t = self.en(&[
                    "GL_PERSPECTIVE_CORRECTION_HINT",
                    "GL_FOG_HINT",
                    "GL_LINE_SMOOTH_HINT",
                ]);
                let v = self.en(&["GL_FASTEST", "GL_NICEST", "GL_DONT_CARE"]);
                self.line(format!("glHint {t} {v}"));
            }
        }
    }

    fn raster_state(&mut self) {
        match self.rng.below(10) {
            0 => {
                let m = self.en(&["GL_FLAT", "GL_SMOOTH"]);
                self.line(format!("glShadeModel {m}"));
            }
            1 => {
                let f = self.en(&["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]);
                self.line(format!("glCullFace {f}"));
            }
            2 => {
                let f = self.en(&["GL_CW", "GL_CCW"]);
                self.line(format!("glFrontFace {f}"));
            }
            3 => {
                let face = self.en(&["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]);
                let m = self.en(&["GL_POINT", "GL_LINE", "GL_FILL"]);
                self.line(format!("glPolygonMode {face} {m}"));
            }
            4 => {
                let w = self.rng.pick(&["1", "1.5", "2", "3", "4.5"]).to_string();
                self.line(format!("glLineWidth {w}"));
            }
            5 => {
                let s = self.rng.pick(&["1", "2", "3.5", "5", "8"]).to_string();
                self.line(format!("glPointSize {s}"));
            }
            6 => {
                let (f, p) = (self.int(1, 4), self.int(0, 65535));
                self.line(format!("glLineStipple {f} {p}"));
            }
            7 => {
                let seed = self.rng.below(1000);
                self.line(format!("glPolygonStipple @bytes:128:{seed}"));
            }
            8 => {
                let plane = self.rng.below(2);
                let p = self.array(4, -1.0, 1.0);
                self.line(format!("glClipPlane GL_CLIP_PLANE{plane} {p}"));
            }
            _ => {
                let coord = self.rng.pick(&["GL_S", "GL_T"]).to_string();
                let m = self.en(TEXGEN_MODES);
                self.line(format!("glTexGeni {coord} GL_TEXTURE_GEN_MODE {m}"));
                if m.contains("LINEAR") {
                    let p = self.array(4, -1.0, 1.0);
                    let which = if m == "GL_EYE_LINEAR" {
                        "GL_EYE_PLANE"
                    } else {
                        "GL_OBJECT_PLANE"
                    };
                    self.line(format!("glTexGenfv {coord} {which} {p}"));
                }
            }
        }
    }

    fn matrices(&mut self) {
        match self.rng.below(9) {
            0 => {
                let a = self.num(0.0, 360.0);
                let axis = self
                    .rng
                    .pick(&["0 0 1", "1 0 0", "0 1 0", "1 1 0"])
                    .to_string();
                self.line(format!("glRotatef {a} {axis}"));
            }
            1 => {
                let (x, y, z) = (
                    self.num(-0.5, 0.5),
                    self.num(-0.5, 0.5),
                    self.num(-0.5, 0.5),
                );
                self.line(format!("glTranslatef {x} {y} {z}"));
            }
            2 => {
                let (x, y) = (self.num(0.25, 1.5), self.num(0.25, 1.5));
                let z = self.num(0.5, 1.5);
                self.line(format!("glScalef {x} {y} {z}"));
            }
            3 | 4 => {
                let m = self.matrix;
                let limit = [30, 2, 2][m];
                if self.pushed[m] > 0 && self.rng.chance(60) {
                    self.pushed[m] -= 1;
                    self.line("glPopMatrix");
                } else if self.pushed[m] < limit {
                    self.pushed[m] += 1;
                    self.line("glPushMatrix");
                } else if self.edge(50) {
                    // Overflow: STACK_OVERFLOW on both, the stack unchanged.
                    for _ in 0..40 {
                        self.line("glPushMatrix");
                    }
                    self.line("glLoadIdentity");
                } else {
                    self.line("glLoadIdentity");
                }
                if self.edge(10) && self.pushed[m] == 0 {
                    self.line("glPopMatrix");
                }
            }
            5 => {
                // The texture matrix, then back.
                let m = ["GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"];
                self.line("glMatrixMode GL_TEXTURE");
                let (s, a) = (self.num(0.5, 2.0), self.num(0.0, 90.0));
                self.line(format!("glScalef {s} {s} 1"));
                self.line(format!("glRotatef {a} 0 0 1"));
                self.line(format!("glMatrixMode {}", m[self.matrix]));
            }
            6 => {
                let v = self.array(16, -1.0, 1.0);
                if self.rng.chance(50) {
                    self.line(format!("glMultMatrixf {v}"));
                } else {
                    self.line(format!("glLoadTransposeMatrixf {v}"));
                }
            }
            7 => {
                let (x, y, z) = (
                    self.num(-0.5, 0.5),
                    self.num(-0.5, 0.5),
                    self.num(-0.5, 0.5),
                );
                self.line(format!(
                    "glMultMatrixd [1,0,0,0,0,1,0,0,0,0,1,0,{x},{y},{z},1]"
                ));
            }
            _ => {
                let (x, y, w, h) = (
                    self.int(0, 16),
                    self.int(0, 16),
                    self.int(16, 64),
                    self.int(16, 64),
                );
                self.line(format!("glViewport {x} {y} {w} {h}"));
            }
        }
    }

    fn pixels(&mut self) {
        let (x, y, z) = (
            self.num(-1.0, 0.9),
            self.num(-1.0, 0.9),
            self.num(-0.9, 0.9),
        );
        if self.rng.chance(20) {
            let (wx, wy) = (self.int(0, 60), self.int(0, 60));
            self.line(format!("glWindowPos2i {wx} {wy}"));
        } else if self.rng.chance(50) {
            self.line(format!("glRasterPos3f {x} {y} {z}"));
        } else {
            self.line(format!("glRasterPos2f {x} {y}"));
        }
        match self.rng.below(6) {
            0 | 1 => {
                // Sizes the data covers.
                let (w, h) = (self.rng.below(24) + 1, self.rng.below(24) + 1);
                let (fmt, comps) = *self.rng.pick(FORMATS);
                let seed = self.rng.below(1000);
                if self.rng.chance(25) {
                    let (zx, zy) = (
                        self.rng.pick(&["1", "2", "0.5", "-1", "1.5"]).to_string(),
                        self.rng.pick(&["1", "2", "0.5", "-1", "3"]).to_string(),
                    );
                    self.line(format!("glPixelZoom {zx} {zy}"));
                }
                if self.rng.chance(20) {
                    let (s, b) = (self.num(0.0, 2.0), self.num(-0.5, 0.5));
                    self.line(format!("glPixelTransferf GL_RED_SCALE {s}"));
                    self.line(format!("glPixelTransferf GL_GREEN_BIAS {b}"));
                }
                self.line(format!(
                    "glDrawPixels {w} {h} {fmt} GL_UNSIGNED_BYTE @img:{w}:{h}:1:{comps}:{seed}"
                ));
            }
            2 => {
                let (sx, sy, w, h) = (
                    self.int(0, 40),
                    self.int(0, 40),
                    self.int(1, 24),
                    self.int(1, 24),
                );
                let t = self.en(&["GL_COLOR", "GL_DEPTH", "GL_STENCIL"]);
                self.line(format!("glCopyPixels {sx} {sy} {w} {h} {t}"));
            }
            3 | 4 => {
                let (w, h) = (self.rng.below(24) + 1, self.rng.below(24) + 1);
                let bytes = w.div_ceil(8).div_ceil(4) * 4 * h;
                let seed = self.rng.below(1000);
                let (xo, yo, xm, ym) = (
                    self.num(-2.0, 2.0),
                    self.num(-2.0, 2.0),
                    self.num(-4.0, 12.0),
                    self.num(-4.0, 4.0),
                );
                self.line(format!(
                    "glBitmap {w} {h} {xo} {yo} {xm} {ym} @bytes:{bytes}:{seed}"
                ));
            }
            _ => {
                let (x, y) = (self.rng.below(60), self.rng.below(60));
                self.line(format!("glReadPixels {x} {y} 4 4 GL_RGBA GL_UNSIGNED_BYTE"));
            }
        }
    }

    fn accum(&mut self) {
        let op = self.en(&["GL_ACCUM", "GL_LOAD", "GL_RETURN", "GL_MULT", "GL_ADD"]);
        let v = self.num(-1.0, 2.0);
        self.line(format!("glAccum {op} {v}"));
    }

    fn glu(&mut self) {
        match self.rng.below(4) {
            0 => {
                let s = self.en(&["GLU_FILL", "GLU_LINE", "GLU_POINT", "GLU_SILHOUETTE"]);
                self.line(format!("gluQuadricDrawStyle {s}"));
                let n = self.en(&["GLU_SMOOTH", "GLU_FLAT", "GLU_NONE"]);
                self.line(format!("gluQuadricNormals {n}"));
                let o = self.en(&["GLU_OUTSIDE", "GLU_INSIDE"]);
                self.line(format!("gluQuadricOrientation {o}"));
                let t = self.rng.below(2);
                self.line(format!("gluQuadricTexture {t}"));
            }
            1 => {
                // Slices and stacks stay small: GLU loops over them.
                let (r, sl, st) = (
                    self.num(0.1, 0.9),
                    self.rng.below(14) + 3,
                    self.rng.below(11) + 2,
                );
                match self.rng.below(4) {
                    0 => self.line(format!("gluSphere {r} {sl} {st}")),
                    1 => {
                        let (t, h) = (self.num(0.0, 0.8), self.num(0.1, 1.5));
                        self.line(format!("gluCylinder {r} {t} {h} {sl} {st}"));
                    }
                    2 => {
                        let i = self.num(0.0, 0.3);
                        self.line(format!("gluDisk {i} {r} {sl} {st}"));
                    }
                    _ => {
                        let (i, a, b) = (
                            self.num(0.0, 0.3),
                            self.num(0.0, 360.0),
                            self.num(-360.0, 360.0),
                        );
                        self.line(format!("gluPartialDisk {i} {r} {sl} {st} {a} {b}"));
                    }
                }
            }
            _ => {
                let rule = self.en(&[
                    "GLU_TESS_WINDING_ODD",
                    "GLU_TESS_WINDING_NONZERO",
                    "GLU_TESS_WINDING_POSITIVE",
                    "GLU_TESS_WINDING_NEGATIVE",
                    "GLU_TESS_WINDING_ABS_GEQ_TWO",
                ]);
                let boundary = if self.rng.chance(15) { 1 } else { 0 };
                let mut s = format!("gluTessPolygon {rule} {boundary} 0 0 1");
                for _ in 0..self.rng.below(3) + 1 {
                    let n = self.rng.below(6) + 3;
                    let mut pts = Vec::new();
                    // Finite coordinates: the tessellator's sweep is not the target.
                    for _ in 0..n {
                        pts.push(fmt(self.rng.f(-0.9, 0.9)));
                        pts.push(fmt(self.rng.f(-0.9, 0.9)));
                        pts.push("0".into());
                    }
                    let _ = write!(s, " [{}]", pts.join(","));
                }
                self.line(s);
            }
        }
    }

    fn query(&mut self) {
        match self.rng.below(9) {
            0..=2 => {
                let p = self.rng.pick(GET_FLOATS).to_string();
                self.line(format!("glGetFloatv {p}"));
            }
            3 | 4 => {
                let p = self.rng.pick(GET_INTS).to_string();
                self.line(format!("glGetIntegerv {p}"));
            }
            5 => {
                let c = self.rng.pick(CAPS).to_string();
                self.line(format!("glIsEnabled {c}"));
            }
            6 => {
                let face = self.rng.pick(&["GL_FRONT", "GL_BACK"]).to_string();
                let p = self
                    .rng
                    .pick(&["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"])
                    .to_string();
                self.line(format!("glGetMaterialfv {face} {p}"));
            }
            7 => {
                let l = self.rng.below(3);
                let p = self
                    .rng
                    .pick(&["GL_POSITION", "GL_DIFFUSE", "GL_SPOT_DIRECTION"])
                    .to_string();
                self.line(format!("glGetLightfv GL_LIGHT{l} {p}"));
            }
            _ => {
                let p = self
                    .rng
                    .pick(&[
                        "GL_TEXTURE_WIDTH",
                        "GL_TEXTURE_HEIGHT",
                        "GL_TEXTURE_INTERNAL_FORMAT",
                        "GL_TEXTURE_BORDER",
                    ])
                    .to_string();
                self.line(format!("glGetTexLevelParameteriv GL_TEXTURE_2D 0 {p}"));
            }
        }
    }

    fn attrib(&mut self) {
        if self.attrib > 0 && self.rng.chance(55) {
            self.attrib -= 1;
            self.line("glPopAttrib");
        } else if self.attrib < 15 {
            self.attrib += 1;
            let bits = self
                .rng
                .pick(&[
                    "GL_ALL_ATTRIB_BITS",
                    "GL_ENABLE_BIT",
                    "GL_CURRENT_BIT",
                    "GL_LIGHTING_BIT",
                    "GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT",
                    "GL_TEXTURE_BIT",
                    "GL_POLYGON_BIT|GL_LINE_BIT|GL_POINT_BIT",
                    "GL_FOG_BIT|GL_TRANSFORM_BIT",
                    "GL_PIXEL_MODE_BIT|GL_SCISSOR_BIT|GL_STENCIL_BUFFER_BIT",
                ])
                .to_string();
            self.line(format!("glPushAttrib {bits}"));
        }
        if self.rng.chance(10) {
            if self.client_attrib > 0 {
                self.client_attrib -= 1;
                self.line("glPopClientAttrib");
            } else {
                self.client_attrib += 1;
                self.line("glPushClientAttrib GL_CLIENT_ALL_ATTRIB_BITS");
            }
        }
    }

    fn unit(&mut self) {
        let u = self.rng.below(2);
        self.line(format!("glActiveTexture GL_TEXTURE{u}"));
        if self.rng.chance(60) {
            self.texture();
        } else {
            self.tex_env();
        }
        self.line("glActiveTexture GL_TEXTURE0");
    }

    fn list(&mut self) {
        let name = self.lists.len() as u32 + 1;
        let mode = self
            .rng
            .pick(&["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
            .to_string();
        self.line(format!("glNewList {name} {mode}"));
        self.in_list = true;
        for _ in 0..self.rng.below(5) + 1 {
            self.step(true);
        }
        self.in_list = false;
        self.line("glEndList");
        self.lists.push(name);
        if mode == "GL_COMPILE" || self.rng.chance(30) {
            self.line(format!("glCallList {name}"));
        }
    }

    /// An invalid call (edge mode): the error must match.
    fn invalid(&mut self) {
        let l = match self.rng.below(14) {
            0 => "glEnable 0x1234".to_string(),
            1 => "glBlendFunc 0x9999 GL_ONE".into(),
            2 => "glTexImage2D GL_TEXTURE_2D 0 GL_RGBA -1 4 0 GL_RGBA GL_UNSIGNED_BYTE NULL".into(),
            3 => "glTexImage2D GL_TEXTURE_2D 0 GL_RGBA 4 4 2 GL_RGBA GL_UNSIGNED_BYTE NULL".into(),
            4 => "glTexImage2D GL_TEXTURE_2D 99 GL_RGBA 4 4 0 GL_RGBA GL_UNSIGNED_BYTE NULL".into(),
            5 => "glDrawPixels -1 4 GL_RGBA GL_UNSIGNED_BYTE @img:4:4:1:4:1".into(),
            6 => "glEndList".into(),
            7 => "glPopAttrib".into(),
            8 => "glLineWidth 0".into(),
            9 => "glPointSize -1".into(),
            10 => "glViewport 0 0 -1 5".into(),
            11 => "glGenLists -1".into(),
            12 => "glTexParameteri GL_TEXTURE_2D GL_TEXTURE_MIN_FILTER GL_REPEAT".into(),
            _ => "glMatrixMode GL_COLOR".into(),
        };
        // glPopAttrib with an empty stack only when nothing was pushed.
        if l == "glPopAttrib" && self.attrib > 0 {
            return;
        }
        if l == "glEndList" && self.in_list {
            return;
        }
        self.line(l);
    }

    /// Evaluators: a 1D curve or a 2D patch, by glEvalCoord, glEvalPoint or a mesh.
    fn evaluators(&mut self) {
        if self.rng.chance(45) {
            let order = self.rng.below(4) + 2;
            let pts = self.array(3 * order, -0.9, 0.9);
            self.line(format!("glMap1f GL_MAP1_VERTEX_3 0 1 3 {order} {pts}"));
            self.line("glEnable GL_MAP1_VERTEX_3");
            let color = self.rng.chance(40);
            if color {
                let c = self.array(4 * order, 0.0, 1.0);
                self.line(format!("glMap1f GL_MAP1_COLOR_4 0 1 4 {order} {c}"));
                self.line("glEnable GL_MAP1_COLOR_4");
            }
            let n = self.rng.below(12) + 1;
            if self.rng.chance(50) {
                self.line(format!("glMapGrid1f {n} 0 1"));
                let m = self.en(&["GL_LINE", "GL_POINT"]);
                let (i1, i2) = (self.rng.below(2), n - self.rng.below(2));
                self.line(format!("glEvalMesh1 {m} {i1} {i2}"));
            } else {
                let mode = self.en(&["GL_LINE_STRIP", "GL_POINTS", "GL_LINE_LOOP"]);
                self.line(format!("glBegin {mode}"));
                for k in 0..=n {
                    if self.rng.chance(20) {
                        self.line(format!("glEvalPoint1 {k}"));
                    } else {
                        let u = fmt(k as f64 / n as f64);
                        self.line(format!("glEvalCoord1f {u}"));
                    }
                }
                self.line("glEnd");
            }
            if self.rng.chance(60) {
                self.line("glDisable GL_MAP1_VERTEX_3");
                if color {
                    self.line("glDisable GL_MAP1_COLOR_4");
                }
            }
        } else {
            let (uo, vo) = (self.rng.below(3) + 2, self.rng.below(3) + 2);
            let mut pts = Vec::new();
            for j in 0..vo {
                for i in 0..uo {
                    let x = -0.8 + 1.6 * i as f64 / (uo - 1) as f64;
                    let y = -0.8 + 1.6 * j as f64 / (vo - 1) as f64;
                    pts.push(fmt(x + self.rng.f(-0.125, 0.125)));
                    pts.push(fmt(y + self.rng.f(-0.125, 0.125)));
                    pts.push(self.num(-0.5, 0.5));
                }
            }
            self.line(format!(
                "glMap2f GL_MAP2_VERTEX_3 0 1 3 {uo} 0 1 {} {vo} [{}]",
                3 * uo,
                pts.join(",")
            ));
            self.line("glEnable GL_MAP2_VERTEX_3");
            let extra = *self.rng.pick(&[
                ("", 0),
                ("GL_MAP2_TEXTURE_COORD_2", 2),
                ("GL_MAP2_COLOR_4", 4),
                ("GL_MAP2_NORMAL", 3),
            ]);
            if extra.1 > 0 {
                let (lo, hi) = if extra.1 == 3 {
                    (-1.0, 1.0)
                } else {
                    (0.0, 1.0)
                };
                let c = self.array(extra.1 * uo * vo, lo, hi);
                self.line(format!(
                    "glMap2f {} 0 1 {} {uo} 0 1 {} {vo} {c}",
                    extra.0,
                    extra.1,
                    extra.1 * uo
                ));
                self.line(format!("glEnable {}", extra.0));
            }
            let auto = self.rng.chance(30);
            if auto {
                self.line("glEnable GL_AUTO_NORMAL");
            }
            let (nu, nv) = (self.rng.below(8) + 1, self.rng.below(8) + 1);
            if self.rng.chance(70) {
                self.line(format!("glMapGrid2f {nu} 0 1 {nv} 0 1"));
                let m = self.en(&["GL_FILL", "GL_LINE", "GL_POINT"]);
                self.line(format!("glEvalMesh2 {m} 0 {nu} 0 {nv}"));
            } else {
                self.line("glBegin GL_POINTS");
                for _ in 0..self.rng.below(6) + 1 {
                    let (u, v) = (self.num(0.0, 1.0), self.num(0.0, 1.0));
                    self.line(format!("glEvalCoord2f {u} {v}"));
                }
                self.line("glEnd");
            }
            if self.rng.chance(60) {
                self.line("glDisable GL_MAP2_VERTEX_3");
                if extra.1 > 0 {
                    self.line(format!("glDisable {}", extra.0));
                }
                if auto {
                    self.line("glDisable GL_AUTO_NORMAL");
                }
            }
        }
        if !self.in_list && self.rng.chance(25) {
            let (t, q) = (
                self.rng
                    .pick(&["GL_MAP1_VERTEX_3", "GL_MAP2_VERTEX_3"])
                    .to_string(),
                self.rng
                    .pick(&["GL_ORDER", "GL_DOMAIN", "GL_COEFF"])
                    .to_string(),
            );
            self.line(format!("glGetMapfv {t} {q}"));
        }
    }

    /// A few draws in feedback or selection mode (not compiled: glRenderMode runs at
    /// once), the buffer printed when glRenderMode returns.
    fn feedback(&mut self) {
        let select = self.rng.chance(40);
        if select {
            self.line("glSelectBuffer 512 0");
            self.line("glRenderMode GL_SELECT");
            self.line("glInitNames");
            self.line("glPushName 1");
        } else {
            let ty = self.en(&[
                "GL_2D",
                "GL_3D",
                "GL_3D_COLOR",
                "GL_3D_COLOR_TEXTURE",
                "GL_4D_COLOR_TEXTURE",
            ]);
            self.line(format!("glFeedbackBuffer 4096 {ty} 0"));
            self.line("glRenderMode GL_FEEDBACK");
        }
        for k in 0..self.rng.below(3) + 1 {
            if select {
                self.line(format!("glLoadName {}", k + 2));
            } else if self.rng.chance(30) {
                self.line(format!("glPassThrough {k}"));
            }
            match self.rng.below(4) {
                0 => {
                    let (a, b) = (self.num(-1.0, 0.0), self.num(0.0, 1.0));
                    self.line(format!("glRectf {a} {a} {b} {b}"));
                }
                1 => {
                    let (x, y) = (self.num(-1.0, 0.9), self.num(-1.0, 0.9));
                    self.line(format!("glRasterPos2f {x} {y}"));
                    self.line("glBitmap 1 1 0 0 1 0 ub[255,0,0,0]");
                }
                _ => self.begin_end(),
            }
        }
        self.line("glRenderMode GL_RENDER");
    }

    /// Vertex and element arrays in buffer objects (GL 1.5).
    fn buffers(&mut self) {
        let n = self.rng.below(7) + 3;
        let pos = self.array(3 * n, -1.0, 1.0);
        let col = self.array(4 * n, 0.0, 1.0);
        let data = format!("f[{},{}]", &pos[1..pos.len() - 1], &col[1..col.len() - 1]);
        let usage = self.en(&["GL_STATIC_DRAW", "GL_DYNAMIC_DRAW", "GL_STREAM_DRAW"]);
        self.line("glBindBuffer GL_ARRAY_BUFFER 7");
        self.line(format!(
            "glBufferData GL_ARRAY_BUFFER {} {data} {usage}",
            4 * 7 * n
        ));
        if self.rng.chance(30) {
            let v = self.array(3, -1.0, 1.0);
            let at = 12 * self.rng.below(n);
            self.line(format!("glBufferSubData GL_ARRAY_BUFFER {at} 12 f{v}"));
        }
        self.line("glVertexPointer 3 GL_FLOAT 0 off:0");
        self.line("glEnableClientState GL_VERTEX_ARRAY");
        let color = self.rng.chance(60);
        if color {
            self.line(format!("glColorPointer 4 GL_FLOAT 0 off:{}", 12 * n));
            self.line("glEnableClientState GL_COLOR_ARRAY");
        }
        self.line("glBindBuffer GL_ARRAY_BUFFER 0");
        let mode = self.en(MODES);
        if self.rng.chance(50) {
            let k = self.rng.below(2 * n) + 1;
            let idx: Vec<String> = (0..k).map(|_| self.rng.below(n).to_string()).collect();
            self.line("glBindBuffer GL_ELEMENT_ARRAY_BUFFER 8");
            self.line(format!(
                "glBufferData GL_ELEMENT_ARRAY_BUFFER {} us[{}] GL_STATIC_DRAW",
                2 * k,
                idx.join(",")
            ));
            self.line(format!("glDrawElements {mode} {k} GL_UNSIGNED_SHORT off:0"));
            self.line("glBindBuffer GL_ELEMENT_ARRAY_BUFFER 0");
        } else if self.rng.chance(30) {
            let (f1, c1, c0) = (
                self.rng.below(2),
                self.rng.below(n - 1) + 1,
                self.rng.below(n + 1),
            );
            self.line(format!("glMultiDrawArrays {mode} i[0,{f1}] i[{c0},{c1}] 2"));
        } else {
            let count = self.rng.below(n + 1);
            self.line(format!("glDrawArrays {mode} 0 {count}"));
        }
        self.line("glDisableClientState GL_VERTEX_ARRAY");
        if color {
            self.line("glDisableClientState GL_COLOR_ARRAY");
            let c = self.color();
            self.line(format!("glColor4f {c}"));
        }
        if !self.in_list && self.rng.chance(40) {
            self.line("glBindBuffer GL_ARRAY_BUFFER 7");
            if self.rng.chance(50) {
                self.line(format!("glGetBufferSubData GL_ARRAY_BUFFER 0 {}", 12 * n));
            } else {
                let p = self.en(&["GL_BUFFER_SIZE", "GL_BUFFER_USAGE", "GL_BUFFER_MAPPED"]);
                self.line(format!("glGetBufferParameteriv GL_ARRAY_BUFFER {p}"));
            }
            self.line("glBindBuffer GL_ARRAY_BUFFER 0");
        }
    }

    /// An occlusion query around a draw or two (GL 1.5).
    fn occlusion(&mut self) {
        self.line("glBeginQuery GL_SAMPLES_PASSED 3");
        for _ in 0..self.rng.below(2) + 1 {
            if self.rng.chance(50) {
                let (a, b, c, d) = (
                    self.num(-1.0, 1.0),
                    self.num(-1.0, 1.0),
                    self.num(-1.0, 1.0),
                    self.num(-1.0, 1.0),
                );
                self.line(format!("glRectf {a} {b} {c} {d}"));
            } else {
                self.begin_end();
            }
        }
        self.line("glEndQuery GL_SAMPLES_PASSED");
        self.line("glGetQueryObjectuiv 3 GL_QUERY_RESULT");
        if self.rng.chance(30) {
            self.line("glIsQuery 3");
        }
    }

    /// Interleaved arrays (glInterleavedArrays sets and enables the arrays).
    fn interleaved(&mut self) {
        let (fmt, per) = *self.rng.pick(&[
            ("GL_V2F", [0, 0, 2]),
            ("GL_V3F", [0, 0, 3]),
            ("GL_C3F_V3F", [3, 0, 3]),
            ("GL_N3F_V3F", [0, 3, 3]),
            ("GL_C4F_N3F_V3F", [4, 3, 3]),
            ("GL_T2F_V3F", [2, 0, 3]),
            ("GL_T2F_C3F_V3F", [5, 0, 3]),
        ]);
        let n = self.rng.below(6) + 3;
        let mut v = Vec::new();
        for _ in 0..n {
            for _ in 0..per[0] {
                v.push(self.num(0.0, 1.0));
            }
            for _ in 0..per[1] {
                v.push(self.num(-1.0, 1.0));
            }
            for _ in 0..per[2] {
                v.push(self.num(-0.9, 0.9));
            }
        }
        self.line(format!("glInterleavedArrays {fmt} 0 f[{}]", v.join(",")));
        let mode = self.en(MODES);
        let count = self.rng.below(n + 1);
        self.line(format!("glDrawArrays {mode} 0 {count}"));
        for a in [
            "GL_VERTEX_ARRAY",
            "GL_COLOR_ARRAY",
            "GL_NORMAL_ARRAY",
            "GL_TEXTURE_COORD_ARRAY",
        ] {
            self.line(format!("glDisableClientState {a}"));
        }
        let c = self.color();
        self.line(format!("glColor4f {c}"));
        self.line("glNormal3f 0 0 1");
        self.line("glTexCoord2f 0 0");
    }

    /// Point parameters (GL 1.4), pixel maps and stores, clear values, texgen R/Q,
    /// more texture uploads.
    fn misc_state(&mut self) {
        match self.rng.below(9) {
            0 => {
                let p = self.en(&[
                    "GL_POINT_SIZE_MIN",
                    "GL_POINT_SIZE_MAX",
                    "GL_POINT_FADE_THRESHOLD_SIZE",
                ]);
                let v = self.num(0.0, 6.0);
                self.line(format!("glPointParameterf {p} {v}"));
            }
            1 => {
                let (a, b, c) = (self.num(0.0, 2.0), self.num(0.0, 1.0), self.num(0.0, 1.0));
                self.line(format!(
                    "glPointParameterfv GL_POINT_DISTANCE_ATTENUATION [{a},{b},{c}]"
                ));
            }
            2 => {
                let map = self.en(&[
                    "GL_PIXEL_MAP_R_TO_R",
                    "GL_PIXEL_MAP_G_TO_G",
                    "GL_PIXEL_MAP_B_TO_B",
                    "GL_PIXEL_MAP_A_TO_A",
                ]);
                let size = 1usize << self.rng.below(4);
                let v = self.array(size, 0.0, 1.0);
                self.line(format!("glPixelMapfv {map} {size} {v}"));
                let on = self.rng.below(2);
                self.line(format!("glPixelTransferi GL_MAP_COLOR {on}"));
            }
            3 => {
                // Unpacking by 8 would read past the generated data's rows.
                let (p, a) = if self.rng.chance(50) {
                    (
                        "GL_UNPACK_ALIGNMENT",
                        self.rng.pick(&["1", "2", "4"]).to_string(),
                    )
                } else {
                    (
                        "GL_PACK_ALIGNMENT",
                        self.rng.pick(&["1", "2", "4", "8"]).to_string(),
                    )
                };
                self.line(format!("glPixelStorei {p} {a}"));
                if self.rng.chance(30) {
                    let l = self.rng.below(2);
                    self.line(format!("glPixelStorei GL_UNPACK_LSB_FIRST {l}"));
                }
            }
            4 => {
                let (d, s) = (self.num(0.0, 1.0), self.int(0, 255));
                self.line(format!("glClearDepth {d}"));
                self.line(format!("glClearStencil {s}"));
                let c = self.color();
                self.line(format!("glClearAccum {c}"));
                self.line("glClear GL_DEPTH_BUFFER_BIT|GL_STENCIL_BUFFER_BIT");
            }
            5 => {
                let coord = self.rng.pick(&["GL_R", "GL_Q"]).to_string();
                let m = if coord == "GL_R" {
                    self.en(&[
                        "GL_OBJECT_LINEAR",
                        "GL_EYE_LINEAR",
                        "GL_REFLECTION_MAP",
                        "GL_NORMAL_MAP",
                    ])
                } else {
                    self.en(&["GL_OBJECT_LINEAR", "GL_EYE_LINEAR"])
                };
                self.line(format!("glTexGeni {coord} GL_TEXTURE_GEN_MODE {m}"));
                let p = self.array(4, -1.0, 1.0);
                let which = if m == "GL_EYE_LINEAR" {
                    "GL_EYE_PLANE"
                } else {
                    "GL_OBJECT_PLANE"
                };
                self.line(format!("glTexGenfv {coord} {which} {p}"));
                let cap = if coord == "GL_R" {
                    "GL_TEXTURE_GEN_R"
                } else {
                    "GL_TEXTURE_GEN_Q"
                };
                self.line(format!("glEnable {cap}"));
            }
            6 => {
                // A depth texture compared (GL 1.4 shadows).
                self.textures += 1;
                let (name, s) = (self.textures, 1usize << (self.rng.below(4) + 1));
                let seed = self.rng.below(1000);
                self.line(format!("glBindTexture GL_TEXTURE_2D {name}"));
                let internal = self.en(&[
                    "GL_DEPTH_COMPONENT",
                    "GL_DEPTH_COMPONENT16",
                    "GL_DEPTH_COMPONENT24",
                ]);
                self.line(format!(
                    "glTexImage2D GL_TEXTURE_2D 0 {internal} {s} {s} 0 GL_DEPTH_COMPONENT GL_UNSIGNED_BYTE @img:{s}:{s}:1:1:{seed}"
                ));
                let f = self.en(&["GL_NEAREST", "GL_LINEAR"]);
                self.line(format!(
                    "glTexParameteri GL_TEXTURE_2D GL_TEXTURE_MIN_FILTER {f}"
                ));
                self.line(format!(
                    "glTexParameteri GL_TEXTURE_2D GL_TEXTURE_MAG_FILTER {f}"
                ));
                self.line(
                    "glTexParameteri GL_TEXTURE_2D GL_TEXTURE_COMPARE_MODE GL_COMPARE_R_TO_TEXTURE",
                );
                let func = self.en(FUNCS);
                self.line(format!(
                    "glTexParameteri GL_TEXTURE_2D GL_TEXTURE_COMPARE_FUNC {func}"
                ));
                let m = self.en(&["GL_LUMINANCE", "GL_INTENSITY", "GL_ALPHA"]);
                self.line(format!(
                    "glTexParameteri GL_TEXTURE_2D GL_DEPTH_TEXTURE_MODE {m}"
                ));
                self.line("glEnable GL_TEXTURE_2D");
            }
            7 => {
                // Sub-images and copies into a new 2D texture, maybe mipmapped by
                // GENERATE_MIPMAP.
                self.textures += 1;
                let name = self.textures;
                let (w, h) = (
                    1usize << (self.rng.below(4) + 2),
                    1usize << (self.rng.below(4) + 2),
                );
                let seed = self.rng.below(1000);
                let internal = self.en(&["GL_RGBA", "GL_RGB", "GL_RGBA8", "GL_LUMINANCE"]);
                self.line(format!("glBindTexture GL_TEXTURE_2D {name}"));
                let generate = self.rng.chance(50);
                if generate {
                    self.line("glTexParameteri GL_TEXTURE_2D GL_GENERATE_MIPMAP 1");
                }
                self.line(format!(
                    "glTexImage2D GL_TEXTURE_2D 0 {internal} {w} {h} 0 GL_RGBA GL_UNSIGNED_BYTE @img:{w}:{h}:1:4:{seed}"
                ));
                let (x, y) = (self.rng.below(w / 2), self.rng.below(h / 2));
                let (sw, sh) = (self.rng.below(w - x) + 1, self.rng.below(h - y) + 1);
                if self.rng.chance(50) {
                    self.line(format!(
                        "glTexSubImage2D GL_TEXTURE_2D 0 {x} {y} {sw} {sh} GL_RGB GL_UNSIGNED_BYTE @img:{sw}:{sh}:1:3:{}",
                        seed + 1
                    ));
                } else {
                    // Inside the window: pixels outside it are undefined.
                    let (sx, sy) = (self.rng.below(65 - sw), self.rng.below(65 - sh));
                    self.line(format!(
                        "glCopyTexSubImage2D GL_TEXTURE_2D 0 {x} {y} {sx} {sy} {sw} {sh}"
                    ));
                }
                let min = if generate {
                    self.en(MIN_FILTERS)
                } else {
                    self.en(&["GL_NEAREST", "GL_LINEAR"])
                };
                self.line(format!(
                    "glTexParameteri GL_TEXTURE_2D GL_TEXTURE_MIN_FILTER {min}"
                ));
                self.line("glEnable GL_TEXTURE_2D");
                if !self.in_list && self.rng.chance(40) && internal != "GL_LUMINANCE" {
                    // Level 0: how GENERATE_MIPMAP filters is the implementation's.
                    self.line("glGetTexImage GL_TEXTURE_2D 0 GL_RGBA GL_UNSIGNED_BYTE");
                }
            }
            _ => {
                // 1D and 3D sub-images.
                self.textures += 1;
                let name = self.textures;
                let seed = self.rng.below(1000);
                if self.rng.chance(50) {
                    let w = 1usize << (self.rng.below(4) + 2);
                    self.line(format!("glBindTexture GL_TEXTURE_1D {name}"));
                    self.line(format!(
                        "glTexImage1D GL_TEXTURE_1D 0 GL_RGBA {w} 0 GL_RGBA GL_UNSIGNED_BYTE @img:{w}:1:1:4:{seed}"
                    ));
                    let x = self.rng.below(w / 2);
                    if self.rng.chance(50) {
                        self.line(format!(
                            "glTexSubImage1D GL_TEXTURE_1D 0 {x} 2 GL_RGBA GL_UNSIGNED_BYTE @img:2:1:1:4:{}",
                            seed + 1
                        ));
                    } else {
                        let (sx, sy) = (self.rng.below(48), self.rng.below(48));
                        self.line(format!(
                            "glCopyTexSubImage1D GL_TEXTURE_1D 0 {x} {sx} {sy} 2"
                        ));
                    }
                    self.line("glTexParameteri GL_TEXTURE_1D GL_TEXTURE_MIN_FILTER GL_NEAREST");
                    self.line("glEnable GL_TEXTURE_1D");
                } else {
                    let s = 1usize << (self.rng.below(3) + 1);
                    self.line(format!("glBindTexture GL_TEXTURE_3D {name}"));
                    self.line(format!(
                        "glTexImage3D GL_TEXTURE_3D 0 GL_RGBA {s} {s} {s} 0 GL_RGBA GL_UNSIGNED_BYTE @img:{s}:{s}:{s}:4:{seed}"
                    ));
                    self.line(format!(
                        "glTexSubImage3D GL_TEXTURE_3D 0 0 0 {} 1 1 1 GL_RGBA GL_UNSIGNED_BYTE @img:1:1:1:4:{}",
                        s / 2,
                        seed + 1
                    ));
                    let f = self.en(&["GL_NEAREST", "GL_LINEAR"]);
                    self.line(format!(
                        "glTexParameteri GL_TEXTURE_3D GL_TEXTURE_MIN_FILTER {f}"
                    ));
                    self.line("glEnable GL_TEXTURE_3D");
                }
            }
        }
    }

    /// State queries beyond glGet: texture, environment, texgen, clip planes, names.
    fn query_more(&mut self) {
        match self.rng.below(8) {
            0 => {
                let p = self.rng.pick(&[
                    "GL_TEXTURE_MIN_FILTER",
                    "GL_TEXTURE_MAG_FILTER",
                    "GL_TEXTURE_WRAP_S",
                    "GL_TEXTURE_WRAP_T",
                    "GL_TEXTURE_BORDER_COLOR",
                    "GL_GENERATE_MIPMAP",
                    "GL_TEXTURE_MIN_LOD",
                    "GL_TEXTURE_COMPARE_MODE",
                ]);
                let t = self.rng.pick(&["GL_TEXTURE_2D", "GL_TEXTURE_1D"]);
                self.line(format!("glGetTexParameterfv {t} {p}"));
            }
            1 => {
                let p = self.rng.pick(&[
                    "GL_TEXTURE_ENV_MODE",
                    "GL_TEXTURE_ENV_COLOR",
                    "GL_COMBINE_RGB",
                    "GL_SOURCE0_RGB",
                    "GL_OPERAND1_RGB",
                    "GL_RGB_SCALE",
                ]);
                self.line(format!("glGetTexEnvfv GL_TEXTURE_ENV {p}"));
            }
            2 => {
                let c = self.rng.pick(&["GL_S", "GL_T", "GL_R", "GL_Q"]);
                let p = self
                    .rng
                    .pick(&["GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE"]);
                self.line(format!("glGetTexGenfv {c} {p}"));
            }
            3 => {
                let p = self.rng.below(2);
                self.line(format!("glGetClipPlane GL_CLIP_PLANE{p}"));
            }
            4 => {
                let p = self.rng.pick(&[
                    "GL_CURRENT_RASTER_POSITION_VALID",
                    "GL_DEPTH_WRITEMASK",
                    "GL_COLOR_WRITEMASK",
                    "GL_EDGE_FLAG",
                    "GL_LIGHT_MODEL_TWO_SIDE",
                    "GL_MAP_COLOR",
                    "GL_AUTO_NORMAL",
                ]);
                self.line(format!("glGetBooleanv {p}"));
            }
            5 => {
                let n = self.rng.below(4) + 1;
                if self.rng.chance(50) {
                    self.line(format!("glIsList {n}"));
                } else {
                    self.line(format!("glIsTexture {n}"));
                }
            }
            6 => {
                let p = self.rng.pick(&[
                    "GL_POINT_SIZE_MIN",
                    "GL_POINT_SIZE_MAX",
                    "GL_POINT_FADE_THRESHOLD_SIZE",
                    "GL_POINT_DISTANCE_ATTENUATION",
                    "GL_DEPTH_CLEAR_VALUE",
                    "GL_CURRENT_FOG_COORDINATE",
                    "GL_FOG_START",
                    "GL_FOG_END",
                    "GL_TEXTURE_MATRIX",
                    "GL_TRANSPOSE_MODELVIEW_MATRIX",
                ]);
                self.line(format!("glGetDoublev {p}"));
            }
            _ => {
                let p = self.rng.pick(&[
                    "GL_STENCIL_CLEAR_VALUE",
                    "GL_STENCIL_WRITEMASK",
                    "GL_STENCIL_VALUE_MASK",
                    "GL_STENCIL_PASS_DEPTH_FAIL",
                    "GL_BLEND_SRC_RGB",
                    "GL_BLEND_DST_ALPHA",
                    "GL_TEXTURE_BINDING_1D",
                    "GL_TEXTURE_BINDING_3D",
                    "GL_TEXTURE_BINDING_CUBE_MAP",
                    "GL_CLIENT_ACTIVE_TEXTURE",
                    "GL_ARRAY_BUFFER_BINDING",
                    "GL_PACK_ALIGNMENT",
                    "GL_NAME_STACK_DEPTH",
                    "GL_POLYGON_MODE",
                    "GL_FOG_COORDINATE_SOURCE",
                    "GL_LIGHT_MODEL_COLOR_CONTROL",
                ]);
                self.line(format!("glGetIntegerv {p}"));
            }
        }
    }

    /// One random step. `listed`: inside glNewList, so no list nesting and no stack
    /// pushes left open.
    fn step(&mut self, listed: bool) {
        let r = self.rng.below(116);
        match r {
            0..=9 => {
                let c = self.rng.pick(CAPS).to_string();
                if self.rng.chance(65) {
                    self.line(format!("glEnable {c}"));
                } else {
                    self.line(format!("glDisable {c}"));
                }
            }
            10..=29 => self.begin_end(),
            30..=34 => self.arrays(),
            35..=38 => {
                let (a, b, c, d) = (
                    self.num(-1.0, 1.0),
                    self.num(-1.0, 1.0),
                    self.num(-1.0, 1.0),
                    self.num(-1.0, 1.0),
                );
                self.line(format!("glRectf {a} {b} {c} {d}"));
            }
            39..=46 => self.fragment_state(),
            47..=52 => self.raster_state(),
            53..=58 if !listed => self.matrices(),
            53..=58 => {
                let a = self.num(0.0, 360.0);
                self.line(format!("glRotatef {a} 0 0 1"));
            }
            59..=63 => self.texture(),
            64..=66 => self.tex_env(),
            67..=71 => self.lighting(),
            72..=76 => self.pixels(),
            77 => self.accum(),
            78..=81 => self.glu(),
            82..=85 if !listed => self.query(),
            86..=87 if !listed => self.attrib(),
            88..=89 => self.unit(),
            90..=91 if !listed && !self.in_list => self.list(),
            92 if !self.lists.is_empty() => {
                let l = *self.rng.pick(&self.lists);
                self.line(format!("glCallList {l}"));
            }
            93..=95 if self.mode == Mode::Edge => self.invalid(),
            100..=102 => self.evaluators(),
            103..=104 if !listed && !self.in_list => self.feedback(),
            105..=106 if !listed && !self.in_list => self.buffers(),
            107 if !listed && !self.in_list => self.occlusion(),
            108 => self.interleaved(),
            109..=111 => self.misc_state(),
            112..=114 if !listed => self.query_more(),
            _ => {
                let c = self.color();
                self.line(format!("glColor4f {c}"));
            }
        }
    }
}

fn fmt(v: f64) -> String {
    let s = format!("{v}");
    if s == "-0" { "0".into() } else { s }
}

/// One trace of `mode` from `seed`.
pub fn trace(seed: u64, mode: Mode) -> String {
    let mut rng = Rng::new(seed ^ if mode == Mode::Edge { 0xED6E } else { 0 });
    let mut g = Gen {
        rng: &mut rng,
        mode,
        out: String::new(),
        pushed: [0; 3],
        matrix: 0,
        attrib: 0,
        client_attrib: 0,
        lists: Vec::new(),
        in_list: false,
        textures: 0,
    };
    g.clear();
    g.projection();
    let steps = g.rng.below(14) + 6;
    for _ in 0..steps {
        g.step(false);
    }
    // A last look at some state.
    for _ in 0..g.rng.below(3) + 1 {
        g.query();
    }
    g.out
}
