//! The presenter writes every kind of result, message and label the same way
//! on every surface, in both languages: Czech with a decimal comma and `;`
//! between list items, units after values, "—" for an absent value.

use impacts::i18n::{set_language, Lang};
use impacts::present::{
    arg, data_number, field_number, input_value, label, message, message_number, number,
    output_value, output_with_unit, quantity, sentence,
};
use impacts_core::calculators::find;
use impacts_core::form::FieldState;
use impacts_core::message::{message, Key, Label, Message, MessageArg};
use impacts_core::model::{Calculator, Input, OutValue, Output};
use impacts_core::units::{measure, Quantity};

fn calc(id: &str) -> &'static Calculator {
    find(id).unwrap_or_else(|| panic!("no calculator {id}"))
}

fn output(calc: &Calculator, id: &str) -> &'static Output {
    let calc = find(calc.id).unwrap();
    calc.outputs.iter().find(|o| o.id == id).unwrap()
}

fn input(calc: &Calculator, id: &str) -> &'static Input {
    let calc = find(calc.id).unwrap();
    calc.inputs.iter().find(|i| i.id == id).unwrap()
}

/// `f` in each language: (English, Czech).
fn both<T>(f: impl Fn() -> T) -> (T, T) {
    set_language(Lang::En);
    let en = f();
    set_language(Lang::Cs);
    let cs = f();
    set_language(Lang::En);
    (en, cs)
}

#[test]
fn numbers_take_the_language_s_decimal_mark() {
    assert_eq!(
        both(|| number(0.12422, 4)),
        ("0.1242".into(), "0,1242".into())
    );
    assert_eq!(both(|| number(-3.0, 4)), ("−3.000".into(), "−3,000".into()));
    assert_eq!(
        both(|| number(1.5e-6, 4)),
        ("1.500 × 10⁻⁶".into(), "1,500 × 10⁻⁶".into())
    );
    // Numbers of five and more digits: as many digits as are significant,
    // and no mark at all where they are whole.
    assert_eq!(
        both(|| number(62113.3, 4)),
        ("62110".into(), "62110".into())
    );
    assert_eq!(both(|| number(1234.6, 4)), ("1235".into(), "1235".into()));
    assert_eq!(
        both(|| number(2.5e9, 4)),
        ("2.500 × 10⁹".into(), "2,500 × 10⁹".into())
    );
    assert_eq!(
        both(|| field_number(10.0 / 3.6)),
        ("2.77777777778".into(), "2,77777777778".into())
    );
    assert_eq!(
        both(|| data_number(0.001)),
        ("0.001".into(), "0,001".into())
    );
    assert_eq!(
        both(|| message_number(83333.33)),
        ("83333".into(), "83333".into())
    );
    assert_eq!(
        both(|| message_number(0.09645061728395061)),
        ("0.09645".into(), "0,09645".into())
    );
}

#[test]
fn quantities_are_written_in_their_unit() {
    assert_eq!(
        both(|| quantity(62113.3, Quantity::Force, "kN")),
        ("62.11 kN".into(), "62,11 kN".into())
    );
    // A ratio has no unit; standard gravity is shown g₀.
    assert_eq!(
        both(|| quantity(0.5, Quantity::Dimensionless, "")),
        ("0.5000".into(), "0,5000".into())
    );
    assert_eq!(
        both(|| quantity(2.0 * 9.80665, Quantity::Acceleration, "g")),
        ("2.000 g₀".into(), "2,000 g₀".into())
    );
    assert_eq!(
        both(|| arg(&measure(0.0025, Quantity::Length, "mm"))),
        ("2.500 mm".into(), "2,500 mm".into())
    );
}

#[test]
fn every_result_kind_is_written_in_both_languages() {
    let bar = calc("bar-impact");
    let sigma = output(bar, "sigma0");
    assert_eq!(
        both(|| output_value(bar, sigma, &OutValue::Number(40.6e6), "MPa")),
        ("40.60".into(), "40,60".into())
    );
    assert_eq!(
        both(|| output_with_unit(bar, sigma, &OutValue::Number(40.6e6), "MPa")),
        ("40.60 MPa".into(), "40,60 MPa".into())
    );
    // Absent: the value applies but has none.
    assert_eq!(
        both(|| output_with_unit(bar, sigma, &OutValue::Absent, "MPa")),
        ("—".into(), "—".into())
    );
    // Lists: `, ` in English, `; ` where the comma is the decimal mark.
    let modes = calc("modes");
    let omegas = output(modes, "omegas");
    assert_eq!(
        both(|| output_with_unit(modes, omegas, &OutValue::List(vec![1.5, 22.25]), "rad/s")),
        ("1.500, 22.25 rad/s".into(), "1,500; 22,25 rad/s".into())
    );
    // Yes/no and words.
    let shock = calc("hydraulic-shock");
    let sudden = output(shock, "sudden");
    let (yes_en, yes_cs) = both(|| output_value(shock, sudden, &OutValue::Bool(true), ""));
    assert_eq!(yes_en, "yes");
    assert_ne!(yes_cs, yes_en);
    // Tables: numbers in cells take the decimal mark too.
    let table = OutValue::Table(vec![
        vec![MessageArg::Name("i"), MessageArg::Text("φ₁".into())],
        vec![MessageArg::Count(1), MessageArg::ratio(0.6124)],
    ]);
    let shapes = output(modes, "shapes");
    assert_eq!(
        both(|| output_value(modes, shapes, &table, "")),
        ("i φ₁, 1 0.6124".into(), "i φ₁; 1 0,6124".into())
    );
}

#[test]
fn inputs_are_written_with_their_unit_as_typed() {
    let bar = calc("bar-impact");
    let mass = input(bar, "M");
    let typed = |text: &str, unit: &'static str| FieldState {
        text: text.into(),
        unit,
        massive: false,
    };
    // A Czech decimal comma is a number, not a unit: the unit follows it.
    set_language(Lang::Cs);
    assert_eq!(input_value(bar, mass, &typed("3,925", "kg")), "3,925 kg");
    assert_eq!(input_value(bar, mass, &typed("3,925 t", "kg")), "3,925 t");
    set_language(Lang::En);
    assert_eq!(input_value(bar, mass, &typed("3.925", "kg")), "3.925 kg");
    let massive = FieldState {
        massive: true,
        ..typed("1", "kg")
    };
    assert_eq!(input_value(bar, mass, &massive), "∞");
}

#[test]
fn messages_and_labels_are_written_in_both_languages() {
    let bound = message!(
        Key::declared("error.min_inclusive"),
        measure(0.5e-3, Quantity::Length, "mm")
    );
    assert_eq!(
        both(|| sentence(&bound)),
        (
            "Must be at least 0.5000 mm.".into(),
            "Musí být alespoň 0,5000 mm.".into()
        )
    );
    let nested = message!(
        Key::declared("error.list_item"),
        2usize,
        MessageArg::sentence(Message::key(Key::declared("error.not_positive")))
    );
    assert_eq!(
        both(|| sentence(&nested)).0,
        "Value 2: Must be greater than zero."
    );
    let legend = Label::Text(message!(Key::declared("legend.equals"), "δ", 0.25));
    assert_eq!(
        both(|| label(&legend)),
        ("δ = 0.25".into(), "δ = 0,25".into())
    );
    assert_eq!(label(&Label::from("x(t)")), "x(t)");
    let (en, cs) = both(|| message(&Message::key(Key::declared("legend.stop"))));
    assert_eq!(en, "stop");
    assert_ne!(cs, en);
}
