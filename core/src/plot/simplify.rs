//! Polyline simplification for drawing: a curve of 1000–1500 samples is
//! stroked through only the points needed to stay within a fraction of a
//! device pixel of every sample. The browser's software rasteriser pays for
//! every vertex of a wide, anti-aliased stroke (its outline and joins), so a
//! smooth curve drawn through a tenth of its points looks the same and costs
//! a fraction (matplotlib simplifies its paths for the same reason).
//!
//! One pass, O(n): from the last kept point (the anchor) the directions of
//! the lines that pass within the tolerance of every point since form a cone;
//! a point is dropped while the next one still lies inside the cone and no
//! nearer to the anchor than the points before it.

/// Feeds the points of one polyline (device pixels) and returns those to draw.
pub struct Simplifier {
    tolerance: f64,
    anchor: Option<(f64, f64)>,
    /// The last point seen and not yet drawn.
    pending: Option<(f64, f64)>,
    /// Unit vectors bounding the cone of directions, clockwise edge first;
    /// `None` while no point constrains it.
    cone: Option<((f64, f64), (f64, f64))>,
    /// Largest distance from the anchor of the points since.
    reach: f64,
}

fn cross(a: (f64, f64), b: (f64, f64)) -> f64 {
    a.0 * b.1 - a.1 * b.0
}

impl Simplifier {
    /// Every dropped point will lie within `tolerance` of the drawn segment
    /// that spans it.
    pub fn new(tolerance: f64) -> Simplifier {
        Simplifier {
            tolerance,
            anchor: None,
            pending: None,
            cone: None,
            reach: 0.0,
        }
    }

    /// The next point of the polyline; returns the point to draw next, if
    /// one is now certain (the first point, or a corner before `p`).
    pub fn push(&mut self, p: (f64, f64)) -> Option<(f64, f64)> {
        let Some(anchor) = self.anchor else {
            self.anchor = Some(p);
            return Some(p);
        };
        if self.admits(anchor, p) {
            self.pending = Some(p);
            return None;
        }
        // `p` leaves the cone: the point before it is kept and anchors the rest.
        let corner = self.pending.take()?;
        self.anchor = Some(corner);
        self.cone = None;
        self.reach = 0.0;
        let admitted = self.admits(corner, p);
        debug_assert!(admitted, "a fresh cone admits any point");
        self.pending = Some(p);
        Some(corner)
    }

    /// The last point of the polyline, if it has not been drawn; the
    /// simplifier is then ready for a new polyline.
    pub fn finish(&mut self) -> Option<(f64, f64)> {
        let last = self.pending.take();
        self.anchor = None;
        self.cone = None;
        self.reach = 0.0;
        last
    }

    /// Whether the segment from `anchor` to `p` passes within the tolerance
    /// of every point since the anchor; if so, narrows the cone by `p`.
    fn admits(&mut self, anchor: (f64, f64), p: (f64, f64)) -> bool {
        let (dx, dy) = (p.0 - anchor.0, p.1 - anchor.1);
        // `sqrt` is one wasm instruction, `hypot` a call into the browser's
        // Math, needed only where the square overflows.
        let d2 = dx * dx + dy * dy;
        let d = if d2.is_finite() {
            d2.sqrt()
        } else {
            dx.hypot(dy)
        };
        // A point nearer than an earlier one would end the segment short of it
        // (unless all lie near the anchor, which is on every segment from it).
        if d < self.reach && self.reach > self.tolerance {
            return false;
        }
        if d <= self.tolerance {
            self.reach = self.reach.max(d);
            return true;
        }
        let u = (dx / d, dy / d);
        let inside = self
            .cone
            .is_none_or(|(lo, hi)| cross(lo, u) >= 0.0 && cross(u, hi) >= 0.0);
        if !inside {
            return false;
        }
        self.reach = d;
        let s = self.tolerance / d;
        let c = (1.0 - s * s).sqrt();
        let lo = (u.0 * c + u.1 * s, u.1 * c - u.0 * s);
        let hi = (u.0 * c - u.1 * s, u.1 * c + u.0 * s);
        self.cone = Some(match self.cone {
            None => (lo, hi),
            Some((old_lo, old_hi)) => (
                if cross(old_lo, lo) > 0.0 { lo } else { old_lo },
                if cross(hi, old_hi) > 0.0 { hi } else { old_hi },
            ),
        });
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Indices of the kept points: `push` returns either the first point or
    /// the one pushed before, `finish` the last.
    fn kept(points: &[(f64, f64)], tolerance: f64) -> Vec<usize> {
        let mut s = Simplifier::new(tolerance);
        let mut kept = Vec::new();
        for (i, &p) in points.iter().enumerate() {
            if let Some(q) = s.push(p) {
                let at = if kept.is_empty() { i } else { i - 1 };
                assert_eq!(q, points[at]);
                kept.push(at);
            }
        }
        if let Some(q) = s.finish() {
            assert_eq!(q, points[points.len() - 1]);
            kept.push(points.len() - 1);
        }
        kept
    }

    fn distance_to_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
    }

    /// Both ends are kept, and every point lies within `tolerance` of the
    /// kept segment that spans it; returns the kept points.
    fn check(points: &[(f64, f64)], tolerance: f64) -> Vec<(f64, f64)> {
        let kept = kept(points, tolerance);
        assert_eq!(kept.first(), Some(&0));
        assert_eq!(kept.last(), Some(&(points.len() - 1)));
        for pair in kept.windows(2) {
            let (a, b) = (points[pair[0]], points[pair[1]]);
            for (i, &p) in points.iter().enumerate().take(pair[1]).skip(pair[0] + 1) {
                let d = distance_to_segment(p, a, b);
                assert!(d <= tolerance * (1.0 + 1e-9), "point {i} is {d} px off");
            }
        }
        kept.iter().map(|&i| points[i]).collect()
    }

    #[test]
    fn a_smooth_curve_keeps_a_small_share_of_its_points() {
        let sine: Vec<(f64, f64)> = (0..=1500)
            .map(|i| {
                let t = f64::from(i) / 1500.0;
                (60.0 + 1400.0 * t, 560.0 + 400.0 * (50.0 * t).sin())
            })
            .collect();
        let kept = check(&sine, 0.25);
        assert!(kept.len() < 400, "{} of 1501 kept", kept.len());
        let straight: Vec<(f64, f64)> = (0..100)
            .map(|i| (f64::from(i), 2.0 * f64::from(i)))
            .collect();
        assert_eq!(check(&straight, 0.25).len(), 2);
    }

    #[test]
    fn corners_reversals_and_repeated_points_are_kept() {
        let corner = [
            (0.0, 0.0),
            (10.0, 0.0),
            (20.0, 0.0),
            (20.0, 10.0),
            (20.0, 20.0),
        ];
        assert_eq!(
            check(&corner, 0.25),
            vec![(0.0, 0.0), (20.0, 0.0), (20.0, 20.0)]
        );
        // Back along the same line: the far end must stay.
        let reversal = [(0.0, 0.0), (10.0, 0.0), (20.0, 0.0), (5.0, 0.0)];
        assert_eq!(
            check(&reversal, 0.25),
            vec![(0.0, 0.0), (20.0, 0.0), (5.0, 0.0)]
        );
        // Out and back to near the anchor: the far point must stay (proptest found it).
        let back = [(0.0, 0.0), (0.258, 0.642), (0.258, 0.007)];
        assert_eq!(check(&back, 0.49), back.to_vec());
        check(&[(3.0, 3.0); 5], 0.25);
        check(&[(1.0, 2.0)], 0.25);
    }

    proptest! {
        #[test]
        fn every_point_stays_within_the_tolerance(
            steps in prop::collection::vec((-3.0f64..3.0, -3.0f64..3.0), 1..400),
            tolerance in 0.05f64..2.0,
        ) {
            let mut p = (0.0, 0.0);
            let walk: Vec<(f64, f64)> = steps
                .iter()
                .map(|&(dx, dy)| {
                    p = (p.0 + dx, p.1 + dy);
                    p
                })
                .collect();
            check(&walk, tolerance);
        }
    }
}
