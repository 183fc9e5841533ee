//! The CPU reference of a scene frame: the same meshes and matrices in f64, rasterized at
//! pixel centres (nearest triangle wins), colours from glint-lighting's robust model summed
//! over the lights, per vertex then interpolated perspective-correctly, or per fragment from
//! the interpolated eye-space position, normal and texture coordinates (the maps sampled as
//! the GPU samples them: [`Texels::sample`]), as the scene's shader does. [`compare`] measures
//! a GPU frame against it within docs/numerics.md section 2's tolerance, excluding and counting
//! what the tolerance excludes.

use glint_lighting::linalg::{v4, V3};
use glint_lighting::{robust, Light, Material, Products, Reflection};

use crate::scene::{Frequency, Model, Scene, SceneError};
use glint_runtime::{storage_tolerance, Frame, Texels};

/// The reference at one pixel.
#[derive(Clone, Copy, Debug)]
pub struct RefPixel {
    /// Linear RGB.
    pub color: [f64; 3],
    /// The smallest barycentric coordinate: near 0 the pixel centre is on a triangle edge.
    pub margin: f64,
    /// The model is ill-conditioned here (|n.l| < 1e-4 where the specular term switched there
    /// is over 4e-7, |n.v| < 1e-4, 1 + l.v < 1e-4, within 1 % of the spot's edge in 1 - cos).
    pub ill: bool,
    /// The surface is seen nearly edge-on (n.v < 0.1): the silhouette band.
    pub grazing: bool,
    /// The specular factors S involved, summed over the lights (per vertex, the largest
    /// vertex's), for the tolerance's beta term.
    pub specular: f64,
    /// The lights summed: the tolerance's absolute floor is per light.
    pub lights: usize,
    /// Per channel, what the GPU's texture sampling may add (a textured scene): each map's
    /// allowance ([`Texels::sample`]) times what the map's value is multiplied by in the
    /// colour.
    pub texture: [f64; 3],
    pub shininess: f64,
    /// Per channel, how far the colour moves when the barycentric weights move by the
    /// rasterizer's precision ([`SUBPIXEL`]): the error interpolation alone can add, large
    /// across a step (the specular switch at shininess 0) and on sliver triangles.
    pub raster: [f64; 3],
}

/// The subpixel grid a rasterizer snaps vertex positions to, in pixels: 2^-8, as llvmpipe
/// and most GPUs do (Vulkan requires at least 2^-4).
pub const SUBPIXEL: f64 = 1.0 / 256.0;

struct Vtx {
    screen: (f64, f64, f64, f64),
    eye: V3<f64>,
    normal: V3<f64>,
    uv: [f64; 2],
    color: [f64; 3],
    specular: f64,
    ill: bool,
}

/// A surface point's colour over every light, as the scene shaders sum it.
struct Shaded {
    color: [f64; 3],
    /// `S` summed over the lights.
    specular: f64,
    /// Per channel, the factor each map's value is multiplied by: `(diffuse, specular)`.
    weights: ([f64; 3], [f64; 3]),
}

/// The scene shaders' sum over lights: per light the robust model's terms, the ambient and
/// diffuse products times `kd` (the diffuse map's value, 1 without one), the specular product
/// times `ks`.
fn shade_lights(
    model: Reflection,
    lights: &[Light<f64>],
    material: &Material<f64>,
    s: robust::Surface<f64>,
    kd: [f64; 3],
    ks: [f64; 3],
) -> Shaded {
    let mut out = Shaded {
        color: [0.0; 3],
        specular: 0.0,
        weights: ([0.0; 3], [0.0; 3]),
    };
    for light in lights {
        let p = Products::of(light, material);
        let t = robust::shade(model, light, &p, material.shininess, s);
        let a = t.attenuation;
        let (am, di, sp) = (
            [p.ambient.x, p.ambient.y, p.ambient.z],
            [p.diffuse.x, p.diffuse.y, p.diffuse.z],
            [p.specular.x, p.specular.y, p.specular.z],
        );
        for c in 0..3 {
            let wd = am[c] + a * t.diffuse * di[c];
            let ws = a * t.specular * sp[c];
            out.color[c] += wd * kd[c] + ws * ks[c];
            out.weights.0[c] += wd.abs();
            out.weights.1[c] += ws.abs();
        }
        out.specular += t.specular;
    }
    out
}

/// The reference frame of `scene`, row by row from the top; `None` where nothing is drawn.
///
/// # Errors
/// An object's mesh does not load.
pub fn reference(scene: &Scene) -> Result<Vec<Option<RefPixel>>, SceneError> {
    let (w, h) = (scene.output.width, scene.output.height);
    let view = scene.view();
    let proj = scene.projection();
    let lights = scene.eye_lights();
    let model = match scene.shading.model {
        Model::Phong => Reflection::Phong,
        Model::BlinnPhong => Reflection::BlinnPhong,
    };
    let per_fragment = scene.shading.frequency == Frequency::Fragment;
    let textured = scene.variant().textured;
    let maps = scene.maps()?;
    let mut out: Vec<Option<(f64, RefPixel)>> = vec![None; (w * h) as usize];
    for o in &scene.objects {
        let data = scene.mesh(o)?;
        let mv = view * scene.model(o);
        let nm = robust::normal_matrix(&mv);
        let material = scene.material(&o.material);
        let (diffuse_map, specular_map) = maps.of(&o.material);
        let sample = |i: usize, uv: [f64; 2]| -> ([f64; 3], [f64; 3]) {
            let (image, srgb): &(Texels, bool) = &maps.images[i];
            let (v, allowance) = image.sample(uv, *srgb);
            (
                [v[0], v[1], v[2]],
                [allowance[0], allowance[1], allowance[2]],
            )
        };
        // The colour, S, whether ill-conditioned, n.v, and the texture term of the tolerance.
        let shade = |p: V3<f64>, n: V3<f64>, uv: [f64; 2]| {
            let s = robust::Surface {
                position: p,
                normal: n,
            };
            let ((kd, kd_allowance), (ks, ks_allowance)) = if textured {
                (sample(diffuse_map, uv), sample(specular_map, uv))
            } else {
                (([1.0; 3], [0.0; 3]), ([1.0; 3], [0.0; 3]))
            };
            let t = shade_lights(model, &lights, &material, s, kd, ks);
            let texture = [0, 1, 2]
                .map(|c| kd_allowance[c] * t.weights.0[c] + ks_allowance[c] * t.weights.1[c]);
            let nn = n.normalize_or(V3::splat(0.0));
            let nv = nn.dot(robust::view_vector(p));
            let ill = nv.abs() < 1e-4
                || lights
                    .iter()
                    .any(|light| ill_conditioned(light, &material, s));
            (t.color, t.specular, ill, nv, texture)
        };
        let verts: Vec<Vtx> = data
            .positions
            .iter()
            .enumerate()
            .zip(&data.normals)
            .map(|((i, p), n)| {
                let pos = v4(p[0] as f64, p[1] as f64, p[2] as f64, 1.0);
                let nor = glint_lighting::linalg::v3(n[0] as f64, n[1] as f64, n[2] as f64);
                let uv = data
                    .uvs
                    .get(i)
                    .map_or([0.0; 2], |t| [f64::from(t[0]), f64::from(t[1])]);
                let eye = (mv * pos).xyz();
                let normal = nm * nor;
                let c = proj * (mv * pos);
                let (color, specular, ill, ..) = shade(eye, normal, uv);
                Vtx {
                    screen: (
                        (c.x / c.w + 1.0) * 0.5 * w as f64,
                        (1.0 - c.y / c.w) * 0.5 * h as f64,
                        c.z / c.w,
                        c.w,
                    ),
                    eye,
                    normal,
                    uv,
                    color,
                    specular,
                    ill,
                }
            })
            .collect();
        for t in data.indices.chunks_exact(3) {
            let [a, b, c] = [
                &verts[t[0] as usize],
                &verts[t[1] as usize],
                &verts[t[2] as usize],
            ];
            if [a, b, c].iter().any(|v| v.screen.3 <= 0.0) {
                continue; // behind the eye: the GPU clips it
            }
            let (sa, sb, sc) = (a.screen, b.screen, c.screen);
            let area = (sb.0 - sa.0) * (sc.1 - sa.1) - (sb.1 - sa.1) * (sc.0 - sa.0);
            if area.abs() < 1e-12 {
                continue;
            }
            let xs = [sa.0, sb.0, sc.0];
            let ys = [sa.1, sb.1, sc.1];
            let x0 = xs
                .iter()
                .cloned()
                .fold(f64::INFINITY, f64::min)
                .floor()
                .max(0.0) as u32;
            let x1 = xs
                .iter()
                .cloned()
                .fold(f64::NEG_INFINITY, f64::max)
                .ceil()
                .min(w as f64) as u32;
            let y0 = ys
                .iter()
                .cloned()
                .fold(f64::INFINITY, f64::min)
                .floor()
                .max(0.0) as u32;
            let y1 = ys
                .iter()
                .cloned()
                .fold(f64::NEG_INFINITY, f64::max)
                .ceil()
                .min(h as f64) as u32;
            for y in y0..y1 {
                for x in x0..x1 {
                    let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                    let e = |p: (f64, f64, f64, f64), q: (f64, f64, f64, f64)| {
                        (q.0 - p.0) * (py - p.1) - (q.1 - p.1) * (px - p.0)
                    };
                    let l = [e(sb, sc) / area, e(sc, sa) / area, e(sa, sb) / area];
                    if l.iter().any(|&v| v < 0.0) {
                        continue;
                    }
                    let z = l[0] * sa.2 + l[1] * sb.2 + l[2] * sc.2;
                    if !(-1.0..=1.0).contains(&z) {
                        continue;
                    }
                    let slot = &mut out[(y * w + x) as usize];
                    if slot.is_some_and(|s| s.0 <= z) {
                        continue;
                    }
                    let tri = [a, b, c];
                    let margin = l.iter().cloned().fold(f64::INFINITY, f64::min);
                    // The pixel's colour from screen-space barycentrics (perspective-correct
                    // weights), as the program interpolates.
                    let eval = |l: [f64; 3]| {
                        let wts = [l[0] / sa.3, l[1] / sb.3, l[2] / sc.3];
                        let sum = wts[0] + wts[1] + wts[2];
                        let wts = wts.map(|v| v / sum);
                        if per_fragment {
                            let p = tri[0].eye * wts[0] + tri[1].eye * wts[1] + tri[2].eye * wts[2];
                            let n = tri[0].normal * wts[0]
                                + tri[1].normal * wts[1]
                                + tri[2].normal * wts[2];
                            let uv = [0, 1].map(|k| {
                                tri[0].uv[k] * wts[0]
                                    + tri[1].uv[k] * wts[1]
                                    + tri[2].uv[k] * wts[2]
                            });
                            let (c, s, ill, nv, texture) = shade(p, n, uv);
                            (c, s, ill, nv < 0.1, texture)
                        } else {
                            let c =
                                [0, 1, 2].map(|ch| (0..3).map(|k| wts[k] * tri[k].color[ch]).sum());
                            let s = tri.iter().map(|v| v.specular).fold(0.0, f64::max);
                            let grazing = tri.iter().any(|v| {
                                v.normal
                                    .normalize_or(V3::splat(0.0))
                                    .dot(robust::view_vector(v.eye))
                                    < 0.1
                            });
                            (c, s, tri.iter().any(|v| v.ill), grazing, [0.0; 3])
                        }
                    };
                    let (color, specular, ill, grazing, texture) = eval(l);
                    // The rasterizer computes the barycentrics from vertex positions snapped
                    // to its subpixel grid: moving a vertex by d pixels moves each weight by
                    // at most about 2 d L / |A| (L the longest edge, A twice the area). The
                    // colour's change when the weights move that far, in any direction, is
                    // what interpolation alone can add to the GPU's error.
                    let longest = [(sa, sb), (sb, sc), (sc, sa)]
                        .iter()
                        .map(|(p, q)| (q.0 - p.0).hypot(q.1 - p.1))
                        .fold(0.0, f64::max);
                    let step = (4.0 * SUBPIXEL * longest / area.abs()).min(1.0);
                    let mut raster = [0.0f64; 3];
                    for (j, k) in [(0, 1), (1, 2), (2, 0), (1, 0), (2, 1), (0, 2)] {
                        let mut moved = l;
                        moved[j] += step;
                        moved[k] -= step;
                        let (c, ..) = eval(moved);
                        for ch in 0..3 {
                            raster[ch] = raster[ch].max((c[ch] - color[ch]).abs());
                        }
                    }
                    *slot = Some((
                        z,
                        RefPixel {
                            color,
                            margin,
                            ill,
                            grazing,
                            specular,
                            lights: lights.len(),
                            texture,
                            shininess: material.shininess,
                            raster,
                        },
                    ));
                }
            }
        }
    }
    Ok(out.into_iter().map(|p| p.map(|p| p.1)).collect())
}

/// Whether one light's terms are ill-conditioned at `s`: `|n.l| < 1e-4` where the specular
/// term switched there is over 4e-7, `1 + l.v < 1e-4`, or within 1 % of its cone's edge in
/// `1 - cos` (f32 resolves that much of even a 0.01 degree cone).
fn ill_conditioned(light: &Light<f64>, material: &Material<f64>, s: robust::Surface<f64>) -> bool {
    let c = robust::conditioning(light, s);
    let products = Products::of(light, material);
    let (p, nn) = (s.position, s.normal.normalize_or(V3::splat(0.0)));
    // At n.l = 0 the specular term is switched on or off: f32 may decide otherwise than f64
    // within 1e-4 of it, which matters only where the term it switches is more than a tenth of
    // the tolerance's floor (4e-6). Bounded from above by either specular model with the
    // smaller exponent, without the switch.
    let switched = {
        let l = robust::light_vector(light, p).unwrap_or(V3::splat(0.0));
        let v = robust::view_vector(p);
        let h = (l + v).normalize_or(V3::splat(0.0));
        let r = nn * (2.0 * nn.dot(l)) - l;
        let e = material.shininess;
        let bound = robust::pow01(nn.dot(h).max(0.0), e).max(robust::pow01(r.dot(v).max(0.0), e));
        let ks = products
            .specular
            .x
            .max(products.specular.y)
            .max(products.specular.z);
        bound * ks.abs() > 4e-7
    };
    let spot_band = light.spot.map(|sp| 1e-2 * sp.one_minus_cos_cutoff());
    (c.n_dot_l.abs() < 1e-4 && switched)
        || c.one_plus_l_dot_v < 1e-4
        || spot_band
            .zip(c.spot_margin)
            .is_some_and(|(band, m)| m.abs() < band)
}

/// How a GPU frame compares with the reference.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Comparison {
    pub compared: usize,
    /// Pixel centres within 2e-3 (barycentric) of a triangle edge: coverage is ambiguous.
    pub edge: usize,
    pub ill_conditioned: usize,
    pub silhouette_band: usize,
    /// Pixels one side covers and the other does not.
    pub coverage: usize,
    /// The largest error as a fraction of the tolerance.
    pub worst: f64,
    /// The largest error as a fraction of the tolerance plus [`RefPixel::raster`]: at most 1
    /// when the rest is what the rasterizer's interpolation precision allows.
    pub worst_raster: f64,
    /// The largest error, linear units.
    pub max_error: f64,
    /// Up to 10 pixels beyond the tolerance.
    pub failures: Vec<String>,
}

impl std::fmt::Display for Comparison {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "compared {} pixels (max error {:.2e}, {:.3} of the tolerance, {:.3} with the rasterizer's precision); excluded {} at triangle edges, {} ill-conditioned, {} in the silhouette band; {} coverage differences",
            self.compared, self.max_error, self.worst, self.worst_raster, self.edge, self.ill_conditioned, self.silhouette_band, self.coverage
        )
    }
}

/// Compares a floating-point frame (`Rgba32Float`, or `Rgba16Float` where the adapter cannot
/// render that; alpha 0 where the clear colour is) with the reference, per channel within
/// `4e-6 + 2e-5 |I| + S (2e-6 beta)` (docs/numerics.md section 2, ks Is <= 1; the floor once per
/// light, `S` summed over the lights), plus what the GPU's sampling of the maps may add
/// ([`RefPixel::texture`]) and what the frame's format loses in storing the value
/// ([`storage_tolerance`]).
pub fn compare(frame: &Frame, reference: &[Option<RefPixel>]) -> Comparison {
    let (rel, abs) = storage_tolerance(frame.format);
    let mut c = Comparison::default();
    for (i, r) in reference.iter().enumerate() {
        let g = frame.pixels[i];
        let covered = g[3] > 0.5;
        let Some(r) = r else {
            if covered {
                c.coverage += 1;
            }
            continue;
        };
        if !covered {
            c.coverage += 1;
            continue;
        }
        if r.margin < 2e-3 {
            c.edge += 1;
            continue;
        }
        if r.ill {
            c.ill_conditioned += 1;
            continue;
        }
        if r.grazing {
            c.silhouette_band += 1;
            continue;
        }
        for (ch, (&got, &want)) in g.iter().zip(&r.color).enumerate() {
            let err = (got as f64 - want).abs();
            let tol = 4e-6 * r.lights as f64
                + 2e-5 * want.abs()
                + r.texture[ch]
                + r.specular * (2e-6 * r.shininess.max(1.0))
                + rel * want.abs()
                + abs;
            c.worst = c.worst.max(err / tol);
            c.worst_raster = c.worst_raster.max(err / (tol + r.raster[ch]));
            c.max_error = c.max_error.max(err);
            if err > tol && c.failures.len() < 10 {
                let (x, y) = (i as u32 % frame.width, i as u32 / frame.width);
                c.failures.push(format!(
                    "pixel ({x}, {y}) channel {ch}: GPU {}, f64 {want}, tolerance {tol}",
                    g[ch]
                ));
            }
        }
        c.compared += 1;
    }
    c
}

/// The exact image, row by row from the top: per pixel the linear RGB colour and the true
/// `n.v`, `None` where the ray misses.
pub type Truth = Vec<Option<([f64; 3], f64)>>;

/// One analytic surface in eye space.
enum Analytic {
    Sphere {
        centre: V3<f64>,
        radius: f64,
    },
    /// A flat polygon: its vertices (a fan from the first, as [`glint_runtime::mesh::polygon`]
    /// triangulates it) and its unit normal by Newell's method.
    Polygon {
        points: Vec<V3<f64>>,
        normal: V3<f64>,
    },
}

impl Analytic {
    /// The nearest hit `t > 0` of the ray `t d` (`|d| = 1`) and the unit normal there.
    fn hit(&self, d: V3<f64>) -> Option<(f64, V3<f64>)> {
        match self {
            Analytic::Sphere { centre, radius } => {
                // |t d - c|^2 = r^2.
                let b = d.dot(*centre);
                let disc = b * b - (centre.dot(*centre) - radius * radius);
                if disc < 0.0 {
                    return None;
                }
                let t = b - disc.sqrt();
                (t > 0.0).then(|| (t, (d * t - *centre) * (1.0 / radius)))
            }
            Analytic::Polygon { points, normal } => {
                let denom = normal.dot(d);
                if denom == 0.0 {
                    return None;
                }
                let t = normal.dot(points[0]) / denom;
                if t <= 0.0 {
                    return None;
                }
                let p = d * t;
                // Inside one triangle of the fan: the three edge cross products point along
                // the normal (on an edge counts as inside).
                let inside = (1..points.len() - 1).any(|i| {
                    let tri = [points[0], points[i], points[i + 1]];
                    (0..3).all(|k| {
                        let (a, b) = (tri[k], tri[(k + 1) % 3]);
                        (b - a).cross(p - a).dot(*normal) >= 0.0
                    })
                });
                inside.then_some((t, *normal))
            }
        }
    }
}

/// The exact image of a scene whose objects are spheres (`uv-sphere` or `icosphere`, uniform
/// scale) and flat polygons (`polygon`): a ray through each pixel centre, intersected in f64
/// with the true surface, shaded with the robust model at the exact hit point and normal.
/// Returns per pixel the colour and the true `n.v` (for the interior mask); `None` for a miss.
/// `None` for the whole image when an object has no exact form here (a torus, a cube, an OBJ
/// file, a sphere scaled non-uniformly).
pub fn ground_truth(scene: &Scene) -> Option<Truth> {
    use crate::scene::MeshKind;
    use glint_lighting::linalg::v3;
    let (w, h) = (scene.output.width, scene.output.height);
    let view = scene.view();
    let lights = scene.eye_lights();
    if scene.variant().textured {
        return None;
    }
    let model = match scene.shading.model {
        Model::Phong => Reflection::Phong,
        Model::BlinnPhong => Reflection::BlinnPhong,
    };
    let c = &scene.camera;
    let tan = (c.fovy.to_radians() / 2.0).tan();
    let aspect = w as f64 / h as f64;
    let mut surfaces: Vec<(Analytic, Material<f64>)> = Vec::new();
    for o in &scene.objects {
        let m = view * scene.model(o);
        let shape = match o.mesh {
            MeshKind::UvSphere | MeshKind::Icosphere => {
                let [sx, sy, sz] = o.scale.map(f64::abs);
                if sx != sy || sy != sz {
                    return None;
                }
                Analytic::Sphere {
                    centre: (m * v4(0.0, 0.0, 0.0, 1.0)).xyz(),
                    radius: sx,
                }
            }
            MeshKind::Polygon => {
                let points: Vec<V3<f64>> = o
                    .points
                    .iter()
                    .map(|p| (m * v4(p[0] as f64, p[1] as f64, p[2] as f64, 1.0)).xyz())
                    .collect();
                let normal = glint_lighting::newell_normal(&points)?.normalize();
                Analytic::Polygon { points, normal }
            }
            MeshKind::Torus | MeshKind::Cube | MeshKind::Obj => return None,
        };
        surfaces.push((shape, scene.material(&o.material)));
    }
    let mut out = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let ndc_x = ((x as f64 + 0.5) / w as f64) * 2.0 - 1.0;
            let ndc_y = 1.0 - ((y as f64 + 0.5) / h as f64) * 2.0;
            let d = v3(ndc_x * tan * aspect, ndc_y * tan, -1.0).normalize();
            let mut best: Option<(f64, V3<f64>, usize)> = None;
            for (k, (shape, ..)) in surfaces.iter().enumerate() {
                if let Some((t, n)) = shape.hit(d) {
                    if best.is_none_or(|(bt, ..)| t < bt) {
                        best = Some((t, n, k));
                    }
                }
            }
            out.push(best.map(|(t, n, k)| {
                let (_, material) = &surfaces[k];
                let p = d * t;
                let s = robust::Surface {
                    position: p,
                    normal: n,
                };
                let col = shade_lights(model, &lights, material, s, [1.0; 3], [1.0; 3]).color;
                (col, n.dot(robust::view_vector(p)))
            }));
        }
    }
    Some(out)
}

/// Error of a frame against the exact image on the interior (true n.v > 0.2, covered in
/// both): RMSE and max in linear units, PSNR after sRGB encoding, and the pixels outside the
/// interior or covered by one side only.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ImageError {
    pub rmse: f64,
    pub max: f64,
    pub psnr_srgb: f64,
    pub interior: usize,
    pub coverage_differences: usize,
}

pub fn image_error(frame: &Frame, truth: &[Option<([f64; 3], f64)>]) -> ImageError {
    let (mut sum, mut max, mut sum_srgb, mut n, mut cov) = (0.0, 0.0f64, 0.0, 0usize, 0usize);
    for (i, t) in truth.iter().enumerate() {
        let g = frame.pixels[i];
        let covered = g[3] > 0.5;
        match t {
            Some((c, nv)) if covered => {
                if *nv <= 0.2 {
                    continue;
                }
                for ch in 0..3 {
                    let e = g[ch] as f64 - c[ch];
                    sum += e * e;
                    max = max.max(e.abs());
                    let es = glint_lighting::srgb_encode(g[ch] as f64)
                        - glint_lighting::srgb_encode(c[ch]);
                    sum_srgb += es * es;
                }
                n += 1;
            }
            None if !covered => {}
            _ => cov += 1,
        }
    }
    let samples = (3 * n).max(1) as f64;
    let mse_srgb = sum_srgb / samples;
    ImageError {
        rmse: (sum / samples).sqrt(),
        max,
        psnr_srgb: if mse_srgb > 0.0 {
            -10.0 * mse_srgb.log10()
        } else {
            f64::INFINITY
        },
        interior: n,
        coverage_differences: cov,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plane_scene(frequency: &str, light: &str) -> Scene {
        let text = format!(
            "[camera]\neye = [0.5, 3.0, 6.0]\nat = [0.0, 0.0, -1.0]\n[light]\nambient = [0.2, 0.2, 0.2, 1.0]\ndiffuse = [1.0, 1.0, 1.0, 1.0]\nspecular = [1.0, 1.0, 1.0, 1.0]\n{light}\n[materials.m]\nambient = [1.0, 0.0, 1.0, 1.0]\ndiffuse = [1.0, 0.8, 0.0, 1.0]\nspecular = [1.0, 1.0, 1.0, 1.0]\nshininess = 30.0\n[[objects]]\nmesh = \"polygon\"\npoints = [[-4.0, 0.0, -4.0], [-4.0, 0.0, 4.0], [4.0, 0.0, 4.0], [4.0, 0.0, -4.0]]\nrotate = [1.0, 0.0, 0.5, 10.0]\ntranslate = [0.2, -0.3, 0.1]\nmaterial = \"m\"\n[shading]\nfrequency = \"{frequency}\"\n[output]\nwidth = 96\nheight = 96\n"
        );
        Scene::from_str(&text, std::path::Path::new("plane.toml")).expect("valid scene")
    }

    #[test]
    fn the_ray_cast_plane_equals_the_rasterized_plane_per_fragment() {
        // Two independent f64 paths: the ray-cast polygon, and the mesh rasterized with
        // perspective-correct interpolation of position and normal. On a plane they must agree
        // to rounding wherever both cover a pixel well inside a triangle.
        for light in [
            "position = [1.0, 2.0, 3.0, 1.0]",
            "position = [0.3, 4.0, -0.5, 1.0]\nspot = { direction = [0.0, -1.0, 0.0], cutoff = 25.0, exponent = 3.0 }",
        ] {
            let s = plane_scene("fragment", light);
            let truth = ground_truth(&s).expect("a polygon has an exact form");
            let raster = reference(&s).expect("the mesh loads");
            let mut both = 0;
            for (t, r) in truth.iter().zip(&raster) {
                let (Some((want, _)), Some(r)) = (t, r) else {
                    continue;
                };
                if r.margin < 1e-6 || r.ill {
                    continue;
                }
                for ch in 0..3 {
                    assert!(
                        (want[ch] - r.color[ch]).abs() < 1e-9,
                        "{light}: ray cast {want:?}, raster {:?}",
                        r.color
                    );
                }
                both += 1;
            }
            assert!(both > 5_000, "only {both} pixels in both");
            // And coverage agrees except along the polygon's outline.
            let differ = truth
                .iter()
                .zip(&raster)
                .filter(|(t, r)| t.is_some() != r.is_some())
                .count();
            assert!(differ < 200, "{differ} pixels covered by one side only");
        }
    }

    #[test]
    fn the_raster_term_is_zero_where_the_colour_is_constant_and_large_across_a_step() {
        // A directional light on a plane, per vertex, no specular colour: every vertex has
        // the same colour, so moving the weights changes nothing.
        let mut s = plane_scene("vertex", "position = [0.0, 1.0, 0.2, 0.0]");
        s.materials.get_mut("m").expect("material").specular = [0.0; 4];
        let flat = reference(&s).expect("the mesh loads");
        let covered: Vec<&RefPixel> = flat.iter().flatten().collect();
        assert!(covered.len() > 5_000);
        assert!(covered.iter().all(|p| p.raster.iter().all(|&r| r < 1e-12)));
        // Shininess 0 per vertex: the specular term jumps by ks = 1 at the terminator, and
        // the triangles across it are the most sensitive to their weights.
        let mut s = plane_scene("vertex", "position = [1.0, 2.0, 3.0, 1.0]");
        s.objects[0].mesh = crate::scene::MeshKind::UvSphere;
        s.objects[0].segments = vec![32, 64];
        s.objects[0].rotate = None;
        s.objects[0].translate = [0.0; 3];
        s.camera.eye = [0.0, -2.0, 2.5];
        s.camera.at = [0.0; 3];
        let mut sensitivity = |shininess: f64| {
            s.materials.get_mut("m").expect("material").shininess = shininess;
            reference(&s)
                .expect("the mesh loads")
                .iter()
                .flatten()
                .filter(|p| !p.ill && !p.grazing)
                .map(|p| p.raster[1])
                .fold(0.0, f64::max)
        };
        let (smooth, step) = (sensitivity(1.0), sensitivity(0.0));
        assert!(step > 3.0 * smooth, "step {step:e}, smooth {smooth:e}");
    }

    #[test]
    fn scenes_without_an_exact_form_have_no_ground_truth() {
        let mut s = plane_scene("vertex", "position = [1.0, 2.0, 3.0, 1.0]");
        s.objects[0].mesh = crate::scene::MeshKind::Torus;
        assert!(ground_truth(&s).is_none());
        s.objects[0].mesh = crate::scene::MeshKind::UvSphere;
        s.objects[0].scale = [1.0, 1.0, 0.5];
        assert!(ground_truth(&s).is_none());
        s.objects[0].scale = [0.5; 3];
        assert!(ground_truth(&s).is_some());
    }
}
