//! Chapter 3 of the book: wave speeds, the bar struck by a mass (the exact
//! piecewise solution against an independent method-of-characteristics
//! solver written here, energy and momentum bookkeeping, the staircase, the
//! limits) and the hydraulic shock. Book values: rows 37–46 of
//! shared/book/book-examples.md and errata A4.

use approx::assert_relative_eq;
use impacts_core::physics::waves::{
    bar_impact, bar_wave_speed, c1_over_c, hydraulic_shock, wave_speeds, BarImpact, FarEnd,
    WaveError,
};
use impacts_core::physics::Fault;

mod common;
use common::{assert_rounds, computed, num, preset, run};

const E_STEEL: f64 = 210e9;
const RHO_STEEL: f64 = 7850.0;
const S_A4: f64 = 1e-4;
const L_A4: f64 = 1.0;

fn bar_mass() -> f64 {
    RHO_STEEL * S_A4 * L_A4
}

/// The steel bar of errata A4 (S = 1 cm², L = 1 m) struck at 1 m/s.
fn steel(mass: Option<f64>, end: FarEnd, round_trips: f64) -> BarImpact {
    let t_round = 2.0 * L_A4 / bar_wave_speed(E_STEEL, RHO_STEEL).unwrap();
    bar_impact(
        E_STEEL,
        RHO_STEEL,
        S_A4,
        L_A4,
        mass,
        1.0,
        end,
        round_trips * t_round,
    )
    .unwrap()
}

// ------------------------------------------------ book values (rows 37–46)

#[test]
fn row_37_38_wave_speed_of_steel_and_concrete() {
    assert_rounds(bar_wave_speed(210e9, 7850.0).unwrap(), "5172");
    assert_rounds(bar_wave_speed(44e9, 1950.0).unwrap(), "4750");
}

#[test]
fn row_39_40_transit_times_of_a_1m_steel_bar() {
    let w = wave_speeds(210e9, 7850.0, 0.3, None, 2.1e9, 1.0, 1.0).unwrap();
    assert_rounds(w.transit_time, "0.000193");
    assert_rounds(w.round_trip_time, "0.000387");
    assert_relative_eq!(
        w.round_trip_time,
        2.0 * w.transit_time,
        max_relative = 1e-15
    );
}

#[test]
fn rows_41_43_c1_over_c() {
    assert_rounds(c1_over_c(0.2).unwrap(), "1.054");
    assert_rounds(c1_over_c(0.3).unwrap(), "1.160");
    assert_rounds(c1_over_c(0.45).unwrap(), "1.948");
    assert_relative_eq!(c1_over_c(0.0).unwrap(), 1.0);
    assert!(
        c1_over_c(0.4999).unwrap() > 30.0,
        "grows without bound at μ → 0.5"
    );
    assert_eq!(c1_over_c(0.5).unwrap_err().input(), "mu");
    // Auxetic materials (μ < 0) are isotropic solids too, down to μ > −1.
    assert_relative_eq!(
        c1_over_c(-0.1).unwrap(),
        (1.1f64 / (0.9 * 1.2)).sqrt(),
        max_relative = 1e-15
    );
    assert!(c1_over_c(-1.0).is_err());
}

#[test]
fn row_44_plastic_wave_ten_times_slower() {
    let w = wave_speeds(210e9, 7850.0, 0.3, None, 2.1e9, 1.0, 1.0).unwrap();
    assert_relative_eq!(w.c_pl / w.c, 0.1, max_relative = 1e-12);
}

#[test]
fn shear_wave_and_stress_of_the_first_instant() {
    let w = wave_speeds(210e9, 7850.0, 0.3, None, 0.0, 2.0, 1.0).unwrap();
    assert_relative_eq!(w.g, 210e9 / 2.6, max_relative = 1e-15);
    assert_relative_eq!(w.c2, (210e9f64 / 2.6 / 7850.0).sqrt(), max_relative = 1e-15);
    // (3.4): E v0/c = v0 √(Eρ).
    assert_relative_eq!(w.sigma0, 210e9 * 2.0 / w.c, max_relative = 1e-14);
    let given = wave_speeds(210e9, 7850.0, 0.3, Some(80e9), 0.0, 2.0, 1.0).unwrap();
    assert_relative_eq!(given.c2, (80e9f64 / 7850.0).sqrt(), max_relative = 1e-15);
    assert_eq!(
        wave_speeds(210e9, 7850.0, 0.3, Some(-1.0), 0.0, 2.0, 1.0)
            .unwrap_err()
            .input(),
        Some("G")
    );
}

#[test]
fn rows_45_46_staircase_of_a_massive_striker() {
    let bar = steel(None, FarEnd::Fixed, 40.0);
    let t = bar.t_round;
    for n in 0..40 {
        let expected = (2 * n + 1) as f64 * bar.sigma0;
        assert_relative_eq!(
            bar.struck_end_stress((n as f64 + 0.5) * t),
            expected,
            max_relative = 1e-12
        );
        // Right-hand limit at the arrival.
        assert_relative_eq!(
            bar.struck_end_stress(n as f64 * t),
            expected,
            max_relative = 1e-12
        );
        assert_relative_eq!(bar.striker_velocity((n as f64 + 0.3) * t), 1.0);
    }
    // Row 45: 3σ0 on (2L/c, 4L/c); row 46: steps of 2σ0.
    assert_relative_eq!(
        bar.struck_end_stress(1.5 * t) / bar.sigma0,
        3.0,
        max_relative = 1e-12
    );
    // The fixed end carries 2(n+1)σ0 while the n-th front is reflected.
    assert_relative_eq!(
        bar.stress(L_A4, 0.75 * t),
        2.0 * bar.sigma0,
        max_relative = 1e-12
    );
    // Unbounded: no largest stress, no end of contact.
    assert!(bar.peak.is_none() && bar.t_contact.is_none() && bar.v_mass_end.is_none());
    assert_eq!(bar.alpha, 0.0);
    assert_eq!(bar.mass_ratio, 0.0);
}

// ----------------------------------------------------- errata A4 and D7

#[test]
fn a4_corrected_exponent_and_the_decay_before_the_first_reflection() {
    let bar = steel(Some(5.0 * bar_mass()), FarEnd::Fixed, 8.0);
    assert_relative_eq!(bar.alpha, 1034.44, max_relative = 5e-6);
    assert_relative_eq!(bar.mass_ratio, 0.2, max_relative = 1e-14);
    // The printed exponent √(Eρ/m1), m1 = M/S.
    let printed = (E_STEEL * RHO_STEEL / (5.0 * bar_mass() / S_A4)).sqrt();
    assert_relative_eq!(printed, 204_939.0, max_relative = 5e-6);
    for k in 0..100 {
        let t = bar.t_round * f64::from(k) / 100.0;
        assert_relative_eq!(
            bar.struck_end_stress(t),
            bar.sigma0 * (-bar.alpha * t).exp(),
            max_relative = 1e-12
        );
        assert_relative_eq!(
            bar.striker_velocity(t),
            (-bar.alpha * t).exp(),
            max_relative = 1e-12
        );
    }
    // The first reflection adds 2σ0 at the struck end (D7: right-hand limit).
    let before = bar.sigma0 * (-bar.alpha * bar.t_round).exp();
    assert_relative_eq!(
        bar.struck_end_stress(bar.t_round),
        before + 2.0 * bar.sigma0,
        max_relative = 1e-12
    );
    let (peak, t_max) = bar.peak.unwrap();
    let n = t_max / bar.t_round;
    assert!(
        (n - n.round()).abs() < 1e-9 && n >= 1.0,
        "peak just after a reflection, t_max = {n} T"
    );
    assert!(peak > 2.0 * bar.sigma0);
    // This contact (≈ 3.5 T quasistatically) is too short for the quasistatic solution.
    assert_eq!(bar.quasistatic_acceptable(), Some(false));
}

#[test]
fn a4_heavy_strikers_tend_to_the_classical_limit() {
    let limit = |ratio: f64| 1.0 + ratio.sqrt();
    let at_50 = steel(Some(50.0 * bar_mass()), FarEnd::Fixed, 4.0);
    let (peak50, _) = at_50.peak.unwrap();
    // Errata A4: 8.03 σ0 against the limit 8.07 σ0.
    assert!(
        (peak50 / at_50.sigma0 - 8.03).abs() < 0.01,
        "{}",
        peak50 / at_50.sigma0
    );
    let mut previous = f64::INFINITY;
    for ratio in [50.0, 500.0, 5000.0, 50_000.0] {
        let bar = steel(Some(ratio * bar_mass()), FarEnd::Fixed, 4.0);
        let (peak, _) = bar.peak.unwrap();
        let gap = (peak / bar.sigma0 / limit(ratio) - 1.0).abs();
        assert!(
            gap < previous,
            "closer to the limit as M grows: {ratio} {gap}"
        );
        assert!(gap < 0.01);
        previous = gap;
        // and the quasistatic estimate is the same to leading order
        assert!((bar.sigma_quasistatic.unwrap() / peak - 1.0).abs() < 1.5 / ratio.sqrt());
        assert_eq!(bar.quasistatic_acceptable(), Some(true));
    }
}

// ------------------------------ independent solver: method of characteristics

/// The bar as N cells with dt = dx/c, carrying the right- and left-running
/// parts f = (σ + ρcv)/2 and g = (σ − ρcv)/2 one cell per step, the striker
/// integrated by the trapezoidal rule. Returns (t, σ(0,t), V(t)) per step and
/// the contact time.
struct Characteristics {
    t: Vec<f64>,
    sigma: Vec<f64>,
    velocity: Vec<f64>,
    t_contact: Option<f64>,
}

fn characteristics(bar: &BarImpact, cells: usize, until: f64) -> Characteristics {
    let c = bar.c;
    let z = bar.impedance;
    let dt = bar.length / cells as f64 / c;
    let r = match bar.end {
        FarEnd::Fixed => 1.0,
        FarEnd::Free => -1.0,
    };
    let s_over_m = bar.mass.map_or(0.0, |m| bar.area / m);
    let alpha = s_over_m * z;
    let mut f = vec![0.0; cells + 1];
    let mut g = vec![0.0; cells + 1];
    let mut v = bar.v0;
    f[0] = z * v;
    let mut contact = true;
    let mut out = Characteristics {
        t: vec![0.0],
        sigma: vec![f[0]],
        velocity: vec![v],
        t_contact: None,
    };
    let steps = (until / dt).ceil() as usize;
    for k in 1..=steps {
        let g_old = g[0];
        f.rotate_right(1);
        g.rotate_left(1);
        g[cells] = r * f[cells];
        if contact {
            let v_new = (v * (1.0 - 0.5 * alpha * dt) - dt * s_over_m * (g_old + g[0]))
                / (1.0 + 0.5 * alpha * dt);
            let sigma = z * v_new + 2.0 * g[0];
            if sigma < 0.0 {
                contact = false;
                out.t_contact = Some(k as f64 * dt);
            } else {
                v = v_new;
                f[0] = z * v + g[0];
            }
        }
        if !contact {
            f[0] = -g[0];
        }
        out.t.push(k as f64 * dt);
        out.sigma.push(f[0] + g[0]);
        out.velocity.push(v);
    }
    out
}

fn compare_with_characteristics(bar: &BarImpact, until: f64) {
    let cells = 4000;
    let numeric = characteristics(bar, cells, until);
    let dt = numeric.t[1];
    let mut checked = 0;
    for (i, &t) in numeric.t.iter().enumerate() {
        // Skip the steps next to a jump (arrivals and the separation).
        let phase = (t / bar.t_round).fract();
        let near_jump = phase < 3.0 * dt / bar.t_round || phase > 1.0 - 3.0 * dt / bar.t_round;
        let near_end = bar.t_contact.is_some_and(|t_c| (t - t_c).abs() < 3.0 * dt);
        if near_jump || near_end {
            continue;
        }
        let exact = bar.struck_end_stress(t);
        // The grid resolves time to a step: allow the change of σ over ±dt.
        let slope = (bar.struck_end_stress(t + dt) - bar.struck_end_stress(t - dt)).abs();
        assert!(
            (exact - numeric.sigma[i]).abs() < 2e-3 * bar.sigma0 + slope,
            "σ(0, {t}) exact {exact} vs characteristics {}",
            numeric.sigma[i]
        );
        let v_slope = (bar.striker_velocity(t + dt) - bar.striker_velocity(t - dt)).abs();
        assert!(
            (bar.striker_velocity(t) - numeric.velocity[i]).abs() < 2e-3 * bar.v0 + v_slope,
            "V({t}) exact {} vs characteristics {}",
            bar.striker_velocity(t),
            numeric.velocity[i]
        );
        checked += 1;
    }
    assert!(checked > 1000);
    match (bar.t_contact, numeric.t_contact) {
        (Some(a), Some(b)) if a <= until => {
            assert!((a - b).abs() < 3.0 * dt, "t_contact {a} vs {b}")
        }
        (Some(a), None) => assert!(a > until - dt),
        (None, None) => {}
        (a, b) => panic!("contact end exact {a:?} vs characteristics {b:?}"),
    }
}

#[test]
fn exact_solution_matches_the_characteristics_solver() {
    for ratio in [0.05, 0.2, 1.0, 5.0] {
        for end in [FarEnd::Fixed, FarEnd::Free] {
            let bar = steel(Some(ratio * bar_mass()), end, 10.0);
            compare_with_characteristics(&bar, 10.0 * bar.t_round);
        }
    }
    let massive = steel(None, FarEnd::Fixed, 6.0);
    compare_with_characteristics(&massive, 6.0 * massive.t_round);
}

#[test]
fn contact_end_matches_the_characteristics_solver_for_the_a4_bar() {
    let bar = steel(Some(5.0 * bar_mass()), FarEnd::Fixed, 8.0);
    let numeric = characteristics(&bar, 6000, 8.0 * bar.t_round);
    let peak = numeric.sigma.iter().copied().fold(0.0, f64::max);
    let (exact_peak, _) = bar.peak.unwrap();
    // Errata A4: agreement to 3e-4 in the peak and 1.4e-5 in the duration.
    assert!(
        (peak / exact_peak - 1.0).abs() < 3e-4,
        "{peak} vs {exact_peak}"
    );
    let t_c = bar.t_contact.unwrap();
    assert!((numeric.t_contact.unwrap() / t_c - 1.0).abs() < 1e-4);
}

// ------------------------------------------------ conservation laws

fn bar_energy_and_momentum(bar: &BarImpact, t: f64) -> (f64, f64) {
    let n = 20_000;
    let dx = bar.length / n as f64;
    let (mut energy, mut momentum) = (0.0, 0.0);
    for i in 0..n {
        let x = (i as f64 + 0.5) * dx;
        let sigma = bar.stress(x, t);
        let v = bar.velocity(x, t);
        energy += bar.area
            * (sigma * sigma / (2.0 * bar.modulus) + 0.5 * bar.impedance / bar.c * v * v)
            * dx;
        momentum += bar.impedance / bar.c * bar.area * v * dx;
    }
    (energy, momentum)
}

#[test]
fn energy_of_striker_and_bar_is_conserved() {
    for (ratio, end) in [
        (0.2, FarEnd::Fixed),
        (1.0, FarEnd::Fixed),
        (0.05, FarEnd::Free),
        (3.0, FarEnd::Free),
    ] {
        let mass = ratio * bar_mass();
        let bar = steel(Some(mass), end, 8.0);
        let initial = 0.5 * mass * bar.v0 * bar.v0;
        for k in 1..40 {
            let t = bar.t_round * (0.137 + 0.2 * f64::from(k));
            let (bar_energy, _) = bar_energy_and_momentum(&bar, t);
            let v = bar.striker_velocity(t);
            let total = 0.5 * mass * v * v + bar_energy;
            assert!(
                (total / initial - 1.0).abs() < 2e-3,
                "ratio {ratio} {end:?} t = {t}: {total} vs {initial}"
            );
        }
    }
}

#[test]
fn momentum_is_conserved_with_a_free_far_end() {
    let mass = 0.5 * bar_mass();
    let bar = steel(Some(mass), FarEnd::Free, 6.0);
    for k in 1..30 {
        let t = bar.t_round * (0.11 + 0.2 * f64::from(k));
        let (_, momentum) = bar_energy_and_momentum(&bar, t);
        let total = mass * bar.striker_velocity(t) + momentum;
        assert!(
            (total / (mass * bar.v0) - 1.0).abs() < 2e-3,
            "t = {t}: {total}"
        );
    }
}

#[test]
fn fixed_end_momentum_balance_includes_the_wall_impulse() {
    let mass = 2.0 * bar_mass();
    let bar = steel(Some(mass), FarEnd::Fixed, 6.0);
    let t_end = 5.3 * bar.t_round;
    // Impulse of the wall ∫ S σ(L,t) dt by the midpoint rule.
    let n = 50_000;
    let dt = t_end / n as f64;
    let wall: f64 = (0..n)
        .map(|i| bar.area * bar.stress(bar.length, (i as f64 + 0.5) * dt) * dt)
        .sum();
    let (_, momentum) = bar_energy_and_momentum(&bar, t_end);
    let total = mass * bar.striker_velocity(t_end) + momentum;
    assert!(((total + wall) / (mass * bar.v0) - 1.0).abs() < 2e-3);
}

// ----------------------------------------------------------- free far end

#[test]
fn free_end_reflects_tension_and_contact_ends_at_2l_over_c() {
    let bar = steel(Some(bar_mass()), FarEnd::Free, 6.0);
    assert_relative_eq!(bar.t_contact.unwrap(), bar.t_round, max_relative = 1e-12);
    assert_relative_eq!(
        bar.v_mass_end.unwrap(),
        (-bar.alpha * bar.t_round).exp(),
        max_relative = 1e-12
    );
    assert_eq!(bar.peak.unwrap(), (bar.sigma0, 0.0));
    // The reflected head is tension; the largest tension anywhere, by a grid search.
    let mut least = f64::INFINITY;
    for i in 0..=400 {
        for k in 0..=1200 {
            let x = bar.length * f64::from(i) / 400.0;
            let t = 6.0 * bar.t_round * f64::from(k) / 1200.0;
            least = least.min(bar.stress(x, t));
        }
    }
    let tension = bar.tension_max().unwrap();
    assert!(least < 0.0);
    assert!(
        (-least / tension - 1.0).abs() < 1e-2,
        "{least} vs {tension}"
    );
    assert!(-least <= tension * (1.0 + 1e-12));
    assert_relative_eq!(
        tension,
        bar.sigma0 * (1.0 - (-2.0f64).exp()),
        max_relative = 1e-12
    );
}

#[test]
fn spalling_when_the_tension_exceeds_the_strength() {
    let bar = steel(Some(bar_mass()), FarEnd::Free, 4.0);
    let tension = bar.tension_max().unwrap();
    assert!(bar.spall(1.01 * tension).unwrap().is_none());
    let r_t = 0.3 * tension;
    let (d, t) = bar.spall(r_t).unwrap().unwrap();
    assert!(d > 0.0 && d < bar.length);
    // Just after the tensile front passes L − d the net stress is −R_t.
    let behind_front = bar.stress(bar.length - d, t + 1e-12);
    assert_relative_eq!(behind_front, -r_t, max_relative = 1e-6);
    // Nearer the free end the tension is lower than R_t.
    assert!(bar.stress(bar.length - 0.5 * d, (bar.length + 0.5 * d) / bar.c + 1e-12) > -r_t);
    assert!(bar.spall(-1.0).is_err());
    // A massive striker sends a rectangular pulse: no tension at all.
    let massive = steel(None, FarEnd::Free, 4.0);
    assert_eq!(massive.tension_max(), Some(0.0));
    assert_relative_eq!(
        massive.t_contact.unwrap(),
        massive.t_round,
        max_relative = 1e-12
    );
    assert_eq!(massive.v_mass_end, Some(1.0));
    assert!(steel(Some(bar_mass()), FarEnd::Fixed, 4.0)
        .tension_max()
        .is_none());
}

// ------------------------------------------------------ robustness

#[test]
fn no_nan_for_extreme_mass_ratios_and_long_windows() {
    let mut ratio = 1e-6;
    while ratio <= 1e6 * 1.0001 {
        for end in [FarEnd::Fixed, FarEnd::Free] {
            let bar = steel(Some(bar_mass() / ratio), end, 40.0);
            for k in 0..=2000 {
                let t = 40.0 * bar.t_round * f64::from(k) / 2000.0;
                assert!(bar.struck_end_stress(t).is_finite(), "ratio {ratio} t {t}");
                assert!(bar.striker_velocity(t).is_finite());
                assert!(bar.stress(0.37 * bar.length, t).is_finite());
                assert!(bar.struck_end_stress(t) >= 0.0);
            }
            if let Some((peak, t)) = bar.peak {
                assert!(peak.is_finite() && t.is_finite() && peak >= bar.sigma0);
            }
            if ratio >= 1e-3 || end == FarEnd::Free {
                assert!(
                    bar.t_contact.is_some(),
                    "contact ends: ratio {ratio}, {end:?}"
                );
            }
            assert!(bar.stress_bound().is_finite());
        }
        ratio *= 10.0;
    }
}

#[test]
fn light_striker_bounces_back() {
    let bar = steel(Some(1e-3 * bar_mass()), FarEnd::Fixed, 4.0);
    let t_c = bar.t_contact.unwrap();
    assert!(t_c > bar.t_round && t_c < 1.01 * bar.t_round);
    assert!(bar.v_mass_end.unwrap() < 0.0, "rebound");
    // Momentarily rigid: the returning head doubles.
    let (peak, t_max) = bar.peak.unwrap();
    assert_relative_eq!(t_max, bar.t_round, max_relative = 1e-12);
    assert_relative_eq!(peak, 2.0 * bar.sigma0, max_relative = 1e-6);
}

#[test]
fn invalid_parameters_are_reported_on_their_input() {
    let input = |e: WaveError| e.input();
    assert_eq!(
        input(bar_impact(-1.0, 7850.0, 1e-4, 1.0, None, 1.0, FarEnd::Fixed, 1e-3).unwrap_err()),
        Some("E")
    );
    assert_eq!(
        input(bar_impact(210e9, 7850.0, 0.0, 1.0, None, 1.0, FarEnd::Fixed, 1e-3).unwrap_err()),
        Some("S")
    );
    assert_eq!(
        input(
            bar_impact(
                210e9,
                7850.0,
                1e-4,
                1.0,
                Some(0.0),
                1.0,
                FarEnd::Fixed,
                1e-3
            )
            .unwrap_err()
        ),
        Some("M")
    );
    assert_eq!(
        input(
            bar_impact(
                210e9,
                7850.0,
                1e-4,
                1.0,
                None,
                f64::NAN,
                FarEnd::Fixed,
                1e-3
            )
            .unwrap_err()
        ),
        Some("v0")
    );
    assert_eq!(
        input(bar_impact(210e9, 7850.0, 1e-4, 1.0, None, 1.0, FarEnd::Fixed, 1.0).unwrap_err()),
        Some("window")
    );
}

// ------------------------------------------------------ hydraulic shock

#[test]
fn hydraulic_shock_sudden_closure() {
    let h = hydraulic_shock(2.1e9, 1000.0, 2.0, 500.0, 0.0).unwrap();
    assert_relative_eq!(h.c_h, (2.1e6f64).sqrt(), max_relative = 1e-15);
    assert_relative_eq!(h.p_h, 2.0 * (2.1e12f64).sqrt(), max_relative = 1e-15);
    assert_relative_eq!(h.p_h, 1000.0 * h.c_h * 2.0, max_relative = 1e-14);
    assert!(h.sudden);
    assert_eq!(h.p_max, h.p_h);
    let t = h.t_reflect;
    // +p_h and −p_h in turns, each for 2L/c.
    for k in 0..6 {
        let expected = if k % 2 == 0 { h.p_h } else { -h.p_h };
        assert_relative_eq!(
            h.valve_pressure((k as f64 + 0.5) * t),
            expected,
            max_relative = 1e-12
        );
    }
}

#[test]
fn hydraulic_shock_gradual_closure_follows_the_2l_over_c_rule() {
    let h = hydraulic_shock(2.1e9, 1000.0, 2.0, 500.0, 3.0).unwrap();
    assert!(!h.sudden);
    assert_relative_eq!(h.p_max, h.p_h * h.t_reflect / 3.0, max_relative = 1e-14);
    let peak = (0..=20_000)
        .map(|i| h.valve_pressure(8.0 * f64::from(i) / 20_000.0))
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((peak / h.p_max - 1.0).abs() < 1e-3, "{peak} vs {}", h.p_max);
    // Until the first reflection, Joukowsky applied to the velocity lost so far.
    let t = 0.5 * h.t_reflect;
    assert_relative_eq!(
        h.valve_pressure(t),
        1000.0 * h.c_h * 2.0 * t / 3.0,
        max_relative = 1e-12
    );
    // A closure just within 2L/c is still sudden and reaches p_h.
    let just = hydraulic_shock(2.1e9, 1000.0, 2.0, 500.0, 0.99 * h.t_reflect).unwrap();
    assert!(just.sudden);
    assert_relative_eq!(
        just.valve_pressure(0.995 * h.t_reflect),
        just.p_h,
        max_relative = 1e-12
    );
    assert_eq!(
        hydraulic_shock(2.1e9, 1000.0, 2.0, 500.0, -1.0)
            .unwrap_err()
            .input(),
        Some("t_close")
    );
}

/// A probe time past the plotted round trips reads waves followed as far as
/// the probe (not a stress of zero), with a note; past all that can be
/// followed it is refused.
#[test]
fn probe_beyond_the_window_follows_the_waves_that_far() {
    // The heavy striker of the presets is still in contact at 3 ms (until 4.19 ms).
    let heavy = [("M", "39.25"), ("t", "3 ms")];
    let beyond = computed("bar-impact", &[heavy[0], heavy[1], ("window", "1")]);
    let within = computed("bar-impact", &[heavy[0], heavy[1], ("window", "14")]);
    for id in ["sigma_at", "v_mass_at"] {
        let (a, b) = (num(&beyond, id), num(&within, id));
        assert!((a - b).abs() <= 1e-9 * b.abs(), "{id}: {a} vs {b}");
    }
    assert!((num(&within, "sigma_at") / 1e6 - 210.78).abs() < 0.01);
    assert!(beyond
        .notes
        .iter()
        .any(|n| n.key == "bar-impact.note.probe_beyond_window"));
    assert!(!within
        .notes
        .iter()
        .any(|n| n.key == "bar-impact.note.probe_beyond_window"));
    let too_late = run("bar-impact", &[heavy[0], ("t", "200 ms")]);
    assert!(too_late.error_for("t").is_some(), "{too_late:?}");
}

/// A sudden stop gives a square wave at the valve: at each k·T the pressure
/// jumps, with no ramp between corners (T/T·3 rounds below 3 in floating point).
#[test]
fn sudden_valve_pressure_is_a_square_wave() {
    let c = preset("hydraulic-shock", "water-sudden");
    let course = &c.plots[0].series[0].points;
    for pair in course.windows(2) {
        let ((t0, p0), (t1, p1)) = (pair[0], pair[1]);
        if t1 > t0 {
            assert!((p1 - p0).abs() < 1e-6 * p0.abs().max(1.0), "ramp {pair:?}");
        }
    }
}

/// The wall of a fixed far end sees each wave doubled: for M = ρSL the
/// largest stress there is Timoshenko's 2σ₀(1 + e^(−2ρSL/M)) = 2.2707σ₀,
/// above the struck end's 2.135σ₀.
#[test]
fn largest_stress_of_a_fixed_bar_is_at_the_wall() {
    let c = computed("bar-impact", &[("M", "0.785"), ("window", "6")]);
    let s0 = num(&c, "sigma0");
    let expected = 2.0 * (1.0 + (-2.0f64).exp());
    let wall = num(&c, "sigma_max_wall") / s0;
    assert!((wall - expected).abs() < 1e-6, "{wall} vs {expected}");
    assert!(num(&c, "sigma_max") / s0 < wall);
    let free = computed("bar-impact", &[("end", "free")]);
    assert!(free.value("sigma_max_wall").is_none());
}
