//! A [`Plot`] as a list of numbers and a list of strings, the form in which
//! the page sends it to the worker that draws it (`src/ui/plot_worker.rs`):
//! both cross to a worker without being walked property by property.
//!
//! Labels cross as the page wrote them (the worker shows them as they
//! are). Everything drawing needs goes across; the play control
//! ([`Plot::animation`]) stays on the page, which runs it.

use std::cell::RefCell;

use impacts_core::plot::{Axis, Cursor, Emphasis, Fill, Marker, Plot, Series, Style};
use impacts_core::units::Quantity;

use crate::present::label;

/// A plot in transferable form.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Wire {
    pub numbers: Vec<f64>,
    pub strings: Vec<String>,
}

impl Wire {
    fn number(&mut self, value: f64) {
        self.numbers.push(value);
    }

    fn count(&mut self, n: usize) {
        self.numbers.push(n as f64);
    }

    fn string(&mut self, s: &str) {
        self.strings.push(s.to_string());
    }

    fn points(&mut self, points: &[(f64, f64)]) {
        self.count(points.len());
        self.numbers.reserve(2 * points.len());
        for &(x, y) in points {
            self.numbers.extend([x, y]);
        }
    }

    fn axis(&mut self, axis: &Axis) {
        self.string(axis.symbol);
        self.count(axis.quantity as usize);
        match axis.unit {
            Some(unit) => {
                self.count(1);
                self.string(unit);
            }
            None => self.count(0),
        }
    }
}

/// `plot` in transferable form.
pub fn encode(plot: &Plot) -> Wire {
    let mut w = Wire::default();
    w.string(plot.id);
    w.axis(&plot.x);
    w.axis(&plot.y);
    w.count(
        usize::from(plot.equal_aspect)
            | usize::from(plot.x_log) << 1
            | usize::from(plot.y_log) << 2,
    );
    w.count(plot.series.len());
    for s in &plot.series {
        w.string(&label(&s.label));
        w.count(s.color);
        w.count(match s.style {
            Style::Solid => 0,
            Style::Dashed => 1,
        });
        w.count(match s.emphasis {
            Emphasis::Normal => 0,
            Emphasis::Strong => 1,
            Emphasis::Faint => 2,
        });
        w.points(&s.points);
    }
    w.count(plot.fills.len());
    for f in &plot.fills {
        w.string(&label(&f.label));
        w.count(f.color);
        w.points(&f.points);
    }
    w.count(plot.markers.len());
    for m in &plot.markers {
        w.string(&label(&m.label));
        w.number(m.x);
        w.number(m.y);
    }
    match &plot.cursor {
        Some(c) => {
            w.count(1);
            w.number(c.x);
            w.string(c.input);
        }
        None => w.count(0),
    }
    w
}

/// Reads a [`Wire`] back in the order [`encode`] wrote it.
struct Reader<'a> {
    numbers: std::slice::Iter<'a, f64>,
    strings: std::slice::Iter<'a, String>,
}

impl Reader<'_> {
    fn number(&mut self) -> Option<f64> {
        self.numbers.next().copied()
    }

    fn count(&mut self) -> Option<usize> {
        let n = self.number()?;
        (n >= 0.0 && n.fract() == 0.0 && n <= u32::MAX as f64).then_some(n as usize)
    }

    fn string(&mut self) -> Option<&str> {
        self.strings.next().map(String::as_str)
    }

    fn points(&mut self) -> Option<Vec<(f64, f64)>> {
        let n = self.count()?;
        if 2 * n > self.numbers.len() {
            return None;
        }
        Some(
            (0..n)
                .filter_map(|_| Some((self.number()?, self.number()?)))
                .collect(),
        )
    }

    fn axis(&mut self) -> Option<Axis> {
        let symbol = interned(self.string()?);
        let quantity = *Quantity::ALL.get(self.count()?)?;
        let unit = match self.count()? {
            0 => None,
            _ => Some(interned(self.string()?)),
        };
        Some(Axis {
            symbol,
            quantity,
            unit,
        })
    }
}

/// The plot that [`encode`] made `wire` of (without its play control), or
/// `None` if `wire` is not such a list.
pub fn decode(wire: &Wire) -> Option<Plot> {
    let mut r = Reader {
        numbers: wire.numbers.iter(),
        strings: wire.strings.iter(),
    };
    let id = interned(r.string()?);
    let x = r.axis()?;
    let y = r.axis()?;
    let flags = r.count()?;
    let series = (0..r.count()?)
        .map(|_| {
            let label = r.string()?.to_string();
            let color = r.count()?;
            let style = match r.count()? {
                0 => Style::Solid,
                _ => Style::Dashed,
            };
            let emphasis = match r.count()? {
                0 => Emphasis::Normal,
                1 => Emphasis::Strong,
                _ => Emphasis::Faint,
            };
            Some(Series {
                label: label.into(),
                points: r.points()?,
                style,
                color,
                emphasis,
            })
        })
        .collect::<Option<Vec<_>>>()?;
    let fills = (0..r.count()?)
        .map(|_| {
            Some(Fill {
                label: r.string()?.to_string().into(),
                color: r.count()?,
                points: r.points()?,
            })
        })
        .collect::<Option<Vec<_>>>()?;
    let markers = (0..r.count()?)
        .map(|_| {
            Some(Marker {
                label: r.string()?.to_string().into(),
                x: r.number()?,
                y: r.number()?,
            })
        })
        .collect::<Option<Vec<_>>>()?;
    let cursor = match r.count()? {
        0 => None,
        _ => Some(Cursor {
            x: r.number()?,
            input: interned(r.string()?),
        }),
    };
    Some(Plot {
        id,
        x,
        y,
        series,
        markers,
        cursor,
        equal_aspect: flags & 1 != 0,
        x_log: flags & 2 != 0,
        y_log: flags & 4 != 0,
        fills,
        animation: None,
    })
}

thread_local! {
    static INTERNED: RefCell<Vec<&'static str>> = const { RefCell::new(Vec::new()) };
}

/// `s` as a `&'static str` (what [`Plot`] holds for ids, symbols and units),
/// kept once per distinct text: the worker receives the same few dozen
/// symbols over and over.
fn interned(s: &str) -> &'static str {
    INTERNED.with(|kept| {
        let mut kept = kept.borrow_mut();
        match kept.iter().find(|k| **k == s) {
            Some(&k) => k,
            None => {
                let k: &'static str = Box::leak(s.to_string().into_boxed_str());
                kept.push(k);
                k
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_plot() -> Plot {
        Plot {
            series: vec![
                Series::new("x(t)", vec![(0.0, 0.0), (0.01, 2.5e-3), (0.02, -1e-9)], 0),
                Series::new("F(x)", vec![(1.0, f64::MAX), (2.0, f64::MIN_POSITIVE)], 3)
                    .dashed()
                    .faint(),
                Series::new("", Vec::new(), 7).strong(),
            ],
            fills: vec![Fill {
                label: "energy".into(),
                points: vec![(0.0, 0.0), (1.0, 0.0), (1.0, 2.0)],
                color: 2,
            }],
            markers: vec![Marker {
                x: 0.5,
                y: -0.25,
                label: "stop".into(),
            }],
            cursor: Some(Cursor {
                x: 0.0125,
                input: "t",
            }),
            x_log: true,
            y_log: false,
            equal_aspect: true,
            ..Plot::new(
                "x-t",
                Axis::new("t", Quantity::Time),
                Axis::new("(v/v₀)²", Quantity::Dimensionless).unit("–"),
            )
        }
    }

    #[test]
    fn a_plot_comes_back_as_it_was_sent() {
        let plot = sample_plot();
        assert_eq!(decode(&encode(&plot)), Some(plot));
        let bare = Plot::new(
            "e",
            Axis::new("x", Quantity::Length),
            Axis::new("F", Quantity::Force),
        );
        assert_eq!(decode(&encode(&bare)), Some(bare));
    }

    #[test]
    fn every_quantity_crosses() {
        // The index sent is the declaration order, which ALL must follow to the last variant.
        for (i, &q) in Quantity::ALL.iter().enumerate() {
            assert_eq!(q as usize, i, "{q:?}");
        }
        assert_eq!(Quantity::ALL.len(), Quantity::Count as usize + 1);
        for &q in Quantity::ALL {
            let plot = Plot::new("q", Axis::new("a", q), Axis::new("b", q));
            assert_eq!(
                decode(&encode(&plot)).map(|p| (p.x.quantity, p.y.quantity)),
                Some((q, q))
            );
        }
    }

    #[test]
    fn the_play_control_stays_on_the_page() {
        let plot = Plot {
            animation: Some(impacts_core::plot::Animation {
                input: "t",
                from: 0.0,
                to: 1.0,
                at: 0.5,
                duration: 4.0,
            }),
            ..sample_plot()
        };
        assert_eq!(decode(&encode(&plot)), Some(sample_plot()));
    }

    #[test]
    fn a_cut_or_garbled_list_is_refused() {
        let wire = encode(&sample_plot());
        for cut in 0..wire.numbers.len() {
            let short = Wire {
                numbers: wire.numbers[..cut].to_vec(),
                strings: wire.strings.clone(),
            };
            assert_eq!(decode(&short), None, "numbers cut at {cut}");
        }
        for cut in 0..wire.strings.len() {
            let short = Wire {
                numbers: wire.numbers.clone(),
                strings: wire.strings[..cut].to_vec(),
            };
            assert_eq!(decode(&short), None, "strings cut at {cut}");
        }
        let mut bad = wire.clone();
        bad.numbers[0] = 1e9;
        assert_eq!(decode(&bad), None, "no such quantity");
        let mut huge = wire;
        // The first curve's number of points.
        huge.numbers[9] = 1e6;
        assert_eq!(decode(&huge), None, "more points than numbers");
    }

    #[test]
    fn a_text_is_kept_once() {
        assert!(std::ptr::eq(interned("ω"), interned(&String::from("ω"))));
    }
}
