//! The C math functions the `glint` binary calls, defined in it (from the `libm` crate, the
//! Rust port of musl's, already in the tree through naga), so that the process does not load
//! glibc's `libm.so.6`.
//!
//! Loading that one library costs every process about 0.15 ms here (an empty C program with
//! and without it: 1.36 against 1.51 ms), more than a fifth of what separates the lecture's
//! compile from its 20x target against glslangValidator (BENCHMARKS.md, "Whole processes");
//! the lecture's compile calls none of its functions. The linker resolves the binary's own
//! definitions first and, linking with `--as-needed`, drops a library nothing is left
//! undefined in. A side effect worth having: constant folding (naga's evaluator, the
//! lighting reference) gives the same bits on every machine, where glibc's results can
//! differ in the last place between its versions and between the CPU variants it picks at
//! load time. (A build script linking glint-core uses the system's library as before.)
//!
//! The list is every libm function the binary imported. Should a dependency come to call
//! another, the binary loads `libm.so.6` again, and tests/cli.rs says which to add here.

#![allow(unsafe_code)]

/// Defines each C function `name(args) -> ret` as the `libm` crate's function of that name.
macro_rules! c_math {
    ($($name:ident($($arg:ident: $ty:ty),+) -> $ret:ty;)+) => {
        $(
            #[unsafe(no_mangle)]
            extern "C" fn $name($($arg: $ty),+) -> $ret {
                libm::$name($($arg),+)
            }
        )+
    };
}

c_math! {
    acos(x: f64) -> f64;
    asin(x: f64) -> f64;
    atan(x: f64) -> f64;
    atan2(y: f64, x: f64) -> f64;
    cos(x: f64) -> f64;
    cosh(x: f64) -> f64;
    exp(x: f64) -> f64;
    exp2(x: f64) -> f64;
    hypot(x: f64, y: f64) -> f64;
    log(x: f64) -> f64;
    log10(x: f64) -> f64;
    log1p(x: f64) -> f64;
    log2(x: f64) -> f64;
    pow(x: f64, y: f64) -> f64;
    sin(x: f64) -> f64;
    sinh(x: f64) -> f64;
    tan(x: f64) -> f64;
    tanh(x: f64) -> f64;
    acosf(x: f32) -> f32;
    asinf(x: f32) -> f32;
    atanf(x: f32) -> f32;
    atan2f(y: f32, x: f32) -> f32;
    cosf(x: f32) -> f32;
    coshf(x: f32) -> f32;
    expf(x: f32) -> f32;
    exp2f(x: f32) -> f32;
    hypotf(x: f32, y: f32) -> f32;
    logf(x: f32) -> f32;
    log1pf(x: f32) -> f32;
    log2f(x: f32) -> f32;
    powf(x: f32, y: f32) -> f32;
    sinf(x: f32) -> f32;
    sinhf(x: f32) -> f32;
    tanf(x: f32) -> f32;
    tanhf(x: f32) -> f32;
}

/// Defines C's `sincos` and `sincosf`: both results through pointers.
macro_rules! c_sincos {
    ($($name:ident: $ty:ty;)+) => {
        $(
            /// C's function of this name: the sine and cosine of `x`, through pointers.
            ///
            /// # Safety
            /// `sin` and `cos` point to writable values (the C contract).
            #[unsafe(no_mangle)]
            unsafe extern "C" fn $name(x: $ty, sin: *mut $ty, cos: *mut $ty) {
                let (s, c) = libm::$name(x);
                // SAFETY: the caller's contract.
                unsafe {
                    sin.write(s);
                    cos.write(c);
                }
            }
        )+
    };
}

c_sincos! {
    sincos: f64;
    sincosf: f32;
}

#[cfg(test)]
mod tests {
    /// The definitions are the ones calls reach (a call through `f64::sin` goes to the C
    /// symbol `sin`), and give the libm crate's bits.
    #[test]
    fn float_methods_reach_these_definitions() {
        for x in [0.5f64, 1.0, 2.5, 100.0].map(std::hint::black_box) {
            assert_eq!(x.sin().to_bits(), libm::sin(x).to_bits());
            assert_eq!(x.powf(1.7).to_bits(), libm::pow(x, 1.7).to_bits());
            let y = x as f32;
            assert_eq!(y.cos().to_bits(), libm::cosf(y).to_bits());
            assert_eq!(y.sin_cos().0.to_bits(), libm::sincosf(y).0.to_bits());
        }
    }
}
