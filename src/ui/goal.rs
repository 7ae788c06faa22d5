//! The "Design by target" panel of every calculator page: a numeric result,
//! a requirement (equal to, at most, at least) and a target with its unit,
//! one numeric input to vary and its range. It lists the values found, each
//! with a button that applies it, and for an inequality the intervals where
//! it holds, and plots the result over the range with the target and the
//! values found (`canvas[data-plot="goal"]`). The search is the core's
//! ([`impacts_core::goal`]). In the URL: `goal=<result>&goal_target=<value>&
//! goal_op=eq|le|ge&goal_vary=<input>&goal_from=<value>&goal_to=<value>&
//! goal_scale=lin|log`.

use leptos::prelude::*;
use leptos::tachys::view::any_view::AnyView;

use impacts_core::decimal::shortest_scientific;
use impacts_core::explore::{sweepable_inputs, Scale};
use impacts_core::form::{
    collect_values_with, is_active, quantity_query_value, validate_number, validate_with,
    FieldState, Outcome,
};
use impacts_core::goal::{
    auto_scale, default_range, input_of, output_of, quantity_of, samples, search, target_of,
    targetable_outputs, Found, Goal, Requirement,
};
use impacts_core::message::{message, Key, Label, Message, MessageArg};
use impacts_core::model::{Calculator, Input, OutValue, Value, Values};
use impacts_core::plot::{Axis, Marker, Plot, Series};
use impacts_core::query::{
    pair, parse_query, GOAL, GOAL_FROM, GOAL_OP, GOAL_SCALE, GOAL_TARGET, GOAL_TO, GOAL_VARY,
};
use impacts_core::units::{
    format_plain, measure, parse_quantity_with, round_sig, typed_unit_with, Quantity,
};

use crate::i18n::decimal_mark;
use crate::present::{
    field_number, input_name, localise, message as message_text, output_name, quantity, text,
    text_with, unit_label,
};
use crate::ui::panel::{limit_messages, panel_text, select_field, text_field, PanelCanvas};
use crate::ui::state::{replace_page_params, Fields};
use crate::ui::sweep::key as sweep_key;

const PARAMS: [&str; 7] = [
    GOAL,
    GOAL_TARGET,
    GOAL_OP,
    GOAL_VARY,
    GOAL_FROM,
    GOAL_TO,
    GOAL_SCALE,
];

/// What the panel asks for, as typed (numbers in the page's decimal mark; a
/// bare number in the unit shown beside its field) or as the URL says.
#[derive(Debug, Clone, PartialEq, Default)]
struct Spec {
    output: String,
    target: String,
    /// `eq`, `le`, `ge`; empty: `eq`.
    op: String,
    vary: String,
    from: String,
    to: String,
    /// `lin`, `log`; empty: linear, or logarithmic beyond a decade.
    scale: String,
}

fn spec_from_query(calc: &'static Calculator, search: &str) -> Spec {
    let pairs = parse_query(search);
    let get = |key: &str| {
        pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.trim().to_string())
            .unwrap_or_default()
    };
    let output = get(GOAL);
    let vary = get(GOAL_VARY);
    let text_of = |quantity: Option<Quantity>, raw: String| match quantity {
        Some(q) if !raw.is_empty() => localise(&panel_text(q, &raw)),
        _ => raw,
    };
    let vary_quantity = input_of(calc, &vary).ok().and_then(Input::quantity);
    Spec {
        target: text_of(
            output_of(calc, &output).ok().map(quantity_of),
            get(GOAL_TARGET),
        ),
        output,
        // `eq` is the default, shown as such.
        op: Some(get(GOAL_OP))
            .filter(|op| op != "eq")
            .unwrap_or_default(),
        from: text_of(vary_quantity, get(GOAL_FROM)),
        to: text_of(vary_quantity, get(GOAL_TO)),
        vary,
        scale: get(GOAL_SCALE),
    }
}

/// The unit shown beside the target (the result's unit in the results
/// table) and beside the range (the varied field's unit).
#[derive(Clone, Copy)]
struct Units {
    output: &'static str,
    input: &'static str,
}

/// A search ready to run: what depends on the inputs is only the other
/// inputs, so that moving the varied one does not search again.
struct Ready {
    goal: Goal,
    xs: Vec<f64>,
    scale: Scale,
    values: Values,
    units: (&'static str, &'static str),
    /// The unit the target is written in: the one typed with it (`10 g`),
    /// else the result's.
    target_unit: &'static str,
}

impl PartialEq for Ready {
    fn eq(&self, other: &Ready) -> bool {
        self.goal.output.id == other.goal.output.id
            && self.goal.input.id == other.goal.input.id
            && self.goal.requirement == other.goal.requirement
            && self.goal.target == other.goal.target
            && self.xs == other.xs
            && self.scale == other.scale
            && self.values == other.values
            && self.units == other.units
            && self.target_unit == other.target_unit
    }
}

/// A word of the link that is none of `allowed`.
fn bad_word(param: &'static str, word: &str, allowed: &'static str) -> Message {
    message!(key::GOAL_ERROR_WORD, param, word.to_string(), allowed)
}

/// Reads the panel into a search, or says why it cannot run.
fn ready(
    calc: &'static Calculator,
    spec: &Spec,
    states: &[FieldState],
    units: Units,
) -> Option<Result<Ready, Message>> {
    if spec.output.is_empty() {
        return None;
    }
    Some(prepare(calc, spec, states, units))
}

fn prepare(
    calc: &'static Calculator,
    spec: &Spec,
    states: &[FieldState],
    units: Units,
) -> Result<Ready, Message> {
    let mark = decimal_mark();
    let output = output_of(calc, &spec.output)?;
    let requirement = match spec.op.as_str() {
        "" => Requirement::Equals,
        word => {
            Requirement::from_word(word).ok_or_else(|| bad_word(GOAL_OP, word, "eq, le, ge"))?
        }
    };
    let target = target_of(output, &spec.target, units.output, mark)?;
    let target_unit = typed_unit_with(&spec.target, mark)
        .and_then(|unit| quantity_of(output).find_unit(&unit))
        .map_or(units.output, |unit| unit.symbol);
    if spec.vary.is_empty() {
        return Err(Message::key(key::GOAL_ERROR_NO_VARY));
    }
    let input = input_of(calc, &spec.vary)?;
    if !is_active(calc, input, states) {
        return Err(Message::key(sweep_key::SWEEP_ERROR_INACTIVE));
    }
    let quantity = input.quantity().unwrap_or(Quantity::Dimensionless);
    let unit = quantity.unit_or_si(units.input);
    let end = |typed: &str, which: Key| {
        parse_quantity_with(typed, quantity, unit, mark).map_err(|e| {
            message!(
                key::GOAL_ERROR_END,
                Message::key(which),
                MessageArg::sentence(e.message())
            )
        })
    };
    let from = end(&spec.from, sweep_key::SWEEP_FROM)?;
    let to = end(&spec.to, sweep_key::SWEEP_TO)?;
    let scale = match spec.scale.as_str() {
        "" => auto_scale(from, to),
        word => Scale::from_word(word).ok_or_else(|| bad_word(GOAL_SCALE, word, "lin, log"))?,
    };
    let xs = samples(from, to, scale).map_err(|e| e.message())?;
    let values = collect_values_with(calc, states, mark)
        .map_err(|_| Message::key(crate::present::key::PAGE_FIX_INPUTS))?
        .without(input.id);
    Ok(Ready {
        goal: Goal {
            output,
            requirement,
            target,
            input,
        },
        xs,
        scale,
        values,
        units: (units.output, units.input),
        target_unit,
    })
}

/// The current value of input `input` (SI), if its field holds a number.
fn current_value(input: &Input, state: &FieldState) -> Option<f64> {
    match validate_with(input, state, decimal_mark()) {
        Ok(Value::Number(x)) => Some(x),
        _ => None,
    }
}

/// `si` in `unit` as a field takes it: four significant digits, unless
/// rounding would carry it out of the field's bounds.
fn end_text(input: &Input, si: f64, unit: &'static str) -> String {
    let quantity = input.quantity().unwrap_or(Quantity::Dimensionless);
    let unit = quantity.unit_or_si(unit);
    let rounded = round_sig(unit.from_si(si), 4);
    if validate_number(input, unit.to_si(rounded)).is_ok() {
        field_number(rounded)
    } else {
        localise(&format_plain(unit.from_si(si)))
    }
}

/// The plot of the result over the range: the curve, the target, the parts
/// where an inequality holds, the values found and the current state.
fn goal_plot(ready: &Ready, found: &Found, current: Option<(f64, f64)>) -> Option<Plot> {
    if found.points.len() < 2 {
        return None;
    }
    let goal = &ready.goal;
    let (lo, hi) = (ready.xs[0], ready.xs[ready.xs.len() - 1]);
    let target = goal.target;
    let mut series = vec![
        Series::new(goal.output.symbol, found.points.clone(), 0),
        Series::new(
            Label::key(key::GOAL_LEGEND_TARGET),
            vec![(lo, target), (hi, target)],
            1,
        )
        .dashed(),
    ];
    for (n, &(from, to)) in found.intervals.iter().enumerate() {
        let mut points: Vec<(f64, f64)> = found
            .points
            .iter()
            .copied()
            .filter(|(x, _)| *x >= from && *x <= to)
            .collect();
        let at = |x: f64| found.roots.contains(&x).then_some((x, target));
        points.splice(0..0, at(from));
        points.extend(at(to));
        let label = if n == 0 {
            Label::key(key::GOAL_LEGEND_MEETS)
        } else {
            Label::default()
        };
        series.push(Series::new(label, points, 2).strong());
    }
    let mut markers: Vec<Marker> = found
        .roots
        .iter()
        .map(|&x| Marker {
            x,
            y: target,
            label: Label::key(key::GOAL_LEGEND_FOUND),
        })
        .collect();
    if let Some((x, y)) = current.filter(|(x, y)| y.is_finite() && *x >= lo && *x <= hi) {
        markers.push(Marker {
            x,
            y,
            label: Label::key(sweep_key::SWEEP_CURRENT),
        });
    }
    let input_quantity = goal.input.quantity().unwrap_or(Quantity::Dimensionless);
    let output_quantity = quantity_of(goal.output);
    let mut y = Axis::new(goal.output.symbol, output_quantity);
    if !ready.units.0.is_empty() {
        y = y.unit(output_quantity.unit_or_si(ready.units.0).symbol);
    }
    Some(Plot {
        series,
        markers,
        x_log: ready.scale == Scale::Log,
        ..Plot::new(
            "goal",
            Axis::new(goal.input.symbol, input_quantity)
                .unit(input_quantity.unit_or_si(ready.units.1).symbol),
            y,
        )
    })
}

/// The notes beside the values found: jumps, gaps and where the inputs
/// stop computing.
fn notes(ready: &Ready, found: &Found) -> Vec<Message> {
    let goal = &ready.goal;
    let input_quantity = goal.input.quantity().unwrap_or(Quantity::Dimensionless);
    let output_quantity = quantity_of(goal.output);
    let x = |v: f64| measure(v, input_quantity, ready.units.1);
    let y = |v: f64| measure(v, output_quantity, ready.units.0);
    let (input, output) = (goal.input.symbol, goal.output.symbol);
    let mut out = Vec::new();
    for j in &found.jumps {
        out.push(message!(
            key::GOAL_JUMP,
            input,
            x(j.x),
            output,
            y(j.before),
            y(j.after)
        ));
    }
    for &(a, b) in &found.gaps {
        out.push(message!(key::GOAL_GAP, input, x(a), x(b), output));
    }
    // No point computing at all is said by the message of why nothing was found.
    if found.least.is_some() {
        out.extend(limit_messages(
            &found.limits,
            input,
            input_quantity,
            ready.units.1,
        ));
    }
    out
}

/// A line of what the panel says about a search: a hint, a message, a
/// heading, a value found (with the button that applies it), an interval,
/// or a note. All are drawn by one function, as paragraphs.
#[derive(Default)]
struct Line {
    class: &'static str,
    text: String,
    /// The message of why nothing was found (`role="alert"`).
    alert: bool,
    /// A value found (SI).
    root: Option<f64>,
    /// An interval where the requirement holds (SI).
    interval: Option<(f64, f64)>,
}

impl Line {
    fn new(class: &'static str, text: String) -> Line {
        Line {
            class,
            text,
            ..Line::default()
        }
    }

    fn alert(text: String) -> Line {
        Line {
            alert: true,
            ..Line::new("goal-message", text)
        }
    }
}

/// The lines about a search: the range it ran over, why nothing was found,
/// the intervals (for an inequality), the values found and the notes.
fn lines(ready: &Ready, found: &Found) -> Vec<Line> {
    let goal = &ready.goal;
    let (input, output) = (goal.input.symbol, goal.output.symbol);
    let input_quantity = goal.input.quantity().unwrap_or(Quantity::Dimensionless);
    let x = |v: f64| quantity(v, input_quantity, ready.units.1);
    let target = measure(goal.target, quantity_of(goal.output), ready.target_unit);
    let heading = |key: Key| {
        let args = vec![
            output.into(),
            goal.requirement.sign().into(),
            target.clone(),
        ];
        Line::new("goal-heading", text_with(key, args))
    };
    let mut out = vec![Line::new(
        "hint",
        text_with(key::GOAL_DEFAULT_RANGE, vec![input.into()]),
    )];
    out.extend(
        found
            .nothing_found(goal, ready.units.1, ready.units.0)
            .map(|m| Line::alert(crate::present::sentence(&m))),
    );
    let inequality = goal.requirement != Requirement::Equals;
    if inequality && !found.intervals.is_empty() {
        out.push(heading(key::GOAL_FOUND_INEQ));
        out.extend(found.intervals.iter().map(|&(a, b)| Line {
            interval: Some((a, b)),
            ..Line::new(
                "goal-item",
                text_with(
                    key::GOAL_INTERVAL,
                    vec![input.into(), x(a).into(), x(b).into()],
                ),
            )
        }));
    }
    if !found.roots.is_empty() {
        out.push(if inequality {
            let args = vec![output.into(), target.clone()];
            Line::new("goal-heading", text_with(key::GOAL_FOUND_BOUNDS, args))
        } else {
            heading(key::GOAL_FOUND_EQ)
        });
        out.extend(found.roots.iter().map(|&si| Line {
            root: Some(si),
            ..Line::new("goal-item", format!("{input} = {}", x(si)))
        }));
    }
    out.extend(
        notes(ready, found)
            .iter()
            .map(|n| Line::new("sweep-message", message_text(n))),
    );
    out
}

/// A line as a paragraph; a value found with its apply button.
fn line_view(panel: Panel, line: Line) -> impl IntoView {
    let si = |x: Option<f64>| x.map(shortest_scientific);
    let (from, to) = line.interval.unzip();
    let button = line.root.map(|x| {
        let label = text_with(key::GOAL_APPLY_LABEL, vec![line.text.clone().into()]);
        view! {
            " "
            <button type="button" class="secondary" data-goal-apply="" aria-label=label
                on:click=move |_| panel.apply(x)>{text(key::GOAL_APPLY)}</button>
        }
    });
    view! {
        <p class=line.class role=line.alert.then_some("alert") data-goal-message=line.alert.then_some("")
            data-goal-root=line.root.map(|_| "") data-si=si(line.root)
            data-goal-interval=line.interval.map(|_| "") data-from-si=si(from) data-to-si=si(to)>
            {line.text}
            {button}
        </p>
    }
}

/// A control of the panel: which part of the [`Spec`] it edits.
#[derive(Clone, Copy, PartialEq)]
enum Part {
    Output,
    Op,
    Target,
    Vary,
    From,
    To,
    Scale,
}

/// What the panel's parts share. Its controls are built by one function
/// for all of them, so that their code is compiled once.
#[derive(Clone, Copy)]
struct Panel {
    calc: &'static Calculator,
    fields: Fields,
    outcome: Memo<Outcome>,
    spec: RwSignal<Spec>,
}

impl Panel {
    fn text(self, part: Part) -> String {
        self.spec.with(|s| {
            match part {
                Part::Output => &s.output,
                Part::Op => &s.op,
                Part::Target => &s.target,
                Part::Vary => &s.vary,
                Part::From => &s.from,
                Part::To => &s.to,
                Part::Scale => &s.scale,
            }
            .clone()
        })
    }

    /// The unit beside a text field: the result's for the target, the
    /// varied input's for the range.
    fn unit(self, part: Part) -> String {
        let units = self.units();
        let (quantity, unit) = self.spec.with(|s| match part {
            Part::Target => (
                output_of(self.calc, &s.output).ok().map(quantity_of),
                units.output,
            ),
            _ => (
                input_of(self.calc, &s.vary).ok().and_then(Input::quantity),
                units.input,
            ),
        });
        quantity.map_or(String::new(), |q| {
            unit_label(&q.unit_or_si(unit)).to_string()
        })
    }

    fn units(self) -> Units {
        let Panel { fields, spec, .. } = self;
        Units {
            output: spec
                .with(|s| fields.output_unit(&s.output))
                .map_or("", |signal| signal.get()),
            input: spec
                .with(|s| fields.get(&s.vary))
                .map_or("", |signal| signal.with(|s| s.unit)),
        }
    }

    fn change(self, part: Part, value: String) {
        self.spec.update(|s| match part {
            Part::Output => {
                s.output = value;
                self.first_target(s);
            }
            Part::Op => s.op = value,
            Part::Target => s.target = value,
            Part::Vary => {
                s.vary = value;
                self.fill_range(s);
            }
            Part::From => s.from = value,
            Part::To => s.to = value,
            Part::Scale => s.scale = value,
        });
    }

    /// A result just chosen: its current value as the target (met at the
    /// current input), and an input to vary if none is chosen yet.
    fn first_target(self, s: &mut Spec) {
        let Ok(output) = output_of(self.calc, &s.output) else {
            return;
        };
        let unit = self
            .fields
            .output_unit(output.id)
            .map_or(output.default_unit(), |u| u.get_untracked());
        let now = self
            .outcome
            .with_untracked(|o| match o.computed()?.value(output.id)? {
                OutValue::Number(y) if y.is_finite() => Some(*y),
                _ => None,
            });
        s.target = now.map_or_else(String::new, |y| {
            field_number(round_sig(
                quantity_of(output).unit_or_si(unit).from_si(y),
                3,
            ))
        });
        if s.vary.is_empty() {
            let states: Vec<FieldState> = self
                .fields
                .signals
                .with_value(|sig| sig.iter().map(|f| f.get_untracked()).collect());
            s.vary = sweepable_inputs(self.calc)
                .find(|i| is_active(self.calc, i, &states))
                .map_or_else(String::new, |i| i.id.to_string());
            self.fill_range(s);
        }
    }

    /// The default range of the varied input around its value now.
    fn fill_range(self, s: &mut Spec) {
        let Ok(input) = input_of(self.calc, &s.vary) else {
            return;
        };
        let Some(signal) = self.fields.get(input.id) else {
            return;
        };
        let (current, unit) = signal.with_untracked(|st| (current_value(input, st), st.unit));
        let (from, to) = default_range(input, current);
        s.from = end_text(input, from, unit);
        s.to = end_text(input, to, unit);
    }

    /// Writes `si` into the varied input's field (in its unit, to 10
    /// significant digits): the results, the plots and the URL follow.
    fn apply(self, si: f64) {
        let Some(input) = self
            .spec
            .with_untracked(|s| input_of(self.calc, &s.vary).ok())
        else {
            return;
        };
        let Some(signal) = self.fields.get(input.id) else {
            return;
        };
        let quantity = input.quantity().unwrap_or(Quantity::Dimensionless);
        signal.update(|st| {
            st.massive = false;
            st.text = field_number(round_sig(quantity.unit_or_si(st.unit).from_si(si), 10));
        });
    }
}

/// One labelled control: a select of `options` (value, text), or a text
/// field (no options) with its unit beside it.
fn control(panel: Panel, part: Part, label: Key, options: Vec<(&'static str, String)>) -> AnyView {
    let hook = match part {
        Part::Output => "data-goal-output",
        Part::Op => "data-goal-op",
        Part::Target => "data-goal-target",
        Part::Vary => "data-goal-vary",
        Part::From => "data-goal-from",
        Part::To => "data-goal-to",
        Part::Scale => "data-goal-scale",
    };
    let value = Signal::derive(move || panel.text(part));
    let change = Callback::new(move |v| panel.change(part, v));
    if options.is_empty() {
        let unit = (part != Part::From).then(|| Signal::derive(move || panel.unit(part)));
        text_field(label, hook, value, unit, change)
    } else {
        select_field(label, hook, options, value, change)
    }
}

#[component]
pub fn GoalPanel(
    calc: &'static Calculator,
    outcome: Memo<Outcome>,
    fields: Fields,
    /// The page's field states.
    states: Memo<Vec<FieldState>>,
) -> impl IntoView {
    let initial = spec_from_query(calc, &window().location().search().unwrap_or_default());
    let spec = RwSignal::new(initial);
    let panel = Panel {
        calc,
        fields,
        outcome,
        spec,
    };
    // A link that names the input but no range gets the default one.
    spec.update_untracked(|s| {
        if s.from.is_empty() && s.to.is_empty() {
            panel.fill_range(s);
        }
    });
    Effect::new(move |previous: Option<()>| {
        let units = panel.units();
        let current = spec.get();
        if previous.is_some() || !current.output.is_empty() {
            replace_page_params(|k| PARAMS.contains(&k), &query_tail(calc, &current, units));
        }
    });
    // The search, and what it ran on; run again only when that changed
    // (not when only the varied input moved).
    type Searched = Option<Result<(Ready, Found), Message>>;
    let searched = Memo::new(move |previous: Option<&Searched>| {
        let units = panel.units();
        let ready = spec.with(|s| states.with(|st| ready(calc, s, st, units)))?;
        Some(ready.map(|r| {
            let found = match previous {
                Some(Some(Ok((before, found)))) if *before == r => found.clone(),
                _ => search(calc, &r.values, &r.goal, &r.xs),
            };
            (r, found)
        }))
    });
    let plot = Memo::new(move |_| {
        searched.with(|p| {
            let Some(Ok((r, found))) = p else {
                return None;
            };
            let current_x = fields
                .get(r.goal.input.id)
                .and_then(|s| s.with(|st| current_value(r.goal.input, st)));
            let current_y = outcome.with(|o| match o.computed()?.value(r.goal.output.id)? {
                OutValue::Number(y) => Some(*y),
                _ => None,
            });
            goal_plot(r, found, current_x.zip(current_y))
        })
    });
    let has_plot = Memo::new(move |_| plot.with(Option::is_some));

    // Without a numeric result and input there is nothing to design, but a
    // link that asks for a goal gets its message.
    let offered =
        targetable_outputs(calc).next().is_some() && sweepable_inputs(calc).next().is_some();
    let active = move || spec.with(|s| !s.output.is_empty());
    // What the search found, or why there is none: rebuilt when that changes.
    let found_view = move || {
        searched
            .with(|p| match p {
                None => Vec::new(),
                Some(Err(m)) => vec![Line::alert(crate::present::sentence(m))],
                Some(Ok((r, found))) => lines(r, found),
            })
            .into_iter()
            .map(|line| line_view(panel, line))
            .collect_view()
    };
    let outputs = std::iter::once(("", text(key::GOAL_NONE_CHOSEN)))
        .chain(
            targetable_outputs(calc)
                .map(|o| (o.id, format!("{} — {}", o.symbol, output_name(calc, o)))),
        )
        .collect();
    let inputs = std::iter::once(("", text(key::GOAL_VARY_NONE)))
        .chain(
            sweepable_inputs(calc)
                .map(|i| (i.id, format!("{} — {}", i.symbol, input_name(calc, i)))),
        )
        .collect();
    let ops = [
        ("", key::GOAL_OP_EQ),
        ("le", key::GOAL_OP_LE),
        ("ge", key::GOAL_OP_GE),
    ];
    let scales = [
        ("", key::GOAL_AUTO),
        ("lin", sweep_key::SWEEP_LIN),
        ("log", sweep_key::SWEEP_LOG),
    ];
    let words = |list: [(&'static str, Key); 3]| -> Vec<(&'static str, String)> {
        list.iter().map(|(v, k)| (*v, text(*k))).collect()
    };
    // One list of views rather than a tuple of six: less code per control.
    let more = vec![
        control(panel, Part::Op, key::GOAL_OP, words(ops)),
        control(panel, Part::Target, key::GOAL_TARGET, Vec::new()),
        control(panel, Part::Vary, key::GOAL_VARY, inputs),
        control(panel, Part::From, sweep_key::SWEEP_FROM, Vec::new()),
        control(panel, Part::To, sweep_key::SWEEP_TO, Vec::new()),
        control(panel, Part::Scale, sweep_key::SWEEP_SCALE, words(scales)),
    ];
    let (title_id, labelled_by) = (
        format!("goal-{}-title", calc.id),
        format!("goal-{}-title", calc.id),
    );
    view! {
        <section class="goal" data-goal="" aria-labelledby=labelled_by hidden=move || !offered && !active()>
            <h2 id=title_id>{text(key::GOAL_TITLE)}</h2>
            <p class="hint">{text(key::GOAL_LEAD)}</p>
            <div class="sweep-controls goal-controls">
                {control(panel, Part::Output, key::GOAL_OUTPUT, outputs)}
                <span class="panel-more" hidden=move || !active()>{more}</span>
            </div>
            {found_view}
            {move || has_plot.get().then(|| view! {
                <figure class="plot">
                    <figcaption>{move || spec.with(|s| output_of(calc, &s.output).ok()).map(|o| text_with(key::GOAL_PLOT, vec![o.symbol.into()]))}</figcaption>
                    <PanelCanvas id="goal" plot=plot label=text(key::GOAL_TITLE)/>
                </figure>
            })}
        </section>
    }
}

/// The goal's parameters as a query tail (empty without a result chosen).
fn query_tail(calc: &'static Calculator, spec: &Spec, units: Units) -> Vec<String> {
    if spec.output.is_empty() {
        return Vec::new();
    }
    let mark = decimal_mark();
    let written = |text: &str, quantity: Option<Quantity>, unit: &str| match quantity {
        Some(q) if !text.trim().is_empty() => quantity_query_value(q, text, unit, mark),
        _ => text.trim().to_string(),
    };
    let output_quantity = output_of(calc, &spec.output).ok().map(quantity_of);
    let input_quantity = input_of(calc, &spec.vary).ok().and_then(Input::quantity);
    let mut out = vec![
        pair(GOAL, &spec.output),
        pair(
            GOAL_TARGET,
            &written(&spec.target, output_quantity, units.output),
        ),
    ];
    if !spec.op.is_empty() && spec.op != "eq" {
        out.push(pair(GOAL_OP, &spec.op));
    }
    if !spec.vary.is_empty() {
        out.push(pair(GOAL_VARY, &spec.vary));
        out.push(pair(
            GOAL_FROM,
            &written(&spec.from, input_quantity, units.input),
        ));
        out.push(pair(
            GOAL_TO,
            &written(&spec.to, input_quantity, units.input),
        ));
    }
    if !spec.scale.is_empty() {
        out.push(pair(GOAL_SCALE, &spec.scale));
    }
    out
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        GOAL_APPLY = "goal.apply",
        GOAL_APPLY_LABEL = "goal.apply_label",
        GOAL_AUTO = "goal.auto",
        GOAL_DEFAULT_RANGE = "goal.default_range",
        GOAL_ERROR_END = "goal.error.end",
        GOAL_ERROR_NO_VARY = "goal.error.no_vary",
        GOAL_ERROR_WORD = "goal.error.word",
        GOAL_FOUND_BOUNDS = "goal.found.bounds",
        GOAL_FOUND_EQ = "goal.found.eq",
        GOAL_FOUND_INEQ = "goal.found.ineq",
        GOAL_GAP = "goal.gap",
        GOAL_INTERVAL = "goal.interval",
        GOAL_JUMP = "goal.jump",
        GOAL_LEAD = "goal.lead",
        GOAL_LEGEND_FOUND = "goal.legend.found",
        GOAL_LEGEND_MEETS = "goal.legend.meets",
        GOAL_LEGEND_TARGET = "goal.legend.target",
        GOAL_NONE_CHOSEN = "goal.none_chosen",
        GOAL_OP = "goal.op",
        GOAL_OP_EQ = "goal.op.eq",
        GOAL_OP_GE = "goal.op.ge",
        GOAL_OP_LE = "goal.op.le",
        GOAL_OUTPUT = "goal.output",
        GOAL_PLOT = "goal.plot",
        GOAL_TARGET = "goal.target",
        GOAL_TITLE = "goal.title",
        GOAL_VARY = "goal.vary",
        GOAL_VARY_NONE = "goal.vary_none",
    }
}
