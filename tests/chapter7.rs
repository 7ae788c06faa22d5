//! Chapter 7 (vibrations): the book's example, the stated properties of the
//! resonance and transmissibility curves, closed forms against direct
//! numerical integration of the equations of motion, the dynamic absorber,
//! and the n-DOF chain against closed forms.

use std::f64::consts::{FRAC_1_SQRT_2, PI, SQRT_2};

use impacts::calculators::find;
use impacts::form::{evaluate, FieldState, Outcome};
use impacts::model::OutValue;
use impacts::numerics::ode::{solve, Options};
use impacts::physics::vibration::{
    eta_peak, phase_lag, xi, xi_max, xi_r, Forced, Oscillator, Regime,
};
use proptest::prelude::*;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// Results of calculator `id` with the inputs `query` (URL form, SI or with units).
fn results(id: &str, query: &[(&str, &str)]) -> Vec<(&'static str, OutValue)> {
    let calc = find(id).unwrap();
    let states: Vec<FieldState> = calc
        .inputs
        .iter()
        .map(|input| {
            let mut s = FieldState::default_for(input);
            if let Some((_, v)) = query.iter().find(|(k, _)| *k == input.id) {
                s = impacts::form::from_preset_value(input, v);
            }
            s
        })
        .collect();
    match evaluate(calc, &states) {
        Outcome::Computed(c) => c.values,
        other => panic!("{id} {query:?}: {other:?}"),
    }
}

fn num(values: &[(&'static str, OutValue)], id: &str) -> f64 {
    match values.iter().find(|(k, _)| *k == id) {
        Some((_, OutValue::Number(v))) => *v,
        other => panic!("{id}: {other:?}"),
    }
}

fn has(values: &[(&'static str, OutValue)], id: &str) -> bool {
    values.iter().any(|(k, _)| *k == id)
}

// ---------------------------------------------------------------------------
// 7.3–7.4: resonance, phase, transmissibility
// ---------------------------------------------------------------------------

#[test]
fn every_transmissibility_curve_passes_through_one_at_root_two() {
    for zeta in [0.0, 0.01, 0.1, 0.15, 0.2, 0.3, 0.5, 0.707, 1.0, 2.0, 10.0] {
        assert!((xi_r(SQRT_2, zeta) - 1.0).abs() < 1e-12, "δ = {zeta}");
    }
    // Undamped: |ξ| = 1 at η = √2 too (book-examples #88).
    assert!((xi(SQRT_2, 0.0) - 1.0).abs() < 1e-12);
    // Above √2 damping makes transmission worse, below it better.
    assert!(xi_r(2.0, 0.3) > xi_r(2.0, 0.1));
    assert!(xi_r(1.2, 0.3) < xi_r(1.2, 0.1));
}

#[test]
fn resonance_peak_lies_at_root_of_one_minus_two_zeta_squared() {
    for zeta in [0.02, 0.1, 0.2, 0.3, 0.5, 0.7] {
        let p = eta_peak(zeta).unwrap();
        assert!((p - (1.0 - 2.0 * zeta * zeta).sqrt()).abs() < 1e-15);
        // The analytic peak is the maximum of (7.24) on a fine grid.
        let (best, height) = (0..=200_000)
            .map(|i| i as f64 * 1.5e-5)
            .map(|e| (e, xi(e, zeta)))
            .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        assert!((best - p).abs() < 2e-3, "δ = {zeta}: grid peak {best}, (7.30) {p}");
        let xm = xi_max(zeta).unwrap();
        assert!(rel(xi(p, zeta), xm) < 1e-12, "(7.31) is ξ at η_p");
        assert!(height <= xm * (1.0 + 1e-12));
    }
    // δ = 1/√2 puts the peak at η = 0 (book-examples #86); beyond, none.
    assert!(eta_peak(FRAC_1_SQRT_2 - 1e-9).unwrap() < 1e-4);
    for zeta in [FRAC_1_SQRT_2, 0.75, 1.0, 3.0] {
        assert!(eta_peak(zeta).is_none() && xi_max(zeta).is_none());
        // ξ decreases monotonically and stays below 1.
        let mut last = xi(0.0, zeta);
        for i in 1..1000 {
            let v = xi(i as f64 * 0.005, zeta);
            assert!(v <= last && v <= 1.0 + 1e-15);
            last = v;
        }
    }
}

#[test]
fn phase_lag_is_in_zero_to_pi_and_passes_half_pi_at_resonance() {
    // Errata B6: δ = 0.1, η = 2 gives 3.0090 rad (the printed arctg gives −0.1326).
    assert!((phase_lag(2.0, 0.1) - 3.0090).abs() < 5e-5);
    for zeta in [0.01, 0.1, 0.5, 1.0, 4.0] {
        assert!((phase_lag(1.0, zeta) - PI / 2.0).abs() < 1e-15);
        let mut last = 0.0;
        for i in 0..=400 {
            let p = phase_lag(i as f64 * 0.01, zeta);
            assert!((0.0..=PI).contains(&p) && p >= last);
            last = p;
        }
    }
    assert_eq!(phase_lag(0.99, 0.0), 0.0);
    assert_eq!(phase_lag(1.01, 0.0), PI);
}

/// x'' + 2N x' + ω² x = (F0/m) sin Ωt integrated from rest by DOPRI5.
fn integrate_forced(f: &Forced, t_end: f64) -> impacts::numerics::ode::Solution<2> {
    let (m, k, b, f0, w) = (f.osc.m, f.osc.k, f.osc.b, f.f0, f.big_omega);
    let options = Options { rtol: 1e-11, atol: 1e-14, max_steps: 2_000_000, ..Options::default() };
    solve(
        |t, y| [y[1], (f0 * (w * t).sin() - b * y[1] - k * y[0]) / m],
        0.0,
        [0.0, 0.0],
        t_end,
        &options,
    )
    .unwrap()
}

#[test]
fn motion_from_rest_matches_numerical_integration_and_settles_to_the_steady_state() {
    for (b, w) in [(632.5, 30.0), (632.5, 94.87), (3000.0, 10.0), (20000.0, 50.0), (0.0, 20.0), (0.0, 60.0)] {
        let osc = Oscillator::new(100.0, 1e5, b).unwrap();
        let f = Forced::new(osc, 1000.0, w).unwrap();
        let x = f.from_rest();
        let t_end = 3.0;
        let sol = integrate_forced(&f, t_end);
        let scale = f.r().max(f.r_st());
        for i in 1..=300 {
            let t = t_end * i as f64 / 300.0;
            let num = sol.sample(t).unwrap()[0];
            assert!((x(t) - num).abs() < 1e-7 * scale, "b={b} Ω={w} t={t}: {} vs {num}", x(t));
        }
        if b > 0.0 {
            // After the transient (e^{−N t} small) only r sin(Ωt − φ) remains.
            let late = 40.0 / osc.decay_rate();
            let sol = integrate_forced(&f, late + 1.0);
            for i in 0..50 {
                let t = late + i as f64 * 0.02;
                let err = (sol.sample(t).unwrap()[0] - f.steady(t)).abs();
                assert!(err < 1e-6 * f.r(), "b={b} Ω={w} t={t}: |Δ| = {err}, r = {}", f.r());
            }
        }
    }
}

#[test]
fn undamped_resonance_grows_linearly() {
    let osc = Oscillator::new(100.0, 1e5, 0.0).unwrap();
    let f = Forced::new(osc, 1000.0, osc.omega()).unwrap();
    assert!(f.unbounded());
    let x = f.from_rest();
    let sol = integrate_forced(&f, 5.0);
    for i in 1..=100 {
        let t = 0.05 * i as f64;
        assert!((x(t) - sol.sample(t).unwrap()[0]).abs() < 1e-8);
    }
    // Peaks of x grow by a_p/(2ω) per second (7.28–7.29).
    let growth = 1000.0 / 100.0 / (2.0 * osc.omega());
    let t = 2.0 * PI / osc.omega() * 20.0;
    assert!(rel(x(t).abs(), growth * t) < 1e-3);
}

#[test]
fn forced_calculator_reports_the_closed_forms() {
    let v = results("forced-vibration", &[("m", "100 kg"), ("k", "1e5 N/m"), ("b", "632.4555320336759 N·s/m"), ("F0", "1000 N"), ("Omega", "60 rad/s")]);
    let eta = 60.0 / 1000f64.sqrt();
    assert!(rel(num(&v, "zeta"), 0.1) < 1e-12);
    assert!(rel(num(&v, "eta"), eta) < 1e-12);
    assert!(rel(num(&v, "xi"), xi(eta, 0.1)) < 1e-12);
    assert!(rel(num(&v, "r"), 0.01 * xi(eta, 0.1)) < 1e-12);
    assert!(rel(num(&v, "phi"), phase_lag(eta, 0.1)) < 1e-12);
    assert!(rel(num(&v, "phi_deg"), phase_lag(eta, 0.1).to_degrees()) < 1e-12);
    assert!(rel(num(&v, "R0"), 1000.0 * xi_r(eta, 0.1)) < 1e-12);
    assert!(rel(num(&v, "eta_peak"), 0.98f64.sqrt()) < 1e-12);
    assert!(rel(num(&v, "xi_max"), 1.0 / (0.2 * 0.99f64.sqrt())) < 1e-12);
    // W = π F0 r sin φ equals the damper's work π b Ω r².
    let r = num(&v, "r");
    assert!(rel(num(&v, "dissipated_per_cycle"), PI * 632.4555320336759 * 60.0 * r * r) < 1e-10);
    // Rpm and Hz are units of Ω.
    let hz = results("forced-vibration", &[("Omega", "5Hz")]);
    assert!(rel(num(&hz, "eta"), 10.0 * PI / 1000f64.sqrt()) < 1e-12);
    // Undamped resonance: no infinite steady results.
    let v = results("forced-vibration", &[("b", "0"), ("Omega", "31.622776601683793 rad/s")]);
    assert!(!has(&v, "xi") && !has(&v, "r") && !has(&v, "xi_max"));
    assert_eq!(num(&v, "eta_peak"), 1.0);
    // No peak for δ ≥ 1/√2.
    let v = results("forced-vibration", &[("b", "4472.2")]);
    assert!(!has(&v, "eta_peak") && !has(&v, "xi_max"));
}

#[test]
fn forced_plots_hold_the_family_and_switch_to_log_axes() {
    let calc = find("forced-vibration").unwrap();
    for axes in ["lin", "log"] {
        for b in ["0", "632.5", "4472"] {
            let states: Vec<FieldState> = calc
                .inputs
                .iter()
                .map(|i| match i.id {
                    "axes" => impacts::form::from_preset_value(i, axes),
                    "b" => impacts::form::from_preset_value(i, b),
                    "Omega" => impacts::form::from_preset_value(i, "31.622776601683793"),
                    _ => FieldState::default_for(i),
                })
                .collect();
            let Outcome::Computed(c) = evaluate(calc, &states) else { panic!() };
            let res = c.plots.iter().find(|p| p.id == "resonance").unwrap();
            assert_eq!(res.x_log, axes == "log");
            assert_eq!(res.y_log, axes == "log");
            let strong = res.series.iter().filter(|s| s.emphasis == impacts::plot::Emphasis::Strong && !s.label.is_empty()).count();
            assert_eq!(strong, 1, "one highlighted curve");
            let labelled = res.series.iter().filter(|s| !s.label.is_empty()).count();
            assert!(labelled >= 7);
            for p in &c.plots {
                for s in &p.series {
                    assert!(s.points.iter().all(|(x, y)| x.is_finite() && y.is_finite()));
                    if p.x_log {
                        assert!(s.points.iter().all(|(x, _)| *x > 0.0));
                    }
                }
            }
            let tr = c.plots.iter().find(|p| p.id == "transmissibility").unwrap();
            assert!(tr.markers.iter().any(|m| (m.x - SQRT_2).abs() < 1e-15 && m.y == 1.0));
        }
    }
}

#[test]
fn free_motion_is_exact_in_every_regime() {
    for (b, regime) in [(0.0, Regime::Under), (2000.0, Regime::Under), (2.0 * 1e5f64.sqrt() * 10.0, Regime::Critical), (20000.0, Regime::Over), (1e6, Regime::Over)] {
        let osc = Oscillator::new(100.0, 1e5, b).unwrap();
        assert_eq!(osc.regime(), regime, "b = {b}");
        let motion = osc.free(0.01, -0.3);
        assert!((motion.x(0.0) - 0.01).abs() < 1e-15);
        assert!((motion.v(0.0) + 0.3).abs() < 1e-13);
        let (m, k) = (osc.m, osc.k);
        let options = Options { rtol: 1e-11, atol: 1e-15, max_steps: 2_000_000, ..Options::default() };
        let sol = solve(|_, y| [y[1], (-b * y[1] - k * y[0]) / m], 0.0, [0.01, -0.3], 1.0, &options).unwrap();
        for i in 1..=100 {
            let t = i as f64 * 0.01;
            let y = sol.sample(t).unwrap();
            assert!((motion.x(t) - y[0]).abs() < 1e-10, "b = {b}, t = {t}");
            assert!((motion.v(t) - y[1]).abs() < 1e-8, "b = {b}, t = {t}");
        }
    }
    // Logarithmic decrement: ratio of successive peaks.
    let osc = Oscillator::new(100.0, 1e5, 2000.0).unwrap();
    let motion = osc.free(0.01, 0.0);
    let period = 2.0 * PI / osc.omega_d().unwrap();
    let ratio = motion.envelope(0.0).unwrap() / motion.envelope(period).unwrap();
    assert!(rel(ratio.ln(), osc.log_dec().unwrap()) < 1e-12);
    assert!(rel(motion.envelope(osc.half_life().unwrap()).unwrap(), motion.amplitude().unwrap() / 2.0) < 1e-12);
}

proptest! {
    #[test]
    fn transmissibility_is_one_at_root_two_for_any_damping(zeta in 0.0f64..20.0) {
        prop_assert!((xi_r(SQRT_2, zeta) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn phase_lag_stays_in_range(eta in 0.0f64..100.0, zeta in 0.0f64..10.0) {
        let p = phase_lag(eta, zeta);
        prop_assert!((0.0..=PI).contains(&p));
    }
}
