//! Strategy 1's estimate of each cylinder's work deviation: the speed stage's observation fused
//! with the exhaust temperatures. What the speed observes well corrects what the temperatures
//! get wrong (thermocouple bias, the exhaust heat of late combustion), and the temperatures cover
//! the patterns the half orders cannot see.
//!
//! A hierarchical linear-Gaussian model of the engine's open-loop pattern (x: each cylinder's
//! work over the mean, less 1, at ratios 1; balance_observer.rs refers the measurements to it):
//! - pattern x ~ N(0, σp²·P₀), P₀ the centring projection (the governor holds the total);
//! - speed d = A·x + n, n ~ N(0, N) (speed_stage.rs);
//! - temperatures t_k = α·x_k + c + e_k, e_k ~ N(0, σt² + v_k): a cylinder's reading over the
//!   mean per unit rise; α how much of a unit of work the temperature shows (a flow error heats
//!   the exhaust less than its share of the rise), c the common level, e what makes a reading
//!   differ from its cylinder's work (thermocouple bias, the exhaust heat of late combustion),
//!   v_k the extra variance of a reading found implausible (0 for the others).
//!
//! σp, σt and α range over a grid, c is found by generalized least squares at each grid point,
//! and x is the posterior mean over the whole grid, each point weighted by the marginal
//! likelihood of (d, t) there (a flat prior over the grid: the speed gives the work's scale where
//! it sees it). A bias kind makes σt large against what the speed sees, and the temperatures lose
//! weight in the patterns the speed cannot check; a flow kind makes σt small, and they keep it.
//!
//! Averaged, not taken at the likeliest point: where the speed sees the pattern's scale only
//! weakly, the likelihood is nearly flat in α and its maximum lands anywhere on the grid. Measured
//! at the benchmark's first interval (flow, delay, coking kinds, engines 0–5, loads 25/50/100 %):
//! the estimate's slope on the true pattern had an RMS error from 1 of 0.19, 0.20 and 0.16 at the
//! likeliest point (0.70 to 1.47; flow engine 4 at 50 % load: α 0.70 where its temperatures
//! rise 0.97 per unit of work, and the loop overshot to 0.7 % reversed), 0.08, 0.09 and 0.10
//! averaged.
//!
//! The estimate carries its evidence: how much likelier the measurements are with a work
//! pattern than with none (`WORK_EVIDENCE` gates the loop's steps).

use std::ops::AddAssign;

use nalgebra::{SMatrix, SVector};
use signals::cylinders::CYLINDERS;

use crate::crank_orders::COMPONENTS;
use crate::speed_stage::{SpeedObservation, Work};

const JOINT: usize = COMPONENTS + CYLINDERS;
type Joint = SVector<f64, JOINT>;
type JointMatrix = SMatrix<f64, JOINT, JOINT>;
type Square = SMatrix<f64, CYLINDERS, CYLINDERS>;

/// Grid of the standard deviations searched (relative work), logarithmic: 0.05 % .. 8 %.
const GRID: usize = 13;
/// Grid of α searched: 0.5 .. 1.3.
const SCALES: [f64; 9] = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3];
const SD_LOW: f64 = 5e-4;
const SD_HIGH: f64 = 0.08;
/// Standard deviation left to the mean of x (the governor's part): nearly none.
const MEAN_SD: f64 = 1e-4;
/// Variance given to a missing reading (failed or shielded): no information.
const MISSING_VARIANCE: f64 = 1e4;

/// P₀ = I − 11ᵀ/n: removes the mean.
pub fn centring() -> Square {
    Square::identity() - Square::from_element(1.0 / CYLINDERS as f64)
}

/// The temperatures as the estimator takes them.
#[derive(Debug, Clone, Copy)]
pub struct TemperatureReading {
    /// each reading less the mean of the used ones, over the rise per unit fuel
    pub relative: [f64; CYLINDERS],
    pub used: [bool; CYLINDERS],
    /// variance each reading carries beyond the fitted temperature noise (0 sound; large when
    /// implausible: a fixed amount, not a multiple of σt², which a biased reading would otherwise
    /// still drive up for all)
    pub extra_variance: [f64; CYLINDERS],
}

#[derive(Debug, Clone, Copy)]
pub struct Fused {
    /// each cylinder's relative work deviation, estimated (the posterior mean over the grid)
    pub work: [f64; CYLINDERS],
    /// σp, σt and α at the likeliest grid point
    pub pattern_sd: f64,
    pub temperature_sd: f64,
    pub scale: f64,
    /// each used reading less what the estimate implies (relative units; 0 when unused)
    pub residual: [f64; CYLINDERS],
    /// the marginal log-likelihood of the measurements at the chosen grid point (comparable
    /// between weightings of the same readings)
    pub log_likelihood: f64,
    /// its gain over the likeliest fit without a work pattern: how much likelier the
    /// measurements are with the cylinders' work unequal
    pub evidence: f64,
}

struct Fit {
    log_likelihood: f64,
    level: f64,
    x: Work,
}

fn fit(obs: &SpeedObservation, t: &TemperatureReading, sd: Spreads, signature_size: Option<f64>) -> Option<Fit> {
    let Spreads { pattern_sd, temperature_sd, scale } = sd;
    let signature_size = signature_size.unwrap_or(pattern_sd);
    let covariance_x =
        centring() * (pattern_sd * pattern_sd) + Square::from_element(MEAN_SD * MEAN_SD / CYLINDERS as f64);
    // H = [A; I]: the joint covariance H Σx Hᵀ + noise
    let h = SMatrix::<f64, JOINT, CYLINDERS>::from_fn(|r, k| {
        if r < COMPONENTS {
            obs.signature[(r, k)]
        } else if r - COMPONENTS == k {
            scale
        } else {
            0.0
        }
    });
    let temperature_noise = Joint::from_fn(|r, _| {
        let k = r.saturating_sub(COMPONENTS);
        match (r < COMPONENTS, t.used[k]) {
            (true, _) => 0.0,
            (false, true) => temperature_sd * temperature_sd + t.extra_variance[k],
            (false, false) => MISSING_VARIANCE,
        }
    });
    let mut s: JointMatrix = h * covariance_x * h.transpose() + JointMatrix::from_diagonal(&temperature_noise);
    s.fixed_view_mut::<COMPONENTS, COMPONENTS>(0, 0).add_assign(&obs.covariance_at(signature_size));
    let chol = s.cholesky()?;
    let z = Joint::from_fn(|r, _| {
        if r < COMPONENTS {
            obs.deviation[r]
        } else if t.used[r - COMPONENTS] {
            t.relative[r - COMPONENTS]
        } else {
            0.0
        }
    });
    // the level c of the temperatures: generalized least squares
    let f = Joint::from_fn(|r, _| if r >= COMPONENTS { 1.0 } else { 0.0 });
    let s_inv_f = chol.solve(&f);
    let s_inv_z = chol.solve(&z);
    let level = f.dot(&s_inv_z) / f.dot(&s_inv_f).max(1e-300);
    let residual = z - f * level;
    let s_inv_r = chol.solve(&residual);
    let log_det: f64 = chol.l().diagonal().iter().map(|d| 2.0 * d.ln()).sum();
    let log_likelihood = -0.5 * (log_det + residual.dot(&s_inv_r));
    let x = covariance_x * h.transpose() * s_inv_r;
    log_likelihood.is_finite().then_some(Fit { log_likelihood, level, x })
}

fn grid(i: usize) -> f64 {
    SD_LOW * (SD_HIGH / SD_LOW).powf(i as f64 / (GRID - 1) as f64)
}

/// One point of the grid searched.
#[derive(Debug, Clone, Copy)]
struct Spreads {
    pattern_sd: f64,
    temperature_sd: f64,
    scale: f64,
}

/// What the grid search finds over the pattern spreads `patterns` (indices into the grid; 0..1
/// alone: no work pattern) and every other spread: the likeliest grid point with its fit, and
/// the posterior means over the whole grid (each point weighted by its marginal likelihood, a
/// flat prior over the grid) of the pattern and of the temperatures it implies (α·x + c).
struct Search {
    best: Fit,
    spreads: Spreads,
    work: Work,
    fitted: Work,
}

fn search(
    obs: &SpeedObservation,
    t: &TemperatureReading,
    signature_size: Option<f64>,
    patterns: std::ops::Range<usize>,
) -> Option<Search> {
    let mut found: Option<Search> = None;
    // weights relative to the largest log-likelihood so far, rescaled when it grows
    let mut weight_sum = 0.0;
    for i in patterns {
        for j in 0..GRID {
            for &scale in &SCALES {
                let spreads = Spreads { pattern_sd: grid(i), temperature_sd: grid(j), scale };
                let Some(f) = fit(obs, t, spreads, signature_size) else { continue };
                let fitted = (f.x * scale).add_scalar(f.level);
                let s = match found.as_mut() {
                    None => {
                        weight_sum = 1.0;
                        found = Some(Search { work: f.x, fitted, best: f, spreads });
                        continue;
                    }
                    Some(s) => s,
                };
                let gain = f.log_likelihood - s.best.log_likelihood;
                let (old, new) = if gain > 0.0 { ((-gain).exp(), 1.0) } else { (1.0, gain.exp()) };
                s.work = (s.work * (old * weight_sum) + f.x * new) / (old * weight_sum + new);
                s.fitted = (s.fitted * (old * weight_sum) + fitted * new) / (old * weight_sum + new);
                weight_sum = old * weight_sum + new;
                if gain > 0.0 {
                    s.best = f;
                    s.spreads = spreads;
                }
            }
        }
    }
    found
}

/// The fused estimate (None when no grid point could be solved).
///
/// The signature's calibration error enters the speed as δA·x, of variance |x|² per unit of the
/// signature noise. The first search sizes it by the grid's σp (the prior's |x|²), the second by
/// the pattern the first estimated, the same at every grid point. Sized by σp alone, it made a
/// small pattern seen through a large α likelier for the noise it implied: flow engine 8 of the
/// benchmark at 75 % load fitted α at the grid's edge, 1.3, where its temperatures rise 1.09
/// per unit of work, and the loop removed 68 % of the spread. Sized by the temperatures'
/// pattern from the start, it made the speed too noisy to contradict biased thermocouples on a
/// uniform engine.
pub fn fuse(obs: &SpeedObservation, t: &TemperatureReading) -> Option<Fused> {
    let first = search(obs, t, None, 0..GRID)?;
    let size = (first.work.norm_squared() / CYLINDERS as f64).sqrt().max(SD_LOW);
    let found = search(obs, t, Some(size), 0..GRID)?;
    let without_pattern = search(obs, t, Some(size), 0..1).map_or(f64::NEG_INFINITY, |w| w.best.log_likelihood);
    let Search { best, spreads, work, fitted } = found;
    let residual = std::array::from_fn(|k| if t.used[k] { t.relative[k] - fitted[k] } else { 0.0 });
    Some(Fused {
        work: std::array::from_fn(|k| work[k]),
        pattern_sd: spreads.pattern_sd,
        temperature_sd: spreads.temperature_sd,
        scale: spreads.scale,
        residual,
        log_likelihood: best.log_likelihood,
        evidence: best.log_likelihood - without_pattern,
    })
}

/// Evidence (log-likelihood gain over no work pattern) below which the estimate moves no ratio:
/// the measurements 12 times likelier with a work pattern. With none, fitting σp and α as well
/// gains about half a χ² of two degrees of freedom, beyond 2.5 with probability e^-2.5 = 8 %;
/// the compensation counter stops what passes by chance (fuel_compensation.rs). Measured at the
/// benchmark's first interval: engines of uniform work 0–3.3 (thermocouple bias, TDC, valve
/// flow; every one the loop had unbalanced 1.4–2.1), flow errors 4.4 and more, coking 5.0,
/// injector delays 3.6, the flow-spread-only engine (1.7 %) with one thermocouple weighted down
/// 2.9–3.1 (5.2–5.4 with all 20).
pub const WORK_EVIDENCE: f64 = 2.5;

/// Log-likelihood gain that makes a reading an outlier: the measurements 100 times likelier with
/// it weighted down than with it as one of the others. Measured: the reading furthest off gains
/// nothing on a clean synthetic engine and 0.7 on the benchmark's flow-error engine 0 at rated
/// load (injector −9 %); one thermocouple 45 K high on an engine of 1.7 % flow spread gains 9 at
/// 50 % load and 6 at rated, one 25 K high only 3 at 50 % load (not found: the speed there does
/// not tell the pattern from noise well enough).
const OUTLIER_EVIDENCE: f64 = 4.6;

/// The reading furthest from what its cylinder's estimate implies, if it is beyond `limit`
/// (relative units) and the measurements are better explained with it weighted down (an extra
/// variance `extra`) than with it as one of the others, with the fit that weights it down;
/// readings already weighted down are not candidates. One reading's bias otherwise enters the
/// fit as every reading's noise, and the temperatures lose their weight against the speed: on
/// an engine with a 1.7 % flow spread and one thermocouple 25 K high the loop never moved a
/// ratio. The limit alone would judge a spread the speed has not yet confirmed as faults: on a
/// flow-error engine at rated load (injectors −9 … +8 %) it reported six of the most unequal
/// cylinders at the first interval, and the loop left them (3.3 %).
pub fn outlier(
    obs: &SpeedObservation,
    reading: &TemperatureReading,
    fused: &Fused,
    limit: f64,
    extra: f64,
) -> Option<(usize, Fused)> {
    let k = (0..CYLINDERS)
        .filter(|&k| reading.used[k] && reading.extra_variance[k] == 0.0 && fused.residual[k].abs() > limit)
        .max_by(|&a, &b| fused.residual[a].abs().total_cmp(&fused.residual[b].abs()))?;
    let mut trial = *reading;
    trial.extra_variance[k] = extra;
    let alternative = fuse(obs, &trial)?;
    (alternative.log_likelihood - fused.log_likelihood > OUTLIER_EVIDENCE).then_some((k, alternative))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::speed_stage::{Components, Signature};

    /// A signature that sees a pattern's half of the space well (as the low half orders do)
    /// and the rest not at all.
    fn half_seeing() -> Signature {
        Signature::from_fn(|r, k| {
            let m = (r / 2 * 2 + 1) as f64;
            let phase = m * k as f64 * std::f64::consts::PI / CYLINDERS as f64;
            1e-3 * if r % 2 == 0 { phase.cos() } else { -phase.sin() }
        })
    }

    fn reading(relative: [f64; CYLINDERS]) -> TemperatureReading {
        TemperatureReading { relative, used: [true; CYLINDERS], extra_variance: [0.0; CYLINDERS] }
    }

    fn pattern(seed: u64, sd: f64) -> [f64; CYLINDERS] {
        // a fixed pseudo-random centred pattern
        let mut state = seed;
        let mut out = [0.0; CYLINDERS];
        for v in out.iter_mut() {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            *v = ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * sd * 12f64.sqrt();
        }
        let mean = out.iter().sum::<f64>() / CYLINDERS as f64;
        out.map(|v| v - mean)
    }

    fn observation(x: &[f64; CYLINDERS]) -> SpeedObservation {
        let a = half_seeing();
        let deviation = a * Work::from_column_slice(x);
        SpeedObservation {
            signature: a,
            deviation,
            covariance: SMatrix::identity() * 1e-12,
            signature_noise: SVector::zeros(),
            block_noise: SVector::repeat(1e-12),
            wander: SVector::zeros(),
        }
    }

    fn rms(v: &[f64]) -> f64 {
        (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
    }

    /// A flow-like engine: the temperatures tell the truth, the speed agrees; the estimate is
    /// the pattern.
    #[test]
    fn true_temperatures_are_trusted() {
        let x = pattern(1, 0.02);
        let fused = fuse(&observation(&x), &reading(x)).expect("fit");
        let error: Vec<f64> = (0..CYLINDERS).map(|k| fused.work[k] - x[k]).collect();
        assert!(rms(&error) < 0.1 * rms(&x), "{} of {}", rms(&error), rms(&x));
        assert!(fused.evidence > WORK_EVIDENCE, "{}", fused.evidence);
    }

    /// A flow-like engine whose temperatures rise 1.1 per unit of work, seen by a speed whose
    /// signature carries a calibration error of the size the type's tables have (its noise as
    /// large as the interval's at a 3 % pattern): α is found, not pushed to the grid's edge, and
    /// the estimate keeps the pattern's scale (slope of estimate on truth within 10 % of 1).
    #[test]
    fn the_signature_error_does_not_shrink_a_large_pattern() {
        let x = pattern(5, 0.03);
        let t = x.map(|v| 1.1 * v);
        let mut obs = observation(&x);
        obs.covariance = SMatrix::identity() * 1e-10;
        let size = (CYLINDERS - 1) as f64 * 0.03 * 0.03;
        obs.signature_noise = SVector::repeat(2.5e-9 / size);
        let fused = fuse(&obs, &reading(t)).expect("fit");
        let slope = (0..CYLINDERS).map(|k| fused.work[k] * x[k]).sum::<f64>()
            / (0..CYLINDERS).map(|k| x[k] * x[k]).sum::<f64>();
        assert!((fused.scale - 1.1).abs() <= 0.15, "α {}", fused.scale);
        assert!((slope - 1.0).abs() < 0.1, "slope {slope}");
    }

    /// Gaussian draws (Box–Muller on a fixed linear congruential sequence).
    fn normal_draws(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        let mut uniform = move || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        move || (-2.0 * uniform().ln()).sqrt() * (std::f64::consts::TAU * uniform()).cos()
    }

    /// A pattern whose scale the speed sees only to about ±70 % (its noise that large against
    /// A·x), temperatures that rise 1 per unit of work: over 24 draws of the speed's noise the
    /// averaged estimate keeps the pattern's scale better than the likeliest grid point, which
    /// lands wherever the nearly flat likelihood peaks along α·σp (RMS error of the slope of
    /// estimate on truth: 0.17 averaged, 0.24 likeliest).
    #[test]
    fn a_weakly_seen_scale_is_averaged_not_picked() {
        let x = pattern(4, 0.022);
        let clean = observation(&x);
        let noise_sd = 0.7 * clean.deviation.norm() / (COMPONENTS as f64).sqrt();
        let mut draw = normal_draws(11);
        let slope = |w: &Work| w.dot(&Work::from_column_slice(&x)) / x.iter().map(|v| v * v).sum::<f64>();
        let (mut averaged, mut likeliest) = (0.0, 0.0);
        let draws = 24;
        for _ in 0..draws {
            let mut obs = clean.clone();
            // half of the noise the interval's, half the signature's calibration error at x's size
            obs.covariance = SMatrix::identity() * (0.5 * noise_sd * noise_sd);
            let size = (CYLINDERS - 1) as f64 * x.iter().map(|v| v * v).sum::<f64>() / CYLINDERS as f64;
            obs.signature_noise = SVector::repeat(0.5 * noise_sd * noise_sd / size);
            obs.deviation += Components::from_fn(|_, _| noise_sd * draw());
            let fused = fuse(&obs, &reading(x)).expect("fit");
            averaged += (slope(&Work::from_column_slice(&fused.work)) - 1.0).powi(2);
            let size = (fused.work.iter().map(|w| w * w).sum::<f64>() / CYLINDERS as f64).sqrt();
            let best = search(&obs, &reading(x), Some(size), 0..GRID).expect("fit").best;
            likeliest += (slope(&best.x) - 1.0).powi(2);
        }
        let (averaged, likeliest) = ((averaged / draws as f64).sqrt(), (likeliest / draws as f64).sqrt());
        assert!(averaged < 0.2, "averaged {averaged:.3}, likeliest {likeliest:.3}");
        assert!(averaged < 0.85 * likeliest, "averaged {averaged:.3}, likeliest {likeliest:.3}");
    }

    /// A bias-like engine: uniform work, temperatures biased by 2 %: the speed sees nothing, so
    /// the temperatures lose their weight and the estimate stays far below the bias.
    #[test]
    fn biased_temperatures_on_a_uniform_engine_are_not_followed() {
        let bias = pattern(2, 0.02);
        let fused = fuse(&observation(&[0.0; CYLINDERS]), &reading(bias)).expect("fit");
        assert!(rms(&fused.work) < 0.3 * rms(&bias), "{} of {}", rms(&fused.work), rms(&bias));
        assert!(fused.temperature_sd > 0.01, "{}", fused.temperature_sd);
        assert!(fused.evidence < WORK_EVIDENCE, "{}", fused.evidence);
    }

    /// A reading whose cylinder's work the speed contradicts leaves a residual of its size.
    #[test]
    fn a_gross_bias_shows_in_its_residual() {
        let x = pattern(3, 0.02);
        let mut t = x;
        t[7] += 0.06;
        let fused = fuse(&observation(&x), &reading(t)).expect("fit");
        let worst = (0..CYLINDERS).max_by(|&a, &b| fused.residual[a].abs().total_cmp(&fused.residual[b].abs()));
        assert_eq!(worst, Some(7));
        assert!(fused.residual[7] > 0.02, "{}", fused.residual[7]);
    }

    /// One reading 8 % or 12 % off on an engine whose temperatures are otherwise right: it is
    /// the outlier, and without it the estimate is the pattern; on the clean engine no reading is.
    #[test]
    fn one_gross_bias_is_an_outlier_and_the_others_keep_their_weight() {
        let x = pattern(3, 0.017);
        let noise = pattern(9, 0.002);
        let (limit, extra) = (0.05, 100.0 * 0.05 * 0.05);
        let clean: [f64; CYLINDERS] = std::array::from_fn(|k| x[k] + noise[k]);
        let fused = fuse(&observation(&x), &reading(clean)).expect("fit");
        assert!(outlier(&observation(&x), &reading(clean), &fused, 0.0, extra).is_none());
        for gross in [0.08, 0.12] {
            let mut t = clean;
            t[4] += gross;
            let fused = fuse(&observation(&x), &reading(t)).expect("fit");
            let (k, without) = outlier(&observation(&x), &reading(t), &fused, limit, extra).expect("an outlier");
            assert_eq!(k, 4);
            let error: Vec<f64> = (0..CYLINDERS).map(|k| without.work[k] - x[k]).collect();
            assert!(rms(&error) < 0.2 * rms(&x), "{gross}: {} of {}", rms(&error), rms(&x));
        }
    }
}
