//! Checks the committed C headers in `include/`: that they are what the generators in
//! build_support/ write, that gl.h declares every GL 1.0–1.5 command with the registry's
//! signature, that C and C++ compilers accept them, and — where Mesa's headers are
//! installed — that every name Mesa's headers define has the same value and type here.
//!
//! The registry is read from `SOFTGL_GL_XML` or `../shared/khronos/gl.xml`; without it the
//! GL command list committed in `build_support/gl_commands.txt` stands in.

#[allow(dead_code)]
#[path = "../build_support/glheaders.rs"]
mod glheaders;
#[allow(dead_code)]
#[path = "../build_support/glu.rs"]
mod glu;
#[allow(dead_code)]
#[path = "../build_support/osmesa.rs"]
mod osmesa;
#[allow(dead_code)]
#[path = "../build_support/registry.rs"]
mod registry;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("cannot read {rel}: {e}"))
}

fn registry() -> Option<registry::Registry> {
    let xml = std::env::var_os("SOFTGL_GL_XML")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("../shared/khronos/gl.xml"));
    let text = std::fs::read_to_string(xml).ok()?;
    Some(registry::Registry::parse(&text).expect("gl.xml parses"))
}

/// The GL 1.0–1.5 command names: from the registry if present, else the committed list.
fn core_commands() -> Vec<String> {
    match registry() {
        Some(reg) => reg
            .core_features()
            .flat_map(|b| b.commands.iter().cloned())
            .collect(),
        None => read("build_support/gl_commands.txt")
            .lines()
            .filter(|l| !l.starts_with('#') && !l.is_empty())
            .map(str::to_string)
            .collect(),
    }
}

/// Every `GLAPI ret ENTRY name (params);` line of a header: name -> (ret, params).
fn prototypes(header: &str) -> BTreeMap<String, (String, String)> {
    let mut out = BTreeMap::new();
    for line in header.lines() {
        let Some(rest) = line.strip_prefix("GLAPI ") else {
            continue;
        };
        let open = rest
            .find(" (")
            .unwrap_or_else(|| panic!("odd prototype: {line}"));
        let head = &rest[..open];
        let name = head.rsplit([' ', '*']).next().unwrap();
        let ret = head[..head.len() - name.len()]
            .trim_end()
            .trim_end_matches("GLAPIENTRY")
            .trim_end_matches("APIENTRY")
            .trim()
            .to_string();
        let params = rest[open + 2..].trim_end_matches(");").to_string();
        out.insert(name.to_string(), (ret, params));
    }
    out
}

fn arg_count(params: &str) -> usize {
    if params.trim() == "void" {
        0
    } else {
        params.split(',').count()
    }
}

/// A scratch folder for this test's C files.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("headers")
        .join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn have(tool: &str) -> bool {
    Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Runs a compiler, panicking with its diagnostics if it fails.
fn compile(tool: &str, args: &[&str], file: &Path) {
    let out = Command::new(tool)
        .args(args)
        .arg(file)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {tool}: {e}"));
    assert!(
        out.status.success(),
        "{tool} {} {} failed:\n{}",
        args.join(" "),
        file.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

fn preprocess(args: &[&str], source: &str, dir: &Path, name: &str) -> String {
    let file = dir.join(name);
    std::fs::write(&file, source).unwrap();
    let out = Command::new("cc")
        .args(args)
        .arg(&file)
        .output()
        .expect("cc runs");
    assert!(
        out.status.success(),
        "cc {} failed:\n{}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

const INCLUDE_ALL: &str =
    "#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n";

fn mesa_headers_present() -> bool {
    ["gl.h", "glext.h", "glu.h", "osmesa.h"]
        .iter()
        .all(|h| Path::new("/usr/include/GL").join(h).exists())
}

#[test]
fn gl_h_declares_every_gl_1_0_to_1_5_command() {
    let commands = core_commands();
    assert_eq!(commands.len(), 452, "GL 1.0-1.5 has 452 commands");
    let gl_h = read("include/GL/gl.h");
    let protos = prototypes(&gl_h);
    let missing: Vec<&String> = commands
        .iter()
        .filter(|c| !protos.contains_key(*c))
        .collect();
    assert!(missing.is_empty(), "gl.h lacks {missing:?}");
    // The committed list is the registry's, when the registry is here to say so.
    if registry().is_some() {
        let listed: Vec<String> = read("build_support/gl_commands.txt")
            .lines()
            .filter(|l| !l.starts_with('#'))
            .map(str::to_string)
            .collect();
        assert_eq!(
            listed, commands,
            "build_support/gl_commands.txt is stale: rebuild with gl.xml"
        );
    }
    for f in registry::CORE_FEATURES {
        assert!(
            gl_h.contains(&format!("#define {f} 1\n")),
            "gl.h lacks the {f} macro"
        );
    }
    for c in [
        "glActiveTextureARB",
        "glClientActiveTextureARB",
        "glMultiTexCoord2fARB",
        "glColorTable",
    ] {
        assert!(protos.contains_key(c), "gl.h lacks {c}");
    }
}

#[test]
fn gl_h_prototypes_use_the_registry_signatures() {
    let Some(reg) = registry() else {
        eprintln!("gl.xml not found: signatures checked against Mesa only");
        return;
    };
    let protos = prototypes(&read("include/GL/gl.h"));
    let mut checked = 0;
    for b in reg.core_features() {
        for name in &b.commands {
            let cmd = &reg.commands[name];
            let want: Vec<String> = cmd
                .params
                .iter()
                .map(|(ty, n)| {
                    if ty.ends_with('*') {
                        format!("{ty}{n}")
                    } else {
                        format!("{ty} {n}")
                    }
                })
                .collect();
            let want = if want.is_empty() {
                "void".to_string()
            } else {
                want.join(", ")
            };
            let (ret, params) = &protos[name];
            assert_eq!(params, &want, "{name}'s parameters");
            assert_eq!(
                ret.replace(' ', ""),
                cmd.ret.replace(' ', ""),
                "{name}'s return type"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 452);
}

/// Panics naming the first line where the committed file differs from the generator's text.
fn assert_generated(rel: &str, generated: &str) {
    let committed = read(rel);
    if committed == generated {
        return;
    }
    let (a, b): (Vec<&str>, Vec<&str>) = (committed.lines().collect(), generated.lines().collect());
    let at = a
        .iter()
        .zip(&b)
        .position(|(x, y)| x != y)
        .unwrap_or(a.len().min(b.len()));
    panic!(
        "{rel} is not what build_support/ writes (rebuild, with gl.xml for GL files): line {}:\n  committed: {:?}\n  generated: {:?}",
        at + 1,
        a.get(at),
        b.get(at)
    );
}

#[test]
fn committed_headers_are_what_the_generators_write() {
    assert_generated("include/GL/glu.h", &glu::glu_h());
    assert_generated("include/GL/osmesa.h", &osmesa::osmesa_h());
    if let Some(reg) = registry() {
        let h = glheaders::generate(&reg).unwrap();
        assert_generated("include/GL/gl.h", &h.gl_h);
        assert_generated("include/GL/glext.h", &h.glext_h);
        assert_generated("src/gl/enums.rs", &reg.rust_enums());
        assert_generated("build_support/gl_commands.txt", &reg.core_command_list());
    }
}

#[test]
fn osmesa_and_glu_tables_are_complete() {
    assert_eq!(
        osmesa::FUNCTIONS.len(),
        13,
        "Mesa's osmesa.h has 13 functions"
    );
    let glu_names: BTreeSet<&str> = glu::FUNCTIONS.iter().map(|f| f.1).collect();
    assert_eq!(
        glu_names.len(),
        glu::FUNCTIONS.len(),
        "a GLU function is listed twice"
    );
    // Every glu* name the GLU 1.3 specification's index lists ("gluName, page"), except the
    // index's own misspelling and its "x" placeholders.
    // The specification sits beside the repository when it is checked out with its notes.
    if let Ok(text) = std::fs::read_to_string(root().join("../spec/glu1.3.txt")) {
        let words: Vec<&str> = text.split_whitespace().collect();
        let mut indexed = 0;
        for pair in words.windows(2) {
            let Some(name) = pair[0].strip_suffix(',') else {
                continue;
            };
            let typo = [
                "gluUnproject4",
                "gluBuildxDMipmaps",
                "gluBuildxDMipmapLevels",
            ]
            .contains(&name);
            let ident = name.chars().all(|c| c.is_ascii_alphanumeric());
            if ident
                && name.starts_with("glu")
                && pair[1].starts_with(|c: char| c.is_ascii_digit())
                && !typo
            {
                assert!(glu_names.contains(name), "glu.h lacks {name}");
                indexed += 1;
            }
        }
        assert!(indexed >= 50, "the specification's index was not found");
    }
    assert!(glu_names.len() >= 55);
}

/// A C file that calls every GL 1.0–1.5, GLU and OSMesa function with zero arguments (0 is a
/// valid integer, floating-point and null-pointer argument), so arity and declarations are
/// both checked.
fn call_everything() -> String {
    let gl = prototypes(&read("include/GL/gl.h"));
    let mut src = String::from(INCLUDE_ALL);
    src.push_str("\nvoid softgl_use_everything(void);\nvoid softgl_use_everything(void)\n{\n");
    let call = |src: &mut String, name: &str, params: &str| {
        let args = vec!["0"; arg_count(params)].join(", ");
        src.push_str(&format!("    {name}({args});\n"));
    };
    for c in core_commands() {
        call(&mut src, &c, &gl[&c].1);
    }
    for (_, name, params) in glu::FUNCTIONS.iter().chain(osmesa::FUNCTIONS) {
        call(&mut src, name, params);
    }
    // A few names programs use from each header.
    src.push_str("    glActiveTextureARB(GL_TEXTURE1_ARB);\n");
    src.push_str("    gluQuadricDrawStyle((GLUquadricObj *)0, GLU_FILL);\n");
    src.push_str("    (void)OSMesaCreateContextExt(OSMESA_BGRA, 24, 8, 0, (OSMesaContext)0);\n");
    src.push_str("    { PFNGLBINDBUFFERPROC p = 0; GLsizeiptr s = 0; GLintptr o = 0; (void)p; (void)s; (void)o; }\n");
    src.push_str("    { OSMESAproc p = OSMesaGetProcAddress(\"glBegin\"); _GLUfuncptr f = 0; (void)p; (void)f; }\n");
    src.push_str("}\n");
    src
}

#[test]
fn headers_compile_as_c_and_cpp_with_warnings_as_errors() {
    let dir = scratch("compile");
    let file = dir.join("use_everything.c");
    std::fs::write(&file, call_everything()).unwrap();
    let include = format!("-I{}", root().join("include").display());
    let base = [
        "-fsyntax-only",
        "-Wall",
        "-Wextra",
        "-Werror",
        include.as_str(),
    ];
    let with = |extra: &[&'static str]| -> Vec<&str> {
        base.iter().copied().chain(extra.iter().copied()).collect()
    };
    compile("cc", &with(&[]), &file);
    compile("cc", &with(&["-DGL_GLEXT_PROTOTYPES"]), &file);
    compile(
        "cc",
        &with(&["-std=c99", "-pedantic", "-DGL_GLEXT_PROTOTYPES"]),
        &file,
    );
    compile("cc", &with(&["-DGL_GLEXT_LEGACY"]), &file);
    // glext.h alone after a gl.h, as older programs include them.
    let legacy = dir.join("legacy.c");
    std::fs::write(
        &legacy,
        "#define GL_GLEXT_LEGACY\n#include <GL/gl.h>\n#define GL_GLEXT_PROTOTYPES\n#include <GL/glext.h>\n\
         void f(void);\nvoid f(void) { glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO); \
         glUseProgram(0); (void)glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0); }\n",
    )
    .unwrap();
    compile("cc", &with(&["-std=c89", "-pedantic"]), &legacy);
    if have("g++") {
        let cpp = ["-x", "c++"];
        compile("g++", &with(&cpp), &file);
        compile(
            "g++",
            &with(&[
                cpp[0],
                cpp[1],
                "-DGL_GLEXT_PROTOTYPES",
                "-std=c++98",
                "-pedantic",
            ]),
            &file,
        );
    } else {
        eprintln!("g++ not found: C++ not checked");
    }
}

/// `#define` names and bodies for GL_, GLU_ and OSMESA_ macros after the preprocessor.
fn macros(include_args: &[&str], dir: &Path, name: &str) -> BTreeMap<String, String> {
    let mut args = vec!["-dM", "-E"];
    args.extend_from_slice(include_args);
    let text = preprocess(&args, INCLUDE_ALL, dir, name);
    let mut out = BTreeMap::new();
    for line in text.lines() {
        let Some(rest) = line.strip_prefix("#define ") else {
            continue;
        };
        let (name, body) = rest.split_once(' ').unwrap_or((rest, ""));
        if ["GL_", "GLU_", "OSMESA_"]
            .iter()
            .any(|p| name.starts_with(p))
            && !name.contains('(')
        {
            out.insert(name.to_string(), body.trim().to_string());
        }
    }
    out
}

#[derive(Debug, PartialEq)]
enum Value {
    Int(i128),
    Float(f64),
    Text(String),
}

/// A macro body as a number, following names defined in the same set (`GL_RGBA` …).
fn value(body: &str, set: &BTreeMap<String, String>, depth: usize) -> Value {
    let b = body
        .trim()
        .trim_start_matches('(')
        .trim_end_matches(')')
        .trim();
    if let Some(next) = set.get(b).filter(|_| depth < 8) {
        return value(next, set, depth + 1);
    }
    let digits = b.trim_end_matches(['u', 'U', 'l', 'L']);
    let (neg, digits) = digits
        .strip_prefix('-')
        .map_or((false, digits), |d| (true, d));
    let int = if let Some(h) = digits
        .strip_prefix("0x")
        .or_else(|| digits.strip_prefix("0X"))
    {
        i128::from_str_radix(h, 16).ok()
    } else {
        digits.parse::<i128>().ok()
    };
    match (int, b.parse::<f64>()) {
        (Some(i), _) => Value::Int(if neg { -i } else { i }),
        (None, Ok(f)) => Value::Float(f),
        _ => Value::Text(b.split_whitespace().collect::<Vec<_>>().join(" ")),
    }
}

#[test]
fn every_mesa_name_has_the_same_value_here() {
    if !mesa_headers_present() {
        eprintln!("Mesa's headers are not installed in /usr/include/GL: nothing to compare");
        return;
    }
    let dir = scratch("values");
    let include = format!("-I{}", root().join("include").display());
    let ours = macros(&[include.as_str()], &dir, "ours.c");
    let mesa = macros(&[], &dir, "mesa.c");
    assert!(
        mesa.len() > 3000 && ours.len() > 3000,
        "too few macros: Mesa {}, softgl {}",
        mesa.len(),
        ours.len()
    );
    let mut compared = 0;
    let mut problems = Vec::new();
    for (name, body) in &mesa {
        // The registry snapshot's date; Mesa's is older by design.
        if name == "GL_GLEXT_VERSION" {
            continue;
        }
        match ours.get(name) {
            None => problems.push(format!(
                "{name} ({body}) is not defined by softgl's headers"
            )),
            Some(ours_body) => {
                let (a, b) = (value(body, &mesa, 0), value(ours_body, &ours, 0));
                if a != b {
                    problems.push(format!(
                        "{name}: Mesa {body} = {a:?}, softgl {ours_body} = {b:?}"
                    ));
                }
                compared += 1;
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} differences:\n{}",
        problems.len(),
        problems.join("\n")
    );
    // gl.h, glu.h and osmesa.h names are among them.
    for n in [
        "GL_TEXTURE_2D",
        "GL_TEXTURE0_ARB",
        "GLU_TESS_WINDING_ODD",
        "GLU_TESS_MAX_COORD",
        "OSMESA_RGBA",
        "OSMESA_Y_UP",
    ] {
        assert!(mesa.contains_key(n) && ours.contains_key(n), "{n} missing");
    }
    assert!(compared > 3000, "only {compared} names compared");
}

/// Declarations in preprocessed C: typedef name -> statement, and function name -> statement.
fn declarations(pre: &str) -> (BTreeMap<String, String>, BTreeMap<String, String>) {
    let text: String = pre
        .lines()
        .filter(|l| !l.starts_with('#'))
        .collect::<Vec<_>>()
        .join("\n");
    let text = text.replace("__attribute__((visibility(\"default\")))", "");
    let mut types = BTreeMap::new();
    let mut funcs = BTreeMap::new();
    // Brace-level statements only (skip `extern "C" {` wrappers, struct bodies are absent).
    for stmt in text.split([';', '{', '}']) {
        let s = stmt
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
            .replace("( ", "(");
        if s.is_empty() {
            continue;
        }
        let ident_end = |from: &str| {
            from.find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(from.len())
        };
        if s.starts_with("typedef ") {
            let name = if let Some(i) = s.find("(*") {
                let rest = s[i + 2..].trim_start();
                rest[..ident_end(rest)].to_string()
            } else {
                s.rsplit(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .next()
                    .unwrap()
                    .to_string()
            };
            types.insert(name, s);
        } else if let Some(open) = s.find('(') {
            let head = s[..open].trim_end();
            let name = head
                .rsplit(|c: char| !(c.is_alphanumeric() || c == '_'))
                .next()
                .unwrap();
            if !head.starts_with("extern \"C\"") && !name.is_empty() {
                funcs.insert(name.to_string(), s.clone());
            }
        }
    }
    (types, funcs)
}

fn is_api_name(n: &str) -> bool {
    ["gl", "GL", "PFN", "_GLU", "OSMesa", "OSMESA"]
        .iter()
        .any(|p| n.starts_with(p))
}

#[test]
fn every_mesa_type_and_prototype_is_the_same_here() {
    if !mesa_headers_present() {
        eprintln!("Mesa's headers are not installed in /usr/include/GL: nothing to compare");
        return;
    }
    let dir = scratch("signatures");
    let include = format!("-I{}", root().join("include").display());
    let protos = ["-E", "-P", "-DGL_GLEXT_PROTOTYPES"];
    let ours_pre = preprocess(
        &[&protos[..], &[include.as_str()]].concat(),
        INCLUDE_ALL,
        &dir,
        "ours.c",
    );
    let mesa_pre = preprocess(&protos, INCLUDE_ALL, &dir, "mesa.c");
    let (our_types, our_funcs) = declarations(&ours_pre);
    let (mesa_types, mesa_funcs) = declarations(&mesa_pre);

    // A C file with Mesa's headers, then softgl's typedefs under softgl_ names with an assertion
    // that each names the same type, then softgl's prototypes (a conflicting one is an error).
    let mut src = format!("#define GL_GLEXT_PROTOTYPES\n{INCLUDE_ALL}\n");
    let mut missing = Vec::new();
    let mut types = 0;
    for (name, stmt) in mesa_types.iter().filter(|(n, _)| is_api_name(n)) {
        let Some(ours) = our_types.get(name) else {
            missing.push(format!("type {name} ({stmt})"));
            continue;
        };
        let at = ours.rfind(name.as_str()).unwrap();
        let renamed = format!("{}softgl_{}", &ours[..at], &ours[at..]);
        src.push_str(&format!("{renamed};\n"));
        src.push_str(&format!(
            "_Static_assert(_Generic((softgl_{name} *)0, {name} *: 1, default: 0), \"{name} differs from Mesa's\");\n"
        ));
        types += 1;
    }
    let mut funcs = 0;
    for (name, stmt) in mesa_funcs.iter().filter(|(n, _)| is_api_name(n)) {
        match our_funcs.get(name) {
            None => missing.push(format!("function {name} ({stmt})")),
            Some(ours) => {
                src.push_str(&format!("{ours};\n"));
                funcs += 1;
            }
        }
    }
    assert!(
        missing.is_empty(),
        "softgl's headers lack:\n{}",
        missing.join("\n")
    );
    assert!(
        types > 2000 && funcs > 2500,
        "too little compared: {types} types, {funcs} functions"
    );
    let file = dir.join("same_as_mesa.c");
    std::fs::write(&file, src).unwrap();
    // No -Wall: Mesa spells a few matrix parameters as arrays (`m[16]`), the registry as pointers,
    // which -Warray-parameter reports although the types are the same.
    compile("cc", &["-std=c11", "-fsyntax-only"], &file);
}

#[test]
fn mixing_with_mesa_headers_defines_nothing_twice() {
    if !mesa_headers_present() {
        eprintln!("Mesa's headers are not installed in /usr/include/GL: nothing to mix");
        return;
    }
    let dir = scratch("mixing");
    let include = format!("-I{}", root().join("include").display());
    let body = "void f(void);\nvoid f(void) { glBegin(GL_QUADS); glEnd(); glBindBuffer(GL_ARRAY_BUFFER, 0); \
                gluOrtho2D(0, 1, 0, 1); (void)OSMesaGetCurrentContext(); }\n";
    // Mesa's gl.h first: it pulls in our glext.h (first on the path), then ours are skipped.
    let mesa_first = dir.join("mesa_first.c");
    std::fs::write(
        &mesa_first,
        format!("#define GL_GLEXT_PROTOTYPES\n#include \"/usr/include/GL/gl.h\"\n#include \"/usr/include/GL/glu.h\"\n{INCLUDE_ALL}{body}"),
    )
    .unwrap();
    compile(
        "cc",
        &["-fsyntax-only", "-Wall", "-Werror", include.as_str()],
        &mesa_first,
    );
    // Ours first: Mesa's gl.h, glext.h, glu.h and osmesa.h then see their guards set.
    let ours_first = dir.join("ours_first.c");
    std::fs::write(
        &ours_first,
        format!(
            "#define GL_GLEXT_PROTOTYPES\n{INCLUDE_ALL}#include \"/usr/include/GL/gl.h\"\n#include \"/usr/include/GL/glext.h\"\n\
             #include \"/usr/include/GL/glu.h\"\n#include \"/usr/include/GL/osmesa.h\"\n{body}"
        ),
    )
    .unwrap();
    compile(
        "cc",
        &["-fsyntax-only", "-Wall", "-Werror", include.as_str()],
        &ours_first,
    );
}

#[test]
fn osmesa_export_check_reports_differences() {
    // What cbindgen writes for a front end that matches the table.
    let good = "\
#define OSMESA_BGRA 1
#define OSMESA_RGBA GL_RGBA
#define OSMESA_Y_UP 17
typedef struct OSMesaContextImpl OSMesaContextImpl;
typedef OSMesaContextImpl *OSMesaContext;
typedef void (*OSMESAproc)(void);
/* Creates a context. */
OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext sharelist);
OSMesaContext OSMesaCreateContextExt(GLenum format,
                                     GLint depth_bits,
                                     GLint stencil_bits,
                                     GLint accum_bits,
                                     OSMesaContext sharelist);
OSMesaContext OSMesaCreateContextAttribs(const int *attrib_list, OSMesaContext sharelist);
void OSMesaDestroyContext(OSMesaContext ctx);
GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum ty, GLsizei width, GLsizei height);
OSMesaContext OSMesaGetCurrentContext(void);
void OSMesaPixelStore(GLint pname, GLint value);
void OSMesaGetIntegerv(GLint pname, GLint *value);
GLboolean OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *bytes_per_value, void **buffer);
GLboolean OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *format, void **buffer);
void (*OSMesaGetProcAddress(const char *func_name))(void);
void OSMesaColorClamp(GLboolean enable);
void OSMesaPostprocess(OSMesaContext osmesa, const char *filter, unsigned int enable_value);
";
    assert_eq!(osmesa::check_exports(good), Vec::<String>::new());

    let bad = good
        .replace("#define OSMESA_BGRA 1", "#define OSMESA_BGRA 2")
        .replace(
            "void OSMesaPixelStore(GLint pname, GLint value);",
            "void OSMesaPixelStore(GLenum pname, GLint value);",
        )
        .replace(
            "void OSMesaColorClamp(GLboolean enable);\n",
            "void OSMesaFlush(void);\n",
        )
        .replace("GLboolean OSMesaMakeCurrent", "void OSMesaMakeCurrent");
    let problems = osmesa::check_exports(&bad);
    // Constants, then the table's functions in order, then functions the table lacks.
    let expect = [
        "OSMESA_BGRA",
        "OSMesaMakeCurrent",
        "OSMesaPixelStore",
        "OSMesaColorClamp",
        "OSMesaFlush",
    ];
    assert_eq!(problems.len(), expect.len(), "{problems:#?}");
    for (p, e) in problems.iter().zip(expect) {
        assert!(p.starts_with(e), "expected a report about {e}, got {p}");
    }
}

/// The shared library cargo built beside this test (target/<profile>/libsoftgl.so).
fn built_library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let lib = exe.parent().unwrap().parent().unwrap().join("libsoftgl.so");
    assert!(lib.exists(), "{} was not built", lib.display());
    lib
}

fn run_install(args: &[&str]) -> std::process::Output {
    Command::new("sh")
        .arg(root().join("scripts/install.sh"))
        .args(args)
        .env_remove("DESTDIR")
        .output()
        .expect("sh runs")
}

fn file_id(path: &Path) -> (u64, u64) {
    use std::os::unix::fs::MetadataExt;
    let m = std::fs::metadata(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (m.dev(), m.ino())
}

const LIB_NAMES: &[&str] = &[
    "libsoftgl.so",
    "libOSMesa.so.8",
    "libOSMesa.so",
    "libGL.so.1",
    "libGL.so",
    "libGLU.so.1",
    "libGLU.so",
    "libEGL.so.1",
    "libEGL.so",
    "libOpenGL.so.0",
    "libOpenGL.so",
    "libGLESv1_CM.so.1",
    "libGLESv1_CM.so",
    "libGLX_softgl.so.0",
    "libEGL_softgl.so.0",
];

#[test]
fn install_script_puts_every_name_on_one_file_with_headers_and_pkgconfig() {
    let lib = built_library();
    let prefix = scratch("install").join("prefix");
    let _ = std::fs::remove_dir_all(&prefix);
    let prefix_s = prefix.to_str().unwrap();
    let out = run_install(&["--lib", lib.to_str().unwrap(), prefix_s]);
    assert!(
        out.status.success(),
        "install.sh failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let libdir = prefix.join("lib");
    let real = libdir.join("libsoftgl.so.1");
    assert!(
        !std::fs::symlink_metadata(&real)
            .unwrap()
            .file_type()
            .is_symlink(),
        "libsoftgl.so.1 must be the file"
    );
    assert_eq!(std::fs::read(&real).unwrap(), std::fs::read(&lib).unwrap());
    for name in LIB_NAMES {
        let link = libdir.join(name);
        assert_eq!(
            std::fs::read_link(&link).unwrap(),
            Path::new("libsoftgl.so.1"),
            "{name}"
        );
        assert_eq!(file_id(&link), file_id(&real), "{name} is another file");
    }
    for h in ["gl.h", "glext.h", "glu.h", "osmesa.h"] {
        assert_eq!(
            std::fs::read_to_string(prefix.join("include/GL").join(h)).unwrap(),
            read(&format!("include/GL/{h}")),
            "installed {h}"
        );
    }
    // The EGL vendor file names the vendor library by its absolute installed path.
    let json =
        std::fs::read_to_string(prefix.join("share/glvnd/egl_vendor.d/50_softgl.json")).unwrap();
    assert_eq!(
        json,
        softgl::tools::lecture::egl_vendor_json(&libdir.join("libEGL_softgl.so.0")),
        "50_softgl.json"
    );
    for (pc, lib_flag) in [("osmesa", "-lOSMesa"), ("gl", "-lGL"), ("glu", "-lGLU")] {
        let text = std::fs::read_to_string(libdir.join(format!("pkgconfig/{pc}.pc"))).unwrap();
        assert!(
            text.contains(&format!("prefix={prefix_s}\n")),
            "{pc}.pc prefix"
        );
        assert!(
            text.contains(&format!("Libs: -L${{libdir}} {lib_flag}\n")),
            "{pc}.pc Libs"
        );
        assert!(!text.contains('@'), "{pc}.pc has an unsubstituted @VAR@");
    }
    if have("pkg-config") {
        let pkg = |args: &[&str]| {
            let o = Command::new("pkg-config")
                .args(args)
                .env("PKG_CONFIG_PATH", libdir.join("pkgconfig"))
                .env("PKG_CONFIG_LIBDIR", libdir.join("pkgconfig"))
                .output()
                .unwrap();
            assert!(
                o.status.success(),
                "pkg-config {args:?}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            String::from_utf8(o.stdout)
                .unwrap()
                .split_whitespace()
                .map(str::to_string)
                .collect::<Vec<_>>()
        };
        let glu = pkg(&["--libs", "glu"]);
        assert!(
            glu.contains(&"-lGLU".to_string()) && glu.contains(&"-lGL".to_string()),
            "glu requires gl: {glu:?}"
        );
        assert_eq!(
            pkg(&["--cflags", "osmesa"]),
            vec![format!("-I{prefix_s}/include")]
        );
        // Linking by any of the names records the one soname.
        if have("readelf") {
            let dir = scratch("install");
            let main = dir.join("main.c");
            std::fs::write(&main, "int main(void) { return 0; }\n").unwrap();
            let exe = dir.join("main");
            let mut args = vec![
                "-o".to_string(),
                exe.to_str().unwrap().to_string(),
                "-Wl,--no-as-needed".to_string(),
            ];
            args.extend(pkg(&["--libs", "osmesa", "gl", "glu"]));
            let refs: Vec<&str> = args.iter().map(String::as_str).collect();
            compile("cc", &refs, &main);
            let dynamic = Command::new("readelf")
                .arg("-d")
                .arg(&exe)
                .output()
                .unwrap();
            let needed: Vec<String> = String::from_utf8_lossy(&dynamic.stdout)
                .lines()
                .filter(|l| l.contains("(NEEDED)") && l.contains("softgl"))
                .map(str::to_string)
                .collect();
            assert_eq!(needed.len(), 1, "{needed:?}");
            assert!(needed[0].contains("[libsoftgl.so.1]"), "{needed:?}");
        }
    }

    // Installing again is fine; a foreign library under one of the names is not replaced.
    let again = run_install(&["--lib", lib.to_str().unwrap(), prefix_s]);
    assert!(
        again.status.success(),
        "reinstall failed:\n{}",
        String::from_utf8_lossy(&again.stderr)
    );
    std::fs::remove_file(libdir.join("libGL.so.1")).unwrap();
    std::fs::write(libdir.join("libGL.so.1"), "someone else's").unwrap();
    let refused = run_install(&["--lib", lib.to_str().unwrap(), prefix_s]);
    assert!(
        !refused.status.success(),
        "install.sh replaced a foreign libGL.so.1"
    );
    assert_eq!(
        std::fs::read_to_string(libdir.join("libGL.so.1")).unwrap(),
        "someone else's"
    );
    let forced = run_install(&["--force", "--lib", lib.to_str().unwrap(), prefix_s]);
    assert!(forced.status.success());
    assert_eq!(file_id(&libdir.join("libGL.so.1")), file_id(&real));
}

#[test]
fn names_only_makes_every_mesa_name_reach_the_library() {
    let lib = built_library();
    let dir = scratch("names").join("lib");
    let _ = std::fs::remove_dir_all(&dir);
    let out = run_install(&["--names-only", dir.to_str().unwrap(), lib.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "install.sh --names-only failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in LIB_NAMES.iter().chain(&["libsoftgl.so.1"]) {
        assert_eq!(file_id(&dir.join(name)), file_id(&lib), "{name}");
    }
    let missing = run_install(&[
        "--names-only",
        dir.to_str().unwrap(),
        "/nonexistent/libsoftgl.so",
    ]);
    assert!(
        !missing.status.success(),
        "--names-only accepted a missing library"
    );
}

/// `--vendor-only DIR` makes a folder of softgl's glvnd vendor names and its EGL vendor
/// file (naming DIR's libEGL_softgl.so.0 by its absolute path), and none of the names
/// that would shadow the system's libglvnd dispatchers.
#[test]
fn vendor_only_makes_a_glvnd_vendor_folder() {
    let lib = built_library();
    let dir = scratch("vendor").join("lib");
    let _ = std::fs::remove_dir_all(&dir);
    let out = run_install(&[
        "--vendor-only",
        dir.to_str().unwrap(),
        lib.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "install.sh --vendor-only failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut held: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    held.sort();
    assert_eq!(
        held,
        ["50_softgl.json", "libEGL_softgl.so.0", "libGLX_softgl.so.0"]
    );
    for name in softgl::tools::lecture::VENDOR_NAMES {
        assert_eq!(file_id(&dir.join(name)), file_id(&lib), "{name}");
    }
    let abs = dir.canonicalize().unwrap().join("libEGL_softgl.so.0");
    assert_eq!(
        std::fs::read_to_string(dir.join("50_softgl.json")).unwrap(),
        softgl::tools::lecture::egl_vendor_json(&abs)
    );
}

#[test]
fn the_library_carries_the_one_soname() {
    if !have("readelf") {
        eprintln!("readelf not found: soname not checked");
        return;
    }
    let out = Command::new("readelf")
        .arg("-d")
        .arg(built_library())
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("Library soname: [libsoftgl.so.1]"), "{text}");
}
