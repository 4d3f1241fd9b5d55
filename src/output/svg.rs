//! SVG pictures of a plan: the map with the path and the swept footprint ([`plan_svg`]), several
//! paths on one map ([`paths_svg`]) and the optimizer's convergence ([`history_svg`]); the
//! curvature, its rate and the clearance along the path are [`super::profile_svg`]'s.
//!
//! The pictures are plain SVG 1.1 text with stable ids and classes (`#path`, `.obstacle`,
//! `.footprint`, `#collision`, `.kappa`, `.clearance`, `.insertion`), so tests and scripts can
//! pick elements out of them, and the figures in `docs/` are written by exactly these functions
//! (`slimepath reproduce`). Coordinates are printed with two decimals: the same plan gives the
//! same bytes. Text uses a plain font list ([`FONT_FAMILY`]), no embedded fonts.
//!
//! ```
//! use slimepath::io::{map::load_map, urdf::load_robot};
//! use slimepath::output::plan_svg;
//! use slimepath::planner::{plan, PlannerConfig};
//! use std::path::Path;
//!
//! let root = Path::new(env!("CARGO_MANIFEST_DIR"));
//! let map = load_map(&root.join("maps/u-trap.ron"))?;
//! let robot = load_robot(&root.join("robots/disc-agv.urdf"))?;
//! let p = plan(&map, &robot, &PlannerConfig::default().with_seed(1))?;
//! let svg = plan_svg(&map.world, &robot, &p, "u-trap, disc AGV");
//! assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
//! assert!(svg.contains(r#"<polyline id="path""#));
//! assert_eq!(svg.matches(r#"class="obstacle""#).count(), map.world.obstacles().len());
//! # Ok::<(), slimepath::Error>(())
//! ```

use super::report::output_samples;
use super::SAMPLE_SPACING;
use crate::certify::failure_kind;
use crate::geometry::curve::ArcSample;
use crate::geometry::polygon::rectangle_corners;
use crate::geometry::{Point, Real};
use crate::optimizer::{ConvergenceHistory, Event};
use crate::planner::Plan;
use crate::robot::Robot;
use crate::world::{ObstacleShape, World};
use std::fmt::Write as _;

/// The `font-family` of every picture: a plain list of fonts found on common systems, ending in
/// the generic family, so any viewer renders the text without embedded fonts.
pub const FONT_FAMILY: &str = "DejaVu Sans, Arial, Helvetica, sans-serif";

/// Escapes text for XML.
pub(in crate::output) fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// The map-to-pixel transform of the map pictures ([`plan_svg`] and
/// [`crate::output::maneuver::maneuver_svg`]): the map's bounds scaled to a width, y flipped.
pub(in crate::output) struct Frame {
    /// The map's lower-left corner, m.
    min: Point,
    /// The map's upper-right corner, m.
    max: Point,
    /// Pixels per metre.
    scale: Real,
    /// Pixels per half metre: extents are taken as differences of halves, which cannot
    /// overflow (bounds of ±1e308 gave `width="NaN"`) and are exact otherwise, so pictures of
    /// ordinary maps are unchanged bit for bit.
    half_scale: Real,
    /// Blank border around the map, px.
    pub(in crate::output) margin: Real,
}

impl Frame {
    /// The frame that draws `world`'s bounds `width_px` pixels wide.
    pub(in crate::output) fn new(world: &World, width_px: Real) -> Self {
        let b = world.bounds();
        let half = |hi: Real, lo: Real| 0.5 * hi - 0.5 * lo;
        let mut half_scale = width_px / half(b.max.x, b.min.x);
        // A map more than 125 times taller than wide is drawn 100,000 px tall at most.
        if half(b.max.y, b.min.y) * half_scale > 1e5 {
            half_scale = 1e5 / half(b.max.y, b.min.y);
        }
        Frame { min: b.min, max: b.max, scale: 0.5 * half_scale, half_scale, margin: 20.0 }
    }
    /// World to pixel (y up in the world, down on screen).
    pub(in crate::output) fn px(&self, p: Point) -> (Real, Real) {
        (
            self.margin + (0.5 * p.x - 0.5 * self.min.x) * self.half_scale,
            self.margin + (0.5 * self.max.y - 0.5 * p.y) * self.half_scale,
        )
    }
    /// The picture's width and height, px: the map, its margins and `legend_px` for the legend.
    fn size(&self, legend_px: Real) -> (Real, Real) {
        let (w, h) = (
            (0.5 * self.max.x - 0.5 * self.min.x) * self.half_scale,
            (0.5 * self.max.y - 0.5 * self.min.y) * self.half_scale,
        );
        (w + 2.0 * self.margin, h + 2.0 * self.margin + legend_px)
    }
    /// Points as an SVG `points` attribute value, in pixels with two decimals.
    pub(in crate::output) fn points(&self, pts: impl IntoIterator<Item = Point>) -> String {
        pts.into_iter()
            .map(|p| {
                let (x, y) = self.px(p);
                format!("{x:.2},{y:.2}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// An SVG picture of the map, the path, the footprint along it, start, goal, nodes and a legend.
pub fn plan_svg(world: &World, robot: &Robot, plan: &Plan, title: &str) -> String {
    let f = Frame::new(world, 800.0);
    let mut s = String::new();
    let bottom = open_picture(&mut s, &f, 90.0);
    draw_obstacles(&mut s, &f, world);
    let samples = output_samples(&plan.curve, SAMPLE_SPACING);
    draw_footprints(&mut s, &f, robot, &samples);
    draw_path(&mut s, &f, plan, &samples);
    draw_legend(&mut s, &f, plan, title, bottom + 24.0);
    s.push_str("</svg>\n");
    s
}

/// One path of a [`paths_svg`] picture: the plan whose certified curve is drawn and its line
/// in the legend.
#[derive(Debug, Clone)]
pub struct LabelledPath<'a> {
    /// The plan; its curve is drawn.
    pub plan: &'a Plan,
    /// The path's legend line (plain text).
    pub legend: String,
    /// Dashed rather than solid, to tell one family of paths from another.
    pub dashed: bool,
}

/// The colours of [`paths_svg`]'s paths, in order (Okabe–Ito's colour-blind-safe palette, its
/// yellow replaced by a brown that shows on white); the ninth path takes the first again.
const PATH_COLOURS: [&str; 8] =
    ["#E69F00", "#0072B2", "#009E73", "#D55E00", "#56B4E9", "#CC79A7", "#000000", "#8C510A"];

/// An SVG picture of the map with several paths over it (`.path`, ids `path-INDEX`), each in
/// its own colour, the start and goal of the first, and under the map the title and one legend
/// line per path with a swatch of its line. Nodes and footprints are left out: with several
/// paths they would hide the routes the picture compares.
///
/// ```
/// use slimepath::io::{map::load_map, urdf::load_robot};
/// use slimepath::output::{paths_svg, LabelledPath};
/// use slimepath::planner::{plan, PlannerConfig};
/// use std::path::Path;
///
/// let root = Path::new(env!("CARGO_MANIFEST_DIR"));
/// let map = load_map(&root.join("maps/u-trap.ron"))?;
/// let robot = load_robot(&root.join("robots/disc-agv.urdf"))?;
/// let a = plan(&map, &robot, &PlannerConfig::default().with_seed(1))?;
/// let b = plan(&map, &robot, &PlannerConfig::default().with_seed(2))?;
/// let paths = [
///     LabelledPath { plan: &a, legend: "seed 1".into(), dashed: false },
///     LabelledPath { plan: &b, legend: "seed 2".into(), dashed: true },
/// ];
/// let svg = paths_svg(&map.world, &paths, "u-trap, two seeds");
/// assert_eq!(svg.matches(r#"class="path""#).count(), 2);
/// assert!(svg.contains("seed 2") && svg.contains("stroke-dasharray"));
/// # Ok::<(), slimepath::Error>(())
/// ```
pub fn paths_svg(world: &World, paths: &[LabelledPath<'_>], title: &str) -> String {
    let f = Frame::new(world, 800.0);
    let mut s = String::new();
    let line_px = 20.0;
    let bottom = open_picture(&mut s, &f, 24.0 + line_px * paths.len() as Real);
    draw_obstacles(&mut s, &f, world);
    for (i, p) in paths.iter().enumerate() {
        let colour = PATH_COLOURS[i % PATH_COLOURS.len()];
        let dash = if p.dashed { r#" stroke-dasharray="8 5""# } else { "" };
        let pts = f.points(output_samples(&p.plan.curve, SAMPLE_SPACING).iter().map(|q| Point::new(q.x, q.y)));
        let _ = writeln!(
            s,
            r#"<polyline class="path" id="path-{i}" points="{pts}" fill="none" stroke="{colour}" stroke-width="2.2" stroke-opacity="0.9"{dash}/>"#
        );
    }
    if let Some(first) = paths.first() {
        for (id, q, fill) in
            [("start", first.plan.endpoints.start, "#0a7d32"), ("goal", first.plan.endpoints.goal, "#c62828")]
        {
            let (cx, cy) = f.px(q);
            let _ = writeln!(s, r#"<circle id="{id}" cx="{cx:.2}" cy="{cy:.2}" r="6" fill="{fill}"/>"#);
        }
    }
    let ly = bottom + 24.0;
    let _ = writeln!(s, r#"<text x="{:.1}" y="{ly:.1}" font-size="14">{}</text>"#, f.margin, esc(title));
    for (i, p) in paths.iter().enumerate() {
        let y = ly + line_px * (i + 1) as Real;
        let colour = PATH_COLOURS[i % PATH_COLOURS.len()];
        let dash = if p.dashed { r#" stroke-dasharray="8 5""# } else { "" };
        let _ = writeln!(
            s,
            r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{colour}" stroke-width="3"{dash}/><text x="{:.1}" y="{y:.1}" font-size="13">{}</text>"#,
            f.margin,
            y - 4.5,
            f.margin + 34.0,
            y - 4.5,
            f.margin + 42.0,
            esc(&p.legend)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// Opens a picture of `f`'s map with `legend_px` of room below it for the legend: the `<svg>`
/// element, a white background and the map's bounds (`#bounds`). Returns the y of the map's
/// lower edge, px, from which the caller writes its legend. The caller closes the `<svg>`.
pub(in crate::output) fn open_picture(s: &mut String, f: &Frame, legend_px: Real) -> Real {
    let (w, h) = f.size(legend_px);
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" font-family="{FONT_FAMILY}">"#
    );
    let _ = writeln!(s, r#"<rect x="0" y="0" width="{w:.0}" height="{h:.0}" fill="white"/>"#);
    let (x0, y0) = f.px(Point::new(f.min.x, f.max.y));
    let (x1, y1) = f.px(Point::new(f.max.x, f.min.y));
    let _ = writeln!(
        s,
        r##"<rect id="bounds" x="{x0:.2}" y="{y0:.2}" width="{:.2}" height="{:.2}" fill="#fafafa" stroke="#333" stroke-width="1.5"/>"##,
        x1 - x0,
        y1 - y0
    );
    y1
}

/// Every obstacle as a `circle` or `polygon` of class `obstacle`, with id `obstacle-INDEX`.
pub(in crate::output) fn draw_obstacles(s: &mut String, f: &Frame, world: &World) {
    for (i, o) in world.obstacles().iter().enumerate() {
        let style = r##"fill="#9aa5b1" stroke="#52606d" stroke-width="1""##;
        match &o.shape {
            ObstacleShape::Circle { center, radius } => {
                let (cx, cy) = f.px(Point::new(center[0], center[1]));
                let _ = writeln!(
                    s,
                    r#"<circle class="obstacle" id="obstacle-{i}" cx="{cx:.2}" cy="{cy:.2}" r="{:.2}" {style}/>"#,
                    radius * f.scale
                );
            }
            ObstacleShape::Polygon { vertices } => {
                let pts = f.points(vertices.iter().map(|v| Point::new(v[0], v[1])));
                let _ = writeln!(s, r#"<polygon class="obstacle" id="obstacle-{i}" points="{pts}" {style}/>"#);
            }
            ObstacleShape::Rectangle { center, size, angle } => {
                let pts = f.points(rectangle_corners(*center, *size, *angle));
                let _ = writeln!(s, r#"<polygon class="obstacle" id="obstacle-{i}" points="{pts}" {style}/>"#);
            }
        }
    }
}

/// Footprint outlines about every metre (at most 60) and at the goal, so the swept area can be
/// judged by eye; nothing for a point robot.
fn draw_footprints(s: &mut String, f: &Frame, robot: &Robot, samples: &[ArcSample]) {
    if robot.footprint.is_point() {
        return;
    }
    let step = (samples.len() / 60).max((1.0 / SAMPLE_SPACING) as usize).max(1);
    for smp in samples.iter().step_by(step).chain(samples.last()) {
        let style = r##"fill="#4c9aff" fill-opacity="0.12" stroke="#1f6feb" stroke-width="0.8""##;
        draw_footprint_at(s, f, robot, (smp.x, smp.y, smp.theta), style);
    }
}

/// The footprint's pieces at the body pose `(x, y, theta)` (m, m, rad), each a `polygon` of
/// class `footprint` drawn with the SVG attributes `style`.
pub(in crate::output) fn draw_footprint_at(
    s: &mut String,
    f: &Frame,
    robot: &Robot,
    pose: (Real, Real, Real),
    style: &str,
) {
    let (x, y, theta) = pose;
    let (sn, cs) = theta.sin_cos();
    for piece in robot.footprint.pieces() {
        let pts =
            f.points(piece.outline().iter().map(|v| Point::new(x + cs * v[0] - sn * v[1], y + sn * v[0] + cs * v[1])));
        let _ = writeln!(s, r#"<polygon class="footprint" points="{pts}" {style}/>"#);
    }
}

/// The path (green when feasible, red otherwise), the first collision, the nodes, start and goal.
fn draw_path(s: &mut String, f: &Frame, plan: &Plan, samples: &[ArcSample]) {
    let color = if plan.feasible() { "#0a7d32" } else { "#c62828" };
    let pts = f.points(samples.iter().map(|p| Point::new(p.x, p.y)));
    let _ = writeln!(s, r#"<polyline id="path" points="{pts}" fill="none" stroke="{color}" stroke-width="2.5"/>"#);
    if let Some(v) = plan.certificate.first_collision {
        let (cx, cy) = f.px(Point::new(v.x, v.y));
        let _ = writeln!(
            s,
            r##"<circle id="collision" cx="{cx:.2}" cy="{cy:.2}" r="7" fill="none" stroke="#c62828" stroke-width="2.5"/>"##
        );
    }
    for (i, n) in plan.nodes.iter().enumerate() {
        let (cx, cy) = f.px(*n);
        let _ = writeln!(
            s,
            r##"<circle class="node" id="node-{i}" cx="{cx:.2}" cy="{cy:.2}" r="4" fill="white" stroke="#6b3fa0" stroke-width="2"/>"##
        );
    }
    for (id, p, fill) in [("start", plan.endpoints.start, "#0a7d32"), ("goal", plan.endpoints.goal, "#c62828")] {
        let (cx, cy) = f.px(p);
        let _ = writeln!(s, r#"<circle id="{id}" cx="{cx:.2}" cy="{cy:.2}" r="6" fill="{fill}"/>"#);
    }
}

/// Three lines of legend under the map, from `ly` px down: title, method and seed; the verdict
/// with length, curvature and clearance; nodes, evaluations and time.
fn draw_legend(s: &mut String, f: &Frame, plan: &Plan, title: &str, ly: Real) {
    let c = &plan.certificate;
    let status = if plan.feasible() {
        "certified feasible".to_string()
    } else {
        format!("NOT feasible: {}", failure_kind(c).unwrap_or("?"))
    };
    let limit = plan.curvature_limit.map_or("none".to_string(), |k| format!("{k:.3}"));
    let lines = [
        format!("{} — {} (seed {})", esc(title), esc(&plan.method), plan.seed),
        format!(
            "length {:.3} m · max curvature {:.3} 1/m (limit {limit}) · min clearance {:.3} m · {status}",
            c.length, c.max_curvature, c.min_clearance
        ),
        format!(
            "{} nodes · {} evaluations · {:.1} ms · green: start, red: goal, purple: nodes",
            plan.nodes.len(),
            plan.evaluations,
            plan.planning_time.as_secs_f64() * 1e3
        ),
    ];
    for (i, l) in lines.iter().enumerate() {
        let _ = writeln!(s, r#"<text x="{:.1}" y="{:.1}" font-size="14">{l}</text>"#, f.margin, ly + 20.0 * i as Real);
    }
}

/// Clearance of the footprint at each sample's pose, m, up to `cap` (further is reported as
/// `cap`). Obstacles only: the map edge is not counted.
pub fn sample_clearances(world: &World, robot: &Robot, samples: &[ArcSample], cap: Real) -> Vec<Real> {
    samples
        .iter()
        .map(|s| {
            world.clearance(&robot.footprint, &crate::geometry::Pose::new(Point::new(s.x, s.y), s.theta), cap).distance
        })
        .collect()
}

/// The layout of [`history_svg`]: iterations along x (runs one after another), best fitness on
/// a log scale along y, sizes in px.
struct Chart {
    /// Picture width and height.
    w: Real,
    h: Real,
    /// Margins: left, right, top, bottom.
    ml: Real,
    mr: Real,
    mt: Real,
    mb: Real,
    /// Iterations over all runs (at least 2).
    total: usize,
    /// log10 of the lowest and highest fitness drawn.
    lo: Real,
    hi: Real,
}

impl Chart {
    /// x of overall iteration `i`.
    fn xs(&self, i: usize) -> Real {
        self.ml + (self.w - self.ml - self.mr) * i as Real / (self.total - 1) as Real
    }

    /// y of fitness `v` (log scale; non-positive values at the bottom edge's far side).
    fn ys(&self, v: Real) -> Real {
        self.mt + (self.h - self.mt - self.mb) * (1.0 - (v.max(1e-300).log10() - self.lo) / (self.hi - self.lo))
    }
}

/// An SVG convergence chart: best fitness per iteration for each run (log scale), with node
/// insertions (purple lines) and stagnation events (orange ticks) marked.
pub fn history_svg(history: &[(String, ConvergenceHistory)], title: &str) -> String {
    let (w, h, ml, mr, mt, mb) = (820.0, 420.0, 70.0, 20.0, 40.0, 60.0);
    let total: usize = history.iter().map(|(_, hst)| hst.records.len()).sum::<usize>().max(2);
    let vals: Vec<Real> = history
        .iter()
        .flat_map(|(_, hst)| hst.records.iter().map(|r| r.best))
        .filter(|v| *v > 0.0 && v.is_finite())
        .collect();
    let (lo, hi) = vals.iter().fold((Real::INFINITY, Real::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    let (lo, hi) = if lo.is_finite() { (lo.log10(), (hi.log10()).max(lo.log10() + 1e-3)) } else { (0.0, 1.0) };
    let chart = Chart { w, h, ml, mr, mt, mb, total, lo, hi };
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{FONT_FAMILY}">"#
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(s, r#"<text x="{ml}" y="24" font-size="15">{}</text>"#, esc(title));
    let _ = writeln!(
        s,
        r##"<rect x="{ml}" y="{mt}" width="{}" height="{}" fill="none" stroke="#333"/>"##,
        w - ml - mr,
        h - mt - mb
    );
    for k in 0..=4 {
        let v = 10f64.powf(lo + (hi - lo) * k as Real / 4.0);
        let y = chart.ys(v);
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{v:.3}</text>"#,
            ml - 6.0,
            y + 4.0
        );
    }
    let mut offset = 0;
    let mut insertions = 0;
    for (k, (name, hst)) in history.iter().filter(|(_, h)| !h.records.is_empty()).enumerate() {
        draw_run(&mut s, &chart, (k, name, hst), offset, &mut insertions);
        offset += hst.records.len();
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">iteration (runs one after another) · best fitness, log scale · purple: node insertion · orange: stagnation</text>"#,
        w / 2.0,
        h - 8.0
    );
    s.push_str("</svg>\n");
    s
}

/// Run `k` (named `name`) of [`history_svg`], starting at overall iteration `offset`: its best
/// fitness, its events, and its name under the chart. `insertions` counts the insertion labels
/// drawn so far, to stagger them.
fn draw_run(
    s: &mut String,
    chart: &Chart,
    (k, name, hst): (usize, &str, &ConvergenceHistory),
    offset: usize,
    insertions: &mut usize,
) {
    let (h, mt, mb) = (chart.h, chart.mt, chart.mb);
    let colors = ["#1f6feb", "#0a7d32", "#c62828", "#6b3fa0", "#b35900"];
    let c = colors[k % colors.len()];
    let pts: Vec<String> = hst
        .records
        .iter()
        .enumerate()
        .map(|(i, r)| format!("{:.2},{:.2}", chart.xs(offset + i), chart.ys(r.best)))
        .collect();
    let _ = writeln!(
        s,
        r#"<polyline class="best" data-run="{}" points="{}" fill="none" stroke="{c}" stroke-width="2"/>"#,
        esc(name),
        pts.join(" ")
    );
    for (i, r) in hst.records.iter().enumerate() {
        for e in &r.events {
            let x = chart.xs(offset + i);
            match e {
                Event::Insertion { dim } => {
                    // Stagger the labels: insertions often come a few iterations apart.
                    let label_y = mt + 14.0 + 13.0 * (*insertions % 4) as Real;
                    *insertions += 1;
                    let _ = writeln!(
                        s,
                        r##"<line class="insertion" x1="{x:.2}" x2="{x:.2}" y1="{mt}" y2="{}" stroke="#6b3fa0" stroke-dasharray="4 3"/><text x="{:.2}" y="{}" font-size="11" fill="#6b3fa0">m={}</text>"##,
                        h - mb,
                        x + 3.0,
                        label_y,
                        dim / 2
                    );
                }
                Event::Stagnation => {
                    let _ = writeln!(
                        s,
                        r##"<line class="stagnation" x1="{x:.2}" x2="{x:.2}" y1="{}" y2="{}" stroke="#e08a00" stroke-width="2"/>"##,
                        h - mb,
                        h - mb - 8.0
                    );
                }
                _ => {}
            }
        }
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" fill="{c}">{}</text>"#,
        chart.xs(offset) + 4.0,
        h - mb + 36.0 + 0.0 * k as Real,
        esc(name)
    );
}
