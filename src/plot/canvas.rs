//! Draws a [`Plot`] on a `<canvas>` with plotters.
//!
//! The backing store is sized to the CSS size × devicePixelRatio and
//! plotters draws in device pixels, with fonts, margins and strokes scaled
//! by the ratio: crisp on HiDPI screens without sub-pixel snapping.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

use super::{auto_unit, Plot, Style};
use crate::i18n::t;

const PALETTE: [RGBColor; 6] = [
    RGBColor(0x1f, 0x6f, 0xeb),
    RGBColor(0xd1, 0x24, 0x2f),
    RGBColor(0x1a, 0x7f, 0x37),
    RGBColor(0x9a, 0x67, 0x00),
    RGBColor(0x82, 0x50, 0xdf),
    RGBColor(0x57, 0x60, 0x6a),
];

/// Where the plotting area lies, so a pointer position maps back to x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Left and right edge of the plotting area in CSS pixels.
    pub left: f64,
    pub right: f64,
    /// The x range in SI.
    pub x_min: f64,
    pub x_max: f64,
}

impl Frame {
    /// The SI x value under a pointer at `css_x`, clamped to the range.
    pub fn x_at(&self, css_x: f64) -> f64 {
        let f = ((css_x - self.left) / (self.right - self.left)).clamp(0.0, 1.0);
        self.x_min + f * (self.x_max - self.x_min)
    }
}

struct Range {
    min: f64,
    max: f64,
}

impl Range {
    fn of(values: impl Iterator<Item = f64>, include_zero: bool) -> Range {
        let (mut min, mut max) = values
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if !min.is_finite() {
            (min, max) = (0.0, 1.0);
        }
        if include_zero {
            min = min.min(0.0);
            max = max.max(0.0);
        }
        if max - min <= 1e-12 * max.abs().max(min.abs()).max(1e-300) {
            let half = if max == 0.0 { 1.0 } else { 0.1 * max.abs() };
            (min, max) = (min - half, max + half);
        }
        Range { min, max }
    }

    fn max_abs(&self) -> f64 {
        self.min.abs().max(self.max.abs())
    }
}

fn axis_title(symbol: &str, unit: &str) -> String {
    if unit.is_empty() {
        symbol.to_string()
    } else {
        format!("{symbol} [{unit}]")
    }
}

/// Draws `plot` with `title` on `canvas` at its current CSS size.
pub fn draw(canvas: &HtmlCanvasElement, plot: &Plot, title: &str, dpr: f64) -> Result<Frame, String> {
    let css_width = f64::from(canvas.client_width().max(200));
    let css_height = f64::from(canvas.client_height().max(150));
    let width = (css_width * dpr).round() as u32;
    let height = (css_height * dpr).round() as u32;
    if canvas.width() != width || canvas.height() != height {
        canvas.set_width(width);
        canvas.set_height(height);
    }
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no 2d context")?;
    let root = backend.into_drawing_area();
    render(&root, plot, title, dpr).map_err(|e| e.to_string())
}

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &Plot,
    title: &str,
    dpr: f64,
) -> Result<Frame, DrawingAreaErrorKind<DB::ErrorType>> {
    let px = |v: f64| (v * dpr).round() as i32;
    let font = |size: f64| ("sans-serif", size * dpr).into_font();
    root.fill(&WHITE)?;

    let xs = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .chain(plot.markers.iter().map(|m| m.x))
        .chain(plot.cursor.iter().map(|c| c.x));
    let ys = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .chain(plot.markers.iter().map(|m| m.y));
    let x_range = Range::of(xs, plot.x.include_zero);
    let y_range = Range::of(ys, plot.y.include_zero);
    let (x_unit, x_factor) = match plot.x.unit {
        Some(u) => (u, plot.x.quantity.find_unit(u).map_or(1.0, |u| u.factor)),
        None => auto_unit(plot.x.quantity, x_range.max_abs()),
    };
    let (y_unit, y_factor) = match plot.y.unit {
        Some(u) => (u, plot.y.quantity.find_unit(u).map_or(1.0, |u| u.factor)),
        None => auto_unit(plot.y.quantity, y_range.max_abs()),
    };
    let pad = 0.05 * (y_range.max - y_range.min);
    // A little room on the right so end markers and their labels show.
    let x_pad = 0.03 * (x_range.max - x_range.min);
    let (x0, x1) = (x_range.min / x_factor, (x_range.max + x_pad) / x_factor);
    let (y0, y1) = ((y_range.min - pad) / y_factor, (y_range.max + pad) / y_factor);

    let mut chart = ChartBuilder::on(root)
        .caption(title, font(14.0))
        .margin(px(10.0))
        .x_label_area_size(px(38.0))
        .y_label_area_size(px(62.0))
        .build_cartesian_2d(x0..x1, y0..y1)?;

    let x_title = axis_title(plot.x.symbol, x_unit);
    let y_title = axis_title(plot.y.symbol, y_unit);
    chart
        .configure_mesh()
        .x_desc(x_title)
        .y_desc(y_title)
        .label_style(font(11.0))
        .axis_desc_style(font(12.0))
        .light_line_style(RGBColor(0xee, 0xee, 0xee))
        .bold_line_style(RGBColor(0xd8, 0xd8, 0xd8))
        .x_labels(6)
        .y_labels(6)
        .draw()?;

    let stroke = px(2.0).max(1) as u32;
    let has_labels = plot.series.iter().any(|s| !s.label.is_empty());
    for series in &plot.series {
        let color = PALETTE[series.color % PALETTE.len()];
        let style = ShapeStyle { color: color.to_rgba(), filled: false, stroke_width: stroke };
        let points = series
            .points
            .iter()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .map(|(x, y)| (x / x_factor, y / y_factor));
        let drawn = match series.style {
            Style::Solid => chart.draw_series(LineSeries::new(points, style))?,
            Style::Dashed => chart.draw_series(DashedLineSeries::new(
                points,
                px(6.0).max(2) as u32,
                px(4.0).max(2) as u32,
                style,
            ))?,
        };
        if !series.label.is_empty() {
            let dash = series.style == Style::Dashed;
            drawn.label(t(&series.label)).legend(move |(x, y)| {
                let len = px(20.0);
                if dash {
                    PathElement::new(vec![(x, y), (x + len / 3, y)], style)
                } else {
                    PathElement::new(vec![(x, y), (x + len, y)], style)
                }
            });
        }
    }

    if let Some(cursor) = &plot.cursor {
        let c = RGBColor(0x24, 0x29, 0x2f);
        let x = cursor.x / x_factor;
        chart.draw_series(DashedLineSeries::new(
            vec![(x, y0), (x, y1)],
            px(3.0).max(1) as u32,
            px(3.0).max(1) as u32,
            ShapeStyle { color: c.mix(0.7), filled: false, stroke_width: px(1.5).max(1) as u32 },
        ))?;
    }

    for marker in &plot.markers {
        let point = (marker.x / x_factor, marker.y / y_factor);
        if !(point.0.is_finite() && point.1.is_finite()) {
            continue;
        }
        let r = px(4.0);
        let label = marker.label.clone();
        chart.draw_series(std::iter::once(
            EmptyElement::at(point)
                + Circle::new((0, 0), r, ShapeStyle { color: BLACK.to_rgba(), filled: true, stroke_width: 1 })
                + Text::new(label, (r + px(3.0), -r - px(12.0)), font(11.0)),
        ))?;
    }

    if has_labels {
        chart
            .configure_series_labels()
            .label_font(font(11.0))
            .legend_area_size(px(26.0))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(0xcc, 0xcc, 0xcc))
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
    }
    root.present()?;

    let (pixels_x, _) = chart.plotting_area().get_pixel_range();
    Ok(Frame {
        left: f64::from(pixels_x.start) / dpr,
        right: f64::from(pixels_x.end) / dpr,
        x_min: x0 * x_factor,
        x_max: x1 * x_factor,
    })
}
