//! Sec. 5.3: creep and recovery of viscoelastic bodies under a stress step
//! that is held and then removed (Fig. 5.5, Eq. (5.8)).

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, OutValue, Output, Preset, Values};
use crate::physics::materials::Viscoelastic;
use crate::plot::{Axis, Cursor, Marker, Plot, Series};
use crate::units::Quantity;

const SPRING_DASHPOT: &[&str] = &["maxwell", "kelvin-voigt", "sls"];
const PRONY: &[&str] = &["prony"];

pub static CALCULATOR: Calculator = Calculator {
    id: "viscoelastic",
    chapter: 5,
    section: "5.3",
    formulas: r#"
()     [model = maxwell|kelvin-voigt] "Maxwell:" `J(t)`[GPa⁻¹] = 1/E + t/eta when model = maxwell
       ; "Kelvin–Voigt:" `J(t)`[GPa⁻¹] = 1/E*(1 - exp(-t/`τ`)) when model = kelvin-voigt
       ; `τ`[s] = eta/E; eps_at = sigma0*`J(t)` if t < t_hold
()     [model = sls] "SLS:" `J(t)`[GPa⁻¹] = 1/E + 1/E2*(1 - exp(-t/`τ`)); `τ`[s] = eta/E2
       ; eps_at = sigma0*`J(t)` if t < t_hold
(5.8*) [model = prony] eps_at = sigma0*(C0 + sum(C_list*(1 - exp(-t/tau_list)))) if t < t_hold
()     "unloaded at tₕ:" epsilon(t) = sigma0*(J(t) - J(t - t_hold)) ! plot
"#,
    inputs: &[
        Input::choice("model", &["maxwell", "kelvin-voigt", "sls", "prony"], "sls"),
        Input::number("E", "E", Quantity::Pressure, "2000", "MPa").positive().when("model", SPRING_DASHPOT),
        Input::number("E2", "E_2", Quantity::Pressure, "1000", "MPa").positive().when("model", &["sls"]),
        Input::number("eta", "η", Quantity::Viscosity, "500", "GPa·s").positive().when("model", SPRING_DASHPOT),
        Input::number("C0", "C_0", Quantity::CreepCompliance, "0.5", "GPa⁻¹").non_negative().when("model", PRONY),
        Input::positive_list("C_list", "C_j", Quantity::CreepCompliance, "0.3, 0.2", "GPa⁻¹").when("model", PRONY),
        Input::positive_list("tau_list", "τ_j", Quantity::Time, "10, 1000", "s").when("model", PRONY),
        Input::number("sigma0", "σ_0", Quantity::Pressure, "10", "MPa").positive(),
        Input::number("t_hold", "t_h", Quantity::Time, "1000", "s").positive(),
        Input::number("t_end", "t_end", Quantity::Time, "3000", "s").positive(),
        Input::number("t", "t", Quantity::Time, "500", "s").non_negative(),
    ],
    outputs: &[
        Output::number("eps_at", "ε(t)", Quantity::Dimensionless, "%"),
        Output::number("eps_0", "ε_0", Quantity::Dimensionless, "%"),
        Output::number("eps_inf", "ε_∞", Quantity::Dimensionless, "%"),
        Output::number("eps_hold", "ε(t_h)", Quantity::Dimensionless, "%"),
        Output::number("eps_residual", "ε(t_end)", Quantity::Dimensionless, "%"),
        Output::list("tau", "τ", Quantity::Time, "s"),
    ],
    plots: &["creep"],
    presets: &[
        Preset { id: "maxwell", values: "model=maxwell&E=2000 MPa&eta=500 GPa·s&sigma0=10 MPa&t_hold=1000 s&t_end=3000 s&t=500 s" },
        Preset { id: "kelvin-voigt", values: "model=kelvin-voigt&E=2000 MPa&eta=500 GPa·s&sigma0=10 MPa&t_hold=1000 s&t_end=3000 s&t=500 s" },
        Preset { id: "sls", values: "model=sls&E=2000 MPa&E2=1000 MPa&eta=500 GPa·s&sigma0=10 MPa&t_hold=1000 s&t_end=3000 s&t=500 s" },
        Preset { id: "prony", values: "model=prony&C0=0.5 GPa⁻¹&C_list=0.3, 0.2&tau_list=10, 1000&sigma0=10 MPa&t_hold=2000 s&t_end=5000 s&t=100 s" },
    ],
    compute,
};

fn body(values: &Values) -> Result<Viscoelastic, CalcError> {
    Ok(match values.choice("model")? {
        "maxwell" => Viscoelastic::Maxwell {
            e: values.num("E")?,
            eta: values.num("eta")?,
        },
        "kelvin-voigt" => Viscoelastic::KelvinVoigt {
            e: values.num("E")?,
            eta: values.num("eta")?,
        },
        "prony" => Viscoelastic::prony(
            values.num("C0")?,
            values.list("C_list")?,
            values.list("tau_list")?,
        )?,
        _ => Viscoelastic::Sls {
            e: values.num("E")?,
            e2: values.num("E2")?,
            eta: values.num("eta")?,
        },
    }
    .validated()?)
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let b = body(values)?;
    let sigma0 = values.num("sigma0")?;
    let (t_hold, t_end, probe) = (
        values.num("t_hold")?,
        values.num("t_end")?,
        values.num("t")?,
    );
    let eps = |t: f64| b.creep_recovery(sigma0, t_hold, t);
    let mut out = Computed::default();
    out.num("eps_at", eps(probe))
        .num("eps_0", sigma0 * b.instantaneous());
    match b.long_time() {
        Some(j) => {
            out.num("eps_inf", sigma0 * j);
        }
        None => {
            out.note(key::NOTE_MAXWELL_UNBOUNDED, vec![]);
        }
    }
    // Just before the unloading: the largest strain of the creep phase.
    out.num("eps_hold", sigma0 * b.compliance(t_hold))
        .num("eps_residual", eps(t_end));
    out.values.push(("tau", OutValue::List(b.times())));
    let representable = out.values.iter().all(|(_, v)| match v {
        OutValue::Number(x) => x.is_finite(),
        OutValue::List(xs) => xs.iter().all(|x| x.is_finite()),
        _ => true,
    });
    if !representable {
        return Err(CalcError::new(
            None,
            crate::message::Message::key(crate::physics::key::NOT_REPRESENTABLE),
        ));
    }

    if !values.wants_plots() {
        return Ok(out);
    }
    // The creep curve, the jump down at unloading and the recovery.
    let n = 240;
    let mut load: Vec<(f64, f64)> = Vec::new();
    let mut recovery: Vec<(f64, f64)> = Vec::new();
    let span = t_end.max(probe);
    for i in 0..=n {
        let t = span * i as f64 / n as f64;
        if t < t_hold {
            load.push((t, eps(t)));
        } else {
            recovery.push((t, eps(t)));
        }
    }
    if t_hold <= span {
        load.push((t_hold, sigma0 * b.compliance(t_hold)));
        recovery.insert(0, (t_hold, eps(t_hold)));
    }
    let mut series = vec![Series::new(Label::key(key::LEGEND_UNDER_LOAD), load, 0).strong()];
    if recovery.len() > 1 {
        series.push(Series::new(Label::key(key::LEGEND_UNLOADED), recovery, 1));
    }
    out.plots.push(Plot {
        series,
        markers: vec![Marker {
            x: probe,
            y: eps(probe),
            label: "ε(t)".into(),
        }],
        cursor: Some(Cursor {
            x: probe,
            input: "t",
        }),
        ..Plot::new(
            "creep",
            Axis::new("t", Quantity::Time),
            Axis::new("ε", Quantity::Dimensionless).unit("%"),
        )
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_UNDER_LOAD = "viscoelastic.legend.under_load",
        LEGEND_UNLOADED = "viscoelastic.legend.unloaded",
        NOTE_MAXWELL_UNBOUNDED = "viscoelastic.note.maxwell_unbounded",
    }
}
