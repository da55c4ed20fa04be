//! A small reader for the Khronos `gl.xml` registry: types, enums, commands and the features
//! and extensions that require them. The file is regular enough (one element per line, except
//! for a few `<type>` elements) that a line scanner suffices; no XML crate is needed.
//!
//! The reader keeps what the desktop compatibility profile sees: enum values for `api="gl"`
//! (or no api), `<feature api="gl">`, extensions whose `supported` list names `gl`, and only
//! the `<require>` blocks that apply to `api="gl"` with the compatibility profile. `<remove>`
//! blocks only ever name the core profile, so they are skipped.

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
    "GL_ARB_point_sprite",
    "GL_ARB_pixel_buffer_object",
    "GL_ARB_map_buffer_range",
    "GL_ARB_texture_swizzle",
    "GL_ARB_sampler_objects",
    "GL_ARB_texture_rectangle",
    "GL_ARB_texture_rg",
];

/// The core features softgl implements, in order.
pub const CORE_FEATURES: &[&str] = &[
    "GL_VERSION_1_0",
    "GL_VERSION_1_1",
    "GL_VERSION_1_2",
    "GL_VERSION_1_3",
    "GL_VERSION_1_4",
    "GL_VERSION_1_5",
];

/// One command's C signature, as the registry spells it.
pub struct Command {
    /// Return type text, e.g. `const GLubyte *`.
    pub ret: String,
    /// (type text, parameter name), e.g. (`const void *`, `pixels`).
    pub params: Vec<(String, String)>,
    /// The registry types (`<ptype>`) the signature uses.
    pub ptypes: Vec<String>,
    /// The command this one is another name of (`<alias name=…>`), e.g. glBindBufferARB → glBindBuffer.
    pub alias: Option<String>,
}

/// One `<type>` of the registry's `<types>` section.
pub struct TypeDef {
    pub name: String,
    /// The C text with tags stripped, `<apientry/>` spelled `APIENTRY`.
    pub text: String,
    pub requires: Option<String>,
}

/// A `<feature>` or `<extension>` with what it requires for api gl, compatibility profile.
pub struct Block {
    pub name: String,
    pub enums: Vec<String>,
    pub commands: Vec<String>,
    pub types: Vec<String>,
}

pub struct Registry {
    /// name -> value text, for `api="gl"` (or api-less) enums.
    pub enums: BTreeMap<String, String>,
    /// name -> C literal suffix (`u`, `ull`) for enums the registry tags with a type.
    pub enum_suffix: BTreeMap<String, String>,
    /// name -> the registry's `group` attribute (comma-separated groups), where it has one.
    pub enum_groups: BTreeMap<String, String>,
    pub commands: BTreeMap<String, Command>,
    /// In file order (dependencies come first).
    pub types: Vec<TypeDef>,
    /// Features then extensions, in file order.
    pub blocks: Vec<Block>,
    /// The same for OpenGL ES 1.x: `<feature api="gles1">` and the extensions whose
    /// `supported` list names `gles1`, with the `<require>` blocks that apply to it.
    pub es1_blocks: Vec<Block>,
}

fn attr<'a>(line: &'a str, key: &str) -> Option<&'a str> {
    let pat = format!(" {key}=\"");
    let start = line.find(&pat)? + pat.len();
    let end = line[start..].find('"')? + start;
    Some(&line[start..end])
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&")
}

/// Drops XML tags and collapses runs of spaces (not newlines).
fn strip_tags(s: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in s.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            ' ' if !in_tag && out.ends_with(' ') => {}
            _ if !in_tag => out.push(c),
            _ => {}
        }
    }
    unescape(out.trim())
}

/// The text between `<tag>` and `</tag>` in `s`, if present.
fn inner<'a>(s: &'a str, tag: &str) -> Option<&'a str> {
    let open = format!("<{tag}>");
    let close = format!("</{tag}>");
    let start = s.find(&open)? + open.len();
    let end = s[start..].find(&close)? + start;
    Some(&s[start..end])
}

/// Every `<ptype>` named in `s`.
fn ptypes(s: &str, out: &mut Vec<String>) {
    let mut rest = s;
    while let Some(i) = rest.find("<ptype>") {
        rest = &rest[i + 7..];
        if let Some(j) = rest.find("</ptype>") {
            out.push(rest[..j].to_string());
            rest = &rest[j..];
        }
    }
}

/// `const GLint*` -> `const GLint *`, `void**` -> `void **`: one style for every type.
fn space_pointers(ty: &str) -> String {
    let mut out = String::new();
    for c in ty.chars() {
        if c == '*' && out.ends_with(|p: char| p.is_alphanumeric() || p == '_') {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// Splits the text of `<proto>` or `<param>` into (C type text, name).
fn split_decl(body: &str) -> Result<(String, String), String> {
    let body = &body[body.find('>').ok_or("malformed element")? + 1..];
    let at = body
        .find("<name>")
        .ok_or_else(|| format!("no <name> in {body}"))?;
    let name = inner(body, "name").ok_or_else(|| format!("no </name> in {body}"))?;
    Ok((space_pointers(&strip_tags(&body[..at])), name.to_string()))
}

fn block_applies(api: Option<&str>, profile: Option<&str>) -> bool {
    api.is_none_or(|a| a == "gl") && profile.is_none_or(|p| p == "compatibility")
}

fn es1_block_applies(api: Option<&str>) -> bool {
    api.is_none_or(|a| a == "gles1")
}

impl Registry {
    pub fn parse(text: &str) -> Result<Registry, String> {
        let mut enums = BTreeMap::new();
        let mut enum_suffix = BTreeMap::new();
        let mut enum_groups = BTreeMap::new();
        let mut commands = BTreeMap::new();
        let mut types = Vec::new();
        let mut blocks: Vec<Block> = Vec::new();

        let mut section = "";
        let mut pending_type: Option<String> = None;
        let mut cur_cmd: Option<(String, Command)> = None;
        let mut cur_block: Option<Block> = None;
        // Inside a <require>/<remove> of the current block: does it apply to us?
        let mut req_applies = false;
        let mut es1_blocks: Vec<Block> = Vec::new();
        let mut cur_es1: Option<Block> = None;
        let mut es1_req_applies = false;

        for line in text.lines() {
            let t = line.trim();
            // Section changes.
            for s in ["types", "enums", "commands", "feature", "extensions"] {
                if t.starts_with(&format!("<{s}")) && !t.starts_with("<enum ") {
                    section = s;
                }
            }
            if t.starts_with("</types")
                || t.starts_with("</commands")
                || t.starts_with("</extensions")
            {
                section = "";
            }

            match section {
                "types" => {
                    if let Some(p) = pending_type.as_mut() {
                        p.push('\n');
                        p.push_str(line);
                    } else if t.starts_with("<type") && !t.starts_with("<types") {
                        if t.ends_with("/>") {
                            // A placeholder (glx.xml's X and GL types): a name, no text.
                            if let Some(name) = attr(t, "name") {
                                types.push(TypeDef {
                                    name: name.to_string(),
                                    text: String::new(),
                                    requires: attr(t, "requires").map(str::to_string),
                                });
                            }
                            continue;
                        }
                        pending_type = Some(t.to_string());
                    }
                    if pending_type
                        .as_deref()
                        .is_some_and(|p| p.contains("</type>"))
                    {
                        let p = pending_type.take().unwrap();
                        let open_end = p.find('>').ok_or("malformed <type>")?;
                        let open = &p[..open_end];
                        if attr(open, "api").is_some_and(|a| a != "gl") {
                            continue;
                        }
                        let body = &p[open_end + 1..p.rfind("</type>").unwrap()];
                        let name = attr(open, "name")
                            .map(str::to_string)
                            .or_else(|| inner(body, "name").map(str::to_string))
                            .ok_or_else(|| format!("unnamed type: {p}"))?;
                        let text = strip_tags(&body.replace("<apientry/>", "APIENTRY"));
                        types.push(TypeDef {
                            name,
                            text,
                            requires: attr(open, "requires").map(str::to_string),
                        });
                    }
                }
                "enums" if t.starts_with("<enum ") => {
                    let (Some(name), Some(value)) = (attr(t, "name"), attr(t, "value")) else {
                        continue;
                    };
                    let api = attr(t, "api");
                    if (api.is_none() || api == Some("gl")) && !enums.contains_key(name) {
                        enums.insert(name.to_string(), value.to_string());
                        if let Some(ty) = attr(t, "type") {
                            enum_suffix.insert(name.to_string(), ty.to_string());
                        }
                        if let Some(g) = attr(t, "group") {
                            enum_groups.insert(name.to_string(), g.to_string());
                        }
                    }
                }
                "commands" => {
                    if t.starts_with("<command") && !t.starts_with("<commands") {
                        cur_cmd = Some((
                            String::new(),
                            Command {
                                ret: String::new(),
                                params: Vec::new(),
                                ptypes: Vec::new(),
                                alias: None,
                            },
                        ));
                    } else if t.starts_with("<proto") {
                        let c = cur_cmd.as_mut().ok_or("<proto> outside <command>")?;
                        let (ret, name) = split_decl(t)?;
                        c.0 = name;
                        c.1.ret = ret;
                        ptypes(t, &mut c.1.ptypes);
                    } else if t.starts_with("<param") {
                        let c = cur_cmd.as_mut().ok_or("<param> outside <command>")?;
                        c.1.params.push(split_decl(t)?);
                        ptypes(t, &mut c.1.ptypes);
                    } else if t.starts_with("<alias ") {
                        let c = cur_cmd.as_mut().ok_or("<alias> outside <command>")?;
                        c.1.alias = attr(t, "name").map(str::to_string);
                    } else if t.starts_with("</command>") {
                        let (name, cmd) = cur_cmd.take().ok_or("unbalanced </command>")?;
                        if name.is_empty() {
                            return Err("command without a name".into());
                        }
                        commands.insert(name, cmd);
                    }
                }
                "feature" | "extensions" => {
                    if t.starts_with("<feature ") || t.starts_with("<extension ") {
                        let ok = if t.starts_with("<feature ") {
                            // glx.xml's features are api="glx".
                            matches!(attr(t, "api"), Some("gl" | "glx"))
                        } else {
                            attr(t, "supported")
                                .is_some_and(|s| s.split('|').any(|x| x == "gl" || x == "glx"))
                        };
                        let name = attr(t, "name").ok_or("unnamed feature")?.to_string();
                        let es1 = if t.starts_with("<feature ") {
                            attr(t, "api") == Some("gles1")
                        } else {
                            attr(t, "supported").is_some_and(|s| s.split('|').any(|x| x == "gles1"))
                        };
                        let block = Block {
                            name,
                            enums: Vec::new(),
                            commands: Vec::new(),
                            types: Vec::new(),
                        };
                        if es1 && !t.ends_with("/>") {
                            cur_es1 = Some(Block {
                                name: block.name.clone(),
                                enums: Vec::new(),
                                commands: Vec::new(),
                                types: Vec::new(),
                            });
                        }
                        if t.ends_with("/>") {
                            if ok {
                                blocks.push(block);
                            }
                        } else if ok {
                            cur_block = Some(block);
                        }
                    } else if t.starts_with("</feature") || t.starts_with("</extension>") {
                        if let Some(b) = cur_block.take() {
                            blocks.push(b);
                        }
                        if let Some(b) = cur_es1.take() {
                            es1_blocks.push(b);
                        }
                    } else if t.starts_with("<require") {
                        req_applies = block_applies(attr(t, "api"), attr(t, "profile"));
                        es1_req_applies = es1_block_applies(attr(t, "api"));
                    } else if t.starts_with("<remove")
                        || t.starts_with("</require")
                        || t.starts_with("</remove")
                    {
                        // Removals only ever name the core profile.
                        req_applies = false;
                        es1_req_applies = false;
                    } else {
                        if let Some(b) = cur_es1.as_mut().filter(|_| es1_req_applies)
                            && let Some(name) = attr(t, "name")
                            && t.starts_with("<command ")
                        {
                            b.commands.push(name.to_string());
                        }
                        if let Some(b) = cur_block.as_mut().filter(|_| req_applies) {
                            let name = attr(t, "name").map(str::to_string);
                            if let Some(name) = name {
                                if t.starts_with("<enum ") {
                                    b.enums.push(name);
                                } else if t.starts_with("<command ") {
                                    b.commands.push(name);
                                } else if t.starts_with("<type ") {
                                    b.types.push(name);
                                }
                            }
                        }
                    }
                }
                _ => {}
            }
        }
        if blocks.is_empty() || commands.is_empty() || enums.is_empty() {
            return Err("no features, commands or enums found: is this gl.xml?".into());
        }
        Ok(Registry {
            enums,
            enum_suffix,
            enum_groups,
            commands,
            types,
            blocks,
            es1_blocks,
        })
    }

    pub fn block(&self, name: &str) -> Option<&Block> {
        self.blocks.iter().find(|b| b.name == name)
    }

    /// The features GL_VERSION_1_0 … GL_VERSION_1_5, in order.
    pub fn core_features(&self) -> impl Iterator<Item = &Block> {
        self.blocks
            .iter()
            .filter(|b| CORE_FEATURES.contains(&b.name.as_str()))
    }

    /// An enum's value as a C literal (with the registry's `u`/`ull` suffix).
    pub fn c_value(&self, name: &str) -> Option<String> {
        let v = self.enums.get(name)?;
        Some(format!(
            "{v}{}",
            self.enum_suffix.get(name).map_or("", String::as_str)
        ))
    }

    /// Enum names softgl knows: core 1.0–1.5 and the listed extensions.
    pub fn softgl_enum_names(&self) -> BTreeSet<String> {
        let mut names = BTreeSet::new();
        for r in self.core_features() {
            names.extend(r.enums.iter().cloned());
        }
        for r in self
            .blocks
            .iter()
            .filter(|r| EXTENSIONS.contains(&r.name.as_str()))
        {
            names.extend(r.enums.iter().cloned());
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

    /// The generated list of GL 1.0–1.5 commands, committed beside the generator so the header
    /// test can check gl.h without the registry: one `# feature` line, then its command names.
    /// The GL 1.0–1.5 enums of one registry group (e.g. `GetPName`, `EnableCap`), as
    /// "name value" lines, for the query tests.
    pub fn core_enum_group_list(&self, group: &str) -> String {
        let mut out = format!(
            "# GL 1.0-1.5 enums of group {group}, generated by build.rs from gl.xml. Do not edit.\n"
        );
        let mut seen = BTreeSet::new();
        for b in self.core_features() {
            for e in &b.enums {
                let in_group = self
                    .enum_groups
                    .get(e)
                    .is_some_and(|g| g.split(',').any(|x| x == group));
                if in_group && seen.insert(e.clone()) {
                    out.push_str(&format!("{e} {}\n", self.enums[e]));
                }
            }
        }
        out
    }

    /// "extension: command command …" for each named extension (its commands for api gl),
    /// for the test that every claimed extension's entry points are exported.
    pub fn extension_command_list(&self, names: &[&str]) -> String {
        let mut out = String::from(
            "# The commands of each extension softgl names in GL_EXTENSIONS, generated by build.rs\n\
             # from gl.xml. Do not edit.\n",
        );
        for n in names {
            let cmds = self
                .block(n)
                .map(|b| b.commands.join(" "))
                .unwrap_or_default();
            out.push_str(&format!("{n}: {cmds}\n"));
        }
        out
    }

    /// The commands of OpenGL ES 1.x's `GL_VERSION_ES_CM_1_0` and of each ES extension
    /// in `names` (api gles1), one block a line, for the test that none is a stub.
    pub fn es1_command_list(&self, names: &[&str]) -> String {
        let mut out = String::from(
            "# The OpenGL ES 1.1 commands and those of each extension softgl names in an ES\n\
             # context's GL_EXTENSIONS (api gles1), generated by build.rs from gl.xml. Do not edit.\n",
        );
        for n in std::iter::once(&"GL_VERSION_ES_CM_1_0").chain(names) {
            let cmds = self
                .es1_blocks
                .iter()
                .find(|b| b.name == *n)
                .map(|b| b.commands.join(" "))
                .unwrap_or_default();
            out.push_str(&format!("{n}: {cmds}\n"));
        }
        out
    }

    pub fn core_command_list(&self) -> String {
        let mut out = String::from(
            "# GL 1.0-1.5 commands, generated by build.rs from gl.xml. Do not edit.\n",
        );
        for b in self.core_features() {
            out.push_str(&format!("# {}\n", b.name));
            for c in &b.commands {
                out.push_str(c);
                out.push('\n');
            }
        }
        out
    }
}
