//! Hand-computed points: normal incidence, 45 degrees, light behind the surface.

use glint_lighting::linalg::{v3, v4, M4};
use glint_lighting::{lecture, robust, Light, Material, Products, Reflection, Uniforms};

fn light(position: glint_lighting::V4<f64>) -> Light<f64> {
    Light {
        ambient: v4(0.1, 0.1, 0.1, 1.0),
        diffuse: v4(0.8, 0.8, 0.8, 1.0),
        specular: v4(0.5, 0.5, 0.5, 1.0),
        position,
        spot: None,
        attenuation: None,
    }
}

fn material() -> Material<f64> {
    Material::new(
        v4(1.0, 1.0, 1.0, 1.0),
        v4(1.0, 0.5, 0.25, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        8.0,
    )
    .expect("valid")
}

/// The point (0, 0, -5) in eye space with normal +z, facing the viewer at the origin.
fn shade(model: Reflection, l: Light<f64>) -> robust::Terms<f64> {
    let p = Products::of(&l, &material());
    robust::shade(
        model,
        &l,
        &p,
        8.0,
        robust::Surface {
            position: v3(0.0, 0.0, -5.0),
            normal: v3(0.0, 0.0, 1.0),
        },
    )
}

#[test]
fn normal_incidence() {
    // Light straight in front (directional, along +z): l = v = n.
    for model in [Reflection::Phong, Reflection::BlinnPhong] {
        let t = shade(model, light(v4(0.0, 0.0, 1.0, 0.0)));
        assert!((t.diffuse - 1.0).abs() < 1e-15);
        assert!((t.specular - 1.0).abs() < 1e-15);
        // ka Ia + kd Id + ks Is, red channel: 0.1 + 0.8 + 0.5
        assert!((t.color.x - 1.4).abs() < 1e-15);
        assert!((t.color.y - (0.1 + 0.4 + 0.5)).abs() < 1e-15);
        assert_eq!(t.color.w, 1.0);
    }
}

#[test]
fn forty_five_degrees() {
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let l = light(v4(s, 0.0, s, 0.0));
    let b = shade(Reflection::BlinnPhong, l);
    assert!((b.diffuse - s).abs() < 1e-15);
    // h is halfway between l (45 degrees) and v = n: 22.5 degrees from n.
    let want = (22.5f64.to_radians().cos()).powi(8);
    assert!((b.specular - want).abs() < 1e-14, "{} {want}", b.specular);
    // Phong: r is the mirror of l, 45 degrees on the other side: v.r = cos 45.
    let p = shade(Reflection::Phong, l);
    assert!((p.specular - s.powi(8)).abs() < 1e-14);
}

#[test]
fn light_behind_the_surface() {
    let t = shade(Reflection::BlinnPhong, light(v4(0.0, 0.0, -1.0, 0.0)));
    assert_eq!((t.diffuse, t.specular), (0.0, 0.0));
    assert_eq!(t.color, v4(0.1, 0.1, 0.1, 1.0));
    // The lecture's shader: diffuse 0, specular replaced by (0, 0, 0, 1), alpha forced to 1.
    let l = light(v4(0.0, 0.0, -10.0, 1.0));
    let u = Uniforms {
        products: Products::of(&l, &material()),
        model_view: M4::identity(),
        projection: M4::identity(),
        light_position: l.position,
        shininess: 8.0,
    };
    let c = lecture::blinn_vertex(&u, v4(0.0, 0.0, -5.0, 1.0), v3(0.0, 0.0, 1.0));
    assert_eq!(c, v4(0.1, 0.1, 0.1, 1.0));
}

#[test]
fn negative_shininess_is_rejected() {
    let e = Material::new(
        v4(1.0, 1.0, 1.0, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        -1.0,
    );
    assert!(e.is_err());
    assert!(Material::new(
        v4(1.0, 1.0, 1.0, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        f64::NAN
    )
    .is_err());
}

#[test]
fn vertex_normals_are_area_weighted_and_skip_zero_area_faces() {
    use glint_lighting::vertex_normals;
    // Two faces meeting at vertex 0: one in the xy plane (area 2, normal +z) and one in the xz
    // plane (area 1, normal -y), plus degenerate faces that must add nothing.
    let p = [
        v3(0.0, 0.0, 0.0),
        v3(2.0, 0.0, 0.0),
        v3(0.0, 2.0, 0.0),
        v3(0.0, 0.0, -1.0),
        v3(5.0, 5.0, 5.0),
    ];
    let tris = [[0, 1, 2], [0, 3, 1], [0, 0, 1], [4, 4, 4]];
    let n = vertex_normals(&p, &tris);
    // Edge cross products are twice the areas: (0, 0, 4) and (0, -2, 0).
    let want = v3(0.0, -2.0, 4.0).normalize();
    assert!((n[0] - want).length() < 1e-12, "{:?}", n[0]);
    assert!((n[2] - v3(0.0, 0.0, 1.0)).length() < 1e-12);
    assert_eq!(
        n[4],
        v3(0.0, 0.0, 0.0),
        "no face with area touches vertex 4"
    );
}

#[test]
fn distance_attenuation_and_spot_exponent() {
    use glint_lighting::Spot;
    let mut l = light(v4(0.0, 0.0, 0.0, 1.0));
    l.attenuation = Some(v3(1.0, 0.5, 0.25));
    let p = Products::of(&l, &material());
    // A point 2 away straight ahead: 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3.
    let s = robust::Surface {
        position: v3(0.0, 0.0, -2.0),
        normal: v3(0.0, 0.0, 1.0),
    };
    let t = robust::shade(Reflection::BlinnPhong, &l, &p, 8.0, s);
    assert!((t.attenuation - 1.0 / 3.0).abs() < 1e-15);
    // A spotlight aimed 30 degrees off the point, cutoff 45, exponent 3: cos(30)^3.
    let a = 30f64.to_radians();
    l.attenuation = None;
    l.spot = Some(Spot {
        direction: v3(a.sin(), 0.0, -a.cos()),
        cutoff: 45f64.to_radians(),
        exponent: 3.0,
    });
    let t = robust::shade(Reflection::BlinnPhong, &l, &p, 8.0, s);
    assert!((t.attenuation - a.cos().powi(3)).abs() < 1e-12);
    // Outside the cone: nothing but ambient.
    l.spot = Some(Spot {
        direction: v3(a.sin(), 0.0, -a.cos()),
        cutoff: 20f64.to_radians(),
        exponent: 3.0,
    });
    let t = robust::shade(Reflection::BlinnPhong, &l, &p, 8.0, s);
    assert_eq!(t.attenuation, 0.0);
    assert_eq!(t.color, v4(0.1, 0.1, 0.1, 1.0));
}
