//! Chapter 2 of the book: collisions, restitution, the three problems of
//! Sec. 2.6 and the spring impact of Sec. 2.7, checked against every
//! chapter-2 row (1–36) of shared/book/book-examples.md, the limiting cases,
//! conservation laws and an independent ODE integration.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use common::neutral;
use impacts_core::physics::collision::{
    ballistic_pendulum, collide, hammer, hammer_efficiencies, hammer_fall_velocity, oblique,
    restitution_from_drop, BallisticPendulum, CollisionError, Loss, Partner, Swing,
    RESTITUTION_TABLE,
};
use impacts_core::physics::spring_impact::{spring_impact, SpringImpact, SpringImpactError};
use impacts_core::physics::{Fault, G_STANDARD};
use proptest::prelude::*;
use std::f64::consts::PI;

mod common;
use common::{assert_rounds, rounds_to};

// ---------------------------------------------------------------- helpers

fn elastic(
    m1: f64,
    m2: Partner,
    v10: f64,
    v20: f64,
) -> impacts_core::physics::collision::Collision {
    collide(m1, m2, v10, v20, Loss::Restitution(1.0)).unwrap()
}

/// The book's pendulum: m1 = 0.01 kg, m2 = 10 kg, R = 3 m, h = 5 mm.
fn book_pendulum() -> BallisticPendulum {
    ballistic_pendulum(0.01, 10.0, 3.0, Swing::Height(0.005), G_STANDARD).unwrap()
}

/// The book's bumper: m = 1000 kg on a horizontal spring.
fn bumper(v: f64, k: f64) -> SpringImpact {
    spring_impact(1000.0, v, k, 0.0, false, G_STANDARD).unwrap()
}

const V_EXACT: f64 = 10.0 / 3.6;
const V_BOOK: f64 = 2.78;
const K: f64 = 5e5;
const K_SOFT: f64 = 5e4;

// ------------------------------------------- rows 1–12: cases A–D of 2.3

#[test]
fn rows_01_03_case_a_equal_masses_head_on() {
    let c = elastic(1.0, Partner::Finite(1.0), 1.0, -1.0);
    assert_abs_diff_eq!(c.vc, 0.0, epsilon = 1e-15);
    assert_abs_diff_eq!(c.v1f, -1.0, epsilon = 1e-15);
    assert_abs_diff_eq!(c.v2f, 1.0, epsilon = 1e-15);
}

#[test]
fn rows_04_06_case_b_equal_masses_one_at_rest() {
    let c = elastic(2.5, Partner::Finite(2.5), 1.0, 0.0);
    assert_abs_diff_eq!(c.vc, 0.5, epsilon = 1e-15);
    assert_abs_diff_eq!(c.v1f, 0.0, epsilon = 1e-15);
    assert_abs_diff_eq!(c.v2f, 1.0, epsilon = 1e-15);
}

#[test]
fn rows_07_09_case_c_massive_at_rest() {
    let c = elastic(1.0, Partner::Massive, 1.0, 0.0);
    assert_eq!((c.vc, c.v1f, c.v2f), (0.0, -1.0, 0.0));
    let near = elastic(1.0, Partner::Finite(1e9), 1.0, 0.0);
    assert_abs_diff_eq!(near.vc, 0.0, epsilon = 1e-8);
    assert_abs_diff_eq!(near.v1f, -1.0, epsilon = 1e-8);
    assert_abs_diff_eq!(near.v2f, 0.0, epsilon = 1e-8);
}

#[test]
fn rows_10_12_case_d_massive_coming_against() {
    let c = elastic(1.0, Partner::Massive, 1.0, -1.0);
    assert_eq!((c.vc, c.v1f, c.v2f), (-1.0, -3.0, -1.0));
    let near = elastic(1.0, Partner::Finite(1e9), 1.0, -1.0);
    assert_abs_diff_eq!(near.vc, -1.0, epsilon = 1e-8);
    assert_abs_diff_eq!(near.v1f, -3.0, epsilon = 1e-8);
    assert_abs_diff_eq!(near.v2f, -1.0, epsilon = 1e-8);
}

// ------------------------------- rows 13–21: ballistic pendulum, Problem 3

#[test]
fn row_13_bullet_velocity() {
    let p = book_pendulum();
    assert_relative_eq!(
        p.v10,
        1001.0 * (2.0 * 9.81 * 0.005f64).sqrt(),
        max_relative = 1e-12
    );
    assert_rounds(p.v10, "313.5224");
    assert_rounds(p.v10, "313.5");
    assert_relative_eq!(p.vc, (2.0 * 9.81 * 0.005f64).sqrt(), max_relative = 1e-12);
}

#[test]
fn row_14_horizontal_displacement() {
    let p = book_pendulum();
    assert_relative_eq!(p.d, (9.0 - 2.995f64.powi(2)).sqrt(), max_relative = 1e-12);
    assert_rounds(p.d, "0.1731329");
    assert_rounds(p.d, "0.173");
}

#[test]
fn row_15_stopping_time_estimate() {
    let p = book_pendulum();
    assert_rounds(p.t_b, "0.001104437");
    // The book evaluated 2d/v10 with d rounded to 0.173 m and v10 to 300 m/s.
    assert_rounds(2.0 * 0.173 / 300.0, "0.001153333");
    assert_rounds(2.0 * 0.173 / 300.0, "0.001153");
    assert!(!rounds_to(p.t_b, "0.001153"));
    assert!(p.t_b < 1e-3 * p.period);
}

#[test]
fn row_16_period() {
    let p = book_pendulum();
    assert_rounds(p.period, "3.474609");
    assert_rounds(p.period, "3.475");
}

#[test]
fn row_17_bullet_energy_differs_from_book() {
    let p = book_pendulum();
    assert_relative_eq!(
        p.ekin_bullet,
        0.5 * 0.01 * p.v10 * p.v10,
        max_relative = 1e-12
    );
    assert_rounds(p.ekin_bullet, "491.4815");
    assert!(!rounds_to(p.ekin_bullet, "450.0"));
    // The printed value is that of a 300 m/s bullet (erratum A3).
    assert_rounds(0.5 * 0.01 * 300.0 * 300.0, "450.0");
}

#[test]
fn row_18_potential_energy() {
    let p = book_pendulum();
    assert_rounds(p.epot, "0.4909905");
    assert_rounds(p.epot, "0.491");
}

#[test]
fn row_19_dissipated_energy_differs_from_book() {
    let p = book_pendulum();
    assert_relative_eq!(p.w_dissipated, p.ekin_bullet - p.epot, max_relative = 1e-12);
    assert_rounds(p.w_dissipated, "490.9905");
    assert!(!rounds_to(p.w_dissipated, "449.509"));
    assert_rounds(450.0 - p.epot, "449.509");
}

#[test]
fn row_20_dissipated_fraction() {
    let p = book_pendulum();
    assert_relative_eq!(p.dissipated_fraction, 1000.0 / 1001.0, max_relative = 1e-14);
    assert_rounds(p.dissipated_fraction, "0.999001");
    assert_rounds(p.dissipated_fraction, "0.999");
    // E_pot/E_kin = 1/1001: slightly less than a thousandth (the book: "more").
    assert!(p.epot / p.ekin_bullet < 1e-3);
}

#[test]
fn row_21_height_without_dissipation_differs_from_book() {
    let p = book_pendulum();
    assert_relative_eq!(
        p.h_if_no_dissipation,
        p.ekin_bullet / (10.01 * 9.81),
        max_relative = 1e-12
    );
    assert_rounds(p.h_if_no_dissipation, "5.005");
    assert!(!rounds_to(p.h_if_no_dissipation, "4.58"));
    assert_rounds(450.0 / (10.01 * 9.81), "4.582573");
}

#[test]
fn pendulum_from_horizontal_displacement_round_trips() {
    let p = book_pendulum();
    let q = ballistic_pendulum(0.01, 10.0, 3.0, Swing::Horizontal(p.d), G_STANDARD).unwrap();
    assert_relative_eq!(q.h, 0.005, max_relative = 1e-12);
    assert_relative_eq!(q.v10, p.v10, max_relative = 1e-12);
    let top = ballistic_pendulum(0.01, 10.0, 3.0, Swing::Height(3.0), G_STANDARD).unwrap();
    assert_relative_eq!(top.d, 3.0, max_relative = 1e-15);
}

// -------------------------------------- rows 22–36: bumper example of 2.7

#[test]
fn row_22_velocity() {
    let s = bumper(V_EXACT, K);
    assert_rounds(s.v_contact, "2.777778");
    assert_rounds(s.v_contact, "2.78");
}

#[test]
fn row_23_kinetic_energy_close() {
    assert_rounds(bumper(V_EXACT, K).e_kin, "3858.025");
    let rounded = bumper(V_BOOK, K).e_kin;
    assert_rounds(rounded, "3864.2");
    // "close": the printed 3865 J is within 0.2 % of both, not within 0.5 J.
    assert!((rounded - 3865.0).abs() / 3865.0 < 5e-3);
    assert!((bumper(V_EXACT, K).e_kin - 3865.0).abs() / 3865.0 < 5e-3);
}

#[test]
fn row_24_max_force() {
    let s = bumper(V_EXACT, K);
    assert_relative_eq!(s.f_max, V_EXACT * (1000.0 * K).sqrt(), max_relative = 1e-12);
    assert_rounds(s.f_max, "62113");
    assert_rounds(bumper(V_BOOK, K).f_max, "62162.69");
    assert_rounds(bumper(V_BOOK, K).f_max, "62163");
}

#[test]
fn row_25_braking_distance() {
    let s = bumper(V_EXACT, K);
    assert_relative_eq!(s.x_b, s.f_max / K, max_relative = 1e-12);
    assert_rounds(s.x_b, "0.124226");
    assert_rounds(bumper(V_BOOK, K).x_b, "0.1243254");
    assert_rounds(bumper(V_BOOK, K).x_b, "0.1243");
}

#[test]
fn row_26_max_deceleration() {
    let s = bumper(V_EXACT, K);
    assert_relative_eq!(s.a_max, s.f_max / 1000.0, max_relative = 1e-12);
    assert_rounds(s.a_max, "62.113");
    assert_rounds(bumper(V_BOOK, K).a_max, "62.16269");
    assert_rounds(bumper(V_BOOK, K).a_max, "62.16");
}

#[test]
fn row_27_deceleration_in_g() {
    let n = bumper(V_EXACT, K).a_max / G_STANDARD;
    assert_rounds(n, "6.3316");
    assert_rounds(n, "6.3");
    assert!(n > 6.0);
}

#[test]
fn row_28_stopping_time() {
    let s = bumper(V_EXACT, K);
    assert_relative_eq!(s.t_b, PI / 2.0 * (1000.0 / K).sqrt(), max_relative = 1e-12);
    assert_rounds(s.t_b, "0.07024815");
    assert_rounds(s.t_b, "0.070");
}

#[test]
fn row_29_deceleration_at_50_kmh() {
    let fast = bumper(50.0 / 3.6, K);
    assert_rounds(fast.a_max / G_STANDARD, "31.658");
    assert_relative_eq!(
        fast.a_max,
        5.0 * bumper(V_EXACT, K).a_max,
        max_relative = 1e-12
    );
    // "30 g !" is rough: five times "more than 6 g".
    assert!(fast.a_max / G_STANDARD > 30.0);
}

#[test]
fn row_30_energy_ratio() {
    let ratio = bumper(50.0 / 3.6, K).e_kin / bumper(V_EXACT, K).e_kin;
    assert_relative_eq!(ratio, 25.0, max_relative = 1e-12);
}

#[test]
fn row_31_max_force_soft_spring() {
    assert_rounds(bumper(V_EXACT, K_SOFT).f_max, "19641.86");
    assert_rounds(bumper(V_BOOK, K_SOFT).f_max, "19657.57");
    assert_rounds(bumper(V_BOOK, K_SOFT).f_max, "19657.6");
}

#[test]
fn row_32_force_ratio() {
    let r = bumper(V_EXACT, K).f_max / bumper(V_EXACT, K_SOFT).f_max;
    assert_relative_eq!(r, 10f64.sqrt(), max_relative = 1e-12);
    assert_rounds(r, "3.162278");
    assert_rounds(r, "3.16");
}

#[test]
fn row_33_deceleration_soft_spring() {
    assert_rounds(bumper(V_EXACT, K_SOFT).a_max, "19.64186");
    assert_rounds(bumper(V_BOOK, K_SOFT).a_max, "19.65757");
    assert_rounds(bumper(V_BOOK, K_SOFT).a_max, "19.66");
}

#[test]
fn row_34_deceleration_soft_spring_in_g() {
    let n = bumper(V_EXACT, K_SOFT).a_max / G_STANDARD;
    assert_rounds(n, "2.002228");
    assert_rounds(n, "2");
}

#[test]
fn row_35_braking_distance_soft_spring() {
    assert_rounds(bumper(V_EXACT, K_SOFT).x_b, "0.3928371");
    assert_rounds(bumper(V_BOOK, K_SOFT).x_b, "0.3931514");
    assert_rounds(bumper(V_BOOK, K_SOFT).x_b, "0.3932");
}

#[test]
fn row_36_stopping_time_soft_spring() {
    let s = bumper(V_EXACT, K_SOFT);
    assert_rounds(s.t_b, "0.2221441");
    assert_rounds(s.t_b, "0.222");
}

// ------------------------------------------------------- limiting cases

#[test]
fn perfectly_inelastic_moves_on_together() {
    let c = collide(3.0, Partner::Finite(2.0), 4.0, -1.0, Loss::Restitution(0.0)).unwrap();
    assert_relative_eq!(c.vc, 2.0, max_relative = 1e-15);
    assert_eq!(c.v1f, c.vc);
    assert_eq!(c.v2f, c.vc);
    // Eq. (2.8) and (2.7).
    assert_relative_eq!(c.w, 0.5 * 1.2 * 25.0, max_relative = 1e-14);
    assert_relative_eq!(c.ekinf, 0.5 * 5.0 * c.vc * c.vc, max_relative = 1e-14);
    assert_relative_eq!(c.ekin0 - c.ekinf, c.w, max_relative = 1e-12);
    assert_relative_eq!(c.reduced_mass, 1.2, max_relative = 1e-15);
}

#[test]
fn elastic_conserves_energy_and_reverses_relative_velocity() {
    let c = elastic(3.0, Partner::Finite(7.0), 5.0, 2.0);
    assert_relative_eq!(c.ekinf, c.ekin0, max_relative = 1e-14);
    assert_eq!(c.w, 0.0);
    assert_relative_eq!(c.v2f - c.v1f, 3.0, max_relative = 1e-14);
    // Eqs. (2.5) and (2.6) directly.
    assert_relative_eq!(
        c.v1f,
        (-4.0 * 5.0 + 14.0 * 2.0) / 10.0,
        max_relative = 1e-14
    );
    assert_relative_eq!(c.v2f, (4.0 * 2.0 + 6.0 * 5.0) / 10.0, max_relative = 1e-14);
}

#[test]
fn equal_masses_exchange_velocities() {
    let c = elastic(2.0, Partner::Finite(2.0), 3.0, -1.0);
    assert_relative_eq!(c.v1f, -1.0, max_relative = 1e-15);
    assert_relative_eq!(c.v2f, 3.0, max_relative = 1e-15);
}

#[test]
fn massive_partner_keeps_its_velocity_and_reports_relative_energies() {
    let c = collide(2.0, Partner::Massive, 3.0, -1.0, Loss::Restitution(0.5)).unwrap();
    assert_eq!(c.v2f, -1.0);
    assert_eq!(c.vc, -1.0);
    assert_relative_eq!(c.v1f, -1.0 - 0.5 * 4.0, max_relative = 1e-15);
    assert_eq!(c.reduced_mass, 2.0);
    assert!(c.energies_relative_to_body2);
    assert_relative_eq!(c.ekin0, 16.0, max_relative = 1e-15);
    assert_relative_eq!(c.ekinf, 4.0, max_relative = 1e-15);
    // Eq. (2.19): W/E_kin,0 = 1 − e².
    assert_relative_eq!(c.w / c.ekin0, 0.75, max_relative = 1e-15);
    let near = collide(2.0, Partner::Finite(2e9), 3.0, -1.0, Loss::Restitution(0.5)).unwrap();
    assert!(!near.energies_relative_to_body2);
    assert_abs_diff_eq!(near.v1f, c.v1f, epsilon = 1e-8);
    assert_relative_eq!(near.w, c.w, max_relative = 1e-8);
}

#[test]
fn dissipated_energy_round_trips_with_e() {
    let c = collide(1.5, Partner::Finite(4.0), 6.0, 1.0, Loss::Restitution(0.6)).unwrap();
    let back = collide(1.5, Partner::Finite(4.0), 6.0, 1.0, Loss::Dissipated(c.w)).unwrap();
    assert_relative_eq!(back.e, 0.6, max_relative = 1e-12);
    assert_relative_eq!(back.v1f, c.v1f, max_relative = 1e-12);
    assert_relative_eq!(back.v2f, c.v2f, max_relative = 1e-12);
    // Eq. (2.17) as printed.
    let (m1, m2, dv) = (1.5, 4.0, 5.0f64);
    let e17 = (dv * dv - 2.0 * (m1 + m2) / (m1 * m2) * c.w).sqrt() / dv;
    assert_relative_eq!(e17, 0.6, max_relative = 1e-12);
    // Eqs. (2.11)–(2.12) with W.
    let root = (dv * dv - 2.0 * (m1 + m2) / (m1 * m2) * c.w).sqrt();
    assert_relative_eq!(back.v1f, c.vc - m2 / (m1 + m2) * root, max_relative = 1e-12);
    assert_relative_eq!(back.v2f, c.vc + m1 / (m1 + m2) * root, max_relative = 1e-12);
    let none = collide(1.5, Partner::Finite(4.0), 6.0, 1.0, Loss::Dissipated(0.0)).unwrap();
    assert_eq!(none.e, 1.0);
    // Dissipating all that is available, Eq. (2.8), is the inelastic impact.
    let inelastic = collide(1.5, Partner::Finite(4.0), 6.0, 1.0, Loss::Restitution(0.0)).unwrap();
    let all = collide(
        1.5,
        Partner::Finite(4.0),
        6.0,
        1.0,
        Loss::Dissipated(inelastic.w),
    )
    .unwrap();
    assert_abs_diff_eq!(all.e, 0.0, epsilon = 1e-6);
}

// ------------------------------------------------------- restitution, 2.5

#[test]
fn drop_test_gives_restitution() {
    let d = restitution_from_drop(1.0, 0.64, 9.81).unwrap();
    assert_relative_eq!(d.e, 0.8, max_relative = 1e-15);
    assert_relative_eq!(d.dissipated_fraction, 0.36, max_relative = 1e-14);
    assert_relative_eq!(d.v_impact, (2.0f64 * 9.81).sqrt(), max_relative = 1e-15);
    assert_relative_eq!(d.v_rebound / d.v_impact, 0.8, max_relative = 1e-14);
    let dead = restitution_from_drop(1.0, 0.0, 9.81).unwrap();
    assert_eq!(
        (dead.e, dead.dissipated_fraction, dead.v_rebound),
        (0.0, 1.0, 0.0)
    );
}

#[test]
fn table_2_1() {
    assert_eq!(RESTITUTION_TABLE.len(), 10);
    let steel = RESTITUTION_TABLE
        .iter()
        .find(|r| r.id == "quenched-steel")
        .unwrap();
    assert_eq!(
        (steel.material, steel.body, steel.e),
        ("quenched steel", "bearing balls", 0.98)
    );
    assert_eq!(RESTITUTION_TABLE.last().unwrap().e, 0.17);
    for (i, r) in RESTITUTION_TABLE.iter().enumerate() {
        assert!((0.0..=1.0).contains(&r.e));
        assert!(
            r.id.chars().all(|c| c.is_ascii_lowercase() || c == '-'),
            "{}",
            r.id
        );
        assert!(RESTITUTION_TABLE[..i].iter().all(|q| q.id != r.id));
        assert!(
            RESTITUTION_TABLE[..i].iter().all(|q| q.e >= r.e),
            "sorted as in the book"
        );
    }
}

// ------------------------------------------------------ oblique impact

#[test]
fn oblique_head_on_equals_direct() {
    let o = oblique(2.0, Partner::Finite(3.0), 4.0, 0.0, 1.0, PI, 0.7).unwrap();
    let c = collide(2.0, Partner::Finite(3.0), 4.0, -1.0, Loss::Restitution(0.7)).unwrap();
    assert_relative_eq!(o.v1n_f, c.v1f, max_relative = 1e-14);
    assert_relative_eq!(o.v2n_f, c.v2f, max_relative = 1e-14);
    assert_relative_eq!(o.w, c.w, max_relative = 1e-14);
}

#[test]
fn billiard_balls_leave_at_right_angles() {
    let theta = 0.5;
    let o = oblique(0.17, Partner::Finite(0.17), 2.0, theta, 0.0, 0.0, 1.0).unwrap();
    assert_abs_diff_eq!(o.v1n_f, 0.0, epsilon = 1e-15);
    assert_relative_eq!(o.v1f, 2.0 * theta.sin(), max_relative = 1e-14);
    assert_relative_eq!(o.v2f, 2.0 * theta.cos(), max_relative = 1e-14);
    assert_relative_eq!(o.theta1f, PI / 2.0, max_relative = 1e-14);
    assert_abs_diff_eq!(o.theta2f, 0.0, epsilon = 1e-15);
    assert_eq!((o.v2n0, o.v2t0, o.v2t_f), (0.0, 0.0, 0.0));
}

#[test]
fn oblique_directions() {
    // Head-on on a wall: the ball comes straight back, direction π (not −π),
    // also when the tangential component is a negative zero.
    for theta in [0.0, -0.0] {
        let o = oblique(1.0, Partner::Massive, 3.0, theta, 0.0, 0.0, 1.0).unwrap();
        assert_eq!(o.theta1f, PI);
        assert_eq!(o.v1f, 3.0);
        // The wall does not move: zero vector, direction 0.
        assert_eq!((o.v2f, o.theta2f), (0.0, 0.0));
    }
    // A dead ball (e = 0) on a wall slides along it.
    let o = oblique(1.0, Partner::Massive, 2.0, -PI / 3.0, 0.0, 0.0, 0.0).unwrap();
    assert_abs_diff_eq!(o.v1n_f, 0.0, epsilon = 1e-15);
    assert_relative_eq!(o.theta1f, -PI / 2.0, max_relative = 1e-14);
}

#[test]
fn oblique_separating_is_an_error() {
    let err = oblique(
        1.0,
        Partner::Finite(1.0),
        1.0,
        PI / 2.0 + 0.1,
        0.0,
        0.0,
        0.5,
    )
    .unwrap_err();
    assert!(matches!(err, CollisionError::Separating { .. }));
    assert_eq!(err.input(), None);
    assert_eq!(err.message().key, "error.collision.separating");
    // Same speed and direction: no approach either.
    assert!(oblique(1.0, Partner::Massive, 1.0, 0.3, 1.0, 0.3, 0.5).is_err());
}

// ------------------------------------------------ Problems 1 and 2: hammer

#[test]
fn a_rebounding_hammer_takes_its_energy_away() {
    let h = hammer(1.0, 10.0, 3.0, 1.0).unwrap();
    assert!(h.v1f < 0.0);
    assert_relative_eq!(h.e_pile, 0.5 * 10.0 * h.v2f * h.v2f, max_relative = 1e-12);
    assert_relative_eq!(h.eta_pile, 40.0 / 121.0, max_relative = 1e-12);
    assert!(h.eta_forging + h.eta_pile < 1.0);
    let (_, p) = hammer_efficiencies(10.0, 1.0).unwrap();
    assert_relative_eq!(p, h.eta_pile, max_relative = 1e-12);
}

#[test]
fn hammer_forging_is_eq_2_22() {
    let h = hammer(10.0, 190.0, 5.0, 0.0).unwrap();
    assert_relative_eq!(h.e_kin, 125.0, max_relative = 1e-15);
    assert_relative_eq!(h.w_deformation, 125.0 * 190.0 / 200.0, max_relative = 1e-14);
    assert_relative_eq!(h.eta_forging, 0.95, max_relative = 1e-14);
    assert_relative_eq!(h.eta_pile, 0.05, max_relative = 1e-12);
    assert_relative_eq!(h.vc, 0.25, max_relative = 1e-14);
    assert_eq!((h.v1f, h.v2f), (h.vc, h.vc));
    assert_relative_eq!(h.e_after, 0.5 * 200.0 * 0.25 * 0.25, max_relative = 1e-12);
}

#[test]
fn hammer_pile_driving_partly_elastic() {
    let h = hammer(500.0, 100.0, 4.0, 0.4).unwrap();
    assert_relative_eq!(h.eta_forging + h.eta_pile, 1.0, max_relative = 1e-15);
    assert_relative_eq!(h.w_deformation + h.e_after, h.e_kin, max_relative = 1e-14);
    let direct = 0.5 * 500.0 * h.v1f * h.v1f + 0.5 * 100.0 * h.v2f * h.v2f;
    assert_relative_eq!(h.e_after, direct, max_relative = 1e-12);
    assert_relative_eq!(
        h.eta_forging,
        100.0 / 600.0 * (1.0 - 0.16),
        max_relative = 1e-14
    );
    // The hammer still moves forward, so all energy left drives the pile.
    assert!(h.v1f > 0.0);
    assert_relative_eq!(h.e_pile, h.e_after, max_relative = 1e-12);
    let (f, p) = hammer_efficiencies(100.0 / 500.0, 0.4).unwrap();
    assert_relative_eq!(f, h.eta_forging, max_relative = 1e-14);
    assert_relative_eq!(p, h.eta_pile, max_relative = 1e-14);
    // Heavy hammer for piles, heavy anvil for forging.
    assert!(hammer_efficiencies(0.01, 0.4).unwrap().1 > hammer_efficiencies(1.0, 0.4).unwrap().1);
    assert!(hammer_efficiencies(100.0, 0.0).unwrap().0 > hammer_efficiencies(1.0, 0.0).unwrap().0);
    assert_eq!(hammer_efficiencies(0.0, 0.3).unwrap(), (0.0, 1.0));
    assert_relative_eq!(hammer_efficiencies(1e300, 0.0).unwrap().0, 1.0);
}

#[test]
fn hammer_fall() {
    assert_relative_eq!(
        hammer_fall_velocity(1.25, 9.81).unwrap(),
        (2.0f64 * 9.81 * 1.25).sqrt()
    );
    assert_eq!(
        hammer_fall_velocity(0.0, 9.81).unwrap_err().input(),
        Some("h")
    );
}

// ------------------------------------------------ spring impact, Sec. 2.7

/// RK4 of m ẍ = m g − k x (g = 0 horizontally) from x = 0, ẋ = v up to `t_end`,
/// in `n` steps; returns (x, ẋ) at every step.
fn rk4(omega: f64, g: f64, v: f64, t_end: f64, n: usize) -> Vec<(f64, f64, f64)> {
    let f = |x: f64, xd: f64| (xd, g - omega * omega * x);
    let dt = t_end / n as f64;
    let (mut x, mut xd) = (0.0, v);
    let mut out = vec![(0.0, x, xd)];
    for i in 1..=n {
        let k1 = f(x, xd);
        let k2 = f(x + 0.5 * dt * k1.0, xd + 0.5 * dt * k1.1);
        let k3 = f(x + 0.5 * dt * k2.0, xd + 0.5 * dt * k2.1);
        let k4 = f(x + dt * k3.0, xd + dt * k3.1);
        x += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        xd += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        out.push((i as f64 * dt, x, xd));
    }
    out
}

fn check_against_rk4(s: &SpringImpact, g: f64) {
    let n = 20_000;
    let scale_x = s.x_b;
    let scale_v = s.v_contact.max(s.omega * s.x_b);
    for (i, &(t, x, xd)) in rk4(s.omega, g, s.v_contact, s.t_contact, n)
        .iter()
        .enumerate()
    {
        if i % 500 != 0 {
            continue;
        }
        let (sx, sv, sa, sf) = s.state_at(t).unwrap();
        assert_abs_diff_eq!(sx, x, epsilon = 1e-6 * scale_x);
        assert_abs_diff_eq!(sv, xd, epsilon = 1e-6 * scale_v);
        assert_abs_diff_eq!(
            sa,
            g - s.omega * s.omega * x,
            epsilon = 1e-6 * (s.a_max + g)
        );
        assert_abs_diff_eq!(sf, s.f_max / s.x_b * x.max(0.0), epsilon = 1e-6 * s.f_max);
    }
}

#[test]
fn spring_time_course_matches_rk4() {
    check_against_rk4(&bumper(V_EXACT, K), 0.0);
    let fall = spring_impact(2.0, 1.0, 800.0, 0.2, true, 9.81).unwrap();
    check_against_rk4(&fall, 9.81);
    let sudden = spring_impact(2.0, 0.0, 800.0, 0.0, true, 9.81).unwrap();
    check_against_rk4(&sudden, 9.81);
}

#[test]
fn spring_state_at_stop() {
    for s in [
        bumper(V_EXACT, K),
        spring_impact(2.0, 1.0, 800.0, 0.2, true, 9.81).unwrap(),
        spring_impact(2.0, 0.0, 800.0, 0.0, true, 9.81).unwrap(),
    ] {
        let (x, v, a, f) = s.state_at(s.t_b).unwrap();
        assert_relative_eq!(x, s.x_b, max_relative = 1e-12);
        assert_abs_diff_eq!(v, 0.0, epsilon = 1e-12 * s.omega * s.x_b);
        assert_relative_eq!(-a, s.a_max, max_relative = 1e-12);
        assert_relative_eq!(f, s.f_max, max_relative = 1e-12);
        assert_eq!(s.cfe, 0.5);
        // Leaves the spring at the contact speed, reversed.
        let (x, v, _, _) = s.state_at(s.t_contact).unwrap();
        assert_abs_diff_eq!(x, 0.0, epsilon = 1e-12 * s.x_b);
        assert_abs_diff_eq!(v, -s.v_contact, epsilon = 1e-12 * s.omega * s.x_b);
    }
}

#[test]
fn spring_after_leaving() {
    let s = bumper(V_EXACT, K);
    let (x, v, a, f) = s.state_at(s.t_contact + 1.0).unwrap();
    assert_relative_eq!(x, -V_EXACT, max_relative = 1e-12);
    assert_eq!((v, a, f), (-V_EXACT, 0.0, 0.0));
    // Vertically it flies up and comes back: periodic, no losses.
    let s = spring_impact(2.0, 1.0, 800.0, 0.2, true, 9.81).unwrap();
    let cycle = s.t_contact + 2.0 * s.v_contact / 9.81;
    let (x, v, a, f) = s
        .state_at(s.t_contact + 0.5 * (cycle - s.t_contact))
        .unwrap();
    assert_relative_eq!(-x, s.v_contact.powi(2) / (2.0 * 9.81), max_relative = 1e-12);
    assert_abs_diff_eq!(v, 0.0, epsilon = 1e-12);
    assert_eq!((a, f), (9.81, 0.0));
    let t = 0.3 * s.t_b;
    let once = s.state_at(t).unwrap();
    let again = s.state_at(t + 3.0 * cycle).unwrap();
    assert_abs_diff_eq!(once.0, again.0, epsilon = 1e-9 * s.x_b);
    assert_abs_diff_eq!(once.1, again.1, epsilon = 1e-9 * s.v_contact);
}

#[test]
fn spring_sudden_load_and_book_remark() {
    let (m, k, g) = (2.0, 800.0, 9.81);
    let s = spring_impact(m, 0.0, k, 0.0, true, g).unwrap();
    assert_relative_eq!(s.x_b, 2.0 * m * g / k, max_relative = 1e-14);
    assert_relative_eq!(s.t_b, PI * (m / k).sqrt(), max_relative = 1e-14);
    assert_relative_eq!(s.a_max, g, max_relative = 1e-14);
    assert_eq!(s.book_x_b, Some(0.0));
    let s = spring_impact(m, 1.0, k, 0.2, true, g).unwrap();
    let v = (1.0 + 2.0 * g * 0.2f64).sqrt();
    assert_relative_eq!(s.v_contact, v, max_relative = 1e-15);
    assert_relative_eq!(s.e_kin, 0.5 * m * v * v, max_relative = 1e-15);
    assert_relative_eq!(s.a_max, k * s.x_b / m - g, max_relative = 1e-12);
    assert_relative_eq!(s.f_max, k * s.x_b, max_relative = 1e-15);
    // The book's way: ½ m v0² + m g h = ½ k x² (gravity during compression neglected).
    let book = ((m * 1.0 + 2.0 * m * g * 0.2) / k).sqrt();
    assert_relative_eq!(s.book_x_b.unwrap(), book, max_relative = 1e-14);
    assert_relative_eq!(s.book_f_max.unwrap(), k * book, max_relative = 1e-14);
    assert!(s.book_x_b.unwrap() < s.x_b);
    let h = bumper(V_EXACT, K);
    assert_eq!((h.book_x_b, h.book_f_max, h.vertical), (None, None, false));
    // Horizontally h and g do not matter.
    assert_eq!(
        spring_impact(1000.0, V_EXACT, K, -5.0, false, f64::NAN).unwrap(),
        h
    );
}

// ------------------------------------------------------- invalid inputs

#[test]
fn invalid_collision_inputs() {
    let f = Partner::Finite(1.0);
    let r = Loss::Restitution(0.5);
    let cases: [(Result<_, CollisionError>, &str); 10] = [
        (collide(-1.0, f, 2.0, 1.0, r), "m1"),
        (collide(1.0, Partner::Finite(0.0), 2.0, 1.0, r), "m2"),
        (collide(1.0, f, f64::NAN, 1.0, r), "v10"),
        (collide(1.0, f, 2.0, f64::INFINITY, r), "v20"),
        (collide(1.0, f, 2.0, 1.0, Loss::Restitution(1.1)), "e"),
        (collide(1.0, f, 2.0, 1.0, Loss::Restitution(f64::NAN)), "e"),
        (collide(1.0, f, 2.0, 1.0, Loss::Dissipated(-1.0)), "W"),
        (collide(1.0, f, 2.0, 1.0, Loss::Dissipated(0.26)), "W"),
        (collide(1.0, f, 1.0, 2.0, r), "v10"),
        (collide(1.0, Partner::Massive, 1.0, 1.0, r), "v10"),
    ];
    for (res, id) in cases {
        assert_eq!(res.unwrap_err().input(), Some(id));
    }
    let err = collide(1.0, f, 1.0, 2.0, r).unwrap_err();
    assert_eq!(
        neutral(&err.message()),
        "error.collision.not_approaching(1, 2)"
    );
    // ½ μ Δv² = ½ · 0.5 · 1 = 0.25 J is all there is.
    assert!(collide(1.0, f, 2.0, 1.0, Loss::Dissipated(0.25)).is_ok());
    let err = collide(1.0, f, 2.0, 1.0, Loss::Dissipated(0.26)).unwrap_err();
    assert!(matches!(err, CollisionError::TooMuchDissipation { .. }));
    assert_eq!(
        neutral(&err.message()),
        "error.collision.too_much_dissipation(0.26, 0.25)"
    );
}

#[test]
fn invalid_other_chapter2_inputs() {
    let cases: [(Option<&str>, &str); 15] = [
        (
            restitution_from_drop(1.0, 1.2, 9.81).unwrap_err().input(),
            "hf",
        ),
        (
            restitution_from_drop(0.0, 0.0, 9.81).unwrap_err().input(),
            "h0",
        ),
        (
            restitution_from_drop(1.0, 0.5, 0.0).unwrap_err().input(),
            "g",
        ),
        (
            ballistic_pendulum(0.01, 10.0, 3.0, Swing::Height(3.1), 9.81)
                .unwrap_err()
                .input(),
            "h",
        ),
        (
            ballistic_pendulum(0.01, 10.0, 3.0, Swing::Horizontal(3.1), 9.81)
                .unwrap_err()
                .input(),
            "d",
        ),
        (
            ballistic_pendulum(0.01, 10.0, -3.0, Swing::Height(0.1), 9.81)
                .unwrap_err()
                .input(),
            "R",
        ),
        (
            ballistic_pendulum(0.0, 10.0, 3.0, Swing::Height(0.1), 9.81)
                .unwrap_err()
                .input(),
            "m1",
        ),
        (
            ballistic_pendulum(0.01, 10.0, 3.0, Swing::Height(0.0), 9.81)
                .unwrap_err()
                .input(),
            "h",
        ),
        (hammer(1.0, 2.0, 0.0, 0.5).unwrap_err().input(), "v10"),
        (hammer(1.0, -2.0, 3.0, 0.5).unwrap_err().input(), "m2"),
        (hammer(1.0, 2.0, 3.0, -0.5).unwrap_err().input(), "e"),
        (
            hammer_efficiencies(-1.0, 0.5).unwrap_err().input(),
            "mass_ratio",
        ),
        (
            oblique(1.0, Partner::Massive, -1.0, 0.0, 0.0, 0.0, 0.5)
                .unwrap_err()
                .input(),
            "v1",
        ),
        (
            oblique(1.0, Partner::Massive, 1.0, f64::NAN, 0.0, 0.0, 0.5)
                .unwrap_err()
                .input(),
            "theta1",
        ),
        (
            oblique(1.0, Partner::Massive, 1.0, 0.0, 0.0, 0.0, 2.0)
                .unwrap_err()
                .input(),
            "e",
        ),
    ];
    for (got, id) in cases {
        assert_eq!(got, Some(id));
    }
    let err = restitution_from_drop(1.0, 1.2, 9.81).unwrap_err();
    assert!(matches!(err, CollisionError::ReboundAboveDrop { .. }));
}

#[test]
fn invalid_spring_inputs() {
    let cases: [(Result<SpringImpact, SpringImpactError>, &str); 8] = [
        (spring_impact(-1.0, 1.0, 100.0, 0.0, false, 9.81), "m"),
        (spring_impact(1.0, 1.0, 0.0, 0.0, false, 9.81), "k"),
        (spring_impact(1.0, f64::NAN, 100.0, 0.0, false, 9.81), "v0"),
        (spring_impact(1.0, 0.0, 100.0, 0.0, false, 9.81), "v0"),
        (spring_impact(1.0, -1.0, 100.0, 0.0, true, 9.81), "v0"),
        (spring_impact(1.0, 1.0, 100.0, -0.1, true, 9.81), "h"),
        (spring_impact(1.0, 1.0, 100.0, 0.1, true, 0.0), "g"),
        (
            spring_impact(1.0, 1.0, 100.0, 0.1, true, f64::INFINITY),
            "g",
        ),
    ];
    for (res, id) in cases {
        assert_eq!(res.unwrap_err().input(), Some(id));
    }
    let s = bumper(V_EXACT, K);
    assert_eq!(s.state_at(-1.0).unwrap_err().input(), Some("t"));
    assert_eq!(s.state_at(f64::NAN).unwrap_err().input(), Some("t"));
}

#[test]
fn extreme_inputs_do_not_overflow_into_results() {
    let err = collide(
        1e300,
        Partner::Finite(1e300),
        1e300,
        -1e300,
        Loss::Restitution(0.5),
    );
    assert_eq!(err.unwrap_err(), CollisionError::NotRepresentable);
    let tiny = collide(
        1e-300,
        Partner::Finite(1e-300),
        1.0,
        0.0,
        Loss::Dissipated(0.0),
    )
    .unwrap();
    assert_eq!(tiny.e, 1.0);
    assert!(spring_impact(1e-300, 1e300, 1e300, 0.0, false, 9.81).is_err());
}

// ---------------------------------------------------------- properties

fn mass() -> impl Strategy<Value = f64> {
    (-3.0f64..3.0).prop_map(|p| 10f64.powf(p))
}

fn all_finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn collision_conserves_momentum_and_never_creates_energy(
        m1 in mass(), m2 in mass(), v20 in -100.0f64..100.0, dv in 1e-3f64..200.0, e in 0.0f64..=1.0,
    ) {
        let v10 = v20 + dv;
        let c = collide(m1, Partner::Finite(m2), v10, v20, Loss::Restitution(e)).unwrap();
        let p0 = m1 * v10 + m2 * v20;
        let pf = m1 * c.v1f + m2 * c.v2f;
        let scale = m1 * v10.abs() + m2 * v20.abs() + m1 * c.v1f.abs() + m2 * c.v2f.abs();
        prop_assert!((p0 - pf).abs() <= 1e-9 * scale);
        prop_assert!(c.ekinf <= c.ekin0 * (1.0 + 1e-12));
        prop_assert!(c.w >= 0.0);
        prop_assert!((c.ekin0 - c.ekinf - c.w).abs() <= 1e-9 * c.ekin0);
        prop_assert!((c.v2f - c.v1f - e * dv).abs() <= 1e-9 * (v10.abs() + v20.abs()));
        let back = collide(m1, Partner::Finite(m2), v10, v20, Loss::Dissipated(c.w)).unwrap();
        prop_assert!((back.e * back.e - e * e).abs() <= 1e-9);
    }

    #[test]
    fn massive_partner_is_the_limit(
        m1 in mass(), v20 in -100.0f64..100.0, dv in 1e-3f64..200.0, e in 0.0f64..=1.0,
    ) {
        let c = collide(m1, Partner::Massive, v20 + dv, v20, Loss::Restitution(e)).unwrap();
        prop_assert_eq!(c.v2f, v20);
        prop_assert!((c.v1f - (v20 - e * dv)).abs() <= 1e-12 * (v20.abs() + dv));
        prop_assert!(c.w >= 0.0 && c.ekinf <= c.ekin0);
    }

    #[test]
    fn oblique_keeps_tangential_and_normal_momentum(
        m1 in mass(), m2 in mass(), v1 in 0.0f64..50.0, t1 in -PI..PI,
        v2 in 0.0f64..50.0, t2 in -PI..PI, e in 0.0f64..=1.0,
    ) {
        match oblique(m1, Partner::Finite(m2), v1, t1, v2, t2, e) {
            Ok(o) => {
                prop_assert_eq!(o.v1t_f, o.v1t0);
                prop_assert_eq!(o.v2t_f, o.v2t0);
                let scale = m1 * v1 + m2 * v2;
                prop_assert!((m1 * o.v1n0 + m2 * o.v2n0 - m1 * o.v1n_f - m2 * o.v2n_f).abs() <= 1e-9 * scale);
                let ek0 = 0.5 * (m1 * v1 * v1 + m2 * v2 * v2);
                let ekf = 0.5 * (m1 * o.v1f * o.v1f + m2 * o.v2f * o.v2f);
                prop_assert!((ek0 - ekf - o.w).abs() <= 1e-9 * ek0);
                prop_assert!(o.theta1f > -PI && o.theta1f <= PI);
                prop_assert!(o.theta2f > -PI && o.theta2f <= PI);
            }
            Err(err) => {
                let separating = matches!(err, CollisionError::Separating { .. });
                prop_assert!(separating, "unexpected error {}", err);
            }
        }
    }

    #[test]
    fn spring_energy_balance(
        m in mass(), v0 in 1e-3f64..50.0, k in (0.0f64..7.0).prop_map(|p| 10f64.powf(p)),
        h in 0.0f64..10.0, g in 1.0f64..30.0,
    ) {
        let s = spring_impact(m, v0, k, h, false, g).unwrap();
        prop_assert!((0.5 * m * v0 * v0 - 0.5 * k * s.x_b * s.x_b).abs() <= 1e-12 * s.e_kin);
        let s = spring_impact(m, v0, k, h, true, g).unwrap();
        let v = s.v_contact;
        let absorbed = 0.5 * k * s.x_b * s.x_b;
        prop_assert!((m * g * s.x_b + 0.5 * m * v * v - absorbed).abs() <= 1e-12 * absorbed);
        let (x, xd, _, _) = s.state_at(s.t_b).unwrap();
        prop_assert!((x - s.x_b).abs() <= 1e-12 * s.x_b);
        prop_assert!(xd.abs() <= 1e-12 * s.omega * s.x_b);
    }

    #[test]
    fn no_nan_or_infinity_for_any_input(
        a in any::<f64>(), b in any::<f64>(), c in any::<f64>(), d in any::<f64>(),
        e in any::<f64>(), f in any::<f64>(), massive in any::<bool>(), flag in any::<bool>(),
    ) {
        let partner = if massive { Partner::Massive } else { Partner::Finite(b) };
        let loss = if flag { Loss::Restitution(e) } else { Loss::Dissipated(e) };
        if let Ok(r) = collide(a, partner, c, d, loss) {
            prop_assert!(all_finite(&[r.vc, r.v1f, r.v2f, r.ekin0, r.ekinf, r.w, r.reduced_mass, r.e]));
        }
        if let Ok(r) = oblique(a, partner, b, c, d, f, e) {
            prop_assert!(all_finite(&[r.v1n_f, r.v2n_f, r.v1f, r.v2f, r.theta1f, r.theta2f, r.w]));
        }
        if let Ok(r) = restitution_from_drop(a, b, c) {
            prop_assert!(all_finite(&[r.e, r.dissipated_fraction, r.v_impact, r.v_rebound]));
        }
        let swing = if flag { Swing::Height(d) } else { Swing::Horizontal(d) };
        if let Ok(r) = ballistic_pendulum(a, b, c, swing, e) {
            prop_assert!(all_finite(&[r.v10, r.vc, r.d, r.h, r.period, r.ekin_bullet, r.epot,
                r.w_dissipated, r.dissipated_fraction, r.h_if_no_dissipation, r.t_b]));
        }
        if let Ok(r) = hammer(a, b, c, d) {
            prop_assert!(all_finite(&[r.e_kin, r.vc, r.v1f, r.v2f, r.w_deformation, r.e_after, r.e_pile,
                r.eta_forging, r.eta_pile]));
        }
        if let Ok((x, y)) = hammer_efficiencies(a, b) {
            prop_assert!(all_finite(&[x, y]));
        }
        if let Ok(v) = hammer_fall_velocity(a, b) {
            prop_assert!(v.is_finite());
        }
        if let Ok(s) = spring_impact(a, b, c, d, flag, e) {
            prop_assert!(all_finite(&[s.f_max, s.a_max, s.x_b, s.t_b, s.omega, s.e_kin, s.cfe,
                s.v_contact, s.t_contact]));
            if let Ok((x, v, acc, force)) = s.state_at(f.abs()) {
                prop_assert!(all_finite(&[x, v, acc, force]));
            }
        }
    }
}

#[test]
fn falling_body_g_load_is_the_spring_force_over_its_weight() {
    let c = common::preset("spring-impact", "drop");
    let (m, k, h, g, g0): (f64, f64, f64, f64, f64) = (10.0, 20e3, 0.5, 9.81, 9.80665);
    // The classic drop-test load factor 1 + √(1 + 2kh/(mg)) in multiples of
    // the local weight m·g, here expressed in units of m·g₀.
    let expected = g / g0 * (1.0 + (1.0 + 2.0 * k * h / (m * g)).sqrt());
    let n_max = common::num(&c, "n_max");
    assert!(
        (n_max - expected).abs() < 1e-12 * expected,
        "{n_max} vs {expected}"
    );
    assert!((n_max - common::num(&c, "F_max") / (m * g0)).abs() < 1e-12 * n_max);
    // The deceleration is the spring force less the weight.
    assert!((common::num(&c, "a_max") - (n_max * g0 - g)).abs() < 1e-9);
    // Horizontal: the two would be the same number, so only a_max/g is shown.
    let horizontal = common::preset("spring-impact", "bumper-10kmh");
    assert!(horizontal.value("n_max").is_none());
}
