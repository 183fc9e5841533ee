//! Meshes: positions (homogeneous, w = 1), unit normals, texture coordinates where the mesh
//! has them, triangle indices.

/// Positions, normals, texture coordinates and counter-clockwise triangles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    pub positions: Vec<[f32; 4]>,
    pub normals: Vec<[f32; 3]>,
    /// One `(u, v)` per vertex, `v = 0` at the top of the image (wgpu's and the image files'
    /// row order), or empty: the icosphere, and an OBJ file without `vt` lines.
    pub uvs: Vec<[f32; 2]>,
    pub indices: Vec<u32>,
}

/// The same surface with one normal per triangle (Newell's method, in f64) and no shared
/// vertices: the faceted baseline whose normal error falls as O(h). A degenerate triangle keeps
/// its first vertex's normal.
pub fn faceted(m: &MeshData) -> MeshData {
    use glint_lighting::{linalg::v3, newell::newell_normal};
    let mut out = MeshData::default();
    for t in m.indices.chunks_exact(3) {
        let p = |i: u32| {
            let v = m.positions[i as usize];
            v3(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))
        };
        let n = newell_normal(&[p(t[0]), p(t[1]), p(t[2])]).map_or(m.normals[t[0] as usize], |n| {
            [n.x as f32, n.y as f32, n.z as f32]
        });
        for &i in t {
            out.indices.push(out.positions.len() as u32);
            out.positions.push(m.positions[i as usize]);
            out.normals.push(n);
            if let Some(uv) = m.uvs.get(i as usize) {
                out.uvs.push(*uv);
            }
        }
    }
    out
}

/// A unit UV sphere: `lat` rings of latitude, `lon` segments of longitude, the poles shared;
/// `u` along the longitude, `v` from the north pole (0) to the south pole (1).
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
            m.uvs.push([j as f32 / lon as f32, i as f32 / lat as f32]);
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

fn push(m: &mut MeshData, p: glam::Vec3, n: glam::Vec3) -> u32 {
    m.positions.push([p.x, p.y, p.z, 1.0]);
    m.normals.push(n.to_array());
    m.positions.len() as u32 - 1
}

/// A unit icosphere: an icosahedron subdivided `subdivisions` times, projected to the sphere.
pub fn icosphere(subdivisions: u32) -> MeshData {
    let t = (1.0 + 5f32.sqrt()) / 2.0;
    let mut verts: Vec<glam::Vec3> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| glam::Vec3::new(x, y, z).normalize())
    .collect();
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..subdivisions.min(6) {
        let mut cache = std::collections::HashMap::new();
        let mut mid = |a: u32, b: u32, verts: &mut Vec<glam::Vec3>| {
            *cache.entry((a.min(b), a.max(b))).or_insert_with(|| {
                verts.push(((verts[a as usize] + verts[b as usize]) * 0.5).normalize());
                verts.len() as u32 - 1
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for [a, b, c] in faces {
            let (ab, bc, ca) = (
                mid(a, b, &mut verts),
                mid(b, c, &mut verts),
                mid(c, a, &mut verts),
            );
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    let mut m = MeshData::default();
    for v in &verts {
        push(&mut m, *v, *v);
    }
    m.indices = faces.into_iter().flatten().collect();
    m
}

/// A torus about the y axis: `major` radius to the tube's centre, `minor` the tube's; `u`
/// around the axis, `v` around the tube.
pub fn torus(major: f32, minor: f32, rings: u32, segments: u32) -> MeshData {
    let (rings, segments) = (rings.max(3), segments.max(3));
    let mut m = MeshData::default();
    for i in 0..=rings {
        let u = i as f32 / rings as f32 * std::f32::consts::TAU;
        for j in 0..=segments {
            let v = j as f32 / segments as f32 * std::f32::consts::TAU;
            let centre = glam::Vec3::new(u.cos(), 0.0, -u.sin()) * major;
            let n = glam::Vec3::new(v.cos() * u.cos(), v.sin(), -v.cos() * u.sin());
            push(&mut m, centre + n * minor, n);
            m.uvs
                .push([i as f32 / rings as f32, j as f32 / segments as f32]);
        }
    }
    let row = segments + 1;
    for i in 0..rings {
        for j in 0..segments {
            let (a, b, c, d) = (
                i * row + j,
                i * row + j + 1,
                (i + 1) * row + j,
                (i + 1) * row + j + 1,
            );
            m.indices.extend([a, c, b, b, c, d]);
        }
    }
    m
}

/// A cube from -1 to 1, four vertices a face with the face's normal; each face holds the
/// whole texture once.
pub fn cube() -> MeshData {
    let mut m = MeshData::default();
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let mut n = glam::Vec3::ZERO;
            n[axis] = sign;
            let u = glam::Vec3::new(n.y.abs() + n.z.abs(), n.x.abs(), 0.0).normalize()
                * if sign > 0.0 { 1.0 } else { -1.0 };
            let u = if axis == 2 { glam::Vec3::X * sign } else { u };
            let v = n.cross(u);
            let base = m.positions.len() as u32;
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                push(&mut m, n + u * a + v * b, n);
                m.uvs.push([(a + 1.0) * 0.5, (1.0 - b) * 0.5]);
            }
            m.indices
                .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    m
}

/// A flat polygon, its normal from Newell's method, triangulated as a fan from its first
/// vertex (right for convex polygons and for any polygon every vertex of which the first one
/// sees, such as the concave one in `scenes/polygon.toml`). Texture coordinates project it onto
/// the plane of the two axes its normal is least along, its bounding box onto the unit square.
///
/// # Errors
/// A degenerate polygon (no normal).
pub fn polygon(points: &[[f32; 3]]) -> Result<MeshData, String> {
    use glint_lighting::linalg::v3;
    let poly: Vec<_> = points.iter().map(|p| v3(p[0], p[1], p[2])).collect();
    let n = glint_lighting::newell_normal(&poly)
        .ok_or("the polygon is degenerate: it has no normal")?;
    let n = glam::Vec3::new(n.x, n.y, n.z);
    let mut m = MeshData::default();
    let drop = if n.x.abs() >= n.y.abs() && n.x.abs() >= n.z.abs() {
        0
    } else if n.y.abs() >= n.z.abs() {
        1
    } else {
        2
    };
    let (a, b) = match drop {
        0 => (2, 1),
        1 => (0, 2),
        _ => (0, 1),
    };
    // The bounding box in the two axes, once.
    let range = |k: usize| {
        let (lo, hi) = points
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[k]), hi.max(p[k]))
            });
        (lo, hi, (hi - lo).max(f32::MIN_POSITIVE))
    };
    let ((a_lo, _, a_span), (_, b_hi, b_span)) = (range(a), range(b));
    for p in points {
        push(&mut m, glam::Vec3::from_array(*p), n);
        m.uvs.push([(p[a] - a_lo) / a_span, (b_hi - p[b]) / b_span]);
    }
    for i in 1..points.len().saturating_sub(1) as u32 {
        m.indices.extend([0, i, i + 1]);
    }
    Ok(m)
}

/// A Wavefront OBJ file's triangles, merged; vertex normals generated (area-weighted) where
/// the file has none; texture coordinates where every model of the file has them (`vt`, its
/// `v` flipped: OBJ's `v = 0` is the image's bottom row).
///
/// # Errors
/// The file does not load or has no triangles.
pub fn load_obj(path: &std::path::Path) -> Result<MeshData, String> {
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let (models, _) =
        tobj::load_obj(path, &opts).map_err(|e| format!("cannot load the OBJ file: {e}"))?;
    let mut m = MeshData::default();
    let textured = models.iter().all(|model| {
        model.mesh.texcoords.len() / 2 == model.mesh.positions.len() / 3
            && !model.mesh.texcoords.is_empty()
    });
    for model in models {
        let mesh = model.mesh;
        let base = m.positions.len() as u32;
        let count = mesh.positions.len() / 3;
        let positions: Vec<glint_lighting::V3<f32>> = (0..count)
            .map(|i| {
                glint_lighting::linalg::v3(
                    mesh.positions[3 * i],
                    mesh.positions[3 * i + 1],
                    mesh.positions[3 * i + 2],
                )
            })
            .collect();
        let normals: Vec<[f32; 3]> = if mesh.normals.len() == mesh.positions.len() {
            (0..count)
                .map(|i| {
                    [
                        mesh.normals[3 * i],
                        mesh.normals[3 * i + 1],
                        mesh.normals[3 * i + 2],
                    ]
                })
                .collect()
        } else {
            let tris: Vec<[u32; 3]> = mesh
                .indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect();
            glint_lighting::vertex_normals(&positions, &tris)
                .iter()
                .map(|n| n.to_array())
                .collect()
        };
        for (p, n) in positions.iter().zip(normals) {
            m.positions.push([p.x, p.y, p.z, 1.0]);
            m.normals.push(n);
        }
        if textured {
            m.uvs
                .extend(mesh.texcoords.chunks_exact(2).map(|t| [t[0], 1.0 - t[1]]));
        }
        m.indices.extend(mesh.indices.iter().map(|i| base + i));
    }
    if m.indices.is_empty() {
        return Err("the OBJ file has no faces".into());
    }
    Ok(m)
}

#[cfg(test)]
mod more_tests {
    use super::*;

    #[test]
    fn faceted_normals_are_perpendicular_to_their_triangle_and_outward() {
        let m = faceted(&uv_sphere(6, 10));
        assert_eq!(m.positions.len(), m.indices.len());
        assert_eq!(m.indices.len(), uv_sphere(6, 10).indices.len());
        for t in m.indices.chunks_exact(3) {
            let p = |i: u32| {
                let v = m.positions[i as usize];
                glam::Vec3::new(v[0], v[1], v[2])
            };
            let n = glam::Vec3::from(m.normals[t[0] as usize]);
            assert_eq!(m.normals[t[1] as usize], m.normals[t[0] as usize]);
            assert_eq!(m.normals[t[2] as usize], m.normals[t[0] as usize]);
            assert!((n.length() - 1.0).abs() < 1e-5);
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            assert!(n.dot(b - a).abs() < 1e-5 && n.dot(c - a).abs() < 1e-5);
            assert!(n.dot(a + b + c) > 0.0, "points inward");
        }
    }

    fn outward(m: &MeshData) -> bool {
        m.indices.chunks_exact(3).all(|t| {
            let p = |i: u32| {
                let v = m.positions[i as usize];
                glam::Vec3::new(v[0], v[1], v[2])
            };
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            (b - a)
                .cross(c - a)
                .dot(glam::Vec3::from(m.normals[t[0] as usize]))
                > 0.0
        })
    }

    #[test]
    fn meshes_wind_counter_clockwise_along_their_normals() {
        assert!(outward(&icosphere(2)));
        assert!(outward(&torus(0.7, 0.3, 16, 8)));
        assert!(outward(&cube()));
        assert_eq!(icosphere(1).indices.len(), 20 * 4 * 3);
        assert_eq!(cube().indices.len(), 36);
    }

    #[test]
    fn polygon_normal_from_newell() {
        let m = polygon(&[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ])
        .expect("a square");
        assert_eq!(m.normals[0], [0.0, 0.0, 1.0]);
        assert!(polygon(&[[0.0; 3], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]]).is_err());
    }

    #[test]
    fn obj_without_normals_gets_vertex_normals() {
        let dir = std::env::temp_dir().join(format!("glint-obj-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let p = dir.join("quad.obj");
        std::fs::write(&p, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").expect("write");
        let m = load_obj(&p).expect("loads");
        assert_eq!(m.indices.len(), 6);
        assert!(m.normals.iter().all(|n| (n[2] - 1.0).abs() < 1e-6));
        assert!(load_obj(&dir.join("missing.obj")).is_err());
        assert!(m.uvs.is_empty());
        let p = dir.join("textured.obj");
        std::fs::write(
            &p,
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 0.25\nf 1/1 2/2 3/3\n",
        )
        .expect("write");
        let m = load_obj(&p).expect("loads");
        assert_eq!(m.uvs, [[0.0, 1.0], [1.0, 1.0], [1.0, 0.75]]);
    }

    #[test]
    fn every_textured_mesh_has_one_uv_a_vertex_in_the_unit_square() {
        let square = polygon(&[
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ])
        .expect("a square");
        assert_eq!(square.uvs, [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]]);
        for m in [
            uv_sphere(6, 10),
            torus(0.7, 0.3, 8, 6),
            cube(),
            faceted(&cube()),
            square,
        ] {
            assert_eq!(m.uvs.len(), m.positions.len());
            assert!(m
                .uvs
                .iter()
                .all(|uv| uv.iter().all(|c| (0.0..=1.0).contains(c))));
        }
        assert!(icosphere(1).uvs.is_empty());
    }
}
