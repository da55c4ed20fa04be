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
        self.line(format!("glVertexPointer 3 GL_FLOAT 0 {pos}"));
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
            self.line(format!("glTexCoordPointer 2 GL_FLOAT 0 {t}"));
            self.line("glEnableClientState GL_TEXTURE_COORD_ARRAY");
        }
        let norm = self.rng.chance(30);
        if norm {
            let v = self.array(3 * n, -1.0, 1.0);
            self.line(format!("glNormalPointer GL_FLOAT 0 {v}"));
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

    /// One random step. `listed`: inside glNewList, so no list nesting and no stack
    /// pushes left open.
    fn step(&mut self, listed: bool) {
        let r = self.rng.below(100);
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
