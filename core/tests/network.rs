//! The network of masses, springs and dampers (Sec. 7.12 in full): its
//! steady response against the closed forms (7.66)–(7.67) and the absorber,
//! against nalgebra's dense complex LU of (K − Ω²M + iΩB) X = F, and against
//! an independent integration of M ÿ + B ẏ + K y = F sin Ωt to the steady
//! state; its frequencies against the analytic ones of a uniform chain; the
//! rigid-body mode of a free–free network; every error case.

mod common;

use std::f64::consts::PI;

use common::{computed, run};
use impacts_core::calculators::find;
use impacts_core::form::{to_query_value_with, validate_with, FieldState, Outcome};
use impacts_core::model::{OutValue, Value};
use impacts_core::numerics::ode::{solve, Options};
use impacts_core::numerics::shifted::C64;
use impacts_core::physics::network::{lag, Damping, Method, Network};
use impacts_core::physics::vibration::{phase_lag, Absorber};
use impacts_core::units::DecimalMark;
use nalgebra::{DMatrix, DVector};

fn list(c: &impacts_core::model::Computed, id: &str) -> Vec<f64> {
    match c.value(id) {
        Some(OutValue::List(v)) => v.clone(),
        other => panic!("{id}: {other:?}"),
    }
}

fn num(c: &impacts_core::model::Computed, id: &str) -> f64 {
    match c.value(id) {
        Some(OutValue::Number(v)) => *v,
        other => panic!("{id}: {other:?}"),
    }
}

/// The difference of two angles, wrapped to [−π, π].
fn angle_gap(a: f64, b: f64) -> f64 {
    (a - b + PI).rem_euclid(2.0 * PI) - PI
}

/// X by nalgebra's dense complex LU of (K − Ω²M + iΩB) X = F₀ e_at.
fn dense_lu(net: &Network, at: usize, f0: f64, omega: f64) -> Vec<C64> {
    let n = net.len();
    let k = net.matrix(&net.springs);
    let b = net.matrix(&net.dampers);
    let a = DMatrix::from_fn(n, n, |i, j| {
        let m = if i == j { net.masses[i] } else { 0.0 };
        C64::new(k[(i, j)] - omega * omega * m, omega * b[(i, j)])
    });
    let mut f = DVector::from_element(n, C64::new(0.0, 0.0));
    f[at - 1] = C64::new(f0, 0.0);
    a.lu().solve(&f).unwrap().iter().copied().collect()
}

/// The steady amplitude and lag of each mass, from integrating
/// M ÿ + B ẏ + K y = F₀ e_at sin Ωt from rest for `periods` periods of the
/// force (the transient must have died away by then) and fitting
/// y = A sin Ωt + C cos Ωt over the last four periods (X = A + iC).
fn integrated<const S: usize>(
    net: &Network,
    at: usize,
    f0: f64,
    omega: f64,
    periods: f64,
) -> Vec<(f64, f64)> {
    let n = net.len();
    assert_eq!(S, 2 * n);
    let k = net.matrix(&net.springs);
    let b = net.matrix(&net.dampers);
    let m = net.masses.clone();
    let period = 2.0 * PI / omega;
    let t_end = periods * period;
    let options = Options {
        rtol: 1e-11,
        atol: 1e-16,
        max_steps: 5_000_000,
        ..Options::default()
    };
    let solution = solve(
        |t, y: &[f64; S]| {
            let mut d = [0.0; S];
            for i in 0..n {
                d[i] = y[n + i];
                let mut force = if i == at - 1 {
                    f0 * (omega * t).sin()
                } else {
                    0.0
                };
                for j in 0..n {
                    force -= k[(i, j)] * y[j] + b[(i, j)] * y[n + j];
                }
                d[n + i] = force / m[i];
            }
            d
        },
        0.0,
        [0.0; S],
        t_end,
        &options,
    )
    .unwrap();
    // Least squares over the last four periods.
    let samples = 800;
    let start = t_end - 4.0 * period;
    (0..n)
        .map(|i| {
            let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for s in 0..samples {
                let t = start + 4.0 * period * s as f64 / samples as f64;
                let y = solution.sample(t).unwrap()[i];
                let (sin, cos) = (omega * t).sin_cos();
                ss += sin * sin;
                sc += sin * cos;
                cc += cos * cos;
                ys += y * sin;
                yc += y * cos;
            }
            let det = ss * cc - sc * sc;
            let a = (ys * cc - yc * sc) / det;
            let c = (yc * ss - ys * sc) / det;
            (a.hypot(c), lag(C64::new(a, c)))
        })
        .collect()
}

fn network(masses: &[f64], springs: &str, dampers: &str) -> Network {
    Network::parse(masses, springs, dampers).unwrap()
}

/// The response of every mass by the calculator's own solver.
fn response(net: &Network, at: usize, f0: f64, omega: f64) -> (Vec<C64>, Method) {
    let modes = net.modes().unwrap();
    let r = net.response(&modes, at, f0);
    let all: Vec<usize> = (0..net.len()).collect();
    (r.at(omega, &all).unwrap(), r.method())
}

#[track_caller]
fn assert_matches_lu(net: &Network, at: usize, f0: f64, omegas: &[f64], method: Method) {
    for &w in omegas {
        let (x, used) = response(net, at, f0, w);
        assert_eq!(used, method, "Ω = {w}");
        let reference = dense_lu(net, at, f0, w);
        let scale = reference.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for (i, (x, r)) in x.iter().zip(&reference).enumerate() {
            assert!(
                (x - r).norm() <= 1e-10 * scale,
                "Ω = {w}, mass {}: {x} vs LU {r}",
                i + 1
            );
        }
    }
}

// ---------------------------------------------------------------------------
// Two masses: the book's (7.66)–(7.67) and the absorber calculator
// ---------------------------------------------------------------------------

#[test]
fn two_masses_undamped_match_the_closed_forms_and_the_absorber() {
    let (m1, k1, m2, k2, f0) = (1000.0, 1e6, 100.0, 1e5, 300.0);
    let absorber = Absorber::new(m1, k1, m2, k2, 0.0, f0).unwrap();
    for omega in [0.0, 5.0, 20.0, 27.0, 31.6227766, 40.0, 80.0] {
        let c = computed(
            "network",
            &[
                ("masses", "1000, 100"),
                ("springs", "0-1:1000 kN/m, 1-2:100 kN/m"),
                ("F0", "300"),
                ("at", "1"),
                ("Omega", &format!("{omega}")),
            ],
        );
        let x = list(&c, "X");
        let phase = list(&c, "phase");
        // (7.66)–(7.67), signed: a negative amplitude moves against the force.
        let w2 = omega * omega;
        let det = (k1 - m1 * w2) * (k2 - m2 * w2) - k2 * m2 * w2;
        let a1 = f0 * (k2 - m2 * w2) / det;
        let a2 = f0 * k2 / det;
        let (b1, b2) = absorber.undamped(omega);
        for (got, lag_got, book, absorber_value) in
            [(x[0], phase[0], a1, b1), (x[1], phase[1], a2, b2)]
        {
            // Near the tuning A₁ is a difference of modal terms of 10⁻³ m:
            // its rounding is 10⁻⁹ of the static deflection.
            let tolerance = 1e-9 * (book.abs() + f0 / k1);
            assert!(
                (got - book.abs()).abs() <= tolerance,
                "Ω = {omega}: {got} vs (7.66–7.67) {book}"
            );
            assert!((book - absorber_value).abs() <= 1e-12 * book.abs().max(1e-12));
            let expected_lag = if book < 0.0 { PI } else { 0.0 };
            // A tuned A₁ is zero to rounding: its sign (and lag) is noise.
            if book.abs() > 1e-9 * (f0 / k1) {
                assert_eq!(lag_got, expected_lag, "Ω = {omega}");
            }
        }
    }
    // Tuned (7.68): body 1 stands still, the absorber moves F₀/k₂ = 3 mm
    // against the force (errata B10).
    let c = computed("network", &[]);
    let x = list(&c, "X");
    assert!(x[0] < 1e-9, "A₁ = {}", x[0]);
    assert!((x[1] - 0.003).abs() < 1e-9);
    assert_eq!(list(&c, "phase")[1], PI);
}

#[test]
fn two_masses_damped_match_the_absorber_and_an_integration_to_the_steady_state() {
    let (m1, k1, m2, k2, b2, f0) = (1000.0, 1e6, 100.0, 82_640.0, 1061.0, 300.0);
    let absorber = Absorber::new(m1, k1, m2, k2, b2, f0).unwrap();
    let net = network(&[m1, m2], "0-1:1000 kN/m, 1-2:82.64 kN/m", "1-2:1061");
    assert_eq!(net.damping(), Damping::NotProportional);
    assert_matches_lu(
        &net,
        1,
        f0,
        &[1.0, 20.0, 25.76, 28.75, 35.0, 90.0],
        Method::Chain,
    );
    for omega in [20.0, 28.75, 40.0] {
        let (x, _) = response(&net, 1, f0, omega);
        let (a1, a2) = absorber.damped(omega);
        assert!((x[0].norm() - a1).abs() < 1e-10 * a1);
        assert!((x[1].norm() - a2).abs() < 1e-10 * a2);
        let (p1, p2) = absorber.phases(omega);
        assert!(angle_gap(lag(x[0]), p1).abs() < 1e-10 && angle_gap(lag(x[1]), p2).abs() < 1e-10);
        // The integration: both modes decay at ζω ≈ 2.5/s, so 120 periods
        // (≥ 19 s) leave e^(−47) of the transient.
        let fitted = integrated::<4>(&net, 1, f0, omega, 120.0);
        for (i, ((amp, lag_fit), x)) in fitted.iter().zip(&x).enumerate() {
            assert!(
                (amp - x.norm()).abs() < 1e-6 * x.norm(),
                "Ω = {omega}, mass {}: {amp} vs {}",
                i + 1,
                x.norm()
            );
            assert!(
                angle_gap(*lag_fit, lag(*x)).abs() < 1e-6,
                "Ω = {omega}, mass {}: lag {lag_fit} vs {}",
                i + 1,
                lag(*x)
            );
        }
    }
}

#[test]
fn one_mass_lags_as_forced_vibration_in_zero_to_pi() {
    let (m, k, b) = (100.0f64, 1e5f64, 632.5f64);
    for omega in [5.0, 31.6, 60.0, 200.0] {
        let c = computed(
            "network",
            &[
                ("masses", "100"),
                ("springs", "0-1:100 kN/m"),
                ("dampers", "0-1:632.5"),
                ("F0", "1000"),
                ("Omega", &format!("{omega}")),
            ],
        );
        let eta = omega / (k / m).sqrt();
        let zeta = b / (2.0 * (k * m).sqrt());
        let psi = list(&c, "phase")[0];
        assert!((0.0..=PI).contains(&psi));
        assert!((psi - phase_lag(eta, zeta)).abs() < 1e-12, "Ω = {omega}");
        let xi = 1.0 / ((1.0 - eta * eta).powi(2) + (2.0 * zeta * eta).powi(2)).sqrt();
        assert!((list(&c, "X")[0] - xi * 0.01).abs() < 1e-12);
        // One mass: its damping is proportional (B = βK), ζ as (7.11).
        assert!((list(&c, "zetas")[0] - zeta).abs() < 1e-12);
    }
}

// ---------------------------------------------------------------------------
// Branched networks, Rayleigh damping, chains
// ---------------------------------------------------------------------------

#[test]
fn a_branched_four_mass_network_matches_lu_and_the_integration() {
    // A floor (1) on columns, two machines on mounts (2, 3), a motor on
    // machine 3 (4); damping in every branch, not proportional.
    let springs = "0-1:5 MN/m, 1-2:2 MN/m, 1-3:3 MN/m, 3-4:1 MN/m";
    let dampers = "0-1:20 kN·s/m, 1-2:8 kN·s/m, 1-3:10 kN·s/m, 3-4:3 kN·s/m";
    let net = network(&[5000.0, 800.0, 1200.0, 200.0], springs, dampers);
    assert_eq!(net.damping(), Damping::NotProportional);
    let modes = net.modes().unwrap();
    assert!(!modes.tridiagonal);
    assert_matches_lu(
        &net,
        2,
        1000.0,
        &[3.0, 30.0, 45.0, 60.0, 80.0, 150.0],
        Method::StateSpace,
    );
    let zetas: Vec<f64> = net
        .modal_damping(&modes)
        .iter()
        .zip(&modes.omegas)
        .map(|(c, w)| c / (2.0 * w))
        .collect();
    assert!(
        zetas.iter().all(|z| *z > 0.04),
        "every mode damped: {zetas:?}"
    );
    for (at, omega) in [(2, 45.0), (4, 70.0)] {
        let (x, _) = response(&net, at, 1000.0, omega);
        let fitted = integrated::<8>(&net, at, 1000.0, omega, 150.0);
        let scale = x.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for (i, ((amp, lag_fit), x)) in fitted.iter().zip(&x).enumerate() {
            assert!(
                (amp - x.norm()).abs() < 1e-6 * scale,
                "at {at}, mass {}: {amp} vs {}",
                i + 1,
                x.norm()
            );
            assert!(
                angle_gap(*lag_fit, lag(*x)).abs() < 1e-5,
                "at {at}, mass {}: {lag_fit} vs {}",
                i + 1,
                lag(*x)
            );
        }
    }
    // The lag of a mass away from the force can pass π.
    let c = computed(
        "network",
        &[
            ("masses", "5000, 800, 1200, 200"),
            ("springs", springs),
            ("dampers", dampers),
            ("at", "2"),
            ("Omega", "70"),
        ],
    );
    let phase = list(&c, "phase");
    assert!(phase.iter().all(|p| (0.0..2.0 * PI).contains(p)));
    assert!(phase.iter().any(|p| *p > PI), "{phase:?}");
    assert_eq!(
        c.value("damping"),
        Some(&OutValue::Word("not-proportional"))
    );
    assert!(c
        .notes
        .iter()
        .any(|n| n.key == "network.note.not_proportional"));
}

#[test]
fn rayleigh_damping_is_recognised_and_decouples_the_modes() {
    // B = 0.5 M + 0.002 K for a branched network.
    let masses = [10.0, 20.0, 5.0];
    let (alpha, beta) = (0.5, 0.002);
    let springs = "0-1:10000, 1-2:4000, 1-3:2000, 2-3:3000";
    let k_of = |i: usize, j: usize| match (i, j) {
        (0, 1) => 10000.0,
        (1, 2) => 4000.0,
        (1, 3) => 2000.0,
        (2, 3) => 3000.0,
        _ => 0.0,
    };
    // Mass-proportional dampers to the ground, stiffness-proportional ones beside the springs.
    let mut dampers: Vec<String> = masses
        .iter()
        .enumerate()
        .map(|(i, m)| format!("0-{}:{}", i + 1, alpha * m))
        .collect();
    for (i, j) in [(1, 2), (1, 3), (2, 3)] {
        dampers.push(format!("{i}-{j}:{}", beta * k_of(i, j)));
    }
    // The ground spring 0-1 adds β k to the ground damper of mass 1.
    dampers[0] = format!("0-1:{}", alpha * masses[0] + beta * k_of(0, 1));
    let dampers = dampers.join(", ");
    let net = network(&masses, springs, &dampers);
    match net.damping() {
        Damping::Rayleigh { alpha: a, beta: b } => {
            assert!(
                (a - alpha).abs() < 1e-9 && (b - beta).abs() < 1e-12,
                "α = {a}, β = {b}"
            );
        }
        other => panic!("{other:?}"),
    }
    let modes = net.modes().unwrap();
    assert!(!modes.tridiagonal);
    assert_matches_lu(&net, 3, 50.0, &[1.0, 10.0, 25.0, 40.0, 70.0], Method::Modal);
    let c = computed(
        "network",
        &[
            ("masses", "10, 20, 5"),
            ("springs", springs),
            ("dampers", &dampers),
            ("at", "3"),
            ("Omega", "25"),
        ],
    );
    assert_eq!(c.value("damping"), Some(&OutValue::Word("rayleigh")));
    assert!((num(&c, "alpha") - alpha).abs() < 1e-9);
    assert!((num(&c, "beta") - beta).abs() < 1e-12);
    for (z, w) in list(&c, "zetas").iter().zip(list(&c, "omegas")) {
        assert!(
            (z - (alpha / (2.0 * w) + beta * w / 2.0)).abs() < 1e-9,
            "ζ = {z} at ω = {w}"
        );
    }
}

#[test]
fn a_damped_chain_is_solved_as_a_tridiagonal_system() {
    let masses = vec![2.0; 30];
    let mut springs: Vec<String> = (0..30).map(|i| format!("{i}-{}:5000", i + 1)).collect();
    springs.push("30-0:5000".into());
    let springs = springs.join(",");
    let net = network(&masses, &springs, "30-0:40, 7-8:15");
    assert!(net.modes().unwrap().tridiagonal);
    assert_matches_lu(
        &net,
        3,
        10.0,
        &[1.0, 20.0, 50.0, 99.0, 140.0],
        Method::Chain,
    );
}

/// ω_j = 2 √(k/m) sin(jπ/(2(n + 1))) for n equal masses between two walls.
fn uniform_fixed_fixed(n: usize, m: f64, k: f64) -> Vec<f64> {
    (1..=n)
        .map(|j| 2.0 * (k / m).sqrt() * (j as f64 * PI / (2.0 * (n + 1) as f64)).sin())
        .collect()
}

#[test]
fn a_uniform_chain_has_the_analytic_frequencies_in_any_numbering() {
    // One mass between two walls: its two springs act side by side as one.
    let net = network(&[3.0], "0-1:14000", "");
    assert!(
        (net.modes().unwrap().omegas[0] - uniform_fixed_fixed(1, 3.0, 7000.0)[0]).abs() < 1e-12
    );
    for n in [2, 3, 5, 40, 200] {
        let expected = uniform_fixed_fixed(n, 3.0, 7000.0);
        // In order (tridiagonal), and numbered backwards from the middle out
        // (a dense matrix for the same chain).
        let order: Vec<usize> = (1..=n).collect();
        let shuffled: Vec<usize> = (1..=n)
            .map(|i| {
                if i % 2 == 0 {
                    i / 2
                } else {
                    n + 1 - i.div_ceil(2)
                }
            })
            .collect();
        for (numbering, tridiagonal) in [(order, true), (shuffled, n <= 2)] {
            let mut path = vec![0];
            path.extend(&numbering);
            path.push(0);
            let springs: Vec<String> = path
                .windows(2)
                .map(|p| format!("{}-{}:7000", p[0], p[1]))
                .collect();
            let net = network(&vec![3.0; n], &springs.join(","), "");
            let modes = net.modes().unwrap();
            assert_eq!(modes.tridiagonal, tridiagonal, "n = {n}");
            for (got, want) in modes.omegas.iter().zip(&expected) {
                assert!(
                    (got - want).abs() < 1e-9 * expected[n - 1],
                    "n = {n}: {got} vs {want}"
                );
            }
            // Mass-orthonormal modes: φᵀMφ = I.
            for a in 0..n.min(6) {
                for b in 0..n.min(6) {
                    let dot: f64 = (0..n)
                        .map(|i| modes.shapes[a][i] * 3.0 * modes.shapes[b][i])
                        .sum();
                    let want = if a == b { 1.0 } else { 0.0 };
                    assert!((dot - want).abs() < 1e-9, "n = {n}: φ{a}ᵀMφ{b} = {dot}");
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Free–free: rigid-body modes
// ---------------------------------------------------------------------------

#[test]
fn a_free_network_has_a_rigid_body_mode_and_responds_above_zero() {
    let c = computed(
        "network",
        &[
            ("masses", "20 t, 30 t"),
            ("springs", "1-2:2 MN/m"),
            ("F0", "10 kN"),
            ("at", "1"),
            ("Omega", "10"),
        ],
    );
    let omegas = list(&c, "omegas");
    assert_eq!(omegas[0], 0.0);
    assert!((omegas[1] - (2e6f64 * (1.0 / 2e4 + 1.0 / 3e4)).sqrt()).abs() < 1e-9);
    assert_eq!(num(&c, "rigid"), 1.0);
    assert!(c.notes.iter().any(|n| n.key == "network.note.rigid"));
    // The rigid mode: both wagons alike, 1/√(m₁ + m₂).
    let Some(OutValue::Table(table)) = c.value("shapes") else {
        panic!("no table")
    };
    let rigid = 1.0 / 5e4f64.sqrt();
    for row in &table[1..] {
        let impacts_core::message::MessageArg::Measure { value, .. } = row[1] else {
            panic!()
        };
        assert!((value - rigid).abs() < 1e-15);
    }
    // Steady response at Ω > 0 from the two equations directly.
    let (m1, m2, k, f0, w) = (2e4, 3e4, 2e6, 1e4, 10.0f64);
    let det = (k - m1 * w * w) * (k - m2 * w * w) - k * k;
    let x = list(&c, "X");
    assert!((x[0] - (f0 * (k - m2 * w * w) / det).abs()).abs() < 1e-12);
    assert!((x[1] - (f0 * k / det).abs()).abs() < 1e-12);
    // At Ω = 0 a free body has no steady state: no X, a note, plots still drawn.
    let c = computed(
        "network",
        &[
            ("masses", "20 t, 30 t"),
            ("springs", "1-2:2 MN/m"),
            ("Omega", "0"),
        ],
    );
    assert_eq!(c.value("X"), Some(&OutValue::Absent));
    assert!(c.notes.iter().any(|n| n.key == "network.note.static_free"));
    assert!(c
        .plots
        .iter()
        .all(|p| p.series.iter().any(|s| s.points.len() > 1)));
    // A damped free–free chain with non-proportional damping (the
    // tridiagonal solver) and a free branched one (state space).
    let net = network(&[1.0, 2.0, 3.0], "1-2:100, 2-3:300", "1-2:1");
    assert_eq!(net.modes().unwrap().rigid, 1);
    assert_matches_lu(&net, 1, 1.0, &[0.5, 5.0, 12.0, 30.0], Method::Chain);
    let net = network(
        &[1.0, 2.0, 3.0, 4.0],
        "1-2:100, 1-3:300, 1-4:50",
        "1-2:1, 2-4:2",
    );
    assert_eq!(net.modes().unwrap().rigid, 1);
    assert_matches_lu(&net, 4, 1.0, &[0.5, 5.0, 12.0, 30.0], Method::StateSpace);
    // Two separate free groups: two rigid modes.
    let net = network(&[1.0, 2.0, 3.0, 4.0], "1-2:100, 3-4:300", "");
    let modes = net.modes().unwrap();
    assert_eq!(modes.rigid, 2);
    assert_eq!(&modes.omegas[..2], &[0.0, 0.0]);
}

#[test]
fn an_undamped_resonance_has_no_steady_state_but_a_damped_one_has() {
    let (w1, _) = Absorber::new(1000.0, 1e6, 100.0, 1e5, 0.0, 300.0)
        .unwrap()
        .natural();
    let c = computed("network", &[("Omega", &format!("{w1}"))]);
    assert_eq!(c.value("X"), Some(&OutValue::Absent));
    assert!(c.notes.iter().any(|n| n.key == "network.note.resonance"));
    assert!(c
        .plots
        .iter()
        .all(|p| p.series.iter().any(|s| s.points.len() > 1)));
    // A force at a node of that mode does not drive it: the third mass of a
    // symmetric chain 0-1-2-3-0 stands at a node of mode 2 on mass 2.
    let c = computed(
        "network",
        &[
            ("masses", "1, 1, 1"),
            ("springs", "0-1:1000, 1-2:1000, 2-3:1000, 3-0:1000"),
            ("at", "2"),
            ("Omega", &format!("{}", (2000.0f64).sqrt())),
        ],
    );
    assert!(matches!(c.value("X"), Some(OutValue::List(_))));
}

// ---------------------------------------------------------------------------
// Plots and inputs
// ---------------------------------------------------------------------------

#[test]
fn the_plots_show_each_mass_mark_the_frequencies_and_follow_the_cursor() {
    let c = computed("network", &[("axes", "log")]);
    let response = c.plots.iter().find(|p| p.id == "response").unwrap();
    assert!(response.x_log && response.y_log);
    assert_eq!(
        response.cursor.as_ref().map(|c| (c.x, c.input)),
        Some((31.6227766, "Omega"))
    );
    let omegas = list(&c, "omegas");
    for w in &omegas {
        assert!(
            response
                .series
                .iter()
                .any(|s| s.points.len() == 2 && s.points[0].0 == *w && s.points[1].0 == *w),
            "a line at ω = {w}"
        );
    }
    // Undamped: the curves are cut near the resonances, so no point runs away.
    let top = response
        .series
        .iter()
        .flat_map(|s| &s.points)
        .map(|p| p.1)
        .fold(0.0, f64::max);
    assert!(top < 1.0, "{top} m");
    let phase = c.plots.iter().find(|p| p.id == "phase").unwrap();
    assert!(phase
        .series
        .iter()
        .flat_map(|s| &s.points)
        .all(|p| (0.0..=2.0 * PI).contains(&p.1)));
    // A set range and a list of masses plotted.
    let c = computed(
        "network",
        &[
            ("masses", "1, 1, 1, 1"),
            ("springs", "0-1:1000, 1-2:1000, 2-3:1000, 3-4:1000"),
            ("range", "set"),
            ("Omega_from", "10"),
            ("Omega_to", "50"),
            ("plotted", "2, 3-4"),
        ],
    );
    let response = c.plots.iter().find(|p| p.id == "response").unwrap();
    let xs: Vec<f64> = response
        .series
        .iter()
        .flat_map(|s| &s.points)
        .map(|p| p.0)
        .collect();
    assert!(xs.iter().all(|x| (10.0..=50.0).contains(x)));
    let labelled: Vec<String> = response
        .series
        .iter()
        .filter_map(|s| match &s.label {
            impacts_core::message::Label::Text(m) if m.key == "network.legend.mass" => {
                Some(m.args[0].to_string())
            }
            _ => None,
        })
        .collect();
    assert_eq!(labelled, ["2", "3", "4"]);
}

#[test]
fn connections_typed_with_a_decimal_comma_reach_compute_and_the_link_with_a_point() {
    let calc = find("network").unwrap();
    let springs = calc.inputs.iter().find(|i| i.id == "springs").unwrap();
    let state = FieldState {
        text: "0-1:1000,5 N/m; 1-2:2,5 kN/m".into(),
        ..FieldState::default_for(springs)
    };
    assert_eq!(
        validate_with(springs, &state, DecimalMark::Comma),
        Ok(Value::Text("0-1:1000.5 N/m,1-2:2.5 kN/m".into()))
    );
    assert_eq!(
        to_query_value_with(springs, &state, DecimalMark::Comma),
        "0-1:1000.5 N/m,1-2:2.5 kN/m"
    );
    // A row just added (an empty entry at the end) is no part of the link.
    let state = FieldState {
        text: "0-1:1000, ".into(),
        ..state
    };
    assert_eq!(
        to_query_value_with(springs, &state, DecimalMark::Point),
        "0-1:1000"
    );
    // Units per entry, and a bare number in N/m.
    let net = network(&[1.0, 1.0], "0-1:1.5 kN/m; 1–2:500", "");
    assert_eq!(net.springs[0].value, 1500.0);
    assert_eq!(
        (net.springs[1].i, net.springs[1].j, net.springs[1].value),
        (1, 2, 500.0)
    );
}

// ---------------------------------------------------------------------------
// Errors: each next to its field, with its message
// ---------------------------------------------------------------------------

#[track_caller]
fn fails(values: &[(&str, &str)], input: &str, key: &str) {
    match run("network", values) {
        Outcome::Failed(e) => {
            assert_eq!(e.input, Some(input), "{values:?}: {e:?}");
            assert_eq!(e.message.key, key, "{values:?}");
        }
        Outcome::Invalid(errors) => {
            assert!(
                errors.iter().any(|(id, m)| *id == input && m.key == key),
                "{values:?}: {errors:?}"
            );
        }
        Outcome::Computed(_) => panic!("{values:?} computed"),
    }
}

#[test]
fn every_bad_network_gets_a_message_at_its_field() {
    let two = ("masses", "1, 1");
    fails(
        &[two, ("springs", "0-1:100, 1-3:100")],
        "springs",
        "error.network.unknown_mass",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:100"), ("dampers", "2-5:3")],
        "dampers",
        "error.network.unknown_mass",
    );
    fails(
        &[two, ("springs", "0-1:100, 2-2:100")],
        "springs",
        "error.network.self_link",
    );
    fails(
        &[two, ("springs", "0-1:100, 0-0:100, 1-2:5")],
        "springs",
        "error.network.ground_to_ground",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:100, 2-1:50")],
        "springs",
        "error.network.duplicate",
    );
    fails(
        &[
            two,
            ("springs", "0-1:100, 1-2:1"),
            ("dampers", "1-0:1, 0-1:2"),
        ],
        "dampers",
        "error.network.duplicate",
    );
    fails(
        &[
            ("masses", "1, 1, 1"),
            ("springs", "0-1:100, 1-2:100"),
            ("dampers", "2-3:4"),
        ],
        "springs",
        "error.network.unsprung",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:-5")],
        "springs",
        "error.network.not_positive",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:0")],
        "springs",
        "error.network.not_positive",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:5"), ("dampers", "1-2:-1")],
        "dampers",
        "error.network.negative",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2 5")],
        "springs",
        "error.network.syntax",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-x:5")],
        "springs",
        "error.network.syntax",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:5 kg")],
        "springs",
        "error.network.value",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:5"), ("at", "3")],
        "at",
        "error.network.at",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:5"), ("at", "1.5")],
        "at",
        "error.network.at",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:5"), ("at", "0")],
        "at",
        "error.min_inclusive",
    );
    fails(
        &[two, ("springs", "0-1:100, 1-2:5"), ("plotted", "1, 4")],
        "plotted",
        "error.network.plotted",
    );
    fails(
        &[
            two,
            ("springs", "0-1:100, 1-2:5"),
            ("range", "set"),
            ("Omega_from", "20"),
            ("Omega_to", "10"),
        ],
        "Omega_to",
        "network.error.range",
    );
    fails(
        &[
            two,
            ("springs", "0-1:100, 1-2:5"),
            ("axes", "log"),
            ("range", "set"),
            ("Omega_from", "0"),
            ("Omega_to", "10"),
        ],
        "Omega_from",
        "network.error.log_from",
    );
    fails(&[two, ("springs", "")], "springs", "error.empty_text");
    let many = vec!["1"; 201].join(",");
    fails(
        &[("masses", &many), ("springs", "0-1:1")],
        "masses",
        "error.network.too_many",
    );
    // The duplicate says which entries, and what they would add up to.
    let Outcome::Failed(e) = run("network", &[two, ("springs", "0-1:100, 1-2:100, 2-1:50")]) else {
        panic!()
    };
    assert_eq!(
        e.message.to_string(),
        "error.network.duplicate(2, 3, 1, 2, 150 N/m)"
    );
}
