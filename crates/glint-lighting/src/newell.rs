//! Polygon and vertex normals: Newell's method, robust far from the origin and explicit about
//! degenerate polygons.

use crate::linalg::{v3, V3};
use crate::real::Real;

/// The lecture's formula as written: `m_x = sum (y_i - y_next)(z_i + z_next)`, ... on the
/// vertices as given. Far from the origin the `(z_i + z_next)` terms cancel (f32 loses the
/// normal's direction by degrees at 1e6); kept for measuring that hazard.
pub fn newell_naive<T: Real>(poly: &[V3<T>]) -> V3<T> {
    let mut m = V3::splat(T::ZERO);
    for (i, a) in poly.iter().enumerate() {
        let b = poly[(i + 1) % poly.len()];
        m.x += (a.y - b.y) * (a.z + b.z);
        m.y += (a.z - b.z) * (a.x + b.x);
        m.z += (a.x - b.x) * (a.y + b.y);
    }
    m
}

/// Newell's area vector (twice the area times the unit normal, for a planar polygon), with the
/// centroid subtracted first so that the sums do not cancel far from the origin. Also returns
/// the sum of the terms' magnitudes, the scale of its rounding error.
fn area_vector<T: Real>(poly: &[V3<T>]) -> (V3<T>, T) {
    let n = T::from_f64(poly.len() as f64);
    let mut c = V3::splat(T::ZERO);
    for p in poly {
        c = c + *p;
    }
    c = c * (T::ONE / n);
    let mut m = V3::splat(T::ZERO);
    let mut bound = T::ZERO;
    for (i, a) in poly.iter().enumerate() {
        let a = *a - c;
        let b = poly[(i + 1) % poly.len()] - c;
        let t = v3(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
        m = m + t;
        bound += t.x.abs() + t.y.abs() + t.z.abs();
    }
    (m, bound)
}

/// The unit normal of a polygon (counter-clockwise vertices give the right-handed normal), or
/// `None` for a degenerate one: fewer than 3 vertices, collinear or coincident vertices, or an
/// area vector lost in rounding. Right for concave polygons, and the least-squares plane's
/// normal for non-planar ones.
pub fn newell_normal<T: Real>(poly: &[V3<T>]) -> Option<V3<T>> {
    if poly.len() < 3 || !poly.iter().all(|p| p.is_finite()) {
        return None;
    }
    let (m, bound) = area_vector(poly);
    let len = m.x.abs() + m.y.abs() + m.z.abs();
    // Below this the direction is rounding noise.
    if !(len > T::from_f64(64.0) * T::EPSILON * bound) {
        return None;
    }
    Some(m.normalize_or(V3::splat(T::ZERO)))
}

/// Vertex normals of a triangle mesh: the area-weighted sum of the faces' normals around each
/// vertex (the cross product of two edges is twice the area along the normal), normalized.
/// Zero-area faces add nothing; a vertex no face with area touches gets the zero vector.
pub fn vertex_normals<T: Real>(positions: &[V3<T>], triangles: &[[u32; 3]]) -> Vec<V3<T>> {
    let mut sums = vec![V3::splat(T::ZERO); positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| i as usize);
        let (Some(pa), Some(pb), Some(pc)) = (positions.get(a), positions.get(b), positions.get(c))
        else {
            continue;
        };
        let n = (*pb - *pa).cross(*pc - *pa);
        if !n.is_finite() || n == V3::splat(T::ZERO) {
            continue;
        }
        for i in [a, b, c] {
            sums[i] = sums[i] + n;
        }
    }
    sums.into_iter()
        .map(|s| s.normalize_or(V3::splat(T::ZERO)))
        .collect()
}
