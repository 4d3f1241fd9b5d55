//! The profile of a plan along its arc length ([`profile_svg`] for a forward plan,
//! [`crate::output::maneuver::maneuver_profile_svg`] for a segmented or route-first one): the
//! picture a controls engineer checks before driving a path.
//!
//! Three panels over the arc length driven: the signed curvature κ(s) against ±κ_max, its rate
//! dκ/ds against ±σ_max (the robot's sharpness limit), and the footprint's clearance to the
//! nearest obstacle. What is drawn is what is known:
//!
//! - on arcs, lines and clothoid pieces, κ is drawn exactly, piecewise linear through the pieces'
//!   ends, and dκ/ds as the pieces' constant sharpness (a step at every piece boundary);
//! - on a smooth curve, both are drawn through the samples (κ and the analytic dκ/ds);
//! - a curvature jump within a run (an infinite dκ/ds) is a red line (`.jump`): across the κ
//!   panel from the curvature before to after, and over the whole dκ/ds panel;
//! - a stop (a cusp or a turn on the spot, where κ may change with the robot standing) is a grey
//!   dotted line over all panels (`.stop`).
//!
//! Classes, as in the other pictures: `.kappa`, `.dkappa` (one polyline per run), `.limit`
//! (±κ_max), `.sharpness-limit` (±σ_max), `.over` and `.over-sharpness` (points beyond a limit),
//! `.jump`, `.stop`, `.clearance` and `.min-clearance`.

use super::report::PlanReport;
use super::svg::esc;
use crate::geometry::{Point, Real};
use crate::maneuver::{CurvatureJump, SharpnessProof};
use crate::robot::Robot;
use crate::search::Arc;
use crate::world::World;
use std::fmt::Write as _;

/// Clearance cap of the bottom panel, m.
const CLEARANCE_CAP: Real = 2.0;

/// Most jump labels written (every jump is drawn; beyond this many the labels would overlap).
const MAX_JUMP_LABELS: usize = 12;

/// One run of a plan, as the profile draws it; arc lengths from the start of the plan, m.
#[derive(Debug, Clone, Default)]
pub(in crate::output) struct ProfileRun {
    /// Vertices (s, κ) of κ(s), 1/m: the pieces' ends, or the samples.
    pub kappa: Vec<(Real, Real)>,
    /// Vertices (s, dκ/ds) of the rate, 1/m²: a step per piece, or the samples.
    pub dkappa: Vec<(Real, Real)>,
    /// Curvature jumps: (s, κ before, κ after, |jump|), 1/m. The size is exact; κ before and
    /// after are exact on pieces and the nearest samples' on a smooth curve.
    pub jumps: Vec<(Real, Real, Real, Real)>,
}

impl ProfileRun {
    /// A run of arcs, lines and clothoid pieces starting at `s0` (m): κ exactly (linear on each
    /// piece), dκ/ds as each piece's constant sharpness, and every κ difference above
    /// `tolerance` (1/m) between pieces a jump.
    pub fn from_pieces(s0: Real, pieces: &[Arc], tolerance: Real) -> Self {
        let mut run = ProfileRun::default();
        let mut s = s0;
        let mut previous: Option<Real> = None;
        for arc in pieces {
            if let Some(k) = previous.filter(|k| !((arc.kappa - k).abs() <= tolerance)) {
                run.jumps.push((s, k, arc.kappa, (arc.kappa - k).abs()));
            }
            let end = s + arc.length;
            run.kappa.extend([(s, arc.kappa), (end, arc.kappa_end())]);
            run.dkappa.extend([(s, arc.sharpness), (end, arc.sharpness)]);
            previous = Some(arc.kappa_end());
            s = end;
        }
        run
    }

    /// A smooth run through its samples `(s, κ, dκ/ds)`, with the curvature jumps the report
    /// lists for it (`jumps`, arc lengths from the start of the plan): each drawn from the last
    /// sample before it to the first after.
    pub fn from_samples(samples: &[(Real, Real, Real)], jumps: &[CurvatureJump]) -> Self {
        let kappa_near = |s: Real| {
            let after = samples.partition_point(|p| p.0 <= s);
            let before = after.saturating_sub(1);
            let k = |i: usize| samples.get(i).map_or(0.0, |p| p.1);
            (k(before), k(after.min(samples.len().saturating_sub(1))))
        };
        ProfileRun {
            kappa: samples.iter().map(|p| (p.0, p.1)).collect(),
            dkappa: samples.iter().map(|p| (p.0, p.2)).collect(),
            jumps: jumps
                .iter()
                .map(|j| {
                    let (before, after) = kappa_near(j.s);
                    (j.s, before, after, j.jump)
                })
                .collect(),
        }
    }
}

/// What [`draw_profile`] draws: the same for every kind of plan.
pub(in crate::output) struct ProfileInput {
    /// Body poses (s, x, y, heading; m, rad) at which the clearance is measured.
    pub poses: Vec<(Real, Real, Real, Real)>,
    /// The runs, in driving order.
    pub runs: Vec<ProfileRun>,
    /// Stops (s, what: `cusp` or `turn on the spot`), where κ may change standing still.
    pub stops: Vec<(Real, &'static str)>,
    /// κ_max, 1/m.
    pub kappa_limit: Option<Real>,
    /// σ_max, 1/m².
    pub sharpness_limit: Option<Real>,
    /// The plan's verdict.
    pub feasible: bool,
    /// The proven bound on |dκ/ds| (1/m²) and how it is known.
    pub max_sharpness: (Option<Real>, SharpnessProof),
    /// κ is continuous within every run.
    pub curvature_continuous: bool,
}

/// The layout: three panels over arc length (κ, dκ/ds, clearance), sizes in px.
struct Layout {
    /// Picture width.
    w: Real,
    /// Left margin (axis labels).
    ml: Real,
    /// Right margin.
    mr: Real,
    /// Top of each panel.
    tops: [Real; 3],
    /// Panel height.
    panel: Real,
    /// Path length, m (the s axis spans it).
    length: Real,
    /// |κ| at the curvature panel's edge, 1/m.
    kscale: Real,
    /// |dκ/ds| at the rate panel's edge, 1/m².
    sscale: Real,
    /// Clearance at the clearance panel's top, m.
    cmax: Real,
}

impl Layout {
    /// x of arc length `s` (m).
    fn xs(&self, s: Real) -> Real {
        self.ml + (self.w - self.ml - self.mr) * s / self.length
    }

    /// y of `v` in the signed panel `top` whose edges are ±`scale` (values beyond are drawn on
    /// the edge).
    fn y_signed(top: Real, panel: Real, v: Real, scale: Real) -> Real {
        let v = if v.is_nan() { 0.0 } else { v.clamp(-scale, scale) };
        top + panel / 2.0 - (panel / 2.0) * (v / scale)
    }

    /// y of curvature `k` (1/m).
    fn y_k(&self, k: Real) -> Real {
        Self::y_signed(self.tops[0], self.panel, k, self.kscale)
    }

    /// y of curvature rate `r` (1/m²).
    fn y_r(&self, r: Real) -> Real {
        Self::y_signed(self.tops[1], self.panel, r, self.sscale)
    }

    /// y of clearance `c` (m).
    fn y_c(&self, c: Real) -> Real {
        self.tops[2] + self.panel - self.panel * (c / self.cmax)
    }

    /// The right edge of the panels, px.
    fn right(&self) -> Real {
        self.w - self.mr
    }

    /// A vertical axis title, centred on `y`, left of the panel.
    fn y_label(&self, out: &mut String, label: &str, y: Real) {
        let x = self.ml - 40.0;
        let _ = writeln!(
            out,
            r#"<text x="{x:.1}" y="{y:.1}" font-size="12" transform="rotate(-90 {x:.1} {y:.1})" text-anchor="middle">{label}</text>"#
        );
    }

    /// Tick labels at `values` on the left of a panel, at heights `y(v)`.
    fn ticks(&self, out: &mut String, values: [Real; 3], y: impl Fn(Real) -> Real) {
        for v in values {
            let _ = writeln!(
                out,
                r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{v:.2}</text>"#,
                self.ml - 6.0,
                y(v) + 4.0
            );
        }
    }
}

/// A forward plan's profile along its arc length, as an SVG: κ(s) against ±κ_max (samples above
/// it drawn red), the analytic dκ/ds at the samples against ±σ_max when the report records one
/// ([`PlanReport::sharpness_limit`]), with the curvature jumps at the knots marked, and the
/// footprint's clearance to the nearest obstacle at each sample (capped at 2 m) with the
/// smallest marked.
pub fn profile_svg(world: &World, robot: &Robot, report: &PlanReport, title: &str) -> String {
    let samples: Vec<(Real, Real, Real)> = report.samples.iter().map(|s| (s.s, s.kappa, s.dkappa)).collect();
    let input = ProfileInput {
        poses: report.samples.iter().map(|s| (s.s, s.x, s.y, s.theta)).collect(),
        runs: vec![ProfileRun::from_samples(&samples, &report.curvature_jumps)],
        stops: Vec::new(),
        kappa_limit: report.curvature_limit,
        sharpness_limit: report.sharpness_limit,
        feasible: report.feasible,
        max_sharpness: (report.max_sharpness, report.sharpness_proof),
        curvature_continuous: report.curvature_continuous,
    };
    draw_profile(world, robot, &input, title)
}

/// The picture of `input` (see the module docs).
pub(in crate::output) fn draw_profile(world: &World, robot: &Robot, input: &ProfileInput, title: &str) -> String {
    let clear: Vec<Real> = input
        .poses
        .iter()
        .map(|&(_, x, y, theta)| {
            let pose = crate::geometry::Pose::new(Point::new(x, y), theta);
            world.clearance(&robot.footprint, &pose, CLEARANCE_CAP).distance
        })
        .collect();
    let (w, ml, mr, mt, panel, gap) = (820.0, 70.0, 20.0, 40.0, 170.0, 40.0);
    let tops = [mt, mt + panel + gap, mt + 2.0 * (panel + gap)];
    let h = tops[2] + panel + 62.0;
    let finite = |v: Real| if v.is_finite() { v.abs() } else { 0.0 };
    let ends = input.runs.iter().flat_map(|r| r.kappa.iter().map(|p| p.0)).chain(input.poses.iter().map(|p| p.0));
    let length = ends.fold(0.0, Real::max).max(1e-9);
    let kmax_seen = input.runs.iter().flat_map(|r| r.kappa.iter().map(|p| finite(p.1))).fold(0.0, Real::max);
    let kscale = (input.kappa_limit.unwrap_or(0.0) * 1.25).max(kmax_seen * 1.05).max(1e-6);
    let smax_seen = input.runs.iter().flat_map(|r| r.dkappa.iter().map(|p| finite(p.1))).fold(0.0, Real::max);
    // With a limit, the ±σ_max lines stay well inside the panel however large one sampled rate
    // is (a smooth curve that nearly stops has a huge one); larger values are drawn on the edge.
    let sscale = match input.sharpness_limit {
        Some(sigma) => (sigma * 1.25).max((smax_seen * 1.05).min(sigma * 4.0)),
        // Without a limit or a rate (lines and arcs only), the κ panel's scale: 1/m per m.
        None if smax_seen > 1e-9 => smax_seen * 1.05,
        None => kscale,
    }
    .max(1e-6);
    let cmax = clear.iter().copied().fold(0.0, Real::max).max(0.05);
    let lay = Layout { w, ml, mr, tops, panel, length, kscale, sscale, cmax };
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{}">"#,
        super::svg::FONT_FAMILY
    );
    let _ = writeln!(out, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(out, r#"<text x="{ml}" y="24" font-size="15">{}</text>"#, esc(title));
    for top in tops {
        let _ = writeln!(
            out,
            r##"<rect x="{ml}" y="{top}" width="{}" height="{panel}" fill="none" stroke="#333"/>"##,
            w - ml - mr
        );
    }
    draw_stops(&mut out, &lay, &input.stops);
    curvature_panel(&mut out, &lay, input);
    rate_panel(&mut out, &lay, input);
    clearance_panel(&mut out, &lay, &input.poses, &clear);
    footer(&mut out, &lay, input);
    out.push_str("</svg>\n");
    out
}

/// A horizontal dashed red line at `y` across the panels, of class `class`.
fn limit_line(out: &mut String, lay: &Layout, class: &str, y: Real) {
    let _ = writeln!(
        out,
        r##"<line class="{class}" x1="{}" x2="{:.2}" y1="{y:.2}" y2="{y:.2}" stroke="#c62828" stroke-dasharray="6 4"/>"##,
        lay.ml,
        lay.right()
    );
}

/// A grey zero line in the signed panel whose zero is at `y`.
fn zero_line(out: &mut String, lay: &Layout, y: Real) {
    let _ = writeln!(out, r##"<line x1="{}" x2="{:.2}" y1="{y:.2}" y2="{y:.2}" stroke="#bbb"/>"##, lay.ml, lay.right());
}

/// The top panel: κ(s) of every run, the zero line, ±κ_max, the points above the limit in red,
/// and the curvature jumps as red lines from κ before to κ after.
fn curvature_panel(out: &mut String, lay: &Layout, input: &ProfileInput) {
    zero_line(out, lay, lay.y_k(0.0));
    if let Some(l) = input.kappa_limit {
        for k in [l, -l] {
            limit_line(out, lay, "limit", lay.y_k(k));
        }
        let _ = writeln!(
            out,
            r##"<text x="{:.1}" y="{:.1}" font-size="11" fill="#c62828" text-anchor="end">±{l:.3} 1/m limit</text>"##,
            lay.right() - 4.0,
            lay.y_k(l) - 4.0
        );
    }
    for run in &input.runs {
        let pts: Vec<String> = run.kappa.iter().map(|&(s, k)| format!("{:.2},{:.2}", lay.xs(s), lay.y_k(k))).collect();
        let _ = writeln!(
            out,
            r##"<polyline class="kappa" points="{}" fill="none" stroke="#1f6feb" stroke-width="1.5"/>"##,
            pts.join(" ")
        );
    }
    if let Some(l) = input.kappa_limit {
        for &(s, k) in input.runs.iter().flat_map(|r| &r.kappa).filter(|p| !(p.1.abs() <= l)) {
            let _ = writeln!(
                out,
                r##"<circle class="over" cx="{:.2}" cy="{:.2}" r="2" fill="#c62828"/>"##,
                lay.xs(s),
                lay.y_k(k)
            );
        }
    }
    for &(s, before, after, _) in input.runs.iter().flat_map(|r| &r.jumps) {
        let x = lay.xs(s);
        let _ = writeln!(
            out,
            r##"<line class="jump" x1="{x:.2}" x2="{x:.2}" y1="{:.2}" y2="{:.2}" stroke="#c62828" stroke-width="3"/>"##,
            lay.y_k(before),
            lay.y_k(after)
        );
    }
    lay.y_label(out, "κ (1/m)", lay.tops[0] + lay.panel / 2.0);
    lay.ticks(out, [lay.kscale, 0.0, -lay.kscale], |k| lay.y_k(k));
}

/// The middle panel: dκ/ds of every run, the zero line, ±σ_max, the points beyond it in red, and
/// every curvature jump (an infinite rate) as a red line over the whole panel, labelled with its
/// size.
fn rate_panel(out: &mut String, lay: &Layout, input: &ProfileInput) {
    let (top, panel) = (lay.tops[1], lay.panel);
    zero_line(out, lay, lay.y_r(0.0));
    if let Some(sigma) = input.sharpness_limit {
        for r in [sigma, -sigma] {
            limit_line(out, lay, "sharpness-limit", lay.y_r(r));
        }
        let _ = writeln!(
            out,
            r##"<text x="{:.1}" y="{:.1}" font-size="11" fill="#c62828" text-anchor="end">±{sigma:.3} 1/m² limit</text>"##,
            lay.right() - 4.0,
            lay.y_r(sigma) - 4.0
        );
    }
    for run in &input.runs {
        let pts: Vec<String> = run.dkappa.iter().map(|&(s, r)| format!("{:.2},{:.2}", lay.xs(s), lay.y_r(r))).collect();
        let _ = writeln!(
            out,
            r##"<polyline class="dkappa" points="{}" fill="none" stroke="#6b3fa0" stroke-width="1.5"/>"##,
            pts.join(" ")
        );
    }
    if let Some(sigma) = input.sharpness_limit {
        let slack = sigma * (1.0 + crate::maneuver::SHARPNESS_SLACK);
        for &(s, r) in input.runs.iter().flat_map(|r| &r.dkappa).filter(|p| !(p.1.abs() <= slack)) {
            let _ = writeln!(
                out,
                r##"<circle class="over-sharpness" cx="{:.2}" cy="{:.2}" r="2" fill="#c62828"/>"##,
                lay.xs(s),
                lay.y_r(r)
            );
        }
    }
    for (i, &(s, _, _, size)) in input.runs.iter().flat_map(|r| &r.jumps).enumerate() {
        let x = lay.xs(s);
        let _ = writeln!(
            out,
            r##"<line class="jump" x1="{x:.2}" x2="{x:.2}" y1="{top:.2}" y2="{:.2}" stroke="#c62828" stroke-width="2"/>"##,
            top + panel
        );
        if i < MAX_JUMP_LABELS {
            // Staggered, so labels of nearby jumps do not overlap.
            // Labels near the right edge go left of their line, so they stay inside the picture.
            let y = top + 12.0 + 12.0 * (i % 4) as Real;
            let (dx, anchor) = if x > lay.right() - 90.0 { (-3.0, "end") } else { (3.0, "start") };
            let _ = writeln!(
                out,
                r##"<text class="jump" x="{:.2}" y="{y:.1}" font-size="10" fill="#c62828" text-anchor="{anchor}">jump {size:.3} 1/m</text>"##,
                x + dx
            );
        }
    }
    lay.y_label(out, "dκ/ds (1/m²)", top + panel / 2.0);
    lay.ticks(out, [lay.sscale, 0.0, -lay.sscale], |r| lay.y_r(r));
}

/// A grey dotted line over all panels at every stop, named at the top.
fn draw_stops(out: &mut String, lay: &Layout, stops: &[(Real, &'static str)]) {
    let (y0, y1) = (lay.tops[0], lay.tops[2] + lay.panel);
    for &(s, what) in stops {
        let x = lay.xs(s);
        let (dx, anchor) = if x > lay.right() - 90.0 { (-3.0, "end") } else { (3.0, "start") };
        let _ = writeln!(
            out,
            r##"<line class="stop" x1="{x:.2}" x2="{x:.2}" y1="{y0:.2}" y2="{y1:.2}" stroke="#52606d" stroke-dasharray="2 3"/><text class="stop" x="{:.2}" y="{:.1}" font-size="10" fill="#52606d" text-anchor="{anchor}">{what}</text>"##,
            x + dx,
            y0 - 4.0
        );
    }
}

/// The bottom panel: the clearance at each pose, its minimum marked.
fn clearance_panel(out: &mut String, lay: &Layout, poses: &[(Real, Real, Real, Real)], clear: &[Real]) {
    let (top, panel) = (lay.tops[2], lay.panel);
    let pts: Vec<String> =
        poses.iter().zip(clear).map(|(p, c)| format!("{:.2},{:.2}", lay.xs(p.0), lay.y_c(*c))).collect();
    let _ = writeln!(
        out,
        r##"<polyline class="clearance" points="{}" fill="none" stroke="#0a7d32" stroke-width="1.5"/>"##,
        pts.join(" ")
    );
    if let Some((j, c)) = clear.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)) {
        let s = poses[j].0;
        // The label goes left of the mark in the right third, so it stays inside the picture.
        let (dx, anchor) =
            if lay.xs(s) > lay.ml + (lay.right() - lay.ml) * 2.0 / 3.0 { (-6.0, "end") } else { (6.0, "start") };
        let _ = writeln!(
            out,
            r##"<circle class="min-clearance" cx="{:.2}" cy="{:.2}" r="4" fill="none" stroke="#c62828" stroke-width="2"/><text x="{:.2}" y="{:.2}" font-size="11" fill="#c62828" text-anchor="{anchor}">min {c:.3} m at s = {s:.2} m</text>"##,
            lay.xs(s),
            lay.y_c(*c),
            lay.xs(s) + dx,
            (lay.y_c(*c) - 6.0).max(top + 12.0)
        );
    }
    lay.y_label(out, "clearance (m)", top + panel / 2.0);
    for c in [lay.cmax, 0.0] {
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{c:.2}</text>"#,
            lay.ml - 6.0,
            lay.y_c(c) + 4.0
        );
    }
}

/// The s axis under the panels and two lines of legend: the verdict and what the clearance is;
/// the proven bound on |dκ/ds| against σ_max, the continuity and the stops.
fn footer(out: &mut String, lay: &Layout, input: &ProfileInput) {
    let bottom = lay.tops[2] + lay.panel;
    for k in 0..=5 {
        let s = lay.length * k as Real / 5.0;
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{s:.1}</text>"#,
            lay.xs(s),
            bottom + 16.0
        );
    }
    let verdict = if input.feasible { "certified feasible" } else { "NOT feasible" };
    let bound = match input.max_sharpness {
        (Some(b), SharpnessProof::Bound) => format!("max |dκ/ds| ≤ {b:.3} 1/m² (proven bound)"),
        (Some(b), _) => format!("max |dκ/ds| {b:.3} 1/m² (exact)"),
        (None, SharpnessProof::CurvatureJump) => "max |dκ/ds| infinite (κ jumps: red)".to_string(),
        (None, _) => "max |dκ/ds| not proven (analytic at the samples)".to_string(),
    };
    let limit = input.sharpness_limit.map_or("no sharpness limit".to_string(), |s| format!("limit {s:.3} 1/m²"));
    let continuity = if input.curvature_continuous { "κ continuous within runs" } else { "κ jumps within a run" };
    let stops = match input.stops.len() {
        0 => String::new(),
        1 => " · 1 stop (dotted)".to_string(),
        n => format!(" · {n} stops (dotted)"),
    };
    let lines = [
        format!(
            "arc length s (m) · {verdict} · clearance of the footprint to obstacles, samples every ≤ 5 cm, capped at {CLEARANCE_CAP} m"
        ),
        format!("{bound} · {limit} · {continuity}{stops}"),
    ];
    for (i, l) in lines.iter().enumerate() {
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">{}</text>"#,
            (lay.ml + lay.right()) / 2.0,
            bottom + 34.0 + 16.0 * i as Real,
            esc(l)
        );
    }
}
