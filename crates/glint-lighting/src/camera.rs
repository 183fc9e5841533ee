//! The camera and projections the lecture's `ModelView` and `Projection` uniforms assume: GL
//! conventions (right-handed eye space looking down -z, clip-space depth in [-w, w]).

use crate::linalg::{v4, M4, V3};
use crate::real::Real;

/// `LookAt(eye, at, up)`: world to eye coordinates (Angel and Shreiner's `mat.h`).
pub fn look_at<T: Real>(eye: V3<T>, at: V3<T>, up: V3<T>) -> M4<T> {
    let n = (eye - at).normalize();
    let u = up.cross(n).normalize();
    let v = n.cross(u).normalize();
    let z = T::ZERO;
    M4::from_cols(
        v4(u.x, v.x, n.x, z),
        v4(u.y, v.y, n.y, z),
        v4(u.z, v.z, n.z, z),
        v4(-u.dot(eye), -v.dot(eye), -n.dot(eye), T::ONE),
    )
}

/// `Perspective(fovy, aspect, near, far)` with `fovy` in degrees, GL depth [-w, w].
pub fn perspective<T: Real>(fovy_degrees: T, aspect: T, near: T, far: T) -> M4<T> {
    let half = fovy_degrees * T::PI / T::from_f64(360.0);
    let f = T::ONE / half.tan();
    let z = T::ZERO;
    M4::from_cols(
        v4(f / aspect, z, z, z),
        v4(z, f, z, z),
        v4(z, z, (far + near) / (near - far), -T::ONE),
        v4(z, z, T::TWO * far * near / (near - far), z),
    )
}

/// `Ortho(left, right, bottom, top, near, far)`, GL depth [-w, w].
pub fn ortho<T: Real>(left: T, right: T, bottom: T, top: T, near: T, far: T) -> M4<T> {
    let z = T::ZERO;
    M4::from_cols(
        v4(T::TWO / (right - left), z, z, z),
        v4(z, T::TWO / (top - bottom), z, z),
        v4(z, z, -T::TWO / (far - near), z),
        v4(
            -(right + left) / (right - left),
            -(top + bottom) / (top - bottom),
            -(far + near) / (far - near),
            T::ONE,
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::v3;

    #[test]
    fn look_at_puts_the_eye_at_the_origin_looking_down_minus_z() {
        let m = look_at(v3(1.0, 2.0, 3.0), v3(1.0, 2.0, 0.0), v3(0.0, 1.0, 0.0));
        let e = m.transform_point(v3(1.0, 2.0, 3.0));
        assert!(e.length() < 1e-12);
        let a = m.transform_point(v3(1.0, 2.0, 0.0));
        assert!((a - v3(0.0, 0.0, -3.0)).length() < 1e-12);
    }

    #[test]
    fn perspective_maps_near_and_far_to_gl_depth() {
        let p = perspective(60.0, 1.5, 0.5, 10.0);
        let n = p * v4(0.0, 0.0, -0.5, 1.0);
        let f = p * v4(0.0, 0.0, -10.0, 1.0);
        assert!((n.z / n.w + 1.0).abs() < 1e-12);
        assert!((f.z / f.w - 1.0).abs() < 1e-12);
        // The same as glam's GL-convention projection.
        let g = glam::dcamera::rh::proj::opengl::perspective(60f64.to_radians(), 1.5, 0.5, 10.0);
        let ours: glam::DMat4 = p.into();
        assert!(ours.abs_diff_eq(g, 1e-12));
    }

    #[test]
    fn ortho_matches_glam() {
        let ours: glam::DMat4 = ortho(-2.0, 3.0, -1.0, 4.0, 0.5, 9.0).into();
        assert!(ours.abs_diff_eq(
            glam::dcamera::rh::proj::opengl::orthographic(-2.0, 3.0, -1.0, 4.0, 0.5, 9.0),
            1e-12
        ));
    }
}
