//! Chapter 4 (stopping a moving body) and the numerics behind it.
//!
//! Closed forms are checked against an independent numerical integration
//! of each case's equation of motion (DOPRI5 at rtol 1e-12, written here in
//! physical units), against the errata tables and the book's worked example.

// Reference values are quoted as mpmath printed them.
#![allow(clippy::excessive_precision)]

mod common;

use approx::assert_relative_eq;
use common::neutral;
use impacts_core::numerics::lambert_w::{lambert_w0, lambert_w0_branch_ratio};
use impacts_core::numerics::ode::{self, Direction, OdeError, Options};
use impacts_core::numerics::roots::{brent, RootError};
use impacts_core::physics::springs::{combine, Arrangement, LimitedSeries, SpringsError};
use impacts_core::physics::stopping::{
    compare, design_for_distance, design_for_force, stop, DesignCase, ProfileKind, Regime,
    Resistance, Stopping, StoppingError,
};
use impacts_core::physics::Fault;
use proptest::prelude::*;

const KMH10: f64 = 10.0 / 3.6;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------------------------------------------------------------------------
// Numerics: Brent, Lambert W, DOPRI5
// ---------------------------------------------------------------------------

#[test]
fn brent_finds_roots_and_reports_missing_bracket() {
    let r = brent(|x| x * x - 2.0, 0.0, 2.0, 0.0, 100).unwrap();
    assert!((r - 2f64.sqrt()).abs() <= 4e-16);
    let r = brent(|x| x.cos() - x, 0.0, 1.0, 0.0, 100).unwrap();
    assert!((r - 0.739_085_133_215_160_6).abs() <= 2e-16);
    let r = brent(|x| (x - 1.0).powi(3), 0.0, 3.0, 0.0, 200).unwrap();
    assert!((r - 1.0).abs() < 1e-5);
    assert!(matches!(
        brent(|x| x * x + 1.0, -1.0, 1.0, 0.0, 50),
        Err(RootError::NotBracketed { .. })
    ));
    assert!(matches!(
        brent(|_| f64::NAN, -1.0, 1.0, 0.0, 50),
        Err(RootError::NonFinite { .. })
    ));
}

#[test]
fn lambert_w_special_values() {
    assert_eq!(lambert_w0(0.0), Some(0.0));
    assert_relative_eq!(
        lambert_w0(std::f64::consts::E).unwrap(),
        1.0,
        max_relative = 2e-16
    );
    assert_eq!(lambert_w0(-1.0 / std::f64::consts::E), Some(-1.0));
    assert_eq!(lambert_w0(-(-1f64).exp()), Some(-1.0));
    // Values from mpmath (30 digits).
    let cases = [
        (1.0, 0.567_143_290_409_783_873),
        (10.0, 1.745_528_002_740_699_383),
        (1e-10, 9.999_999_999_000_000_364_5e-11),
        (-0.3, -0.489_402_227_180_214_933_6),
        (-0.36, -0.806_084_315_970_817_624_5),
        (1e300, 684.247_208_629_760_849_3),
        (-1e-300, -1.000_000_000_000_000_025e-300),
        (3.0, 1.049_908_894_964_039_96),
        (2.9, 1.032_615_669_166_066_652),
        (100.0, 3.385_630_140_290_050_185),
        (-0.2, -0.259_171_101_819_073_764_5),
        (0.5, 0.351_733_711_249_195_826),
    ];
    for (x, w) in cases {
        assert_relative_eq!(lambert_w0(x).unwrap(), w, max_relative = 2e-15);
    }
    assert_eq!(lambert_w0(-0.37), None);
    assert_eq!(lambert_w0(f64::NAN), None);
    assert_eq!(lambert_w0(f64::INFINITY), None);
    assert_eq!(lambert_w0(f64::MAX).map(f64::is_finite), Some(true));
}

#[test]
fn lambert_w_satisfies_its_equation_everywhere() {
    // Negative side down to the branch point, then 1e-300 … 1e300.
    let mut xs: Vec<f64> = (0..2000)
        .map(|i| -(-1f64).exp() * (1.0 - (i as f64 / 2000.0).powi(4)))
        .collect();
    xs.extend((-300..=300).map(|e| 10f64.powf(e as f64 * 0.999)));
    xs.extend((-300..=-1).map(|e| -(10f64.powf(e as f64))));
    for x in xs {
        let w = lambert_w0(x).unwrap();
        assert!(w >= -1.0);
        // w eʷ = x, checked in the well-conditioned form where eʷ would overflow.
        let residual = if w > 700.0 {
            (w.ln() + w - x.ln()).abs() / x.ln()
        } else {
            rel(w * w.exp(), x)
        };
        // A relative error ε in w shows as (1 + w)ε in w eʷ.
        assert!(
            residual <= 4e-16 * (3.0 + w.abs()),
            "x = {x:e}: W = {w:e}, residual {residual:e}"
        );
    }
}

#[test]
fn lambert_w_branch_ratio() {
    let cases = [
        (0.0, 1.0),
        (1e-8, 0.999_999_996_666_667_677_9),
        (1e-4, 0.999_966_668_194_364_819_3),
        (1e-3, 0.999_666_819_364_859_291_2),
        (0.5, 0.863_730_474_065_606_302_2),
        (1.0, 0.768_039_047_013_465_565_3),
        (1.5, 0.696_003_487_139_071_367_9),
        (2.6, 0.584_750_540_316_111_147_2),
        (10.0, 0.313_387_889_641_337_302_1),
        (1e5, 1.941_930_447_812_565_279e-4),
        (1e100, 4.537_086_227_166_798_997e-98),
    ];
    for (p, r) in cases {
        assert_relative_eq!(lambert_w0_branch_ratio(p).unwrap(), r, max_relative = 3e-15);
    }
    // Continuous across the internal switches.
    for p in [1e-3, 1.0] {
        let a = lambert_w0_branch_ratio(p * (1.0 - 1e-15)).unwrap();
        let b = lambert_w0_branch_ratio(p * (1.0 + 1e-15)).unwrap();
        assert!(rel(a, b) < 1e-14);
    }
    assert!(lambert_w0_branch_ratio(1e200).unwrap().is_finite());
    assert!(lambert_w0_branch_ratio(f64::MAX).unwrap() > 0.0);
    assert_eq!(lambert_w0_branch_ratio(-1.0), None);
    assert_eq!(lambert_w0_branch_ratio(f64::NAN), None);
    // Consistent with W₀ itself where both are well conditioned.
    let p: f64 = 0.3;
    let x = (p * p / 2.0 - 1.0) / std::f64::consts::E;
    assert_relative_eq!(
        p * lambert_w0_branch_ratio(p).unwrap() - 1.0,
        lambert_w0(x).unwrap(),
        max_relative = 1e-14
    );
}

fn tight() -> Options {
    Options {
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    }
}

#[test]
fn ode_exponential_decay() {
    let sol = ode::solve(|_, y: &[f64; 1]| [-y[0]], 0.0, [1.0], 10.0, &tight()).unwrap();
    assert_eq!(sol.t, 10.0);
    assert!(!sol.event);
    assert!(rel(sol.y[0], (-10f64).exp()) < 1e-10);
    // Dense output between the steps.
    for i in 0..=1000 {
        let t = 10.0 * i as f64 / 1000.0;
        let y = sol.sample(t).unwrap()[0];
        assert!((y - (-t).exp()).abs() < 1e-12, "t = {t}");
    }
    assert_eq!(sol.sample(-0.1), None);
    assert_eq!(sol.sample(10.1), None);
    // Looser tolerance → fewer steps, error still within a few tolerances.
    let loose = Options {
        rtol: 1e-6,
        atol: 1e-9,
        ..Options::default()
    };
    let s2 = ode::solve(|_, y: &[f64; 1]| [-y[0]], 0.0, [1.0], 10.0, &loose).unwrap();
    assert!(s2.accepted < sol.accepted);
    assert!((s2.y[0] - (-10f64).exp()).abs() < 1e-7);
}

#[test]
fn ode_harmonic_oscillator_and_events() {
    let f = |_: f64, y: &[f64; 2]| [y[1], -y[0]];
    let tp = 20.0 * std::f64::consts::PI;
    let sol = ode::solve(f, 0.0, [0.0, 1.0], tp, &tight()).unwrap();
    assert!(sol.y[0].abs() < 1e-10 && (sol.y[1] - 1.0).abs() < 1e-10);
    for i in 0..=977 {
        let t = tp * i as f64 / 977.0;
        let y = sol.sample(t).unwrap();
        assert!(
            (y[0] - t.sin()).abs() < 1e-10 && (y[1] - t.cos()).abs() < 1e-10,
            "t = {t}"
        );
    }
    assert_eq!(sol.steps().len(), sol.accepted);
    assert!(sol.evaluations >= 6 * sol.accepted);

    // v = cos t falls through 0 at π/2; x = sin t rises through 0 at 2π.
    let ev = ode::solve_until(
        f,
        0.0,
        [0.0, 1.0],
        100.0,
        &tight(),
        |_, y| y[1],
        Direction::Falling,
    )
    .unwrap();
    assert!(ev.event);
    assert!((ev.t - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert!((ev.y[0] - 1.0).abs() < 1e-12 && ev.y[1].abs() < 1e-12);
    // The zero at t0 is not an event; the first rising zero of x is at 2π.
    let ev = ode::solve_until(
        f,
        0.0,
        [0.0, 1.0],
        100.0,
        &tight(),
        |_, y| y[0],
        Direction::Rising,
    )
    .unwrap();
    assert!((ev.t - 2.0 * std::f64::consts::PI).abs() < 1e-11);
    let ev = ode::solve_until(
        f,
        0.0,
        [0.0, 1.0],
        100.0,
        &tight(),
        |_, y| y[0] - 0.5,
        Direction::Either,
    )
    .unwrap();
    assert!((ev.t - std::f64::consts::FRAC_PI_6).abs() < 1e-12);
    // Time-dependent event function; no crossing before t_max.
    let ev = ode::solve_until(
        f,
        0.0,
        [0.0, 1.0],
        1.0,
        &tight(),
        |t, _| t - 2.0,
        Direction::Rising,
    )
    .unwrap();
    assert!(!ev.event && ev.t == 1.0);
    // Steps not kept: endpoints only.
    let opts = Options {
        keep_steps: false,
        ..tight()
    };
    let s = ode::solve(f, 0.0, [0.0, 1.0], 1.0, &opts).unwrap();
    assert!(s.steps().is_empty() && s.sample(0.5).is_none() && s.sample(1.0).is_some());
}

#[test]
fn ode_reports_failures() {
    // y' = y² blows up at t = 1.
    let r = ode::solve(
        |_, y: &[f64; 1]| [y[0] * y[0]],
        0.0,
        [1.0],
        2.0,
        &Options::default(),
    );
    assert!(
        matches!(
            r,
            Err(OdeError::StepTooSmall { .. }) | Err(OdeError::NonFinite { .. })
        ),
        "{r:?}"
    );
    let r = ode::solve(
        |_, y: &[f64; 1]| [-y[0]],
        0.0,
        [1.0],
        1e6,
        &Options {
            max_steps: 50,
            ..Options::default()
        },
    );
    assert!(matches!(r, Err(OdeError::TooManySteps { .. })));
    let bad = Options {
        rtol: -1.0,
        ..Options::default()
    };
    assert!(matches!(
        ode::solve(|_, y: &[f64; 1]| [-y[0]], 0.0, [1.0], 1.0, &bad),
        Err(OdeError::InvalidOptions(_))
    ));
    assert!(matches!(
        ode::solve(|_, y: &[f64; 1]| [-y[0]], 1.0, [1.0], 0.0, &tight()),
        Err(OdeError::InvalidOptions(_))
    ));
    assert!(matches!(
        ode::solve(|_, _: &[f64; 1]| [f64::NAN], 0.0, [1.0], 1.0, &tight()),
        Err(OdeError::NonFinite { .. })
    ));
    let zero = ode::solve(|_, y: &[f64; 1]| [-y[0]], 1.0, [2.0], 1.0, &tight()).unwrap();
    assert_eq!((zero.t, zero.y), (1.0, [2.0]));
}

// ---------------------------------------------------------------------------
// Independent reference: the equation of motion in physical units
// ---------------------------------------------------------------------------

/// m ẍ = −F(x, ẋ), state (x, v, W_dis).
fn force(res: Resistance, m: f64, x: f64, v: f64) -> (f64, f64) {
    // (total element force, damper part)
    match res {
        Resistance::ConstantForce { f_t } => (f_t, f_t),
        Resistance::Spring { k } => (k * x, 0.0),
        Resistance::SpringFriction { k, f_t } => {
            let d = if v > 0.0 { f_t } else { -f_t };
            (k * x + d, d)
        }
        Resistance::SpringViscous { k, b } => (k * x + b * v, b * v),
        Resistance::SpringQuadratic { k, r } => {
            (k * x + 0.5 * m * r * v * v.abs(), 0.5 * m * r * v * v.abs())
        }
    }
}

struct Reference {
    t_b: f64,
    x_b: f64,
    w_dis: f64,
    forward: ode::Solution<3>,
    back: Option<ode::Solution<3>>,
}

fn reference(m: f64, v0: f64, res: Resistance) -> Reference {
    let opts = tight();
    let rhs = |_: f64, y: &[f64; 3]| {
        let (f, d) = force(res, m, y[0], y[1].max(0.0) + f64::MIN_POSITIVE);
        [y[1], -f / m, d * y[1]]
    };
    let forward = ode::solve_until(
        rhs,
        0.0,
        [0.0, v0, 0.0],
        1e6,
        &opts,
        |_, y| y[1],
        Direction::Falling,
    )
    .unwrap();
    assert!(forward.event);
    let (t_b, x_b, w_dis) = (forward.t, forward.y[0], forward.y[2]);
    // Return stroke while the contact force is positive (friction reversed).
    let back_rhs = |_: f64, y: &[f64; 3]| {
        let (f, d) = force(res, m, y[0], y[1].min(0.0) - f64::MIN_POSITIVE);
        [y[1], -f / m, d * y[1]]
    };
    let rebound = force(res, m, x_b, -f64::MIN_POSITIVE).0 > 0.0
        && !matches!(res, Resistance::ConstantForce { .. });
    let back = rebound.then(|| {
        let s = ode::solve_until(
            back_rhs,
            t_b,
            [x_b, 0.0, w_dis],
            t_b + 1e6,
            &opts,
            |_, y| force(res, m, y[0], y[1].min(0.0) - f64::MIN_POSITIVE).0,
            Direction::Falling,
        )
        .unwrap();
        assert!(s.event);
        s
    });
    Reference {
        t_b,
        x_b,
        w_dis,
        forward,
        back,
    }
}

fn check_against_reference(m: f64, v0: f64, res: Resistance) -> Stopping {
    let s = stop(m, v0, res).unwrap();
    let r = reference(m, v0, res);
    let tol = 1e-8;
    assert!(
        rel(s.t_b, r.t_b) < tol,
        "{res:?}: t_b {} vs {}",
        s.t_b,
        r.t_b
    );
    assert!(
        rel(s.x_b, r.x_b) < tol,
        "{res:?}: x_b {} vs {}",
        s.x_b,
        r.x_b
    );
    // Energy: E_kin = W_dis + E_el, and W_dis as integrated.
    assert!(
        rel(s.w_dis + s.e_el, s.e_kin) < 1e-9,
        "{res:?}: energy balance"
    );
    assert!(
        (s.w_dis - r.w_dis).abs() < 1e-8 * s.e_kin,
        "{res:?}: W_dis {} vs {}",
        s.w_dis,
        r.w_dis
    );
    // Braking stroke samples, and the peak force.
    let mut f_peak: f64 = 0.0;
    for i in 0..=2000 {
        let t = r.t_b * i as f64 / 2000.0;
        let y = r.forward.sample(t).unwrap();
        let st = s.state_at(t).unwrap();
        assert!(
            (st.x - y[0]).abs() < tol * s.x_b,
            "{res:?} t={t}: x {} vs {}",
            st.x,
            y[0]
        );
        assert!(
            (st.v - y[1]).abs() < tol * v0,
            "{res:?} t={t}: v {} vs {}",
            st.v,
            y[1]
        );
        let f = force(res, m, y[0], y[1].max(0.0) + f64::MIN_POSITIVE).0;
        assert!(
            (st.force - f).abs() < tol * s.f_max,
            "{res:?} t={t}: F {} vs {f}",
            st.force
        );
        assert!((st.a + f / m).abs() < tol * s.a_max);
        f_peak = f_peak.max(f);
        if i % 50 == 0 && i < 2000 {
            let vx = s.v_of_x(y[0]).unwrap();
            assert!(
                (vx - y[1]).abs() < 1e-7 * v0,
                "{res:?} x={}: v(x) {vx} vs {}",
                y[0],
                y[1]
            );
            let fx = s.force_of_x(y[0]).unwrap();
            assert!((fx - f).abs() < 1e-7 * s.f_max);
        }
    }
    assert!(
        f_peak <= s.f_max * (1.0 + 1e-9) && f_peak >= s.f_max * (1.0 - 1e-6),
        "{res:?}: F_max {} vs sampled {f_peak}",
        s.f_max
    );
    assert!(rel(s.a_max, s.f_max / m) < 1e-15);
    assert!(rel(s.cfe, s.e_kin / s.x_b / s.f_max) < 1e-15);
    // Return stroke until separation, then free flight.
    match r.back {
        Some(back) => {
            assert!(s.rebounds);
            let (t_sep, x_sep, v_sep) = (s.t_sep.unwrap(), s.x_sep.unwrap(), s.v_sep.unwrap());
            assert!(
                rel(t_sep, back.t) < tol,
                "{res:?}: t_sep {t_sep} vs {}",
                back.t
            );
            assert!(
                (x_sep - back.y[0]).abs() < tol * s.x_b,
                "{res:?}: x_sep {x_sep} vs {}",
                back.y[0]
            );
            assert!(
                (v_sep - back.y[1]).abs() < tol * v0,
                "{res:?}: v_sep {v_sep} vs {}",
                back.y[1]
            );
            for i in 1..=500 {
                let t = r.t_b + (back.t - r.t_b) * i as f64 / 500.0;
                let y = back.sample(t).unwrap();
                let st = s.state_at(t).unwrap();
                assert!(
                    (st.x - y[0]).abs() < tol * s.x_b && (st.v - y[1]).abs() < tol * v0,
                    "{res:?} back t={t}"
                );
            }
            let later = s.state_at(t_sep + 2.0).unwrap();
            assert_eq!((later.v, later.force, later.a), (v_sep, 0.0, 0.0));
            assert!(rel(later.x, x_sep + 2.0 * v_sep) < 1e-12);
            // Energy after separation: the return dissipated the rest.
            let e_after = 0.5 * m * v_sep * v_sep;
            assert!(e_after <= s.e_el * (1.0 + 1e-9));
        }
        None => {
            assert!(!s.rebounds && s.t_sep.is_none());
            let later = s.state_at(s.t_b * 3.0).unwrap();
            assert_eq!((later.x, later.v, later.force), (s.x_b, 0.0, 0.0));
        }
    }
    s
}

#[test]
fn every_case_matches_numerical_integration() {
    let m: f64 = 1000.0;
    let k: f64 = 5e5;
    let v0 = KMH10;
    let b_crit = 2.0 * (k * m).sqrt();
    let cases = [
        Resistance::ConstantForce { f_t: 20e3 },
        Resistance::Spring { k },
        Resistance::SpringFriction { k, f_t: 20e3 },
        Resistance::SpringFriction { k: 5e4, f_t: 50e3 }, // sticks: k x_b < F_t
        Resistance::SpringFriction { k, f_t: 1e4 },       // separates at x_e after a quarter period
        Resistance::SpringViscous { k, b: 0.0 },
        Resistance::SpringViscous { k, b: 0.1 * b_crit }, // interior force peak (δ < ½)
        Resistance::SpringViscous {
            k,
            b: 0.45 * b_crit,
        },
        Resistance::SpringViscous { k, b: 0.7 * b_crit },
        Resistance::SpringViscous {
            k,
            b: 0.999 * b_crit,
        },
        Resistance::SpringViscous {
            k,
            b: 1.001 * b_crit,
        },
        Resistance::SpringViscous { k, b: 1.4 * b_crit },
        Resistance::SpringViscous { k, b: 3.0 * b_crit },
        Resistance::SpringViscous {
            k,
            b: 50.0 * b_crit,
        },
        Resistance::SpringQuadratic { k, r: 0.0 },
        Resistance::SpringQuadratic { k, r: 0.3 },
        Resistance::SpringQuadratic { k, r: 20.0 },
        Resistance::SpringQuadratic { k, r: 3000.0 },
    ];
    for res in cases {
        check_against_reference(m, v0, res);
    }
    // Exactly critical (N = ω = 2) and the errata A2 rows.
    let s = check_against_reference(1.0, 3.0, Resistance::SpringViscous { k: 4.0, b: 4.0 });
    assert_eq!(s.regime, Some(Regime::Critical));
    assert_relative_eq!(s.t_b, 0.5, max_relative = 1e-15);
    for (m, v0, k, r) in [
        (1.0, 5.0, 100.0, 2.0),
        (900.0, 4.0, 3e5, 0.01),
        (900.0, 4.0, 3e5, 1.5),
        (12.0, 9.0, 4000.0, 25.0),
    ] {
        check_against_reference(m, v0, Resistance::SpringQuadratic { k, r });
    }
}

#[test]
fn viscous_regimes_and_extras() {
    let (m, k) = (2.0, 800.0); // ω = 20
    let omega = 20.0;
    let under = stop(m, 1.0, Resistance::SpringViscous { k, b: 16.0 }).unwrap(); // N = 4
    assert_eq!(under.regime, Some(Regime::Under));
    assert_eq!(under.regime.unwrap().id(), "under");
    assert_relative_eq!(under.n.unwrap(), 4.0);
    assert_relative_eq!(under.zeta.unwrap(), 0.2);
    assert_relative_eq!(under.omega.unwrap(), omega);
    let wd = (400.0f64 - 16.0).sqrt();
    assert_relative_eq!(under.omega_d.unwrap(), wd, max_relative = 1e-15);
    assert_relative_eq!(under.t_b, wd.atan2(4.0) / wd, max_relative = 1e-15);
    assert_relative_eq!(under.f_damper_initial.unwrap(), 16.0);
    assert_relative_eq!(under.t_sep.unwrap(), 2.0 * under.t_b);
    let over = stop(m, 1.0, Resistance::SpringViscous { k, b: 200.0 }).unwrap(); // N = 50
    assert_eq!(over.regime, Some(Regime::Over));
    assert_eq!(over.omega_d, None);
    let alpha = (2500.0f64 - 400.0).sqrt();
    assert_relative_eq!(
        over.t_b,
        (alpha / 50.0).atanh() / alpha,
        max_relative = 1e-14
    );
    // Strong damping: the peak is the damper force at impact (b v0 > k x_b).
    assert_relative_eq!(over.f_max, 200.0, max_relative = 1e-15);
    assert!(over.f_max > k * over.x_b);
    let crit = stop(m, 1.0, Resistance::SpringViscous { k, b: 80.0 }).unwrap();
    assert_eq!(crit.regime, Some(Regime::Critical));
    assert_relative_eq!(crit.t_b, 1.0 / 20.0, max_relative = 1e-15);
    assert_relative_eq!(crit.x_b, 1.0 / 20.0 * (-1f64).exp(), max_relative = 1e-15);
    // Continuity through critical damping.
    for eps in [1e-6, 1e-9] {
        let lo = stop(
            m,
            1.0,
            Resistance::SpringViscous {
                k,
                b: 80.0 * (1.0 - eps),
            },
        )
        .unwrap();
        let hi = stop(
            m,
            1.0,
            Resistance::SpringViscous {
                k,
                b: 80.0 * (1.0 + eps),
            },
        )
        .unwrap();
        assert!(rel(lo.x_b, crit.x_b) < 10.0 * eps && rel(hi.x_b, crit.x_b) < 10.0 * eps);
        assert!(rel(lo.t_b, crit.t_b) < 10.0 * eps && rel(hi.t_b, crit.t_b) < 10.0 * eps);
    }
    // Light damping: the force peaks inside the stroke (jerk zero at 3t_b − π/ω₁).
    let light = stop(m, 1.0, Resistance::SpringViscous { k, b: 4.0 }).unwrap();
    assert!(light.f_max > k * light.x_b && light.f_max > 4.0);
}

// ---------------------------------------------------------------------------
// Limits
// ---------------------------------------------------------------------------

#[test]
fn limits_reduce_to_the_spring() {
    let (m, k, v0) = (1000.0, 5e5, KMH10);
    let spring = stop(m, v0, Resistance::Spring { k }).unwrap();
    let cmp = |s: &Stopping, tol: f64| {
        assert!(
            rel(s.t_b, spring.t_b) < tol,
            "t_b {} vs {}",
            s.t_b,
            spring.t_b
        );
        assert!(rel(s.x_b, spring.x_b) < tol && rel(s.f_max, spring.f_max) < tol);
        for i in 0..=20 {
            let t = spring.t_b * i as f64 / 20.0;
            let (a, b) = (s.state_at(t).unwrap(), spring.state_at(t).unwrap());
            assert!((a.x - b.x).abs() < tol * spring.x_b && (a.v - b.v).abs() < tol * v0);
        }
    };
    // F_t → 0
    cmp(
        &stop(m, v0, Resistance::SpringFriction { k, f_t: 0.0 }).unwrap(),
        1e-15,
    );
    cmp(
        &stop(m, v0, Resistance::SpringFriction { k, f_t: 1e-6 }).unwrap(),
        1e-9,
    );
    // b → 0
    cmp(
        &stop(m, v0, Resistance::SpringViscous { k, b: 0.0 }).unwrap(),
        1e-15,
    );
    cmp(
        &stop(m, v0, Resistance::SpringViscous { k, b: 1e-6 }).unwrap(),
        1e-9,
    );
    // R → 0: x_b = (v0/ω)(1 − ρ/3 + 11ρ²/72 − …), ρ = R v0/ω; no cancellation.
    let omega = (k / m).sqrt();
    let q0 = stop(m, v0, Resistance::SpringQuadratic { k, r: 0.0 }).unwrap();
    assert_eq!(q0.x_b, v0 / omega);
    cmp(&q0, 1e-9);
    for r in [1e-300, 1e-100, 1e-12, 1e-8, 1e-5, 1e-3] {
        let s = stop(m, v0, Resistance::SpringQuadratic { k, r }).unwrap();
        let rho = r * v0 / omega;
        let series =
            v0 / omega * (1.0 - rho / 3.0 + 11.0 / 72.0 * rho * rho - 43.0 / 540.0 * rho.powi(3));
        assert!(rel(s.x_b, series) < 2e-15, "R = {r}: {} vs {series}", s.x_b);
        assert!(s.x_b <= v0 / omega);
    }
    cmp(
        &stop(m, v0, Resistance::SpringQuadratic { k, r: 1e-9 }).unwrap(),
        1e-9,
    );
}

// ---------------------------------------------------------------------------
// Errata and book values
// ---------------------------------------------------------------------------

#[test]
fn errata_a1_friction_table() {
    let s = stop(
        1000.0,
        KMH10,
        Resistance::SpringFriction { k: 5e5, f_t: 20e3 },
    )
    .unwrap();
    assert!((s.t_b - 0.056_316_974_9).abs() < 1e-10);
    assert!((s.x_b - 0.090_507_083_2).abs() < 1e-10);
    assert!((s.t_b_book.unwrap() - 0.070_248_147_3).abs() < 1e-10);
    assert!((s.x_b_book.unwrap() - 0.084_225_998_7).abs() < 1e-10);
    assert!((s.w_dis + s.e_el - 3858.0247).abs() < 1e-4);
    assert!((s.e_kin - 3858.0247).abs() < 1e-4);
    // The book's pair loses 400 J.
    let x = s.x_b_book.unwrap();
    assert!((20e3 * x + 0.5 * 5e5 * x * x - 3458.02).abs() < 0.01);
    assert!(s.rebounds); // k x_b = 45 kN > F_t
    assert_relative_eq!(s.f_max, 5e5 * s.x_b + 20e3, max_relative = 1e-15);
    assert_eq!(s.resistance.id(), "spring-friction");
}

#[test]
fn errata_a2_quadratic_table() {
    let rows = [
        (1.0, 5.0, 100.0, 2.0, 0.384_019_523_5, 0.25, 0.5),
        (
            900.0,
            4.0,
            3e5,
            0.01,
            0.218_929_183_5,
            0.00024,
            0.219_089_023,
        ),
        (900.0, 4.0, 3e5, 1.5, 0.198_180_284_8, 0.036, 0.219_089_023),
        (
            12.0,
            9.0,
            4000.0,
            25.0,
            0.137_164_952_5,
            3.0375,
            0.492_950_302,
        ),
    ];
    for (m, v0, k, r, x_b, book, v0_omega) in rows {
        let s = stop(m, v0, Resistance::SpringQuadratic { k, r }).unwrap();
        assert!((s.x_b - x_b).abs() < 1e-9, "{} vs {x_b}", s.x_b);
        assert!(rel(s.x_b_book.unwrap(), book) < 1e-12);
        assert!((v0 / s.omega.unwrap() - v0_omega).abs() < 1e-9);
        assert!(rel(s.f_damper_initial.unwrap(), 0.5 * m * r * v0 * v0) < 1e-15);
        // z(x_b) = 0 with the A2 closed form.
        let w2 = k / m;
        let z = (v0 * v0 - 2.0 * w2 / (r * r)) * (-r * s.x_b).exp()
            + 2.0 * w2 / (r * r) * (1.0 - r * s.x_b);
        assert!(z.abs() < 1e-12 * v0 * v0 * (1.0 + 2.0 * w2 / (r * v0).powi(2)));
        // v(x) agrees with the A2 form everywhere on the stroke.
        for i in 0..=100 {
            let x = s.x_b * i as f64 / 100.0;
            let z = (v0 * v0 - 2.0 * w2 / (r * r)) * (-r * x).exp()
                + 2.0 * w2 / (r * r) * (1.0 - r * x);
            // (compared squared: the A2 form itself cancels to ~ε·2ω²/R² for small R)
            let v = s.v_of_x(x).unwrap();
            assert!((v * v - z).abs() < 1e-14 * (v0 * v0 + 2.0 * w2 / (r * r)));
        }
    }
    let s = stop(1.0, 5.0, Resistance::SpringQuadratic { k: 100.0, r: 2.0 }).unwrap();
    assert!((s.v_of_x(0.1).unwrap() - 4.4195).abs() < 5e-5);
    let book = 5.0 * (1.0f64 - 2.0 * 100.0 * 0.1 / (2.0 * 25.0)).sqrt(); // (4.59)
    assert!((book - 3.8730).abs() < 5e-5);
    // F(x) = (mω²/R)[1 + (β − 1)e^{−Rx}] is monotone: here β > 1, peak at impact.
    let beta = 4.0 * 25.0 / 200.0;
    assert!(beta < 1.0 || s.f_max == 0.5 * 2.0 * 25.0);
    assert_relative_eq!(
        s.f_max,
        (0.5f64 * 2.0 * 25.0).max(100.0 * s.x_b),
        max_relative = 1e-15
    );
}

#[test]
fn bumper_example_chapter_2_7() {
    // Rows 22–36 of book-examples.md.
    let (m, k) = (1000.0, 5e5);
    let s = stop(m, KMH10, Resistance::Spring { k }).unwrap();
    assert!((s.e_kin - 3858.025).abs() < 5e-4);
    assert!((s.f_max - 62113.0).abs() < 0.5);
    assert!((s.x_b - 0.124_226).abs() < 5e-7);
    assert!((s.a_max - 62.113).abs() < 5e-4);
    assert!((s.a_max / 9.81 - 6.3316).abs() < 5e-5);
    assert!((s.t_b - 0.070_248_15).abs() < 5e-9);
    assert_eq!(s.cfe, 0.5); // row 49
    assert_eq!(s.w_dis, 0.0);
    assert!(rel(s.e_el, s.e_kin) < 1e-15);
    assert_eq!((s.x_sep, s.v_sep), (Some(0.0), Some(-KMH10)));
    assert!(
        rel(
            s.t_sep.unwrap(),
            std::f64::consts::PI / 22.360_679_774_997_9
        ) < 1e-12
    );
    let fast = stop(m, 50.0 / 3.6, Resistance::Spring { k }).unwrap();
    assert!((fast.a_max / 9.81 - 31.658).abs() < 5e-4);
    assert!(rel(fast.e_kin / s.e_kin, 25.0) < 1e-14);
    let soft = stop(m, KMH10, Resistance::Spring { k: 5e4 }).unwrap();
    assert!((soft.f_max - 19641.86).abs() < 5e-3);
    assert!((s.f_max / soft.f_max - 3.162_278).abs() < 5e-7);
    assert!((soft.a_max - 19.641_86).abs() < 5e-6);
    assert!((soft.a_max / 9.81 - 2.002_228).abs() < 5e-7);
    assert!((soft.x_b - 0.392_837_1).abs() < 5e-8);
    assert!((soft.t_b - 0.222_144_1).abs() < 5e-8);
    // With the book's rounded v = 2.78 m/s its printed numbers follow.
    let b = stop(m, 2.78, Resistance::Spring { k }).unwrap();
    assert!((b.e_kin - 3864.2).abs() < 0.05);
    assert!((b.f_max - 62163.0).abs() < 0.5);
    assert!((b.x_b - 0.1243).abs() < 5e-5);
    assert!((b.a_max - 62.16).abs() < 5e-3);
    let b = stop(m, 2.78, Resistance::Spring { k: 5e4 }).unwrap();
    assert!((b.f_max - 19657.6).abs() < 0.05);
    assert!((b.a_max - 19.66).abs() < 5e-3);
    assert!((b.x_b - 0.3932).abs() < 5e-5);
}

#[test]
fn rows_47_to_52_mass_cfe_and_energy_fraction() {
    let s1 = stop(1000.0, 3.0, Resistance::Spring { k: 2e5 }).unwrap();
    let s4 = stop(4000.0, 3.0, Resistance::Spring { k: 2e5 }).unwrap();
    assert_relative_eq!(s4.a_max / s1.a_max, 0.5, max_relative = 1e-15);
    assert_relative_eq!(s4.f_max / s1.f_max, 2.0, max_relative = 1e-15);
    let c = compare(1000.0, 3.0, 0.2).unwrap();
    let p = c
        .profiles
        .iter()
        .find(|p| p.kind == ProfileKind::Spring)
        .unwrap();
    assert_eq!(p.cfe, 0.5);
    // (4.62): at v/v0 = 0.5, 0.1, 0.03 the energy is 1/4, 1/100, 9/10000.
    let s = stop(1000.0, 3.0, Resistance::ConstantForce { f_t: 1e4 }).unwrap();
    for (ratio, e) in [(0.5, 0.25), (0.1, 0.01), (0.03, 0.0009)] {
        let x = s.x_b * (1.0 - ratio * ratio);
        assert!((s.energy_fraction(x).unwrap() - e).abs() < 1e-14);
        assert!((s.v_of_x(x).unwrap() - ratio * 3.0).abs() < 1e-13);
    }
    assert!(s.energy_fraction(0.0) == Some(1.0) && s.energy_fraction(s.x_b) == Some(0.0));
    assert_eq!(s.v_of_x(s.x_b * 1.01), None);
    assert_eq!(s.v_of_x(-1e-9), None);
}

#[test]
fn constant_force_case() {
    let s = stop(1000.0, KMH10, Resistance::ConstantForce { f_t: 20e3 }).unwrap();
    assert_relative_eq!(s.t_b, 1000.0 * KMH10 / 20e3, max_relative = 1e-15);
    assert_relative_eq!(
        s.x_b,
        0.5 * 1000.0 * KMH10 * KMH10 / 20e3,
        max_relative = 1e-15
    );
    assert_eq!(s.cfe, 1.0);
    assert_eq!(s.omega, None);
    assert!(!s.rebounds);
    assert_eq!((s.e_el, s.t_b_book, s.x_b_book), (0.0, None, None));
    assert_relative_eq!(s.w_dis, s.e_kin, max_relative = 1e-15);
    let st = s.stop_state();
    assert_eq!((st.t, st.x, st.v, st.force), (s.t_b, s.x_b, 0.0, 20e3));
    let c = s.course(2.0 * s.t_b, 401).unwrap();
    assert_eq!(c.len(), 401);
    assert_eq!(c[0].x, 0.0);
    assert_eq!(c[0].v, KMH10);
    assert_eq!(c[400].x, s.x_b);
    assert!(c.windows(2).all(|w| w[1].x >= w[0].x && w[1].t > w[0].t));
    assert!(s.course(1.0, 0).unwrap().is_empty());
    assert_eq!(s.course(1.0, 1).unwrap()[0].t, 0.0);
}

// ---------------------------------------------------------------------------
// Design questions
// ---------------------------------------------------------------------------

fn case_resistance(case: DesignCase, value: f64) -> Resistance {
    match case {
        DesignCase::ConstantForce => Resistance::ConstantForce { f_t: value },
        DesignCase::Spring => Resistance::Spring { k: value },
        DesignCase::SpringFriction { f_t } => Resistance::SpringFriction { k: value, f_t },
        DesignCase::SpringViscous { b } => Resistance::SpringViscous { k: value, b },
        DesignCase::SpringQuadratic { r } => Resistance::SpringQuadratic { k: value, r },
    }
}

#[test]
fn design_round_trips() {
    let (m, v0) = (1000.0, KMH10);
    let cases = [
        DesignCase::ConstantForce,
        DesignCase::Spring,
        DesignCase::SpringFriction { f_t: 20e3 },
        DesignCase::SpringViscous { b: 2e3 },
        DesignCase::SpringViscous { b: 1e4 },
        DesignCase::SpringQuadratic { r: 0.5 },
        DesignCase::SpringQuadratic { r: 5.0 },
    ];
    for case in cases {
        for f_allow in [45e3, 80e3, 300e3] {
            let d = design_for_force(m, v0, case, f_allow).unwrap();
            assert_eq!(d.resistance, case_resistance(case, d.value));
            let s = stop(m, v0, d.resistance).unwrap();
            assert!(
                rel(s.f_max, f_allow) < 1e-9,
                "{case:?} F {f_allow}: {}",
                s.f_max
            );
            assert!(rel(d.f_max, f_allow) < 1e-9);
            assert!(rel(s.x_b, d.x_b) < 1e-12);
        }
        for x_allow in [0.05, 0.1, 0.15] {
            let d = design_for_distance(m, v0, case, x_allow).unwrap();
            let s = stop(m, v0, d.resistance).unwrap();
            assert!(
                rel(s.x_b, x_allow) < 1e-9,
                "{case:?} x {x_allow}: {}",
                s.x_b
            );
            assert!(rel(s.f_max, d.f_max) < 1e-12);
        }
    }
    // Closed forms.
    let d = design_for_force(m, v0, DesignCase::Spring, 62113.0).unwrap();
    assert_eq!(d.parameter, "k");
    assert!(rel(d.value, 62113f64.powi(2) / (m * v0 * v0)) < 1e-15);
    let d = design_for_force(m, v0, DesignCase::ConstantForce, 3e4).unwrap();
    assert_eq!((d.parameter, d.value), ("F_t", 3e4));
    assert!(rel(d.x_b, m * v0 * v0 / 6e4) < 1e-15);
    let d = design_for_distance(m, v0, DesignCase::SpringFriction { f_t: 2e4 }, 0.1).unwrap();
    assert!(rel(d.value, (m * v0 * v0 - 2.0 * 2e4 * 0.1) / 0.01) < 1e-15);
    // b = 0 and R = 0 are the spring.
    let a = design_for_force(m, v0, DesignCase::SpringViscous { b: 0.0 }, 5e4).unwrap();
    let b = design_for_force(m, v0, DesignCase::Spring, 5e4).unwrap();
    assert_eq!(a.value, b.value);
}

#[test]
fn impossible_designs_are_reported() {
    let (m, v0) = (1000.0, KMH10);
    let e = design_for_force(m, v0, DesignCase::SpringFriction { f_t: 2e4 }, 2e4).unwrap_err();
    assert!(matches!(e, StoppingError::ForceNotAboveFriction { .. }));
    assert_eq!(e.input(), Some("F_allow"));
    let e = design_for_force(m, v0, DesignCase::SpringViscous { b: 1e4 }, 1e4 * v0).unwrap_err();
    assert!(matches!(e, StoppingError::ForceNotAboveDamperStart { .. }));
    assert_eq!(e.input(), Some("F_allow"));
    let e = design_for_force(
        m,
        v0,
        DesignCase::SpringQuadratic { r: 5.0 },
        2.5e3 * v0 * v0,
    )
    .unwrap_err();
    assert_eq!(e.input(), Some("F_allow"));
    let e = design_for_distance(m, v0, DesignCase::SpringFriction { f_t: 4e4 }, 0.1).unwrap_err();
    assert!(matches!(e, StoppingError::FrictionStopsSooner { .. }));
    assert_eq!(e.input(), Some("x_allow"));
    let e =
        design_for_distance(m, v0, DesignCase::SpringViscous { b: 1e4 }, m * v0 / 1e4).unwrap_err();
    assert!(matches!(e, StoppingError::DamperStopsSooner { .. }));
    assert_eq!(e.input(), Some("x_allow"));
    assert_eq!(e.message().key, "error.stopping.damper_stops_sooner");
    // Just inside the damper-only limit a (soft) spring still exists.
    let d = design_for_distance(
        m,
        v0,
        DesignCase::SpringViscous { b: 1e4 },
        0.99 * m * v0 / 1e4,
    )
    .unwrap();
    assert!(rel(stop(m, v0, d.resistance).unwrap().x_b, 0.99 * m * v0 / 1e4) < 1e-9);
    // Quadratic damping alone never stops the body: any stroke has a spring.
    let d = design_for_distance(m, v0, DesignCase::SpringQuadratic { r: 5.0 }, 5.0).unwrap();
    assert!(rel(stop(m, v0, d.resistance).unwrap().x_b, 5.0) < 1e-9);
}

// ---------------------------------------------------------------------------
// Fig. 4.4
// ---------------------------------------------------------------------------

#[test]
fn force_course_comparison() {
    let (m, v0, x_b) = (1000.0, KMH10, 0.15);
    let c = compare(m, v0, x_b).unwrap();
    let e = 0.5 * m * v0 * v0;
    assert_relative_eq!(c.e, e);
    assert_relative_eq!(c.f_opt, e / x_b);
    assert_relative_eq!(c.a_opt, e / x_b / m);
    let expect = [
        (ProfileKind::Constant, 1.0),
        (ProfileKind::Falling, 2.0),
        (ProfileKind::Spring, 2.0),
        (ProfileKind::Quadratic, 3.0),
    ];
    for (p, (kind, factor)) in c.profiles.iter().zip(expect) {
        assert_eq!(p.kind, kind);
        assert_relative_eq!(p.f_max, factor * e / x_b, max_relative = 1e-15);
        assert_relative_eq!(p.cfe, 1.0 / factor, max_relative = 1e-15);
        assert_relative_eq!(p.a_max, p.f_max / m, max_relative = 1e-15);
        // ∫ F dx = E (Simpson, exact for these polynomials).
        let n = 100;
        let h = x_b / n as f64;
        let mut w = 0.0;
        for i in 0..=n {
            let wt = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w += wt * p.force_at(i as f64 * h).unwrap();
        }
        assert_relative_eq!(w * h / 3.0, e, max_relative = 1e-12);
        let peak = (0..=n)
            .map(|i| p.force_at(i as f64 * h).unwrap())
            .fold(0.0, f64::max);
        assert_relative_eq!(peak, p.f_max, max_relative = 1e-15);
    }
    assert_eq!(c.profiles.map(|p| p.kind.id()), ["a", "b", "c", "d"]);
    // The spring of Fig. 4.4 is the spring that stops the body within x_b.
    let d = design_for_distance(m, v0, DesignCase::Spring, x_b).unwrap();
    assert_relative_eq!(d.f_max, c.profiles[2].f_max, max_relative = 1e-15);
    assert_eq!(c.profiles[0].force_at(0.2).unwrap_err().input(), Some("x"));
    assert_eq!(compare(m, v0, 0.0).unwrap_err().input(), Some("x_b"));
}

// ---------------------------------------------------------------------------
// Springs in series / parallel (Sec. 4.2, A8)
// ---------------------------------------------------------------------------

#[test]
fn springs_series_and_parallel() {
    let s = combine(&[2e5, 1.2e6], Arrangement::Series).unwrap();
    assert_relative_eq!(s.k, 2e5 * 1.2e6 / 1.4e6, max_relative = 1e-15);
    assert_relative_eq!(s.c, 1.0 / 2e5 + 1.0 / 1.2e6, max_relative = 1e-15);
    let p = combine(&[1e3, 2e3, 3e3], Arrangement::Parallel).unwrap();
    assert_eq!((p.k, p.c), (6e3, 1.0 / 6e3));
    let s = combine(&[1e3, 2e3, 3e3], Arrangement::Series).unwrap();
    assert_relative_eq!(s.k, 6e3 / 11.0, max_relative = 1e-15);
    let one = combine(&[7.0], Arrangement::Series).unwrap();
    assert_eq!(one.k, 7.0);
    let e = combine(&[], Arrangement::Series).unwrap_err();
    assert_eq!(
        (e.clone(), e.input()),
        (SpringsError::Empty, Some("k_list"))
    );
    let e = combine(&[1.0, -2.0], Arrangement::Parallel).unwrap_err();
    assert!(matches!(e, SpringsError::BadStiffness { index: 2, .. }));
    assert_eq!(e.input(), Some("k_list"));
    assert_eq!(neutral(&e.message()), "error.springs.bad_stiffness(2, -2)");
    assert_eq!(
        combine(&[f64::NAN], Arrangement::Series)
            .unwrap_err()
            .input(),
        Some("k_list")
    );
    assert_eq!(
        combine(&[1e308, 1e308], Arrangement::Parallel)
            .unwrap_err()
            .input(),
        Some("k_list")
    );
}

#[test]
fn limited_stroke_series_pair_a8() {
    let ls = LimitedSeries::new(2e5, 1.2e6, 0.04).unwrap();
    assert!((ls.x_knee - 0.04667).abs() < 5e-6);
    assert_relative_eq!(ls.x_knee, 0.04 * (1.0 + 2e5 / 1.2e6), max_relative = 1e-15);
    assert_relative_eq!(ls.f_knee, 8000.0);
    assert_relative_eq!(
        ls.x_knee,
        ls.f_knee * (1.0 / 2e5 + 1.0 / 1.2e6),
        max_relative = 1e-15
    );
    assert_relative_eq!(ls.k_series, 2e5 * 1.2e6 / 1.4e6, max_relative = 1e-15);
    assert_relative_eq!(ls.e_knee, 0.5 * 8000.0 * ls.x_knee, max_relative = 1e-15);
    // Force continuous at the knee, slope k₂ beyond; energy = ∫F dx.
    assert_relative_eq!(
        ls.force_at(ls.x_knee).unwrap(),
        ls.f_knee,
        max_relative = 1e-15
    );
    assert_relative_eq!(
        ls.force_at(ls.x_knee + 0.01).unwrap(),
        ls.f_knee + 1.2e4,
        max_relative = 1e-12
    );
    let n = 20000;
    let x_end = 0.08;
    let mut w = 0.0;
    for i in 0..n {
        let x = (i as f64 + 0.5) * x_end / n as f64;
        w += ls.force_at(x).unwrap() * x_end / n as f64;
    }
    assert_relative_eq!(ls.energy_at(x_end).unwrap(), w, max_relative = 1e-7);
    assert_eq!(ls.energy_at(0.0).unwrap(), 0.0);
    // Inverse on both branches, and through an impact.
    for x in [0.0, 0.01, 0.03, ls.x_knee, 0.05, 0.08, 0.5] {
        let e = ls.energy_at(x).unwrap();
        let a = ls.compression_for_energy(e).unwrap();
        assert!((a.x - x).abs() <= 1e-14 * x.max(1e-3), "{x}: {}", a.x);
        assert_relative_eq!(
            a.force,
            ls.force_at(x).unwrap(),
            max_relative = 1e-12,
            epsilon = 1e-9
        );
        assert_eq!(a.beyond_knee, x > ls.x_knee * (1.0 + 1e-12));
    }
    let a = ls.compression_for_impact(1000.0, KMH10).unwrap();
    assert_relative_eq!(a.e, 0.5 * 1000.0 * KMH10 * KMH10);
    assert_relative_eq!(ls.energy_at(a.x).unwrap(), a.e, max_relative = 1e-13);
    assert!(a.beyond_knee);
    // Errors.
    assert_eq!(
        LimitedSeries::new(0.0, 1.0, 1.0).unwrap_err().input(),
        Some("k1")
    );
    assert_eq!(
        LimitedSeries::new(1.0, f64::NAN, 1.0).unwrap_err().input(),
        Some("k2")
    );
    assert_eq!(
        LimitedSeries::new(1.0, 1.0, -1.0).unwrap_err().input(),
        Some("delta1")
    );
    assert_eq!(ls.force_at(-0.1).unwrap_err().input(), Some("x"));
    assert_eq!(ls.energy_at(f64::INFINITY).unwrap_err().input(), Some("x"));
    assert_eq!(
        ls.compression_for_energy(-1.0).unwrap_err().input(),
        Some("E")
    );
    assert_eq!(
        ls.compression_for_impact(0.0, 1.0).unwrap_err().input(),
        Some("m")
    );
    assert_eq!(
        ls.compression_for_impact(1.0, f64::NAN)
            .unwrap_err()
            .input(),
        Some("v0")
    );
}

// ---------------------------------------------------------------------------
// Invalid inputs
// ---------------------------------------------------------------------------

#[test]
fn invalid_inputs_name_the_field() {
    let ok = Resistance::Spring { k: 1e5 };
    let bad = [f64::NAN, f64::INFINITY, -1.0, 0.0];
    for v in bad {
        assert_eq!(stop(v, 1.0, ok).unwrap_err().input(), Some("m"));
        assert_eq!(stop(1.0, v, ok).unwrap_err().input(), Some("v0"));
        assert_eq!(
            stop(1.0, 1.0, Resistance::ConstantForce { f_t: v })
                .unwrap_err()
                .input(),
            Some("F_t")
        );
        assert_eq!(
            stop(1.0, 1.0, Resistance::Spring { k: v })
                .unwrap_err()
                .input(),
            Some("k")
        );
        assert_eq!(
            stop(1.0, 1.0, Resistance::SpringQuadratic { k: v, r: 1.0 })
                .unwrap_err()
                .input(),
            Some("k")
        );
        assert_eq!(
            design_for_force(1.0, 1.0, DesignCase::Spring, v)
                .unwrap_err()
                .input(),
            Some("F_allow")
        );
        assert_eq!(
            design_for_distance(1.0, 1.0, DesignCase::Spring, v)
                .unwrap_err()
                .input(),
            Some("x_allow")
        );
    }
    for v in [f64::NAN, -1.0] {
        assert_eq!(
            stop(1.0, 1.0, Resistance::SpringFriction { k: 1.0, f_t: v })
                .unwrap_err()
                .input(),
            Some("F_t")
        );
        assert_eq!(
            stop(1.0, 1.0, Resistance::SpringViscous { k: 1.0, b: v })
                .unwrap_err()
                .input(),
            Some("b")
        );
        assert_eq!(
            stop(1.0, 1.0, Resistance::SpringQuadratic { k: 1.0, r: v })
                .unwrap_err()
                .input(),
            Some("R")
        );
        assert_eq!(
            design_for_force(1.0, 1.0, DesignCase::SpringViscous { b: v }, 5.0)
                .unwrap_err()
                .input(),
            Some("b")
        );
    }
    let s = stop(1.0, 1.0, ok).unwrap();
    assert_eq!(s.state_at(-1.0).unwrap_err().input(), Some("t"));
    assert_eq!(s.state_at(f64::NAN).unwrap_err().input(), Some("t"));
    assert_eq!(s.course(f64::INFINITY, 10).unwrap_err().input(), Some("t"));
    assert!(matches!(
        s.course(1.0, usize::MAX),
        Err(StoppingError::TooManySamples { .. })
    ));
    let fast = stop(1.0, 10.0, ok).unwrap();
    assert_eq!(
        fast.state_at(f64::MAX).unwrap_err(),
        StoppingError::OutOfRange
    );
    assert_eq!(s.v_of_x(f64::NAN), None);
    // Out-of-range combinations: an error, not inf.
    let e = stop(1e300, 1e300, ok).unwrap_err();
    assert_eq!((e.clone(), e.input()), (StoppingError::OutOfRange, None));
}

// ---------------------------------------------------------------------------
// Cost of the quadratic case (runs on every keystroke in the browser)
// ---------------------------------------------------------------------------

#[test]
fn quadratic_case_is_cheap() {
    let res = Resistance::SpringQuadratic { k: 5e5, r: 2.0 };
    let s = stop(1000.0, KMH10, res).unwrap();
    // A few dozen steps per stroke at rtol 1e-11, 400 samples by binary search.
    assert!(
        s.integration_steps() < 400,
        "{} steps",
        s.integration_steps()
    );
    for r in [1e-6, 0.1, 10.0, 1e3, 1e6, 1e12] {
        let s = stop(1000.0, KMH10, Resistance::SpringQuadratic { k: 5e5, r }).unwrap();
        assert!(
            s.integration_steps() < 2000,
            "R = {r}: {} steps",
            s.integration_steps()
        );
    }
    // Beyond ρ = R v0/ω = 1e12 the case is refused, with the input named.
    let e = stop(
        1000.0,
        KMH10,
        Resistance::SpringQuadratic { k: 5e5, r: 1e14 },
    )
    .unwrap_err();
    assert!(matches!(e, StoppingError::DampingTooStrong { .. }));
    assert_eq!(e.input(), Some("R"));
    let n = 200;
    let start = std::time::Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        let s = stop(1000.0, KMH10 * (1.0 + i as f64 * 1e-3), res).unwrap();
        let c = s.course(2.5 * s.t_b, 400).unwrap();
        acc += c[399].x;
    }
    assert!(acc.is_finite());
    println!(
        "quadratic stop() + 400 samples: {:.1} µs",
        start.elapsed().as_secs_f64() * 1e6 / n as f64
    );
}

// ---------------------------------------------------------------------------
// Invariants
// ---------------------------------------------------------------------------

fn any_resistance() -> impl Strategy<Value = Resistance> {
    let k = 1e2..1e7f64;
    prop_oneof![
        (1e1..1e6f64).prop_map(|f_t| Resistance::ConstantForce { f_t }),
        k.clone().prop_map(|k| Resistance::Spring { k }),
        (k.clone(), 0.0..1e5f64).prop_map(|(k, f_t)| Resistance::SpringFriction { k, f_t }),
        (k.clone(), 0.0..1e6f64).prop_map(|(k, b)| Resistance::SpringViscous { k, b }),
        (k, 0.0..100.0f64).prop_map(|(k, r)| Resistance::SpringQuadratic { k, r }),
    ]
}

fn stiffness(res: Resistance) -> f64 {
    match res {
        Resistance::ConstantForce { .. } => 0.0,
        Resistance::Spring { k }
        | Resistance::SpringFriction { k, .. }
        | Resistance::SpringViscous { k, .. }
        | Resistance::SpringQuadratic { k, .. } => k,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn energy_is_never_created(m in 1.0..1e4f64, v0 in 0.1..30.0f64, res in any_resistance()) {
        let s = stop(m, v0, res).unwrap();
        let k = stiffness(res);
        prop_assert!(s.w_dis >= -1e-12 * s.e_kin);
        prop_assert!(s.e_el <= s.e_kin * (1.0 + 1e-12));
        prop_assert!(rel(s.w_dis + s.e_el, s.e_kin) < 1e-9);
        let t_end = s.t_sep.unwrap_or(s.t_b) * 1.5;
        for st in s.course(t_end, 200).unwrap() {
            let spring = if st.t <= s.t_sep.unwrap_or(f64::INFINITY) { 0.5 * k * st.x * st.x } else { 0.0 };
            prop_assert!(0.5 * m * st.v * st.v + spring <= s.e_kin * (1.0 + 1e-9), "{:?}", st);
            prop_assert!(st.x.is_finite() && st.v.is_finite() && st.a.is_finite() && st.force.is_finite());
            prop_assert!(st.force >= -1e-9 * s.f_max || st.t > s.t_b);
            if st.t <= s.t_b {
                prop_assert!(st.force <= s.f_max * (1.0 + 1e-9));
            }
        }
    }

    #[test]
    fn damping_only_shortens_and_cfe_at_most_one(m in 1.0..1e4f64, v0 in 0.1..30.0f64, res in any_resistance()) {
        let s = stop(m, v0, res).unwrap();
        if let Some(omega) = s.omega {
            prop_assert!(s.x_b <= v0 / omega * (1.0 + 1e-12));
            prop_assert!(s.t_b <= std::f64::consts::FRAC_PI_2 / omega * (1.0 + 1e-9));
        }
        prop_assert!(s.cfe <= 1.0 + 1e-12 && s.cfe > 0.0);
        prop_assert!(s.f_max >= s.stop_state().force * (1.0 - 1e-12));
    }

    #[test]
    fn design_round_trips_hold(m in 10.0..1e4f64, v0 in 0.5..20.0f64, damp in 0.0..1.0f64, which in 0usize..5, factor in 1.05..20.0f64) {
        let e = 0.5 * m * v0 * v0;
        let case = match which {
            0 => DesignCase::ConstantForce,
            1 => DesignCase::Spring,
            2 => DesignCase::SpringFriction { f_t: damp * e / 0.1 },
            3 => DesignCase::SpringViscous { b: damp * m * v0 / 0.1 },
            _ => DesignCase::SpringQuadratic { r: damp * 20.0 },
        };
        // Forces above the lowest possible peak for this case.
        let f_min = match case {
            DesignCase::SpringFriction { f_t } => f_t,
            DesignCase::SpringViscous { b } => b * v0,
            DesignCase::SpringQuadratic { r } => 0.5 * m * r * v0 * v0,
            _ => 0.0,
        }.max(e / 0.1);
        let f_allow = f_min * factor;
        let d = design_for_force(m, v0, case, f_allow).unwrap();
        let s = stop(m, v0, d.resistance).unwrap();
        prop_assert!(rel(s.f_max, f_allow) < 1e-8, "{:?}: {} vs {}", case, s.f_max, f_allow);
        let x_allow = 0.1 / factor;
        let d = design_for_distance(m, v0, case, x_allow).unwrap();
        let s = stop(m, v0, d.resistance).unwrap();
        prop_assert!(rel(s.x_b, x_allow) < 1e-8, "{:?}: {} vs {}", case, s.x_b, x_allow);
    }

    #[test]
    fn never_panics(m in any::<f64>(), v0 in any::<f64>(), p in any::<f64>(), q in any::<f64>(), t in any::<f64>(), which in 0usize..5) {
        let res = match which {
            0 => Resistance::ConstantForce { f_t: p },
            1 => Resistance::Spring { k: p },
            2 => Resistance::SpringFriction { k: p, f_t: q },
            3 => Resistance::SpringViscous { k: p, b: q },
            _ => Resistance::SpringQuadratic { k: p, r: q },
        };
        if let Ok(s) = stop(m, v0, res) {
            for v in [s.t_b, s.x_b, s.f_max, s.a_max, s.e_kin, s.w_dis, s.e_el, s.cfe] {
                prop_assert!(v.is_finite());
            }
            if let Ok(st) = s.state_at(t) {
                prop_assert!(st.x.is_finite() && st.v.is_finite() && st.force.is_finite());
            }
            let _ = s.v_of_x(t);
        }
        let _ = design_for_force(m, v0, DesignCase::SpringViscous { b: q }, p);
        let _ = design_for_distance(m, v0, DesignCase::SpringQuadratic { r: q }, p);
        let _ = compare(m, v0, p);
        let _ = combine(&[m, v0, p], Arrangement::Series);
        if let Ok(ls) = LimitedSeries::new(m, v0, p) {
            let _ = ls.compression_for_energy(q);
            let _ = ls.force_at(t);
        }
        let _ = lambert_w0(p);
        let _ = lambert_w0_branch_ratio(p);
    }
}

// ---------------------------------------------------------------------------
// The calculator's bounds are those of the physics
// ---------------------------------------------------------------------------

fn stopping_outcome(query: &str) -> impacts_core::form::Outcome {
    let (route, notices) = impacts_core::query::route(query);
    assert!(notices.is_empty(), "{query}: {notices:?}");
    let impacts_core::query::Route::Calculator { calc, states } = route else {
        panic!("{query}: not a calculator")
    };
    impacts_core::form::evaluate(calc, &states)
}

#[test]
fn friction_free_spring_friction_case_is_the_spring_case() {
    use impacts_core::model::OutValue;
    let common = "m=1000&v0=10km/h&k=500N/mm&t=30ms";
    let friction = stopping_outcome(&format!("?c=stopping&case=spring-friction&F_t=0&{common}"));
    let spring = stopping_outcome(&format!("?c=stopping&case=spring&{common}"));
    let (Some(f), Some(s)) = (friction.computed(), spring.computed()) else {
        panic!("F_t = 0 must compute: {friction:?}")
    };
    for id in [
        "t_b", "x_b", "F_max", "a_max", "E_kin", "x_at", "v_at", "F_at",
    ] {
        let (Some(OutValue::Number(a)), Some(OutValue::Number(b))) = (f.value(id), s.value(id))
        else {
            panic!("{id} missing")
        };
        assert!(
            rel(*a, *b) < 1e-12,
            "{id}: {a} with F_t = 0, {b} for the spring"
        );
    }
    assert_eq!(f.value("W_dis"), Some(&OutValue::Number(0.0)));
    // Without friction the book's (4.35) is the bare spring's and right: no note.
    assert!(
        !f.notes
            .iter()
            .any(|n| n.key == "stopping.note.book_friction"),
        "{:?}",
        f.notes
    );
    // A constant force of zero never stops the body: the field says so.
    let constant = stopping_outcome(&format!("?c=stopping&case=constant-force&F_t=0&{common}"));
    assert!(constant.error_for("F_t").is_some(), "{constant:?}");
}

#[test]
fn knee_note_only_where_the_knee_differs_from_the_stroke_as_shown() {
    let notes = |k2: &str| {
        common::computed("springs-limited", &[("k1", "10"), ("k2", k2)])
            .notes
            .iter()
            .any(|n| n.key == "springs-limited.note.book_knee")
    };
    assert!(notes("20"));
    // k₁/k₂ = 10⁻⁴ puts the knee at δ₁(1 + 10⁻⁴), the same to the digits shown.
    assert!(!notes("100000"));
}
