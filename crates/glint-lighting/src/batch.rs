//! The batch evaluator: per-vertex robust Blinn-Phong lighting of many vertices at once, in
//! f32, structure of arrays, on every core. It models what the lecture's scene needs (one
//! point or directional light, no spotlight) and nothing more.
//!
//! The kernel works on lanes of [`LANES`] vertices with no branches, so the compiler
//! vectorizes it; `pow` is a polynomial `exp2(y log2 x)` that returns exactly 0 below
//! `f32::MIN_POSITIVE`, so no denormal ever reaches the FPU (which would cost a microcode
//! assist per operation): flush-to-zero in software, with no change to the FPU's mode.
//!
//! Inputs are assumed finite with vector lengths between 1e-18 and 1e18 (the scalar model,
//! [`crate::robust`], is defined everywhere).

use crate::linalg::{M3, M4, V4};
use crate::model::{Light, Material, Products};
use crate::robust::normal_matrix;

/// Vertices per lane group.
pub const LANES: usize = 8;

/// Floating-point operations per vertex of [`shade`]'s kernel, counted by operation: the
/// ModelView transform (18), light vector (6), view vector (3), normal transform (15), three
/// normalizations (3 x 6), the half vector (3 + 5 + 1), n.l, n.v, n.h (15), two clamps and
/// selects (6), `pow` (log2: 14, exp2: 18, and 1 multiply), and the colour (3 x 4). Each
/// normalization also has a square root and a division (counted as one operation each).
pub const FLOPS_PER_VERTEX: u32 = 18 + 6 + 3 + 15 + 18 + 9 + 15 + 6 + 33 + 12;

/// What the kernel needs, in f32, computed once on the CPU in f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Uniforms {
    pub model_view: [[f32; 4]; 4],
    pub normal_matrix: [[f32; 3]; 3],
    pub light_position: [f32; 4],
    pub ambient: [f32; 3],
    pub diffuse: [f32; 3],
    pub specular: [f32; 3],
    pub shininess: f32,
}

impl Uniforms {
    /// From the f64 model: ModelView composed in f64, the normal matrix (cofactor) in f64.
    pub fn new(light: &Light<f64>, material: &Material<f64>, model_view: &M4<f64>) -> Self {
        let p = Products::of(light, material);
        let nm: M3<f64> = normal_matrix(model_view);
        let rgb = |c: V4<f64>| [c.x as f32, c.y as f32, c.z as f32];
        Uniforms {
            model_view: model_view.cols.map(|c| c.cast::<f32>().to_array()),
            normal_matrix: nm.cols.map(|c| c.cast::<f32>().to_array()),
            light_position: light.position.cast::<f32>().to_array(),
            ambient: rgb(p.ambient),
            diffuse: rgb(p.diffuse),
            specular: rgb(p.specular),
            shininess: material.shininess as f32,
        }
    }
}

/// Object-space positions and normals, one array per component.
#[derive(Clone, Copy, Debug)]
pub struct Vertices<'a> {
    pub px: &'a [f32],
    pub py: &'a [f32],
    pub pz: &'a [f32],
    pub nx: &'a [f32],
    pub ny: &'a [f32],
    pub nz: &'a [f32],
}

impl Vertices<'_> {
    pub fn len(&self) -> usize {
        self.px.len()
    }

    pub fn is_empty(&self) -> bool {
        self.px.is_empty()
    }

    fn split_at(&self, mid: usize) -> (Self, Self) {
        let (px0, px1) = self.px.split_at(mid);
        let (py0, py1) = self.py.split_at(mid);
        let (pz0, pz1) = self.pz.split_at(mid);
        let (nx0, nx1) = self.nx.split_at(mid);
        let (ny0, ny1) = self.ny.split_at(mid);
        let (nz0, nz1) = self.nz.split_at(mid);
        (
            Vertices {
                px: px0,
                py: py0,
                pz: pz0,
                nx: nx0,
                ny: ny0,
                nz: nz0,
            },
            Vertices {
                px: px1,
                py: py1,
                pz: pz1,
                nx: nx1,
                ny: ny1,
                nz: nz1,
            },
        )
    }
}

/// Per-vertex linear RGB (alpha is 1).
#[derive(Debug)]
pub struct Colors<'a> {
    pub r: &'a mut [f32],
    pub g: &'a mut [f32],
    pub b: &'a mut [f32],
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BatchError {
    /// The input and output arrays differ in length.
    Lengths,
}

impl std::fmt::Display for BatchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("all position, normal and colour arrays must have the same length")
    }
}

impl std::error::Error for BatchError {}

/// Batches smaller than this run on the calling thread.
const MIN_PARALLEL: usize = 4096;

/// Shades every vertex, on up to `threads` threads (0: one per core).
///
/// # Errors
/// [`BatchError::Lengths`] when the arrays' lengths differ.
pub fn shade(
    u: &Uniforms,
    v: Vertices<'_>,
    out: Colors<'_>,
    threads: usize,
) -> Result<(), BatchError> {
    let n = v.len();
    let lens = [
        v.py.len(),
        v.pz.len(),
        v.nx.len(),
        v.ny.len(),
        v.nz.len(),
        out.r.len(),
        out.g.len(),
        out.b.len(),
    ];
    if lens.iter().any(|&l| l != n) {
        return Err(BatchError::Lengths);
    }
    let threads = match threads {
        0 => std::thread::available_parallelism().map_or(1, |t| t.get()),
        t => t,
    };
    if threads <= 1 || n < MIN_PARALLEL {
        kernel(u, v, out);
        return Ok(());
    }
    let per = n.div_ceil(threads).div_ceil(LANES) * LANES;
    std::thread::scope(|s| {
        let (mut v, mut out) = (v, out);
        while !v.is_empty() {
            let k = per.min(v.len());
            let (head, tail) = v.split_at(k);
            let (r0, r1) = std::mem::take(&mut out.r).split_at_mut(k);
            let (g0, g1) = std::mem::take(&mut out.g).split_at_mut(k);
            let (b0, b1) = std::mem::take(&mut out.b).split_at_mut(k);
            let colors = Colors {
                r: r0,
                g: g0,
                b: b0,
            };
            if tail.is_empty() {
                kernel(u, head, colors);
            } else {
                s.spawn(move || kernel(u, head, colors));
            }
            v = tail;
            out = Colors {
                r: r1,
                g: g1,
                b: b1,
            };
        }
    });
    Ok(())
}

fn kernel(u: &Uniforms, v: Vertices<'_>, out: Colors<'_>) {
    let n = v.len();
    let full = n / LANES * LANES;
    let mut i = 0;
    while i < full {
        lanes(u, &v, i, LANES, &mut *out.r, &mut *out.g, &mut *out.b);
        i += LANES;
    }
    if i < n {
        lanes(u, &v, i, n - i, &mut *out.r, &mut *out.g, &mut *out.b);
    }
}

#[inline(always)]
fn rsqrt(x: f32) -> f32 {
    1.0 / x.max(1e-36).sqrt()
}

/// `log2(x)` for normal positive `x`: exponent plus `2 atanh(t) / ln 2`, `t = (m-1)/(m+1)`.
#[inline(always)]
fn log2_fast(x: f32) -> f32 {
    let bits = x.to_bits();
    let e = ((bits >> 23) & 0xff) as i32 - 127;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    // Keep m in [0.75, 1.5) so t stays small.
    let big = m > 1.5;
    let m = if big { m * 0.5 } else { m };
    let e = e as f32 + if big { 1.0 } else { 0.0 };
    let t = (m - 1.0) / (m + 1.0);
    let t2 = t * t;
    // 2/ln2 * (t + t^3/3 + t^5/5 + t^7/7 + t^9/9), |t| < 0.2
    let p = 0.320_598_5 + t2 * 0.262_308_2;
    let p = 0.412_198_27 + t2 * p;
    let p = 0.577_078 + t2 * p;
    let p = 0.961_796_7 + t2 * p;
    let p = 2.885_39 + t2 * p;
    e + t * p
}

/// `2^z` for `z <= 0`; exactly 0 below `2^-126` (no denormals).
#[inline(always)]
fn exp2_fast(z: f32) -> f32 {
    let zc = z.max(-126.0);
    // Round to nearest with the 1.5 * 2^23 trick: `round()` is a library call on baseline
    // x86-64 and would stop the loop from vectorizing.
    const MAGIC: f32 = 12_582_912.0;
    let fi = (zc + MAGIC) - MAGIC;
    let f = zc - fi;
    // 2^f = e^(f ln 2) on [-1/2, 1/2]: Taylor to degree 7 (relative error below 1e-8).
    let p = 1.525_273_4e-5 + f * 1.321_548_7e-6;
    let p = 1.540_353e-4 + f * p;
    let p = 1.333_355_8e-3 + f * p;
    let p = 9.618_129e-3 + f * p;
    let p = 5.550_411e-2 + f * p;
    let p = 2.402_265e-1 + f * p;
    let p = 6.931_472e-1 + f * p;
    let p = 1.0 + f * p;
    let scale = f32::from_bits(((fi as i32 + 127).max(1) as u32) << 23);
    let r = p * scale;
    if z < -126.0 {
        0.0
    } else {
        r
    }
}

/// `x^y` for `x` in [0, 1], `y >= 0`: `x^0 = 1`, `0^y = 0`, results below `f32::MIN_POSITIVE`
/// flushed to 0.
#[inline(always)]
pub fn pow01(x: f32, y: f32) -> f32 {
    let r = exp2_fast(y * log2_fast(x.max(f32::MIN_POSITIVE)));
    let r = if x < f32::MIN_POSITIVE { 0.0 } else { r };
    if y == 0.0 {
        1.0
    } else {
        r
    }
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn lanes(
    u: &Uniforms,
    v: &Vertices<'_>,
    start: usize,
    count: usize,
    r: &mut [f32],
    g: &mut [f32],
    b: &mut [f32],
) {
    let m = &u.model_view;
    let nm = &u.normal_matrix;
    let [lx0, ly0, lz0, lw] = u.light_position;
    let mut px = [0f32; LANES];
    let mut py = [0f32; LANES];
    let mut pz = [0f32; LANES];
    let mut nx = [0f32; LANES];
    let mut ny = [0f32; LANES];
    let mut nz = [1f32; LANES];
    px[..count].copy_from_slice(&v.px[start..start + count]);
    py[..count].copy_from_slice(&v.py[start..start + count]);
    pz[..count].copy_from_slice(&v.pz[start..start + count]);
    nx[..count].copy_from_slice(&v.nx[start..start + count]);
    ny[..count].copy_from_slice(&v.ny[start..start + count]);
    nz[..count].copy_from_slice(&v.nz[start..start + count]);
    let mut cr = [0f32; LANES];
    let mut cg = [0f32; LANES];
    let mut cb = [0f32; LANES];
    for k in 0..LANES {
        // Eye-space position.
        let ex = m[0][0] * px[k] + m[1][0] * py[k] + m[2][0] * pz[k] + m[3][0];
        let ey = m[0][1] * px[k] + m[1][1] * py[k] + m[2][1] * pz[k] + m[3][1];
        let ez = m[0][2] * px[k] + m[1][2] * py[k] + m[2][2] * pz[k] + m[3][2];
        // l = normalize(L.xyz - L.w * P)
        let (mut lx, mut ly, mut lz) = (lx0 - lw * ex, ly0 - lw * ey, lz0 - lw * ez);
        let il = rsqrt(lx * lx + ly * ly + lz * lz);
        lx *= il;
        ly *= il;
        lz *= il;
        // v = normalize(-P)
        let iv = rsqrt(ex * ex + ey * ey + ez * ez);
        let (vx, vy, vz) = (-ex * iv, -ey * iv, -ez * iv);
        // n = normalize(NormalMatrix * n)
        let mut qx = nm[0][0] * nx[k] + nm[1][0] * ny[k] + nm[2][0] * nz[k];
        let mut qy = nm[0][1] * nx[k] + nm[1][1] * ny[k] + nm[2][1] * nz[k];
        let mut qz = nm[0][2] * nx[k] + nm[1][2] * ny[k] + nm[2][2] * nz[k];
        let iq = rsqrt(qx * qx + qy * qy + qz * qz);
        qx *= iq;
        qy *= iq;
        qz *= iq;
        let nl = qx * lx + qy * ly + qz * lz;
        let nv = qx * vx + qy * vy + qz * vz;
        let (hx, hy, hz) = (lx + vx, ly + vy, lz + vz);
        let h2 = hx * hx + hy * hy + hz * hz;
        let nh = ((qx * hx + qy * hy + qz * hz) * rsqrt(h2)).clamp(0.0, 1.0);
        let lit = nl > 0.0;
        let spec_on = lit & (nv > 0.0) & (h2 > 1e-12);
        let s = pow01(nh, u.shininess);
        let s = if spec_on { s } else { 0.0 };
        let d = if lit { nl } else { 0.0 };
        cr[k] = u.ambient[0] + u.diffuse[0] * d + u.specular[0] * s;
        cg[k] = u.ambient[1] + u.diffuse[1] * d + u.specular[1] * s;
        cb[k] = u.ambient[2] + u.diffuse[2] * d + u.specular[2] * s;
    }
    r[start..start + count].copy_from_slice(&cr[..count]);
    g[start..start + count].copy_from_slice(&cg[..count]);
    b[start..start + count].copy_from_slice(&cb[..count]);
}

/// The same lighting through glam's scalar f32 types, one vertex at a time: the baseline the
/// batch kernel is measured against.
pub fn shade_scalar_glam(u: &Uniforms, v: Vertices<'_>, out: Colors<'_>) {
    use glam::{Mat3, Mat4, Vec3, Vec4};
    let mv = Mat4::from_cols_array_2d(&u.model_view);
    let nm = Mat3::from_cols_array_2d(&u.normal_matrix);
    let lp = Vec4::from_array(u.light_position);
    let (a, d, s) = (
        Vec3::from(u.ambient),
        Vec3::from(u.diffuse),
        Vec3::from(u.specular),
    );
    for i in 0..v.len() {
        let p = mv.transform_point3(Vec3::new(v.px[i], v.py[i], v.pz[i]));
        let l = (lp.truncate() - lp.w * p).normalize_or_zero();
        let e = (-p).normalize_or_zero();
        let n = (nm * Vec3::new(v.nx[i], v.ny[i], v.nz[i])).normalize_or_zero();
        let nl = n.dot(l);
        let h = l + e;
        let spec = if nl > 0.0 && n.dot(e) > 0.0 && h.length_squared() > 1e-12 {
            let nh = n.dot(h.normalize()).clamp(0.0, 1.0);
            if u.shininess == 0.0 {
                1.0
            } else {
                nh.powf(u.shininess)
            }
        } else {
            0.0
        };
        let c = a + d * nl.max(0.0) + s * spec;
        out.r[i] = c.x;
        out.g[i] = c.y;
        out.b[i] = c.z;
    }
}

/// Reference values of the batch's inputs through the f64 model.
pub fn shade_f64(
    light: &Light<f64>,
    material: &Material<f64>,
    model_view: &M4<f64>,
    v: Vertices<'_>,
) -> Vec<[f64; 3]> {
    use crate::linalg::{v3, v4};
    let u = crate::robust::VertexUniforms::new(*light, material, *model_view);
    (0..v.len())
        .map(|i| {
            let c = crate::robust::vertex(
                crate::model::Reflection::BlinnPhong,
                &u,
                v4(v.px[i] as f64, v.py[i] as f64, v.pz[i] as f64, 1.0),
                v3(v.nx[i] as f64, v.ny[i] as f64, v.nz[i] as f64),
            );
            [c.x, c.y, c.z]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pow01_matches_powf_and_defines_the_edges() {
        for y in [0.5f32, 1.0, 10.0, 100.0, 1000.0] {
            let mut worst = 0f64;
            for i in 1..1000 {
                let x = i as f32 / 1000.0;
                let exact = (x as f64).powf(y as f64);
                if exact < 1e-30 {
                    continue;
                }
                worst = worst.max(((pow01(x, y) as f64 - exact) / exact).abs());
            }
            // f32 rounds y * log2(x) to a relative 6e-8, which the exponent multiplies.
            let bound = 1e-6 + 2e-6 * y as f64;
            assert!(
                worst < bound,
                "y = {y}: worst relative error {worst} over {bound}"
            );
        }
        assert_eq!(pow01(0.0, 0.0), 1.0);
        assert_eq!(pow01(0.0, 5.0), 0.0);
        assert_eq!(
            pow01(0.99, 1e4),
            0.0,
            "0.99^1e4 = 2e-44 is a denormal: flushed"
        );
        assert!(pow01(0.99, 1e4).is_normal() || pow01(0.99, 1e4) == 0.0);
        assert_eq!(pow01(1.0, 1e5), 1.0);
    }

    #[test]
    fn lengths_must_match() {
        let a = [0f32; 3];
        let b = [0f32; 2];
        let (mut r, mut g, mut bl) = ([0f32; 3], [0f32; 3], [0f32; 3]);
        let u = Uniforms {
            model_view: [[0.0; 4]; 4],
            normal_matrix: [[0.0; 3]; 3],
            light_position: [0.0; 4],
            ambient: [0.0; 3],
            diffuse: [0.0; 3],
            specular: [0.0; 3],
            shininess: 1.0,
        };
        let v = Vertices {
            px: &a,
            py: &a,
            pz: &b,
            nx: &a,
            ny: &a,
            nz: &a,
        };
        assert_eq!(
            shade(
                &u,
                v,
                Colors {
                    r: &mut r,
                    g: &mut g,
                    b: &mut bl
                },
                1
            ),
            Err(BatchError::Lengths)
        );
    }
}
