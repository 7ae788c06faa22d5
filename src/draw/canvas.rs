//! Draws a [`Plot`] on a `<canvas>`: plotters draws the chart frame, the
//! 2D context the data.
//!
//! The backing store is sized to the CSS size × devicePixelRatio and every
//! coordinate, font, margin and stroke is in device pixels: crisp on HiDPI
//! screens without sub-pixel snapping.
//!
//! What depends only on the axes and the curves (frame, grid, tick labels,
//! axis titles, shaded areas, curves) is the base. New data draws the base
//! straight onto the canvas; the first change of only the cursor or the
//! markers after it (a drag of the probe cursor) draws it once more into an
//! offscreen layer, and every further such change copies back from that layer
//! just the boxes that the cursor, markers, labels and legend covered, and
//! draws them anew. The legend has a layer of its own, redrawn when its
//! entries change. Fonts are set once per layer, and text widths are measured
//! once per label.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::present::{label, localise};
use impacts_core::plot::scale::{curve_extents, label_places, Extent, Layout, Scale, MARGIN};
use impacts_core::plot::simplify::Simplifier;
use impacts_core::plot::{Axis, Emphasis, Fill, Plot, Series, Style};

/// Eight colours: a family of seven curves (Figs. 7.5–7.8) and a current
/// case outside it each get their own.
const PALETTE: [(u8, u8, u8); 8] = [
    (0x1f, 0x6f, 0xeb),
    (0xd1, 0x24, 0x2f),
    (0x1a, 0x7f, 0x37),
    (0x9a, 0x67, 0x00),
    (0x82, 0x50, 0xdf),
    (0x57, 0x60, 0x6a),
    (0x0e, 0x7c, 0x86),
    (0xbf, 0x38, 0x89),
];
const TEXT: &str = "#1f2328";
/// The height of a marker label's box in CSS pixels (11 px text).
const LABEL_HEIGHT: f64 = 13.0;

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
    /// The frame in which [`PlotCanvas::draw`] draws `plot` at this size: it
    /// depends on the data and the size alone, so the page knows it without
    /// asking the worker that draws.
    pub fn of(plot: &Plot, css_width: f64, css_height: f64, dpr: f64) -> Frame {
        let (width, height) = device_size(css_width, css_height, dpr);
        let layout = Layout::new(
            plot,
            curve_extents(plot),
            f64::from(width),
            f64::from(height),
            dpr,
        );
        Frame::from_layout(&layout)
    }

    fn from_layout(layout: &Layout) -> Frame {
        Frame {
            left: layout.left / layout.dpr,
            right: layout.right / layout.dpr,
            x: layout.x,
        }
    }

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

/// The backing store's size in device pixels for a canvas of this CSS size
/// (at least 200 × 150 CSS pixels).
fn device_size(css_width: f64, css_height: f64, dpr: f64) -> (u32, u32) {
    (
        (css_width.max(200.0) * dpr).round() as u32,
        (css_height.max(150.0) * dpr).round() as u32,
    )
}

/// A canvas of the page's size that is not in the document.
struct Layer {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
}

/// The 2D context of `canvas`. In the plot worker (`src/ui/plot_worker.rs`)
/// the canvas is an `OffscreenCanvas` and the context its own kind, which
/// offers every method used here: the page's types stand for both.
fn context_of(canvas: &HtmlCanvasElement) -> Result<CanvasRenderingContext2d, String> {
    canvas
        .get_context("2d")
        .ok()
        .flatten()
        .map(JsCast::unchecked_into)
        .ok_or_else(|| "no 2d context".to_string())
}

impl Layer {
    /// A canvas outside the document: an element on the page, an
    /// `OffscreenCanvas` in a worker (which has no document).
    fn new() -> Result<Layer, String> {
        let canvas: HtmlCanvasElement = match web_sys::window().and_then(|w| w.document()) {
            Some(document) => document
                .create_element("canvas")
                .ok()
                .and_then(|c| c.dyn_into().ok()),
            None => web_sys::OffscreenCanvas::new(1, 1)
                .ok()
                .map(JsCast::unchecked_into),
        }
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

/// A box in device pixels: left, top, right, bottom.
type Bounds = [f64; 4];

/// What the base layer shows; it is redrawn only when this changes.
struct BaseKey {
    layout: Layout,
    x: Axis,
    y: Axis,
    series: Vec<Series>,
    fills: Vec<Fill>,
    /// The extents of `series` and `fills`.
    extents: (Extent, Extent),
}

/// One legend line: its text and how its sample is drawn.
#[derive(Clone, PartialEq)]
enum LegendSample {
    Line {
        color: usize,
        style: Style,
        emphasis: Emphasis,
    },
    Area {
        color: usize,
    },
}

/// A plot's canvas with its cached layers.
pub struct PlotCanvas {
    view: Layer,
    base: Layer,
    /// What the canvas's base shows now.
    base_key: Option<BaseKey>,
    /// Whether the offscreen `base` layer holds that base too.
    base_cached: bool,
    legend: Layer,
    legend_key: Option<(Vec<(String, LegendSample)>, u64)>,
    /// Curve segments under each place of the legend, for the base shown now
    /// and the legend's size.
    curves_under_legend: Option<[usize; 4]>,
    /// What was drawn over the base on the canvas (cursor, markers, labels,
    /// legend) as boxes in device pixels; `None` when the canvas does not show
    /// the base with them (blanked, resized, or drawn from new data).
    overlay: Option<Vec<Bounds>>,
    /// Widths of marker labels in device pixels, at the dpr of `widths_dpr`.
    widths: Vec<(String, f64)>,
    widths_dpr: f64,
}

impl PlotCanvas {
    pub fn new(canvas: HtmlCanvasElement) -> Result<PlotCanvas, String> {
        let ctx = context_of(&canvas)?;
        Ok(PlotCanvas {
            view: Layer { canvas, ctx },
            base: Layer::new()?,
            base_key: None,
            base_cached: false,
            legend: Layer::new()?,
            legend_key: None,
            curves_under_legend: None,
            overlay: None,
            widths: Vec::new(),
            widths_dpr: 0.0,
        })
    }

    /// Draws `plot` at `css_width` × `css_height` (the canvas's CSS box, as
    /// the ResizeObserver reported it: no layout is read here).
    pub fn draw(&mut self, plot: &Plot, css_width: f64, css_height: f64, dpr: f64) -> Frame {
        let (width, height) = device_size(css_width, css_height, dpr);
        if self.view.resize(width, height) {
            self.base_key = None;
        }
        let same_curves = self
            .base_key
            .as_ref()
            .filter(|k| k.series == plot.series && k.fills == plot.fills);
        let extents = same_curves.map_or_else(|| curve_extents(plot), |k| k.extents);
        let layout = Layout::new(plot, extents, f64::from(width), f64::from(height), dpr);
        let base_current =
            same_curves.is_some_and(|k| k.layout == layout && k.x == plot.x && k.y == plot.y);
        if !base_current {
            // New data: drawn where it is shown, with no copy between canvases.
            draw_base(&self.view, &layout, plot);
            self.base_key = Some(BaseKey {
                layout: layout.clone(),
                x: plot.x.clone(),
                y: plot.y.clone(),
                series: plot.series.clone(),
                fills: plot.fills.clone(),
                extents,
            });
            self.base_cached = false;
            self.curves_under_legend = None;
        } else if let (true, Some(overlay)) = (self.base_cached, self.overlay.take()) {
            // Only the cursor or markers moved, over the base the canvas
            // shows: the base comes back from its layer where they were.
            self.restore(&overlay);
        } else {
            if !self.base_cached {
                self.base.resize(width, height);
                draw_base(&self.base, &layout, plot);
                self.base_cached = true;
            }
            let _ = self
                .view
                .ctx
                .draw_image_with_html_canvas_element(&self.base.canvas, 0.0, 0.0);
        }
        if dpr != self.widths_dpr {
            self.widths.clear();
            self.widths_dpr = dpr;
        }
        let mut overlay = draw_cursor_and_markers(&self.view.ctx, &layout, plot, &mut self.widths);
        overlay.extend(self.draw_legend(&layout, plot));
        self.overlay = Some(overlay);
        Frame::from_layout(&layout)
    }

    /// Blanks the canvas (the plot has no data while inputs are invalid).
    pub fn clear(&mut self) {
        self.overlay = None;
        let canvas = &self.view.canvas;
        self.view.ctx.clear_rect(
            0.0,
            0.0,
            f64::from(canvas.width()),
            f64::from(canvas.height()),
        );
    }

    /// Copies the base from its layer into `boxes` (widened to whole pixels
    /// and a margin for anti-aliasing), where the canvas shows something else.
    fn restore(&self, boxes: &[Bounds]) {
        let canvas = &self.view.canvas;
        let (width, height) = (f64::from(canvas.width()), f64::from(canvas.height()));
        let ctx = &self.view.ctx;
        for &[left, top, right, bottom] in boxes {
            let (x0, y0) = ((left - 2.0).floor().max(0.0), (top - 2.0).floor().max(0.0));
            let (x1, y1) = (
                (right + 2.0).ceil().min(width),
                (bottom + 2.0).ceil().min(height),
            );
            if x1 > x0 && y1 > y0 {
                let (w, h) = (x1 - x0, y1 - y0);
                ctx.clear_rect(x0, y0, w, h);
                let _ = ctx
                    .draw_image_with_html_canvas_element_and_sw_and_sh_and_dx_and_dy_and_dw_and_dh(
                        &self.base.canvas,
                        x0,
                        y0,
                        w,
                        h,
                        x0,
                        y0,
                        w,
                        h,
                    );
            }
        }
    }

    /// The legend, from its layer, in the corner of the plotting area where
    /// it hides the least of the curves and markers; its box.
    fn draw_legend(&mut self, layout: &Layout, plot: &Plot) -> Option<Bounds> {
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
                (label(&s.label), sample)
            })
            .chain(
                plot.fills
                    .iter()
                    .filter(|f| !f.label.is_empty())
                    .map(|f| (label(&f.label), LegendSample::Area { color: f.color })),
            )
            .collect();
        if entries.is_empty() {
            return None;
        }
        let dpr = layout.dpr;
        let key = (entries, dpr.to_bits());
        if self.legend_key.as_ref() != Some(&key) {
            draw_legend_layer(&self.legend, &key.0, dpr);
            self.legend_key = Some(key);
            self.curves_under_legend = None;
        }
        let (width, height) = (
            f64::from(self.legend.canvas.width()),
            f64::from(self.legend.canvas.height()),
        );
        let places = layout.legend_places(width, height, 6.0 * dpr);
        let curves = *self
            .curves_under_legend
            .get_or_insert_with(|| layout.curves_under(plot, &places, width, height));
        let (left, top) = layout.least_hidden(plot, &places, width, height, curves);
        // On whole pixels, so the copy stays sharp.
        let (left, top) = (left.round(), top.round());
        let _ = self
            .view
            .ctx
            .draw_image_with_html_canvas_element(&self.legend.canvas, left, top);
        Some([left, top, left + width, top + height])
    }
}

/// How far (device pixels) a drawn curve may pass from a point it drops.
const SIMPLIFY_TOLERANCE: f64 = 0.2;

/// A polyline through device pixels, through only the points needed to pass
/// within [`SIMPLIFY_TOLERANCE`] of every one; a point a log axis cannot show
/// breaks it.
fn trace(ctx: &CanvasRenderingContext2d, layout: &Layout, points: &[(f64, f64)]) {
    ctx.begin_path();
    let mut line = Simplifier::new(SIMPLIFY_TOLERANCE);
    let mut pen_down = false;
    let draw = |point: Option<(f64, f64)>, pen_down: &mut bool| {
        if let Some((px, py)) = point {
            if *pen_down {
                ctx.line_to(px, py);
            } else {
                ctx.move_to(px, py);
                *pen_down = true;
            }
        }
    };
    for &(x, y) in points {
        match layout.px(x, y) {
            Some(p) => draw(line.push(p), &mut pen_down),
            None => {
                draw(line.finish(), &mut pen_down);
                pen_down = false;
            }
        }
    }
    draw(line.finish(), &mut pen_down);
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

/// The frame, grid, tick labels, axis titles, shaded areas and curves.
///
/// plotters (on the layer's canvas) draws the chart frame: background, grid,
/// axis lines, tick marks and the axis titles; the tick labels go straight to
/// the 2D context under one font, and the shaded areas and curves as one path
/// each, with sub-pixel coordinates and native dashes.
fn draw_base(layer: &Layer, layout: &Layout, plot: &Plot) {
    let ctx = &layer.ctx;
    let area = CanvasBackend::with_canvas_object(layer.canvas.clone())
        .map(|backend| backend.into_drawing_area());
    // Tick labels in the page language's decimal mark.
    let localised = |(ticks, minor): (Vec<(f64, String)>, Vec<f64>)| {
        let ticks: Vec<(f64, String)> = ticks
            .into_iter()
            .map(|(v, label)| (v, localise(&label)))
            .collect();
        (ticks, minor)
    };
    let (x_ticks, x_minor) = localised(layout.x.ticks());
    let (y_ticks, y_minor) = localised(layout.y.ticks());
    if let Some(area) = &area {
        let _ = draw_grid(area, layout, &x_ticks, &x_minor, &y_ticks, &y_minor);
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
    let layers = [Emphasis::Faint, Emphasis::Normal, Emphasis::Strong];
    let series = layers
        .iter()
        .flat_map(|&layer| plot.series.iter().filter(move |s| s.emphasis == layer));
    for s in series {
        let (line, alpha) = stroke_of(s.emphasis);
        trace(ctx, layout, &s.points);
        set_dash(ctx, &dash_of(s.style, layout.dpr));
        ctx.set_stroke_style_str(&rgba(s.color, alpha));
        ctx.set_line_width(line * layout.dpr);
        ctx.stroke();
    }
    ctx.restore();
    let _ = ctx.set_line_dash(&js_sys::Array::new());

    if let Some(area) = &area {
        let _ = draw_axes(area, ctx, layout, plot, &x_ticks, &y_ticks);
        let _ = area.present();
    }
}

type Area = DrawingArea<CanvasBackend, Shift>;
type AreaResult = Result<(), DrawingAreaErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>>;

/// Device pixel of a display value on each axis (whole pixels: plotters
/// puts 1-pixel lines on pixel centres).
fn axis_pixels(layout: &Layout) -> (impl Fn(f64) -> i32 + '_, impl Fn(f64) -> i32 + '_) {
    let x_px = move |v: f64| {
        (layout.left + layout.x.display_fraction(v) * (layout.right - layout.left)).round() as i32
    };
    let y_px = move |v: f64| {
        (layout.bottom - layout.y.display_fraction(v) * (layout.bottom - layout.top)).round() as i32
    };
    (x_px, y_px)
}

/// Background and grid: light lines between the ticks, darker ones at them.
fn draw_grid(
    area: &Area,
    layout: &Layout,
    x_ticks: &[(f64, String)],
    x_minor: &[f64],
    y_ticks: &[(f64, String)],
    y_minor: &[f64],
) -> AreaResult {
    area.fill(&WHITE)?;
    let (x_px, y_px) = axis_pixels(layout);
    let (left, right) = (layout.left.round() as i32, layout.right.round() as i32);
    let (top, bottom) = (layout.top.round() as i32, layout.bottom.round() as i32);
    let light = RGBColor(0xf0, 0xf0, 0xf0);
    let bold = RGBColor(0xd8, 0xd8, 0xd8);
    let major_x: Vec<f64> = x_ticks.iter().map(|t| t.0).collect();
    let major_y: Vec<f64> = y_ticks.iter().map(|t| t.0).collect();
    for (color, xs, ys) in [
        (light, x_minor, y_minor),
        (bold, &major_x[..], &major_y[..]),
    ] {
        for &x in xs {
            area.draw(&PathElement::new(
                vec![(x_px(x), top), (x_px(x), bottom)],
                color,
            ))?;
        }
        for &y in ys {
            area.draw(&PathElement::new(
                vec![(left, y_px(y)), (right, y_px(y))],
                color,
            ))?;
        }
    }
    Ok(())
}

/// Axis lines, tick marks, tick labels and axis titles.
fn draw_axes(
    area: &Area,
    ctx: &CanvasRenderingContext2d,
    layout: &Layout,
    plot: &Plot,
    x_ticks: &[(f64, String)],
    y_ticks: &[(f64, String)],
) -> AreaResult {
    let dpr = layout.dpr;
    let (x_px, y_px) = axis_pixels(layout);
    let (left, right) = (layout.left.round() as i32, layout.right.round() as i32);
    let (top, bottom) = (layout.top.round() as i32, layout.bottom.round() as i32);
    let tick = (5.0 * dpr).round() as i32;
    let gap = (3.0 * dpr).round() as i32;
    area.draw(&PathElement::new(
        vec![(left, top), (left, bottom), (right, bottom)],
        BLACK,
    ))?;
    let (width, height) = area.dim_in_pixel();
    // Tick labels straight on the 2D context, with one font for all of them
    // (plotters would set the font again for every label).
    ctx.set_font(&format!("{}px sans-serif", 11.0 * dpr));
    ctx.set_fill_style_str("#1f2328");
    // The last label may reach past the canvas (a log axis ends on a decade):
    // it then ends at the edge. Only this one label is measured.
    let last_centre = x_ticks.last().map(|(x, label)| {
        let half = 0.5 * ctx.measure_text(label).map_or(0.0, |m| m.width());
        let edge = f64::from(width) - 2.0 * dpr;
        (f64::from(x_px(*x)) + half).min(edge) - half
    });
    ctx.set_text_align("center");
    ctx.set_text_baseline("top");
    for (n, (x, label)) in x_ticks.iter().enumerate() {
        let x = x_px(*x);
        area.draw(&PathElement::new(
            vec![(x, bottom), (x, bottom + tick)],
            BLACK,
        ))?;
        let at = match last_centre {
            Some(centre) if n + 1 == x_ticks.len() => centre.round(),
            _ => f64::from(x),
        };
        let _ = ctx.fill_text(label, at, f64::from(bottom + tick + gap));
    }
    ctx.set_text_align("right");
    ctx.set_text_baseline("middle");
    for (y, label) in y_ticks {
        let y = y_px(*y);
        area.draw(&PathElement::new(vec![(left - tick, y), (left, y)], BLACK))?;
        let _ = ctx.fill_text(label, f64::from(left - tick - gap), f64::from(y));
    }
    let text = RGBColor(0x1f, 0x23, 0x28);
    let titles = TextStyle::from(FontDesc::new(
        FontFamily::SansSerif,
        12.0 * dpr,
        FontStyle::Normal,
    ))
    .color(&text);
    let margin = (MARGIN * dpr).round() as i32;
    let x_title = axis_title(plot.x.symbol, layout.x.unit);
    area.draw(&Text::new(
        x_title.as_str(),
        ((left + right) / 2, height as i32 - margin),
        titles.pos(Pos::new(HPos::Center, VPos::Bottom)),
    ))?;
    let y_title = axis_title(plot.y.symbol, layout.y.unit);
    area.draw(&Text::new(
        y_title.as_str(),
        (margin, (top + bottom) / 2),
        titles
            .transform(FontTransform::Rotate270)
            .pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    Ok(())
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
    widths: &mut Vec<(String, f64)>,
) -> Vec<Bounds> {
    let dpr = layout.dpr;
    let mut drawn = Vec::new();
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
            let half = 0.75 * dpr;
            drawn.push([x - half, layout.top, x + half, layout.bottom]);
        }
    }
    if plot.markers.is_empty() {
        return drawn;
    }
    ctx.set_font(&format!("{}px sans-serif", 11.0 * dpr));
    let texts: Vec<String> = plot.markers.iter().map(|m| label(&m.label)).collect();
    let mut points = Vec::with_capacity(plot.markers.len());
    let mut sizes = Vec::with_capacity(plot.markers.len());
    for (marker, text) in plot.markers.iter().zip(&texts) {
        let Some(at) = layout.px(marker.x, marker.y) else {
            continue;
        };
        let radius = 4.0 * dpr;
        ctx.begin_path();
        let _ = ctx.arc(at.0, at.1, radius, 0.0, std::f64::consts::TAU);
        drawn.push([at.0 - radius, at.1 - radius, at.0 + radius, at.1 + radius]);
        ctx.set_fill_style_str("#000");
        ctx.fill();
        let width = if text.is_empty() {
            0.0
        } else {
            match widths.iter().find(|(known, _)| known == text) {
                Some((_, width)) => *width,
                None => {
                    let width = ctx.measure_text(text).map_or(0.0, |m| m.width());
                    widths.push((text.clone(), width));
                    width
                }
            }
        };
        points.push((at, text.as_str()));
        sizes.push((width, LABEL_HEIGHT * dpr));
    }
    let centres: Vec<(f64, f64)> = points.iter().map(|p| p.0).collect();
    let places = label_places(
        &centres,
        &sizes,
        (layout.left, layout.right, layout.bottom),
        dpr,
    );
    ctx.set_text_align("left");
    ctx.set_text_baseline("top");
    for (((_, label), (x, y)), (width, height)) in points.iter().zip(places).zip(sizes) {
        if !label.is_empty() {
            let _ = ctx.fill_text(label, x, y);
            drawn.push([x, y, x + width, y + height]);
        }
    }
    drawn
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
            LegendSample::Line {
                color,
                style,
                emphasis,
            } => {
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
