//! The lecture's scene as a batch: a UV sphere lit by one point light, seen from a camera,
//! shared by the benchmark, the report example and the tests.

use crate::batch::{Uniforms, Vertices};
use crate::camera::look_at;
use crate::linalg::{v3, v4, M4};
use crate::model::{Light, Material};

/// Positions and normals of a unit UV sphere, structure of arrays.
#[derive(Clone, Debug, Default)]
pub struct SphereSoa {
    pub px: Vec<f32>,
    pub py: Vec<f32>,
    pub pz: Vec<f32>,
    pub nx: Vec<f32>,
    pub ny: Vec<f32>,
    pub nz: Vec<f32>,
}

impl SphereSoa {
    /// At least `n` vertices: rings of latitude times segments of longitude.
    pub fn with_vertices(n: usize) -> Self {
        let lat = ((n as f64 / 2.0).sqrt().ceil() as usize).max(2);
        let lon = n.div_ceil(lat).max(3);
        let mut s = SphereSoa::default();
        for i in 0..lat {
            let th = (i as f64 + 0.5) / lat as f64 * std::f64::consts::PI;
            for j in 0..lon {
                let ph = j as f64 / lon as f64 * std::f64::consts::TAU;
                let (x, y, z) = (th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin());
                for (v, c) in [
                    (&mut s.px, x),
                    (&mut s.py, y),
                    (&mut s.pz, z),
                    (&mut s.nx, x),
                    (&mut s.ny, y),
                    (&mut s.nz, z),
                ] {
                    v.push(c as f32);
                }
            }
        }
        s
    }

    pub fn vertices(&self) -> Vertices<'_> {
        Vertices {
            px: &self.px,
            py: &self.py,
            pz: &self.pz,
            nx: &self.nx,
            ny: &self.ny,
            nz: &self.nz,
        }
    }

    pub fn len(&self) -> usize {
        self.px.len()
    }

    pub fn is_empty(&self) -> bool {
        self.px.is_empty()
    }
}

/// The lecture's light and material (lecture 17's values), a camera 4 units away.
pub fn lecture_scene(shininess: f64) -> (Light<f64>, Material<f64>, M4<f64>, Uniforms) {
    let light = Light {
        ambient: v4(0.2, 0.2, 0.2, 1.0),
        diffuse: v4(1.0, 1.0, 1.0, 1.0),
        specular: v4(1.0, 1.0, 1.0, 1.0),
        position: v4(1.0, 2.0, 3.0, 1.0),
        spot: None,
        attenuation: None,
    };
    let material = Material::new(
        v4(0.2, 0.2, 0.2, 1.0),
        v4(1.0, 0.8, 0.0, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        shininess,
    )
    .expect("the lecture's material is valid");
    let mv = look_at(v3(0.5, 1.0, 4.0), v3(0.0, 0.0, 0.0), v3(0.0, 1.0, 0.0));
    let u = Uniforms::new(&light, &material, &mv);
    (light, material, mv, u)
}
