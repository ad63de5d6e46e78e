//! Per-cylinder analysis of the cylinder-pressure traces for the pressure loop (`strategy` 2):
//! the mean trace of each cylinder over the loop's interval (binned by its own nominal angle),
//! pegging against the boost pressure, a polytropic fit of the compression stroke for each
//! cylinder's TDC and its sensor's relative gain, IMEP from the corrected trace and CA50 by the
//! pressure-ratio method.
//!
//! The raw reading is (1 + g)·p + o + noise at the ECU's nominal angle, while the piston's TDC
//! lies δ later. Compression before the first injection is close to a polytrope p·Vⁿ = const
//! (Heywood, *Internal Combustion Engine Fundamentals*, 1988, sec. 9.2.2), so from the pegging
//! reading p_bdc at BDC the trace is p_raw(φ) = p_bdc + A·((V(φ − δ)/V_bdc)⁻ⁿ − 1): a fit gives δ,
//! and with the same boost pressure at BDC in every cylinder the fitted rise A ∝ (1 + g) gives
//! each sensor's gain relative to the others. The model is linear in A, so a sensor's gain
//! scales A and leaves n and δ alone, and an offset drops out of p_raw − p_bdc.
//! Pegging (o = p_bdc − (1 + g)·boost) is needed for the pressure ratio only. Heat loss moves the fitted δ of every cylinder alike (the thermodynamic loss
//! angle, Hohenberg, SAE 790825), so only the differences between cylinders are used.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use serde::{Deserialize, Serialize};
use signals::cylinders::{firing_position, CYLINDERS};

use crate::pressure_loop::Geometry;

const PI: f64 = std::f64::consts::PI;
const CYCLE: f64 = 4.0 * PI;
/// Width of a bin of the mean trace, rad: finer than the 0.9° of a 1e-4 s step at rated.
pub const BIN: f64 = PI / 180.0;
pub const BINS: usize = 720;
/// The most neighbouring filled bins one sample position spreads over in an interval: 4°, ten
/// times the drift at 1 ms and rated speed over a 4 s interval.
const POSITION_BINS: usize = 4;

/// Cylinder `k`'s angle from its nominal firing TDC, in [−2π, 2π) (−π: BDC before compression).
pub fn firing_angle(crank_angle: f64, k: usize) -> f64 {
    (crank_angle - firing_position(k) as f64 * CYCLE / CYLINDERS as f64 + 2.0 * PI).rem_euclid(CYCLE) - 2.0 * PI
}

/// Cylinder volume with the clearance volume of compression ratio `cr`, m³.
pub fn volume(g: &Geometry, cr: f64, phi: f64) -> f64 {
    g.displacement() / (cr - 1.0) + g.swept_volume(phi)
}

/// dV/dφ of the slider crank, m³/rad.
pub fn volume_rate(g: &Geometry, phi: f64) -> f64 {
    let (sin, cos) = phi.sin_cos();
    let l = g.rod_ratio;
    let root = (1.0 - l * l * sin * sin).max(1e-12).sqrt();
    PI / 4.0 * g.bore * g.bore * g.stroke / 2.0 * (sin + l * sin * cos / root)
}

/// One point of a mean trace: nominal angle φ, mean raw pressure, number of samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    pub angle: f64,
    pub pressure: f64,
    pub weight: f64,
}

/// Sums of every cylinder's samples by bin of its own angle, and its pegging samples.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct TraceAccumulator {
    sum_pressure: Vec<f64>,
    sum_angle: Vec<f64>,
    count: Vec<u32>,
    peg_pressure: [f64; CYLINDERS],
    peg_boost: [f64; CYLINDERS],
    peg_count: [u32; CYLINDERS],
}

impl TraceAccumulator {
    /// Takes one sample of every cylinder at ECU angle `crank_angle`; samples within `peg_window`
    /// of BDC before compression also go to the pegging sums with the boost pressure.
    pub fn sample(&mut self, crank_angle: f64, pressures: &[f64], boost: f64, peg_window: f64) {
        for (k, &p) in pressures.iter().enumerate().take(CYLINDERS) {
            self.sample_one(k, crank_angle, p, boost, peg_window);
        }
    }

    /// The same for cylinder `k` alone.
    pub fn sample_one(&mut self, k: usize, crank_angle: f64, p: f64, boost: f64, peg_window: f64) {
        if self.count.len() != CYLINDERS * BINS {
            self.clear();
        }
        if !p.is_finite() || k >= CYLINDERS {
            return;
        }
        let phi = firing_angle(crank_angle, k);
        let bin = (((phi + 2.0 * PI) / BIN) as usize).min(BINS - 1);
        let i = k * BINS + bin;
        self.sum_pressure[i] += p;
        self.sum_angle[i] += phi;
        self.count[i] += 1;
        if (phi + PI).abs() <= peg_window {
            self.peg_pressure[k] += p;
            self.peg_boost[k] += boost;
            self.peg_count[k] += 1;
        }
    }

    /// Empties the sums: allocated once, zeroed in place after that.
    pub fn clear(&mut self) {
        if self.count.len() == CYLINDERS * BINS {
            self.sum_pressure.fill(0.0);
            self.sum_angle.fill(0.0);
            self.count.fill(0);
        } else {
            self.sum_pressure = vec![0.0; CYLINDERS * BINS];
            self.sum_angle = vec![0.0; CYLINDERS * BINS];
            self.count = vec![0; CYLINDERS * BINS];
        }
        self.peg_pressure = [0.0; CYLINDERS];
        self.peg_boost = [0.0; CYLINDERS];
        self.peg_count = [0; CYLINDERS];
    }

    /// Cylinder `k`'s mean trace over the filled bins, in angle order.
    pub fn trace(&self, k: usize) -> Vec<Point> {
        if self.count.len() != CYLINDERS * BINS {
            return Vec::new();
        }
        (k * BINS..(k + 1) * BINS)
            .filter(|&i| self.count[i] > 0)
            .map(|i| {
                let n = self.count[i] as f64;
                Point { angle: self.sum_angle[i] / n, pressure: self.sum_pressure[i] / n, weight: n }
            })
            .collect()
    }

    /// Cylinder `k`'s mean trace with each sample position as one point. At a fixed step the
    /// samples fall at the same angles every cycle, drifting slowly (about 0.4° a second at 1 ms
    /// and rated speed), so a position's samples split between neighbouring bins, one of them
    /// filled by a few cycles only. The trapezoidal rule weights a point by the volume between
    /// its neighbours, not by its samples: a bin of two cycles read one cycle of a governor's
    /// kick (+21 % IMEP, TDC engine 8 of the benchmark at 25 % load) as 4.7 % of its cylinder's
    /// IMEP. A run of at most `POSITION_BINS` filled bins between empty ones is one position:
    /// one point, its samples' mean. Finer sampling fills every bin and keeps them all.
    pub fn by_position(&self, k: usize) -> Vec<Point> {
        if self.count.len() != CYLINDERS * BINS || k >= CYLINDERS {
            return Vec::new();
        }
        let bins = k * BINS..(k + 1) * BINS;
        let (count, angle, pressure) =
            (&self.count[bins.clone()], &self.sum_angle[bins.clone()], &self.sum_pressure[bins]);
        let point = |run: std::ops::Range<usize>| {
            let n: f64 = run.clone().map(|i| count[i] as f64).sum();
            let sum = |v: &[f64]| run.clone().map(|i| v[i]).sum::<f64>() / n;
            Point { angle: sum(angle), pressure: sum(pressure), weight: n }
        };
        let mut points = Vec::new();
        let mut i = 0;
        while i < BINS {
            let start = i;
            while i < BINS && count[i] > 0 {
                i += 1;
            }
            if i - start > POSITION_BINS {
                points.extend((start..i).map(|b| point(b..b + 1)));
            } else if i > start {
                points.push(point(start..i));
            }
            i += 1;
        }
        points
    }

    /// Mean raw reading and mean boost pressure near BDC before compression (None without samples).
    pub fn peg(&self, k: usize) -> Option<(f64, f64)> {
        let n = self.peg_count[k];
        (n > 0).then(|| (self.peg_pressure[k] / n as f64, self.peg_boost[k] / n as f64))
    }
}

/// Where the analysis looks, in angles from TDC (negative before it).
#[derive(Debug, Clone, Copy)]
pub struct AnalysisSettings {
    pub geometry: Geometry,
    pub compression_ratio: f64,
    /// compression window of the fit: after inlet closing …
    pub fit_start: f64,
    /// … and before the first injection
    pub fit_end: f64,
}

/// p_raw(φ) = base + amplitude·((V(φ − shift)/V_bdc)^−exponent − 1) on the compression window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Polytrope {
    /// the raw reading at BDC (pegging window's mean), Pa
    pub base: f64,
    pub amplitude: f64,
    pub exponent: f64,
    /// the piston's TDC on the nominal angle, rad
    pub shift: f64,
    /// condition number of the column-scaled normal equations of the last step
    pub condition: f64,
    /// rms residual, Pa
    pub residual: f64,
}

impl Polytrope {
    /// The fitted (motored) pressure at nominal angle `phi`, raw units.
    pub fn pressure(&self, s: &AnalysisSettings, phi: f64) -> f64 {
        let v_bdc = volume(&s.geometry, s.compression_ratio, PI);
        let u = volume(&s.geometry, s.compression_ratio, phi - self.shift) / v_bdc;
        self.base + self.amplitude * (u.powf(-self.exponent) - 1.0)
    }

    /// Rise of the fitted curve from BDC to the end of the window, both in the piston's own
    /// angle: (1 + g) times a rise that is the same for all cylinders at the same boost.
    pub fn rise(&self, s: &AnalysisSettings) -> f64 {
        self.rise_to(s, s.fit_end)
    }

    /// The rise from BDC to the piston's angle `phi`.
    pub fn rise_to(&self, s: &AnalysisSettings, phi: f64) -> f64 {
        let v_bdc = volume(&s.geometry, s.compression_ratio, PI);
        let u = volume(&s.geometry, s.compression_ratio, phi) / v_bdc;
        self.amplitude * (u.powf(-self.exponent) - 1.0)
    }
}

const FIT_ITERATIONS: usize = 12;
/// Gauss–Newton stops when the TDC step falls below this, rad.
const FIT_TOLERANCE: f64 = 1e-7;
/// A fitted TDC further than this from the nominal is not believed, rad (10°).
const MAX_SHIFT: f64 = 10.0 * PI / 180.0;

/// Least-squares fit of amplitude, exponent and TDC shift (from the raw reading `base` at BDC)
/// to the compression window of `trace`, weighted by each point's samples; Gauss–Newton on the
/// linearization in (A, n, δ) with normal equations, each solve by Cholesky. With `exponent`
/// given, n is held and only (A, δ) are fitted: n and δ are strongly correlated on a window
/// that ends before the pilot (the condition number of the scaled 3×3 system is of order 1e4),
/// and a small difference of heat loss between cylinders then reads as a TDC shift. None when
/// the window holds too few points or the equations are singular.
pub fn fit_polytrope(trace: &[Point], base: f64, exponent: Option<f64>, s: &AnalysisSettings) -> Option<Polytrope> {
    fit_polytrope_on(trace, base, exponent, None, (s.fit_start, s.fit_end), s)
}

/// The same on the nominal angles `window`, with n and δ each held when given. On a motored
/// cycle (a cylinder cut out) the window spans TDC: the pressure is nearly even about TDC and
/// its slope odd, so δ no longer trades against A and n (the TDC from a motored trace's
/// symmetry; the loss angle of heat transfer, Hohenberg SAE 790825, is common to all).
pub fn fit_polytrope_on(
    trace: &[Point],
    base: f64,
    exponent: Option<f64>,
    shift: Option<f64>,
    window: (f64, f64),
    s: &AnalysisSettings,
) -> Option<Polytrope> {
    let window: Vec<&Point> = trace.iter().filter(|q| q.angle >= window.0 && q.angle <= window.1).collect();
    if window.len() < 4 {
        return None;
    }
    let v_bdc = volume(&s.geometry, s.compression_ratio, PI);
    let held = exponent.is_some();
    let shift_held = shift.is_some();
    let (mut exponent, mut shift) = (exponent.unwrap_or(1.35), shift.unwrap_or(0.0));
    // amplitude alone is linear: the start
    let (mut su, mut sy) = (0.0, 0.0);
    for q in &window {
        let u = (volume(&s.geometry, s.compression_ratio, q.angle - shift) / v_bdc).powf(-exponent) - 1.0;
        su += q.weight * u * u;
        sy += q.weight * u * (q.pressure - base);
    }
    if su <= 0.0 {
        return None;
    }
    let mut amplitude = sy / su;
    let mut condition = f64::INFINITY;
    for _ in 0..FIT_ITERATIONS {
        let mut normal = Matrix3::<f64>::zeros();
        let mut rhs = Vector3::<f64>::zeros();
        for q in &window {
            let phi = q.angle - shift;
            let u = volume(&s.geometry, s.compression_ratio, phi) / v_bdc;
            let un = u.powf(-exponent);
            let model = amplitude * un;
            let j =
                Vector3::new(un - 1.0, -model * u.ln(), exponent * model / u * volume_rate(&s.geometry, phi) / v_bdc);
            normal += q.weight * j * j.transpose();
            rhs += q.weight * j * (q.pressure - base - model + amplitude);
        }
        // a held parameter: its row and column dropped
        for (i, hold) in [(1, held), (2, shift_held)] {
            if hold {
                for j in 0..3 {
                    normal[(i, j)] = 0.0;
                    normal[(j, i)] = 0.0;
                }
                normal[(i, i)] = 1.0;
                rhs[i] = 0.0;
            }
        }
        // scale the columns to unit diagonal: conditioning of the problem, not of its units
        let d = Vector3::from_fn(|i, _| normal[(i, i)].max(0.0).sqrt());
        if d.iter().any(|&x| x <= 0.0 || !x.is_finite()) {
            return None;
        }
        let scaled = Matrix3::from_fn(|i, j| normal[(i, j)] / (d[i] * d[j]));
        let eigen = SymmetricEigen::new(scaled).eigenvalues;
        let (lo, hi) = (eigen.min(), eigen.max());
        condition = if lo > 0.0 { hi / lo } else { f64::INFINITY };
        let step = scaled.cholesky()?.solve(&rhs.component_div(&d)).component_div(&d);
        if !step.iter().all(|x| x.is_finite()) {
            return None;
        }
        amplitude += step[0];
        exponent = (exponent + step[1]).clamp(1.0, 1.8);
        shift = (shift + step[2]).clamp(-MAX_SHIFT, MAX_SHIFT);
        if step[2].abs() < FIT_TOLERANCE && step[1].abs() < 1e-7 {
            break;
        }
    }
    let fit = Polytrope { base, amplitude, exponent, shift, condition, residual: 0.0 };
    let (mut ss, mut w) = (0.0, 0.0);
    for q in &window {
        let r = q.pressure - fit.pressure(s, q.angle);
        ss += q.weight * r * r;
        w += q.weight;
    }
    let fit = Polytrope { residual: (ss / w).sqrt(), ..fit };
    (amplitude > 0.0 && shift.abs() < MAX_SHIFT && condition.is_finite()).then_some(fit)
}

/// ∮ p dV / V_d of the raw mean trace with the piston's angle φ − `shift`, trapezoidal over the
/// points and closed across the cycle's end. The offset drops out over a closed cycle; the
/// result carries the sensor's gain.
pub fn imep(trace: &[Point], shift: f64, g: &Geometry) -> Option<f64> {
    if trace.len() < 8 {
        return None;
    }
    let mut work = 0.0;
    for (i, a) in trace.iter().enumerate() {
        let b = &trace[(i + 1) % trace.len()];
        let b_angle = if i + 1 == trace.len() { b.angle + CYCLE } else { b.angle };
        work += 0.5 * (a.pressure + b.pressure) * (g.swept_volume(b_angle - shift) - g.swept_volume(a.angle - shift));
    }
    Some(work / g.displacement())
}

/// Angle of TDC after which the normalized pressure ratio is taken as complete, rad (60°).
pub const RATIO_REFERENCE: f64 = PI / 3.0;

/// CA50 in the piston's angle by the pressure-ratio method (Matekunas, SAE 830337; SAE 860413):
/// PR = (p − o)/(p_motored − o) − 1 with the fitted polytrope as the motored pressure and `offset`
/// o from pegging, normalized to its value at 60° after TDC, its 50 % crossing interpolated by a
/// cubic through the four points about it. `fit.shift` aligns the motored curve with the trace;
/// `shift` is the TDC the result is measured from.
pub fn ca50(trace: &[Point], fit: &Polytrope, offset: f64, shift: f64, s: &AnalysisSettings) -> Option<f64> {
    let points: Vec<(f64, f64)> = trace
        .iter()
        .filter(|q| q.angle >= s.fit_end && q.angle <= fit.shift + RATIO_REFERENCE + 20.0 * BIN)
        .map(|q| {
            let motored = fit.pressure(s, q.angle) - offset;
            (q.angle, (q.pressure - offset) / motored - 1.0)
        })
        .collect();
    let reference_angle = fit.shift + RATIO_REFERENCE;
    let i = points.iter().position(|&(a, _)| a >= reference_angle)?;
    if i == 0 {
        return None;
    }
    let (a0, r0) = points[i - 1];
    let (a1, r1) = points[i];
    let reference = r0 + (r1 - r0) * (reference_angle - a0) / (a1 - a0);
    if reference.is_nan() || reference <= 0.0 {
        return None;
    }
    let norm: Vec<(f64, f64)> = points[..=i].iter().map(|&(a, r)| (a, r / reference)).collect();
    let j = norm.windows(2).position(|w| w[0].1 < 0.5 && w[1].1 >= 0.5)?;
    let crossing = if j >= 1 && j + 2 < norm.len() {
        cubic_crossing(&norm[j - 1..j + 3], 0.5)
    } else {
        let ((a0, r0), (a1, r1)) = (norm[j], norm[j + 1]);
        a0 + (0.5 - r0) / (r1 - r0) * (a1 - a0)
    };
    Some(crossing - shift)
}

/// Where the cubic through four points crosses `level` between the middle two (bisection; the
/// values there bracket the level).
fn cubic_crossing(p: &[(f64, f64)], level: f64) -> f64 {
    let lagrange = |x: f64| -> f64 {
        (0..4)
            .map(|i| {
                let li: f64 = (0..4).filter(|&j| j != i).map(|j| (x - p[j].0) / (p[i].0 - p[j].0)).product();
                li * p[i].1
            })
            .sum()
    };
    let (mut lo, mut hi) = (p[1].0, p[2].0);
    if (lagrange(lo) - level) * (lagrange(hi) - level) > 0.0 {
        // the cubic overshoots: fall back to the chord
        return p[1].0 + (level - p[1].1) / (p[2].1 - p[1].1) * (p[2].0 - p[1].0);
    }
    let rising = lagrange(hi) > lagrange(lo);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if (lagrange(mid) < level) == rising {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub const GEOMETRY: Geometry = Geometry { bore: 0.17, stroke: 0.215, rod_ratio: 0.25 };
    pub const DEG: f64 = PI / 180.0;
    pub const SETTINGS: AnalysisSettings =
        AnalysisSettings { geometry: GEOMETRY, compression_ratio: 15.0, fit_start: -140.0 * DEG, fit_end: -25.0 * DEG };
    const GAMMA: f64 = 1.35;

    /// A synthetic cycle in the piston's own angle: boost pressure in the gas exchange, a
    /// polytrope from BDC, Wiebe heat release (a = 6.9, m = 2) from `start` over `duration`
    /// integrated by the single-zone first law at constant γ (Heywood, sec. 10.2), blow-down
    /// to boost from 130° to 180° after TDC. Tabulated every 0.01°, from −360° to 360°.
    pub struct Cycle {
        table: Vec<f64>,
    }

    pub const FINE: f64 = 0.01 * DEG;

    impl Cycle {
        pub fn new(boost: f64, heat: f64, start: f64, duration: f64) -> Cycle {
            let n = (720.0 * DEG / FINE).round() as usize + 1;
            let mut table = vec![boost; n];
            let mut p = boost;
            let wiebe = |phi: f64| {
                if phi <= start {
                    0.0
                } else {
                    1.0 - (-6.9 * ((phi - start) / duration).powi(3)).exp()
                }
            };
            let v = |phi: f64| volume(&GEOMETRY, 15.0, phi);
            let mut evo = 0.0;
            for (i, slot) in table.iter_mut().enumerate() {
                let phi = -2.0 * PI + i as f64 * FINE;
                if phi < -PI {
                    continue;
                }
                if i > 0 && phi <= 130.0 * DEG {
                    // midpoint rule on d(pV^γ) = (γ−1) V^(γ−1) dQ
                    let (a, b) = (phi - FINE, phi);
                    let vm = v(0.5 * (a + b));
                    let dq = heat * (wiebe(b) - wiebe(a));
                    p = (p * v(a).powf(GAMMA) + (GAMMA - 1.0) * vm.powf(GAMMA - 1.0) * dq) / v(b).powf(GAMMA);
                    evo = p;
                } else if phi > 130.0 * DEG && phi <= PI {
                    let f = (phi - 130.0 * DEG) / (50.0 * DEG);
                    p = evo + (boost - evo) * f;
                } else if phi > PI {
                    p = boost;
                }
                *slot = p;
            }
            Cycle { table }
        }

        pub fn at(&self, phi: f64) -> f64 {
            let x = ((phi + 2.0 * PI).rem_euclid(CYCLE)) / FINE;
            let i = (x as usize).min(self.table.len() - 2);
            let f = x - i as f64;
            self.table[i] * (1.0 - f) + self.table[i + 1] * f
        }

        /// ∮ p dV / V_d on the fine table.
        pub fn imep(&self) -> f64 {
            let mut work = 0.0;
            for i in 0..self.table.len() - 1 {
                let (a, b) = (-2.0 * PI + i as f64 * FINE, -2.0 * PI + (i + 1) as f64 * FINE);
                work +=
                    0.5 * (self.table[i] + self.table[i + 1]) * (GEOMETRY.swept_volume(b) - GEOMETRY.swept_volume(a));
            }
            work / GEOMETRY.displacement()
        }
    }

    pub fn wiebe_ca50(start: f64, duration: f64) -> f64 {
        start + duration * (2f64.ln() / 6.9).powf(1.0 / 3.0)
    }

    pub const BOOST: f64 = 4.5e5;

    /// The trace of `cycles` cycles read by a sensor of gain `gain` and offset `offset` on a
    /// cylinder whose TDC is `shift` late, sampled every `step` of crank angle from `phase`.
    pub fn accumulate(
        cycle: &Cycle,
        shift: f64,
        gain: f64,
        offset: f64,
        step: f64,
        phase: f64,
        cycles: usize,
    ) -> TraceAccumulator {
        let boost = BOOST;
        let mut acc = TraceAccumulator::default();
        let samples = (cycles as f64 * CYCLE / step) as usize;
        for i in 0..samples {
            let crank = (phase + i as f64 * step).rem_euclid(CYCLE);
            let pressures: [f64; CYLINDERS] =
                std::array::from_fn(|k| (1.0 + gain) * cycle.at(firing_angle(crank, k) - shift) + offset);
            acc.sample(crank, &pressures, boost, 10.0 * DEG);
        }
        acc
    }

    fn rated() -> Cycle {
        Cycle::new(4.5e5, 6.0e3, -8.0 * DEG, 45.0 * DEG)
    }

    #[test]
    fn the_fit_recovers_tdc_and_the_gain_at_9_and_at_0_9_degrees() {
        let cycle = rated();
        // 9° steps with the same sample phase every cycle, and 0.9° steps
        for (step, phase, tolerance) in [(9.0 * DEG, 3.3 * DEG, 0.02 * DEG), (0.9 * DEG, 0.37 * DEG, 0.01 * DEG)] {
            let reference = accumulate(&cycle, 0.0, 0.0, 0.0, step, phase, 4);
            let skewed = accumulate(&cycle, 0.6 * DEG, 0.03, 0.4e5, step, phase, 4);
            let (p0, b0) = reference.peg(0).expect("pegging samples");
            let (p1, _) = skewed.peg(0).expect("pegging samples");
            assert!((p0 - b0).abs() < 0.01 * b0, "pegging {p0} vs {b0}");
            let f0 = fit_polytrope(&reference.trace(0), p0, None, &SETTINGS).expect("fit");
            let f1 = fit_polytrope(&skewed.trace(0), p1, None, &SETTINGS).expect("fit");
            let dshift = f1.shift - f0.shift;
            assert!((dshift - 0.6 * DEG).abs() < tolerance, "step {step}: shift {}", dshift / DEG);
            // the pegging window's mean of (V/V_bdc)^−n is not quite 1: a bias common to all
            assert!(f0.shift.abs() < 0.1 * DEG, "bias {}", f0.shift / DEG);
            let gain = f1.rise(&SETTINGS) / f0.rise(&SETTINGS);
            // within 0.1 %: the pegging samples sit 0.6° apart on the two pistons
            assert!((gain - 1.03).abs() < 1e-3, "step {step}: gain {gain}");
            assert!((f0.exponent - GAMMA).abs() < 2e-3, "{}", f0.exponent);
            assert!((f1.exponent - f0.exponent).abs() < 1e-3, "{}", f1.exponent);
            // a 3-parameter polytrope on 115° of compression: amplitude, exponent and TDC are
            // correlated, the scaled normal matrix' condition number is of order 1e4
            assert!(f0.condition < 1e5, "condition {}", f0.condition);
            assert!(f0.residual < 2e3, "residual {}", f0.residual);
            // with the exponent held at the others' value: the same answers, better conditioned
            let h = fit_polytrope(&skewed.trace(0), p1, Some(f0.exponent), &SETTINGS).expect("fit");
            assert!((h.shift - f0.shift - 0.6 * DEG).abs() < tolerance, "held: {}", (h.shift - f0.shift) / DEG);
            assert!((h.rise(&SETTINGS) / f0.rise(&SETTINGS) - 1.03).abs() < 1e-3);
            assert!(h.condition < f0.condition / 10.0, "{} vs {}", h.condition, f0.condition);
        }
    }

    /// At a fixed step the sample positions drift across the bins' edges, and the last cycles
    /// fill new bins alone. One cycle 20 % stronger among fifty moves the mean IMEP by 0.4 %:
    /// read over the positions it moves it by that share (0.37 %); over the bins it moved it by
    /// 9.8 %. At 0.9° every bin is filled and stays a point of its own.
    #[test]
    fn each_cycle_counts_alike_in_the_imep_of_drifting_samples() {
        let cycle = rated();
        let offset = firing_position(0) as f64 * CYCLE / CYLINDERS as f64;
        let read = |outlier: f64| {
            let mut acc = TraceAccumulator::default();
            for c in 0..50 {
                let scale = if c == 49 { outlier } else { 1.0 };
                // 0.6° of drift over the interval: the last two cycles cross into the next bins
                for j in 0..80 {
                    let phi = 0.43 * DEG + c as f64 * 0.012 * DEG + j as f64 * 9.0 * DEG - 2.0 * PI;
                    let crank = (phi + offset + 2.0 * PI).rem_euclid(CYCLE);
                    acc.sample_one(0, crank, scale * cycle.at(phi), BOOST, 10.0 * DEG);
                }
            }
            acc
        };
        let (even, uneven) = (read(1.0), read(1.2));
        let moved = |points: fn(&TraceAccumulator, usize) -> Vec<Point>| {
            imep(&points(&uneven, 0), 0.0, &GEOMETRY).expect("imep")
                / imep(&points(&even, 0), 0.0, &GEOMETRY).expect("imep")
                - 1.0
        };
        let (by_position, by_bin) = (moved(TraceAccumulator::by_position), moved(TraceAccumulator::trace));
        println!("one cycle 20 % strong moves the IMEP by {by_position:.5} over positions, {by_bin:.5} over bins");
        assert_eq!(even.by_position(0).len(), 80);
        // within a tenth of its share: the stronger cycle's samples lie 0.6° later than the
        // position's mean angle
        assert!((by_position - 0.2 / 50.0).abs() < 0.1 * 0.2 / 50.0, "{by_position}");
        let fine = accumulate(&cycle, 0.0, 0.0, 0.0, 0.9 * DEG, 0.37 * DEG, 2);
        assert_eq!(fine.by_position(0), fine.trace(0));
    }

    #[test]
    fn imep_from_the_corrected_trace() {
        let cycle = rated();
        let truth = cycle.imep();
        assert!(truth > 5e5 && truth < 30e5, "{truth}");
        for (step, phase, absolute, relative) in
            [(9.0 * DEG, 3.3 * DEG, 0.02, 2e-3), (0.9 * DEG, 0.37 * DEG, 2e-3, 2e-4)]
        {
            let reference = accumulate(&cycle, 0.0, 0.0, 0.0, step, phase, 2);
            let skewed = accumulate(&cycle, 0.6 * DEG, 0.03, 0.4e5, step, phase, 2);
            let plain = imep(&reference.trace(0), 0.0, &GEOMETRY).expect("imep");
            assert!((plain / truth - 1.0).abs() < absolute, "step {step}: {plain} vs {truth}");
            // the offset drops out; gain and TDC must be taken out
            let corrected = imep(&skewed.trace(0), 0.6 * DEG, &GEOMETRY).expect("imep") / 1.03;
            assert!((corrected / plain - 1.0).abs() < relative, "step {step}: {corrected} vs {plain}");
            let uncorrected = imep(&skewed.trace(0), 0.0, &GEOMETRY).expect("imep");
            assert!((uncorrected / plain - 1.0).abs() > 0.03, "a 0.6° error must show");
        }
    }

    #[test]
    fn ca50_by_the_pressure_ratio() {
        // The normalized pressure ratio weights heat released by V^(γ−1) at its angle, so its
        // CA50 is not the Wiebe CA50 exactly: within 1° absolutely, and a 2° later burn (with
        // gain, offset and TDC errors) reads 2° ± 0.1° later at 9° and at 0.9° steps
        let (start, duration) = (-8.0 * DEG, 45.0 * DEG);
        let early = Cycle::new(4.5e5, 6.0e3, start, duration);
        let late = Cycle::new(4.5e5, 6.0e3, start + 2.0 * DEG, duration);
        for (step, phase, tolerance) in [(9.0 * DEG, 3.3 * DEG, 0.1 * DEG), (0.9 * DEG, 0.37 * DEG, 0.1 * DEG)] {
            let mut estimates = Vec::new();
            for (cycle, shift, gain, offset) in [(&early, 0.0, 0.0, 0.0), (&late, 0.5 * DEG, -0.02, -0.3e5)] {
                let acc = accumulate(cycle, shift, gain, offset, step, phase, 2);
                let (p, b) = acc.peg(0).expect("pegging samples");
                let fit = fit_polytrope(&acc.trace(0), p, None, &SETTINGS).expect("fit");
                let value = ca50(&acc.trace(0), &fit, p - (1.0 + gain) * b, fit.shift, &SETTINGS).expect("ca50");
                estimates.push(value);
            }
            let truth = wiebe_ca50(start, duration);
            assert!((estimates[0] - truth).abs() < 1.0 * DEG, "{} vs {}", estimates[0] / DEG, truth / DEG);
            let difference = estimates[1] - estimates[0];
            assert!((difference - 2.0 * DEG).abs() < tolerance, "step {step}: {}", difference / DEG);
        }
    }

    #[test]
    fn too_few_points_or_a_flat_trace_give_no_fit() {
        let flat = [Point { angle: -1.0, pressure: 1e5, weight: 1.0 }; 3];
        assert!(fit_polytrope(&flat, 0.0, None, &SETTINGS).is_none());
        let constant: Vec<Point> =
            (0..40).map(|i| Point { angle: -2.4 + i as f64 * 0.05, pressure: 0.0, weight: 0.0 }).collect();
        assert!(fit_polytrope(&constant, 0.0, Some(1.3), &SETTINGS).is_none());
        assert!(imep(&flat, 0.0, &GEOMETRY).is_none());
    }
}
