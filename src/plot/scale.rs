//! The geometry of a chart, free of web types: axis ranges (linear, or
//! logarithmic in whole decades), tick values and their labels, and the map
//! from SI values to device pixels. [`super::canvas`] draws what this decides.

use super::{auto_unit, Axis, Plot};
use crate::units::superscript;

/// Margins of the chart in CSS pixels: around it, and for the tick labels
/// and titles below and left of the plotting area.
pub const MARGIN: f64 = 10.0;
pub const X_LABEL_AREA: f64 = 38.0;
pub const Y_LABEL_AREA: f64 = 62.0;
/// At most this many labelled ticks on an axis.
const MAX_TICKS: usize = 6;

/// The span of the finite values of a linear axis, widened to include zero;
/// a single value gets some room around it.
pub fn linear_span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut min, mut max) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !min.is_finite() {
        (min, max) = (0.0, 1.0);
    }
    min = min.min(0.0);
    max = max.max(0.0);
    if max - min <= 1e-12 * max.abs().max(min.abs()).max(1e-300) {
        let half = if max == 0.0 { 1.0 } else { 0.1 * max.abs() };
        (min, max) = (min - half, max + half);
    }
    (min, max)
}

/// The whole decades `(10^lo, 10^hi)` that hold the positive finite values
/// of a logarithmic axis (zero and negative values cannot be shown on it);
/// at least one decade, and `(1, 10)` when there is no positive value.
pub fn log_decades(values: impl Iterator<Item = f64>) -> (i32, i32) {
    let (min, max) = values
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !min.is_finite() {
        return (0, 1);
    }
    // A tolerance keeps a value of exactly 10ⁿ (after unit scaling) on its decade.
    let lo = (min.log10() + 1e-9).floor() as i32;
    let hi = ((max.log10() - 1e-9).ceil() as i32).max(lo + 1);
    (lo, hi)
}

/// Linear ticks: multiples of 1, 2 or 5 × 10ⁿ inside `[lo, hi]`, at most
/// [`MAX_TICKS`] of them, with their step.
pub fn linear_ticks(lo: f64, hi: f64) -> (Vec<f64>, f64) {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) {
        return (vec![lo], 1.0);
    }
    let magnitude = 10f64.powf((span / MAX_TICKS as f64).log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|step| (span / step).floor() as usize + 1 <= MAX_TICKS)
        .unwrap_or(10.0 * magnitude);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    let ticks = (first..=last).map(|n| n as f64 * step).collect();
    (ticks, step)
}

/// A linear tick value with as many decimals as its step needs (`100`,
/// `2.5`, `0.025`), a true minus sign, and no `-0`.
pub fn linear_label(value: f64, step: f64) -> String {
    let decimals = (-(step.log10() + 1e-9).floor()).max(0.0) as usize;
    let text = crate::decimal::fixed(value, decimals);
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_string()
    } else {
        text.replace('-', "−")
    }
}

/// 10ⁿ, exact for negative n too (0.001, not 0.0010000000000000002).
fn decade(n: i32) -> f64 {
    if n < 0 {
        1.0 / 10f64.powi(-n)
    } else {
        10f64.powi(n)
    }
}

/// The labelled decades of a logarithmic axis from 10^lo to 10^hi: every
/// decade, or every second, third … so that at most [`MAX_TICKS`] + 2 are
/// labelled. Values from 0.001 to 10000 read as plain numbers, wider ranges
/// as powers of ten (`10⁻⁶`, but `1` and `10`).
pub fn log_ticks(lo: i32, hi: i32) -> Vec<(f64, String)> {
    let every = ((hi - lo) as usize).div_ceil(MAX_TICKS + 1).max(1) as i32;
    let plain = lo >= -3 && hi <= 4;
    (lo..=hi)
        .filter(|e| (e - lo) % every == 0)
        .map(|e| {
            let label = match e {
                0 => "1".to_string(),
                1 => "10".to_string(),
                _ if plain && e < 0 => crate::decimal::fixed(decade(e), (-e) as usize),
                _ if plain => format!("{}", decade(e)),
                _ => format!("10{}", superscript(i64::from(e))),
            };
            (decade(e), label)
        })
        .collect()
}

/// One axis of a chart: its range in display units and how SI maps onto it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    /// Range in display units (for a log axis: whole decades).
    pub lo: f64,
    pub hi: f64,
    /// A log axis: the exponents of `lo` and `hi`, kept so that placing a
    /// point takes one logarithm (curves have thousands of points).
    pub decades: Option<(i32, i32)>,
    /// SI per display unit.
    pub factor: f64,
    pub unit: &'static str,
}

impl Scale {
    /// Where an SI value falls, as a fraction of the axis (0 at `lo`).
    /// Non-positive values on a log axis have no place: `None`.
    pub fn fraction(&self, si: f64) -> Option<f64> {
        let v = si / self.factor;
        match self.decades {
            Some((lo, hi)) => {
                let (lo, hi) = (f64::from(lo), f64::from(hi));
                (v > 0.0).then(|| (v.log10() - lo) / (hi - lo))
            }
            None => Some((v - self.lo) / (self.hi - self.lo)),
        }
    }

    /// The SI value at a fraction of the axis.
    pub fn at(&self, fraction: f64) -> f64 {
        let v = match self.decades {
            Some((lo, hi)) => 10f64.powf(f64::from(lo) + fraction * f64::from(hi - lo)),
            None => self.lo + fraction * (self.hi - self.lo),
        };
        v * self.factor
    }

    /// Labelled ticks (display value, label) and the unlabelled grid lines
    /// between them.
    pub fn ticks(&self) -> (Vec<(f64, String)>, Vec<f64>) {
        if let Some((lo, hi)) = self.decades {
            let labelled = log_ticks(lo, hi);
            // Light lines at 2…9 × 10ⁿ while the decades are few enough to show them.
            let minor = if hi - lo <= 4 {
                (lo..hi)
                    .flat_map(|e| (2..10).map(move |m| f64::from(m) * decade(e)))
                    .collect()
            } else {
                Vec::new()
            };
            (labelled, minor)
        } else {
            let (values, step) = linear_ticks(self.lo, self.hi);
            let minor = values
                .iter()
                .map(|v| v - 0.5 * step)
                .chain(values.last().map(|v| v + 0.5 * step))
                .filter(|v| (self.lo..=self.hi).contains(v))
                .collect();
            let labelled = values.iter().map(|&v| (v, linear_label(v, step))).collect();
            (labelled, minor)
        }
    }

    /// The fraction of the axis at a display value.
    pub fn display_fraction(&self, v: f64) -> f64 {
        self.fraction(v * self.factor).unwrap_or(0.0)
    }
}

/// A chart's geometry on a canvas of `width` × `height` device pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub x: Scale,
    pub y: Scale,
    /// The plotting area in device pixels.
    pub left: f64,
    pub right: f64,
    pub top: f64,
    pub bottom: f64,
    pub dpr: f64,
}

fn display_unit(axis: &Axis, fitting: f64) -> (&'static str, f64) {
    match axis.unit {
        Some(u) => (u, axis.quantity.find_unit(u).map_or(1.0, |u| u.factor)),
        None => auto_unit(axis.quantity, fitting),
    }
}

impl Layout {
    pub fn new(plot: &Plot, width: f64, height: f64, dpr: f64) -> Layout {
        let xs = || {
            plot.series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0))
                .chain(plot.fills.iter().flat_map(|f| f.points.iter().map(|p| p.0)))
                .chain(plot.markers.iter().map(|m| m.x))
                .chain(plot.cursor.iter().map(|c| c.x))
        };
        let ys = || {
            plot.series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1))
                .chain(plot.fills.iter().flat_map(|f| f.points.iter().map(|p| p.1)))
                .chain(plot.markers.iter().map(|m| m.y))
        };
        let left = (MARGIN + Y_LABEL_AREA) * dpr;
        let right = (width - MARGIN * dpr).max(left + 1.0);
        let top = MARGIN * dpr;
        let bottom = (height - (MARGIN + X_LABEL_AREA) * dpr).max(top + 1.0);
        let largest_x = if plot.x_log {
            xs().filter(|v| v.is_finite() && *v > 0.0)
                .fold(0.0, f64::max)
        } else {
            let (lo, hi) = linear_span(xs());
            lo.abs().max(hi.abs())
        };
        let largest_y = if plot.y_log {
            ys().filter(|v| v.is_finite() && *v > 0.0)
                .fold(0.0, f64::max)
        } else {
            let (lo, hi) = linear_span(ys());
            lo.abs().max(hi.abs())
        };
        let largest = largest_x.max(largest_y);
        let (x_unit, x_factor) = display_unit(
            &plot.x,
            if plot.equal_aspect {
                largest
            } else {
                largest_x
            },
        );
        let (y_unit, y_factor) = display_unit(
            &plot.y,
            if plot.equal_aspect {
                largest
            } else {
                largest_y
            },
        );

        let x = if plot.x_log {
            let (lo, hi) = log_decades(xs().map(|v| v / x_factor));
            Scale {
                lo: decade(lo),
                hi: decade(hi),
                decades: Some((lo, hi)),
                factor: x_factor,
                unit: x_unit,
            }
        } else {
            let (lo, hi) = linear_span(xs());
            // A little room on the right so end markers and their labels show.
            let pad = 0.03 * (hi - lo);
            Scale {
                lo: lo / x_factor,
                hi: (hi + pad) / x_factor,
                decades: None,
                factor: x_factor,
                unit: x_unit,
            }
        };
        let mut y = if plot.y_log {
            let (lo, hi) = log_decades(ys().map(|v| v / y_factor));
            Scale {
                lo: decade(lo),
                hi: decade(hi),
                decades: Some((lo, hi)),
                factor: y_factor,
                unit: y_unit,
            }
        } else {
            let (lo, hi) = linear_span(ys());
            let pad = 0.05 * (hi - lo);
            Scale {
                lo: (lo - pad) / y_factor,
                hi: (hi + pad) / y_factor,
                decades: None,
                factor: y_factor,
                unit: y_unit,
            }
        };
        let mut x = x;
        if plot.equal_aspect && !plot.x_log && !plot.y_log {
            // Widen the range that is short for its side, about its middle.
            let (area_x, area_y) = ((right - left).max(1.0), (bottom - top).max(1.0));
            let per_pixel = ((x.hi - x.lo) / area_x).max((y.hi - y.lo) / area_y);
            for (scale, area) in [(&mut x, area_x), (&mut y, area_y)] {
                let middle = 0.5 * (scale.lo + scale.hi);
                (scale.lo, scale.hi) = (
                    middle - 0.5 * per_pixel * area,
                    middle + 0.5 * per_pixel * area,
                );
            }
        }
        Layout {
            x,
            y,
            left,
            right,
            top,
            bottom,
            dpr,
        }
    }

    /// Device pixels of an SI point; `None` for a point a log axis cannot show.
    pub fn px(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        if !(x.is_finite() && y.is_finite()) {
            return None;
        }
        let fx = self.x.fraction(x)?;
        let fy = self.y.fraction(y)?;
        Some((
            self.left + fx * (self.right - self.left),
            self.bottom - fy * (self.bottom - self.top),
        ))
    }

    /// The corner of the plotting area (upper right first) where a legend box
    /// of `width` × `height` device pixels, `inset` from the edges, crosses
    /// the fewest curve segments and markers: a segment counts even when
    /// both its ends lie outside the box, as a long straight line does.
    pub fn legend_corner(&self, plot: &Plot, width: f64, height: f64, inset: f64) -> (f64, f64) {
        let right = self.right - width - inset;
        let left = self.left + inset;
        let top = self.top + inset;
        let bottom = self.bottom - height - inset;
        let corners = [(right, top), (left, top), (right, bottom), (left, bottom)];
        let mut hidden = [0usize; 4];
        let mut count = |a: (f64, f64), b: (f64, f64)| {
            for (n, &(x0, y0)) in corners.iter().enumerate() {
                if segment_meets_box(a, b, (x0, y0, x0 + width, y0 + height)) {
                    hidden[n] += 1;
                }
            }
        };
        for series in &plot.series {
            let mut points = series.points.iter().map(|&(x, y)| self.px(x, y));
            let mut previous = points.next().flatten();
            if let (Some(only), 1) = (previous, series.points.len()) {
                count(only, only);
            }
            for point in points {
                if let (Some(a), Some(b)) = (previous, point) {
                    count(a, b);
                }
                previous = point;
            }
        }
        for marker in &plot.markers {
            if let Some(at) = self.px(marker.x, marker.y) {
                count(at, at);
            }
        }
        let best = (0..4).min_by_key(|&n| hidden[n]).unwrap_or(0);
        corners[best]
    }
}

/// Whether the segment from `a` to `b` (a point if they are equal) has a
/// part inside the box `(x0, y0, x1, y1)`: Liang–Barsky clipping.
fn segment_meets_box(a: (f64, f64), b: (f64, f64), (x0, y0, x1, y1): (f64, f64, f64, f64)) -> bool {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut enter, mut leave) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else if p < 0.0 {
            enter = enter.max(q / p);
        } else {
            leave = leave.min(q / p);
        }
        if enter > leave {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::Series;
    use crate::units::Quantity;

    #[test]
    fn the_legend_avoids_a_straight_line_that_runs_through_its_corner() {
        // Two points at the far ends of a line near the top: no point lies
        // under a top corner, but the line crosses both.
        let mut plot = Plot::new(
            "p",
            Axis::new("t", Quantity::Time),
            Axis::new("x", Quantity::Length),
        );
        plot.series
            .push(Series::new("top", vec![(0.0, 1.0), (10.0, 1.0)], 0));
        plot.series
            .push(Series::new("low", vec![(0.0, 0.0), (1.0, 0.0)], 1));
        let layout = Layout::new(&plot, 800.0, 500.0, 1.0);
        let (width, height, inset) = (120.0, 40.0, 6.0);
        let corner = layout.legend_corner(&plot, width, height, inset);
        assert_eq!(
            corner,
            (layout.right - width - inset, layout.bottom - height - inset),
            "the lower right corner is the free one"
        );
        let column = (2.0, 0.0, 4.0, 10.0);
        for (a, b, area, meets) in [
            ((0.0, 5.0), (10.0, 5.0), column, true),
            ((0.0, 5.0), (1.0, 5.0), column, false),
            ((3.0, 3.0), (3.0, 3.0), column, true),
            ((0.0, 0.0), (10.0, 10.0), (6.0, 0.0, 9.0, 3.0), false),
        ] {
            assert_eq!(segment_meets_box(a, b, area), meets, "{a:?} to {b:?}");
        }
    }

    #[test]
    fn decades_hold_the_positive_values_only() {
        assert_eq!(log_decades([0.3, 50.0].into_iter()), (-1, 2));
        assert_eq!(log_decades([-5.0, 0.0, 2.0, 3.0].into_iter()), (0, 1));
        assert_eq!(log_decades([1.0, 100.0].into_iter()), (0, 2));
        assert_eq!(log_decades([0.0, f64::NAN].into_iter()), (0, 1));
    }

    #[test]
    fn decade_labels_read_plainly_or_as_powers() {
        let labels = |lo, hi| {
            log_ticks(lo, hi)
                .into_iter()
                .map(|t| t.1)
                .collect::<Vec<_>>()
        };
        assert_eq!(labels(-1, 2), ["0.1", "1", "10", "100"]);
        assert_eq!(labels(-6, -4), ["10⁻⁶", "10⁻⁵", "10⁻⁴"]);
        assert_eq!(labels(-2, 12).len(), 8, "every second decade of 14");
        assert!(log_ticks(-3, 3)
            .iter()
            .all(|(v, l)| l.parse::<f64>().unwrap() == *v));
    }

    #[test]
    fn linear_ticks_are_round_and_few() {
        let (ticks, step) = linear_ticks(0.0, 63.0);
        assert_eq!(step, 20.0);
        assert_eq!(ticks, [0.0, 20.0, 40.0, 60.0]);
        let (ticks, step) = linear_ticks(-0.013, 0.26);
        assert!(ticks.len() <= MAX_TICKS && ticks.len() >= 3);
        assert_eq!(linear_label(ticks[1], step), "0.05");
        assert_eq!(linear_label(-1e-17, 0.05), "0");
        assert_eq!(linear_label(-2.0, 1.0), "−2");
    }

    #[test]
    fn log_axes_do_not_include_zero_and_skip_non_positive_points() {
        let points = vec![(0.0, 1.0), (0.1, 2.0), (10.0, 0.5), (100.0, 1e-3)];
        let plot = Plot {
            series: vec![Series::new("", points, 0)],
            x_log: true,
            y_log: true,
            ..Plot::new(
                "p",
                Axis::new("ω/ω₀", Quantity::Dimensionless),
                Axis::new("A", Quantity::Dimensionless),
            )
        };
        let layout = Layout::new(&plot, 800.0, 600.0, 2.0);
        assert_eq!((layout.x.lo, layout.x.hi), (0.1, 100.0));
        assert_eq!((layout.y.lo, layout.y.hi), (1e-3, 10.0));
        assert_eq!(layout.px(0.0, 1.0), None);
        let (x, y) = layout.px(0.1, 10.0).unwrap();
        assert!((x - layout.left).abs() < 1e-9 && (y - layout.top).abs() < 1e-9);
        assert!((layout.x.at(0.5) - 10f64.powf(0.5)).abs() < 1e-12);
    }

    #[test]
    fn linear_axes_include_zero() {
        let plot = Plot {
            series: vec![Series::new("", vec![(1.0, 2.0), (3.0, 5.0)], 0)],
            ..Plot::new(
                "p",
                Axis::new("t", Quantity::Time),
                Axis::new("x", Quantity::Length),
            )
        };
        let layout = Layout::new(&plot, 400.0, 300.0, 1.0);
        assert_eq!(layout.x.lo, 0.0);
        assert!(layout.y.lo < 0.0 && layout.y.hi > 5.0);
    }
}
