//! Interleaved A/B timing, shared by the `compile_ab` and `frame_ab` examples: on a machine
//! whose speed drifts more than the effect measured, rounds alternate the two sides so that
//! drift falls on both alike, and the median ratio of the rounds is kept.

/// Median and distribution-free 95 % interval (order statistics, normal approximation to the
/// binomial) of `v`.
pub fn median_interval(v: &mut [f64]) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let n = v.len() as f64;
    let half = 1.96 * n.sqrt() / 2.0;
    let lo = (n / 2.0 - half).floor().max(0.0) as usize;
    let hi = ((n / 2.0 + half).ceil() as usize).min(v.len() - 1);
    (v[v.len() / 2], v[lo], v[hi])
}

/// `rounds` rounds of `a` against `b`, each a time, the order alternating: the median of each
/// side's times, then the median ratio a / b and its interval.
pub fn interleave<E>(
    rounds: usize,
    a: &mut dyn FnMut() -> Result<f64, E>,
    b: &mut dyn FnMut() -> Result<f64, E>,
) -> Result<[f64; 5], E> {
    let (mut ta, mut tb, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    for r in 0..rounds {
        let (x, y) = if r % 2 == 0 {
            let x = a()?;
            (x, b()?)
        } else {
            let y = b()?;
            (a()?, y)
        };
        ta.push(x);
        tb.push(y);
        ratios.push(x / y);
    }
    let (ma, ..) = median_interval(&mut ta);
    let (mb, ..) = median_interval(&mut tb);
    let (m, lo, hi) = median_interval(&mut ratios);
    Ok([ma, mb, m, lo, hi])
}
