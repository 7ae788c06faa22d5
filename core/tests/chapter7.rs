//! Chapter 7 (vibrations): the book's example, the stated properties of the
//! resonance and transmissibility curves, closed forms against direct
//! numerical integration of the equations of motion, the dynamic absorber,
//! and the n-DOF chain against closed forms.

use std::f64::consts::{FRAC_1_SQRT_2, PI, SQRT_2};

use impacts_core::calculators::find;
use impacts_core::form::{evaluate, FieldState, Outcome};
use impacts_core::message::MessageArg;
use impacts_core::model::OutValue;
use impacts_core::numerics::ode::{solve, Options};
use impacts_core::physics::vibration::{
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
                s = impacts_core::form::from_preset_value(input, v);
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
        assert!(
            (best - p).abs() < 2e-3,
            "δ = {zeta}: grid peak {best}, (7.30) {p}"
        );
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
fn integrate_forced(f: &Forced, t_end: f64) -> impacts_core::numerics::ode::Solution<2> {
    let (m, k, b, f0, w) = (f.osc.m, f.osc.k, f.osc.b, f.f0, f.big_omega);
    let options = Options {
        rtol: 1e-11,
        atol: 1e-14,
        max_steps: 2_000_000,
        ..Options::default()
    };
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
    for (b, w) in [
        (632.5, 30.0),
        (632.5, 94.87),
        (3000.0, 10.0),
        (20000.0, 50.0),
        (0.0, 20.0),
        (0.0, 60.0),
    ] {
        let osc = Oscillator::new(100.0, 1e5, b).unwrap();
        let f = Forced::new(osc, 1000.0, w).unwrap();
        let motion = f.from_rest();
        let t_end = 3.0;
        let sol = integrate_forced(&f, t_end);
        let scale = f.r().max(f.r_st());
        for i in 1..=300 {
            let t = t_end * i as f64 / 300.0;
            let num = sol.sample(t).unwrap()[0];
            assert!(
                (motion.x(t) - num).abs() < 1e-7 * scale,
                "b={b} Ω={w} t={t}: {} vs {num}",
                motion.x(t)
            );
        }
        if b > 0.0 {
            // After the transient (e^{−N t} small) only r sin(Ωt − φ) remains.
            let late = 40.0 / osc.decay_rate();
            let sol = integrate_forced(&f, late + 1.0);
            for i in 0..50 {
                let t = late + i as f64 * 0.02;
                let err = (sol.sample(t).unwrap()[0] - f.steady(t)).abs();
                assert!(
                    err < 1e-6 * f.r(),
                    "b={b} Ω={w} t={t}: |Δ| = {err}, r = {}",
                    f.r()
                );
            }
        }
    }
}

#[test]
fn undamped_resonance_grows_linearly() {
    let osc = Oscillator::new(100.0, 1e5, 0.0).unwrap();
    let f = Forced::new(osc, 1000.0, osc.omega()).unwrap();
    assert!(f.unbounded());
    let motion = f.from_rest();
    let sol = integrate_forced(&f, 5.0);
    for i in 1..=100 {
        let t = 0.05 * i as f64;
        assert!((motion.x(t) - sol.sample(t).unwrap()[0]).abs() < 1e-8);
    }
    // Peaks of x grow by a_p/(2ω) per second (7.28–7.29).
    let growth = 1000.0 / 100.0 / (2.0 * osc.omega());
    let t = 2.0 * PI / osc.omega() * 20.0;
    assert!(rel(motion.x(t).abs(), growth * t) < 1e-3);
}

#[test]
fn forced_calculator_reports_the_closed_forms() {
    let v = results(
        "forced-vibration",
        &[
            ("m", "100 kg"),
            ("k", "1e5 N/m"),
            ("b", "632.4555320336759 N·s/m"),
            ("F0", "1000 N"),
            ("Omega", "60 rad/s"),
        ],
    );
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
    assert!(
        rel(
            num(&v, "dissipated_per_cycle"),
            PI * 632.4555320336759 * 60.0 * r * r
        ) < 1e-10
    );
    // Rpm and Hz are units of Ω.
    let hz = results("forced-vibration", &[("Omega", "5Hz")]);
    assert!(rel(num(&hz, "eta"), 10.0 * PI / 1000f64.sqrt()) < 1e-12);
    // Undamped resonance: no infinite steady results.
    let v = results(
        "forced-vibration",
        &[("b", "0"), ("Omega", "31.622776601683793 rad/s")],
    );
    assert!(!has(&v, "xi") && !has(&v, "r") && !has(&v, "xi_max"));
    assert_eq!(num(&v, "eta_peak"), 1.0);
    // Ω typed to 7 digits at undamped resonance is resonance too, not ξ ≈ 10⁹.
    let v = results(
        "forced-vibration",
        &[("b", "0"), ("Omega", "31.6227766 rad/s")],
    );
    assert!(!has(&v, "xi") && !has(&v, "r"));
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
                    "axes" => impacts_core::form::from_preset_value(i, axes),
                    "b" => impacts_core::form::from_preset_value(i, b),
                    "Omega" => impacts_core::form::from_preset_value(i, "31.622776601683793"),
                    _ => FieldState::default_for(i),
                })
                .collect();
            let Outcome::Computed(c) = evaluate(calc, &states) else {
                panic!()
            };
            let res = c.plots.iter().find(|p| p.id == "resonance").unwrap();
            assert_eq!(res.x_log, axes == "log");
            assert_eq!(res.y_log, axes == "log");
            let strong = res
                .series
                .iter()
                .filter(|s| {
                    s.emphasis == impacts_core::plot::Emphasis::Strong && !s.label.is_empty()
                })
                .count();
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
            assert!(tr
                .markers
                .iter()
                .any(|m| (m.x - SQRT_2).abs() < 1e-15 && m.y == 1.0));
        }
    }
}

#[test]
fn free_motion_is_exact_in_every_regime() {
    for (b, regime) in [
        (0.0, Regime::Under),
        (2000.0, Regime::Under),
        (2.0 * 1e5f64.sqrt() * 10.0, Regime::Critical),
        (20000.0, Regime::Over),
        (1e6, Regime::Over),
    ] {
        let osc = Oscillator::new(100.0, 1e5, b).unwrap();
        assert_eq!(osc.regime(), regime, "b = {b}");
        let motion = osc.free(0.01, -0.3);
        assert!((motion.x(0.0) - 0.01).abs() < 1e-15);
        assert!((motion.v(0.0) + 0.3).abs() < 1e-13);
        let (m, k) = (osc.m, osc.k);
        let options = Options {
            rtol: 1e-11,
            atol: 1e-15,
            max_steps: 2_000_000,
            ..Options::default()
        };
        let sol = solve(
            |_, y| [y[1], (-b * y[1] - k * y[0]) / m],
            0.0,
            [0.01, -0.3],
            1.0,
            &options,
        )
        .unwrap();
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
    assert!(
        rel(
            motion.envelope(osc.half_life().unwrap()).unwrap(),
            motion.amplitude().unwrap() / 2.0
        ) < 1e-12
    );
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

    /// The plotted curves step from instant to instant by complex
    /// multiplication; they must equal the closed forms evaluated at each
    /// instant, in every regime, for the longest spans the plots show.
    #[test]
    fn motion_on_a_grid_equals_the_closed_form_at_each_instant(
        m in 0.1f64..1e3,
        k in 1.0f64..1e6,
        damping in prop_oneof![Just(0.0), Just(1.0), 0.0f64..3.0],
        x0 in -1.0f64..1.0,
        v0 in -10.0f64..10.0,
        f0 in 1.0f64..1e4,
        eta in prop_oneof![Just(1.0), 0.05f64..5.0],
        periods in 1.0f64..40.0,
        n in 1usize..2000,
    ) {
        let b = damping * 2.0 * (k * m).sqrt();
        let osc = Oscillator::new(m, k, b).unwrap();
        let t_end = periods * 2.0 * PI / osc.omega();
        let grid = |i: usize| t_end * i as f64 / n as f64;
        let free = osc.free(x0, v0);
        let scale = x0.abs() + v0.abs() / osc.omega() + 1e-300;
        for (i, x) in free.x_on_grid(t_end, n).into_iter().enumerate() {
            prop_assert!((x - free.x(grid(i))).abs() <= 1e-12 * scale, "free, i = {}", i);
        }
        let forced = Forced::new(osc, f0, eta * osc.omega()).unwrap();
        let motion = forced.from_rest();
        let steady = motion.steady.x_on_grid(t_end, n);
        let scale = forced.r_st() * (1.0 + forced.xi().min(1e6)) + forced.resonant_growth(t_end);
        for (i, x) in steady.into_iter().enumerate() {
            prop_assert!((x - motion.steady.x(grid(i))).abs() <= 1e-12 * scale, "steady, i = {}", i);
        }
    }
}

// ---------------------------------------------------------------------------
// 7.5: the book's road example (book-examples #89–#98)
// ---------------------------------------------------------------------------

#[test]
fn road_example_of_the_book() {
    let at5 = results(
        "road-excitation",
        &[
            ("m", "100"),
            ("k", "19620 N/m"),
            ("b", "0"),
            ("a", "20 mm"),
            ("L", "1 m"),
            ("v", "5 m/s"),
        ],
    );
    // ω = 14.01 s⁻¹, f = 2.229 Hz, Ω = 15.708 s⁻¹, f_v = 2.5 Hz, |y0| = 78 mm.
    assert!((num(&at5, "omega") - 14.00714).abs() < 5e-5);
    assert!((num(&at5, "f_n") - 2.229306).abs() < 5e-6);
    assert!((num(&at5, "Omega") - 15.70796).abs() < 5e-6);
    assert!((num(&at5, "f_exc") - 2.5).abs() < 1e-12);
    assert!((num(&at5, "y0") - 0.0776413).abs() < 5e-7);
    assert!((num(&at5, "y0") - 0.078).abs() < 0.0005, "book 78 mm");
    // The book's signed value is negative above resonance (opposite phase).
    assert!((num(&at5, "y0_signed") + 0.0776413).abs() < 5e-7);
    assert!(
        (num(&at5, "y0") / 0.02 - 3.882065).abs() < 5e-6,
        "'nearly four times'"
    );
    let at20 = results(
        "road-excitation",
        &[
            ("m", "100"),
            ("k", "19620 N/m"),
            ("b", "0"),
            ("a", "20 mm"),
            ("L", "1 m"),
            ("v", "20 m/s"),
        ],
    );
    assert!((num(&at20, "Omega") - 62.83185).abs() < 5e-5);
    assert!((num(&at20, "y0") - 0.001045942).abs() < 5e-9);
    assert!((num(&at20, "y0") - 0.001).abs() < 0.00005, "book 1 mm");
    assert!(
        (num(&at20, "eta") - 4.485701).abs() < 5e-6,
        "'four-and-half'"
    );
    // With a damper: absolute transmissibility, equal to one at η = √2.
    let v_sqrt2 = SQRT_2 * 19620f64.sqrt() / 10.0 / PI;
    let damped = results(
        "road-excitation",
        &[("b", "800"), ("v", &format!("{v_sqrt2} m/s"))],
    );
    assert!((num(&damped, "T_abs") - 1.0).abs() < 1e-12);
    assert!(!has(&damped, "y0_signed"));
}

// ---------------------------------------------------------------------------
// 7.6–7.10: beam, shaft, hysteresis
// ---------------------------------------------------------------------------

#[test]
fn beam_amplitude_is_xi_times_the_static_deflection() {
    let v = results(
        "beam-vibration",
        &[
            ("E", "210 GPa"),
            ("J", "1000 cm⁴"),
            ("l", "4 m"),
            ("m", "500 kg"),
            ("F0", "1 kN"),
            ("Omega", "500 rpm"),
            ("b", "0"),
        ],
    );
    let k = 48.0 * 210e9 * 1e-5 / 64.0;
    assert!(rel(num(&v, "k"), k) < 1e-12);
    assert!(rel(num(&v, "y_st"), 1000.0 / k) < 1e-12);
    let eta = 500.0 * 2.0 * PI / 60.0 / (k / 500.0).sqrt();
    assert!(rel(num(&v, "y0"), 1000.0 / k / (1.0 - eta * eta).abs()) < 1e-12);
}

#[test]
fn shaft_self_centres_above_the_critical_speed() {
    let shaft = impacts_core::physics::vibration::Shaft::new(20.0, 2e6, 1e-4, 0.0).unwrap();
    let wc = shaft.critical();
    assert!(rel(wc, 1e5f64.sqrt()) < 1e-15);
    for eta in [0.3, 0.9, 1.1, 3.0, 100.0] {
        let s = impacts_core::physics::vibration::Shaft::new(20.0, 2e6, 1e-4, eta * wc).unwrap();
        // Force balance (7.55): m e Ω² = δ (k − m Ω²).
        let lhs = s.m * s.e * s.big_omega.powi(2);
        assert!(rel(lhs, s.delta() * (s.k - s.m * s.big_omega.powi(2))) < 1e-12);
        assert!(rel(s.shaft_force(), s.m * s.centroid() * s.big_omega.powi(2)) < 1e-12);
        if eta > 1.0 {
            assert!(s.delta() < 0.0);
        }
        // The centroid lies nearer the bearing axis than at rest above √2 Ω_c.
        assert_eq!(s.centroid().abs() < s.e, eta > SQRT_2);
    }
    let fast = impacts_core::physics::vibration::Shaft::new(20.0, 2e6, 1e-4, 1000.0 * wc).unwrap();
    assert!((fast.delta() + 1e-4).abs() < 1e-9, "δ → −e");
}

#[test]
fn hysteresis_work_equals_the_area_of_the_loop() {
    for phi_deg in [0.0f64, 10.0, 30.0, 90.0, 150.0] {
        let phi = phi_deg.to_radians();
        let w = impacts_core::physics::vibration::hysteresis_work(1000.0, 0.002, phi).unwrap();
        // ∮ F dx by the trapezoidal rule over one period of the ellipse.
        let n = 20_000;
        let pt = |i: usize| {
            let p = 2.0 * PI * i as f64 / n as f64;
            (0.002 * (p - phi).sin(), 1000.0 * p.sin())
        };
        let area: f64 = (0..n)
            .map(|i| {
                let ((x0, f0), (x1, f1)) = (pt(i), pt(i + 1));
                0.5 * (f0 + f1) * (x1 - x0)
            })
            .sum();
        assert!(
            (area - w).abs() < 1e-6 * PI * 2.0,
            "φ = {phi_deg}°: {area} vs {w}"
        );
    }
    let v = results(
        "hysteresis",
        &[("F0", "1 kN"), ("x0", "2 mm"), ("phi", "90 deg")],
    );
    assert!(rel(num(&v, "W"), PI * 2.0) < 1e-12);
}

// ---------------------------------------------------------------------------
// 7.11: the dynamic absorber
// ---------------------------------------------------------------------------

#[test]
fn tuned_absorber_stops_body_one() {
    use impacts_core::physics::vibration::Absorber;
    // Errata B10: F0 = 300 N, k2 = 1e5 N/m tuned: A1 = 0, A2 = −0.003 m.
    let a = Absorber::new(1000.0, 1e6, 100.0, 1e5, 0.0, 300.0).unwrap();
    let (a1, a2) = a.undamped(a.tuned());
    assert!(a1.abs() < 1e-18);
    assert!((a2 + 0.003).abs() < 1e-15);
    let v = results("absorber", &[]);
    assert!(num(&v, "A1").abs() < 1e-12);
    assert!((num(&v, "A2") + 0.003).abs() < 1e-9);
    // The amplitudes solve (7.64)–(7.65) at any Ω.
    for w in [5.0, 20.0, 27.0, 40.0, 80.0] {
        let (a1, a2) = a.undamped(w);
        assert!((-a1 * w * w * a.m1 + a.k1 * a1 + a.k2 * (a1 - a2) - a.f0).abs() < 1e-9 * a.f0);
        assert!((-a2 * w * w * a.m2 + a.k2 * (a2 - a1)).abs() < 1e-9 * a.f0);
        // With b2 → 0 the damped amplitudes tend to the undamped magnitudes.
        let d = Absorber { b2: 1e-9, ..a };
        let (d1, d2) = d.damped(w);
        assert!(rel(d1, a1.abs()) < 1e-6 && rel(d2, a2.abs()) < 1e-6);
    }
    // The new resonances are the pair's natural frequencies (7.79): A1 infinite there.
    let (w1, w2) = a.natural();
    assert!(w1 < a.tuned() && a.tuned() < w2);
    for w in [w1, w2] {
        assert!(a.undamped(w).0.abs() > 1e6);
    }
}

#[test]
fn den_hartog_optimum_levels_the_fixed_points() {
    use impacts_core::physics::vibration::Absorber;
    let base = Absorber::new(1000.0, 1e6, 100.0, 1e5, 0.0, 300.0).unwrap();
    let opt = Absorber {
        k2: base.den_hartog_k2(),
        b2: base.den_hartog_b2(),
        ..base
    };
    let (p, q) = opt.fixed_points();
    // |A1| at the fixed points does not depend on b2, and with the optimum tuning both are equal.
    for b2 in [10.0, 500.0, 5000.0] {
        let o = Absorber { b2, ..opt };
        assert!(rel(o.damped(p).0, opt.damped(p).0) < 1e-9);
        assert!(rel(o.damped(q).0, opt.damped(q).0) < 1e-9);
    }
    assert!(rel(opt.damped(p).0, opt.damped(q).0) < 1e-9);
    // Their height is Den Hartog's peak, and the optimum curve barely exceeds it.
    assert!(rel(opt.damped(p).0, opt.den_hartog_peak()) < 1e-9);
    let top = (1..4000)
        .map(|i| opt.damped(i as f64 * 0.015).0)
        .fold(0.0, f64::max);
    assert!(top < 1.02 * opt.den_hartog_peak() && top >= opt.den_hartog_peak() * 0.999);
}

// ---------------------------------------------------------------------------
// 7.12: chains of masses and springs
// ---------------------------------------------------------------------------

use impacts_core::numerics::tridiagonal::symmetric_tridiagonal_eigen;
use impacts_core::physics::modes::{
    chain_modes, stiffness_matrix, two_mass_closed_form, Ends, ModesError,
};
use nalgebra::{DMatrix, SymmetricEigen};

#[test]
fn two_masses_agree_with_the_closed_form() {
    for (masses, springs) in [
        ([1000.0, 100.0], vec![1e6, 1e5]),
        ([1.0, 3.0], vec![10.0, 1000.0]),
        ([2.0, 2.0], vec![5.0, 7.0, 11.0]),
    ] {
        let modes = chain_modes(&masses, &springs).unwrap();
        let (w1, w2) = two_mass_closed_form(masses, &springs);
        assert!(rel(modes.omegas[0], w1) < 1e-12 && rel(modes.omegas[1], w2) < 1e-12);
        if springs.len() == 2 {
            let (a, b) = impacts_core::physics::vibration::two_dof_frequencies(
                masses[0], springs[0], masses[1], springs[1],
            );
            assert!(rel(a, w1) < 1e-14 && rel(b, w2) < 1e-14);
        }
    }
    let v = results("modes", &[("masses", "1000, 100"), ("springs", "1e6, 1e5")]);
    let Some((_, OutValue::List(closed))) = v.iter().find(|(k, _)| *k == "omegas_closed") else {
        panic!()
    };
    let Some((_, OutValue::List(eig))) = v.iter().find(|(k, _)| *k == "omegas") else {
        panic!()
    };
    assert!(rel(closed[0], eig[0]) < 1e-12 && rel(closed[1], eig[1]) < 1e-12);
}

/// ω_j = 2√(k/m) sin(jπ/(2(n + 1))) for n equal masses between two walls.
fn uniform_fixed_fixed(n: usize, m: f64, k: f64) -> Vec<f64> {
    (1..=n)
        .map(|j| 2.0 * (k / m).sqrt() * (j as f64 * PI / (2.0 * (n + 1) as f64)).sin())
        .collect()
}

#[test]
fn uniform_chain_has_the_analytic_frequencies_up_to_200_masses() {
    for n in [1, 3, 10, 50, 200] {
        let (m, k) = (2.5, 4000.0);
        let modes = chain_modes(&vec![m; n], &vec![k; n + 1]).unwrap();
        assert_eq!(modes.ends, Ends::FixedFixed);
        for (got, want) in modes.omegas.iter().zip(uniform_fixed_fixed(n, m, k)) {
            assert!(rel(*got, want) < 1e-10, "n = {n}: {got} vs {want}");
        }
        // Fixed–free uniform chain: ω_j = 2√(k/m) sin((2j − 1)π/(2(2n + 1))).
        let free = chain_modes(&vec![m; n], &vec![k; n]).unwrap();
        for (j, got) in free.omegas.iter().enumerate() {
            let want =
                2.0 * (k / m).sqrt() * ((2 * j + 1) as f64 * PI / (2.0 * (2 * n + 1) as f64)).sin();
            assert!(rel(*got, want) < 1e-10, "fixed–free n = {n}, j = {j}");
        }
    }
}

#[test]
fn modes_are_mass_orthonormal_and_solve_the_eigenproblem() {
    let masses: Vec<f64> = (0..40)
        .map(|i| 1.0 + (i as f64 * 0.37).sin().abs() * 9.0)
        .collect();
    let springs: Vec<f64> = (0..41)
        .map(|i| 1e3 * (1.0 + (i as f64 * 0.71).cos().abs() * 50.0))
        .collect();
    let modes = chain_modes(&masses, &springs).unwrap();
    let k = stiffness_matrix(masses.len(), &springs);
    let n = masses.len();
    for a in 0..n {
        for b in 0..n {
            let mo: f64 = (0..n)
                .map(|i| modes.shapes[a][i] * masses[i] * modes.shapes[b][i])
                .sum();
            let want = if a == b { 1.0 } else { 0.0 };
            assert!((mo - want).abs() < 1e-10, "φ{a}ᵀMφ{b} = {mo}");
        }
        // K φ = ω² M φ.
        let w2 = modes.omegas[a].powi(2);
        for i in 0..n {
            let kphi: f64 = (0..n).map(|j| k[(i, j)] * modes.shapes[a][j]).sum();
            assert!((kphi - w2 * masses[i] * modes.shapes[a][i]).abs() < 1e-8 * w2 * masses[i]);
        }
        let unit = modes.unit_shape(a);
        assert!((unit.iter().fold(0.0f64, |m, v| m.max(v.abs())) - 1.0).abs() < 1e-15);
    }
    assert!(modes.omegas.windows(2).all(|w| w[0] <= w[1]), "ascending");
}

/// Checks a decomposition of the tridiagonal matrix (diag, off) against
/// nalgebra's dense `SymmetricEigen`: the same eigenvalues, orthonormal
/// vectors, and T v = λ v, each to a few ε ‖T‖ per row.
fn check_tridiagonal(diag: &[f64], off: &[f64]) {
    let n = diag.len();
    let t = DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            diag[i]
        } else if i == j + 1 {
            off[j]
        } else if j == i + 1 {
            off[i]
        } else {
            0.0
        }
    });
    let norm = (0..n).map(|i| t.row(i).abs().sum()).fold(0.0, f64::max);
    let tol = 1e3 * f64::EPSILON * norm.max(f64::MIN_POSITIVE);
    let eig = symmetric_tridiagonal_eigen(diag, off).unwrap();
    let mut dense: Vec<f64> = SymmetricEigen::new(t.clone())
        .eigenvalues
        .iter()
        .copied()
        .collect();
    dense.sort_by(f64::total_cmp);
    for (got, want) in eig.values.iter().zip(&dense) {
        assert!(
            (got - want).abs() <= tol,
            "eigenvalue {got} vs dense {want}"
        );
    }
    assert!(eig.values.windows(2).all(|w| w[0] <= w[1]), "ascending");
    let gram = eig.vectors.transpose() * &eig.vectors;
    let off_identity = (gram - DMatrix::identity(n, n)).amax();
    assert!(
        off_identity < 1e3 * n as f64 * f64::EPSILON,
        "VᵀV − I = {off_identity}"
    );
    let residual = (&t * &eig.vectors
        - &eig.vectors * DMatrix::from_diagonal(&eig.values.clone().into()))
    .amax();
    assert!(residual <= tol, "T V − V Λ = {residual}, ‖T‖ = {norm}");
}

#[test]
fn tridiagonal_solver_matches_the_dense_one_on_hard_matrices() {
    // One entry; two; a constant diagonal with no coupling (every eigenvalue
    // the same, any basis); a split matrix with equal blocks.
    check_tridiagonal(&[3.0], &[]);
    check_tridiagonal(&[2.0, -1.0], &[0.5]);
    check_tridiagonal(&[4.0; 6], &[0.0; 5]);
    check_tridiagonal(&[1.0, 2.0, 1.0, 2.0, 1.0, 2.0], &[1.0, 1.0, 0.0, 1.0, 1.0]);
    // Wilkinson's W₂₁⁺: its largest eigenvalues come in pairs that agree to
    // about 10⁻¹⁴, so their vectors need the cluster's orthogonalisation.
    let w: Vec<f64> = (0..21).map(|i| (10.0 - i as f64).abs()).collect();
    check_tridiagonal(&w, &[1.0; 20]);
    // Entries over twelve orders of magnitude, and a uniform chain of 500.
    let graded: Vec<f64> = (0..30).map(|i| 10f64.powi(i / 2 - 6)).collect();
    let graded_off: Vec<f64> = (0..29).map(|i| 0.3 * 10f64.powi(i / 2 - 6)).collect();
    check_tridiagonal(&graded, &graded_off);
    check_tridiagonal(&[2.0; 500], &[-1.0; 499]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn tridiagonal_solver_matches_the_dense_one(
        diag in prop::collection::vec(-1e3f64..1e3, 1..40),
        seed in prop::collection::vec(-1e3f64..1e3, 40),
    ) {
        let off = &seed[..diag.len() - 1];
        check_tridiagonal(&diag, off);
    }

    #[test]
    fn chains_of_any_masses_and_springs_are_mass_orthonormal(
        masses in prop::collection::vec(1e-3f64..1e3, 1..30),
        springs in prop::collection::vec(1e-2f64..1e6, 31),
        fixed_fixed in any::<bool>(),
    ) {
        let n = masses.len();
        let springs = &springs[..n + usize::from(fixed_fixed)];
        let modes = chain_modes(&masses, springs).unwrap();
        let k = stiffness_matrix(n, springs);
        let k_norm = k.amax();
        for a in 0..n {
            let w2 = modes.omegas[a].powi(2);
            for b in 0..n {
                let mo: f64 = (0..n).map(|i| modes.shapes[a][i] * masses[i] * modes.shapes[b][i]).sum();
                let want = if a == b { 1.0 } else { 0.0 };
                prop_assert!((mo - want).abs() < 1e-9, "φ{}ᵀMφ{} = {}", a, b, mo);
            }
            // K φ = ω² M φ, to rounding of ‖K‖ times the mode's size.
            let size = modes.shapes[a].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..n {
                let kphi: f64 = (0..n).map(|j| k[(i, j)] * modes.shapes[a][j]).sum();
                let err = (kphi - w2 * masses[i] * modes.shapes[a][i]).abs();
                prop_assert!(err < 1e-9 * k_norm * size, "row {}: {}", i, err);
            }
        }
    }
}

#[test]
fn chain_input_errors_name_the_list() {
    let e = chain_modes(&[1.0, 1.0], &[1.0]).unwrap_err();
    assert!(matches!(
        e,
        ModesError::SpringCount {
            masses: 2,
            springs: 1
        }
    ));
    assert_eq!(impacts_core::physics::Fault::input(&e), Some("springs"));
    assert!(chain_modes(&[1.0, 1.0], &[1.0, 1.0, 1.0, 1.0]).is_err());
    let calc = find("modes").unwrap();
    let states: Vec<FieldState> = calc
        .inputs
        .iter()
        .map(|i| {
            impacts_core::form::from_preset_value(i, if i.id == "masses" { "1, 2" } else { "5" })
        })
        .collect();
    match evaluate(calc, &states) {
        Outcome::Failed(err) => assert_eq!(err.input, Some("springs")),
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_node_of_a_mode_shows_as_zero_not_rounding_noise() {
    // Three equal masses between two walls (the defaults): the middle mass
    // stands still in the second mode.
    let values = results("modes", &[]);
    let table = values
        .iter()
        .find_map(|(id, v)| match v {
            OutValue::Table(rows) if *id == "shapes" => Some(rows.clone()),
            _ => None,
        })
        .expect("shapes table");
    let value = |cell: &MessageArg| match cell {
        MessageArg::Measure { value, .. } => *value,
        other => panic!("{other:?}"),
    };
    assert_eq!(table[0][2], MessageArg::Text("φ₂".into()));
    assert_eq!(value(&table[2][2]), 0.0, "{table:?}");
    assert_ne!(value(&table[1][2]), 0.0);
}

/// The one-mass chain is the oscillator of Sec. 7.1: ω = √(k/m).
#[test]
fn a_chain_of_one_mass_is_the_single_oscillator() {
    let free = results("modes", &[("masses", "1"), ("springs", "5")]);
    let Some((_, OutValue::List(omegas))) = free.iter().find(|(k, _)| *k == "omegas") else {
        panic!("{free:?}")
    };
    assert!(rel(omegas[0], 5f64.sqrt()) < 1e-12, "{omegas:?}");
    let fixed = results("modes", &[("masses", "2"), ("springs", "5, 5")]);
    let Some((_, OutValue::List(omegas))) = fixed.iter().find(|(k, _)| *k == "omegas") else {
        panic!("{fixed:?}")
    };
    assert!(rel(omegas[0], 5f64.sqrt()) < 1e-12, "{omegas:?}");
}

/// The preset of δ = 1 is critical as typed, an over-damped motion has no
/// envelope to halve, and near δ = 1 the plot spans the decay, not the
/// ever longer period.
#[test]
fn near_critical_damping_reads_and_plots_sensibly() {
    let critical = results("damped-vibration", &[("b", "2801.428207")]);
    assert!(critical.contains(&("regime", OutValue::Word("critical"))));
    assert!(!has(&critical, "t_half"));
    let over = results("damped-vibration", &[("b", "8000")]);
    assert!(!has(&over, "t_half"));
    let near = {
        let calc = find("damped-vibration").unwrap();
        let states: Vec<FieldState> = calc
            .inputs
            .iter()
            .map(|input| match input.id {
                "b" => impacts_core::form::from_preset_value(input, "2801.428"),
                _ => FieldState::default_for(input),
            })
            .collect();
        match evaluate(calc, &states) {
            Outcome::Computed(c) => c,
            other => panic!("{other:?}"),
        }
    };
    let x = &near.plots[0].series[0].points;
    let n = 2801.428 / (2.0 * 100.0);
    assert!(x.last().unwrap().0 <= 8.0 / n * (1.0 + 1e-12));
    assert_eq!(near.plots[0].series.len(), 1, "no envelope far above x(t)");
}

/// In phase (0°) and in antiphase (180°) a cycle does no net work (7.60).
#[test]
fn hysteresis_loop_closes_without_lag() {
    for phi in ["0 deg", "180 deg"] {
        let r = results("hysteresis", &[("phi", phi)]);
        assert_eq!(num(&r, "W"), 0.0, "φ = {phi}");
    }
}

// ---------------------------------------------------------------------------
// Absorber phases, forced vibration from any start
// ---------------------------------------------------------------------------

/// The lags of both bodies: without damping the signs of (7.66)–(7.67) in
/// each band of frequency; with damping the same as the network calculator's
/// for the same two masses, and the absorber lags by more than π above the
/// second resonance.
#[test]
fn absorber_phases_follow_the_signs_and_agree_with_the_network() {
    use impacts_core::physics::vibration::Absorber;
    let a = Absorber::new(1000.0, 1e6, 100.0, 1e5, 0.0, 300.0).unwrap();
    let (w1, w2) = a.natural();
    let tuned = a.tuned();
    for (w, expected) in [
        (0.5 * w1, (0.0, 0.0)),
        (0.5 * (w1 + tuned), (PI, PI)),
        (0.5 * (tuned + w2), (0.0, PI)),
        (1.5 * w2, (PI, 0.0)),
    ] {
        let v = results("absorber", &[("Omega", &format!("{w}"))]);
        assert_eq!((num(&v, "ph1"), num(&v, "ph2")), expected, "Ω = {w}");
        // The lag says what the sign of the undamped amplitude says.
        assert_eq!(num(&v, "A1") < 0.0, expected.0 == PI);
    }
    let b2 = "1061";
    for w in ["20", "28.75", "35", "120"] {
        let v = results(
            "absorber",
            &[("k2", "82.64 kN/m"), ("b2", b2), ("Omega", w)],
        );
        let n = results(
            "network",
            &[
                ("masses", "1000, 100"),
                ("springs", "0-1:1000 kN/m, 1-2:82.64 kN/m"),
                ("dampers", "1-2:1061"),
                ("Omega", w),
            ],
        );
        let Some((_, OutValue::List(phase))) = n.iter().find(|(k, _)| *k == "phase") else {
            panic!("network phase")
        };
        assert!(
            (num(&v, "ph1") - phase[0]).abs() < 1e-9 && (num(&v, "ph2") - phase[1]).abs() < 1e-9,
            "Ω = {w}"
        );
        assert!((0.0..2.0 * PI).contains(&num(&v, "ph2")));
    }
    let high = results(
        "absorber",
        &[("k2", "82.64 kN/m"), ("b2", b2), ("Omega", "120")],
    );
    assert!(num(&high, "ph2") > PI, "{}", num(&high, "ph2"));
    assert!((num(&high, "ph1") - PI).abs() < 0.2);
}

/// (7.15), (7.21): from x(0) = x₀, ẋ(0) = v₀ the motion is the steady state
/// plus the free motion that makes up the difference; it matches an
/// integration from that start, in every regime, and x₀ = v₀ = 0 is the
/// motion from rest of the links made before.
#[test]
fn forced_motion_from_any_start_matches_the_integration() {
    for (b, w, x0, v0) in [
        (632.5, 30.0, 0.01, 0.0),
        (632.5, 94.87, -0.005, 0.4),
        (6324.6, 10.0, 0.002, -0.1),
        (20000.0, 50.0, 0.0, 1.0),
        (0.0, 20.0, 0.003, 0.2),
        (0.0, 31.6227766, 0.001, 0.0),
    ] {
        let osc = Oscillator::new(100.0, 1e5, b).unwrap();
        let f = Forced::new(osc, 1000.0, w).unwrap();
        let motion = f.from_start(x0, v0);
        assert!((motion.x(0.0) - x0).abs() < 1e-15);
        let options = Options {
            rtol: 1e-11,
            atol: 1e-14,
            max_steps: 2_000_000,
            ..Options::default()
        };
        let sol = solve(
            |t, y| {
                [
                    y[1],
                    (1000.0 * (w * t).sin() - b * y[1] - 1e5 * y[0]) / 100.0,
                ]
            },
            0.0,
            [x0, v0],
            2.0,
            &options,
        )
        .unwrap();
        for k in 1..=40 {
            let t = 0.05 * k as f64;
            let y = sol.sample(t).unwrap()[0];
            assert!(
                (motion.x(t) - y).abs() < 1e-8,
                "b = {b}, Ω = {w}, t = {t}: {} vs {y}",
                motion.x(t)
            );
        }
    }
    // From rest, as before.
    let f = Forced::new(Oscillator::new(100.0, 1e5, 632.5).unwrap(), 1000.0, 30.0).unwrap();
    assert_eq!(f.from_start(0.0, 0.0), f.from_rest());
}

#[test]
fn forced_calculator_starts_its_time_response_at_x0_v0() {
    let v = results("forced-vibration", &[("x0", "8 mm"), ("v0", "0.3")]);
    let (r, phi) = (num(&v, "r"), num(&v, "phi"));
    // x_h(0) = C sin φ₀ = x₀ + r sin φ (7.21).
    let (c, phi0) = (num(&v, "C"), num(&v, "phi0"));
    assert!((c * phi0.sin() - (0.008 + r * phi.sin())).abs() < 1e-12);
    let calc = find("forced-vibration").unwrap();
    let states: Vec<FieldState> = calc
        .inputs
        .iter()
        .map(|input| match input.id {
            "x0" => impacts_core::form::from_preset_value(input, "8 mm"),
            "v0" => impacts_core::form::from_preset_value(input, "0.3"),
            _ => FieldState::default_for(input),
        })
        .collect();
    let Outcome::Computed(c) = evaluate(calc, &states) else {
        panic!()
    };
    let response = c.plots.iter().find(|p| p.id == "response").unwrap();
    let x = &response.series[0].points;
    assert!((x[0].1 - 0.008).abs() < 1e-15);
    let slope = (x[1].1 - x[0].1) / (x[1].0 - x[0].0);
    assert!((slope - 0.3).abs() < 0.01, "ẋ(0) ≈ {slope}");
    // No start given: the motion from rest, as the links before x₀, v₀ had it.
    let rest = results("forced-vibration", &[]);
    assert!(has(&rest, "C"));
}
