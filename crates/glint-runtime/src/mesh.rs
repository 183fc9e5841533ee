//! Meshes: positions (homogeneous, w = 1), unit normals, triangle indices.

/// Positions, normals and counter-clockwise triangles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    pub positions: Vec<[f32; 4]>,
    pub normals: Vec<[f32; 3]>,
    pub indices: Vec<u32>,
}

/// A unit UV sphere: `lat` rings of latitude, `lon` segments of longitude, the poles shared.
pub fn uv_sphere(lat: u32, lon: u32) -> MeshData {
    let lat = lat.max(2);
    let lon = lon.max(3);
    let mut m = MeshData::default();
    for i in 0..=lat {
        let th = i as f64 / lat as f64 * std::f64::consts::PI;
        for j in 0..=lon {
            let ph = j as f64 / lon as f64 * std::f64::consts::TAU;
            let n = [th.sin() * ph.cos(), th.cos(), -th.sin() * ph.sin()];
            m.positions
                .push([n[0] as f32, n[1] as f32, n[2] as f32, 1.0]);
            m.normals.push([n[0] as f32, n[1] as f32, n[2] as f32]);
        }
    }
    let row = lon + 1;
    for i in 0..lat {
        for j in 0..lon {
            let (a, b, c, d) = (
                i * row + j,
                i * row + j + 1,
                (i + 1) * row + j,
                (i + 1) * row + j + 1,
            );
            if i != 0 {
                m.indices.extend([a, c, b]);
            }
            if i != lat - 1 {
                m.indices.extend([b, c, d]);
            }
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_triangles_face_outward() {
        let m = uv_sphere(8, 12);
        for t in m.indices.chunks_exact(3) {
            let p = |i: u32| {
                let v = m.positions[i as usize];
                glam::Vec3::new(v[0], v[1], v[2])
            };
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let n = (b - a).cross(c - a);
            assert!(
                n.dot(a + b + c) > 0.0,
                "counter-clockwise seen from outside"
            );
        }
        assert_eq!(m.indices.len() as u32, 3 * 12 * (2 * 8 - 2));
    }
}
