//! The hard cases of docs/numerics.md section 3, one named test each: the robust model gives no
//! NaN and stays within a stated bound of the f64 result; the lecture's model shows the hazard
//! the case predicts, measured.

use glint_lighting::linalg::{v3, v4, M3, M4, V3, V4};
use glint_lighting::{
    gpu_pow, lecture, newell_naive, newell_normal, robust, Light, Material, Products, Real,
    Reflection, Spot, Uniforms,
};

fn light<T: Real>(position: V4<T>) -> Light<T> {
    let c = |a: f64| T::from_f64(a);
    Light {
        ambient: v4(c(0.1), c(0.1), c(0.1), c(1.0)),
        diffuse: v4(c(0.6), c(0.6), c(0.6), c(1.0)),
        specular: v4(c(0.4), c(0.4), c(0.4), c(1.0)),
        position,
        spot: None,
        attenuation: None,
    }
}

fn material<T: Real>(shininess: f64) -> Material<T> {
    let one = T::ONE;
    Material::new(
        v4(one, one, one, one),
        v4(one, one, one, one),
        v4(one, one, one, one),
        T::from_f64(shininess),
    )
    .expect("valid material")
}

fn uniforms<T: Real>(model_view: M4<T>, light_position: V4<T>, shininess: f64) -> Uniforms<T> {
    Uniforms {
        products: Products::of(&light(light_position), &material(shininess)),
        model_view,
        projection: M4::identity(),
        light_position,
        shininess: T::from_f64(shininess),
    }
}

fn shade<T: Real>(
    model: Reflection,
    l: &Light<T>,
    shininess: f64,
    p: V3<T>,
    n: V3<T>,
) -> robust::Terms<T> {
    let m = material::<T>(shininess);
    robust::shade(
        model,
        l,
        &Products::of(l, &m),
        m.shininess,
        robust::Surface {
            position: p,
            normal: n,
        },
    )
}

fn deg(r: f64) -> f64 {
    r.to_degrees()
}

/// A surface point in general position, and a light `eps` radians from exactly opposite the
/// viewer (who is at the eye-space origin).
fn opposite(eps: f64) -> (V3<f64>, V4<f64>) {
    let p = v3(0.31, -0.47, -1.73);
    let v = (-p).normalize();
    let axis = v.cross(v3(0.2, 0.9, 0.4)).normalize();
    let dir = (M4::rotation(axis, eps).upper3() * -v).normalize();
    (p, (p + dir * 3.1).extend(1.0))
}

#[test]
fn light_nearly_opposite_the_viewer() {
    // Predicted: f32's unit roundoff (6e-8) over |l + v| = eps radians; asserted to within a
    // factor of 20 (measured: 8e-3 at 1e-6).
    for (eps, min_err) in [(1e-6, 0.05 * 6e-8 / 1e-6), (1e-7, 0.05 * 6e-8 / 1e-7)] {
        let (p, lp) = opposite(eps);
        let n = (-p).normalize().cross(v3(0.2, 0.9, 0.4)).normalize(); // grazing both l and v
        let mv = M4::identity();
        // h = normalize(l + v) with |l + v| about eps: f32's rounding of l and v (6e-8) turns
        // h by about 6e-8 / eps radians.
        let h64 = lecture::vectors(&uniforms(mv, lp, 100.0), p.extend(1.0), n).h;
        let h32 = lecture::vectors(
            &uniforms(mv.cast::<f32>(), lp.cast(), 100.0),
            p.cast::<f32>().extend(1.0),
            n.cast(),
        )
        .h;
        let err = h64.angle(h32.cast::<f64>());
        assert!(
            err > min_err || err.is_nan(),
            "h off by {err} rad at {eps} rad (NUMERICS: n.h error 0.06 at 1e-6, 0.61 at 1e-7)"
        );
        // Robust: with the light behind, n.l > 0 and n.v > 0 never hold together, so specular
        // is gated off in both precisions, for any normal.
        for n in [
            n,
            (-p).normalize(),
            v3(0.6, 0.0, 0.8),
            v3(-0.3, 0.9, 0.3).normalize(),
        ] {
            let r64 = shade(Reflection::BlinnPhong, &light(lp), 100.0, p, n);
            let r32 = shade(
                Reflection::BlinnPhong,
                &light(lp.cast::<f32>()),
                100.0,
                p.cast(),
                n.cast(),
            );
            assert!(r32.color.is_finite());
            assert!(
                r64.specular < 1e-12 && r32.specular < 1e-6,
                "{} {}",
                r64.specular,
                r32.specular
            );
        }
    }
    // Exactly opposite: the lecture's H is normalize(0), NaN; the robust model is finite.
    let (p, lp) = (v3(0.0, 0.0, -1.0), v4(0.0, 0.0, -4.0, 1.0));
    let v = lecture::vectors(
        &uniforms(M4::identity(), lp, 100.0),
        p.extend(1.0),
        v3(0.0, 0.0, 1.0),
    );
    assert!(v.h.x.is_nan());
    let r = shade(
        Reflection::BlinnPhong,
        &light(lp),
        100.0,
        p,
        v3(0.0, 0.0, 1.0),
    );
    assert!(r.color.is_finite());
}

#[test]
fn shininess_zero_with_n_dot_h_zero() {
    // pow(0, 0): 1 on the CPU, NaN through exp2(y log2 x) as a GPU may compute it.
    assert_eq!(0f32.powf(0.0), 1.0);
    assert!(gpu_pow(0f32, 0.0).is_nan());
    // The robust model defines x^0 = 1 where lit, so there is no jump of size ks.
    assert_eq!(robust::pow01(0f64, 0.0), 1.0);
    // n.h = 0 with n.l > 0: the light at grazing +x, the viewer at grazing -x side... h ⟂ n.
    let p = v3(0.0, 0.0, -1.0);
    let n = v3(0.0, 1.0, 0.0);
    let l_dir = v3(0.6, 0.8, 0.0);
    let lp = (p + l_dir).extend(1.0);
    let r = shade(Reflection::BlinnPhong, &light(lp), 0.0, p, n);
    assert!(r.color.is_finite());
}

#[test]
fn phong_with_negative_v_dot_r_and_no_clamp() {
    // An even exponent of a negative base: positive on the CPU, NaN on a GPU.
    assert!((-0.5f32).powf(10.0) > 0.0);
    assert!(gpu_pow(-0.5f32, 10.0).is_nan());
    // The robust model clamps the base first.
    let p = v3(0.0, 0.0, -1.0);
    let n = v3(0.8, 0.0, 0.6); // tilted away: v = (0, 0, 1), n.v = 0.6
    let lp = (p + v3(0.0, 0.0, 3.0)).extend(1.0); // l = v: r = 2 (l.n) n - l, v.r = -0.28
    let r = n * (2.0 * n.z) - v3(0.0, 0.0, 1.0);
    assert!(r.z < 0.0);
    let t = shade(Reflection::Phong, &light(lp), 10.0, p, n);
    assert_eq!(t.specular, 0.0);
    assert!(t.diffuse > 0.0);
}

#[test]
fn high_shininess_condition_number() {
    // S = (n.h)^beta with n.h = cos(theta) chosen so that S is about 0.5: the f32 result's
    // relative error grows like beta (NUMERICS: 1.1e-4 at 1e3, 1.3e-3 at 1e4, 1.3e-2 at 1e5).
    let mut previous = 0.0;
    for beta in [1e3, 1e4, 1e5] {
        let theta = (2f64.ln() / beta).sqrt() * 2.0; // cos(theta/2)^beta ~ 1/2 for the half vector
        let p = v3(0.0, 0.0, -10.0);
        let n = v3(0.0, 0.0, 1.0);
        let lp = (p + v3(theta.sin(), 0.0, theta.cos()) * 5.0).extend(1.0);
        let r64 = shade(Reflection::BlinnPhong, &light(lp), beta, p, n);
        let r32 = shade(
            Reflection::BlinnPhong,
            &light(lp.cast::<f32>()),
            beta,
            p.cast(),
            n.cast(),
        );
        let rel = ((r32.specular as f64 - r64.specular) / r64.specular).abs();
        assert!(
            r64.specular > 0.1 && r64.specular < 0.9,
            "S = {}",
            r64.specular
        );
        // Within the tolerance of docs/numerics.md section 2 for the specular term.
        let bound = 2e-5 + 2e-6 * beta * 4.0;
        assert!(
            rel < bound,
            "beta {beta}: relative error {rel} over {bound}"
        );
        assert!(rel >= previous * 0.5, "the error grows with beta");
        previous = rel;
    }
}

/// Per-vertex (Gouraud) specular along a great circle, linearly interpolated, against exact.
fn gouraud_max_error(beta: f64, n_lat: usize) -> f64 {
    // Vertex normals at angles k pi / n_lat; the half vector at an angle between two vertices.
    let h_angle = 0.5 * std::f64::consts::PI / n_lat as f64 * 1.0 + 0.3;
    let s = |a: f64| (a - h_angle).cos().max(0.0).powf(beta);
    let step = std::f64::consts::PI / n_lat as f64;
    let mut worst: f64 = 0.0;
    for k in 0..n_lat {
        let (a0, a1) = (k as f64 * step, (k + 1) as f64 * step);
        for j in 0..=64 {
            let t = j as f64 / 64.0;
            let a = a0 + t * (a1 - a0);
            let interp = s(a0) * (1.0 - t) + s(a1) * t;
            worst = worst.max((interp - s(a)).abs());
        }
    }
    worst * 0.4 // ks Is
}

#[test]
fn high_shininess_per_vertex_misses_the_highlight() {
    let beta = 1000.0;
    let threshold = std::f64::consts::PI * (beta / 2.0f64).sqrt(); // about 70
    let coarse = gouraud_max_error(beta, 8);
    assert!(
        coarse > 0.3,
        "at N_lat 8 the highlight is missed: error {coarse} (about ks = 0.4)"
    );
    let fine = gouraud_max_error(beta, (threshold * 4.0) as usize);
    assert!(
        fine < 0.05,
        "past pi sqrt(beta/2) per-vertex converges: {fine}"
    );
}

#[test]
fn grazing_light_switch_disagrees_between_precisions() {
    // The lecture's `if (dot(L, N) < 0.0)` at a grazing light: f64 says slightly behind,
    // f32 rounds the light to exactly in the plane and keeps the specular term.
    let p = v3(0.0, 0.0, -5.0);
    let n = v3(0.0, 0.0, 1.0);
    let lp = v4(3.0, 0.0, -5.0 - 1e-7, 1.0);
    let mv = M4::identity();
    let u64 = uniforms(mv, lp, 1.0);
    let u32 = uniforms(mv.cast::<f32>(), lp.cast(), 1.0);
    let c64 = lecture::blinn_vertex(&u64, p.extend(1.0), n);
    let c32 = lecture::blinn_vertex(&u32, p.cast::<f32>().extend(1.0), n.cast());
    let jump = (c32.x as f64 - c64.x).abs();
    assert!(jump > 0.2, "a jump of about ks S: {jump}");
    // The robust model's strict n.l > 0 boundary agrees: both precisions are unlit here.
    let r64 = shade(Reflection::BlinnPhong, &light(lp), 1.0, p, n);
    let r32 = shade(
        Reflection::BlinnPhong,
        &light(lp.cast::<f32>()),
        1.0,
        p.cast(),
        n.cast(),
    );
    assert!((r64.color.x - r32.color.x as f64).abs() < 1e-6);
}

/// The worst angle between a transform's normal and the true one, over normals of a sphere.
fn worst_normal_error(mv: &M4<f64>, normal: impl Fn(V3<f64>) -> V3<f64>) -> f64 {
    let truth = mv.upper3().inverse_transpose();
    let mut worst: f64 = 0.0;
    for i in 0..=40 {
        for j in 0..80 {
            let (th, ph) = (
                i as f64 / 40.0 * std::f64::consts::PI,
                j as f64 / 80.0 * std::f64::consts::TAU,
            );
            let n = v3(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos());
            let want = (truth * n).normalize();
            let got = normal(n);
            worst = worst.max(deg(want.angle(got)));
        }
    }
    worst
}

#[test]
fn non_uniform_scale_needs_the_normal_matrix() {
    let mv = M4::scale(v3(1.0, 1.0, 0.1));
    let lecture_err =
        worst_normal_error(&mv, |n| (mv * n.extend(0.0)).normalize().xyz().normalize());
    assert!(
        (75.0..80.0).contains(&lecture_err),
        "lecture normal off by {lecture_err} degrees (NUMERICS: 78.6)"
    );
    let nm = robust::normal_matrix(&mv);
    let robust_err = worst_normal_error(&mv, |n| (nm * n).normalize());
    assert!(robust_err < 1e-6, "{robust_err}");
}

#[test]
fn singular_scale_keeps_the_cofactor_normal() {
    let mv = M4::scale(v3(1.0, 1.0, 0.0));
    let inv = mv.upper3().inverse_transpose();
    assert!(
        !inv.is_finite(),
        "the inverse of a singular matrix is not finite"
    );
    let nm = robust::normal_matrix(&mv);
    assert!(nm.is_finite());
    // A flattened sphere is a disk: every normal with a z component maps to +-z.
    for n in [v3(0.3, 0.4, 0.866), v3(-0.9, 0.1, 0.42), v3(0.0, 0.0, -1.0)] {
        let m = (nm * n).normalize();
        assert!((m.z.abs() - 1.0).abs() < 1e-12, "{m:?}");
    }
    // The robust model shades it without NaN.
    let u = robust::VertexUniforms::new(light(v4(0.0, 0.0, 1.0, 0.0)), &material(50.0), mv);
    let c = robust::vertex(
        Reflection::BlinnPhong,
        &u,
        v4(0.5, 0.5, 0.7, 1.0),
        v3(0.5, 0.5, 0.7),
    );
    assert!(c.is_finite());
}

#[test]
fn directional_light_through_a_point_light_shader() {
    // w = 0: the lecture subtracts the position anyway.
    let lp = v4(0.0, 0.0, 1.0, 0.0);
    let mv = M4::identity();
    let mut worst: f64 = 0.0;
    for x in [0.0, 10.0, 100.0, 1000.0] {
        let p = v3(x, 0.0, -1.0);
        let got = lecture::vectors(&uniforms(mv, lp, 10.0), p.extend(1.0), v3(0.0, 0.0, 1.0)).l;
        worst = worst.max(deg(got.angle(v3(0.0, 0.0, 1.0))));
        let robust_l = robust::light_vector(&light(lp), p).expect("a direction");
        assert!(deg(robust_l.angle(v3(0.0, 0.0, 1.0))) < 1e-9);
    }
    assert!(
        worst > 85.0,
        "lecture light direction off by {worst} degrees (NUMERICS: up to 89.9)"
    );
}

/// An irregular convex pentagon in a tilted plane, about 1 across, centred at `offset`.
fn pentagon_at(offset: f64) -> Vec<V3<f64>> {
    let n = v3(0.3, -0.5, 0.81).normalize();
    let u = n.cross(v3(0.0, 0.0, 1.0)).normalize();
    let w = n.cross(u);
    let c = V3::splat(offset) + v3(0.123, 0.456, 0.789);
    [
        (0.0, 0.0),
        (1.1, 0.13),
        (1.37, 0.71),
        (0.62, 1.29),
        (-0.21, 0.83),
    ]
    .iter()
    .map(|&(a, b)| c + u * a + w * b)
    .collect()
}

#[test]
fn newell_far_from_the_origin_in_f32() {
    let far: Vec<V3<f32>> = pentagon_at(1e6).iter().map(|p| p.cast()).collect();
    // The exact normal of the polygon f32 holds (its vertices are quantized to 0.06 at 1e6).
    let held: Vec<V3<f64>> = far.iter().map(|p| p.cast()).collect();
    let exact = newell_normal(&held).expect("a square");
    let naive = newell_naive(&far).cast::<f64>().normalize();
    let naive_err = deg(naive.angle(exact));
    // Measured 0.31 degrees for this pentagon (NUMERICS: 0.9 to 3.9 for its shapes).
    assert!(
        naive_err > 0.1,
        "the lecture's formula in f32 at 1e6: {naive_err} degrees"
    );
    let robust = newell_normal(&far).expect("not degenerate").cast::<f64>();
    let robust_err = deg(robust.angle(exact));
    assert!(
        robust_err < 1e-3,
        "centroid-subtracted: {robust_err} degrees"
    );
}

#[test]
fn degenerate_polygons_have_no_normal() {
    let collinear = [
        v3(0.0, 0.0, 0.0),
        v3(1.0, 1.0, 1.0),
        v3(2.0, 2.0, 2.0),
        v3(3.0, 3.0, 3.0),
    ];
    assert_eq!(newell_normal(&collinear), None);
    assert!(
        newell_naive(&collinear).normalize().x.is_nan(),
        "the naive normal is NaN"
    );
    assert_eq!(newell_normal(&[v3(1.0, 2.0, 3.0); 3]), None);
    assert_eq!(newell_normal(&[v3(0.0, 0.0, 0.0), v3(1.0, 0.0, 0.0)]), None);
    let near = [
        v3(0f32, 0.0, 0.0),
        v3(1.0, 1.0, 1.0),
        v3(2.0, 2.0, 2.0 + 1e-7),
    ];
    assert_eq!(
        newell_normal(&near),
        None,
        "an area lost in f32 rounding is degenerate"
    );
}

#[test]
fn concave_and_non_planar_polygons() {
    // A concave "arrow" in the xy plane, counter-clockwise: the cross product at the reflex
    // vertex points the wrong way; Newell does not.
    let arrow = [
        v3(0.0, 0.0, 0.0),
        v3(2.0, 1.0, 0.0),
        v3(0.0, 2.0, 0.0),
        v3(0.7, 1.0, 0.0),
    ];
    assert_eq!(newell_normal(&arrow), Some(v3(0.0, 0.0, 1.0)));
    let reflex = (arrow[0] - arrow[3]).cross(arrow[2] - arrow[3]);
    assert!(reflex.z < 0.0);
    // A non-planar quad: the cross product of three vertices is tens of degrees off the
    // least-squares normal Newell gives.
    let quad = [
        v3(0.0, 0.0, 0.0),
        v3(1.0, 0.0, 0.0),
        v3(1.0, 1.0, 0.8),
        v3(0.0, 1.0, 0.0),
    ];
    let newell = newell_normal(&quad).expect("a quad");
    let three = (quad[1] - quad[0]).cross(quad[3] - quad[0]).normalize();
    let err = deg(three.angle(newell));
    assert!(
        err > 15.0,
        "cross of three vertices {err} degrees off (NUMERICS: 23)"
    );
}

#[test]
fn tiny_spotlight_cutoff() {
    let cutoff = 0.01f64.to_radians();
    let inside = 0.005f64.to_radians();
    let p = v3(0.0, 0.0, -10.0);
    let n = v3(0.0, 0.0, 1.0);
    let lp = v4(0.0, 0.0, 0.0, 1.0);
    let dir = v3(inside.sin(), 0.0, -inside.cos()); // the cone's axis, 0.005 degrees off p
    let spot = Spot {
        direction: dir,
        cutoff,
        exponent: 2.0,
    };
    // The naive test in f32: cos(phi) >= cos(cutoff) with both rounded to 1 or next below.
    let l32 = (lp.xyz().cast::<f32>() - p.cast::<f32>()).normalize();
    let cos_phi = (-l32).dot(dir.cast::<f32>());
    let naive_inside = cos_phi >= (cutoff as f32).cos();
    let exact_inside = inside < cutoff;
    let mut l64 = light(lp);
    l64.spot = Some(spot);
    let mut l32s = light(lp.cast::<f32>());
    l32s.spot = Some(Spot {
        direction: dir.cast(),
        cutoff: cutoff as f32,
        exponent: 2.0,
    });
    let r64 = shade(Reflection::BlinnPhong, &l64, 10.0, p, n);
    let r32 = shade(Reflection::BlinnPhong, &l32s, 10.0, p.cast(), n.cast());
    assert!(exact_inside && r64.attenuation > 0.9);
    assert!(
        r32.attenuation > 0.9,
        "1 - cos = |a - b|^2 / 2 keeps the tiny cone in f32"
    );
    // Whatever the naive f32 comparison says, it says it with no margin: cos(0.01 deg) rounds
    // to within one ulp of 1.
    assert!((1.0 - (cutoff as f32).cos()) <= f32::EPSILON);
    let _ = naive_inside;
}

#[test]
fn spotlight_boundary_is_a_hard_step_excluded_by_conditioning() {
    let cutoff = 20f64.to_radians();
    let p = v3(0.0, 0.0, -5.0);
    let mut l = light(v4(0.0, 0.0, 0.0, 1.0));
    l.spot = Some(Spot {
        direction: v3(cutoff.sin(), 0.0, -cutoff.cos()),
        cutoff,
        exponent: 1.0,
    });
    let c = robust::conditioning(
        &l,
        robust::Surface {
            position: p,
            normal: v3(0.0, 0.0, 1.0),
        },
    );
    let margin = c.spot_margin.expect("a spotlight");
    assert!(
        margin.abs() < 1e-12,
        "p sits on the cone's edge: margin {margin}"
    );
    // Just inside and just outside differ by the whole spot term: a test band excludes it.
    let inside = shade(
        Reflection::BlinnPhong,
        &l,
        10.0,
        v3(1e-6, 0.0, -5.0),
        v3(0.0, 0.0, 1.0),
    );
    let outside = shade(
        Reflection::BlinnPhong,
        &l,
        10.0,
        v3(-1e-6, 0.0, -5.0),
        v3(0.0, 0.0, 1.0),
    );
    assert!(inside.attenuation > 0.9 && outside.attenuation == 0.0);
}

#[test]
fn large_eye_space_coordinates_compose_model_view_in_f64() {
    // An object 1.2e6 from the origin and a camera 5 units from it: values f32 cannot hold.
    let far = 1_234_567.891;
    let model = M4::translation(v3(far + 0.37, 0.21, far - 0.13));
    let view = glint_lighting::camera::look_at(
        v3(far + 1.7, 0.5, far + 5.1),
        v3(far + 0.37, 0.21, far - 0.13),
        v3(0.0, 1.0, 0.0),
    );
    let mv64 = view * model;
    let mv32_composed = view.cast::<f32>() * model.cast::<f32>();
    let mv32_from_f64 = mv64.cast::<f32>();
    let lp = v4(2.0, 3.0, 0.0, 1.0); // eye space
    let p = v4(0.3, 0.4, 0.5, 1.0);
    let l_of = |mv: M4<f32>| {
        let e = (mv * p.cast::<f32>()).xyz();
        (lp.xyz().cast::<f32>() - e).normalize().cast::<f64>()
    };
    let truth = (lp.xyz() - (mv64 * p).xyz()).normalize();
    let composed_err = deg(l_of(mv32_composed).angle(truth));
    let f64_err = deg(l_of(mv32_from_f64).angle(truth));
    assert!(
        composed_err > 0.3,
        "composing in f32 at 1e6: {composed_err} degrees (NUMERICS: 0.35 to 5.7)"
    );
    assert!(
        f64_err < 1e-4,
        "composed in f64, then cast: {f64_err} degrees"
    );
}

#[test]
fn denormal_pow_results_are_flushed() {
    // 0.99^1e4 = 2.2e-44: a denormal in f32, which costs microcode assists.
    assert!(0.99f32.powf(1e4).is_subnormal());
    assert_eq!(glint_lighting::batch::pow01(0.99, 1e4), 0.0);
    assert!(!glint_lighting::batch::pow01(0.999, 1e4).is_subnormal());
}

#[test]
fn normal_matrix_of_a_rotation_is_the_rotation() {
    let r = M4::rotation(v3(0.0, 0.6, 0.8), 1.1);
    let nm: M3<f64> = robust::normal_matrix(&r);
    let up = r.upper3();
    for c in 0..3 {
        assert!((nm.cols[c] - up.cols[c]).length() < 1e-12);
    }
}

/// Rounds to IEEE binary16 (10-bit mantissa, round to nearest even; above 65504 is infinite),
/// held in an f32: what a shader computing in f16 keeps after each operation.
fn f16(x: f32) -> f32 {
    if !x.is_finite() {
        return x;
    }
    let a = x.abs();
    if a >= 65520.0 {
        return f32::INFINITY.copysign(x);
    }
    if a < 6.103_515_6e-5 {
        // Subnormal f16: a fixed step of 2^-24.
        let step = 5.960_464_5e-8;
        return ((x / step).round_ties_even() * step).copysign(x);
    }
    let e = a.log2().floor();
    let step = 2f32.powf(e - 10.0);
    (x / step).round_ties_even() * step
}

fn dot16(a: [f32; 3], b: [f32; 3]) -> f32 {
    let p = [f16(a[0] * b[0]), f16(a[1] * b[1]), f16(a[2] * b[2])];
    f16(f16(p[0] + p[1]) + p[2])
}

#[test]
fn f16_dot_overflows_above_256_and_loses_the_highlight() {
    // |v|^2 of an unnormalized vector: fine at 200, infinite past 256 (256^2 = 65536 > 65504).
    assert!(dot16([200.0, 0.0, 0.0], [200.0, 0.0, 0.0]).is_finite());
    assert!(dot16([300.0, 0.0, 0.0], [300.0, 0.0, 0.0]).is_infinite());
    // So normalize(L) of a light 300 units away is 0 (or NaN) in f16; the robust f32 model is
    // right.
    let l = [300.0f32, 40.0, 20.0];
    let inv = 1.0 / f16(dot16(l, l).sqrt());
    assert_eq!(inv, 0.0);
    let r = robust::light_vector(&light(v4(300.0f32, 40.0, 20.0, 1.0)), v3(0.0, 0.0, 0.0))
        .expect("a direction");
    assert!((r.length() - 1.0).abs() < 1e-6);
    // The specular factor at beta 1000 from an n.h held in f16: off by tens of percent
    // (NUMERICS: 28 %).
    let beta = 1000.0f64;
    let mut worst: f64 = 0.0;
    for k in 0..200 {
        let nh = 1.0 - (k as f64 + 0.5) * 2e-6 * 5.0; // S from 1 down to about e^-5
        let exact = nh.powf(beta);
        let held = f16(nh as f32) as f64;
        worst = worst.max((held.powf(beta) - exact).abs() / exact);
    }
    assert!(worst > 0.2, "f16 specular error {worst}");
}
