//! Draws a [`Plot`] on a `<canvas>` with its 2D context.
//!
//! The backing store is sized to the CSS size × devicePixelRatio and every
//! coordinate, font, margin and stroke is in device pixels: crisp on HiDPI
//! screens without sub-pixel snapping.
//!
//! What depends only on the axes and the curves (frame, grid, tick labels,
//! axis titles, shaded areas, curves) is drawn once into an offscreen layer
//! and kept while it stays the same, as is the legend; a change of only the
//! cursor or the markers (a drag of the probe cursor) copies the layers and
//! draws just those. Fonts are set once per layer, and text widths are
//! measured once per label.

use std::collections::HashMap;

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::scale::{Layout, Scale, MARGIN};
use super::{Axis, Emphasis, Fill, Plot, Series, Style};
use crate::i18n::t;

const PALETTE: [(u8, u8, u8); 6] = [
    (0x1f, 0x6f, 0xeb),
    (0xd1, 0x24, 0x2f),
    (0x1a, 0x7f, 0x37),
    (0x9a, 0x67, 0x00),
    (0x82, 0x50, 0xdf),
    (0x57, 0x60, 0x6a),
];
const TEXT: &str = "#1f2328";

fn rgba(color: usize, alpha: f64) -> String {
    let (r, g, b) = PALETTE[color % PALETTE.len()];
    format!("rgba({r},{g},{b},{alpha})")
}

/// Where the plotting area lies, so a pointer position maps back to x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Left and right edge of the plotting area in CSS pixels.
    pub left: f64,
    pub right: f64,
    x: Scale,
}

impl Frame {
    /// The SI x value under a pointer at `css_x`, clamped to the range.
    pub fn x_at(&self, css_x: f64) -> f64 {
        self.x
            .at(((css_x - self.left) / (self.right - self.left)).clamp(0.0, 1.0))
    }

    /// The SI x value at the left end of the axis.
    pub fn x_min(&self) -> f64 {
        self.x.at(0.0)
    }

    /// The SI x value at the right end of the axis.
    pub fn x_max(&self) -> f64 {
        self.x.at(1.0)
    }
}

/// A canvas of the page's size that is not in the document.
struct Layer {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
}

fn context_of(canvas: &HtmlCanvasElement) -> Result<CanvasRenderingContext2d, String> {
    canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into().ok())
        .ok_or_else(|| "no 2d context".to_string())
}

impl Layer {
    fn new() -> Result<Layer, String> {
        let canvas: HtmlCanvasElement = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.create_element("canvas").ok())
            .and_then(|c| c.dyn_into().ok())
            .ok_or("cannot create a canvas")?;
        let ctx = context_of(&canvas)?;
        Ok(Layer { canvas, ctx })
    }

    /// Sets the size in device pixels; true if it changed (which clears it).
    fn resize(&self, width: u32, height: u32) -> bool {
        let changed = self.canvas.width() != width || self.canvas.height() != height;
        if changed {
            self.canvas.set_width(width);
            self.canvas.set_height(height);
        }
        changed
    }
}

/// What the base layer shows; it is redrawn only when this changes.
#[derive(PartialEq)]
struct BaseKey {
    layout: Layout,
    x: Axis,
    y: Axis,
    series: Vec<Series>,
    fills: Vec<Fill>,
}

/// One legend line: its text and how its sample is drawn.
#[derive(Clone, PartialEq)]
enum LegendSample {
    Line { color: usize, style: Style, emphasis: Emphasis },
    Area { color: usize },
}

/// A plot's canvas with its cached layers.
pub struct PlotCanvas {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    base: Layer,
    base_key: Option<BaseKey>,
    legend: Layer,
    legend_key: Option<(Vec<(String, LegendSample)>, u64)>,
    /// Widths of marker labels in device pixels, at the dpr of `widths_dpr`.
    widths: HashMap<String, f64>,
    widths_dpr: f64,
}

impl PlotCanvas {
    pub fn new(canvas: HtmlCanvasElement) -> Result<PlotCanvas, String> {
        let ctx = context_of(&canvas)?;
        Ok(PlotCanvas {
            canvas,
            ctx,
            base: Layer::new()?,
            base_key: None,
            legend: Layer::new()?,
            legend_key: None,
            widths: HashMap::new(),
            widths_dpr: 0.0,
        })
    }

    /// Draws `plot` at `css_width` × `css_height` (the canvas's CSS box, as
    /// the ResizeObserver reported it: no layout is read here).
    pub fn draw(&mut self, plot: &Plot, css_width: f64, css_height: f64, dpr: f64) -> Frame {
        let width = (css_width.max(200.0) * dpr).round() as u32;
        let height = (css_height.max(150.0) * dpr).round() as u32;
        if self.canvas.width() != width || self.canvas.height() != height {
            self.canvas.set_width(width);
            self.canvas.set_height(height);
        }
        if self.base.resize(width, height) {
            self.base_key = None;
        }
        let layout = Layout::new(plot, f64::from(width), f64::from(height), dpr);
        let base_current = self.base_key.as_ref().is_some_and(|k| {
            k.layout == layout
                && k.x == plot.x
                && k.y == plot.y
                && k.series == plot.series
                && k.fills == plot.fills
        });
        if !base_current {
            draw_base(&self.base.ctx, &layout, plot);
            self.base_key = Some(BaseKey {
                layout: layout.clone(),
                x: plot.x.clone(),
                y: plot.y.clone(),
                series: plot.series.clone(),
                fills: plot.fills.clone(),
            });
        }
        let ctx = &self.ctx;
        let _ = ctx.draw_image_with_html_canvas_element(&self.base.canvas, 0.0, 0.0);
        if dpr != self.widths_dpr {
            self.widths.clear();
            self.widths_dpr = dpr;
        }
        draw_cursor_and_markers(ctx, &layout, plot, &mut self.widths);
        self.draw_legend(&layout, plot);
        Frame {
            left: layout.left / dpr,
            right: layout.right / dpr,
            x: layout.x,
        }
    }

    /// Blanks the canvas (the plot has no data while inputs are invalid).
    pub fn clear(&self) {
        self.ctx.clear_rect(
            0.0,
            0.0,
            f64::from(self.canvas.width()),
            f64::from(self.canvas.height()),
        );
    }

    /// The legend, from its layer, in the corner of the plotting area where
    /// it hides the fewest curve points and markers.
    fn draw_legend(&mut self, layout: &Layout, plot: &Plot) {
        let entries: Vec<(String, LegendSample)> = plot
            .series
            .iter()
            .filter(|s| !s.label.is_empty())
            .map(|s| {
                let sample = LegendSample::Line {
                    color: s.color,
                    style: s.style,
                    emphasis: s.emphasis,
                };
                (t(&s.label), sample)
            })
            .chain(
                plot.fills
                    .iter()
                    .filter(|f| !f.label.is_empty())
                    .map(|f| (t(&f.label), LegendSample::Area { color: f.color })),
            )
            .collect();
        if entries.is_empty() {
            return;
        }
        let dpr = layout.dpr;
        let key = (entries, dpr.to_bits());
        if self.legend_key.as_ref() != Some(&key) {
            draw_legend_layer(&self.legend, &key.0, dpr);
            self.legend_key = Some(key);
        }
        let (width, height) = (
            f64::from(self.legend.canvas.width()),
            f64::from(self.legend.canvas.height()),
        );
        let (left, top) = legend_corner(layout, plot, width, height, 6.0 * dpr);
        let _ = self
            .ctx
            .draw_image_with_html_canvas_element(&self.legend.canvas, left, top);
    }
}

/// A polyline through device pixels; a point a log axis cannot show breaks it.
fn trace(ctx: &CanvasRenderingContext2d, layout: &Layout, points: &[(f64, f64)]) {
    ctx.begin_path();
    let mut pen_down = false;
    for &(x, y) in points {
        match layout.px(x, y) {
            Some((px, py)) if pen_down => ctx.line_to(px, py),
            Some((px, py)) => {
                ctx.move_to(px, py);
                pen_down = true;
            }
            None => pen_down = false,
        }
    }
}

fn set_dash(ctx: &CanvasRenderingContext2d, dash: &[f64]) {
    let pattern = js_sys::Array::new();
    for d in dash {
        pattern.push(&JsValue::from_f64(*d));
    }
    let _ = ctx.set_line_dash(&pattern);
}

fn dash_of(style: Style, dpr: f64) -> Vec<f64> {
    match style {
        Style::Solid => Vec::new(),
        Style::Dashed => vec![6.0 * dpr, 4.0 * dpr],
    }
}

/// Stroke width (CSS pixels) and opacity of a curve of this emphasis.
fn stroke_of(emphasis: Emphasis) -> (f64, f64) {
    match emphasis {
        Emphasis::Normal => (2.0, 1.0),
        Emphasis::Strong => (3.0, 1.0),
        Emphasis::Faint => (1.25, 0.5),
    }
}

fn clip_to_area(ctx: &CanvasRenderingContext2d, layout: &Layout) {
    ctx.begin_path();
    ctx.rect(
        layout.left,
        layout.top,
        layout.right - layout.left,
        layout.bottom - layout.top,
    );
    ctx.clip();
}

/// A coordinate on the middle of a device pixel, so 1-pixel lines are sharp.
fn crisp(v: f64) -> f64 {
    v.floor() + 0.5
}

/// The frame, grid, tick labels, axis titles, shaded areas and curves.
fn draw_base(ctx: &CanvasRenderingContext2d, layout: &Layout, plot: &Plot) {
    let dpr = layout.dpr;
    let (width, height) = (
        f64::from(ctx.canvas().map_or(0, |c| c.width())),
        f64::from(ctx.canvas().map_or(0, |c| c.height())),
    );
    ctx.set_fill_style_str("#fff");
    ctx.fill_rect(0.0, 0.0, width, height);
    let (x_ticks, x_minor) = layout.x.ticks();
    let (y_ticks, y_minor) = layout.y.ticks();
    let x_px = |v: f64| crisp(layout.left + layout.x.display_fraction(v) * (layout.right - layout.left));
    let y_px = |v: f64| crisp(layout.bottom - layout.y.display_fraction(v) * (layout.bottom - layout.top));

    // Grid: the light lines, then the ones at the labelled ticks, one path each.
    let _ = ctx.set_line_dash(&js_sys::Array::new());
    ctx.set_line_width(1.0);
    for (color, xs, ys) in [
        ("#f0f0f0", x_minor.clone(), y_minor.clone()),
        (
            "#d8d8d8",
            x_ticks.iter().map(|t| t.0).collect::<Vec<_>>(),
            y_ticks.iter().map(|t| t.0).collect::<Vec<_>>(),
        ),
    ] {
        ctx.begin_path();
        for x in xs {
            ctx.move_to(x_px(x), layout.top);
            ctx.line_to(x_px(x), layout.bottom);
        }
        for y in ys {
            ctx.move_to(layout.left, y_px(y));
            ctx.line_to(layout.right, y_px(y));
        }
        ctx.set_stroke_style_str(color);
        ctx.stroke();
    }

    ctx.save();
    clip_to_area(ctx, layout);
    for fill in &plot.fills {
        trace(ctx, layout, &fill.points);
        ctx.close_path();
        ctx.set_fill_style_str(&rgba(fill.color, 0.16));
        ctx.fill();
    }
    ctx.set_line_join("round");
    ctx.set_line_cap("butt");
    // Faint curves first, so that the current case lies on top of its family.
    let order = |e: Emphasis| match e {
        Emphasis::Faint => 0,
        Emphasis::Normal => 1,
        Emphasis::Strong => 2,
    };
    let mut series: Vec<&Series> = plot.series.iter().collect();
    series.sort_by_key(|s| order(s.emphasis));
    for s in series {
        let (line, alpha) = stroke_of(s.emphasis);
        trace(ctx, layout, &s.points);
        set_dash(ctx, &dash_of(s.style, dpr));
        ctx.set_stroke_style_str(&rgba(s.color, alpha));
        ctx.set_line_width(line * dpr);
        ctx.stroke();
    }
    ctx.restore();

    // Axis lines and tick marks.
    let _ = ctx.set_line_dash(&js_sys::Array::new());
    let tick = 5.0 * dpr;
    let (left, bottom) = (crisp(layout.left), crisp(layout.bottom));
    ctx.begin_path();
    ctx.move_to(left, layout.top);
    ctx.line_to(left, bottom);
    ctx.line_to(layout.right, bottom);
    for (x, _) in &x_ticks {
        ctx.move_to(x_px(*x), bottom);
        ctx.line_to(x_px(*x), bottom + tick);
    }
    for (y, _) in &y_ticks {
        ctx.move_to(left, y_px(*y));
        ctx.line_to(left - tick, y_px(*y));
    }
    ctx.set_line_width(1.0);
    ctx.set_stroke_style_str("#000");
    ctx.stroke();

    // Tick labels: one font for all of them.
    ctx.set_fill_style_str(TEXT);
    ctx.set_font(&format!("{}px sans-serif", 11.0 * dpr));
    ctx.set_text_align("center");
    ctx.set_text_baseline("top");
    for (x, label) in &x_ticks {
        let _ = ctx.fill_text(&crate::i18n::number(label), x_px(*x), bottom + tick + 3.0 * dpr);
    }
    ctx.set_text_align("right");
    ctx.set_text_baseline("middle");
    for (y, label) in &y_ticks {
        let _ = ctx.fill_text(&crate::i18n::number(label), left - tick - 3.0 * dpr, y_px(*y));
    }

    ctx.set_font(&format!("{}px sans-serif", 12.0 * dpr));
    ctx.set_text_align("center");
    ctx.set_text_baseline("bottom");
    let _ = ctx.fill_text(
        &axis_title(plot.x.symbol, layout.x.unit),
        0.5 * (layout.left + layout.right),
        height - MARGIN * dpr,
    );
    ctx.save();
    let _ = ctx.translate(MARGIN * dpr, 0.5 * (layout.top + layout.bottom));
    let _ = ctx.rotate(-std::f64::consts::FRAC_PI_2);
    ctx.set_text_baseline("top");
    let _ = ctx.fill_text(&axis_title(plot.y.symbol, layout.y.unit), 0.0, 0.0);
    ctx.restore();
}

fn axis_title(symbol: &str, unit: &str) -> String {
    if unit.is_empty() {
        symbol.to_string()
    } else {
        format!("{symbol} [{unit}]")
    }
}

/// The probe cursor and the marked points with their labels.
fn draw_cursor_and_markers(
    ctx: &CanvasRenderingContext2d,
    layout: &Layout,
    plot: &Plot,
    widths: &mut HashMap<String, f64>,
) {
    let dpr = layout.dpr;
    if let Some(cursor) = &plot.cursor {
        if let Some((x, _)) = layout.px(cursor.x, layout.y.at(0.5)) {
            ctx.save();
            clip_to_area(ctx, layout);
            ctx.begin_path();
            ctx.move_to(x, layout.bottom);
            ctx.line_to(x, layout.top);
            set_dash(ctx, &[3.0 * dpr, 3.0 * dpr]);
            ctx.set_line_cap("butt");
            ctx.set_stroke_style_str("rgba(36,41,47,0.75)");
            ctx.set_line_width(1.5 * dpr);
            ctx.stroke();
            ctx.restore();
        }
    }
    if plot.markers.is_empty() {
        return;
    }
    ctx.set_font(&format!("{}px sans-serif", 11.0 * dpr));
    ctx.set_text_baseline("bottom");
    for marker in &plot.markers {
        let Some((px, py)) = layout.px(marker.x, marker.y) else {
            continue;
        };
        ctx.begin_path();
        let _ = ctx.arc(px, py, 4.0 * dpr, 0.0, std::f64::consts::TAU);
        ctx.set_fill_style_str("#000");
        ctx.fill();
        if !marker.label.is_empty() {
            let width = *widths
                .entry(marker.label.clone())
                .or_insert_with(|| ctx.measure_text(&marker.label).map_or(0.0, |m| m.width()));
            // Near the right edge the label goes to the left of its point.
            if px + 6.0 * dpr + width > layout.right {
                ctx.set_text_align("right");
                let _ = ctx.fill_text(&marker.label, px - 6.0 * dpr, py - 5.0 * dpr);
            } else {
                ctx.set_text_align("left");
                let _ = ctx.fill_text(&marker.label, px + 6.0 * dpr, py - 5.0 * dpr);
            }
        }
    }
}

/// Draws the legend box into its own layer, sized to fit it.
fn draw_legend_layer(layer: &Layer, entries: &[(String, LegendSample)], dpr: f64) {
    let ctx = &layer.ctx;
    let font = format!("{}px sans-serif", 11.0 * dpr);
    ctx.set_font(&font);
    let widest = entries
        .iter()
        .map(|(label, _)| ctx.measure_text(label).map_or(0.0, |m| m.width()))
        .fold(0.0, f64::max);
    let (pad, sample, row) = (6.0 * dpr, 20.0 * dpr, 16.0 * dpr);
    let width = (pad + sample + pad + widest + pad).ceil();
    let height = (pad + row * entries.len() as f64 + pad / 2.0).ceil();
    layer.resize(width as u32, height as u32);
    // Resizing resets the context's state: set it again.
    ctx.clear_rect(0.0, 0.0, width, height);
    ctx.set_font(&font);
    ctx.set_text_align("left");
    ctx.set_text_baseline("middle");
    ctx.set_fill_style_str("rgba(255,255,255,0.88)");
    ctx.fill_rect(0.0, 0.0, width, height);
    ctx.set_stroke_style_str("#ccc");
    ctx.set_line_width(dpr);
    ctx.stroke_rect(0.5 * dpr, 0.5 * dpr, width - dpr, height - dpr);
    for (n, (label, sample_kind)) in entries.iter().enumerate() {
        let y = pad + row * (n as f64 + 0.5);
        match sample_kind {
            LegendSample::Line { color, style, emphasis } => {
                let (line, alpha) = stroke_of(*emphasis);
                ctx.begin_path();
                ctx.move_to(pad, y);
                ctx.line_to(pad + sample, y);
                set_dash(ctx, &dash_of(*style, dpr));
                ctx.set_stroke_style_str(&rgba(*color, alpha));
                ctx.set_line_width(line * dpr);
                ctx.stroke();
                let _ = ctx.set_line_dash(&js_sys::Array::new());
            }
            LegendSample::Area { color } => {
                let side = 10.0 * dpr;
                ctx.set_fill_style_str(&rgba(*color, 0.16));
                ctx.fill_rect(pad + 0.5 * (sample - side), y - 0.5 * side, side, side);
                ctx.set_stroke_style_str(&rgba(*color, 0.8));
                ctx.set_line_width(dpr);
                ctx.stroke_rect(pad + 0.5 * (sample - side), y - 0.5 * side, side, side);
            }
        }
        ctx.set_fill_style_str(TEXT);
        let _ = ctx.fill_text(label, pad + sample + pad, y);
    }
}

/// The corner of the plotting area (upper right first) where a legend box
/// of this size hides the fewest curve points and markers.
fn legend_corner(layout: &Layout, plot: &Plot, width: f64, height: f64, inset: f64) -> (f64, f64) {
    let right = layout.right - width - inset;
    let left = layout.left + inset;
    let top = layout.top + inset;
    let bottom = layout.bottom - height - inset;
    let corners = [(right, top), (left, top), (right, bottom), (left, bottom)];
    let mut hidden = [0usize; 4];
    let points = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .chain(plot.markers.iter().map(|m| (m.x, m.y)))
        .filter_map(|(x, y)| layout.px(x, y));
    for (x, y) in points {
        for (count, (x0, y0)) in hidden.iter_mut().zip(corners) {
            if (x0..=x0 + width).contains(&x) && (y0..=y0 + height).contains(&y) {
                *count += 1;
            }
        }
    }
    let best = (0..4).min_by_key(|&n| hidden[n]).unwrap_or(0);
    corners[best]
}
