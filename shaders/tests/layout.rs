//! Uniform layout, level 1: a table of expected offsets written from the std140 rules,
//! against the generated structs (whose compile-time asserts are level 2) and against the
//! bytes their constructors write.

use core::mem::{offset_of, size_of};

use shaders::layout::{Inner, Lone, Outer, Uniforms};

/// (GLSL member, std140 offset), by the rules: scalars align to 4, vec2 to 8, vec3 and vec4
/// to 16; arrays and matrix columns to 16 with a 16-byte stride; structs to 16, their size
/// rounded up to 16; a member after a struct starts at a multiple of 16.
const TABLE: &[(&str, usize)] = &[
    ("a3", 0),
    ("afterA3", 12), // packs into vec3's last 4 bytes
    ("b3", 16),
    ("c3", 32),    // vec3 then vec3: 16 apart
    ("w4", 48),    // float[4]: stride 16, 64 bytes
    ("uv3", 112),  // vec2[3]: stride 16, 48 bytes
    ("m2", 160),   // two columns of 16
    ("m3", 192),   // three columns of 16
    ("m32", 240),  // three columns of 16 (each a vec2)
    ("one", 288),  // struct Inner { vec2; float } is 16 bytes
    ("two", 304),  // Inner[2]: stride 16
    ("flag", 336), // bool is 4 bytes
    ("iv2", 344),  // ivec2 aligns to 8
    ("u1", 352),
    ("nested", 368), // struct Outer { vec3; Inner; float } is 48 bytes
    ("beforeLone", 416),
    ("lone", 432), // struct Lone { float } aligns to 16 and is 16 bytes
    ("afterLone", 448),
    ("lones", 464), // Lone[2]: stride 16
];

#[test]
fn generated_struct_matches_the_std140_table() {
    let got = [
        ("a3", offset_of!(Uniforms, a3)),
        ("afterA3", offset_of!(Uniforms, after_a3)),
        ("b3", offset_of!(Uniforms, b3)),
        ("c3", offset_of!(Uniforms, c3)),
        ("w4", offset_of!(Uniforms, w4)),
        ("uv3", offset_of!(Uniforms, uv3)),
        ("m2", offset_of!(Uniforms, m2)),
        ("m3", offset_of!(Uniforms, m3)),
        ("m32", offset_of!(Uniforms, m32)),
        ("one", offset_of!(Uniforms, one)),
        ("two", offset_of!(Uniforms, two)),
        ("flag", offset_of!(Uniforms, flag)),
        ("iv2", offset_of!(Uniforms, iv2)),
        ("u1", offset_of!(Uniforms, u1)),
        ("nested", offset_of!(Uniforms, nested)),
        ("beforeLone", offset_of!(Uniforms, before_lone)),
        ("lone", offset_of!(Uniforms, lone)),
        ("afterLone", offset_of!(Uniforms, after_lone)),
        ("lones", offset_of!(Uniforms, lones)),
    ];
    assert_eq!(got.as_slice(), TABLE);
    assert_eq!(size_of::<Uniforms>(), 496);
    assert_eq!(Uniforms::SIZE, 496);
    assert_eq!((offset_of!(Lone, s), size_of::<Lone>()), (0, 16));
    // Nested structs: Inner { vec2 uv @0; float w @8 } in 16; Outer { vec3 p @0; Inner @16;
    // float tail @32 } in 48.
    assert_eq!(
        (
            offset_of!(Inner, uv),
            offset_of!(Inner, w),
            size_of::<Inner>()
        ),
        (0, 8, 16)
    );
    assert_eq!(
        (
            offset_of!(Outer, p),
            offset_of!(Outer, inner),
            offset_of!(Outer, tail),
            size_of::<Outer>()
        ),
        (0, 16, 32, 48)
    );
}

fn f32_at(bytes: &[u8], offset: usize) -> f32 {
    f32::from_le_bytes(bytes[offset..offset + 4].try_into().expect("4 bytes"))
}

#[test]
fn constructor_writes_each_value_where_std140_puts_it() {
    let inner = |k: f32| Inner::new(glam::Vec2::new(k, k + 0.5), k + 0.25);
    let u = Uniforms::new(
        glam::Vec3::new(1.0, 2.0, 3.0),
        4.0,
        glam::Vec3::splat(5.0),
        glam::Vec3::splat(6.0),
        [7.0, 8.0, 9.0, 10.0],
        [
            glam::Vec2::new(11.0, 12.0),
            glam::Vec2::new(13.0, 14.0),
            glam::Vec2::new(15.0, 16.0),
        ],
        glam::Mat2::from_cols_array(&[17.0, 18.0, 19.0, 20.0]),
        glam::Mat3::from_cols_array(&[21.0, 22.0, 23.0, 24.0, 25.0, 26.0, 27.0, 28.0, 29.0]),
        [[30.0, 31.0], [32.0, 33.0], [34.0, 35.0]],
        inner(36.0),
        [inner(40.0), inner(44.0)],
        true,
        glam::IVec2::new(-1, -2),
        7,
        Outer::new(glam::Vec3::splat(50.0), inner(51.0), 52.0),
        53.0,
        Lone::new(54.0),
        55.0,
        [Lone::new(56.0), Lone::new(57.0)],
    );
    let b = bytemuck::bytes_of(&u);
    assert_eq!(b.len(), 496);
    let want: &[(usize, f32)] = &[
        (0, 1.0),
        (8, 3.0),
        (12, 4.0),
        (16, 5.0),
        (32, 6.0),
        (48, 7.0),
        (64, 8.0),
        (96, 10.0), // w4[i] at 48 + 16 i
        (112, 11.0),
        (116, 12.0),
        (128, 13.0),
        (144, 15.0), // uv3[i] at 112 + 16 i
        (160, 17.0),
        (164, 18.0),
        (176, 19.0),
        (180, 20.0), // m2 columns at 160, 176
        (192, 21.0),
        (200, 23.0),
        (208, 24.0),
        (224, 27.0),
        (232, 29.0), // m3 columns at 192, 208, 224
        (240, 30.0),
        (244, 31.0),
        (256, 32.0),
        (272, 34.0),
        (276, 35.0), // m32 columns at 240, 256, 272
        (288, 36.0),
        (292, 36.5),
        (296, 36.25), // one
        (304, 40.0),
        (312, 40.25),
        (320, 44.0),
        (328, 44.25), // two[i] at 304 + 16 i
        (368, 50.0),
        (376, 50.0),
        (384, 51.0),
        (388, 51.5),
        (392, 51.25),
        (400, 52.0), // nested
        (416, 53.0),
        (432, 54.0),
        (448, 55.0),
        (464, 56.0),
        (480, 57.0), // lones[i] at 464 + 16 i
    ];
    for &(o, v) in want {
        assert_eq!(f32_at(b, o), v, "offset {o}");
    }
    assert_eq!(
        u32::from_le_bytes(b[336..340].try_into().expect("4")),
        1,
        "bool true is 1"
    );
    assert_eq!(i32::from_le_bytes(b[344..348].try_into().expect("4")), -1);
    assert_eq!(i32::from_le_bytes(b[348..352].try_into().expect("4")), -2);
    assert_eq!(u32::from_le_bytes(b[352..356].try_into().expect("4")), 7);
    // Padding is zero: the bytes between w4's elements, for one.
    assert_eq!(&b[52..64], &[0u8; 12]);
    assert_eq!(&b[420..432], &[0u8; 12], "before a struct: padding to 16");
    assert_eq!(&b[436..448], &[0u8; 12], "inside Lone: padding to 16");
}

#[test]
fn default_comes_from_the_glsl_initializers() {
    let d = shaders::defaults::Uniforms::default();
    assert_eq!(d.shininess, 100.0);
    assert_eq!(d.light_direction, glam::Vec3::new(0.0, 1.0, 0.0));
    assert_eq!(d.tint, glam::Vec4::ONE);
    assert_eq!(d.count, 3);
    assert_eq!(d.enabled, 1, "bool true is stored as 1");
    assert_eq!(d.no_default, 0.0, "no initializer: zero");
}

#[test]
fn setters_and_the_named_initializer_store_what_new_stores() {
    use shaders::layout::UniformsValues;
    let inner = Inner::new(glam::Vec2::new(1.0, 2.0), 3.0);
    let m3 = glam::Mat3::from_cols_array(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    let v = UniformsValues {
        a3: glam::Vec3::new(1.0, 2.0, 3.0),
        after_a3: 4.0,
        w4: [7.0, 8.0, 9.0, 10.0],
        m3,
        two: [inner, inner],
        flag: true,
        lones: [Lone::new(56.0), Lone::new(57.0)],
        ..Default::default()
    };
    let from = Uniforms::from(v);
    // By position, the same values.
    let by_position = Uniforms::new(
        v.a3,
        v.after_a3,
        v.b3,
        v.c3,
        v.w4,
        v.uv3,
        v.m2,
        v.m3,
        v.m32,
        v.one,
        v.two,
        v.flag,
        v.iv2,
        v.u1,
        v.nested,
        v.before_lone,
        v.lone,
        v.after_lone,
        v.lones,
    );
    assert_eq!(bytemuck::bytes_of(&from), bytemuck::bytes_of(&by_position));
    // Setters store the padded forms: mat3 columns 16 bytes apart, bool as 1, floats 16 apart.
    let mut u = Uniforms::default();
    u.set_m3(m3);
    u.set_flag(true);
    u.set_w4([7.0, 8.0, 9.0, 10.0]);
    let b = bytemuck::bytes_of(&u);
    assert_eq!(f32_at(b, 192 + 16), 4.0, "m3's second column at +16");
    assert_eq!(u32::from_le_bytes(b[336..340].try_into().expect("4")), 1);
    assert_eq!(f32_at(b, 48 + 16 * 3), 10.0);
    assert_eq!(
        bytemuck::bytes_of(&u)[192..240],
        bytemuck::bytes_of(&from)[192..240]
    );
}
