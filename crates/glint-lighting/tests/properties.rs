//! Properties over random finite inputs.

use glint_lighting::linalg::{v3, v4, V3};
use glint_lighting::{newell_normal, robust, Light, Material, Products, Reflection};
use proptest::prelude::*;

fn unit(theta: f64, phi: f64) -> V3<f64> {
    v3(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

fn light(position: glint_lighting::V4<f64>) -> Light<f64> {
    Light {
        ambient: v4(0.05, 0.1, 0.15, 1.0),
        diffuse: v4(0.9, 0.7, 0.5, 1.0),
        specular: v4(0.6, 0.6, 0.6, 1.0),
        position,
        spot: None,
        attenuation: None,
    }
}

fn material(shininess: f64) -> Material<f64> {
    Material::new(
        v4(1.0, 1.0, 1.0, 1.0),
        v4(0.8, 0.6, 0.4, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        shininess,
    )
    .expect("valid")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// Robust f32 against robust f64, per channel, within docs/numerics.md section 2's tolerance:
    /// |I32 - I64| <= 4e-6 + 2e-5 |I64| + ks Is S (2e-6 beta), away from the ill-conditioned
    /// places (|n.l|, |n.v| < 1e-4, 1 + l.v < 1e-4).
    #[test]
    fn robust_f32_is_within_tolerance_of_f64(
        px in -10.0..10.0f64, py in -10.0..10.0f64, pz in -30.0..-0.5f64,
        nt in 0.0..std::f64::consts::PI, np in 0.0..std::f64::consts::TAU,
        lx in -20.0..20.0f64, ly in -20.0..20.0f64, lz in -20.0..20.0f64,
        directional in any::<bool>(),
        beta in prop_oneof![0.0..1.0f64, 1.0..100.0f64, 100.0..2000.0f64],
        blinn in any::<bool>(),
    ) {
        let model = if blinn { Reflection::BlinnPhong } else { Reflection::Phong };
        let lp = v4(lx, ly, lz, if directional { 0.0 } else { 1.0 });
        let l64 = light(lp);
        let m64 = material(beta);
        let s64 = robust::Surface { position: v3(px, py, pz), normal: unit(nt, np) };
        let c = robust::conditioning(&l64, s64);
        let nv = s64.normal.dot(robust::view_vector(s64.position));
        prop_assume!(c.n_dot_l.abs() > 1e-4 && c.one_plus_l_dot_v > 1e-4 && nv.abs() > 1e-4);
        let r64 = robust::shade(model, &l64, &Products::of(&l64, &m64), beta, s64);
        let l32 = Light {
            ambient: l64.ambient.cast(), diffuse: l64.diffuse.cast(), specular: l64.specular.cast(),
            position: lp.cast(), spot: None, attenuation: None,
        };
        let m32 = Material::new(m64.ambient.cast(), m64.diffuse.cast(), m64.specular.cast(), beta as f32).expect("valid");
        let s32 = robust::Surface { position: s64.position.cast(), normal: s64.normal.cast() };
        let r32 = robust::shade(model, &l32, &Products::of(&l32, &m32), beta as f32, s32);
        prop_assert!(r32.color.is_finite());
        let ks_is = 0.6;
        for (a, b) in r32.color.to_array().iter().zip(r64.color.to_array()) {
            let tol = 4e-6 + 2e-5 * b.abs() + ks_is * r64.specular * (2e-6 * beta.max(1.0)) * 4.0;
            prop_assert!((*a as f64 - b).abs() <= tol, "{a} vs {b}, tolerance {tol}, S {}", r64.specular);
        }
    }

    /// Phong with exponent alpha and Blinn-Phong with beta = 4 alpha give nearly the same lobe
    /// near normal incidence: with the light within 2 degrees of the normal and alpha >= 10, the
    /// specular factors differ by at most 0.02 for any viewer in front (the light exactly along
    /// the normal gives at most 0.0142, at alpha 10 and 36 degrees; below alpha 10 the lobes
    /// part: 0.068 at alpha 1.6 and 60 degrees).
    #[test]
    fn phong_and_blinn_agree_near_normal_incidence(
        lt in 0.0..2f64, lp in 0.0..360f64,
        vt in 0.0..85f64, vp in 0.0..360f64,
        alpha in 10.0..250.0f64,
    ) {
        let n = v3(0.0, 0.0, 1.0);
        let l = unit(lt.to_radians(), lp.to_radians());
        let v = unit(vt.to_radians(), vp.to_radians());
        let p = -v * 4.0; // the viewer at the origin sees p along -v
        let light = light((p + l * 3.0).extend(1.0));
        let phong = robust::shade(Reflection::Phong, &light, &Products::of(&light, &material(alpha)), alpha, robust::Surface { position: p, normal: n });
        let blinn = robust::shade(Reflection::BlinnPhong, &light, &Products::of(&light, &material(4.0 * alpha)), 4.0 * alpha, robust::Surface { position: p, normal: n });
        prop_assert!((phong.specular - blinn.specular).abs() <= 0.02, "{} vs {}", phong.specular, blinn.specular);
    }

    /// Newell's normal equals the cross product of two edges on a planar convex polygon, and
    /// the plane's normal on a concave (star-shaped) one, in any orientation.
    #[test]
    fn newell_on_planar_polygons(
        nt in 0.0..std::f64::consts::PI, np in 0.0..std::f64::consts::TAU,
        cx in -100.0..100.0f64, cy in -100.0..100.0f64, cz in -100.0..100.0f64,
        k in 3usize..12, a in 0.5..5.0f64, b in 0.5..5.0f64,
        star in any::<bool>(),
    ) {
        let n = unit(nt, np);
        let u = n.cross(if n.z.abs() < 0.9 { v3(0.0, 0.0, 1.0) } else { v3(1.0, 0.0, 0.0) }).normalize();
        let w = n.cross(u);
        let c = v3(cx, cy, cz);
        let poly: Vec<V3<f64>> = (0..2 * k)
            .map(|i| {
                let t = i as f64 / (2 * k) as f64 * std::f64::consts::TAU;
                let r = if star && i % 2 == 1 { 0.4 } else { 1.0 };
                c + u * (a * r * t.cos()) + w * (b * r * t.sin())
            })
            .collect();
        let got = newell_normal(&poly).expect("a real polygon");
        // u x w = n, and the vertices run counter-clockwise about n.
        prop_assert!((got - n).length() < 1e-9, "{got:?} vs {n:?}");
        if !star {
            let cross = (poly[1] - poly[0]).cross(poly[2] - poly[0]).normalize();
            prop_assert!((got - cross).length() < 1e-6);
        }
    }
}
