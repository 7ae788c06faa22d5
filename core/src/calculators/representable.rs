//! A guard for the chapter-6 calculators: inputs of extreme magnitude (say a
//! thickness of 1e300 m) can overflow a result to infinity; the page then
//! says so in a sentence instead of showing it.

use crate::message::Message;
use crate::model::{CalcError, Computed, OutValue};

/// `computed` if every result and every plotted point is finite.
pub(crate) fn representable(computed: Computed) -> Result<Computed, CalcError> {
    let finite_values = computed.values.iter().all(|(_, value)| match value {
        OutValue::Number(v) => v.is_finite(),
        OutValue::List(vs) => vs.iter().all(|v| v.is_finite()),
        OutValue::Word(_)
        | OutValue::Bool(_)
        | OutValue::Text(_)
        | OutValue::Table(_)
        | OutValue::Absent => true,
    });
    let finite_point = |(x, y): &(f64, f64)| x.is_finite() && y.is_finite();
    let finite_plots = computed.plots.iter().all(|plot| {
        plot.series
            .iter()
            .all(|s| s.points.iter().all(finite_point))
            && plot.fills.iter().all(|f| f.points.iter().all(finite_point))
            && plot
                .markers
                .iter()
                .all(|m| m.x.is_finite() && m.y.is_finite())
    });
    if finite_values && finite_plots {
        Ok(computed)
    } else {
        Err(CalcError::new(
            None,
            Message::key(crate::physics::key::NOT_REPRESENTABLE),
        ))
    }
}
