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

/// What a scale needs of the values on an axis: the least and greatest
/// finite ones, and the least and greatest positive ones (for a log axis).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extent {
    min: f64,
    max: f64,
    positive_min: f64,
    positive_max: f64,
}

impl Extent {
    const EMPTY: Extent = Extent {
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
        positive_min: f64::INFINITY,
        positive_max: f64::NEG_INFINITY,
    };

    fn with(self, v: f64) -> Extent {
        if !v.is_finite() {
            return self;
        }
        let mut e = Extent {
            min: self.min.min(v),
            max: self.max.max(v),
            ..self
        };
        if v > 0.0 {
            e.positive_min = e.positive_min.min(v);
            e.positive_max = e.positive_max.max(v);
        }
        e
    }

    /// The span of a linear axis, widened to include zero; a single value
    /// gets some room around it.
    pub fn linear_span(&self) -> (f64, f64) {
        let (mut min, mut max) = (self.min, self.max);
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

    /// The whole decades `(10^lo, 10^hi)` that hold the positive values
    /// divided by `factor` (zero and negative values cannot be shown on a log
    /// axis); at least one decade, and `(1, 10)` when there is no positive value.
    pub fn log_decades(&self, factor: f64) -> (i32, i32) {
        if !self.positive_min.is_finite() {
            return (0, 1);
        }
        // A tolerance keeps a value of exactly 10ⁿ (after unit scaling) on its decade.
        let lo = ((self.positive_min / factor).log10() + 1e-9).floor() as i32;
        let hi = (((self.positive_max / factor).log10() - 1e-9).ceil() as i32).max(lo + 1);
        (lo, hi)
    }

    /// The largest magnitude a linear axis shows, or the largest value a log
    /// axis shows: what its unit is chosen for.
    fn largest(&self, log: bool) -> f64 {
        if log {
            self.positive_max.max(0.0)
        } else {
            let (lo, hi) = self.linear_span();
            lo.abs().max(hi.abs())
        }
    }
}

/// The x and y extents of a plot's curves and shaded areas. They are most of
/// the work of a [`Layout`], and a plot whose curves did not change keeps them.
pub fn curve_extents(plot: &Plot) -> (Extent, Extent) {
    let points = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .chain(plot.fills.iter().flat_map(|f| f.points.iter()));
    points.fold((Extent::EMPTY, Extent::EMPTY), |(x, y), p| {
        (x.with(p.0), y.with(p.1))
    })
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
        .find(|step| ((span / step).floor() as usize) < MAX_TICKS)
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
    /// The layout of `plot` on a canvas of `width` × `height` device pixels,
    /// with the extents of its curves from [`curve_extents`].
    pub fn new(plot: &Plot, curves: (Extent, Extent), width: f64, height: f64, dpr: f64) -> Layout {
        // The markers and the cursor stay in view too.
        let x_values = curves.0;
        let x_values = plot.markers.iter().fold(x_values, |e, m| e.with(m.x));
        let x_values = plot.cursor.iter().fold(x_values, |e, c| e.with(c.x));
        let y_values = plot.markers.iter().fold(curves.1, |e, m| e.with(m.y));
        let left = (MARGIN + Y_LABEL_AREA) * dpr;
        let right = (width - MARGIN * dpr).max(left + 1.0);
        let top = MARGIN * dpr;
        let bottom = (height - (MARGIN + X_LABEL_AREA) * dpr).max(top + 1.0);
        let largest_x = x_values.largest(plot.x_log);
        let largest_y = y_values.largest(plot.y_log);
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
            let (lo, hi) = x_values.log_decades(x_factor);
            Scale {
                lo: decade(lo),
                hi: decade(hi),
                decades: Some((lo, hi)),
                factor: x_factor,
                unit: x_unit,
            }
        } else {
            let (lo, hi) = x_values.linear_span();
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
            let (lo, hi) = y_values.log_decades(y_factor);
            Scale {
                lo: decade(lo),
                hi: decade(hi),
                decades: Some((lo, hi)),
                factor: y_factor,
                unit: y_unit,
            }
        } else {
            let (lo, hi) = y_values.linear_span();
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

    /// The places a legend box of `width` × `height` device pixels may go:
    /// the corners of the plotting area, `inset` from its edges, upper right
    /// first.
    pub fn legend_places(&self, width: f64, height: f64, inset: f64) -> [(f64, f64); 4] {
        let right = self.right - width - inset;
        let left = self.left + inset;
        let top = self.top + inset;
        let bottom = self.bottom - height - inset;
        [(right, top), (left, top), (right, bottom), (left, bottom)]
    }

    /// How many curve segments cross each of the `places` of a legend box: a
    /// segment counts even when both its ends lie outside the box, as a long
    /// straight line does. It depends on the curves alone, so a plot whose
    /// curves did not change can keep it.
    pub fn curves_under(
        &self,
        plot: &Plot,
        places: &[(f64, f64); 4],
        width: f64,
        height: f64,
    ) -> [usize; 4] {
        let mut hidden = [0usize; 4];
        for series in &plot.series {
            let mut points = series.points.iter().map(|&(x, y)| self.px(x, y));
            let mut previous = points.next().flatten();
            if let (Some(only), 1) = (previous, series.points.len()) {
                count_under(&mut hidden, places, width, height, only, only);
            }
            for point in points {
                if let (Some(a), Some(b)) = (previous, point) {
                    count_under(&mut hidden, places, width, height, a, b);
                }
                previous = point;
            }
        }
        hidden
    }

    /// The place that hides the fewest curve segments (`curves`, from
    /// [`Layout::curves_under`]) and markers; the earlier one on a tie.
    pub fn least_hidden(
        &self,
        plot: &Plot,
        places: &[(f64, f64); 4],
        width: f64,
        height: f64,
        curves: [usize; 4],
    ) -> (f64, f64) {
        let mut hidden = curves;
        for marker in &plot.markers {
            if let Some(at) = self.px(marker.x, marker.y) {
                count_under(&mut hidden, places, width, height, at, at);
            }
        }
        let best = (0..4).min_by_key(|&n| hidden[n]).unwrap_or(0);
        places[best]
    }
}

/// Where the labels of markers go, as the top-left corners of their boxes
/// (device pixels). Each goes beside its point (`points[i]`, a label of
/// `sizes[i]` = width × height), on the first side, of above right, above
/// left, below right and below left, where it stays within `(left, right)`
/// and above `bottom`, and covers no earlier label and no other point. If no
/// side is free, the first side that fits: labels of points that lie close
/// together then overlap as little as this can help.
pub fn label_places(
    points: &[(f64, f64)],
    sizes: &[(f64, f64)],
    (left, right, bottom): (f64, f64, f64),
    dpr: f64,
) -> Vec<(f64, f64)> {
    let (gap_x, gap_y, dot) = (6.0 * dpr, 5.0 * dpr, 4.0 * dpr);
    let overlaps = |a: (f64, f64, f64, f64), b: (f64, f64, f64, f64)| {
        a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
    };
    let mut placed: Vec<(f64, f64, f64, f64)> = Vec::with_capacity(points.len());
    points
        .iter()
        .zip(sizes)
        .enumerate()
        .map(|(n, (&(px, py), &(width, height)))| {
            let sides = [
                (px + gap_x, py - gap_y - height),
                (px - gap_x - width, py - gap_y - height),
                (px + gap_x, py + gap_y),
                (px - gap_x - width, py + gap_y),
            ];
            let fits =
                |&(x, y): &(f64, f64)| x >= left && x + width <= right && y + height <= bottom;
            let free = |&(x, y): &(f64, f64)| {
                let label = (x, y, x + width, y + height);
                placed.iter().all(|&other| !overlaps(label, other))
                    && points.iter().enumerate().all(|(m, &(qx, qy))| {
                        m == n || !overlaps(label, (qx - dot, qy - dot, qx + dot, qy + dot))
                    })
            };
            let (x, y) = sides
                .iter()
                .find(|side| fits(side) && free(side))
                .or_else(|| sides.iter().find(|side| fits(side)))
                .copied()
                .unwrap_or(sides[0]);
            placed.push((x, y, x + width, y + height));
            (x, y)
        })
        .collect()
}

/// Adds one to each place whose box the segment from `a` to `b` meets.
fn count_under(
    hidden: &mut [usize; 4],
    places: &[(f64, f64); 4],
    width: f64,
    height: f64,
    a: (f64, f64),
    b: (f64, f64),
) {
    for (n, &(x0, y0)) in places.iter().enumerate() {
        if segment_meets_box(a, b, (x0, y0, x0 + width, y0 + height)) {
            hidden[n] += 1;
        }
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
        let layout = Layout::new(&plot, curve_extents(&plot), 800.0, 500.0, 1.0);
        let (width, height, inset) = (120.0, 40.0, 6.0);
        let places = layout.legend_places(width, height, inset);
        let curves = layout.curves_under(&plot, &places, width, height);
        let corner = layout.least_hidden(&plot, &places, width, height, curves);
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
    fn labels_of_close_markers_do_not_overlap() {
        let area = (0.0, 400.0, 300.0);
        // Two points 10 px apart: the second label moves off the first.
        let points = [(100.0, 100.0), (110.0, 102.0)];
        let sizes = [(48.0, 13.0), (30.0, 13.0)];
        let places = label_places(&points, &sizes, area, 1.0);
        assert_eq!(places[0], (106.0, 82.0), "above right, as alone");
        let boxes: Vec<_> = places
            .iter()
            .zip(&sizes)
            .map(|(&(x, y), &(w, h))| (x, y, x + w, y + h))
            .collect();
        let (a, b) = (boxes[0], boxes[1]);
        assert!(
            !(a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3),
            "{a:?} and {b:?} overlap"
        );
        // At the right edge the label goes left of its point.
        let edge = label_places(&[(395.0, 100.0)], &[(40.0, 13.0)], area, 1.0);
        assert_eq!(edge[0], (349.0, 82.0));
    }

    #[test]
    fn decades_hold_the_positive_values_only() {
        let extent = |values: &[f64]| values.iter().fold(Extent::EMPTY, |e, &v| e.with(v));
        let decades = |values: &[f64]| extent(values).log_decades(1.0);
        assert_eq!(decades(&[0.3, 50.0]), (-1, 2));
        assert_eq!(decades(&[-5.0, 0.0, 2.0, 3.0]), (0, 1));
        assert_eq!(decades(&[1.0, 100.0]), (0, 2));
        assert_eq!(decades(&[0.0, f64::NAN]), (0, 1));
        assert_eq!(extent(&[3.0, 7.0]).log_decades(10.0), (-1, 0));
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
        let layout = Layout::new(&plot, curve_extents(&plot), 800.0, 600.0, 2.0);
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
        let layout = Layout::new(&plot, curve_extents(&plot), 400.0, 300.0, 1.0);
        assert_eq!(layout.x.lo, 0.0);
        assert!(layout.y.lo < 0.0 && layout.y.hi > 5.0);
    }
}
