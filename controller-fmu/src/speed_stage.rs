//! Strategy 1's instantaneous-speed stage: what the crank speed's half orders (crank_orders.rs)
//! say about each cylinder's work, through the engine type's speed signature held as ECU
//! calibration (speed_signature_table.rs, recorded on a calibration engine by
//! scripts/speed_calibration.py). Linear about the balanced engine: d = y − y₀(q) = A(q)·x + n,
//! with y the measured half-order components, y₀ the balanced engine's own (the flexible shaft
//! and the charge's position along the banks give a uniform engine half orders of its own),
//! A the response to one cylinder's relative work, x each cylinder's relative work deviation,
//! q the governor's fuel demand, n the measurement noise. Other errors move the half orders
//! without the work the loop can correct: a cylinder's TDC shift s moves its whole pressure
//! trace, and so the phase of its torque harmonics (B·s), its valve flow c its charge and
//! compression torque (C·c). Their signatures are calibrated too, and their build tolerances
//! enter the noise: N = N_measure + σs²·BBᵀ + σc²·CCᵀ, so that the estimator trusts the speed
//! only where work, not these, is what moves it. The signature is that of the shaft at the
//! calibration speed: away from it the stage has no observation.

use nalgebra::{SMatrix, SVector};
use signals::cylinders::CYLINDERS;

use crate::crank_orders::{OrderMeans, COMPONENTS};
use crate::speed_signature_table as table;

pub type Signature = SMatrix<f64, COMPONENTS, CYLINDERS>;
pub type Components = SVector<f64, COMPONENTS>;
pub type Covariance = SMatrix<f64, COMPONENTS, COMPONENTS>;
pub type Work = SVector<f64, CYLINDERS>;

/// Relative distance from the calibration speed within which the signature holds (the shaft's
/// response moves with the excitation frequency: 3 % moves order 3.5 by 2.6 Hz near the 80 Hz
/// mode).
const SPEED_TOLERANCE: f64 = 0.03;
/// Fuel demands beyond the calibrated ones by more than this fraction are not extrapolated.
const FUEL_MARGIN: f64 = 0.1;
/// Build tolerances the ECU is calibrated for (standard deviations): a cylinder's TDC against
/// the crank's angle clock (cam drive and crank-throw assembly, 0.25° CA) and its valve-flow
/// coefficient (port casting and valve seats, 1.5 %).
const TDC_TOLERANCE: f64 = 0.25 * std::f64::consts::PI / 180.0;
const VALVE_FLOW_TOLERANCE: f64 = 0.015;
/// The calibration's run-to-run spread, pooled over an order's cosine and sine part (six
/// degrees of freedom from four runs each), is taken at its 95 % upper confidence bound:
/// variance × 6/χ²₀.₀₅(6) = 6/1.635. Four runs give a spread uncertain by a factor of two either
/// way, and an interval whose noise is underrated makes a balanced engine look unbalanced.
const SPREAD_UPPER_BOUND: f64 = 6.0 / 1.635;
/// Prior standard deviation of a cylinder's relative work for `speed_cv` (the size of the
/// as-built engine's largest errors): patterns the speed sees only weakly shrink towards 0.
const WORK_PRIOR: f64 = 0.03;

/// One interval's observation of the cylinders' work by the crank speed.
#[derive(Debug, Clone)]
pub struct SpeedObservation {
    pub signature: Signature,
    /// measured less balanced half-order components
    pub deviation: Components,
    /// covariance of `deviation` not due to work: the interval's noise, the calibration's, and
    /// the TDC and valve-flow tolerances through their signatures
    pub covariance: Covariance,
    /// variance of each component of A·x per unit |x|²: the signature's own calibration error
    /// (the runs' spread over how strongly they moved each cylinder) and its error on whole
    /// patterns (validated on engines with every injector off)
    pub signature_noise: Components,
    /// variance of each component from the scatter of the interval's own blocks: new in each
    /// interval
    pub block_noise: Components,
    /// the calibration's run-to-run spread (variance): the most the engine's slow wander may add
    /// from one interval to the next; the rest of it is fixed over a run
    pub wander: Components,
}

impl SpeedObservation {
    /// The noise covariance for a pattern of standard deviation `pattern_sd` per cylinder: the
    /// signature's calibration error grows with the pattern it is applied to.
    pub fn covariance_at(&self, pattern_sd: f64) -> Covariance {
        let size = (CYLINDERS - 1) as f64 * pattern_sd * pattern_sd;
        self.covariance + Covariance::from_diagonal(&(self.signature_noise * size))
    }
}

/// Linear interpolation weights of `fuel` between the calibrated demands (None out of range).
fn bracket(fuel: f64) -> Option<(usize, f64)> {
    let f = &table::FUEL;
    let n = f.len();
    if n == 0 || !(fuel >= f[0] * (1.0 - FUEL_MARGIN) && fuel <= f[n - 1] * (1.0 + FUEL_MARGIN)) {
        return None;
    }
    if n == 1 {
        return Some((0, 0.0));
    }
    let i = (0..n - 1).find(|&i| fuel <= f[i + 1]).unwrap_or(n - 2);
    Some((i, ((fuel - f[i]) / (f[i + 1] - f[i])).clamp(0.0, 1.0)))
}

/// The observation of an interval's `orders` at fuel demand `fuel` and mean speed `speed`.
pub fn observe(orders: &OrderMeans, fuel: f64, speed: f64) -> Option<SpeedObservation> {
    if (speed / table::CALIBRATION_SPEED - 1.0).abs() > SPEED_TOLERANCE {
        return None;
    }
    let (i, w) = bracket(fuel)?;
    let j = (i + 1).min(table::FUEL.len() - 1);
    let mix = |a: f64, b: f64| a + w * (b - a);
    let signature = Signature::from_fn(|r, k| mix(table::SIGNATURE[i][r][k], table::SIGNATURE[j][r][k]));
    let deviation = Components::from_fn(|r, _| orders.mean[r] - mix(table::BALANCED[i][r], table::BALANCED[j][r]));
    // the run-to-run spread of the calibration: how far this run's half orders may lie from the
    // table besides its blocks' scatter (the resonant orders follow the governor's slow speed
    // changes; the table's own error, a mean of four runs, is within the bound). Most of it
    // stays over a run: from one interval to the next, flow engine 4 of the benchmark at 50 %
    // load (open loop, 17 intervals) scattered by 0.7–1.4 times the block error, while the
    // spread is 3–25 times it; as-built engine 3 at 75 % by up to 4 times at order 4.5.
    let spread = Components::from_fn(|r, _| {
        let pair = r - r % 2;
        let square = |c: usize| mix(table::BALANCED_ERROR[i][c], table::BALANCED_ERROR[j][c]).powi(2);
        SPREAD_UPPER_BOUND * 0.5 * (square(pair) + square(pair + 1))
    });
    let measurement = Components::from_fn(|r, _| orders.variance[r] + spread[r]);
    // the signature's error: the single-cylinder runs' statistics, and its error validated on
    // whole patterns (twenty cylinders off together move the half orders otherwise than the sum
    // of their signatures: flow engine 4 of the benchmark at rated load, order 4.5's sine part
    // −0.5e-5 where A·x predicts −6.3e-5)
    let validated = Components::from_fn(|r, _| mix(table::SIGNATURE_ERROR[i][r], table::SIGNATURE_ERROR[j][r]));
    let signature_noise = spread / mix(table::SIGNATURE_DESIGN[i], table::SIGNATURE_DESIGN[j]) + validated;
    let shift = Signature::from_fn(|r, k| mix(table::SHIFT_SIGNATURE[i][r][k], table::SHIFT_SIGNATURE[j][r][k]));
    let charge = Signature::from_fn(|r, k| mix(table::CHARGE_SIGNATURE[i][r][k], table::CHARGE_SIGNATURE[j][r][k]));
    let covariance = Covariance::from_diagonal(&measurement)
        + shift * shift.transpose() * (TDC_TOLERANCE * TDC_TOLERANCE)
        + charge * charge.transpose() * (VALVE_FLOW_TOLERANCE * VALVE_FLOW_TOLERANCE);
    let block_noise = Components::from_column_slice(&orders.variance);
    // a change between intervals is weighted by its blocks' scatter (balance_observer.rs): an
    // interval without any (a speed held constant by the master) observes nothing
    let scattered = block_noise.iter().all(|&v| v > 0.0 && v.is_finite());
    if !(deviation.iter().chain(covariance.iter()).all(|v| v.is_finite()) && scattered) {
        return None;
    }
    Some(SpeedObservation { signature, deviation, covariance, signature_noise, block_noise, wander: spread })
}

/// The work pattern the speed alone implies (prior N(0, WORK_PRIOR²) per cylinder, zero mean):
/// x = σ²Aᵀ(σ²AAᵀ + N)⁻¹d, the posterior mean.
pub fn work_from_speed(obs: &SpeedObservation) -> Option<Work> {
    let centred = obs.signature * crate::work_estimate::centring();
    let prior = WORK_PRIOR * WORK_PRIOR;
    let s = centred * centred.transpose() * prior + obs.covariance_at(WORK_PRIOR);
    let solved = s.cholesky()?.solve(&obs.deviation);
    Some(centred.transpose() * solved * prior)
}

/// `significance` beyond which a balanced engine built to the tolerances reads in one interval
/// of a thousand: χ²(10)'s 99.9 % point over its 10 degrees of freedom.
pub const SIGNIFICANT: f64 = 29.588 / COMPONENTS as f64;

/// How far the interval's half orders stand from the balanced engine's against the noise of a
/// balanced engine built to the tolerances: dᵀN⁻¹d per component, χ²(10)/10 on such an engine.
pub fn significance(obs: &SpeedObservation) -> Option<f64> {
    let solved = obs.covariance.cholesky()?.solve(&obs.deviation);
    Some(obs.deviation.dot(&solved) / COMPONENTS as f64)
}

/// `speed_cv`: the RMS of a work pattern (relative to the mean work).
pub fn speed_cv(work: &Work) -> f64 {
    (work.norm_squared() / CYLINDERS as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn orders_for(x: &Work, fuel: f64) -> OrderMeans {
        let (i, w) = bracket(fuel).expect("in range");
        let j = (i + 1).min(table::FUEL.len() - 1);
        let a = Signature::from_fn(|r, k| table::SIGNATURE[i][r][k] * (1.0 - w) + table::SIGNATURE[j][r][k] * w);
        let y = a * x;
        OrderMeans {
            mean: std::array::from_fn(|r| y[r] + table::BALANCED[i][r] * (1.0 - w) + table::BALANCED[j][r] * w),
            variance: [1e-14; COMPONENTS],
            blocks: 10,
        }
    }

    /// Half orders that scatter about the balanced engine's as the noise model says read
    /// `significance` about 1 and beyond `SIGNIFICANT` in about one interval of a thousand; a
    /// 3 % pattern of injector flow errors at the lowest calibrated load reads far beyond it.
    #[test]
    fn noise_reads_as_noise_and_a_flow_pattern_stands_out() {
        use chd622v20_engine::cyclic_variation::MarsagliaPolar;
        let fuel = table::FUEL[0];
        let speed = table::CALIBRATION_SPEED;
        let balanced = observe(&orders_for(&Work::zeros(), fuel), fuel, speed).expect("observation");
        let root = balanced.covariance.cholesky().expect("positive definite").l();
        let mut normal = MarsagliaPolar::new(7);
        let draws = 4000;
        let (mut sum, mut beyond) = (0.0, 0);
        for _ in 0..draws {
            let z = Components::from_fn(|_, _| normal.standard_normal());
            let noisy = SpeedObservation { deviation: root * z, ..balanced.clone() };
            let s = significance(&noisy).expect("solve");
            sum += s;
            beyond += usize::from(s > SIGNIFICANT);
        }
        // χ²(10)/10 has mean 1 and standard deviation 0.45: the mean of 4000 within 0.03 (4 σ);
        // 4 beyond expected, 12 or more has a chance of 1e-3 (Poisson)
        let mean = sum / draws as f64;
        assert!((mean - 1.0).abs() < 0.03, "mean significance {mean}");
        assert!(beyond < 12, "{beyond} of {draws} beyond {SIGNIFICANT}");
        let x = Work::from_fn(|_, _| 0.03 * normal.standard_normal());
        let x = crate::work_estimate::centring() * x;
        let flow = significance(&observe(&orders_for(&x, fuel), fuel, speed).expect("observation")).expect("solve");
        println!("noise: mean {mean:.3}, {beyond} of {draws} beyond; a 3 % pattern: {flow:.1}");
        assert!(flow > 3.0 * SIGNIFICANT, "a 3 % pattern reads {flow}");
    }

    /// At the lowest calibrated load the balanced engine reads 0; one cylinder 3 % strong reads
    /// as that cylinder, by about the share of its pattern the half orders see.
    #[test]
    fn a_strong_cylinder_shows_and_a_balanced_engine_reads_uniform() {
        let fuel = table::FUEL[0];
        let speed = table::CALIBRATION_SPEED;
        let balanced = observe(&orders_for(&Work::zeros(), fuel), fuel, speed).expect("observation");
        let cv = |o: &SpeedObservation| work_from_speed(o).map_or(f64::NAN, |x| speed_cv(&x));
        assert!(cv(&balanced) < 1e-4, "{}", cv(&balanced));
        let mut x = Work::zeros();
        x[4] = 0.03;
        x.add_scalar_mut(-0.03 / CYLINDERS as f64);
        let obs = observe(&orders_for(&x, fuel), fuel, speed).expect("observation");
        let seen = work_from_speed(&obs).expect("solve");
        let strongest = seen.iamax();
        assert_eq!(strongest, 4, "{seen:?}");
        // the half orders see about a sixth of it through the calibration's noise
        assert!(seen[4] > 0.1 * 0.0285 && seen[4] < 0.0285, "{}", seen[4]);
        assert!(cv(&obs) > 10.0 * cv(&balanced));
        // away from the calibration speed there is no observation, nor from blocks that do not
        // scatter (a speed the master holds constant)
        assert!(observe(&orders_for(&x, fuel), fuel, 0.9 * speed).is_none());
        let held = OrderMeans { variance: [0.0; COMPONENTS], ..orders_for(&x, fuel) };
        assert!(observe(&held, fuel, speed).is_none());
    }
}
