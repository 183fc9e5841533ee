//! Small column-major vectors and matrices over [`Real`], as GLSL has them. Written once for
//! both precisions; `From` converts to and from glam's types.

use std::ops::{Add, Mul, Neg, Sub};

use crate::real::Real;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct V3<T> {
    pub x: T,
    pub y: T,
    pub z: T,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct V4<T> {
    pub x: T,
    pub y: T,
    pub z: T,
    pub w: T,
}

/// Column-major 3x3: `cols[c]` is column `c`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct M3<T> {
    pub cols: [V3<T>; 3],
}

/// Column-major 4x4, as GLSL's `mat4` and glam's `Mat4`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct M4<T> {
    pub cols: [V4<T>; 4],
}

pub const fn v3<T>(x: T, y: T, z: T) -> V3<T> {
    V3 { x, y, z }
}

pub const fn v4<T>(x: T, y: T, z: T, w: T) -> V4<T> {
    V4 { x, y, z, w }
}

impl<T: Real> V3<T> {
    pub fn splat(v: T) -> Self {
        v3(v, v, v)
    }

    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    pub fn cross(self, o: Self) -> Self {
        v3(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    pub fn length(self) -> T {
        self.dot(self).sqrt()
    }

    /// `v / |v|` as GLSL's `normalize` computes it: NaN for the zero vector, and inf/NaN or
    /// zero when `dot(v, v)` underflows or overflows.
    pub fn normalize(self) -> Self {
        self * (T::ONE / self.length())
    }

    /// `v / |v|`, defined everywhere: scaled by its largest component first (no overflow or
    /// underflow of the dot product), and `fallback` for a zero or non-finite vector.
    pub fn normalize_or(self, fallback: Self) -> Self {
        let m = self.x.abs().max_nan(self.y.abs()).max_nan(self.z.abs());
        if !(m > T::ZERO) || !m.is_finite() {
            return fallback;
        }
        let s = self * (T::ONE / m);
        s * (T::ONE / s.length())
    }

    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    pub fn extend(self, w: T) -> V4<T> {
        v4(self.x, self.y, self.z, w)
    }

    pub fn cast<U: Real>(self) -> V3<U> {
        v3(
            U::from_f64(self.x.to_f64()),
            U::from_f64(self.y.to_f64()),
            U::from_f64(self.z.to_f64()),
        )
    }

    /// Angle between two vectors, in radians (robust for nearly parallel vectors).
    pub fn angle(self, o: Self) -> T {
        let c = self.cross(o).length();
        let d = self.dot(o);
        T::from_f64(c.to_f64().atan2(d.to_f64()))
    }

    pub fn to_array(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }
}

impl<T: Real> V4<T> {
    pub fn xyz(self) -> V3<T> {
        v3(self.x, self.y, self.z)
    }

    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z + self.w * o.w
    }

    /// GLSL's `normalize` of a vec4.
    pub fn normalize(self) -> Self {
        self * (T::ONE / self.dot(self).sqrt())
    }

    pub fn cast<U: Real>(self) -> V4<U> {
        v4(
            U::from_f64(self.x.to_f64()),
            U::from_f64(self.y.to_f64()),
            U::from_f64(self.z.to_f64()),
            U::from_f64(self.w.to_f64()),
        )
    }

    /// Component-wise product (a light colour times a material colour).
    pub fn mul_elem(self, o: Self) -> Self {
        v4(self.x * o.x, self.y * o.y, self.z * o.z, self.w * o.w)
    }

    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite() && self.w.is_finite()
    }

    pub fn to_array(self) -> [T; 4] {
        [self.x, self.y, self.z, self.w]
    }
}

macro_rules! vec_ops {
    ($v:ident, $($f:ident),+) => {
        impl<T: Real> Add for $v<T> {
            type Output = Self;
            fn add(self, o: Self) -> Self {
                $v { $($f: self.$f + o.$f),+ }
            }
        }
        impl<T: Real> Sub for $v<T> {
            type Output = Self;
            fn sub(self, o: Self) -> Self {
                $v { $($f: self.$f - o.$f),+ }
            }
        }
        impl<T: Real> Mul<T> for $v<T> {
            type Output = Self;
            fn mul(self, s: T) -> Self {
                $v { $($f: self.$f * s),+ }
            }
        }
        impl<T: Real> Neg for $v<T> {
            type Output = Self;
            fn neg(self) -> Self {
                $v { $($f: -self.$f),+ }
            }
        }
    };
}

vec_ops!(V3, x, y, z);
vec_ops!(V4, x, y, z, w);

impl<T: Real> M3<T> {
    pub fn from_cols(a: V3<T>, b: V3<T>, c: V3<T>) -> Self {
        M3 { cols: [a, b, c] }
    }

    pub fn identity() -> Self {
        let (o, z) = (T::ONE, T::ZERO);
        Self::from_cols(v3(o, z, z), v3(z, o, z), v3(z, z, o))
    }

    pub fn diagonal(d: V3<T>) -> Self {
        let z = T::ZERO;
        Self::from_cols(v3(d.x, z, z), v3(z, d.y, z), v3(z, z, d.z))
    }

    pub fn row(&self, r: usize) -> V3<T> {
        let c = &self.cols;
        match r {
            0 => v3(c[0].x, c[1].x, c[2].x),
            1 => v3(c[0].y, c[1].y, c[2].y),
            _ => v3(c[0].z, c[1].z, c[2].z),
        }
    }

    pub fn transpose(&self) -> Self {
        Self::from_cols(self.row(0), self.row(1), self.row(2))
    }

    pub fn determinant(&self) -> T {
        let [a, b, c] = self.cols;
        a.dot(b.cross(c))
    }

    /// The cofactor matrix `[b x c, c x a, a x b]` of columns `a, b, c`: `det * inverse^T`.
    /// As a normal matrix it is right even when the matrix is singular (a flattening scale).
    pub fn cofactor(&self) -> Self {
        let [a, b, c] = self.cols;
        Self::from_cols(b.cross(c), c.cross(a), a.cross(b))
    }

    /// The inverse; non-finite when the matrix is singular.
    pub fn inverse(&self) -> Self {
        let inv_det = T::ONE / self.determinant();
        let c = self.cofactor().transpose();
        Self::from_cols(
            c.cols[0] * inv_det,
            c.cols[1] * inv_det,
            c.cols[2] * inv_det,
        )
    }

    /// The inverse-transpose: the textbook normal matrix (non-finite when singular).
    pub fn inverse_transpose(&self) -> Self {
        self.inverse().transpose()
    }

    pub fn is_finite(&self) -> bool {
        self.cols.iter().all(|c| c.is_finite())
    }

    pub fn cast<U: Real>(&self) -> M3<U> {
        M3 {
            cols: self.cols.map(|c| c.cast()),
        }
    }
}

impl<T: Real> Mul<V3<T>> for M3<T> {
    type Output = V3<T>;
    fn mul(self, v: V3<T>) -> V3<T> {
        self.cols[0] * v.x + self.cols[1] * v.y + self.cols[2] * v.z
    }
}

impl<T: Real> Mul for M3<T> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::from_cols(self * o.cols[0], self * o.cols[1], self * o.cols[2])
    }
}

impl<T: Real> M4<T> {
    pub fn from_cols(a: V4<T>, b: V4<T>, c: V4<T>, d: V4<T>) -> Self {
        M4 { cols: [a, b, c, d] }
    }

    pub fn identity() -> Self {
        let (o, z) = (T::ONE, T::ZERO);
        Self::from_cols(
            v4(o, z, z, z),
            v4(z, o, z, z),
            v4(z, z, o, z),
            v4(z, z, z, o),
        )
    }

    pub fn translation(t: V3<T>) -> Self {
        let mut m = Self::identity();
        m.cols[3] = t.extend(T::ONE);
        m
    }

    pub fn scale(s: V3<T>) -> Self {
        let z = T::ZERO;
        Self::from_cols(
            v4(s.x, z, z, z),
            v4(z, s.y, z, z),
            v4(z, z, s.z, z),
            v4(z, z, z, T::ONE),
        )
    }

    /// Rotation by `angle` radians about a unit `axis`.
    pub fn rotation(axis: V3<T>, angle: T) -> Self {
        let (s, c) = (angle.sin(), angle.cos());
        let t = T::ONE - c;
        let V3 { x, y, z } = axis;
        let zero = T::ZERO;
        Self::from_cols(
            v4(t * x * x + c, t * x * y + s * z, t * x * z - s * y, zero),
            v4(t * x * y - s * z, t * y * y + c, t * y * z + s * x, zero),
            v4(t * x * z + s * y, t * y * z - s * x, t * z * z + c, zero),
            v4(zero, zero, zero, T::ONE),
        )
    }

    /// The upper-left 3x3.
    pub fn upper3(&self) -> M3<T> {
        M3::from_cols(self.cols[0].xyz(), self.cols[1].xyz(), self.cols[2].xyz())
    }

    pub fn cast<U: Real>(&self) -> M4<U> {
        M4 {
            cols: self.cols.map(|c| c.cast()),
        }
    }

    pub fn transform_point(&self, p: V3<T>) -> V3<T> {
        (*self * p.extend(T::ONE)).xyz()
    }
}

impl<T: Real> Mul<V4<T>> for M4<T> {
    type Output = V4<T>;
    fn mul(self, v: V4<T>) -> V4<T> {
        self.cols[0] * v.x + self.cols[1] * v.y + self.cols[2] * v.z + self.cols[3] * v.w
    }
}

impl<T: Real> Mul for M4<T> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::from_cols(
            self * o.cols[0],
            self * o.cols[1],
            self * o.cols[2],
            self * o.cols[3],
        )
    }
}

macro_rules! glam_conversions {
    ($t:ty, $v3:ty, $v4:ty, $m3:ty, $m4:ty) => {
        impl From<$v3> for V3<$t> {
            fn from(v: $v3) -> Self {
                v3(v.x, v.y, v.z)
            }
        }
        impl From<V3<$t>> for $v3 {
            fn from(v: V3<$t>) -> Self {
                <$v3>::new(v.x, v.y, v.z)
            }
        }
        impl From<$v4> for V4<$t> {
            fn from(v: $v4) -> Self {
                v4(v.x, v.y, v.z, v.w)
            }
        }
        impl From<V4<$t>> for $v4 {
            fn from(v: V4<$t>) -> Self {
                <$v4>::new(v.x, v.y, v.z, v.w)
            }
        }
        impl From<$m3> for M3<$t> {
            fn from(m: $m3) -> Self {
                M3::from_cols(m.x_axis.into(), m.y_axis.into(), m.z_axis.into())
            }
        }
        impl From<M3<$t>> for $m3 {
            fn from(m: M3<$t>) -> Self {
                <$m3>::from_cols(m.cols[0].into(), m.cols[1].into(), m.cols[2].into())
            }
        }
        impl From<$m4> for M4<$t> {
            fn from(m: $m4) -> Self {
                M4::from_cols(
                    m.x_axis.into(),
                    m.y_axis.into(),
                    m.z_axis.into(),
                    m.w_axis.into(),
                )
            }
        }
        impl From<M4<$t>> for $m4 {
            fn from(m: M4<$t>) -> Self {
                <$m4>::from_cols(
                    m.cols[0].into(),
                    m.cols[1].into(),
                    m.cols[2].into(),
                    m.cols[3].into(),
                )
            }
        }
    };
}

glam_conversions!(f32, glam::Vec3, glam::Vec4, glam::Mat3, glam::Mat4);
glam_conversions!(f64, glam::DVec3, glam::DVec4, glam::DMat3, glam::DMat4);
