//! The one evaluator of constant integer expressions: the preprocessor's `#if` and the
//! lowering's array sizes, `layout(location = N)`, `layout(binding = N)` and integer `const`s
//! all ask it. It owns what an integer literal is worth and GLSL's operator precedence (that
//! of C, which both the preprocessor and the language use).
//!
//! Every operation is checked: an overflow, a division by zero or a shift out of range is an
//! error at the operator, never a wrapped value, and nesting deeper than [`MAX_DEPTH`] is an
//! error instead of a deep recursion, so no user text can panic it or exhaust a stack.

use crate::lex::{Kind, Token};

/// Deeper expressions are refused: parentheses, unary operators and operands of higher
/// precedence each count one level.
pub const MAX_DEPTH: usize = 256;

/// Why an expression has no value, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EvalError {
    /// Index of the token the error is at; the slice's length when the expression ended too
    /// early.
    pub at: usize,
    pub message: String,
}

/// Evaluates all of `toks` as one constant integer expression. `what` names the expression
/// in messages ("#if expression", "constant expression"); `name` gives an identifier's value
/// or says why it has none.
pub fn eval(
    toks: &[Token],
    what: &str,
    name: impl FnMut(&Token) -> Result<i64, String>,
) -> Result<i64, EvalError> {
    let (v, used) = eval_prefix(toks, what, name)?;
    match toks.get(used) {
        Some(t) => Err(EvalError {
            at: used,
            message: format!("unexpected '{}' in {what}", t.text),
        }),
        None => Ok(v),
    }
}

/// Evaluates the longest expression at the start of `toks` (`#line LINE SOURCE` holds two):
/// its value and how many tokens it took.
pub fn eval_prefix(
    toks: &[Token],
    what: &str,
    name: impl FnMut(&Token) -> Result<i64, String>,
) -> Result<(i64, usize), EvalError> {
    let mut e = Evaluator {
        toks,
        what,
        pos: 0,
        depth: 0,
        name,
    };
    let v = e.ternary()?;
    Ok((v, e.pos))
}

struct Evaluator<'a, F> {
    toks: &'a [Token],
    what: &'a str,
    pos: usize,
    depth: usize,
    name: F,
}

impl<F: FnMut(&Token) -> Result<i64, String>> Evaluator<'_, F> {
    fn error_at(&self, at: usize, message: String) -> EvalError {
        EvalError { at, message }
    }

    fn peek(&self) -> Option<&str> {
        self.toks.get(self.pos).map(|t| &*t.text)
    }

    fn expect(&mut self, close: &str) -> Result<(), EvalError> {
        if self.peek() == Some(close) {
            self.pos += 1;
            Ok(())
        } else {
            Err(self.error_at(self.pos, format!("expected '{close}' in {}", self.what)))
        }
    }

    fn nest<T>(
        &mut self,
        f: impl FnOnce(&mut Self) -> Result<T, EvalError>,
    ) -> Result<T, EvalError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.error_at(self.pos, format!("{} nested too deeply", self.what)));
        }
        let v = f(self);
        self.depth -= 1;
        v
    }

    fn ternary(&mut self) -> Result<i64, EvalError> {
        self.nest(|e| {
            let c = e.binary(0)?;
            if e.peek() != Some("?") {
                return Ok(c);
            }
            e.pos += 1;
            let a = e.ternary()?;
            e.expect(":")?;
            let b = e.ternary()?;
            Ok(if c != 0 { a } else { b })
        })
    }

    fn binary(&mut self, min_prec: u8) -> Result<i64, EvalError> {
        let mut lhs = self.unary()?;
        while let Some(op) = self.peek() {
            let Some(prec) = precedence(op) else { break };
            if prec < min_prec {
                break;
            }
            let at = self.pos;
            self.pos += 1;
            let rhs = self.nest(|e| e.binary(prec + 1))?;
            lhs = self.apply(at, lhs, rhs)?;
        }
        Ok(lhs)
    }

    fn apply(&self, at: usize, lhs: i64, rhs: i64) -> Result<i64, EvalError> {
        let op = &*self.toks[at].text;
        let shift = || u32::try_from(rhs).ok().filter(|&s| s < 64);
        let v = match op {
            "||" => Some(i64::from(lhs != 0 || rhs != 0)),
            "&&" => Some(i64::from(lhs != 0 && rhs != 0)),
            "|" => Some(lhs | rhs),
            "^" => Some(lhs ^ rhs),
            "&" => Some(lhs & rhs),
            "==" => Some(i64::from(lhs == rhs)),
            "!=" => Some(i64::from(lhs != rhs)),
            "<" => Some(i64::from(lhs < rhs)),
            ">" => Some(i64::from(lhs > rhs)),
            "<=" => Some(i64::from(lhs <= rhs)),
            ">=" => Some(i64::from(lhs >= rhs)),
            "/" | "%" if rhs == 0 => {
                return Err(self.error_at(at, format!("division by zero in {}", self.what)))
            }
            "<<" | ">>" if shift().is_none() => {
                return Err(self.error_at(
                    at,
                    format!("shift by {rhs} is out of range in {}", self.what),
                ))
            }
            "<<" => shift().and_then(|s| lhs.checked_shl(s)),
            ">>" => shift().and_then(|s| lhs.checked_shr(s)),
            "+" => lhs.checked_add(rhs),
            "-" => lhs.checked_sub(rhs),
            "*" => lhs.checked_mul(rhs),
            "/" => lhs.checked_div(rhs),
            _ => lhs.checked_rem(rhs),
        };
        v.ok_or_else(|| self.error_at(at, format!("integer overflow in {}", self.what)))
    }

    fn unary(&mut self) -> Result<i64, EvalError> {
        self.nest(|e| {
            let at = e.pos;
            let Some(t) = e.toks.get(at) else {
                return Err(e.error_at(at, format!("{} ends too early", e.what)));
            };
            e.pos += 1;
            match &*t.text {
                "+" => e.unary(),
                "-" => e
                    .unary()?
                    .checked_neg()
                    .ok_or_else(|| e.error_at(at, format!("integer overflow in {}", e.what))),
                "~" => Ok(!e.unary()?),
                "!" => Ok(i64::from(e.unary()? == 0)),
                "(" => {
                    let v = e.ternary()?;
                    e.expect(")")?;
                    Ok(v)
                }
                _ => match t.kind {
                    Kind::Int => parse_int(&t.text).ok_or_else(|| {
                        e.error_at(at, format!("invalid integer '{}' in {}", t.text, e.what))
                    }),
                    Kind::Ident => (e.name)(t).map_err(|m| e.error_at(at, m)),
                    _ => Err(e.error_at(at, format!("unexpected '{}' in {}", t.text, e.what))),
                },
            }
        })
    }
}

/// C's (and GLSL's) binary operator precedence, loosest first.
fn precedence(op: &str) -> Option<u8> {
    Some(match op {
        "||" => 1,
        "&&" => 2,
        "|" => 3,
        "^" => 4,
        "&" => 5,
        "==" | "!=" => 6,
        "<" | ">" | "<=" | ">=" => 7,
        "<<" | ">>" => 8,
        "+" | "-" => 9,
        "*" | "/" | "%" => 10,
        _ => return None,
    })
}

/// A GLSL integer literal's value: decimal, octal (`017`) or hexadecimal (`0x1F`), optional
/// `u`.
pub fn parse_int(text: &str) -> Option<i64> {
    let t = text.strip_suffix(['u', 'U']).unwrap_or(text);
    if let Some(h) = t.strip_prefix("0x").or_else(|| t.strip_prefix("0X")) {
        i64::from_str_radix(h, 16).ok()
    } else if t.len() > 1 && t.starts_with('0') {
        i64::from_str_radix(&t[1..], 8).ok()
    } else {
        t.parse().ok()
    }
}

/// Whether an integer literal's value is over 32 bits (`4294967296`, `0x1FFFFFFFFu`): GLSL
/// makes it an error (glslang: "numeric literal too big"). Digits the base does not take are
/// not this check's business.
pub fn int_literal_too_big(text: &str) -> bool {
    let t = text.strip_suffix(['u', 'U']).unwrap_or(text);
    let (digits, radix) = if let Some(h) = t.strip_prefix("0x").or_else(|| t.strip_prefix("0X")) {
        (h, 16)
    } else if t.len() > 1 && t.starts_with('0') {
        (&t[1..], 8)
    } else {
        (t, 10)
    };
    let digits = digits.trim_start_matches('0');
    if !digits.chars().all(|c| c.is_digit(radix)) {
        return false;
    }
    // More digits than any 32-bit value has are too big whatever they are.
    digits.len() > 11 || u64::from_str_radix(digits, radix).is_ok_and(|v| v > u64::from(u32::MAX))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::FileId;

    fn run(src: &str) -> Result<i64, EvalError> {
        let mut d = Vec::new();
        let toks = crate::lex::lex(FileId(0), src, &mut d);
        assert!(d.is_empty(), "{d:?}");
        eval(&toks, "constant expression", |t| match &*t.text {
            "N" => Ok(4),
            n => Err(format!("'{n}' is not a constant")),
        })
    }

    #[test]
    fn values() {
        for (src, v) in [
            ("1 + 2 * 3", 7),
            ("(1 + 2) * 3", 9),
            ("N * N - 1", 15),
            ("1 << 4 | 1", 17),
            ("-N", -4),
            ("!0 + ~0", 0),
            ("3 > 2 && 2 > 1", 1),
            ("0 ? 5 : N ? 6 : 7", 6),
            ("0x10 + 010 + 10u", 34),
            ("7 % 3 - 7 / 2", -2),
        ] {
            assert_eq!(run(src), Ok(v), "{src}");
        }
    }

    #[test]
    fn errors_are_located() {
        for (src, at, msg) in [
            ("1 / 0", 1, "division by zero"),
            ("9223372036854775807 + 1", 1, "integer overflow"),
            ("-(-9223372036854775807 - 1)", 0, "integer overflow"),
            ("1 << 64", 1, "shift by 64"),
            ("1 << -1", 1, "shift by -1"),
            ("(1 + 2", 4, "expected ')'"),
            ("1 +", 2, "ends too early"),
            ("1 2", 1, "unexpected '2'"),
            ("M + 1", 0, "'M' is not a constant"),
            ("1 ? 2", 3, "expected ':'"),
        ] {
            let e = run(src).expect_err(src);
            assert_eq!(e.at, at, "{src}: {e:?}");
            assert!(e.message.contains(msg), "{src}: {e:?}");
        }
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_stack_overflow() {
        for src in [
            format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000)),
            format!("{}1", "- ".repeat(100_000)),
            format!("{}1", "!".repeat(100_000)),
            format!("1{}", " ? 1 : 1".repeat(10_000)),
        ] {
            let e = run(&src).expect_err("too deep");
            assert!(e.message.contains("nested too deeply"), "{e:?}");
        }
        // Long flat chains are not nesting.
        assert_eq!(run(&format!("{}1", "1 + ".repeat(10_000))), Ok(10_001));
    }

    #[test]
    fn literals() {
        assert_eq!(parse_int("0x1F"), Some(31));
        assert_eq!(parse_int("017"), Some(15));
        assert_eq!(parse_int("0"), Some(0));
        assert_eq!(parse_int("42u"), Some(42));
        for big in [
            "4294967296",
            "0x1FFFFFFFFu",
            "040000000000",
            "99999999999999999999999",
        ] {
            assert!(int_literal_too_big(big), "{big}");
        }
        for ok in [
            "4294967295",
            "0xFFFFFFFFu",
            "037777777777",
            "0",
            "0u",
            "000012",
        ] {
            assert!(!int_literal_too_big(ok), "{ok}");
        }
    }
}
