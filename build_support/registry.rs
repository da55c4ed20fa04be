//! A small reader for the Khronos `gl.xml` registry: enums, commands and the features and
//! extensions that require them. The file is regular enough that a line scanner suffices.

use std::collections::{BTreeMap, BTreeSet};

/// Extensions whose enums softgl's sources use (beyond core GL 1.0–1.5).
pub const EXTENSIONS: &[&str] = &[
    "GL_ARB_multitexture",
    "GL_ARB_texture_env_combine",
    "GL_ARB_texture_border_clamp",
    "GL_EXT_bgra",
    "GL_EXT_texture_lod_bias",
    "GL_ARB_framebuffer_object",
    "GL_EXT_framebuffer_object",
    "GL_EXT_packed_depth_stencil",
];

pub struct Registry {
    /// name -> value text, for `api="gl"` (or api-less) enums.
    pub enums: BTreeMap<String, String>,
    /// name -> (return type text, [(param type text, param name)])
    pub commands: BTreeMap<String, (String, Vec<(String, String)>)>,
    /// feature or extension name -> (required enums, required commands), in file order.
    pub requires: Vec<(String, Vec<String>, Vec<String>)>,
}

fn attr<'a>(line: &'a str, key: &str) -> Option<&'a str> {
    let pat = format!(" {key}=\"");
    let start = line.find(&pat)? + pat.len();
    let end = line[start..].find('"')? + start;
    Some(&line[start..end])
}

fn strip_tags(s: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in s.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            _ if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.trim().to_string()
}

impl Registry {
    pub fn parse(text: &str) -> Registry {
        let mut enums = BTreeMap::new();
        let mut commands = BTreeMap::new();
        let mut requires: Vec<(String, Vec<String>, Vec<String>)> = Vec::new();
        let mut in_commands = false;
        let mut cur_cmd: Option<(String, String, Vec<(String, String)>)> = None;
        let mut cur_req: Option<(String, Vec<String>, Vec<String>)> = None;
        let mut in_remove = false;
        for line in text.lines() {
            let t = line.trim();
            if t.starts_with("<commands") {
                in_commands = true;
            } else if t.starts_with("</commands") {
                in_commands = false;
            }
            if in_commands {
                if t.starts_with("<command") && !t.starts_with("<commands") {
                    cur_cmd = Some((String::new(), String::new(), Vec::new()));
                } else if let Some(proto) = t.strip_prefix("<proto") {
                    if let Some(c) = cur_cmd.as_mut() {
                        let name_start = proto.find("<name>").unwrap() + 6;
                        let name_end = proto.find("</name>").unwrap();
                        c.0 = proto[name_start..name_end].to_string();
                        let ret = &proto[proto.find('>').unwrap() + 1..proto.find("<name>").unwrap()];
                        c.1 = strip_tags(ret);
                    }
                } else if t.starts_with("<param") {
                    if let Some(c) = cur_cmd.as_mut() {
                        let body = &t[t.find('>').unwrap() + 1..];
                        let name_start = body.find("<name>").unwrap() + 6;
                        let name_end = body.find("</name>").unwrap();
                        let ty = strip_tags(&body[..body.find("<name>").unwrap()]);
                        c.2.push((ty, body[name_start..name_end].to_string()));
                    }
                } else if t.starts_with("</command>") {
                    if let Some((n, r, p)) = cur_cmd.take() {
                        commands.insert(n, (r, p));
                    }
                }
                continue;
            }
            if t.starts_with("<enum ") && attr(t, "value").is_some() {
                let api = attr(t, "api");
                if api.is_none() || api == Some("gl") {
                    let name = attr(t, "name").unwrap().to_string();
                    enums.entry(name).or_insert_with(|| attr(t, "value").unwrap().to_string());
                }
            } else if t.starts_with("<feature ") || t.starts_with("<extension ") {
                let api_ok = attr(t, "api").map_or(true, |a| a == "gl")
                    && attr(t, "supported").map_or(true, |s| s.split('|').any(|x| x == "gl"));
                if api_ok && !t.ends_with("/>") {
                    cur_req = Some((attr(t, "name").unwrap().to_string(), Vec::new(), Vec::new()));
                }
            } else if t.starts_with("</feature") || t.starts_with("</extension") {
                if let Some(r) = cur_req.take() {
                    requires.push(r);
                }
            } else if t.starts_with("<remove") {
                in_remove = true;
            } else if t.starts_with("</remove") {
                in_remove = false;
            } else if let Some(r) = cur_req.as_mut() {
                if in_remove {
                    continue;
                }
                // A <require api="gles2"> block does not apply to desktop GL.
                if t.starts_with("<require") {
                    continue;
                }
                if t.starts_with("<enum ") {
                    r.1.push(attr(t, "name").unwrap().to_string());
                } else if t.starts_with("<command ") {
                    r.2.push(attr(t, "name").unwrap().to_string());
                }
            }
        }
        Registry { enums, commands, requires }
    }

    /// The features GL_VERSION_1_0 … GL_VERSION_1_5, in order.
    pub fn core_features(&self) -> impl Iterator<Item = &(String, Vec<String>, Vec<String>)> {
        self.requires.iter().filter(|r| {
            matches!(
                r.0.as_str(),
                "GL_VERSION_1_0" | "GL_VERSION_1_1" | "GL_VERSION_1_2" | "GL_VERSION_1_3" | "GL_VERSION_1_4" | "GL_VERSION_1_5"
            )
        })
    }

    /// Enum names softgl knows: core 1.0–1.5 and the listed extensions.
    pub fn softgl_enum_names(&self) -> BTreeSet<String> {
        let mut names = BTreeSet::new();
        for r in self.core_features() {
            names.extend(r.1.iter().cloned());
        }
        for r in self.requires.iter().filter(|r| EXTENSIONS.contains(&r.0.as_str())) {
            names.extend(r.1.iter().cloned());
        }
        names
    }

    pub fn rust_enums(&self) -> String {
        let mut out = String::from(
            "// Generated by build.rs from the Khronos gl.xml registry (Apache-2.0). Do not edit.\n\
             #![allow(dead_code)]\n\nuse super::types::GLenum;\n\n",
        );
        for name in self.softgl_enum_names() {
            if let Some(v) = self.enums.get(&name) {
                let v = v.trim_end_matches("ull").trim_end_matches('u');
                if v.starts_with('-') || v.len() > 10 {
                    continue;
                }
                out.push_str(&format!("pub const {name}: GLenum = {v};\n"));
            }
        }
        out
    }
}
