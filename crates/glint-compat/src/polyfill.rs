//! Built-in functions GLSL has and naga cannot take (its GLSL front end knows no
//! `matrixCompMult`; its WGSL writer has no `isnan`, `isinf`): glint renames each call to a
//! function of its own with GLSL's meaning, written into the lowered source where a stage uses
//! it. The one table of them; the rewriter asks it. `inverse` is written only on request
//! (`Options::polyfill_inverse`): naga's SPIR-V and WGSL writers have it, its MSL and HLSL
//! writers do not.

/// A polyfilled built-in: the name glint calls instead, and the overloads it defines.
#[derive(Clone, Copy, Debug)]
pub struct Polyfill {
    pub builtin: &'static str,
    pub name: &'static str,
    pub definition: &'static str,
    /// Written only when the lowering asks for it (`Options::polyfill_inverse`).
    pub optional: bool,
}

/// Sorted by `builtin`.
const POLYFILLS: &[Polyfill] = &[
    // GLSL's atomic functions on buffer and shared memory, which naga's GLSL front end lacks:
    // each call becomes a call of glint's function of the same meaning for one invocation,
    // and glint-core turns every such call into the atomic operation on its memory
    // (`atomic_builtin` names them).
    Polyfill {
        builtin: "atomicAdd",
        name: "glint_atomicAdd",
        optional: false,
        definition: "uint glint_atomicAdd(inout uint m, uint v) { uint o = m; m = o + v; return o; }
int glint_atomicAdd(inout int m, int v) { int o = m; m = o + v; return o; }",
    },
    Polyfill {
        builtin: "atomicAnd",
        name: "glint_atomicAnd",
        optional: false,
        definition: "uint glint_atomicAnd(inout uint m, uint v) { uint o = m; m = o & v; return o; }
int glint_atomicAnd(inout int m, int v) { int o = m; m = o & v; return o; }",
    },
    // The value it read, and `v` stored where that value equals `c` (the compare-exchange).
    Polyfill {
        builtin: "atomicCompSwap",
        name: "glint_atomicCompSwap",
        optional: false,
        definition: "uint glint_atomicCompSwap(inout uint m, uint c, uint v) { uint o = m; if (o == c) m = v; return o; }
int glint_atomicCompSwap(inout int m, int c, int v) { int o = m; if (o == c) m = v; return o; }",
    },
    Polyfill {
        builtin: "atomicExchange",
        name: "glint_atomicExchange",
        optional: false,
        definition: "uint glint_atomicExchange(inout uint m, uint v) { uint o = m; m = v; return o; }
int glint_atomicExchange(inout int m, int v) { int o = m; m = v; return o; }",
    },
    Polyfill {
        builtin: "atomicMax",
        name: "glint_atomicMax",
        optional: false,
        definition: "uint glint_atomicMax(inout uint m, uint v) { uint o = m; m = max(o, v); return o; }
int glint_atomicMax(inout int m, int v) { int o = m; m = max(o, v); return o; }",
    },
    Polyfill {
        builtin: "atomicMin",
        name: "glint_atomicMin",
        optional: false,
        definition: "uint glint_atomicMin(inout uint m, uint v) { uint o = m; m = min(o, v); return o; }
int glint_atomicMin(inout int m, int v) { int o = m; m = min(o, v); return o; }",
    },
    Polyfill {
        builtin: "atomicOr",
        name: "glint_atomicOr",
        optional: false,
        definition: "uint glint_atomicOr(inout uint m, uint v) { uint o = m; m = o | v; return o; }
int glint_atomicOr(inout int m, int v) { int o = m; m = o | v; return o; }",
    },
    Polyfill {
        builtin: "atomicXor",
        name: "glint_atomicXor",
        optional: false,
        definition: "uint glint_atomicXor(inout uint m, uint v) { uint o = m; m = o ^ v; return o; }
int glint_atomicXor(inout int m, int v) { int o = m; m = o ^ v; return o; }",
    },
    // The helpers of crate::texture_forms (samplers WGSL lacks, as 2D forms), which that pass
    // calls by these names: a 1D array's (x, layer) as a 2D array's (x, middle row, layer).
    Polyfill {
        builtin: "glint_1d_array_coord",
        name: "glint_1d_array_coord",
        optional: false,
        definition: "vec3 glint_1d_array_coord(vec2 p) { return vec3(p.x, 0.5, p.y); }
vec4 glint_1d_array_coord(vec3 p) { return vec4(p.x, 0.5, p.y, p.z); }",
    },
    Polyfill {
        builtin: "glint_1d_array_texel",
        name: "glint_1d_array_texel",
        optional: false,
        definition: "ivec3 glint_1d_array_texel(ivec2 p) { return ivec3(p.x, 0, p.y); }",
    },
    // A 1D shadow lookup (s, unused, ref[, q]) in the middle row of a height-1 depth texture
    // (for a projective one, t / q must be that middle).
    Polyfill {
        builtin: "glint_1d_shadow_coord",
        name: "glint_1d_shadow_coord",
        optional: false,
        definition: "vec3 glint_1d_shadow_coord(vec3 p) { return vec3(p.x, 0.5, p.z); }
vec4 glint_1d_shadow_coord(vec4 p) { return vec4(p.x, 0.5 * p.w, p.z, p.w); }",
    },
    // Texel coordinates (and gradients) of a rectangle texture, normalized: x and y over its
    // size, the rest (a depth reference, a projective q) as it is.
    Polyfill {
        builtin: "glint_rect_coord",
        name: "glint_rect_coord",
        optional: false,
        definition: "vec2 glint_rect_coord(vec2 p, vec2 size) { return p / size; }
vec3 glint_rect_coord(vec3 p, vec2 size) { return vec3(p.xy / size, p.z); }
vec4 glint_rect_coord(vec4 p, vec2 size) { return vec4(p.xy / size, p.zw); }",
    },
    // A swizzle that repeats the first component (`.rrr`) of an expression that may be a
    // scalar (GLSL 4.20 lets scalars be swizzled; naga's front end does not): the rewriter
    // calls these instead (`Rewriter::scalar_rules`).
    Polyfill {
        builtin: "glint_splat2",
        name: "glint_splat2",
        optional: false,
        definition: "vec2 glint_splat2(float x) { return vec2(x); }
vec2 glint_splat2(vec2 v) { return v.xx; }
vec2 glint_splat2(vec3 v) { return v.xx; }
vec2 glint_splat2(vec4 v) { return v.xx; }
ivec2 glint_splat2(int x) { return ivec2(x); }
ivec2 glint_splat2(ivec2 v) { return v.xx; }
ivec2 glint_splat2(ivec3 v) { return v.xx; }
ivec2 glint_splat2(ivec4 v) { return v.xx; }
uvec2 glint_splat2(uint x) { return uvec2(x); }
uvec2 glint_splat2(uvec2 v) { return v.xx; }
uvec2 glint_splat2(uvec3 v) { return v.xx; }
uvec2 glint_splat2(uvec4 v) { return v.xx; }
bvec2 glint_splat2(bool x) { return bvec2(x); }
bvec2 glint_splat2(bvec2 v) { return v.xx; }
bvec2 glint_splat2(bvec3 v) { return v.xx; }
bvec2 glint_splat2(bvec4 v) { return v.xx; }",
    },
    Polyfill {
        builtin: "glint_splat3",
        name: "glint_splat3",
        optional: false,
        definition: "vec3 glint_splat3(float x) { return vec3(x); }
vec3 glint_splat3(vec2 v) { return v.xxx; }
vec3 glint_splat3(vec3 v) { return v.xxx; }
vec3 glint_splat3(vec4 v) { return v.xxx; }
ivec3 glint_splat3(int x) { return ivec3(x); }
ivec3 glint_splat3(ivec2 v) { return v.xxx; }
ivec3 glint_splat3(ivec3 v) { return v.xxx; }
ivec3 glint_splat3(ivec4 v) { return v.xxx; }
uvec3 glint_splat3(uint x) { return uvec3(x); }
uvec3 glint_splat3(uvec2 v) { return v.xxx; }
uvec3 glint_splat3(uvec3 v) { return v.xxx; }
uvec3 glint_splat3(uvec4 v) { return v.xxx; }
bvec3 glint_splat3(bool x) { return bvec3(x); }
bvec3 glint_splat3(bvec2 v) { return v.xxx; }
bvec3 glint_splat3(bvec3 v) { return v.xxx; }
bvec3 glint_splat3(bvec4 v) { return v.xxx; }",
    },
    Polyfill {
        builtin: "glint_splat4",
        name: "glint_splat4",
        optional: false,
        definition: "vec4 glint_splat4(float x) { return vec4(x); }
vec4 glint_splat4(vec2 v) { return v.xxxx; }
vec4 glint_splat4(vec3 v) { return v.xxxx; }
vec4 glint_splat4(vec4 v) { return v.xxxx; }
ivec4 glint_splat4(int x) { return ivec4(x); }
ivec4 glint_splat4(ivec2 v) { return v.xxxx; }
ivec4 glint_splat4(ivec3 v) { return v.xxxx; }
ivec4 glint_splat4(ivec4 v) { return v.xxxx; }
uvec4 glint_splat4(uint x) { return uvec4(x); }
uvec4 glint_splat4(uvec2 v) { return v.xxxx; }
uvec4 glint_splat4(uvec3 v) { return v.xxxx; }
uvec4 glint_splat4(uvec4 v) { return v.xxxx; }
bvec4 glint_splat4(bool x) { return bvec4(x); }
bvec4 glint_splat4(bvec2 v) { return v.xxxx; }
bvec4 glint_splat4(bvec3 v) { return v.xxxx; }
bvec4 glint_splat4(bvec4 v) { return v.xxxx; }",
    },
    // textureSize, as crate::texture_forms writes it where the user did not: a version
    // before GLSL 130 has no textureSize of its own.
    Polyfill {
        builtin: "glint_texture_size",
        name: "textureSize",
        optional: false,
        definition: "",
    },
    // GLSL's memory barriers, which naga's GLSL front end lacks: glint-core turns each call of
    // these empty functions into the memory barrier itself (`barrier_builtin` names them).
    Polyfill {
        builtin: "groupMemoryBarrier",
        name: "glint_groupMemoryBarrier",
        optional: false,
        definition: "void glint_groupMemoryBarrier() {}",
    },
    // The adjugate over the determinant (mat3: the rows of the inverse are the cross products
    // of the columns; mat4: by its 2x2 minors). A singular matrix divides by zero, as
    // GLSL leaves undefined.
    Polyfill {
        builtin: "inverse",
        name: "glint_inverse",
        optional: true,
        definition: "mat2 glint_inverse(mat2 m) { return mat2(m[1][1], -m[0][1], -m[1][0], m[0][0]) / (m[0][0] * m[1][1] - m[1][0] * m[0][1]); }
mat3 glint_inverse(mat3 m) { vec3 r0 = cross(m[1], m[2]); vec3 r1 = cross(m[2], m[0]); vec3 r2 = cross(m[0], m[1]); return transpose(mat3(r0, r1, r2)) / dot(m[0], r0); }
mat4 glint_inverse(mat4 m) {
    float b00 = m[0][0] * m[1][1] - m[0][1] * m[1][0]; float b01 = m[0][0] * m[1][2] - m[0][2] * m[1][0];
    float b02 = m[0][0] * m[1][3] - m[0][3] * m[1][0]; float b03 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
    float b04 = m[0][1] * m[1][3] - m[0][3] * m[1][1]; float b05 = m[0][2] * m[1][3] - m[0][3] * m[1][2];
    float b06 = m[2][0] * m[3][1] - m[2][1] * m[3][0]; float b07 = m[2][0] * m[3][2] - m[2][2] * m[3][0];
    float b08 = m[2][0] * m[3][3] - m[2][3] * m[3][0]; float b09 = m[2][1] * m[3][2] - m[2][2] * m[3][1];
    float b10 = m[2][1] * m[3][3] - m[2][3] * m[3][1]; float b11 = m[2][2] * m[3][3] - m[2][3] * m[3][2];
    float det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
    return mat4(
        m[1][1] * b11 - m[1][2] * b10 + m[1][3] * b09, m[0][2] * b10 - m[0][1] * b11 - m[0][3] * b09,
        m[3][1] * b05 - m[3][2] * b04 + m[3][3] * b03, m[2][2] * b04 - m[2][1] * b05 - m[2][3] * b03,
        m[1][2] * b08 - m[1][0] * b11 - m[1][3] * b07, m[0][0] * b11 - m[0][2] * b08 + m[0][3] * b07,
        m[3][2] * b02 - m[3][0] * b05 - m[3][3] * b01, m[2][0] * b05 - m[2][2] * b02 + m[2][3] * b01,
        m[1][0] * b10 - m[1][1] * b08 + m[1][3] * b06, m[0][1] * b08 - m[0][0] * b10 - m[0][3] * b06,
        m[3][0] * b04 - m[3][1] * b02 + m[3][3] * b00, m[2][1] * b02 - m[2][0] * b04 - m[2][3] * b00,
        m[1][1] * b07 - m[1][0] * b09 - m[1][2] * b06, m[0][0] * b09 - m[0][1] * b07 + m[0][2] * b06,
        m[3][1] * b01 - m[3][0] * b03 - m[3][2] * b00, m[2][0] * b03 - m[2][1] * b01 + m[2][2] * b00) / det;
}",
    },
    // NaN and infinity by their bits: a comparison (x != x) is what fast-math compilers fold.
    Polyfill {
        builtin: "isinf",
        name: "glint_isinf",
        optional: false,
        definition: "bool glint_isinf(float x) { return (floatBitsToUint(x) & 0x7FFFFFFFu) == 0x7F800000u; }
bvec2 glint_isinf(vec2 x) { return equal(floatBitsToUint(x) & uvec2(0x7FFFFFFFu), uvec2(0x7F800000u)); }
bvec3 glint_isinf(vec3 x) { return equal(floatBitsToUint(x) & uvec3(0x7FFFFFFFu), uvec3(0x7F800000u)); }
bvec4 glint_isinf(vec4 x) { return equal(floatBitsToUint(x) & uvec4(0x7FFFFFFFu), uvec4(0x7F800000u)); }",
    },
    Polyfill {
        builtin: "isnan",
        name: "glint_isnan",
        optional: false,
        definition: "bool glint_isnan(float x) { return (floatBitsToUint(x) & 0x7FFFFFFFu) > 0x7F800000u; }
bvec2 glint_isnan(vec2 x) { return greaterThan(floatBitsToUint(x) & uvec2(0x7FFFFFFFu), uvec2(0x7F800000u)); }
bvec3 glint_isnan(vec3 x) { return greaterThan(floatBitsToUint(x) & uvec3(0x7FFFFFFFu), uvec3(0x7F800000u)); }
bvec4 glint_isnan(vec4 x) { return greaterThan(floatBitsToUint(x) & uvec4(0x7FFFFFFFu), uvec4(0x7F800000u)); }",
    },
    Polyfill {
        builtin: "matrixCompMult",
        name: "glint_matrixCompMult",
        optional: false,
        definition: "mat2 glint_matrixCompMult(mat2 a, mat2 b) { return mat2(a[0] * b[0], a[1] * b[1]); }
mat3 glint_matrixCompMult(mat3 a, mat3 b) { return mat3(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
mat4 glint_matrixCompMult(mat4 a, mat4 b) { return mat4(a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]); }
mat2x3 glint_matrixCompMult(mat2x3 a, mat2x3 b) { return mat2x3(a[0] * b[0], a[1] * b[1]); }
mat2x4 glint_matrixCompMult(mat2x4 a, mat2x4 b) { return mat2x4(a[0] * b[0], a[1] * b[1]); }
mat3x2 glint_matrixCompMult(mat3x2 a, mat3x2 b) { return mat3x2(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
mat3x4 glint_matrixCompMult(mat3x4 a, mat3x4 b) { return mat3x4(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
mat4x2 glint_matrixCompMult(mat4x2 a, mat4x2 b) { return mat4x2(a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]); }
mat4x3 glint_matrixCompMult(mat4x3 a, mat4x3 b) { return mat4x3(a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]); }",
    },
    Polyfill {
        builtin: "memoryBarrier",
        name: "glint_memoryBarrier",
        optional: false,
        definition: "void glint_memoryBarrier() {}",
    },
    Polyfill {
        builtin: "memoryBarrierBuffer",
        name: "glint_memoryBarrierBuffer",
        optional: false,
        definition: "void glint_memoryBarrierBuffer() {}",
    },
    Polyfill {
        builtin: "memoryBarrierImage",
        name: "glint_memoryBarrierImage",
        optional: false,
        definition: "void glint_memoryBarrierImage() {}",
    },
    Polyfill {
        builtin: "memoryBarrierShared",
        name: "glint_memoryBarrierShared",
        optional: false,
        definition: "void glint_memoryBarrierShared() {}",
    },
    // The fractional part, and the whole part through `i`, both with the sign of x (GLSL
    // 4.60, 8.3); naga's front end takes no output argument.
    Polyfill {
        builtin: "modf",
        name: "glint_modf",
        optional: false,
        definition: "float glint_modf(float x, out float i) { i = trunc(x); return x - i; }
vec2 glint_modf(vec2 x, out vec2 i) { i = trunc(x); return x - i; }
vec3 glint_modf(vec3 x, out vec3 i) { i = trunc(x); return x - i; }
vec4 glint_modf(vec4 x, out vec4 i) { i = trunc(x); return x - i; }",
    },
    // The first argument is a column, the second a row: column i of the result is c * r[i].
    Polyfill {
        builtin: "outerProduct",
        name: "glint_outerProduct",
        optional: false,
        definition: "mat2 glint_outerProduct(vec2 c, vec2 r) { return mat2(c * r[0], c * r[1]); }
mat3x2 glint_outerProduct(vec2 c, vec3 r) { return mat3x2(c * r[0], c * r[1], c * r[2]); }
mat4x2 glint_outerProduct(vec2 c, vec4 r) { return mat4x2(c * r[0], c * r[1], c * r[2], c * r[3]); }
mat2x3 glint_outerProduct(vec3 c, vec2 r) { return mat2x3(c * r[0], c * r[1]); }
mat3 glint_outerProduct(vec3 c, vec3 r) { return mat3(c * r[0], c * r[1], c * r[2]); }
mat4x3 glint_outerProduct(vec3 c, vec4 r) { return mat4x3(c * r[0], c * r[1], c * r[2], c * r[3]); }
mat2x4 glint_outerProduct(vec4 c, vec2 r) { return mat2x4(c * r[0], c * r[1]); }
mat3x4 glint_outerProduct(vec4 c, vec3 r) { return mat3x4(c * r[0], c * r[1], c * r[2]); }
mat4 glint_outerProduct(vec4 c, vec4 r) { return mat4(c * r[0], c * r[1], c * r[2], c * r[3]); }",
    },
    // `textureGather` (GLSL 4.00, ES 3.10), which naga's GLSL front end lacks: the call, its
    // sampler argument passed as texture and sampler, is to one of these, and glint-core makes
    // each call the gather itself (`gather_builtin`) and leaves the overloads out: their
    // bodies only declare them. 2D and cube textures; a fourth argument is the component
    // (a constant) or, with a shadow sampler, the reference depth.
    Polyfill {
        builtin: "textureGather",
        name: "glint_textureGather",
        optional: false,
        definition: "vec4 glint_textureGather(texture2D t, sampler s, vec2 p) { return vec4(0.0); }
vec4 glint_textureGather(texture2D t, sampler s, vec2 p, int c) { return vec4(0.0); }
ivec4 glint_textureGather(itexture2D t, sampler s, vec2 p) { return ivec4(0); }
ivec4 glint_textureGather(itexture2D t, sampler s, vec2 p, int c) { return ivec4(0); }
uvec4 glint_textureGather(utexture2D t, sampler s, vec2 p) { return uvec4(0u); }
uvec4 glint_textureGather(utexture2D t, sampler s, vec2 p, int c) { return uvec4(0u); }
vec4 glint_textureGather(textureCube t, sampler s, vec3 p) { return vec4(0.0); }
vec4 glint_textureGather(textureCube t, sampler s, vec3 p, int c) { return vec4(0.0); }
vec4 glint_textureGather(texture2D t, samplerShadow s, vec2 p, float r) { return vec4(0.0); }
vec4 glint_textureGather(textureCube t, samplerShadow s, vec3 p, float r) { return vec4(0.0); }",
    },
];

/// The polyfill of the built-in `name`, if glint has one.
pub fn of(name: &str) -> Option<&'static Polyfill> {
    POLYFILLS
        .binary_search_by(|p| p.builtin.cmp(name))
        .ok()
        .map(|i| &POLYFILLS[i])
}

/// Every polyfilled built-in's name.
pub fn builtins() -> impl Iterator<Item = &'static str> {
    POLYFILLS.iter().map(|p| p.builtin)
}

/// The GLSL atomic function whose polyfill (see `POLYFILLS`) is glint's function `name`
/// (`glint_atomicAdd`: `atomicAdd`): glint-core rewrites each call of one into the atomic
/// operation.
pub fn atomic_builtin(name: &str) -> Option<&'static str> {
    POLYFILLS
        .iter()
        .find(|p| p.name == name && p.builtin.starts_with("atomic"))
        .map(|p| p.builtin)
}

/// Whether `name` is the polyfill of `textureGather`, whose calls glint-core makes gathers.
pub fn gather_builtin(name: &str) -> bool {
    of("textureGather").is_some_and(|p| p.name == name)
}

/// The memory barrier built-in whose polyfill is `name` (glint-core writes the barrier).
pub fn barrier_builtin(name: &str) -> Option<&'static str> {
    POLYFILLS
        .iter()
        .find(|p| {
            p.name == name
                && p.definition.starts_with("void ")
                && p.builtin.contains("emoryBarrier")
        })
        .map(|p| p.builtin)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_table_is_sorted_and_found() {
        let names: Vec<&str> = super::builtins().collect();
        let mut sorted = names.clone();
        sorted.sort_unstable();
        assert_eq!(names, sorted);
        assert_eq!(super::of("isnan").map(|p| p.name), Some("glint_isnan"));
        assert!(super::of("isnanx").is_none());
    }
}
