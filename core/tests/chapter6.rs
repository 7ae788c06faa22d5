//! Chapter 6 (structural elements for impact damping) and shock-absorber
//! sizing: closed forms against independent numerical computations
//! (quadrature, ODE integration, virtual work), the book's numbers of 6.1 and
//! 6.7, and the errata tables A5 and A6.

// The book's four printed digits (0.3183 = 1/π in (6.2)) are checked as printed.
#![allow(clippy::approx_constant)]

use approx::assert_relative_eq;
use common::neutral;
use impacts_core::form::Outcome;
use impacts_core::model::{Computed, OutValue};
use impacts_core::physics::gas_cushion::{Cushion, GasCushionError};
use impacts_core::physics::Fault;

mod common;
use common::{computed, num, run, simpson};

fn list(c: &Computed, id: &str) -> Vec<f64> {
    match c.value(id) {
        Some(OutValue::List(v)) => v.clone(),
        other => panic!("{id}: {other:?}"),
    }
}

// ---------------------------------------------------------------------------
// 6.7 Gas cushion
// ---------------------------------------------------------------------------

#[test]
fn gas_energy_equals_the_integral_of_p_dv() {
    for n in [1.0, 1.25, 1.4] {
        let c = Cushion::new(2e5, 0.08, 0.03, n, 1e5).unwrap();
        for delta in [1e-4, 0.01, 0.04, 0.07] {
            // Work done on the gas, −∫ p dV from V0 down to V, by quadrature in V.
            let (v0, v) = (c.v0(), c.s * (c.h0 - delta));
            let p_of_v = |vol: f64| c.p0 * (v0 / vol).powf(n);
            let work_on_gas = simpson(p_of_v, v, v0, 2000);
            let state = c.at(delta).unwrap();
            assert_relative_eq!(state.e_gas, work_on_gas, max_relative = 1e-10);
            // The body gives up only what exceeds the ambient push, ∫(p − p_amb) S dδ.
            let w_body = simpson(|d| (c.pressure(d) - c.p_amb) * c.s, 0.0, delta, 2000);
            assert_relative_eq!(state.w_body, w_body, max_relative = 1e-9, epsilon = 1e-12);
            // The printed (6.24) has the sign reversed; for n = 1 it does not exist.
            match state.e_book {
                Some(e_book) => assert_relative_eq!(e_book, -state.e_gas, max_relative = 1e-12),
                None => assert_eq!(n, 1.0),
            }
        }
    }
}

#[test]
fn gas_errata_a5_table() {
    // p0 = 1 bar, V0 = 1 L, compressed to half the volume.
    let iso = Cushion::new(1e5, 0.1, 0.01, 1.0, 1e5)
        .unwrap()
        .at(0.05)
        .unwrap();
    assert_relative_eq!(iso.e_gas, 69.3147, max_relative = 2e-6);
    assert_relative_eq!(iso.w_body, 19.3147, max_relative = 5e-6);
    let adi = Cushion::new(1e5, 0.1, 0.01, 1.4, 1e5)
        .unwrap()
        .at(0.05)
        .unwrap();
    assert_relative_eq!(adi.e_gas, 79.8770, max_relative = 2e-6);
    assert_relative_eq!(adi.w_body, 29.8770, max_relative = 5e-6);
    assert_relative_eq!(adi.e_book.unwrap(), -79.8770, max_relative = 2e-6);
    // The exponent next to 1 joins the isothermal form continuously.
    let near = Cushion::new(1e5, 0.1, 0.01, 1.0 + 1e-7, 1e5)
        .unwrap()
        .at(0.05)
        .unwrap();
    assert_relative_eq!(near.e_gas, iso.e_gas, max_relative = 1e-6);
}

#[test]
fn gas_book_examples_of_6_7() {
    // Rows 84, 85: +16 % at 10 % compression and +37 % at 20 % (n = 1.4).
    let c = Cushion::new(1e5, 0.1, 0.01, 1.4, 1e5).unwrap();
    let ten = c.at(0.01).unwrap();
    assert_relative_eq!(ten.p_ratio - 1.0, 0.1589388, max_relative = 1e-6);
    assert_eq!(((ten.p_ratio - 1.0) * 100.0).round(), 16.0);
    let twenty = c.at(0.02).unwrap();
    assert_relative_eq!(twenty.p_ratio - 1.0, 0.3667026, max_relative = 1e-6);
    assert_eq!(((twenty.p_ratio - 1.0) * 100.0).round(), 37.0);
    // Through the calculator, from its presets' inputs.
    let page = computed(
        "gas-cushion",
        &[("n", "1.4"), ("H0", "100 mm"), ("delta", "20 mm")],
    );
    assert_relative_eq!(num(&page, "p_ratio"), 1.3667026, max_relative = 1e-6);
    assert_relative_eq!(num(&page, "F"), 0.3667026e5 * 0.01, max_relative = 1e-6);
}

#[test]
fn gas_energy_given_round_trips() {
    for (n, p_amb) in [(1.0, 1e5), (1.25, 0.0), (1.4, 1e5), (1.4, 3e5)] {
        let c = Cushion::new(2e5, 0.1, 0.02, n, p_amb).unwrap();
        let state = c.for_energy(150.0).unwrap();
        assert_relative_eq!(state.w_body, 150.0, max_relative = 1e-10);
        assert_relative_eq!(c.at(state.delta).unwrap().p, state.p, max_relative = 1e-12);
        assert!(state.force > 0.0);
    }
    let page = computed("gas-cushion", &[("given", "energy"), ("E", "10 J")]);
    assert_relative_eq!(num(&page, "W_body"), 10.0, max_relative = 1e-9);
    assert!(num(&page, "delta") > 0.0 && num(&page, "delta") < 0.1);
}

#[test]
fn gas_invalid_inputs_name_the_field() {
    let c = Cushion::new(1e5, 0.1, 0.01, 1.4, 1e5).unwrap();
    let e = c.at(0.1).unwrap_err();
    assert!(matches!(e, GasCushionError::CompressionTooLarge { .. }));
    assert_eq!(e.input(), Some("delta"));
    assert_eq!(
        Cushion::new(1e5, 0.1, 0.01, 0.9, 1e5).unwrap_err().input(),
        Some("n")
    );
    assert_eq!(
        Cushion::new(-1.0, 0.1, 0.01, 1.4, 1e5).unwrap_err().input(),
        Some("p0")
    );
    match run("gas-cushion", &[("delta", "150 mm")]) {
        Outcome::Failed(e) => {
            assert_eq!(e.input, Some("delta"));
            assert!(
                neutral(&e.message).starts_with("error.gas.compression_too_large("),
                "{}",
                neutral(&e.message)
            );
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        run("gas-cushion", &[("delta", "-3 mm")]),
        Outcome::Invalid(_)
    ));
}

// ---------------------------------------------------------------------------
// 6.1 Rings
// ---------------------------------------------------------------------------

use impacts_core::physics::rings::{Ring, RingError, Section, ZigZag, PLANE_STRAIN_FACTOR};
use std::f64::consts::PI;

fn unit_ring(n: usize) -> Ring {
    // Z = Z_pl = 1 m³ and σ_Y = 1 Pa make M_pl = 1 N·m, and R = 1 m.
    Ring::new(
        n as f64,
        1.0,
        Section::Moduli { z: 1.0, z_pl: 1.0 },
        1.0,
        false,
    )
    .unwrap()
}

#[test]
fn ring_moments_of_two_forces_6_2_and_6_3() {
    let ring = unit_ring(2);
    // Rows 81, 82: 0.3183 F R and −0.1817 F R (four printed digits).
    assert!((ring.c_a - 0.3183).abs() < 5e-5);
    assert!((ring.c_b + 0.1817).abs() < 5e-5);
    assert_relative_eq!(ring.c_a, 1.0 / PI, max_relative = 1e-15);
    assert_relative_eq!(ring.c_b, 1.0 / PI - 0.5, max_relative = 1e-14);
    // (6.1) around the ring: M(φ) = ½FR(2/π − sin φ), with φ from a force.
    for k in 0..=36 {
        let phi = k as f64 * PI / 18.0;
        let expected = 0.5 * (2.0 / PI - phi.sin().abs());
        assert!(
            (ring.moment(1.0, phi) - expected).abs() < 1e-14,
            "φ = {phi}"
        );
    }
    // Row 83: F_Y = π σ_Y Z/R (6.5).
    assert_relative_eq!(ring.f_yield(), PI, max_relative = 1e-15);
    let page = computed("ring", &[("n", "2"), ("F", "1 kN"), ("R", "50 mm")]);
    assert_relative_eq!(num(&page, "M_A"), 1000.0 * 0.05 / PI, max_relative = 1e-12);
    assert_relative_eq!(num(&page, "cB"), 1.0 / PI - 0.5, max_relative = 1e-12);
}

#[test]
fn ring_moments_satisfy_statics_and_compatibility() {
    // Independent check of (6.10) from a sector between two B sections:
    // the mean of M over the sector is zero (∫M dθ = 0 for a closed ring with
    // no rotation at A and B), and M_A − M_B = N_B R (1 − cos φ0).
    for n in 2..=12 {
        let ring = unit_ring(n);
        let phi0 = PI / n as f64;
        let mean = simpson(|psi| ring.moment_from_b(1.0, psi), -phi0, phi0, 400) / (2.0 * phi0);
        assert!(mean.abs() < 1e-10, "n = {n}: mean moment {mean}");
        let jump = ring.c_a - ring.c_b;
        assert_relative_eq!(
            jump,
            ring.hoop_force_b(1.0) * (1.0 - phi0.cos()),
            max_relative = 1e-12
        );
    }
}

/// The collapse load of the rigid-plastic mechanism by virtual work, from
/// the geometry alone: n rigid arcs A–B keep their chords, the points A move
/// inwards along their rays and B outwards; the hinge rotations follow from
/// the chord directions by finite differences.
fn virtual_work_collapse(n: usize, r: f64, m_pl: f64) -> f64 {
    let phi0 = PI / n as f64;
    let chord = 2.0 * r * (0.5 * phi0).sin();
    // B at radius r_b on its ray, given A at r_a on its ray (chord fixed).
    let r_b_of = |r_a: f64| {
        // |A − B|² = r_a² + r_b² − 2 r_a r_b cos φ0 = chord², outer root.
        let p = r_a * phi0.cos();
        p + (p * p - r_a * r_a + chord * chord).sqrt()
    };
    // Direction of the chord from A (on the x axis) to B (at angle φ0).
    let chord_angle = |r_a: f64| {
        let r_b = r_b_of(r_a);
        (r_b * phi0.sin()).atan2(r_b * phi0.cos() - r_a)
    };
    // Central differences over a virtual inward displacement 2·eps of A.
    let eps = 1e-6 * r;
    // At A the two chords are mirror images about the ray: the hinge turns by
    // twice the change of the chord angle to the ray at A.
    let turn_a = 2.0 * (chord_angle(r - eps) - chord_angle(r + eps)).abs();
    // At B the chords are mirror images about the ray at φ0; the angle
    // between the chord B→A and that ray is measured from B's position.
    let angle_at_b = |r_a: f64| {
        let r_b = r_b_of(r_a);
        let (bx, by) = (r_b * phi0.cos(), r_b * phi0.sin());
        let to_a = (-by).atan2(r_a - bx);
        to_a - phi0
    };
    let turn_b = 2.0 * (angle_at_b(r - eps) - angle_at_b(r + eps)).abs();
    // n forces F do work n F (2 eps); n hinges at A and n at B absorb M_pl × turn.
    m_pl * (turn_a + turn_b) / (2.0 * eps)
}

#[test]
fn ring_collapse_load_agrees_with_virtual_work() {
    let table = [(2, 4.0), (3, 6.928), (4, 9.657), (6, 14.93), (8, 20.11)];
    for (n, errata) in table {
        let ring = unit_ring(n);
        let by_work = virtual_work_collapse(n, 1.0, 1.0);
        assert_relative_eq!(ring.f_collapse(), by_work, max_relative = 1e-6);
        // The errata A6 table, to its printed digits.
        assert!(
            (ring.f_collapse() - errata).abs() < 6e-3,
            "n = {n}: {}",
            ring.f_collapse()
        );
        // The mechanism curve starts at the same load.
        assert_relative_eq!(
            ring.flattening_curve(10)[0].1,
            ring.f_collapse(),
            max_relative = 1e-12
        );
    }
    // The book's (6.11) agrees for n = 2 only.
    assert_relative_eq!(unit_ring(2).f_collapse_book(), 4.0, max_relative = 1e-15);
    assert_relative_eq!(unit_ring(4).f_collapse_book(), 5.657, max_relative = 1e-4);
    assert_relative_eq!(unit_ring(8).f_collapse_book(), 10.45, max_relative = 1e-3);
}

#[test]
fn ring_flattening_work_of_the_mechanism() {
    for n in [2usize, 3, 5, 8] {
        let ring = unit_ring(n);
        // The work under the force–flattening curve (n forces) equals the
        // hinge work 2n M_pl (π − φ0): trapezoidal rule on a fine curve.
        let curve = ring.flattening_curve(20000);
        let work: f64 = curve
            .windows(2)
            .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
            .sum();
        assert_relative_eq!(n as f64 * work, ring.w_mechanism(), max_relative = 1e-6);
        // The force points end at the centre.
        assert!((curve.last().unwrap().0 - 1.0).abs() < 1e-12);
    }
    // n = 2: the points A close by 2R (each by R), 2π M_pl, vs the book's 4 M_pl.
    let ring = unit_ring(2);
    assert_relative_eq!(ring.w_mechanism(), 2.0 * PI, max_relative = 1e-15);
    assert_relative_eq!(ring.w_flatten_book(), 4.0, max_relative = 1e-15);
    let page = computed(
        "ring",
        &[
            ("n", "2"),
            ("section", "moduli"),
            ("Z", "1 cm³"),
            ("Z_pl", "1.5 cm³"),
            ("sigma_Y", "200 MPa"),
            ("R", "0.1 m"),
        ],
    );
    let m_pl = 200e6 * 1.5e-6;
    assert_relative_eq!(num(&page, "M_pl"), m_pl, max_relative = 1e-12);
    assert_relative_eq!(
        num(&page, "W_flatten_mechanism"),
        2.0 * PI * m_pl,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        num(&page, "W_flatten_book"),
        4.0 * m_pl,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        num(&page, "W_const_force_2R"),
        8.0 * m_pl,
        max_relative = 1e-12
    );
    // n > 2: no flattening works (the book's are for two forces).
    let four = computed("ring", &[("n", "4")]);
    assert!(four.value("W_flatten_mechanism").is_none());
}

#[test]
fn ring_sections_and_plane_strain() {
    let rect = Ring::new(
        2.0,
        0.05,
        Section::Rectangle { b: 0.02, h: 0.003 },
        250e6,
        false,
    )
    .unwrap();
    assert_relative_eq!(rect.z, 0.02 * 0.003f64.powi(2) / 6.0, max_relative = 1e-15);
    assert_relative_eq!(
        rect.z_pl,
        0.02 * 0.003f64.powi(2) / 4.0,
        max_relative = 1e-15
    );
    let round = Ring::new(2.0, 0.05, Section::Round { d: 0.005 }, 250e6, false).unwrap();
    assert_relative_eq!(
        round.z_pl / round.z,
        32.0 / (6.0 * PI),
        max_relative = 1e-14
    );
    let long = Ring::new(
        2.0,
        0.05,
        Section::Rectangle { b: 0.02, h: 0.003 },
        250e6,
        true,
    )
    .unwrap();
    assert_relative_eq!(
        long.m_pl(),
        rect.m_pl() * 2.0 / 3f64.sqrt(),
        max_relative = 1e-15
    );
    assert_relative_eq!(PLANE_STRAIN_FACTOR, 2.0 / 3f64.sqrt(), max_relative = 1e-15);
    assert_eq!(
        long.f_yield(),
        rect.f_yield(),
        "first yield is elastic, no factor"
    );
    // The book's formulas keep the book's factor 4/3 of its REMARK.
    assert_relative_eq!(
        long.f_collapse_book(),
        rect.f_collapse_book() * 4.0 / 3.0,
        max_relative = 1e-15
    );
    assert_relative_eq!(
        long.w_flatten_book(),
        rect.w_flatten_book() * 4.0 / 3.0,
        max_relative = 1e-15
    );
    // Bad sections name their field.
    let e = Ring::new(2.0, 0.05, Section::Moduli { z: 2.0, z_pl: 1.0 }, 1.0, false).unwrap_err();
    assert!(matches!(e, RingError::ModuliOrder { .. }));
    assert_eq!(e.input(), Some("Z_pl"));
    assert_eq!(
        Ring::new(2.5, 0.05, Section::Round { d: 0.005 }, 1.0, false)
            .unwrap_err()
            .input(),
        Some("n")
    );
    assert_eq!(
        Ring::new(13.0, 0.05, Section::Round { d: 0.005 }, 1.0, false)
            .unwrap_err()
            .input(),
        Some("n")
    );
    assert!(matches!(run("ring", &[("n", "3.5")]), Outcome::Failed(_)));
    assert!(matches!(run("ring", &[("n", "1")]), Outcome::Invalid(_)));
}

#[test]
fn zigzag_stages() {
    let bar = ZigZag::new(0.02, Section::Rectangle { b: 0.01, h: 0.002 }, 250e6).unwrap();
    assert_relative_eq!(bar.moment(200.0), 4.0, max_relative = 1e-15);
    let z = 0.01 * 0.002f64.powi(2) / 6.0;
    assert_relative_eq!(bar.f_yield(), 250e6 * z / 0.02, max_relative = 1e-14);
    assert_relative_eq!(bar.f_hinge() / bar.f_yield(), 1.5, max_relative = 1e-14);
    assert_relative_eq!(
        bar.m_final(),
        bar.m_pl() * 2f64.sqrt(),
        max_relative = 1e-15
    );
    let page = computed("zigzag", &[("F", "200 N")]);
    assert_relative_eq!(num(&page, "M"), 4.0, max_relative = 1e-12);
    assert_relative_eq!(num(&page, "sigma"), 4.0 / z, max_relative = 1e-12);
}

// ---------------------------------------------------------------------------
// 6.8 Hydraulic damper
// ---------------------------------------------------------------------------

use impacts_core::numerics::ode::{self, Direction, Options};
use impacts_core::physics::hydraulic_damper::{check_positions, Damper, DamperError};

fn tight() -> Options {
    Options {
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    }
}

/// Integrates m′ ẍ = −F(x, v) with the force of the oil through the
/// orifice profile S(x) (Eqs. (6.26)–(6.28)) until x reaches `u_end`·x_b.
/// Returns (t, v) there and the accelerations seen on the way.
fn integrate_damper(d: &Damper, m_real: f64, v0_real: f64, u_end: f64) -> (f64, f64, Vec<f64>) {
    let rhs = |_t: f64, y: &[f64; 2]| {
        let s = d.orifice(y[0]);
        [y[1], -d.force(y[1], s) / m_real]
    };
    let x_end = u_end * d.x_b;
    let sol = ode::solve_until(
        rhs,
        0.0,
        [0.0, v0_real],
        100.0,
        &tight(),
        |_t, y| y[0] - x_end,
        Direction::Rising,
    )
    .expect("integrates");
    assert!(sol.event, "reaches {u_end} x_b");
    let accelerations = sol
        .steps()
        .iter()
        .map(|step| {
            let y = step.eval(step.t_start());
            d.force(y[1], d.orifice(y[0])) / m_real
        })
        .collect();
    (sol.t, sol.y[1], accelerations)
}

#[test]
fn damper_decelerates_the_design_body_at_a_constant_rate() {
    let d = Damper::new(2.0, 870.0, 10e-4, 500.0, 0.05, 1.5).unwrap();
    let design = d.design();
    assert_relative_eq!(design.a_b, 1.5 * 1.5 / 0.1, max_relative = 1e-15);
    assert_relative_eq!(design.f_b, 500.0 * design.a_b, max_relative = 1e-15);
    assert_relative_eq!(design.p * d.s_p, design.f_b, max_relative = 1e-15);
    assert_relative_eq!(design.w, 0.5 * 500.0 * 2.25, max_relative = 1e-15);
    let (t, v, accelerations) = integrate_damper(&d, d.m, d.v0, 0.999);
    for a in &accelerations {
        assert!(
            (a / design.a_b - 1.0).abs() < 1e-6,
            "a = {a}, a_b = {}",
            design.a_b
        );
    }
    // v = v0 √(1 − x/x_b) (6.30) and t = (v0 − v)/a_b.
    assert_relative_eq!(v, 1.5 * 0.001f64.sqrt(), max_relative = 1e-6);
    assert_relative_eq!(t, (1.5 - v) / design.a_b, max_relative = 1e-8);
    assert_relative_eq!(design.t_b, 1.5 / design.a_b, max_relative = 1e-15);
    // The pressure from the jet, (6.26)–(6.27), at mid-stroke.
    let (x, v_mid) = (0.025, 1.5 * 0.5f64.sqrt());
    let v_jet = v_mid * d.s_p / d.orifice(x);
    assert_relative_eq!(
        0.5 * d.xi * d.rho * v_jet * v_jet,
        design.p,
        max_relative = 1e-12
    );
}

#[test]
fn damper_off_design_follows_the_exponent() {
    let d = Damper::new(2.0, 870.0, 10e-4, 500.0, 0.05, 1.5).unwrap();
    for (m_real, v0_real) in [
        (750.0, 1.5),
        (300.0, 1.5),
        (500.0, 2.0),
        (200.0, 1.2),
        (250.0, 1.0),
    ] {
        let real = d.off_design(m_real, v0_real).unwrap();
        assert_relative_eq!(real.exponent, 500.0 / (2.0 * m_real), max_relative = 1e-15);
        for u in [0.25, 0.5, 0.75, 0.9] {
            let (t, v, _) = integrate_damper(&d, m_real, v0_real, u);
            assert_relative_eq!(v, real.velocity(u), max_relative = 1e-7);
            assert_relative_eq!(t, real.time_to(d.x_b, u), max_relative = 1e-7);
            let force = d.force(v, d.orifice(u * d.x_b));
            assert_relative_eq!(force, real.force(u), max_relative = 1e-7);
        }
        // The time to the end exists only while m′ > m/2.
        assert_eq!(real.t_b.is_some(), m_real > 250.0);
        assert_eq!(real.force_unbounded(), m_real > 500.0);
    }
    // A faster body: the forces scale with (v0′/v0)² (point 3 of 6.8).
    let faster = d.off_design(500.0, 3.0).unwrap();
    assert_relative_eq!(
        faster.force(0.6),
        4.0 * d.design().f_b,
        max_relative = 1e-12
    );
    // t_b_real for m′ = m is the design time.
    assert_relative_eq!(
        d.off_design(500.0, 1.5).unwrap().t_b.unwrap(),
        d.design().t_b,
        max_relative = 1e-15
    );
}

#[test]
fn damper_page_lists_and_messages() {
    let page = computed(
        "hydraulic-damper",
        &[("m_real", "750 kg"), ("x_rel", "0.25, 0.5, 0.9")],
    );
    let d = Damper::new(2.0, 870.0, 10e-4, 500.0, 0.05, 1.5).unwrap();
    let real = d.off_design(750.0, 1.5).unwrap();
    let v_at = list(&page, "v_at");
    let f_at = list(&page, "F_at");
    let s_at = list(&page, "S_at");
    for (k, u) in [0.25, 0.5, 0.9].into_iter().enumerate() {
        assert_relative_eq!(v_at[k], real.velocity(u), max_relative = 1e-12);
        assert_relative_eq!(f_at[k], real.force(u), max_relative = 1e-12);
        assert_relative_eq!(s_at[k], d.s0() * (1.0 - u).sqrt(), max_relative = 1e-12);
    }
    assert!(page
        .notes
        .iter()
        .any(|n| n.key == "hydraulic-damper.note.unbounded"));
    assert!(page
        .notes
        .iter()
        .any(|n| n.key == "hydraulic-damper.note.sign"));
    assert_relative_eq!(
        num(&page, "P_mean"),
        d.design().w / 10.0,
        max_relative = 1e-12
    );
    let light = computed("hydraulic-damper", &[("m_real", "200 kg")]);
    assert!(light.value("t_b_real").is_none());
    assert!(light
        .notes
        .iter()
        .any(|n| n.key == "hydraulic-damper.note.never_reaches"));
    assert!(check_positions(&[0.5, 1.0]).is_err());
    assert!(check_positions(&[0.0]).is_ok(), "the start of the stroke");
    assert!(matches!(
        check_positions(&[-0.1]),
        Err(DamperError::PositionOutsideStroke { .. })
    ));
    match run("hydraulic-damper", &[("x_rel", "0.5, 1.2")]) {
        Outcome::Failed(e) => assert_eq!(e.input, Some("x_rel")),
        other => panic!("{other:?}"),
    }
}

// ---------------------------------------------------------------------------
// Shock-absorber sizing, cellular materials, tubes
// ---------------------------------------------------------------------------

use impacts_core::physics::absorbers::{
    cellular, force_record, relative_density, size, CellularInputs, Motion,
};

#[test]
fn sizing_totals_against_a_hand_computation() {
    // 100 kg at 1.5 m/s pushed by 400 N into a 50 mm stroke, 500 cycles/h:
    // E_kin = ½·100·1.5² = 112.5 J, E_drive = 400·0.05 = 20 J, E_total = 132.5 J,
    // per hour 66 250 J, m_eff = 2·132.5/1.5² = 117.78 kg, at η = 0.85
    // F_peak = 132.5/(0.85·0.05) = 3117.6 N, a = (3117.6 − 400)/100 = 27.18 m/s².
    let s = size(
        Motion::Horizontal {
            m: 100.0,
            v: 1.5,
            f: 400.0,
        },
        0.05,
        500.0 / 3600.0,
        0.85,
    )
    .unwrap();
    assert_relative_eq!(s.e_kin, 112.5, max_relative = 1e-15);
    assert_relative_eq!(s.e_drive, 20.0, max_relative = 1e-15);
    assert_relative_eq!(s.e_total, 132.5, max_relative = 1e-15);
    assert_relative_eq!(s.e_hour, 66250.0, max_relative = 1e-14);
    assert_relative_eq!(s.m_eff, 117.7777777777778, max_relative = 1e-14);
    assert_relative_eq!(s.f_peak, 3117.647058823529, max_relative = 1e-14);
    assert_relative_eq!(s.a_max, 27.17647058823529, max_relative = 1e-14);
    // Free fall 50 kg from 0.3 m into 25 mm: E = m g (h + s) = 50·9.81·0.325.
    let fall = size(
        Motion::FreeFall {
            m: 50.0,
            h: 0.3,
            f: 0.0,
            g: 9.81,
        },
        0.025,
        120.0 / 3600.0,
        1.0,
    )
    .unwrap();
    assert_relative_eq!(fall.e_total, 50.0 * 9.81 * 0.325, max_relative = 1e-15);
    assert_relative_eq!(fall.v, (2.0 * 9.81 * 0.3f64).sqrt(), max_relative = 1e-15);
    // Slope: drive m g sin α.
    let ramp = size(
        Motion::Inclined {
            m: 250.0,
            h: 0.5,
            angle: 20f64.to_radians(),
            f: 0.0,
            g: 9.81,
        },
        0.075,
        60.0 / 3600.0,
        0.85,
    )
    .unwrap();
    assert_relative_eq!(
        ramp.e_drive,
        250.0 * 9.81 * 20f64.to_radians().sin() * 0.075,
        max_relative = 1e-15
    );
    // Rotation: J = 20 kg·m², ω = 2 rad/s, T = 50 N·m at R = 0.5 m, 25 mm:
    // E_kin = 40 J, E_drive = 50/0.5·0.025 = 2.5 J, v = 1 m/s, m_eff = 85 kg.
    let arm = size(
        Motion::Rotating {
            j: 20.0,
            omega: 2.0,
            torque: 50.0,
            radius: 0.5,
        },
        0.025,
        900.0 / 3600.0,
        0.85,
    )
    .unwrap();
    assert_relative_eq!(arm.e_kin, 40.0, max_relative = 1e-15);
    assert_relative_eq!(arm.e_drive, 2.5, max_relative = 1e-15);
    assert_relative_eq!(arm.m_eff, 85.0, max_relative = 1e-14);
    assert_relative_eq!(arm.m_inertia, 80.0, max_relative = 1e-15);
    // Through the page, shared by two absorbers.
    let page = computed("shock-absorber-sizing", &[("count", "2")]);
    assert_relative_eq!(num(&page, "E_total"), 132.5, max_relative = 1e-12);
    assert_relative_eq!(num(&page, "E_total_each"), 66.25, max_relative = 1e-12);
    assert_relative_eq!(
        num(&page, "F_peak_each"),
        3117.647058823529 / 2.0,
        max_relative = 1e-12
    );
    assert_relative_eq!(num(&page, "P_mean"), 66250.0 / 3600.0, max_relative = 1e-12);
    assert!(matches!(
        run("shock-absorber-sizing", &[("count", "1.5")]),
        Outcome::Failed(_)
    ));
}

#[test]
fn cellular_buckling_and_layer() {
    assert_relative_eq!(
        relative_density(81.0, 2700.0).unwrap(),
        0.03,
        max_relative = 1e-15
    );
    assert_eq!(
        relative_density(3000.0, 2700.0).unwrap_err().input(),
        Some("rho_star")
    );
    let layer = cellular(CellularInputs {
        r: 0.03,
        t: 25e-6,
        l: 6e-3,
        e: 70e9,
        c: 0.25,
        sigma_pl: 1.5e6,
        e_star: 300e6,
        eps_d: 0.75,
        area: 0.01,
        energy: 500.0,
    })
    .unwrap();
    // Clamped ends (A7): F_cr = 4π² E J/L², J = b t³/12, S = b t.
    assert_relative_eq!(
        layer.sigma_cr,
        4.0 * PI * PI * 70e9 * (25e-6f64).powi(2) / 12.0 / 36e-6,
        max_relative = 1e-14
    );
    assert_relative_eq!(layer.porosity, 0.97, max_relative = 1e-15);
    // The energy under the curve up to ε_d, by quadrature, fills the layer.
    let w = simpson(|e| layer.stress(1.5e6, 0.75, e), 0.0, layer.eps_y, 2)
        + simpson(|e| layer.stress(1.5e6, 0.75, e), layer.eps_y, 0.75, 2);
    assert_relative_eq!(w, layer.w_volume, max_relative = 1e-12);
    assert_relative_eq!(w * 0.01 * layer.thickness, 500.0, max_relative = 1e-12);
}

#[test]
fn tube_work_and_record() {
    let page = computed("tube", &[]);
    assert_relative_eq!(num(&page, "W"), 50e3 * 0.2, max_relative = 1e-15);
    assert_relative_eq!(num(&page, "SEA"), 10e3 / 1.2, max_relative = 1e-14);
    let record = force_record(&[0.0, 10.0, 10.0, 10.0, 10.0], 0.4).unwrap();
    assert_relative_eq!(record.w, 0.1 * (5.0 + 30.0), max_relative = 1e-15);
    assert_relative_eq!(record.cfe, record.f_mean / 10.0, max_relative = 1e-15);
    assert_eq!(
        force_record(&[5.0], 0.1).unwrap_err().input(),
        Some("F_list")
    );
    let measured = computed(
        "tube",
        &[
            ("record", "list"),
            ("F_list", "0, 62, 48, 52, 50, 49, 51, 50, 50 kN"),
        ],
    );
    assert_relative_eq!(num(&measured, "F_peak_list"), 62e3, max_relative = 1e-12);
    assert!(num(&measured, "CFE") < 1.0);
}

/// x = 0, where the body meets the damper, is a position of the stroke (the
/// real body's own speed there); the end of the stroke is not.
#[test]
fn damper_positions_from_the_start_of_the_stroke() {
    let c = computed("hydraulic-damper", &[("x_rel", "0, 0.5")]);
    let Some(impacts_core::model::OutValue::List(v)) = c.value("v_at") else {
        panic!("{c:?}")
    };
    assert_eq!(v[0], 1.5, "v₀′ at x = 0");
    let end = run("hydraulic-damper", &[("x_rel", "0, 1")]);
    assert!(end.error_for("x_rel").is_some(), "{end:?}");
}

/// The oil's velocity in the orifice, (6.27): constant along the designed
/// stroke and giving the design pressure by (6.26); for a real body v S_p/S
/// at each position, from its own velocity and the profile (6.32).
#[test]
fn orifice_velocity_of_6_27_gives_the_pressure_of_6_26() {
    let design = computed(
        "hydraulic-damper",
        &[("m_real", "500 kg"), ("x_rel", "0, 0.3, 0.9")],
    );
    let (xi, rho, s_p) = (2.0, 870.0, 10e-4);
    let v_k = num(&design, "v_k");
    assert_relative_eq!(
        xi * rho * v_k * v_k / 2.0,
        num(&design, "p"),
        max_relative = 1e-12
    );
    assert_relative_eq!(v_k, 1.5 * s_p / num(&design, "S0"), max_relative = 1e-12);
    // The designed body keeps v_k at every position.
    for v in list(&design, "vk_at") {
        assert_relative_eq!(v, v_k, max_relative = 1e-12);
    }
    // A heavier body: v′ S_p / S(x) from the listed v′ and S, rising to the end.
    let heavy = computed(
        "hydraulic-damper",
        &[("m_real", "750 kg"), ("x_rel", "0, 0.5, 0.9")],
    );
    let (v, s, vk) = (
        list(&heavy, "v_at"),
        list(&heavy, "S_at"),
        list(&heavy, "vk_at"),
    );
    for k in 0..3 {
        assert_relative_eq!(vk[k], v[k] * s_p / s[k], max_relative = 1e-12);
    }
    assert!(vk[0] < vk[1] && vk[1] < vk[2], "{vk:?}");
    // The force on it is p S_p with p = ξ ρ v_k²/2 at each position (6.26–6.31).
    for (vk, f) in vk.iter().zip(list(&heavy, "F_at")) {
        assert_relative_eq!(xi * rho * vk * vk / 2.0 * s_p, f, max_relative = 1e-12);
    }
}
