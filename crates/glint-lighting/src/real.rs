//! The scalar the model is written over: `f32` (what the GPU computes) or `f64` (the reference).

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// `f32` or `f64`. The lighting model is written once, over this trait.
pub trait Real:
    Copy
    + Debug
    + Default
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + Send
    + Sync
    + 'static
{
    const ZERO: Self;
    const ONE: Self;
    const TWO: Self;
    const HALF: Self;
    /// The smallest positive normal value.
    const MIN_POSITIVE: Self;
    const EPSILON: Self;
    const PI: Self;

    fn from_f64(v: f64) -> Self;
    fn to_f64(self) -> f64;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    /// Rust's `powf`: `pow(0, 0) = 1` and `pow(-0.5, 10) > 0`, unlike a GPU.
    fn powf(self, e: Self) -> Self;
    fn exp2(self) -> Self;
    fn log2(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn tan(self) -> Self;
    fn acos(self) -> Self;
    fn is_finite(self) -> bool;
    fn is_nan(self) -> bool;

    /// The larger; NaN if either is NaN (a GPU may return either operand: NaN must not be
    /// masked on the CPU).
    fn max_nan(self, o: Self) -> Self {
        if self.is_nan() || o.is_nan() {
            Self::from_f64(f64::NAN)
        } else if self > o {
            self
        } else {
            o
        }
    }

    fn min_nan(self, o: Self) -> Self {
        if self.is_nan() || o.is_nan() {
            Self::from_f64(f64::NAN)
        } else if self < o {
            self
        } else {
            o
        }
    }

    /// `self` clamped to `[lo, hi]`; NaN stays NaN.
    fn clamp_nan(self, lo: Self, hi: Self) -> Self {
        self.max_nan(lo).min_nan(hi)
    }
}

macro_rules! real {
    ($t:ident) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const MIN_POSITIVE: Self = $t::MIN_POSITIVE;
            const EPSILON: Self = $t::EPSILON;
            const PI: Self = std::$t::consts::PI;

            fn from_f64(v: f64) -> Self {
                v as $t
            }
            fn to_f64(self) -> f64 {
                self as f64
            }
            fn sqrt(self) -> Self {
                $t::sqrt(self)
            }
            fn abs(self) -> Self {
                $t::abs(self)
            }
            fn powf(self, e: Self) -> Self {
                $t::powf(self, e)
            }
            fn exp2(self) -> Self {
                $t::exp2(self)
            }
            fn log2(self) -> Self {
                $t::log2(self)
            }
            fn sin(self) -> Self {
                $t::sin(self)
            }
            fn cos(self) -> Self {
                $t::cos(self)
            }
            fn tan(self) -> Self {
                $t::tan(self)
            }
            fn acos(self) -> Self {
                $t::acos(self)
            }
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            fn is_nan(self) -> bool {
                $t::is_nan(self)
            }
        }
    };
}

real!(f32);
real!(f64);
