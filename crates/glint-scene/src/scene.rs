//! Scenes: a TOML file of camera, lights as the lecture specifies them (one, or up to
//! [`MAX_LIGHTS`]), materials (optionally with diffuse and specular maps), objects and shading;
//! rendered with the shader variant that holds only the features the scene uses. The
//! light-times-material products, ModelView (composed in f64) and the normal matrix are
//! computed on the CPU. One file (about 1300 lines): the TOML format, its validation messages
//! and the uniforms the render derives from it change together.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use glint_lighting::camera::{look_at, perspective};
use glint_lighting::linalg::{v3, v4, M4, V3, V4};
use glint_lighting::{robust, Light, Material, Products};
use serde::Deserialize;

use glint_runtime::mesh::{self, MeshData};
use glint_runtime::{
    program, render, Draw, Error, Frame, Gpu, Mesh, Pipeline, Texels, Texture, TextureOptions,
};

/// The most lights a scene holds: the length of the scene variants' light arrays (the shader
/// crate's build defines `LIGHTS` as this; the generated setters' array types check it).
pub const MAX_LIGHTS: usize = 8;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    pub eye: [f64; 3],
    pub at: [f64; 3],
    #[serde(default = "default_up")]
    pub up: [f64; 3],
    /// Vertical field of view, degrees.
    #[serde(default = "default_fovy")]
    pub fovy: f64,
    #[serde(default = "default_near")]
    pub near: f64,
    #[serde(default = "default_far")]
    pub far: f64,
}

fn default_up() -> [f64; 3] {
    [0.0, 1.0, 0.0]
}
fn default_fovy() -> f64 {
    45.0
}
fn default_near() -> f64 {
    0.5
}
fn default_far() -> f64 {
    20.0
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpotSpec {
    /// World-space direction the light shines along.
    pub direction: [f64; 3],
    /// Half-angle of the cone, degrees.
    pub cutoff: f64,
    #[serde(default)]
    pub exponent: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightSpec {
    pub ambient: [f64; 4],
    pub diffuse: [f64; 4],
    pub specular: [f64; 4],
    /// World space, homogeneous: w = 1 a point light, w = 0 a directional light.
    pub position: [f64; 4],
    pub spot: Option<SpotSpec>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    pub ambient: [f64; 4],
    pub diffuse: [f64; 4],
    pub specular: [f64; 4],
    pub shininess: f64,
    /// An image whose colour multiplies `ambient` and `diffuse`, relative to the scene file.
    pub diffuse_map: Option<PathBuf>,
    /// Whether `diffuse_map` is sRGB-encoded (decoded to linear when sampled): yes by default,
    /// as photographs and painted maps are.
    #[serde(default = "yes")]
    pub diffuse_map_srgb: bool,
    /// An image whose values multiply `specular`, relative to the scene file.
    pub specular_map: Option<PathBuf>,
    /// Whether `specular_map` is sRGB-encoded: no by default (a mask is data).
    #[serde(default)]
    pub specular_map_srgb: bool,
}

fn yes() -> bool {
    true
}

impl MaterialSpec {
    fn textured(&self) -> bool {
        self.diffuse_map.is_some() || self.specular_map.is_some()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MeshKind {
    UvSphere,
    Icosphere,
    Torus,
    Cube,
    /// A flat polygon through `points`, its normal by Newell's method.
    Polygon,
    Obj,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    pub mesh: MeshKind,
    /// UV sphere: `[latitude, longitude]`; torus: `[rings, segments]`; icosphere: `[subdivisions]`.
    #[serde(default)]
    pub segments: Vec<u32>,
    /// For `mesh = "obj"`, relative to the scene file.
    pub path: Option<PathBuf>,
    /// For `mesh = "polygon"`: its vertices, counter-clockwise.
    #[serde(default)]
    pub points: Vec<[f32; 3]>,
    #[serde(default)]
    pub translate: [f64; 3],
    /// `[x, y, z, degrees]`: a rotation about an axis.
    pub rotate: Option<[f64; 4]>,
    #[serde(default = "default_scale")]
    pub scale: [f64; 3],
    pub material: String,
}

fn default_scale() -> [f64; 3] {
    [1.0, 1.0, 1.0]
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Frequency {
    /// Lighting per vertex (Gouraud), as the lecture's shader.
    #[default]
    Vertex,
    /// Lighting per fragment (Phong shading).
    Fragment,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Model {
    Phong,
    #[default]
    BlinnPhong,
}

/// Which shaders draw the scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Program {
    /// glint's scene shaders: the variant `frequency`, `model` and the light pick.
    #[default]
    Scene,
    /// The lecture's own per-vertex Blinn-Phong program, as the lecture writes it.
    Lecture,
    /// The per-vertex Blinn-Phong program written for the hard cases (`robust.vert`).
    Robust,
}

#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shading {
    #[serde(default)]
    pub frequency: Frequency,
    #[serde(default)]
    pub model: Model,
    #[serde(default)]
    pub program: Program,
    /// One normal per triangle (Newell's method) instead of the mesh's vertex normals.
    #[serde(default)]
    pub faceted: bool,
    /// The program's GLSL replaced by these files, a vertex and a fragment shader relative to
    /// the scene file (a copy of `shaders/glsl/scene.vert` and `scene.frag` to edit, say):
    /// compiled when the scene renders, with the macros of the variant the scene picks, and
    /// refused unless they keep its uniforms ([`Pipeline::reload`]).
    #[serde(default)]
    pub shaders: Vec<PathBuf>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    #[serde(default = "default_size")]
    pub width: u32,
    #[serde(default = "default_size")]
    pub height: u32,
    #[serde(default = "default_background")]
    pub background: [f64; 4],
}

fn default_size() -> u32 {
    256
}
fn default_background() -> [f64; 4] {
    [0.0, 0.0, 0.0, 1.0]
}

impl Default for Output {
    fn default() -> Self {
        Output {
            width: default_size(),
            height: default_size(),
            background: default_background(),
        }
    }
}

/// A scene file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    pub camera: Camera,
    /// `[light]`: a scene of one light may write it so; moved into `lights`.
    #[serde(default, rename = "light")]
    single_light: Option<LightSpec>,
    /// `[[lights]]`, one to [`MAX_LIGHTS`] (after reading, also the `[light]` table).
    #[serde(default)]
    pub lights: Vec<LightSpec>,
    pub materials: BTreeMap<String, MaterialSpec>,
    pub objects: Vec<ObjectSpec>,
    #[serde(default)]
    pub shading: Shading,
    #[serde(default)]
    pub output: Output,
    /// The file the scene came from (for OBJ paths and messages).
    #[serde(skip)]
    pub file: PathBuf,
}

/// A bad scene file: where and what.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    pub file: String,
    pub line: Option<usize>,
    pub column: Option<usize>,
    /// The key at fault (`materials.gold.shininess`), when known.
    pub key: Option<String>,
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
            if let Some(c) = self.column {
                write!(f, ":{c}")?;
            }
        }
        write!(f, ": error: ")?;
        if let Some(k) = &self.key {
            write!(f, "{k}: ")?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for SceneError {}

impl SceneError {
    /// An error about a whole file the scene reads (it cannot be read or decoded).
    fn in_file(file: &Path, message: String) -> Self {
        SceneError {
            file: file.display().to_string(),
            line: None,
            column: None,
            key: None,
            message,
        }
    }
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, col)
}

/// The line of `key` inside the table `table` (`[materials.gold]` or `[[objects]]` number
/// `index`), found in the text, for validation errors TOML's parser cannot place.
fn find_key(text: &str, table: &str, index: Option<usize>, key: &str) -> Option<usize> {
    let mut in_table = table.is_empty();
    let mut seen = 0;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.starts_with('[') {
            let name = t.trim_matches(|c| c == '[' || c == ']').trim();
            in_table = name == table
                && index.is_none_or(|k| {
                    seen += 1;
                    seen == k + 1
                });
            continue;
        }
        if in_table {
            if let Some((k, _)) = t.split_once('=') {
                if k.trim() == key {
                    return Some(i + 1);
                }
            }
        }
    }
    None
}

impl Scene {
    /// Reads and validates a scene file.
    ///
    /// # Errors
    /// A located [`SceneError`] for bad TOML, unknown keys, wrong types, non-finite numbers,
    /// a negative shininess, an unknown material, a missing OBJ file.
    pub fn from_file(path: &Path) -> Result<Scene, SceneError> {
        let text =
            std::fs::read_to_string(path).map_err(|e| SceneError::in_file(path, e.to_string()))?;
        Scene::from_str(&text, path)
    }

    /// # Errors
    /// As [`Scene::from_file`].
    pub fn from_str(text: &str, path: &Path) -> Result<Scene, SceneError> {
        let file = path.display().to_string();
        let mut scene: Scene = toml::from_str(text).map_err(|e| {
            let (line, column) = e.span().map(|s| line_col(text, s.start)).unzip();
            SceneError {
                file: file.clone(),
                line,
                column,
                key: None,
                message: e.message().trim().to_string(),
            }
        })?;
        scene.file = path.to_path_buf();
        let err = |table: &str, index: Option<usize>, key: &str, full: String, message: String| {
            SceneError {
                file: file.clone(),
                line: find_key(text, table, index, key),
                column: None,
                key: Some(full),
                message,
            }
        };
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        // What a path the scene names (relative to it) lacks, if it is no file.
        let missing = |scene: &Scene, p: &Path| {
            let full = scene.resolve(p);
            (!full.is_file()).then(|| format!("no such file: {}", full.display()))
        };
        for (k, v) in [
            ("eye", &scene.camera.eye[..]),
            ("at", &scene.camera.at[..]),
            ("up", &scene.camera.up[..]),
        ] {
            if !finite(v) {
                return Err(err(
                    "camera",
                    None,
                    k,
                    format!("camera.{k}"),
                    "must be finite numbers".into(),
                ));
            }
        }
        let c = &scene.camera;
        if !(c.fovy > 0.0 && c.fovy < 180.0) {
            return Err(err(
                "camera",
                None,
                "fovy",
                "camera.fovy".into(),
                format!("must be between 0 and 180 degrees, found {}", c.fovy),
            ));
        }
        if !(c.near > 0.0 && c.far > c.near) {
            return Err(err(
                "camera",
                None,
                "near",
                "camera.near".into(),
                "needs 0 < near < far".into(),
            ));
        }
        let single = scene.single_light.is_some();
        if let Some(l) = scene.single_light.take() {
            if !scene.lights.is_empty() {
                return Err(err(
                    "light",
                    None,
                    "position",
                    "light".into(),
                    "a scene gives either one [light] or [[lights]] tables, not both: write the [light] as one more [[lights]]".into(),
                ));
            }
            scene.lights.push(l);
        }
        if scene.lights.is_empty() {
            return Err(err(
                "",
                None,
                "lights",
                "lights".into(),
                "the scene has no light: add a [light] table (or [[lights]] tables)".into(),
            ));
        }
        if scene.lights.len() > MAX_LIGHTS {
            return Err(err(
                "lights",
                Some(MAX_LIGHTS),
                "position",
                format!("lights[{MAX_LIGHTS}]"),
                format!(
                    "the scene has {} lights; glint's scene shaders take at most {MAX_LIGHTS}",
                    scene.lights.len()
                ),
            ));
        }
        for (i, l) in scene.lights.iter().enumerate() {
            let (table, index, name) = if single {
                ("light", None, "light".to_string())
            } else {
                ("lights", Some(i), format!("lights[{i}]"))
            };
            for (k, v) in [
                ("ambient", &l.ambient[..]),
                ("diffuse", &l.diffuse[..]),
                ("specular", &l.specular[..]),
                ("position", &l.position[..]),
            ] {
                if !finite(v) {
                    return Err(err(
                        table,
                        index,
                        k,
                        format!("{name}.{k}"),
                        "must be finite numbers".into(),
                    ));
                }
            }
            if let Some(s) = &l.spot {
                if !(finite(&s.direction)
                    && s.cutoff.is_finite()
                    && s.cutoff > 0.0
                    && s.cutoff <= 90.0
                    && s.exponent >= 0.0)
                {
                    return Err(err(
                        table,
                        index,
                        "spot",
                        format!("{name}.spot"),
                        "needs a finite direction, 0 < cutoff <= 90 degrees and exponent >= 0"
                            .into(),
                    ));
                }
            }
        }
        for (name, m) in &scene.materials {
            let table = format!("materials.{name}");
            if !(m.shininess >= 0.0 && m.shininess.is_finite()) {
                return Err(err(
                    &table,
                    None,
                    "shininess",
                    format!("{table}.shininess"),
                    format!("must be finite and at least 0, found {}", m.shininess),
                ));
            }
            for (k, v) in [
                ("ambient", &m.ambient[..]),
                ("diffuse", &m.diffuse[..]),
                ("specular", &m.specular[..]),
            ] {
                if !finite(v) {
                    return Err(err(
                        &table,
                        None,
                        k,
                        format!("{table}.{k}"),
                        "must be finite numbers".into(),
                    ));
                }
            }
            for (k, map) in [
                ("diffuse_map", &m.diffuse_map),
                ("specular_map", &m.specular_map),
            ] {
                if let Some(why) = map.as_deref().and_then(|p| missing(&scene, p)) {
                    return Err(err(&table, None, k, format!("{table}.{k}"), why));
                }
            }
        }
        for (i, o) in scene.objects.iter().enumerate() {
            let key = |k: &str| format!("objects[{i}].{k}");
            if !scene.materials.contains_key(&o.material) {
                return Err(err(
                    "objects",
                    Some(i),
                    "material",
                    key("material"),
                    format!("no material named '{}'", o.material),
                ));
            }
            if !(finite(&o.translate) && finite(&o.scale) && o.rotate.is_none_or(|r| finite(&r))) {
                return Err(err(
                    "objects",
                    Some(i),
                    "translate",
                    key("transform"),
                    "must be finite numbers".into(),
                ));
            }
            if o.mesh == MeshKind::Icosphere && scene.materials[&o.material].textured() {
                return Err(err(
                    "objects",
                    Some(i),
                    "mesh",
                    key("mesh"),
                    format!("an icosphere has no texture coordinates, and the material '{}' has a map: use a uv-sphere", o.material),
                ));
            }
            if o.mesh == MeshKind::Polygon && mesh::polygon(&o.points).is_err() {
                return Err(err(
                    "objects",
                    Some(i),
                    "points",
                    key("points"),
                    "a polygon needs at least 3 points that are not all on one line".into(),
                ));
            }
            if o.mesh == MeshKind::Obj {
                let Some(p) = &o.path else {
                    return Err(err(
                        "objects",
                        Some(i),
                        "mesh",
                        key("path"),
                        "an obj mesh needs a path".into(),
                    ));
                };
                if let Some(why) = missing(&scene, p) {
                    return Err(err("objects", Some(i), "path", key("path"), why));
                }
            }
        }
        if scene.objects.is_empty() {
            return Err(err(
                "",
                None,
                "objects",
                "objects".into(),
                "the scene has no objects".into(),
            ));
        }
        if !scene.shading.shaders.is_empty() {
            let stages: Vec<_> = scene
                .shading
                .shaders
                .iter()
                .map(|p| glint_core::Stage::from_path(&p.to_string_lossy()))
                .collect();
            if stages
                != [
                    Some(glint_core::Stage::Vertex),
                    Some(glint_core::Stage::Fragment),
                ]
            {
                return Err(err(
                    "shading",
                    None,
                    "shaders",
                    "shading.shaders".into(),
                    "needs a vertex shader and a fragment shader, in that order (`.vert`, `.frag`)"
                        .into(),
                ));
            }
            if let Some(why) = scene
                .shading
                .shaders
                .iter()
                .find_map(|p| missing(&scene, p))
            {
                return Err(err(
                    "shading",
                    None,
                    "shaders",
                    "shading.shaders".into(),
                    why,
                ));
            }
        }
        let variant = scene.variant();
        if scene.shading.program != Program::Scene
            && (scene.shading.frequency != Frequency::Vertex
                || scene.shading.model != Model::BlinnPhong
                || variant.spot
                || variant.lights
                || variant.textured)
        {
            return Err(err(
                "shading",
                None,
                "program",
                "shading.program".into(),
                "the lecture and robust programs light per vertex with Blinn-Phong, one light and no spotlight or maps: set frequency = \"vertex\", model = \"blinn-phong\", and give one [light] without a spot and materials without maps".into(),
            ));
        }
        if variant.textured && scene.shading.frequency != Frequency::Fragment {
            return Err(err(
                "shading",
                None,
                "frequency",
                "shading.frequency".into(),
                "a material with a map is lit per fragment (the map is read where the fragment is): set frequency = \"fragment\"".into(),
            ));
        }
        Ok(scene)
    }

    fn resolve(&self, p: &Path) -> PathBuf {
        self.file.parent().map_or(p.to_path_buf(), |d| d.join(p))
    }

    /// Every file the scene names: the scene file, each OBJ mesh, each map and the shaders of
    /// `shading.shaders` (what they include is in [`Rendered::files`]).
    #[must_use]
    pub fn files(&self) -> Vec<PathBuf> {
        let mut out = vec![self.file.clone()];
        let maps = self
            .materials
            .values()
            .flat_map(|m| [m.diffuse_map.as_ref(), m.specular_map.as_ref()]);
        let named = self
            .objects
            .iter()
            .map(|o| o.path.as_ref())
            .chain(maps)
            .flatten()
            .chain(&self.shading.shaders);
        for p in named {
            let p = self.resolve(p);
            if !out.contains(&p) {
                out.push(p);
            }
        }
        out
    }

    /// The maps of the materials objects use, decoded: `images[0]` is one white texel (what a
    /// material without a map samples), and each textured material's `(diffuse, specular)`
    /// indices into `images`; each image with whether it is sRGB-encoded.
    ///
    /// # Errors
    /// A map that does not decode.
    pub fn maps(&self) -> Result<Maps, SceneError> {
        let mut maps = Maps {
            images: vec![(Texels::solid([255; 4]), false)],
            by_material: BTreeMap::new(),
        };
        let mut loaded: BTreeMap<(PathBuf, bool), usize> = BTreeMap::new();
        for name in self.objects.iter().map(|o| &o.material) {
            let m = &self.materials[name];
            if maps.by_material.contains_key(name) || !m.textured() {
                continue;
            }
            let mut index = |map: &Option<PathBuf>, srgb: bool| -> Result<usize, SceneError> {
                let Some(p) = map else { return Ok(0) };
                let p = self.resolve(p);
                if let Some(&i) = loaded.get(&(p.clone(), srgb)) {
                    return Ok(i);
                }
                let texels =
                    Texels::load(&p).map_err(|e| SceneError::in_file(&p, e.to_string()))?;
                maps.images.push((texels, srgb));
                loaded.insert((p, srgb), maps.images.len() - 1);
                Ok(maps.images.len() - 1)
            };
            let d = index(&m.diffuse_map, m.diffuse_map_srgb)?;
            let s = index(&m.specular_map, m.specular_map_srgb)?;
            maps.by_material.insert(name.clone(), (d, s));
        }
        Ok(maps)
    }

    /// The view matrix (world to eye), in f64.
    pub fn view(&self) -> M4<f64> {
        let c = &self.camera;
        look_at(arr3(c.eye), arr3(c.at), arr3(c.up))
    }

    pub fn projection(&self) -> M4<f64> {
        let c = &self.camera;
        perspective(
            c.fovy,
            self.output.width as f64 / self.output.height as f64,
            c.near,
            c.far,
        )
    }

    /// The lights in eye coordinates, as the shaders take them.
    pub fn eye_lights(&self) -> Vec<Light<f64>> {
        let view = self.view();
        self.lights
            .iter()
            .map(|l| {
                let spot = l.spot.as_ref().map(|s| glint_lighting::Spot {
                    direction: view.upper3() * arr3(s.direction),
                    cutoff: s.cutoff.to_radians(),
                    exponent: s.exponent,
                });
                Light {
                    ambient: arr4(l.ambient),
                    diffuse: arr4(l.diffuse),
                    specular: arr4(l.specular),
                    position: view * arr4(l.position),
                    spot,
                    attenuation: None,
                }
            })
            .collect()
    }

    pub fn material(&self, name: &str) -> Material<f64> {
        let m = &self.materials[name];
        Material {
            ambient: arr4(m.ambient),
            diffuse: arr4(m.diffuse),
            specular: arr4(m.specular),
            shininess: m.shininess,
        }
    }

    /// An object's model matrix: scale, then rotate, then translate.
    pub fn model(&self, o: &ObjectSpec) -> M4<f64> {
        let r = o.rotate.map_or(M4::identity(), |r| {
            M4::rotation(
                v3(r[0], r[1], r[2]).normalize_or(v3(0.0, 1.0, 0.0)),
                r[3].to_radians(),
            )
        });
        M4::translation(arr3(o.translate)) * r * M4::scale(arr3(o.scale))
    }

    /// The variant of the scene shader this scene needs.
    pub fn variant(&self) -> Variant {
        Variant {
            frequency: self.shading.frequency,
            model: self.shading.model,
            spot: self.lights.iter().any(|l| l.spot.is_some()),
            lights: self.lights.len() > 1,
            textured: self.objects.iter().any(|o| {
                self.materials
                    .get(&o.material)
                    .is_some_and(MaterialSpec::textured)
            }),
        }
    }

    /// An object's mesh.
    ///
    /// # Errors
    /// An OBJ file that does not load.
    pub fn mesh(&self, o: &ObjectSpec) -> Result<MeshData, SceneError> {
        let s = |i: usize, d: u32| o.segments.get(i).copied().unwrap_or(d);
        let data = match o.mesh {
            MeshKind::UvSphere => mesh::uv_sphere(s(0, 32), s(1, 48)),
            MeshKind::Icosphere => mesh::icosphere(s(0, 3)),
            MeshKind::Torus => mesh::torus(0.7, 0.3, s(0, 48), s(1, 24)),
            MeshKind::Cube => mesh::cube(),
            MeshKind::Polygon => mesh::polygon(&o.points).map_err(|message| SceneError {
                file: self.file.display().to_string(),
                line: None,
                column: None,
                key: Some("points".into()),
                message,
            })?,
            MeshKind::Obj => {
                let p = self.resolve(o.path.as_deref().unwrap_or(Path::new("")));
                let data =
                    mesh::load_obj(&p).map_err(|message| SceneError::in_file(&p, message))?;
                if data.uvs.is_empty() && self.variant().textured {
                    return Err(SceneError::in_file(
                        &p,
                        "the OBJ file has no texture coordinates (`vt` lines on every face), and the scene's materials have maps".into(),
                    ));
                }
                data
            }
        };
        Ok(if self.shading.faceted {
            mesh::faceted(&data)
        } else {
            data
        })
    }
}

fn arr3(a: [f64; 3]) -> V3<f64> {
    v3(a[0], a[1], a[2])
}

fn arr4(a: [f64; 4]) -> V4<f64> {
    v4(a[0], a[1], a[2], a[3])
}

/// The decoded maps of a scene's materials ([`Scene::maps`]).
#[derive(Clone, Debug)]
pub struct Maps {
    /// Each image and whether it is sRGB-encoded; the first is one white texel.
    pub images: Vec<(Texels, bool)>,
    /// A textured material's `(diffuse, specular)` indices into `images`; a material without
    /// maps is absent (it samples `images[0]` in a textured scene).
    pub by_material: BTreeMap<String, (usize, usize)>,
}

impl Maps {
    /// `(diffuse, specular)` of a material.
    #[must_use]
    pub fn of(&self, material: &str) -> (usize, usize) {
        self.by_material.get(material).copied().unwrap_or((0, 0))
    }
}

/// Which scene shader a scene gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    pub frequency: Frequency,
    pub model: Model,
    /// Some light has a cone.
    pub spot: bool,
    /// More than one light: the variant with light arrays.
    pub lights: bool,
    /// Some object's material has a map.
    pub textured: bool,
}

impl Variant {
    /// The shader crate's module name (`scene_vertex_blinn_spot`,
    /// `scene_fragment_phong_lights_textured`), as its build script names them.
    pub fn name(&self) -> String {
        format!(
            "scene_{}_{}{}{}{}",
            match self.frequency {
                Frequency::Vertex => "vertex",
                Frequency::Fragment => "fragment",
            },
            match self.model {
                Model::Phong => "phong",
                Model::BlinnPhong => "blinn",
            },
            if self.spot { "_spot" } else { "" },
            if self.lights { "_lights" } else { "" },
            if self.textured { "_textured" } else { "" },
        )
    }
}

/// What a render used and made.
#[derive(Debug)]
pub struct Rendered {
    pub frame: Frame,
    pub variant: String,
    /// The variant's uniform struct size, bytes.
    pub uniform_size: u64,
    pub adapter: String,
    /// Every file the render read: [`Scene::files`] and what the scene's shaders include.
    pub files: Vec<PathBuf>,
}

/// One light's uniforms for one object, in f32, computed in f64.
struct LightUniforms {
    position: glam::Vec4,
    /// Ambient, diffuse and specular light-times-material products.
    products: [glam::Vec4; 3],
    /// Direction, `1 - cos(cutoff)`, exponent; a light without a cone in a spot variant
    /// gets `(0, 0, -1)`, 4 (more than any `1 - cos`: every direction is inside) and 0.
    spot: (glam::Vec3, f32, f32),
}

/// What one object's uniforms need, in f32, computed in f64.
struct ObjectUniforms {
    model_view: glam::Mat4,
    projection: glam::Mat4,
    normal_matrix: glam::Mat3,
    lights: Vec<LightUniforms>,
    shininess: f32,
    /// The object's `(diffuse, specular)` maps, indices into the scene's [`Maps`].
    maps: (usize, usize),
}

fn m4(m: &M4<f64>) -> glam::Mat4 {
    glam::DMat4::from(*m).as_mat4()
}

fn f4(v: V4<f64>) -> glam::Vec4 {
    glam::DVec4::from(v).as_vec4()
}

/// One value per light slot of a light array, the slots past the scene's lights zero.
fn per_light<T: Copy + Default>(
    lights: &[LightUniforms],
    f: impl Fn(&LightUniforms) -> T,
) -> [T; MAX_LIGHTS] {
    std::array::from_fn(|i| lights.get(i).map_or_else(T::default, &f))
}

/// Fills a scene variant's generated uniform struct through its setters, by member name (so
/// the order of the block, which differs between variants, does not matter): the parts named
/// are the members that variant has.
macro_rules! uniforms {
    ($m:ident, $u:expr, [$($part:ident),*]) => {{
        let u: &ObjectUniforms = &$u;
        let mut out = shaders::$m::Uniforms::default();
        out.set_model_view(u.model_view);
        out.set_projection(u.projection);
        out.set_shininess(u.shininess);
        $(uniforms!(@$part out, u);)*
        out
    }};
    (@normal $out:ident, $u:ident) => {
        $out.set_normal_matrix($u.normal_matrix);
    };
    (@one $out:ident, $u:ident) => {{
        let l = &$u.lights[0];
        $out.set_light_position(l.position);
        $out.set_ambient_product(l.products[0]);
        $out.set_diffuse_product(l.products[1]);
        $out.set_specular_product(l.products[2]);
    }};
    (@one_spot $out:ident, $u:ident) => {{
        let (direction, one_minus_cos_cutoff, exponent) = $u.lights[0].spot;
        $out.set_spot_direction(direction);
        $out.set_spot_one_minus_cos_cutoff(one_minus_cos_cutoff);
        $out.set_spot_exponent(exponent);
    }};
    (@lights $out:ident, $u:ident) => {{
        let l = &$u.lights;
        $out.set_light_count(l.len() as i32);
        $out.set_light_position(per_light(l, |l| l.position));
        $out.set_ambient_product(per_light(l, |l| l.products[0]));
        $out.set_diffuse_product(per_light(l, |l| l.products[1]));
        $out.set_specular_product(per_light(l, |l| l.products[2]));
    }};
    (@lights_spot $out:ident, $u:ident) => {{
        let l = &$u.lights;
        $out.set_spot_direction(per_light(l, |l| l.spot.0));
        $out.set_spot_one_minus_cos_cutoff(per_light(l, |l| l.spot.1));
        $out.set_spot_exponent(per_light(l, |l| l.spot.2));
    }};
}

/// The vertices of a variant's generated `Vertex` type, with texture coordinates for the
/// textured variants.
macro_rules! vertices {
    ($m:ident, $data:expr, plain) => {
        $data
            .positions
            .iter()
            .zip(&$data.normals)
            .map(|(p, n)| shaders::$m::Vertex {
                v_position: *p,
                v_normal: *n,
            })
            .collect::<Vec<_>>()
    };
    ($m:ident, $data:expr, textured) => {
        $data
            .positions
            .iter()
            .zip(&$data.normals)
            .zip(&$data.uvs)
            .map(|((p, n), uv)| shaders::$m::Vertex {
                v_position: *p,
                v_normal: *n,
                v_tex_coord: *uv,
            })
            .collect::<Vec<_>>()
    };
}

/// Binds one object's uniforms, and its maps for a textured variant (in the program's binding
/// order, from the generated binding constants).
macro_rules! bind {
    ($m:ident, $pipeline:expr, $gpu:expr, $u:expr, $textures:expr, $uniforms:expr, plain) => {
        $pipeline.bind($gpu, &$uniforms)
    };
    ($m:ident, $pipeline:expr, $gpu:expr, $u:expr, $textures:expr, $uniforms:expr, textured) => {{
        let (d, s) = (&$textures[$u.maps.0], &$textures[$u.maps.1]);
        let maps = if shaders::$m::DIFFUSE_MAP_TEXTURE_BINDING
            < shaders::$m::SPECULAR_MAP_TEXTURE_BINDING
        {
            [d, s]
        } else {
            [s, d]
        };
        $pipeline.bind_with($gpu, &$uniforms, &maps)?
    }};
}

/// Builds the draws of a variant and renders them.
macro_rules! render_variant {
    ($gpu:expr, $scene:expr, $objects:expr, $textures:expr, $format:expr, $frames:expr, $m:ident, [$($part:ident),*], $vertex:ident) => {{
        let desc = program!(shaders::$m, Uniforms);
        #[allow(unused_mut)]
        let mut pipeline = Pipeline::new($gpu, &desc, $format)?;
        let mut read = Vec::new();
        if !$scene.shading.shaders.is_empty() {
            let files: Vec<PathBuf> =
                $scene.shading.shaders.iter().map(|p| $scene.resolve(p)).collect();
            let files: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
            read = pipeline
                .reload($gpu, &files, shaders::$m::Uniforms::LAYOUT)
                .map_err(|e| RenderError::Shader(e.to_string()))?;
        }
        let mut meshes = Vec::new();
        let mut bindings = Vec::new();
        for (data, u) in $objects {
            let vertices = vertices!($m, data, $vertex);
            meshes.push(Mesh::new($gpu, &vertices, &data.indices));
            let uniforms = uniforms!($m, u, [$($part),*]);
            bindings.push(bind!($m, pipeline, $gpu, u, $textures, uniforms, $vertex));
        }
        let draws: Vec<Draw<'_>> = meshes
            .iter()
            .zip(&bindings)
            .map(|(mesh, binding)| Draw { pipeline: &pipeline, mesh, binding })
            .collect();
        let o = &$scene.output;
        let times = if $frames > 0 {
            glint_runtime::time_frames($gpu, &draws, $format, o.width, o.height, $frames)?
        } else {
            (Vec::new(), glint_runtime::Clock::Wall)
        };
        (
            render($gpu, &draws, $format, o.width, o.height, o.background)?,
            stringify!($m),
            desc.uniform_size,
            times,
            read,
        )
    }};
}

/// Renders a scene into `format` (`Rgba8UnormSrgb` for pictures, `Rgba32Float` for checks).
///
/// # Errors
/// No adapter support for the format, a failed readback, an OBJ or a map that does not load.
pub fn render_scene(
    gpu: &Gpu,
    scene: &Scene,
    format: wgpu::TextureFormat,
) -> Result<Rendered, RenderError> {
    render_scene_timed(gpu, scene, format, 0).map(|(r, ..)| r)
}

/// Renders a scene as [`render_scene`] does, after timing `frames` frames of the same draws
/// with [`glint_runtime::time_frames`] (milliseconds each, draw only, after a warm-up frame, and the
/// clock that measured them).
///
/// # Errors
/// As [`render_scene`].
#[allow(clippy::too_many_lines)]
pub fn render_scene_timed(
    gpu: &Gpu,
    scene: &Scene,
    format: wgpu::TextureFormat,
    frames: usize,
) -> Result<(Rendered, Vec<f64>, glint_runtime::Clock), RenderError> {
    let view = scene.view();
    let proj = scene.projection();
    let lights = scene.eye_lights();
    let variant = scene.variant();
    let maps = scene.maps().map_err(RenderError::Scene)?;
    let textures: Vec<Texture> = if variant.textured {
        maps.images
            .iter()
            .map(|(texels, srgb)| {
                Texture::from_texels(
                    gpu,
                    texels,
                    TextureOptions {
                        srgb: *srgb,
                        nearest: false,
                    },
                )
            })
            .collect()
    } else {
        Vec::new()
    };
    let mut objects = Vec::new();
    for o in &scene.objects {
        let data = scene.mesh(o).map_err(RenderError::Scene)?;
        let mv = view * scene.model(o);
        let material = scene.material(&o.material);
        let nm = robust::normal_matrix(&mv);
        let lights = lights
            .iter()
            .map(|light| {
                let p = Products::of(light, &material);
                LightUniforms {
                    position: f4(light.position),
                    products: [f4(p.ambient), f4(p.diffuse), f4(p.specular)],
                    spot: light.spot.map_or((glam::Vec3::NEG_Z, 4.0, 0.0), |s| {
                        (
                            glam::DVec3::from(s.direction).as_vec3(),
                            s.one_minus_cos_cutoff() as f32,
                            s.exponent as f32,
                        )
                    }),
                }
            })
            .collect();
        objects.push((
            data,
            ObjectUniforms {
                model_view: m4(&mv),
                projection: m4(&proj),
                normal_matrix: glam::DMat3::from(nm).as_mat3(),
                lights,
                shininess: material.shininess as f32,
                maps: maps.of(&o.material),
            },
        ));
    }
    // Every arm names a generated module: the variants' uniform structs differ.
    macro_rules! draw {
        ($m:ident, [$($part:ident),*]) => {
            draw!($m, [$($part),*], plain)
        };
        ($m:ident, [$($part:ident),*], $vertex:ident) => {
            render_variant!(gpu, scene, &objects, textures, format, frames, $m, [$($part),*], $vertex)
        };
    }
    let v = variant;
    let (f, p) = (v.frequency == Frequency::Fragment, v.model == Model::Phong);
    let (frame, name, uniform_size, (times, clock), read) = match scene.shading.program {
        Program::Lecture => draw!(lecture, [one]),
        Program::Robust => draw!(robust, [normal, one]),
        Program::Scene => match (f, p, v.spot, v.lights, v.textured) {
            (false, false, false, false, _) => draw!(scene_vertex_blinn, [normal, one]),
            (false, false, true, false, _) => {
                draw!(scene_vertex_blinn_spot, [normal, one, one_spot])
            }
            (false, true, false, false, _) => draw!(scene_vertex_phong, [normal, one]),
            (false, true, true, false, _) => {
                draw!(scene_vertex_phong_spot, [normal, one, one_spot])
            }
            (false, false, false, true, _) => draw!(scene_vertex_blinn_lights, [normal, lights]),
            (false, false, true, true, _) => draw!(
                scene_vertex_blinn_spot_lights,
                [normal, lights, lights_spot]
            ),
            (false, true, false, true, _) => draw!(scene_vertex_phong_lights, [normal, lights]),
            (false, true, true, true, _) => draw!(
                scene_vertex_phong_spot_lights,
                [normal, lights, lights_spot]
            ),
            (true, false, false, false, false) => draw!(scene_fragment_blinn, [normal, one]),
            (true, false, true, false, false) => {
                draw!(scene_fragment_blinn_spot, [normal, one, one_spot])
            }
            (true, true, false, false, false) => draw!(scene_fragment_phong, [normal, one]),
            (true, true, true, false, false) => {
                draw!(scene_fragment_phong_spot, [normal, one, one_spot])
            }
            (true, false, false, true, false) => {
                draw!(scene_fragment_blinn_lights, [normal, lights])
            }
            (true, false, true, true, false) => draw!(
                scene_fragment_blinn_spot_lights,
                [normal, lights, lights_spot]
            ),
            (true, true, false, true, false) => {
                draw!(scene_fragment_phong_lights, [normal, lights])
            }
            (true, true, true, true, false) => draw!(
                scene_fragment_phong_spot_lights,
                [normal, lights, lights_spot]
            ),
            (true, false, false, false, true) => {
                draw!(scene_fragment_blinn_textured, [normal, one], textured)
            }
            (true, false, true, false, true) => draw!(
                scene_fragment_blinn_spot_textured,
                [normal, one, one_spot],
                textured
            ),
            (true, true, false, false, true) => {
                draw!(scene_fragment_phong_textured, [normal, one], textured)
            }
            (true, true, true, false, true) => draw!(
                scene_fragment_phong_spot_textured,
                [normal, one, one_spot],
                textured
            ),
            (true, false, false, true, true) => draw!(
                scene_fragment_blinn_lights_textured,
                [normal, lights],
                textured
            ),
            (true, false, true, true, true) => draw!(
                scene_fragment_blinn_spot_lights_textured,
                [normal, lights, lights_spot],
                textured
            ),
            (true, true, false, true, true) => draw!(
                scene_fragment_phong_lights_textured,
                [normal, lights],
                textured
            ),
            (true, true, true, true, true) => draw!(
                scene_fragment_phong_spot_lights_textured,
                [normal, lights, lights_spot],
                textured
            ),
        },
    };
    let mut files = scene.files();
    for f in read {
        if !files.contains(&f) {
            files.push(f);
        }
    }
    Ok((
        Rendered {
            frame,
            variant: name.to_string(),
            uniform_size,
            adapter: gpu.describe(),
            files,
        },
        times,
        clock,
    ))
}

/// A scene that could not be rendered.
#[derive(Debug)]
pub enum RenderError {
    Scene(SceneError),
    /// The scene's `shading.shaders` do not compile, or do not keep the variant's uniforms:
    /// glint's diagnostics.
    Shader(String),
    Gpu(Error),
}

impl From<Error> for RenderError {
    fn from(e: Error) -> Self {
        RenderError::Gpu(e)
    }
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::Scene(e) => e.fmt(f),
            RenderError::Shader(e) => f.write_str(e),
            RenderError::Gpu(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for RenderError {}

/// Writes an `Rgba8UnormSrgb` frame (or any frame, clamped to [0, 1]) as an 8-bit PNG.
///
/// # Errors
/// The file cannot be written.
pub fn save_png(frame: &Frame, path: &Path) -> Result<(), String> {
    let mut img = image::RgbaImage::new(frame.width, frame.height);
    for (i, p) in frame.pixels.iter().enumerate() {
        let (x, y) = (i as u32 % frame.width, i as u32 / frame.width);
        img.put_pixel(
            x,
            y,
            image::Rgba(p.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8)),
        );
    }
    img.save(path)
        .map_err(|e| format!("{}: {e}", path.display()))
}
