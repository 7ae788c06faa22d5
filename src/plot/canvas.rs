//! Draws a [`Plot`] on a `<canvas>` with plotters.
//!
//! The backing store is sized to the CSS size × devicePixelRatio and
//! plotters draws in device pixels, with fonts, margins and strokes scaled
//! by the ratio: crisp on HiDPI screens without sub-pixel snapping.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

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
    /// The range of the finite values, widened to include zero.
    fn of(values: impl Iterator<Item = f64>) -> Range {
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
        Range { min, max }
    }

    fn max_abs(&self) -> f64 {
        self.min.abs().max(self.max.abs())
    }
}

/// A tick value without trailing zeros (`100`, `2.5`, `0.025`).
fn tick_label(value: f64) -> String {
    let text = format!("{value:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.replace('-', "−")
    }
}

fn axis_title(symbol: &str, unit: &str) -> String {
    if unit.is_empty() {
        symbol.to_string()
    } else {
        format!("{symbol} [{unit}]")
    }
}

/// Draws `plot` on `canvas` at its current CSS size (the title is the
/// page's caption, not part of the picture).
///
/// plotters draws the frame: grid, tick labels and axis titles. The curves,
/// markers, cursor and legend go straight to the 2D context, as one path per
/// curve with sub-pixel coordinates and native dashes: crisper than integer
/// pixels, and much faster than plotters' segment-wise dashes and legend.
pub fn draw(canvas: &HtmlCanvasElement, plot: &Plot, dpr: f64) -> Result<Frame, String> {
    let css_width = f64::from(canvas.client_width().max(200));
    let css_height = f64::from(canvas.client_height().max(150));
    let width = (css_width * dpr).round() as u32;
    let height = (css_height * dpr).round() as u32;
    if canvas.width() != width || canvas.height() != height {
        canvas.set_width(width);
        canvas.set_height(height);
    }
    let context: CanvasRenderingContext2d = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into().ok())
        .ok_or("no 2d context")?;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no 2d context")?;
    let root = backend.into_drawing_area();
    render(&root, &context, plot, dpr).map_err(|e| e.to_string())
}

/// Maps display-unit data coordinates to device pixels of the plotting area.
struct Mapping {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    left: f64,
    right: f64,
    top: f64,
    bottom: f64,
    x_factor: f64,
    y_factor: f64,
}

impl Mapping {
    /// Device pixels of an SI point.
    fn px(&self, x: f64, y: f64) -> (f64, f64) {
        let fx = (x / self.x_factor - self.x0) / (self.x1 - self.x0);
        let fy = (y / self.y_factor - self.y0) / (self.y1 - self.y0);
        (
            self.left + fx * (self.right - self.left),
            self.bottom - fy * (self.bottom - self.top),
        )
    }
}

fn css_color(color: RGBColor) -> String {
    format!("rgb({},{},{})", color.0, color.1, color.2)
}

/// Strokes a polyline given in device pixels.
fn stroke_pixels(
    ctx: &CanvasRenderingContext2d,
    mut points: impl Iterator<Item = (f64, f64)>,
    color: &str,
    width: f64,
    dash: &[f64],
) {
    let Some((x, y)) = points.next() else { return };
    ctx.begin_path();
    ctx.move_to(x, y);
    for (x, y) in points {
        ctx.line_to(x, y);
    }
    let pattern = js_sys::Array::new();
    for d in dash {
        pattern.push(&JsValue::from_f64(*d));
    }
    let _ = ctx.set_line_dash(&pattern);
    ctx.set_stroke_style_str(color);
    ctx.set_line_width(width);
    ctx.stroke();
}

/// The finite points of a curve, in device pixels.
fn mapped<'a>(map: &'a Mapping, points: &'a [(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + 'a {
    points
        .iter()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .map(|&(x, y)| map.px(x, y))
}

fn dash_of(style: Style, dpr: f64) -> [f64; 2] {
    match style {
        Style::Solid => [0.0, 0.0],
        Style::Dashed => [6.0 * dpr, 4.0 * dpr],
    }
}

/// Curves, cursor and markers, clipped to the plotting area.
fn draw_data(ctx: &CanvasRenderingContext2d, map: &Mapping, plot: &Plot, dpr: f64) {
    ctx.save();
    ctx.begin_path();
    ctx.rect(
        map.left,
        map.top,
        map.right - map.left,
        map.bottom - map.top,
    );
    ctx.clip();
    ctx.set_line_join("round");
    ctx.set_line_cap("butt");
    for series in &plot.series {
        let color = css_color(PALETTE[series.color % PALETTE.len()]);
        stroke_pixels(
            ctx,
            mapped(map, &series.points),
            &color,
            2.0 * dpr,
            &dash_of(series.style, dpr),
        );
    }
    if let Some(cursor) = &plot.cursor {
        let top = map.y1 * map.y_factor;
        let bottom = map.y0 * map.y_factor;
        let line = [(cursor.x, bottom), (cursor.x, top)];
        stroke_pixels(
            ctx,
            mapped(map, &line),
            "rgba(36,41,47,0.75)",
            1.5 * dpr,
            &[3.0 * dpr, 3.0 * dpr],
        );
    }
    ctx.restore();
    let _ = ctx.set_line_dash(&js_sys::Array::new());
    ctx.set_font(&format!("{}px sans-serif", 11.0 * dpr));
    // plotters leaves its own text alignment behind.
    ctx.set_text_align("left");
    ctx.set_text_baseline("bottom");
    for marker in &plot.markers {
        if !(marker.x.is_finite() && marker.y.is_finite()) {
            continue;
        }
        let (px, py) = map.px(marker.x, marker.y);
        ctx.begin_path();
        let _ = ctx.arc(px, py, 4.0 * dpr, 0.0, std::f64::consts::TAU);
        ctx.set_fill_style_str("#000");
        ctx.fill();
        if !marker.label.is_empty() {
            // Near the right edge the label goes to the left of its point.
            let width = ctx.measure_text(&marker.label).map_or(0.0, |m| m.width());
            if px + 6.0 * dpr + width > map.right {
                ctx.set_text_align("right");
                let _ = ctx.fill_text(&marker.label, px - 6.0 * dpr, py - 5.0 * dpr);
                ctx.set_text_align("left");
            } else {
                let _ = ctx.fill_text(&marker.label, px + 6.0 * dpr, py - 5.0 * dpr);
            }
        }
    }
}

/// The corner of the plotting area (upper right first) where a legend box
/// of this size hides the fewest curve points and markers.
fn legend_corner(map: &Mapping, plot: &Plot, width: f64, height: f64, inset: f64) -> (f64, f64) {
    let right = map.right - width - inset;
    let left = map.left + inset;
    let top = map.top + inset;
    let bottom = map.bottom - height - inset;
    let corners = [(right, top), (left, top), (right, bottom), (left, bottom)];
    let points: Vec<(f64, f64)> = plot
        .series
        .iter()
        .flat_map(|s| mapped(map, &s.points))
        .chain(plot.markers.iter().map(|m| map.px(m.x, m.y)))
        .collect();
    let hidden = |&(x0, y0): &(f64, f64)| {
        points
            .iter()
            .filter(|(x, y)| (x0..=x0 + width).contains(x) && (y0..=y0 + height).contains(y))
            .count()
    };
    corners
        .iter()
        .copied()
        .min_by_key(hidden)
        .unwrap_or((right, top))
}

/// The legend: a box in the corner of the plotting area where it hides least.
fn draw_legend(ctx: &CanvasRenderingContext2d, map: &Mapping, plot: &Plot, dpr: f64) {
    let entries: Vec<(String, &super::Series)> = plot
        .series
        .iter()
        .filter(|s| !s.label.is_empty())
        .map(|s| (t(&s.label), s))
        .collect();
    if entries.is_empty() {
        return;
    }
    ctx.set_font(&format!("{}px sans-serif", 11.0 * dpr));
    ctx.set_text_align("left");
    ctx.set_text_baseline("middle");
    let widest = entries
        .iter()
        .map(|(label, _)| ctx.measure_text(label).map_or(0.0, |m| m.width()))
        .fold(0.0, f64::max);
    let (pad, sample, row) = (6.0 * dpr, 20.0 * dpr, 16.0 * dpr);
    let width = pad + sample + pad + widest + pad;
    let height = pad + row * entries.len() as f64 + pad / 2.0;
    let (left, top) = legend_corner(map, plot, width, height, 6.0 * dpr);
    ctx.set_fill_style_str("rgba(255,255,255,0.88)");
    ctx.fill_rect(left, top, width, height);
    let _ = ctx.set_line_dash(&js_sys::Array::new());
    ctx.set_stroke_style_str("#ccc");
    ctx.set_line_width(dpr);
    ctx.stroke_rect(left, top, width, height);
    for (n, (label, series)) in entries.iter().enumerate() {
        let y = top + pad + row * (n as f64 + 0.5);
        let color = css_color(PALETTE[series.color % PALETTE.len()]);
        let line = [(left + pad, y), (left + pad + sample, y)];
        stroke_pixels(
            ctx,
            line.into_iter(),
            &color,
            2.0 * dpr,
            &dash_of(series.style, dpr),
        );
        ctx.set_fill_style_str("#1f2328");
        let _ = ctx.fill_text(label, left + pad + sample + pad, y);
    }
    let _ = ctx.set_line_dash(&js_sys::Array::new());
}

fn render(
    root: &DrawingArea<CanvasBackend, Shift>,
    ctx: &CanvasRenderingContext2d,
    plot: &Plot,
    dpr: f64,
) -> Result<Frame, DrawingAreaErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>> {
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
    let x_range = Range::of(xs);
    let y_range = Range::of(ys);
    let largest = x_range.max_abs().max(y_range.max_abs());
    let (x_unit, x_factor) = match plot.x.unit {
        Some(u) => (u, plot.x.quantity.find_unit(u).map_or(1.0, |u| u.factor)),
        None if plot.equal_aspect => auto_unit(plot.x.quantity, largest),
        None => auto_unit(plot.x.quantity, x_range.max_abs()),
    };
    let (y_unit, y_factor) = match plot.y.unit {
        Some(u) => (u, plot.y.quantity.find_unit(u).map_or(1.0, |u| u.factor)),
        None if plot.equal_aspect => auto_unit(plot.y.quantity, largest),
        None => auto_unit(plot.y.quantity, y_range.max_abs()),
    };
    let pad = 0.05 * (y_range.max - y_range.min);
    // A little room on the right so end markers and their labels show.
    let x_pad = 0.03 * (x_range.max - x_range.min);
    let (mut x0, mut x1) = (x_range.min / x_factor, (x_range.max + x_pad) / x_factor);
    let (mut y0, mut y1) = (
        (y_range.min - pad) / y_factor,
        (y_range.max + pad) / y_factor,
    );

    let (margin, x_labels, y_labels) = (px(10.0), px(38.0), px(62.0));
    if plot.equal_aspect {
        // Widen the range that is short for its side, about its middle.
        let (width, height) = root.dim_in_pixel();
        let area_x = f64::from(width as i32 - 2 * margin - y_labels).max(1.0);
        let area_y = f64::from(height as i32 - 2 * margin - x_labels).max(1.0);
        let per_pixel = ((x1 - x0) / area_x).max((y1 - y0) / area_y);
        let widen = |lo: &mut f64, hi: &mut f64, span: f64| {
            let middle = 0.5 * (*lo + *hi);
            (*lo, *hi) = (middle - 0.5 * span, middle + 0.5 * span);
        };
        widen(&mut x0, &mut x1, per_pixel * area_x);
        widen(&mut y0, &mut y1, per_pixel * area_y);
    }

    let mut chart = ChartBuilder::on(root)
        .margin(margin)
        .x_label_area_size(x_labels)
        .y_label_area_size(y_labels)
        .build_cartesian_2d(x0..x1, y0..y1)?;

    chart
        .configure_mesh()
        .x_desc(axis_title(plot.x.symbol, x_unit))
        .y_desc(axis_title(plot.y.symbol, y_unit))
        .label_style(font(11.0))
        .axis_desc_style(font(12.0))
        .max_light_lines(1)
        .light_line_style(RGBColor(0xf0, 0xf0, 0xf0))
        .bold_line_style(RGBColor(0xd8, 0xd8, 0xd8))
        .x_labels(6)
        .y_labels(6)
        .x_label_formatter(&|v| tick_label(*v))
        .y_label_formatter(&|v| tick_label(*v))
        .draw()?;

    let (pixels_x, pixels_y) = chart.plotting_area().get_pixel_range();
    let map = Mapping {
        x0,
        x1,
        y0,
        y1,
        left: f64::from(pixels_x.start),
        right: f64::from(pixels_x.end),
        top: f64::from(pixels_y.start),
        bottom: f64::from(pixels_y.end),
        x_factor,
        y_factor,
    };
    draw_data(ctx, &map, plot, dpr);

    draw_legend(ctx, &map, plot, dpr);
    root.present()?;

    Ok(Frame {
        left: map.left / dpr,
        right: map.right / dpr,
        x_min: x0 * x_factor,
        x_max: x1 * x_factor,
    })
}
