//! The lecture's lighting model: lights, materials, their products, Phong and Blinn-Phong.
//! [`lecture`] computes it operation for operation as the lecture's shader does; [`robust`]
//! is defined for every finite input.

use std::fmt;

use crate::linalg::{v3, v4, M3, M4, V3, V4};
use crate::real::Real;

/// A spotlight's cone: the light shines along `direction` (eye space) within `cutoff`
/// radians of it, attenuated by `cos(phi)^exponent`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spot<T> {
    pub direction: V3<T>,
    /// Half-angle of the cone, radians.
    pub cutoff: T,
    pub exponent: T,
}

impl<T: Real> Spot<T> {
    /// `1 - cos(cutoff)`, without cancellation: `2 sin^2(cutoff / 2)`, what the cone test
    /// compares `1 - cos(phi)` with.
    pub fn one_minus_cos_cutoff(&self) -> T {
        let s = (self.cutoff * T::HALF).sin();
        T::TWO * s * s
    }
}

/// A light as the lecture specifies it: RGBA components and a homogeneous position in eye
/// coordinates (w = 1 a point light, w = 0 a directional light shining from `xyz`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light<T> {
    pub ambient: V4<T>,
    pub diffuse: V4<T>,
    pub specular: V4<T>,
    pub position: V4<T>,
    pub spot: Option<Spot<T>>,
    /// Distance attenuation `1 / (c + l d + q d^2)` for point lights: `(c, l, q)`.
    pub attenuation: Option<V3<T>>,
}

/// A material: RGBA reflectivities and the specular exponent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material<T> {
    pub ambient: V4<T>,
    pub diffuse: V4<T>,
    pub specular: V4<T>,
    pub shininess: T,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialError {
    /// Shininess is negative or not finite: `pow(x, s)` with `s < 0` is infinite at `x = 0`.
    Shininess(f64),
    /// A colour component is not finite.
    Colour,
}

impl fmt::Display for MaterialError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MaterialError::Shininess(s) => {
                write!(f, "shininess must be finite and at least 0, found {s}")
            }
            MaterialError::Colour => f.write_str("material colours must be finite"),
        }
    }
}

impl std::error::Error for MaterialError {}

impl<T: Real> Material<T> {
    /// # Errors
    /// A negative or non-finite shininess, or a non-finite colour.
    pub fn new(
        ambient: V4<T>,
        diffuse: V4<T>,
        specular: V4<T>,
        shininess: T,
    ) -> Result<Self, MaterialError> {
        if !(shininess >= T::ZERO) || !shininess.is_finite() {
            return Err(MaterialError::Shininess(shininess.to_f64()));
        }
        if !(ambient.is_finite() && diffuse.is_finite() && specular.is_finite()) {
            return Err(MaterialError::Colour);
        }
        Ok(Material {
            ambient,
            diffuse,
            specular,
            shininess,
        })
    }
}

/// The light-times-material products the shaders take: `AmbientProduct = ka * Ia`, ...
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Products<T> {
    pub ambient: V4<T>,
    pub diffuse: V4<T>,
    pub specular: V4<T>,
}

impl<T: Real> Products<T> {
    pub fn of(light: &Light<T>, material: &Material<T>) -> Self {
        Products {
            ambient: light.ambient.mul_elem(material.ambient),
            diffuse: light.diffuse.mul_elem(material.diffuse),
            specular: light.specular.mul_elem(material.specular),
        }
    }

    pub fn cast<U: Real>(&self) -> Products<U> {
        Products {
            ambient: self.ambient.cast(),
            diffuse: self.diffuse.cast(),
            specular: self.specular.cast(),
        }
    }
}

/// Which specular term.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reflection {
    /// `ks Is (v.r)^alpha`, `r = 2 (l.n) n - l`.
    Phong,
    /// `ks Is (n.h)^beta`, `h = (l + v) / |l + v|` (the lecture's "modified Phong").
    BlinnPhong,
}

/// The lecture vertex shader's uniforms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Uniforms<T> {
    pub products: Products<T>,
    pub model_view: M4<T>,
    pub projection: M4<T>,
    /// Eye coordinates.
    pub light_position: V4<T>,
    pub shininess: T,
}

impl<T: Real> Uniforms<T> {
    pub fn cast<U: Real>(&self) -> Uniforms<U> {
        Uniforms {
            products: self.products.cast(),
            model_view: self.model_view.cast(),
            projection: self.projection.cast(),
            light_position: self.light_position.cast(),
            shininess: U::from_f64(self.shininess.to_f64()),
        }
    }
}

/// `pow` as a GPU may compute it, `exp2(y * log2(x))`: NaN at `(0, 0)` and for `x < 0`.
pub fn gpu_pow<T: Real>(x: T, y: T) -> T {
    (y * x.log2()).exp2()
}

/// The lecture's shaders, operation for operation. Where the lecture's GLSL is undefined on a
/// GPU (`normalize(0)`, `pow(0, 0)`) these give what the CPU computes; compare them with the
/// GPU only where they are defined.
pub mod lecture {
    use super::*;

    /// The vectors the lecture's vertex shader computes, for measuring their error.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Vectors<T> {
        /// `(ModelView * vPosition).xyz`
        pub pos: V3<T>,
        /// `normalize(LightPosition.xyz - pos)`
        pub l: V3<T>,
        /// `normalize(-pos)`
        pub e: V3<T>,
        /// `normalize(L + E)`
        pub h: V3<T>,
        /// `normalize(ModelView * vec4(vNormal, 0.0)).xyz`
        pub n: V3<T>,
    }

    pub fn vectors<T: Real>(u: &Uniforms<T>, position: V4<T>, normal: V3<T>) -> Vectors<T> {
        let pos = (u.model_view * position).xyz();
        let l = (u.light_position.xyz() - pos).normalize();
        let e = (-pos).normalize();
        let h = (l + e).normalize();
        let n = (u.model_view * normal.extend(T::ZERO)).normalize().xyz();
        Vectors { pos, l, e, h, n }
    }

    fn finish<T: Real>(u: &Uniforms<T>, v: &Vectors<T>, cos_phi: T) -> V4<T> {
        let ambient = u.products.ambient;
        let cos_theta = v.l.dot(v.n).max_nan(T::ZERO);
        let diffuse = u.products.diffuse * cos_theta;
        let mut specular = u.products.specular * cos_phi;
        if v.l.dot(v.n) < T::ZERO {
            specular = v4(T::ZERO, T::ZERO, T::ZERO, T::ONE);
        }
        let mut color = ambient + diffuse + specular;
        color.w = T::ONE;
        color
    }

    /// The lecture's per-vertex Blinn-Phong vertex shader: the colour it outputs.
    pub fn blinn_vertex<T: Real>(u: &Uniforms<T>, position: V4<T>, normal: V3<T>) -> V4<T> {
        let v = vectors(u, position, normal);
        let cos_phi = v.n.dot(v.h).max_nan(T::ZERO).powf(u.shininess);
        finish(u, &v, cos_phi)
    }

    /// The original Phong model in the lecture's style: `R = 2 (L.N) N - L`,
    /// `pow(max(dot(R, E), 0), Shininess)`.
    pub fn phong_vertex<T: Real>(u: &Uniforms<T>, position: V4<T>, normal: V3<T>) -> V4<T> {
        let v = vectors(u, position, normal);
        let r = v.n * (T::TWO * v.l.dot(v.n)) - v.l;
        let cos_phi = r.dot(v.e).max_nan(T::ZERO).powf(u.shininess);
        finish(u, &v, cos_phi)
    }

    /// The per-vertex colour under either model.
    pub fn vertex<T: Real>(
        model: Reflection,
        u: &Uniforms<T>,
        position: V4<T>,
        normal: V3<T>,
    ) -> V4<T> {
        match model {
            Reflection::Phong => phong_vertex(u, position, normal),
            Reflection::BlinnPhong => blinn_vertex(u, position, normal),
        }
    }
}

/// The model defined for every finite input. Each choice, and why:
///
/// - **Normalization**: [`V3::normalize_or`], scaled by the largest component first (no
///   overflow or underflow of `dot(v, v)`), with an explicit fallback for a zero or
///   non-finite vector: `v = (0, 0, 1)` at the eye, and no diffuse or specular light for a
///   degenerate normal or light vector.
/// - **Light vector**: `l = normalize(L.xyz - L.w * P)`, right for points (w = 1) and
///   directions (w = 0); the lecture's `L.xyz - P` is wrong for w = 0.
/// - **Normals**: transformed by the cofactor matrix of ModelView's upper 3x3 (proportional to
///   the inverse-transpose, and still right when the matrix is singular), then renormalized;
///   the lecture's `ModelView * vec4(n, 0)` is wrong under non-uniform scale.
/// - **Boundary at n.l = 0**: light (diffuse and specular) only where `n.l > 0` (strict): at
///   exactly 0 both terms are 0, the same on CPU and GPU.
/// - **Specular gate**: also `n.v > 0` (the viewer on the lit side) and, for Blinn-Phong,
///   `|l + v|^2 > 1e-12` (light not opposite the viewer, where h is undefined).
/// - **pow**: only of a base clamped to [0, 1]; `pow(x, 0) = 1` (shininess 0 is a constant
///   specular term where lit); shininess below 0 is rejected by [`Material::new`].
/// - **Spotlight**: inside the cone when the angle to the axis is at most `cutoff`, compared
///   as `|(-l) - d|^2 / 2 = 1 - cos(phi)` against `2 sin^2(cutoff / 2)` (no cancellation for
///   tiny cones), attenuated by `max(cos(phi), 0)^exponent`.
/// - **Colour**: alpha is 1, as the lecture's shader forces; channels are not clamped
///   ([`saturate`] clamps, as a Unorm target does).
pub mod robust {
    use super::*;

    /// What the model needs of a shaded point: eye-space position and (unnormalized) normal.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Surface<T> {
        pub position: V3<T>,
        pub normal: V3<T>,
    }

    /// The factors of the three terms, and the colour.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Terms<T> {
        /// `max(n.l, 0)`, 0 where unlit.
        pub diffuse: T,
        /// `S`: `(n.h)^beta` or `(v.r)^alpha`, 0 where gated off.
        pub specular: T,
        /// Spotlight and distance attenuation, 1 without them.
        pub attenuation: T,
        pub color: V4<T>,
    }

    /// How close a point is to the places where the model changes abruptly, for excluding
    /// ill-conditioned pixels from comparisons (docs/numerics.md section 2).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Conditioning<T> {
        pub n_dot_l: T,
        /// `1 + l.v`: 0 when the light is opposite the viewer.
        pub one_plus_l_dot_v: T,
        /// `(1 - cos(cutoff)) - (1 - cos(phi))` (positive inside the cone, computed without
        /// cancellation), `None` without a spotlight.
        pub spot_margin: Option<T>,
    }

    /// The normal matrix: the cofactor matrix of ModelView's upper 3x3.
    pub fn normal_matrix<T: Real>(model_view: &M4<T>) -> M3<T> {
        model_view.upper3().cofactor()
    }

    /// The light vector `normalize(L.xyz - L.w * P)`, or `None` at the light.
    pub fn light_vector<T: Real>(light: &Light<T>, p: V3<T>) -> Option<V3<T>> {
        let d = light.position.xyz() - p * light.position.w;
        let l = d.normalize_or(V3::splat(T::ZERO));
        (l != V3::splat(T::ZERO)).then_some(l)
    }

    pub fn view_vector<T: Real>(p: V3<T>) -> V3<T> {
        (-p).normalize_or(v3(T::ZERO, T::ZERO, T::ONE))
    }

    /// `1 - cos(angle(a, b))` for unit vectors, without cancellation: `|a - b|^2 / 2`.
    pub fn one_minus_cos<T: Real>(a: V3<T>, b: V3<T>) -> T {
        let d = a - b;
        d.dot(d) * T::HALF
    }

    fn spot_factor<T: Real>(spot: &Spot<T>, l: V3<T>) -> T {
        let d = spot.direction.normalize_or(V3::splat(T::ZERO));
        let inside = one_minus_cos(-l, d) <= spot.one_minus_cos_cutoff();
        if !inside {
            return T::ZERO;
        }
        let cos_phi = (-l).dot(d).clamp_nan(T::ZERO, T::ONE);
        pow01(cos_phi, spot.exponent)
    }

    /// `x^e` for `x` in [0, 1] and `e >= 0`, with `x^0 = 1`.
    pub fn pow01<T: Real>(x: T, e: T) -> T {
        if e == T::ZERO {
            T::ONE
        } else if x <= T::ZERO {
            T::ZERO
        } else {
            x.powf(e)
        }
    }

    pub fn conditioning<T: Real>(light: &Light<T>, s: Surface<T>) -> Conditioning<T> {
        let n = s.normal.normalize_or(V3::splat(T::ZERO));
        let l = light_vector(light, s.position).unwrap_or(V3::splat(T::ZERO));
        let v = view_vector(s.position);
        Conditioning {
            n_dot_l: n.dot(l),
            one_plus_l_dot_v: T::ONE + l.dot(v),
            spot_margin: light.spot.map(|sp| {
                let d = sp.direction.normalize_or(V3::splat(T::ZERO));
                sp.one_minus_cos_cutoff() - one_minus_cos(-l, d)
            }),
        }
    }

    /// Shades one point.
    pub fn shade<T: Real>(
        model: Reflection,
        light: &Light<T>,
        products: &Products<T>,
        shininess: T,
        s: Surface<T>,
    ) -> Terms<T> {
        let ambient = products.ambient;
        let unlit = |ambient: V4<T>| Terms {
            diffuse: T::ZERO,
            specular: T::ZERO,
            attenuation: T::ZERO,
            color: v4(ambient.x, ambient.y, ambient.z, T::ONE),
        };
        let n = s.normal.normalize_or(V3::splat(T::ZERO));
        let Some(l) = light_vector(light, s.position) else {
            return unlit(ambient);
        };
        let nl = n.dot(l);
        if !(nl > T::ZERO) {
            return unlit(ambient);
        }
        let v = view_vector(s.position);
        let nv = n.dot(v);
        let specular = if !(nv > T::ZERO) {
            T::ZERO
        } else {
            match model {
                Reflection::BlinnPhong => {
                    let h = l + v;
                    if h.dot(h) > T::from_f64(1e-12) {
                        let h = h.normalize_or(n);
                        pow01(n.dot(h).clamp_nan(T::ZERO, T::ONE), shininess)
                    } else {
                        T::ZERO
                    }
                }
                Reflection::Phong => {
                    let r = n * (T::TWO * nl) - l;
                    pow01(v.dot(r).clamp_nan(T::ZERO, T::ONE), shininess)
                }
            }
        };
        let mut attenuation = T::ONE;
        if let Some(spot) = &light.spot {
            attenuation *= spot_factor(spot, l);
        }
        if let (Some(k), true) = (light.attenuation, light.position.w != T::ZERO) {
            let d = (light.position.xyz() * (T::ONE / light.position.w) - s.position).length();
            let denom = k.x + k.y * d + k.z * d * d;
            if denom > T::ZERO {
                attenuation *= T::ONE / denom;
            }
        }
        let lit =
            products.diffuse * (nl * attenuation) + products.specular * (specular * attenuation);
        let c = ambient + lit;
        Terms {
            diffuse: nl,
            specular,
            attenuation,
            color: v4(c.x, c.y, c.z, T::ONE),
        }
    }

    /// Uniforms of glint's robust per-vertex shader: the lecture's, plus the normal matrix and
    /// a full light (spotlight, attenuation).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct VertexUniforms<T> {
        pub light: Light<T>,
        pub products: Products<T>,
        pub model_view: M4<T>,
        pub normal_matrix: M3<T>,
        pub shininess: T,
    }

    impl<T: Real> VertexUniforms<T> {
        pub fn new(light: Light<T>, material: &Material<T>, model_view: M4<T>) -> Self {
            VertexUniforms {
                products: Products::of(&light, material),
                light,
                normal_matrix: normal_matrix(&model_view),
                model_view,
                shininess: material.shininess,
            }
        }
    }

    /// The eye-space surface of a vertex.
    pub fn surface<T: Real>(u: &VertexUniforms<T>, position: V4<T>, normal: V3<T>) -> Surface<T> {
        let p = u.model_view * position;
        let p = if p.w != T::ZERO && p.w != T::ONE {
            p.xyz() * (T::ONE / p.w)
        } else {
            p.xyz()
        };
        Surface {
            position: p,
            normal: u.normal_matrix * normal,
        }
    }

    /// The per-vertex colour.
    pub fn vertex<T: Real>(
        model: Reflection,
        u: &VertexUniforms<T>,
        position: V4<T>,
        normal: V3<T>,
    ) -> V4<T> {
        shade(
            model,
            &u.light,
            &u.products,
            u.shininess,
            surface(u, position, normal),
        )
        .color
    }
}

/// Clamps each channel to [0, 1], as a Unorm render target does.
pub fn saturate<T: Real>(c: V4<T>) -> V4<T> {
    v4(
        c.x.clamp_nan(T::ZERO, T::ONE),
        c.y.clamp_nan(T::ZERO, T::ONE),
        c.z.clamp_nan(T::ZERO, T::ONE),
        c.w.clamp_nan(T::ZERO, T::ONE),
    )
}

/// The sRGB transfer function (linear to encoded), as an `*Srgb` target applies it.
pub fn srgb_encode<T: Real>(x: T) -> T {
    let x = x.clamp_nan(T::ZERO, T::ONE);
    if x <= T::from_f64(0.003_130_8) {
        x * T::from_f64(12.92)
    } else {
        T::from_f64(1.055) * x.powf(T::from_f64(1.0 / 2.4)) - T::from_f64(0.055)
    }
}
