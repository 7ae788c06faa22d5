//! What a plot shows, as plain data in SI units. Calculators build these;
//! [`canvas`] draws them. Keeping the data free of web types lets native
//! tests check every plot a calculator produces (no NaN, sensible ranges).

pub mod scale;
pub mod simplify;

use crate::message::Label;
use crate::units::Quantity;

/// One chart: axes, curves, marked points and an optional cursor.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// Public id (`canvas[data-plot]`); its title is `<calc>.plot.<id>`.
    pub id: &'static str,
    pub x: Axis,
    pub y: Axis,
    pub series: Vec<Series>,
    pub markers: Vec<Marker>,
    /// A vertical line that the user may drag to set an input.
    pub cursor: Option<Cursor>,
    /// Same scale on both axes (for vectors, whose angles must look right);
    /// both axes then show the same unit.
    pub equal_aspect: bool,
    /// Logarithmic x axis (only positive values are drawn; the range then need not include zero).
    pub x_log: bool,
    /// Logarithmic y axis (as `x_log`).
    pub y_log: bool,
    /// Shaded areas (e.g. an energy under a curve), drawn below the curves.
    pub fills: Vec<Fill>,
    /// A play/pause control that runs a time input forward (this plot shows
    /// the state at that time).
    pub animation: Option<Animation>,
}

impl Default for Plot {
    fn default() -> Self {
        Plot {
            id: "",
            x: Axis::new("", Quantity::Dimensionless),
            y: Axis::new("", Quantity::Dimensionless),
            series: Vec::new(),
            markers: Vec::new(),
            cursor: None,
            equal_aspect: false,
            x_log: false,
            y_log: false,
            fills: Vec::new(),
            animation: None,
        }
    }
}

impl Plot {
    /// A plot with these axes and nothing in it yet; fill in the public fields
    /// (`Plot { series, markers, ..Plot::new(id, x, y) }`).
    pub fn new(id: &'static str, x: Axis, y: Axis) -> Self {
        Plot {
            id,
            x,
            y,
            ..Plot::default()
        }
    }
}

/// A closed polygon in SI units, shaded in a light tint of a palette colour.
#[derive(Debug, Clone, PartialEq)]
pub struct Fill {
    /// Legend text; empty for none.
    pub label: Label,
    pub points: Vec<(f64, f64)>,
    /// Index into the palette.
    pub color: usize,
}

/// An axis: the symbol of the plotted quantity and how to show its unit.
/// Its range always includes zero.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Symbol, e.g. `"t"`, `"F"`, `"(v/v₀)²"`.
    pub symbol: &'static str,
    pub quantity: Quantity,
    /// Display unit symbol; `None` picks a decimal prefix that fits the data.
    pub unit: Option<&'static str>,
}

impl Axis {
    pub fn new(symbol: &'static str, quantity: Quantity) -> Self {
        Axis {
            symbol,
            quantity,
            unit: None,
        }
    }

    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
}

/// How strongly a curve is drawn: the current case stands out of a family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Emphasis {
    #[default]
    Normal,
    /// Thicker: the curve of the current inputs.
    Strong,
    /// Thinner and lighter: a family member or a comparison.
    Faint,
}

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    Solid,
    /// For parts that are not the main result (e.g. the return stroke).
    Dashed,
}

/// A curve through points in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text: a text of the tables or a symbol such as `F(x)`.
    pub label: Label,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
    /// Index into the palette, so related curves share a colour.
    pub color: usize,
    pub emphasis: Emphasis,
}

impl Series {
    pub fn new(label: impl Into<Label>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Series {
            label: label.into(),
            points,
            style: Style::Solid,
            color,
            emphasis: Emphasis::Normal,
        }
    }

    pub fn dashed(mut self) -> Self {
        self.style = Style::Dashed;
        self
    }

    pub fn strong(mut self) -> Self {
        self.emphasis = Emphasis::Strong;
        self
    }

    pub fn faint(mut self) -> Self {
        self.emphasis = Emphasis::Faint;
        self
    }
}

/// A marked point with a short label (e.g. the stop, the current state).
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    pub x: f64,
    pub y: f64,
    pub label: Label,
}

/// Plays input `input` (a time, SI) from its value `at` to `to` in
/// `duration` seconds of real time (restarting at `from` once at the end).
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    pub input: &'static str,
    pub from: f64,
    pub to: f64,
    pub at: f64,
    pub duration: f64,
}

/// A draggable vertical cursor at `x` that writes its position to `input`.
#[derive(Debug, Clone, PartialEq)]
pub struct Cursor {
    pub x: f64,
    pub input: &'static str,
}

/// Samples `f` on `n + 1` evenly spaced points of `[a, b]`, dropping any
/// non-finite value so that no NaN reaches a plot.
pub fn sample(a: f64, b: f64, n: usize, f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    sample_dyn(a, b, n, &f)
}

/// The values `ys` as points on the grid of [`sample`]: (a + (b − a)·i/n, ys[i])
/// with n + 1 = `ys.len()`, dropping any non-finite one.
pub fn on_grid(a: f64, b: f64, ys: &[f64]) -> Vec<(f64, f64)> {
    let n = ys.len().saturating_sub(1).max(1);
    ys.iter()
        .enumerate()
        .map(|(i, &y)| (a + (b - a) * i as f64 / n as f64, y))
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect()
}

/// [`sample`] compiled once rather than once per curve function.
fn sample_dyn(a: f64, b: f64, n: usize, f: &dyn Fn(f64) -> f64) -> Vec<(f64, f64)> {
    let n = n.max(1);
    (0..=n)
        .map(|i| a + (b - a) * i as f64 / n as f64)
        .map(|x| (x, f(x)))
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect()
}

/// The display unit (symbol, factor) that suits values up to `max_abs`:
/// the largest unit with an engineering prefix (10³ⁿ) not exceeding it.
pub fn auto_unit(quantity: Quantity, max_abs: f64) -> (&'static str, f64) {
    if quantity == Quantity::Angle {
        let deg = quantity.units()[0];
        return (deg.symbol, deg.factor);
    }
    let decimal: Vec<_> = quantity
        .units()
        .iter()
        .filter(|u| {
            let l = u.factor.log10();
            (l - l.round()).abs() < 1e-9 && (l.round() as i64).rem_euclid(3) == 0
        })
        .collect();
    let best = decimal
        .iter()
        .filter(|u| u.factor <= max_abs * (1.0 + 1e-12))
        .max_by(|a, b| a.factor.total_cmp(&b.factor))
        .or_else(|| decimal.iter().min_by(|a, b| a.factor.total_cmp(&b.factor)));
    best.map_or(("", 1.0), |u| (u.symbol, u.factor))
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_CURRENT = "legend.current",
        LEGEND_EQUALS = "legend.equals",
        LEGEND_STOP = "legend.stop",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_a_fitting_prefix() {
        assert_eq!(auto_unit(Quantity::Force, 62113.0).0, "kN");
        assert_eq!(auto_unit(Quantity::Time, 0.07).0, "ms");
        assert_eq!(auto_unit(Quantity::Length, 0.12).0, "mm");
        assert_eq!(auto_unit(Quantity::Length, 3.0).0, "m");
        assert_eq!(auto_unit(Quantity::Velocity, 2.7).0, "m/s");
        assert_eq!(auto_unit(Quantity::Dimensionless, 0.5).0, "");
    }

    #[test]
    fn sampling_drops_non_finite_values() {
        let points = sample(-1.0, 1.0, 4, |x| 1.0 / x);
        assert!(points.iter().all(|(_, y)| y.is_finite()));
        assert_eq!(points.len(), 4);
    }
}
