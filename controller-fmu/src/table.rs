//! Piecewise-linear tables, as engine-control units store their maps: breakpoints ascending,
//! held constant beyond the ends.

/// The value at `x` of the table through (`xs[i]`, `ys[i]`).
pub fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    debug_assert_eq!(xs.len(), ys.len());
    let n = xs.len();
    if n == 0 {
        return 0.0;
    }
    if x <= xs[0] {
        return ys[0];
    }
    for i in 1..n {
        if x <= xs[i] {
            let span = xs[i] - xs[i - 1];
            if span <= 0.0 {
                return ys[i];
            }
            return ys[i - 1] + (ys[i] - ys[i - 1]) * (x - xs[i - 1]) / span;
        }
    }
    ys[n - 1]
}

/// Column `k` of a table of rows by breakpoint (`rows[i]` at `xs[i]`), interpolated at `x`: a
/// per-cylinder calibration keyed by the operating point.
pub fn interpolate_column<const N: usize, const M: usize>(
    xs: &[f64; N],
    rows: &[[f64; M]; N],
    k: usize,
    x: f64,
) -> f64 {
    let column: [f64; N] = std::array::from_fn(|i| rows[i][k]);
    interpolate(xs, &column, x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_between_and_holds_beyond_the_breakpoints() {
        let xs = [0.0, 1.0, 3.0];
        let ys = [10.0, 20.0, 0.0];
        assert_eq!(interpolate(&xs, &ys, -1.0), 10.0);
        assert_eq!(interpolate(&xs, &ys, 0.5), 15.0);
        assert_eq!(interpolate(&xs, &ys, 2.0), 10.0);
        assert_eq!(interpolate(&xs, &ys, 9.0), 0.0);
        // a repeated breakpoint is a step, not a division by zero
        assert_eq!(interpolate(&[0.0, 1.0, 1.0, 2.0], &[0.0, 1.0, 5.0, 5.0], 1.0), 1.0);
    }
}
