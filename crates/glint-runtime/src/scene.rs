//! Scenes: a TOML file of camera, one light as the lecture specifies it, materials, objects and
//! shading; rendered with the shader variant that holds only the features the scene uses.
//! The light-times-material products, ModelView (composed in f64) and the normal matrix are
//! computed on the CPU. One file (about 850 lines): the TOML format, its validation messages
//! and the uniforms the render derives from it change together.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use glint_lighting::camera::{look_at, perspective};
use glint_lighting::linalg::{v3, v4, M4, V3, V4};
use glint_lighting::{robust, Light, Material, Products};
use serde::Deserialize;

use crate::mesh::{self, MeshData};
use crate::{program, render, Draw, Error, Frame, Gpu, Mesh, Pipeline};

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
    pub light: LightSpec,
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
        let text = std::fs::read_to_string(path).map_err(|e| SceneError {
            file: path.display().to_string(),
            line: None,
            column: None,
            key: None,
            message: e.to_string(),
        })?;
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
        let l = &scene.light;
        for (k, v) in [
            ("ambient", &l.ambient[..]),
            ("diffuse", &l.diffuse[..]),
            ("specular", &l.specular[..]),
            ("position", &l.position[..]),
        ] {
            if !finite(v) {
                return Err(err(
                    "light",
                    None,
                    k,
                    format!("light.{k}"),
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
                    "light.spot",
                    None,
                    "cutoff",
                    "light.spot".into(),
                    "needs a finite direction, 0 < cutoff <= 90 degrees and exponent >= 0".into(),
                ));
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
                let full = scene.resolve(p);
                if !full.is_file() {
                    return Err(err(
                        "objects",
                        Some(i),
                        "path",
                        key("path"),
                        format!("no such file: {}", full.display()),
                    ));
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
        if scene.shading.program != Program::Scene
            && (scene.shading.frequency != Frequency::Vertex
                || scene.shading.model != Model::BlinnPhong
                || scene.light.spot.is_some())
        {
            return Err(err(
                "shading",
                None,
                "program",
                "shading.program".into(),
                "the lecture and robust programs light per vertex with Blinn-Phong and no spotlight: set frequency = \"vertex\", model = \"blinn-phong\" and remove light.spot".into(),
            ));
        }
        Ok(scene)
    }

    fn resolve(&self, p: &Path) -> PathBuf {
        self.file.parent().map_or(p.to_path_buf(), |d| d.join(p))
    }

    /// Every file the scene reads: the scene file and each OBJ mesh (what `glint render
    /// --watch` watches).
    #[must_use]
    pub fn files(&self) -> Vec<PathBuf> {
        let mut out = vec![self.file.clone()];
        for o in &self.objects {
            if let Some(p) = &o.path {
                let p = self.resolve(p);
                if !out.contains(&p) {
                    out.push(p);
                }
            }
        }
        out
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

    /// The light in eye coordinates, as the shaders take it.
    pub fn eye_light(&self) -> Light<f64> {
        let view = self.view();
        let l = &self.light;
        let p = view * arr4(l.position);
        let spot = l.spot.as_ref().map(|s| glint_lighting::Spot {
            direction: view.upper3() * arr3(s.direction),
            cutoff: s.cutoff.to_radians(),
            exponent: s.exponent,
        });
        Light {
            ambient: arr4(l.ambient),
            diffuse: arr4(l.diffuse),
            specular: arr4(l.specular),
            position: p,
            spot,
            attenuation: None,
        }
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
            spot: self.light.spot.is_some(),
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
                mesh::load_obj(&p).map_err(|message| SceneError {
                    file: p.display().to_string(),
                    line: None,
                    column: None,
                    key: None,
                    message,
                })?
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

/// Which scene shader a scene gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    pub frequency: Frequency,
    pub model: Model,
    pub spot: bool,
}

impl Variant {
    /// The shader crate's module name (`scene_vertex_blinn_spot`).
    pub fn name(&self) -> String {
        format!(
            "scene_{}_{}{}",
            match self.frequency {
                Frequency::Vertex => "vertex",
                Frequency::Fragment => "fragment",
            },
            match self.model {
                Model::Phong => "phong",
                Model::BlinnPhong => "blinn",
            },
            if self.spot { "_spot" } else { "" }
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
}

/// What one object's uniforms need, in f32, computed in f64.
struct ObjectUniforms {
    model_view: glam::Mat4,
    projection: glam::Mat4,
    normal_matrix: glam::Mat3,
    light_position: glam::Vec4,
    products: [glam::Vec4; 3],
    shininess: f32,
    /// Direction, `1 - cos(cutoff)`, exponent.
    spot: Option<(glam::Vec3, f32, f32)>,
}

fn m4(m: &M4<f64>) -> glam::Mat4 {
    glam::DMat4::from(*m).as_mat4()
}

fn f4(v: V4<f64>) -> glam::Vec4 {
    glam::DVec4::from(v).as_vec4()
}

/// Fills a scene variant's generated uniform struct by member name (so the order of the block,
/// which differs between variants, does not matter), padding zeroed.
macro_rules! uniforms {
    ($m:ident, $u:expr, lecture) => {{
        let u = &$u;
        shaders::$m::Uniforms {
            model_view: u.model_view,
            projection: u.projection,
            light_position: u.light_position,
            ambient_product: u.products[0],
            diffuse_product: u.products[1],
            specular_product: u.products[2],
            shininess: u.shininess,
            ..bytemuck::Zeroable::zeroed()
        }
    }};
    ($m:ident, $u:expr, spot) => {{
        let u = &$u;
        let (dir, one_minus_cos_cutoff, exponent) = u.spot.expect("a spot variant has a spot");
        shaders::$m::Uniforms {
            spot_direction: dir,
            spot_one_minus_cos_cutoff: one_minus_cos_cutoff,
            spot_exponent: exponent,
            ..uniforms!($m, $u)
        }
    }};
    ($m:ident, $u:expr) => {{
        let c = $u.normal_matrix;
        let col = |v: glam::Vec3| [v.x, v.y, v.z, 0.0];
        shaders::$m::Uniforms {
            normal_matrix: [col(c.x_axis), col(c.y_axis), col(c.z_axis)],
            ..uniforms!($m, $u, lecture)
        }
    }};
}

/// Builds the draws of a variant and renders them.
macro_rules! render_variant {
    ($gpu:expr, $scene:expr, $objects:expr, $format:expr, $frames:expr, $m:ident $(, $spot:ident)?) => {{
        let desc = program!(shaders::$m, Uniforms);
        let pipeline = Pipeline::new($gpu, &desc, $format)?;
        let mut meshes = Vec::new();
        let mut bindings = Vec::new();
        for (data, u) in $objects {
            let vertices: Vec<shaders::$m::Vertex> = data
                .positions
                .iter()
                .zip(&data.normals)
                .map(|(p, n)| shaders::$m::Vertex { v_position: *p, v_normal: *n })
                .collect();
            meshes.push(Mesh::new($gpu, &vertices, &data.indices));
            bindings.push(pipeline.bind($gpu, &uniforms!($m, u $(, $spot)?)));
        }
        let draws: Vec<Draw<'_>> = meshes
            .iter()
            .zip(&bindings)
            .map(|(mesh, binding)| Draw { pipeline: &pipeline, mesh, binding })
            .collect();
        let o = &$scene.output;
        let times = if $frames > 0 {
            crate::time_frames($gpu, &draws, $format, o.width, o.height, $frames)?
        } else {
            (Vec::new(), crate::Clock::Wall)
        };
        (render($gpu, &draws, $format, o.width, o.height, o.background)?, desc.uniform_size, times)
    }};
}

/// Renders a scene into `format` (`Rgba8UnormSrgb` for pictures, `Rgba32Float` for checks).
///
/// # Errors
/// No adapter support for the format, a failed readback, an OBJ that does not load.
pub fn render_scene(
    gpu: &Gpu,
    scene: &Scene,
    format: wgpu::TextureFormat,
) -> Result<Rendered, RenderError> {
    render_scene_timed(gpu, scene, format, 0).map(|(r, ..)| r)
}

/// Renders a scene as [`render_scene`] does, after timing `frames` frames of the same draws
/// with [`crate::time_frames`] (milliseconds each, draw only, after a warm-up frame, and the
/// clock that measured them).
///
/// # Errors
/// As [`render_scene`].
pub fn render_scene_timed(
    gpu: &Gpu,
    scene: &Scene,
    format: wgpu::TextureFormat,
    frames: usize,
) -> Result<(Rendered, Vec<f64>, crate::Clock), RenderError> {
    let view = scene.view();
    let proj = scene.projection();
    let light = scene.eye_light();
    let mut objects = Vec::new();
    for o in &scene.objects {
        let data = scene.mesh(o).map_err(RenderError::Scene)?;
        let mv = view * scene.model(o);
        let material = scene.material(&o.material);
        let p = Products::of(&light, &material);
        let nm = robust::normal_matrix(&mv);
        let spot = light.spot.map(|s| {
            (
                glam::DVec3::from(s.direction).as_vec3(),
                s.one_minus_cos_cutoff() as f32,
                s.exponent as f32,
            )
        });
        objects.push((
            data,
            ObjectUniforms {
                model_view: m4(&mv),
                projection: m4(&proj),
                normal_matrix: glam::DMat3::from(nm).as_mat3(),
                light_position: f4(light.position),
                products: [f4(p.ambient), f4(p.diffuse), f4(p.specular)],
                shininess: material.shininess as f32,
                spot,
            },
        ));
    }
    let name = match scene.shading.program {
        Program::Scene => scene.variant().name(),
        Program::Lecture => "lecture".to_string(),
        Program::Robust => "robust".to_string(),
    };
    // Every arm names a generated module: the variants' uniform structs differ.
    macro_rules! draw {
        ($($variant:tt)*) => {
            render_variant!(gpu, scene, &objects, format, frames, $($variant)*)
        };
    }
    let (frame, uniform_size, (times, clock)) = match name.as_str() {
        "lecture" => draw!(lecture, lecture),
        "robust" => draw!(robust),
        "scene_vertex_blinn" => draw!(scene_vertex_blinn),
        "scene_vertex_blinn_spot" => draw!(scene_vertex_blinn_spot, spot),
        "scene_vertex_phong" => draw!(scene_vertex_phong),
        "scene_vertex_phong_spot" => draw!(scene_vertex_phong_spot, spot),
        "scene_fragment_blinn" => draw!(scene_fragment_blinn),
        "scene_fragment_blinn_spot" => draw!(scene_fragment_blinn_spot, spot),
        "scene_fragment_phong" => draw!(scene_fragment_phong),
        _ => draw!(scene_fragment_phong_spot, spot),
    };
    Ok((
        Rendered {
            frame,
            variant: name,
            uniform_size,
            adapter: gpu.describe(),
        },
        times,
        clock,
    ))
}

/// A scene that could not be rendered.
#[derive(Debug)]
pub enum RenderError {
    Scene(SceneError),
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
