//! Chapter 5 of the book: response and damage of materials and components.
//! Book values from the chapter-5 rows (53–80) of shared/book/book-examples.md
//! with the tolerance their printed rounding implies; closed forms against
//! numerical integration; limiting cases.

use impacts_core::form::Outcome;
use impacts_core::model::OutValue;
use impacts_core::numerics::roots::brent;
use impacts_core::physics::bending::{BendingState, PlasticBeam, Section};
use impacts_core::physics::buckling::{clamped_pinned_root, deflected_stress, euler, Ends};
use impacts_core::physics::contact::{
    ball_on_beam, bending_compliance, contact_compliance, equivalent_modulus, hertz, peak_force,
    stored_energy, BallBeam, ContactError,
};
use impacts_core::physics::fracture::{crack, notch};

mod common;
use common::{assert_rounds, computed, num, preset, run, simpson, word};
use impacts_core::physics::materials::{material_tests, Law, MaterialError, Viscoelastic};
use impacts_core::physics::G_STANDARD;
use std::f64::consts::PI;

// ---------------------------------------------------------------- helpers

#[track_caller]
fn assert_rel(value: f64, expected: f64, rel: f64) {
    assert!(
        ((value - expected) / expected).abs() <= rel,
        "{value} differs from {expected} by more than {rel} relative"
    );
}

// ------------------------------------------------ 5.9 ball on a brittle beam

/// Example 1: steel ball D = 20 mm (ρ 7820 kg/m³) from h = 5 cm onto a glass
/// beam 10 × 3 × 100 mm.
fn example_1() -> BallBeam {
    BallBeam {
        m: 7820.0 * PI / 6.0 * 0.02f64.powi(3),
        v0: (2.0 * G_STANDARD * 0.05).sqrt(),
        r_ball: 0.01,
        e_ball: 210e9,
        mu_ball: 0.3,
        e_beam: 70e9,
        mu_beam: 0.25,
        b: 0.01,
        t: 0.003,
        l: 0.1,
        bending: true,
        g: G_STANDARD,
    }
}

#[test]
fn rows_56_70_example_1_glass_beam() {
    let b = example_1();
    assert_rounds(b.m * 1e3, "32.8"); // row 59
    let r = ball_on_beam(&b).unwrap();
    assert_rounds(r.c0 * 1e6, "13.2"); // row 56
    assert_rel(r.c_cont, 2.60486e-7, 1e-5); // row 57 (book 0.261e-6, errata C2)
    assert_rounds(r.z * 1e8, "1.5"); // row 58
    assert_rounds(r.e_imp * 1e3, "16.1"); // row 61
    assert_rounds(r.f, "49.2"); // row 62
    assert_rel(r.f, 49.18259, 2e-6);
    assert_rounds(r.f / r.f_static, "153"); // row 63: "about 150 times"
    assert_rounds(r.sigma_bend_static / 1e6, "0.54"); // row 64
    assert_rounds(r.sigma_bend / 1e6, "82.0"); // row 65
    assert_rounds(r.sigma_cont_static / 1e6, "20.9"); // row 66
    assert_rounds(r.contact.sigma_cont / 1e6, "111.9"); // row 67 (book 111.8, errata C2)
    assert_rel(r.contact.sigma_cont, 1.11929e8, 1e-5);
    assert_rounds(b.v0, "1.0"); // row 68
    assert_rounds(r.u_bend * 1e3, "16.0"); // row 69
    assert_rounds(r.u_cont * 1e3, "0.1"); // row 70
    assert_rel(r.u_cont, 6.879075e-5, 1e-5);
    // The energy balance (5.38) holds at the solution.
    assert_rel(r.u_bend + r.u_cont, r.e_imp, 1e-12);
}

#[test]
fn rows_71_78_example_2_corundum_particle() {
    let d: f64 = 1e-4;
    let m = PI * d.powi(3) * 4000.0 / 6.0;
    assert_rounds(m * 1e9, "2.094"); // row 71
    let p = BallBeam {
        m,
        v0: 1.0,
        r_ball: 1e-5,
        e_ball: 370e9,
        mu_ball: 0.25,
        bending: false,
        ..example_1()
    };
    let r = ball_on_beam(&p).unwrap();
    assert_rounds(r.e_imp * 1e9, "1.047"); // row 72
    assert_eq!(r.r_e, 1e-5); // row 73
    assert_rel(r.e_e, 6.278788e10, 1e-6); // row 74: book 67.7849 GPa is a misprint (A9)
    assert_rounds(r.c_cont * 1e6, "2.425"); // row 75
    assert_rounds(r.f, "0.016592"); // row 76
    assert_rounds(r.contact.p0 / 1e6, "5021"); // row 77 (book 5015)
    assert_rounds(r.contact.sigma_cont / 1e6, "836.8"); // row 78 (book 836)
                                                        // The misprinted E_e would give the C_cont the book does not use.
    assert_rounds(contact_compliance(1e-5, 67.7849e9) * 1e6, "2.305");
}

#[test]
fn example_presets_give_the_book_numbers() {
    let c = preset("ball-on-beam", "example-1");
    assert_rounds(num(&c, "F"), "49.2");
    assert_rounds(num(&c, "sigma_bend") / 1e6, "82.0");
    assert_rounds(num(&c, "sigma_cont") / 1e6, "111.9");
    assert_eq!(word(&c, "verdict"), "breaks-both");
    assert!(c
        .notes
        .iter()
        .any(|n| n.key == "ball-on-beam.note.book_example_1"));
    let c = preset("ball-on-beam", "example-2");
    assert_rounds(num(&c, "F"), "0.016592");
    assert_rounds(num(&c, "p0") / 1e6, "5021");
    assert_rounds(num(&c, "sigma_cont") / 1e6, "836.8");
    assert_rel(num(&c, "E_e"), 6.278788e10, 1e-6);
    assert!(c
        .notes
        .iter()
        .any(|n| n.key == "ball-on-beam.note.book_e_e"));
    assert!(c
        .notes
        .iter()
        .any(|n| n.key == "ball-on-beam.note.contact_only"));
    // The book's own rounded compliances give its printed force.
    let c = preset("ball-on-beam", "example-1-compliances");
    assert_rounds(num(&c, "F"), "49.2");
}

#[test]
fn book_formula_for_a_particle_is_the_contact_only_limit() {
    // Example 2 rearranges (5.35): F = [5 E/(2 C_cont)]^(3/5).
    let (e, c) = (1.047e-9, 2.425e-6);
    let f = peak_force(e, 0.0, c).unwrap();
    assert_rel(f, (5.0 * e / (2.0 * c)).powf(0.6), 1e-15);
    assert_rounds(f, "0.016592");
}

#[test]
fn extreme_compliance_ratios_tend_to_the_one_term_solutions() {
    let e: f64 = 0.016;
    let (c0, cc): (f64, f64) = (1.3e-5, 2.6e-7);
    let bend_only = (2.0 * e / c0).sqrt();
    let cont_only = (2.5 * e / cc).powf(0.6);
    assert_rel(peak_force(e, c0, 0.0).unwrap(), bend_only, 1e-15);
    assert_rel(peak_force(e, 0.0, cc).unwrap(), cont_only, 1e-15);
    // C0 → 0 and C_cont → 0 approach the limits continuously.
    for k in 1..=12 {
        let s = 10f64.powi(-k);
        let f = peak_force(e, c0 * s, cc).unwrap();
        assert!(f < cont_only && f > 0.0);
        assert_rel(stored_energy(c0 * s, cc, f), e, 1e-12);
        let g = peak_force(e, c0, cc * s).unwrap();
        assert!(g < bend_only);
        assert_rel(stored_energy(c0, cc * s, g), e, 1e-12);
    }
    assert_rel(peak_force(e, c0 * 1e-12, cc).unwrap(), cont_only, 1e-6);
    assert_rel(peak_force(e, c0, cc * 1e-12).unwrap(), bend_only, 1e-6);
    // Any compliance ratio: the balance is met to machine precision.
    for k in -20..=20 {
        let ratio = 10f64.powi(k);
        let f = peak_force(e, c0, cc * ratio).unwrap();
        assert_rel(stored_energy(c0, cc * ratio, f), e, 1e-12);
    }
    assert_eq!(peak_force(e, 0.0, 0.0), Err(ContactError::NoCompliance));
}

#[test]
fn hertz_pressure_is_the_mean_pressure_times_three_halves() {
    let (r_e, e_e) = (0.01, equivalent_modulus(70e9, 0.25, 210e9, 0.3));
    for f in [1e-3, 1.0, 49.2, 1e4] {
        let h = hertz(f, r_e, e_e, 0.25);
        assert_rel(h.p0, 1.5 * f / (PI * h.a * h.a), 1e-12);
        // Approach from the contact radius: y = a²/R_e = C_cont F^(2/3).
        assert_rel(
            h.a * h.a / r_e,
            contact_compliance(r_e, e_e) * f.powf(2.0 / 3.0),
            1e-12,
        );
        assert_rel(h.sigma_cont, h.p0 / 6.0, 1e-15);
    }
    // Bending: C0 = l³/(48 E J) of the Example 1 beam.
    assert_rel(
        bending_compliance(70e9, 0.01 * 0.003f64.powi(3) / 12.0, 0.1),
        1.322751e-5,
        1e-6,
    );
}

#[test]
fn zero_compliances_and_bad_inputs_are_messages() {
    let Outcome::Failed(e) = run(
        "ball-on-beam",
        &[("mode", "compliances"), ("C0", "0"), ("C_cont", "0")],
    ) else {
        panic!("both compliances zero must fail")
    };
    assert_eq!(e.input, Some("C_cont"));
    assert!(matches!(
        run("ball-on-beam", &[("mu_beam", "0.6")]),
        Outcome::Invalid(_)
    ));
}

// ------------------------------------------ 5.5 plastic bending, Table 5.1

/// ∫ g(z) w(z) dz over the depth, split at the section's kinks so that
/// Simpson converges fast even for the I-profile's steps.
fn over_section(s: &Section, g: impl Fn(f64) -> f64) -> f64 {
    let half = s.properties().z_max;
    let mut cuts = vec![-half, 0.0, half];
    if let Section::IBeam { h, t_f, .. } = *s {
        cuts.extend([-(0.5 * h - t_f), 0.5 * h - t_f]);
    }
    if let Section::Tube { d_in, .. } = *s {
        cuts.extend([-0.5 * d_in, 0.5 * d_in]);
    }
    cuts.sort_by(f64::total_cmp);
    cuts.windows(2)
        .filter(|w| w[1] > w[0])
        .map(|w| {
            // The width is read just inside the interval, so that a step
            // at its end belongs to it.
            let inside = |z: f64| z.clamp(w[0] + 1e-12 * half, w[1] - 1e-12 * half);
            simpson(|z| g(z) * s.width_at(inside(z)), w[0], w[1], 20_000)
        })
        .sum()
}

fn shapes() -> Vec<Section> {
    vec![
        Section::Rectangle { b: 0.02, h: 0.04 },
        Section::Circle { d: 0.04 },
        Section::Tube {
            d_out: 0.06,
            d_in: 0.05,
        },
        Section::Tube {
            d_out: 0.06,
            d_in: 0.0,
        },
        Section::IBeam {
            b: 0.1,
            h: 0.2,
            t_f: 0.0085,
            t_w: 0.0056,
        },
    ]
}

#[test]
fn rows_53_54_table_5_1_ratios() {
    let rect = Section::Rectangle { b: 0.01, h: 0.03 }.properties();
    assert_rel(rect.ratio(), 1.5, 1e-15); // row 53
    let circle = Section::Circle { d: 0.02 }.properties();
    assert_rounds(circle.ratio(), "1.698"); // row 54 (Z_pl = D³/6, errata B15)
    assert_rel(circle.ratio(), 32.0 / (6.0 * PI), 1e-15);
    let i = Section::IBeam {
        b: 0.1,
        h: 0.2,
        t_f: 0.0085,
        t_w: 0.0056,
    }
    .properties();
    assert!(
        (1.1..1.2).contains(&i.ratio()),
        "I-profile ≈ 1.15: {}",
        i.ratio()
    );
    let c = preset("section-moduli", "circle");
    assert_rounds(num(&c, "ratio"), "1.698");
    let c = preset("section-moduli", "rectangle");
    assert_rel(num(&c, "ratio"), 1.5, 1e-12);
}

#[test]
fn section_properties_match_numerical_integration_over_the_section() {
    for s in shapes() {
        let p = s.properties();
        let area = over_section(&s, |_| 1.0);
        let j = over_section(&s, |z| z * z);
        let z_pl = over_section(&s, f64::abs);
        assert_rel(area, p.area, 1e-6);
        assert_rel(j, p.j, 1e-6);
        assert_rel(z_pl, p.z_pl, 1e-6);
        assert_rel(p.z, p.j / p.z_max, 1e-15);
        // A fully plastic section always carries more than at first yield.
        assert!(p.ratio() > 1.0, "{s:?}");
    }
}

fn beam() -> PlasticBeam {
    PlasticBeam::new(0.02, 0.04, 235e6, 1.0).unwrap()
}

#[test]
fn elastic_plastic_moment_integrated_over_the_depth_matches_5_11() {
    let b = beam();
    assert_rel(b.m_m / b.m_k, 1.5, 1e-15);
    for k in 0..=20 {
        let m = b.m_k + (b.m_m - b.m_k) * k as f64 / 20.0 * 0.999;
        // M = ∫ σ(z) z b dz with the stress of Fig. 5.8-III, whose border
        // z_e comes from (5.11): the moment must come back.
        let z_e = b.z_e(m);
        let half = 0.5 * b.h;
        let back = 2.0
            * (simpson(|z| b.stress(m, z) * z * b.b, 0.0, z_e, 2000)
                + simpson(|z| b.stress(m, z) * z * b.b, z_e, half, 2000));
        assert_rel(back, m, 1e-9);
        // Force equilibrium: the stress has no resultant.
        let n = simpson(|z| b.stress(m, z), -half, half, 4000);
        assert!(n.abs() < 1e-6 * b.sigma_y * half);
    }
    // The residual stress is self-equilibrated and opposite at the surface.
    let m = 1600.0;
    let r = b.respond(m).unwrap().unwrap();
    assert!(r.sigma_res_surface < 0.0 && r.sigma_res_at_ze > 0.0);
    let res = |z: f64| b.stress(m, z) - b.fictive_stress(m, z);
    let half = 0.5 * b.h;
    let z_e = r.z_e;
    let moment = 2.0
        * (simpson(|z| res(z) * z * b.b, 0.0, z_e, 2000)
            + simpson(|z| res(z) * z * b.b, z_e, half, 2000));
    assert!(moment.abs() < 1e-9 * m, "residual moment {moment}");
    assert_rel(r.curvature_ratio, half / z_e, 1e-15);
}

#[test]
fn plastic_bending_states_and_the_hinge() {
    let b = beam();
    assert_eq!(b.state(0.5 * b.m_k), BendingState::Elastic);
    assert_eq!(b.state(1600.0), BendingState::ElasticPlastic);
    assert_eq!(b.state(b.m_m), BendingState::PlasticHinge);
    // Continuity at first yield: z_e = h/2, curvature ratio 1.
    let r = b.respond(b.m_k).unwrap().unwrap();
    assert_rel(r.z_e, 0.5 * b.h, 1e-12);
    assert_rel(r.curvature_ratio, 1.0, 1e-12);
    assert!(r.sigma_res_surface.abs() < 1e-6);
    assert_eq!(b.respond(b.m_m).unwrap(), None);
    // The calculator states the hinge and shows no numbers of a state that does not exist.
    let c = preset("plastic-bending", "state-4");
    assert_eq!(word(&c, "state"), "plastic-hinge");
    for id in [
        "z_e",
        "curvature_ratio",
        "sigma_res_surface",
        "sigma_res_at_ze",
    ] {
        assert!(c.value(id).is_none(), "{id} shown at the hinge");
    }
    assert!(c
        .notes
        .iter()
        .any(|n| n.key == "plastic-bending.note.hinge"));
    let c = preset("plastic-bending", "state-3");
    assert_eq!(word(&c, "state"), "elastic-plastic");
    assert_rel(num(&c, "ratio"), 1.5, 1e-12);
    assert_rel(num(&c, "F_K"), 4.0 * num(&c, "M_K"), 1e-12);
}

// --------------------------------------------------------- 5.6 buckling

#[test]
fn euler_factors_match_the_exact_characteristic_roots() {
    // First positive roots x = βl of the characteristic equations of the
    // Euler–Bernoulli bar; K = π/x.
    let root = |f: &dyn Fn(f64) -> f64, a: f64, b: f64| brent(f, a, b, 0.0, 200).unwrap();
    let pinned = root(&|x: f64| x.sin(), 3.0, 3.3);
    let clamped = root(&|x: f64| 2.0 * (1.0 - x.cos()) - x * x.sin(), 6.0, 6.5);
    let cantilever = root(&|x: f64| x.cos(), 1.0, 2.0);
    let propped = root(&|x: f64| x.tan() - x, 4.0, 4.6);
    for (ends, x) in [
        (Ends::PinnedPinned, pinned),
        (Ends::ClampedClamped, clamped),
        (Ends::ClampedFree, cantilever),
        (Ends::ClampedPinned, propped),
    ] {
        assert_rel(ends.factor(), PI / x, 1e-12);
    }
    assert_rel(clamped_pinned_root(), 4.493_409_457_909_064, 1e-14);
    assert_rounds(Ends::ClampedPinned.factor(), "0.6992");
    // Errata A7: E J = 2100 N·m², l = 1 m, checked by finite elements.
    let s = 1e-4;
    let j = 2100.0 / 210e9;
    for (ends, f) in [
        (Ends::PinnedPinned, 20726.17),
        (Ends::ClampedClamped, 82904.68),
        (Ends::ClampedFree, 5181.54),
        (Ends::ClampedPinned, 42400.53),
    ] {
        assert_rel(euler(210e9, j, s, 1.0, ends).unwrap().f_cr, f, 1e-6);
    }
}

#[test]
fn row_55_deflection_equal_to_the_diameter_gives_nine_times_the_stress() {
    let d: f64 = 0.02;
    let (s, z) = (PI * d * d / 4.0, PI * d.powi(3) / 32.0);
    let f = 1000.0;
    assert_rel(
        deflected_stress(f, s, z, d, Ends::PinnedPinned).unwrap() / (f / s),
        9.0,
        1e-12,
    );
    let c = preset("buckling", "round-bar");
    assert_rel(num(&c, "sigma_max_ratio"), 9.0, 1e-5);
    // σ_cr = π² E/λ² (5.19) and F_cr/S (5.18) agree.
    let lambda = num(&c, "slenderness");
    assert_rel(
        num(&c, "sigma_cr"),
        PI * PI * 210e9 / (lambda * lambda),
        1e-9,
    );
    // A 1 m bar of 20 mm: λ = 200, far above π√(E/σ_Y) ≈ 94: Euler holds.
    assert_rel(lambda, 200.0, 1e-5);
    assert_eq!(word(&c, "euler_valid"), "true");
    let c = computed("buckling", &[("l", "0.2 m")]);
    assert_eq!(word(&c, "euler_valid"), "false");
}

// --------------------------------------------- 5.2 stress–strain, tests

fn laws() -> Vec<Law> {
    vec![
        Law::Bilinear {
            e: 210e9,
            sigma_y: 235e6,
            e_pl: 2e9,
        },
        Law::Power {
            e: 210e9,
            sigma_y: 235e6,
            k: 2.4e-14,
            m: 4.5,
        },
        // A power law with a visible yield plateau up to ε = 1.4 %.
        Law::Power {
            e: 210e9,
            sigma_y: 235e6,
            k: 3e-13,
            m: 4.5,
        },
        Law::Ideal {
            e: 210e9,
            sigma_y: 235e6,
        },
    ]
}

#[test]
fn strain_energy_is_the_area_under_the_curve() {
    for law in laws() {
        let law = law.validated().unwrap();
        for eps in [0.0005, law.eps_y(), 0.003, 0.01, 0.05] {
            let p = law.at_strain(eps).unwrap();
            // Split at the kinks (yield, end of a plateau) for Simpson.
            let mut cuts = vec![0.0, eps];
            let plateau_end = law
                .strain(law.sigma_y() * (1.0 + 1e-12))
                .unwrap_or(law.eps_y());
            for k in [law.eps_y(), plateau_end] {
                if k < eps {
                    cuts.push(k);
                }
            }
            cuts.sort_by(f64::total_cmp);
            let area: f64 = cuts
                .windows(2)
                .filter(|w| w[1] > w[0])
                .map(|w| simpson(|x| law.stress(x), w[0], w[1], 4000))
                .sum();
            assert_rel(p.w, area, 1e-7);
            assert_rel(p.w_el + p.w_pl, p.w, 1e-12);
            assert!(p.w_pl >= 0.0);
            if eps <= law.eps_y() {
                assert!(p.w_pl < 1e-9 * p.w, "no plastic work while elastic");
            }
        }
    }
}

#[test]
fn stress_and_strain_are_inverse_and_ideal_has_no_point_above_yield() {
    for law in laws() {
        let law = law.validated().unwrap();
        for sigma in [100e6, 235e6, 260e6, 300e6] {
            if let Ok(eps) = law.strain(sigma) {
                assert_rel(law.stress(eps), sigma, 1e-9);
            }
        }
    }
    let ideal = Law::Ideal {
        e: 210e9,
        sigma_y: 235e6,
    };
    assert!(matches!(
        ideal.strain(300e6),
        Err(MaterialError::AboveYield { .. })
    ));
    let c = computed(
        "stress-strain",
        &[("model", "ideal"), ("given", "strain"), ("eps", "2 %")],
    );
    assert_rel(num(&c, "sigma"), 235e6, 1e-12);
    assert_rel(num(&c, "w"), 235e6 * (0.02 - 0.5 * 235e6 / 210e9), 1e-12);
    assert!(matches!(
        run(
            "stress-strain",
            &[
                ("model", "ideal"),
                ("given", "stress"),
                ("sigma", "300 MPa")
            ]
        ),
        Outcome::Failed(_)
    ));
    // A power law falling below the elastic line is refused.
    assert!(matches!(
        run("stress-strain", &[("model", "power"), ("K", "1e-15")]),
        Outcome::Failed(_)
    ));
}

#[test]
fn material_tests_and_the_demands_of_5_2() {
    let t = material_tests(0.05, 0.063, 78.54e-6, 35e-6, 150.0, 0.8e-4).unwrap();
    assert_rel(t.a, 0.26, 1e-12);
    assert_rel(t.z, 1.0 - 35.0 / 78.54, 1e-12);
    assert_rel(t.kc, 150.0 / 0.8e-4, 1e-12);
    let c = preset("material-tests", "s235");
    assert_eq!(word(&c, "ductility_ok"), "true");
    assert_eq!(word(&c, "strength_ok"), "true");
    assert_rel(num(&c, "KC") / 1e4, 187.5, 1e-12); // J/cm²
    let c = preset("material-tests", "brittle");
    assert_eq!(word(&c, "ductility_ok"), "false");
    assert_eq!(word(&c, "strength_ok"), "false");
    assert!(matches!(
        material_tests(0.05, 0.04, 1.0, 0.5, 1.0, 1.0),
        Err(MaterialError::Shorter { .. })
    ));
}

// ------------------------------------------------- 5.3 viscoelastic creep

fn bodies() -> Vec<Viscoelastic> {
    vec![
        Viscoelastic::Maxwell { e: 2e9, eta: 5e11 },
        Viscoelastic::KelvinVoigt { e: 2e9, eta: 5e11 },
        Viscoelastic::Sls {
            e: 2e9,
            e2: 1e9,
            eta: 5e11,
        },
        Viscoelastic::prony(0.5e-9, &[0.3e-9, 0.2e-9], &[10.0, 1000.0]).unwrap(),
    ]
}

#[test]
fn creep_limits_at_t_zero_and_infinity() {
    let sigma0 = 10e6;
    for b in bodies() {
        let hold = 1e12; // never unloaded within the times below
                         // t → 0: the instantaneous (spring) response only.
        let scale = sigma0 * b.compliance(1000.0);
        let early = b.creep_recovery(sigma0, hold, 1e-9);
        assert!(
            (early - sigma0 * b.instantaneous()).abs() <= 1e-9 * scale,
            "{b:?}: {early}"
        );
        match b.long_time() {
            // t → ∞: every retarded element has crept fully.
            Some(j) => assert_rel(b.creep_recovery(sigma0, hold, 1e7), sigma0 * j, 1e-12),
            // Maxwell: flows at the constant rate σ0/η.
            None => {
                let Viscoelastic::Maxwell { eta, .. } = b else {
                    unreachable!()
                };
                let rate = (b.compliance(2e6) - b.compliance(1e6)) / 1e6;
                assert_rel(rate, 1.0 / eta, 1e-9);
            }
        }
    }
    let instantaneous: Vec<f64> = bodies().iter().map(Viscoelastic::instantaneous).collect();
    assert_eq!(instantaneous[1], 0.0, "Kelvin–Voigt starts from zero");
    assert_rel(instantaneous[0], 0.5e-9, 1e-12);
    assert_rel(instantaneous[2], 0.5e-9, 1e-12);
}

#[test]
fn recovery_after_unloading() {
    let (sigma0, hold) = (10e6, 1000.0);
    for b in bodies() {
        // The instantaneous part springs back at the unloading.
        let before = sigma0 * b.compliance(hold);
        let after = b.creep_recovery(sigma0, hold, hold);
        assert!(
            (before - after - sigma0 * b.instantaneous()).abs() <= 1e-12 * before,
            "{b:?}"
        );
        // Long after: only the Maxwell flow σ0 t_h/η remains.
        let late = b.creep_recovery(sigma0, hold, 1e8);
        match b {
            Viscoelastic::Maxwell { eta, .. } => assert_rel(late, sigma0 * hold / eta, 1e-6),
            _ => assert!(late.abs() < 1e-12),
        }
    }
    // The book's form (5.8) C0' + Σ Cj' e^(−t/τj) with C0' = C0 + ΣCj, Cj' = −Cj.
    let b = &bodies()[3];
    for t in [0.0, 5.0, 100.0, 3000.0] {
        let book =
            (0.5e-9 + 0.5e-9) - 0.3e-9 * (-t / 10.0f64).exp() - 0.2e-9 * (-t / 1000.0f64).exp();
        assert_rel(b.compliance(t), book, 1e-12);
    }
    assert!(matches!(
        Viscoelastic::prony(0.0, &[1.0], &[1.0, 2.0]),
        Err(MaterialError::PronyLengths { c: 1, tau: 2 })
    ));
    let c = computed("viscoelastic", &[("model", "maxwell")]);
    assert!(c.value("eps_inf").is_none());
    assert!(c
        .notes
        .iter()
        .any(|n| n.key == "viscoelastic.note.maxwell_unbounded"));
}

// ------------------------------------------------ 5.7–5.8 notches, cracks

#[test]
fn notch_lowers_the_strength_alpha_times() {
    let n = notch(3.0, 40e6, 100e6).unwrap();
    assert_rel(n.sigma_max, 120e6, 1e-15);
    assert_rel(n.sigma_nom_fail, 100e6 / 3.0, 1e-15);
    assert!(notch(0.5, 40e6, 100e6).is_err());
    let c = preset("notch", "hole");
    assert_eq!(word(&c, "fails"), "true");
}

#[test]
fn fracture_criteria_are_consistent() {
    let c = crack(30e6, 1.98, 200e6, 0.005, 210e9, 0.3).unwrap();
    assert_rel(c.k_i, 200e6 * 1.98 * 0.005f64.sqrt(), 1e-15);
    // At σ_cr the crack l is critical, and at l_cr the stress σ is.
    let at_sigma_cr = crack(30e6, 1.98, c.sigma_cr, 0.005, 210e9, 0.3).unwrap();
    assert_rel(at_sigma_cr.k_i, 30e6, 1e-12);
    let at_l_cr = crack(30e6, 1.98, 200e6, c.l_cr, 210e9, 0.3).unwrap();
    assert_rel(at_l_cr.k_i, 30e6, 1e-12);
    assert_rel(c.safety_factor, 30e6 / c.k_i, 1e-15);
    assert_eq!(c.fails, c.k_i >= 30e6);
    // G_I/G_C = (K_I/K_C)²: both approaches agree (5.26)–(5.27).
    assert_rel(c.g_i / c.g_c, (c.k_i / 30e6).powi(2), 1e-12);
}

#[test]
fn rows_79_80_table_5_2_fracture_energies_from_5_27() {
    let g = |k: f64, e: f64, nu: f64| crack(k, 1.0, 1.0, 1.0, e, nu).unwrap().g_c;
    // Glass 0.6–1.0 MPa√m, E = 70 GPa, ν = 0.22: 4.894–13.59 J/m².
    assert_rounds(g(0.6e6, 70e9, 0.22), "4.894");
    assert_rounds(g(1.0e6, 70e9, 0.22), "13.59");
    // Steel 30–140 MPa√m, E = 210 GPa, ν = 0.3: 3900–84 930 J/m².
    assert_rounds(g(30e6, 210e9, 0.3), "3900");
    assert_rel(g(140e6, 210e9, 0.3), 8.493e4, 1e-4);
    for id in ["steel", "cast-iron", "ceramics", "glass", "epoxy"] {
        let c = preset("fracture", id);
        assert!(num(&c, "K_I") > 0.0 && num(&c, "G_C") > 0.0, "{id}");
    }
}

/// The buckled shapes w(βx) of the four bars (each solves w'''' + w'' = 0 in
/// βx with its end conditions), sampled: the largest |w''| over the largest
/// |w| is the moment factor c of M_max = c F w_max, as F = β² E J.
#[test]
fn bending_moment_of_a_buckled_bar_follows_its_mode_shape() {
    let beta_l = clamped_pinned_root();
    type Shape = fn(f64, f64) -> (f64, f64);
    let shapes: [(Ends, f64, Shape); 4] = [
        (Ends::PinnedPinned, PI, |x, _| (x.sin(), -x.sin())),
        (Ends::ClampedClamped, 2.0 * PI, |x, _| {
            (1.0 - x.cos(), x.cos())
        }),
        (Ends::ClampedFree, PI / 2.0, |x, _| (1.0 - x.cos(), x.cos())),
        (Ends::ClampedPinned, beta_l, |x, bl| {
            (bl * (1.0 - x.cos()) - x + x.sin(), bl * x.cos() - x.sin())
        }),
    ];
    for (ends, span, shape) in shapes {
        let (mut w_max, mut curvature_max) = (0.0f64, 0.0f64);
        for i in 0..=100_000 {
            let (w, w2) = shape(span * f64::from(i) / 100_000.0, beta_l);
            w_max = w_max.max(w.abs());
            curvature_max = curvature_max.max(w2.abs());
        }
        assert_rel(ends.moment_factor(), curvature_max / w_max, 1e-8);
    }
    // A round bar deflected by its diameter: 1 + 8c times the compression.
    let c = computed("buckling", &[("ends", "clamped-clamped")]);
    assert_rel(num(&c, "sigma_max_ratio"), 5.0, 1e-5);
    let c = computed("buckling", &[("ends", "clamped-pinned")]);
    assert_rel(num(&c, "sigma_max_ratio"), 1.0 + 8.0 * 0.732644, 1e-5);
}

/// A limit met exactly counts as met, though floating point lands a hair below it.
#[test]
fn flags_at_their_limit_hold() {
    let c = computed("material-tests", &[("L0", "40 mm"), ("Lu", "46 mm")]);
    let (l0, lu) = (std::hint::black_box(0.04), std::hint::black_box(0.046));
    assert!((lu - l0) / l0 < 0.15, "the case must round below");
    assert_eq!(c.value("ductility_ok"), Some(&OutValue::Bool(true)));
    let c = computed(
        "notch",
        &[
            ("alpha", "2.3"),
            ("sigma_nom", "100 MPa"),
            ("sigma_p", "230 MPa"),
        ],
    );
    assert_eq!(c.value("fails"), Some(&OutValue::Bool(true)));
}

/// Beyond yield no law may rise more steeply than the elastic line: the
/// permanent strain ε − σ/E would shrink as the load grows.
#[test]
fn hardening_steeper_than_elastic_is_refused() {
    let bilinear = run(
        "stress-strain",
        &[("model", "bilinear"), ("E_pl", "300 GPa")],
    );
    assert!(bilinear.error_for("E_pl").is_some(), "{bilinear:?}");
    let power = run(
        "stress-strain",
        &[("model", "power"), ("K", "1e-4"), ("m", "0.5")],
    );
    assert!(power.error_for("m").is_some(), "{power:?}");
    // Just below E the bilinear law still computes, with a plastic part.
    let c = computed(
        "stress-strain",
        &[("model", "bilinear"), ("E_pl", "200 GPa")],
    );
    assert!(num(&c, "w_pl") > 0.0);
}

#[test]
fn ductility_demand_is_on_the_proportional_bar_and_strength_above_yield() {
    let has_note = |l0: &str, lu: &str| {
        computed("material-tests", &[("L0", l0), ("Lu", lu)])
            .notes
            .iter()
            .any(|n| n.key == "material-tests.note.not_proportional")
    };
    // S0 = 78.54 mm² (10 mm diameter): L0 = 5.65 √S0 = 50.07 mm.
    assert!(!has_note("50 mm", "63 mm"));
    assert!(has_note("100 mm", "116 mm"));
    let weaker = run("material-tests", &[("sigma_p", "200 MPa")]);
    assert!(weaker.error_for("sigma_p").is_some(), "{weaker:?}");
}

// ------------------------------------ 5.8 the energy criterion and Γ·S

/// Table 5.2 against (5.27) (book-examples #79): glass, E = 70 GPa, ν = 0.22,
/// K_IC 0.6–1.0 MPa√m gives G_C 4.894–13.59 J/m²; the fracture energy as
/// the input gives the toughness back.
#[test]
fn fracture_energy_and_toughness_are_one_criterion() {
    for (k_c, g_c) in [("0.6", "4.894"), ("1.0", "13.59")] {
        let by_toughness = computed(
            "fracture",
            &[
                ("K_C", &format!("{k_c} MPa·√m")),
                ("E", "70 GPa"),
                ("nu", "0.22"),
            ],
        );
        let g = num(&by_toughness, "G_C");
        assert_rounds(g, g_c);
        let by_energy = computed(
            "fracture",
            &[
                ("toughness", "Gamma"),
                ("Gamma", &format!("{g}")),
                ("E", "70 GPa"),
                ("nu", "0.22"),
            ],
        );
        assert_rel(
            num(&by_energy, "K_C_of_Gamma"),
            k_c.parse::<f64>().unwrap() * 1e6,
            1e-12,
        );
        assert_rel(num(&by_energy, "G_C"), g, 1e-15);
        // The same verdict from K (5.23) and from G (5.26), in both modes.
        for c in [&by_toughness, &by_energy] {
            assert_eq!(word(c, "fails"), word(c, "fails_energy"));
        }
    }
    // Γ below G_I: the crack runs by (5.26); above: it does not.
    let g_i = num(&computed("fracture", &[]), "G_I");
    for (gamma, fails) in [(0.9 * g_i, "true"), (1.1 * g_i, "false")] {
        let c = computed(
            "fracture",
            &[("toughness", "Gamma"), ("Gamma", &format!("{gamma}"))],
        );
        assert_eq!(word(&c, "fails_energy"), fails, "Γ = {gamma}");
    }
}

/// Sec. 5.8: complete fracture needs W > Γ·S; the energy makes at most W/Γ
/// of crack area.
#[test]
fn an_impact_breaks_a_brittle_body_through_only_above_gamma_s() {
    let glass = preset("fracture", "glass-pane");
    assert_rel(num(&glass, "W_fracture"), 8.0 * 4e-4, 1e-12);
    assert_eq!(word(&glass, "breaks_through"), "energy-suffices");
    assert_rel(num(&glass, "A_max"), 0.25 / 8.0, 1e-12);
    let bar = preset("fracture", "steel-bar");
    assert_rel(num(&bar, "W_fracture"), 20_000.0 * 50e-4, 1e-12);
    assert_eq!(word(&bar, "breaks_through"), "energy-short");
    // The bound is sharp: just above and just below Γ·S.
    for (w, verdict) in [
        ("100.001 J", "energy-suffices"),
        ("99.999 J", "energy-short"),
    ] {
        let c = computed(
            "fracture",
            &[
                ("toughness", "Gamma"),
                ("Gamma", "20000"),
                ("S", "50 cm²"),
                ("W_imp", w),
            ],
        );
        assert_eq!(word(&c, "breaks_through"), verdict, "{w}");
    }
    // With K_C given, Γ is its G_C of (5.27).
    let c = computed("fracture", &[("S", "10 cm²")]);
    assert_rel(num(&c, "W_fracture"), num(&c, "G_C") * 1e-3, 1e-12);
    assert!(matches!(
        run("fracture", &[("toughness", "Gamma"), ("Gamma", "-3")]),
        Outcome::Invalid(_)
    ));
}
