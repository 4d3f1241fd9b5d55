//! The SVG picture of a maneuver plan ([`maneuver_svg`]), drawn on the same frame, bounds and
//! obstacles as a forward plan's picture ([`crate::output::plan_svg`]), so the two kinds
//! of plan on one map line up pixel for pixel.
//!
//! What differs is the path: it is drawn run by run, because a run's direction is the point of
//! the picture. Stable classes let tests and scripts pick the parts out: `.forward`,
//! `.reverse` (dashed), `.rotation` (a turn on the spot), `.cusp` (a change of gear), `.obstacle`
//! and `.footprint`.

use super::{ManeuverReport, SegmentReport, StopKind};
use crate::geometry::{Point, Real};
use crate::maneuver::ManeuverSample;
use crate::output::profile::{draw_profile, ProfileInput, ProfileRun};
use crate::output::svg::{draw_footprint_at, draw_obstacles, esc, open_picture, Frame};
use crate::robot::Robot;
use crate::world::World;
use std::fmt::Write as _;

/// Room under the map for the three lines of legend, px.
const LEGEND_PX: Real = 70.0;

/// The plan as SVG: obstacles, the body's footprint about every metre, forward runs as solid
/// green lines, reverse runs dashed orange, turns on the spot as purple rings, and every cusp
/// as a red ring (`class="cusp"`), with the verdict, length, reverse length and cusps below.
/// A plan that is not feasible is drawn red throughout (its reverse runs still dashed).
pub fn maneuver_svg(world: &World, robot: &Robot, report: &ManeuverReport, title: &str) -> String {
    let f = Frame::new(world, 800.0);
    let mut s = String::new();
    let bottom = open_picture(&mut s, &f, LEGEND_PX);
    draw_obstacles(&mut s, &f, world);
    draw_bodies(&mut s, &f, robot, &report.samples);
    for run in report.samples.chunk_by(|a, b| a.segment == b.segment) {
        draw_run(&mut s, &f, run, report.feasible);
    }
    draw_cusps(&mut s, &f, &report.samples);
    for (id, p, fill) in [("start", report.start, "#0a7d32"), ("goal", report.goal, "#c62828")] {
        let (cx, cy) = f.px(Point::new(p[0], p[1]));
        let _ = writeln!(s, r#"<circle id="{id}" cx="{cx:.2}" cy="{cy:.2}" r="5" fill="{fill}"/>"#);
    }
    draw_legend(&mut s, &f, report, title, bottom);
    s.push_str("</svg>\n");
    s
}

/// The footprint at about every metre of the samples (every 20th sample, at most about 80
/// outlines) and at the last one; nothing for a point robot.
fn draw_bodies(s: &mut String, f: &Frame, robot: &Robot, samples: &[ManeuverSample]) {
    if robot.footprint.is_point() {
        return;
    }
    let style = r##"fill="#4c9aff" fill-opacity="0.10" stroke="#1f6feb" stroke-width="0.6""##;
    let step = (samples.len() / 80).max(20).max(1);
    for smp in samples.iter().step_by(step).chain(samples.last()) {
        draw_footprint_at(s, f, robot, (smp.x, smp.y, smp.theta), style);
    }
}

/// One segment's samples: a turn on the spot as a purple ring where it turns; a driven run as a
/// polyline with id `segment-INDEX`, green forward and dashed orange in reverse when the plan is
/// feasible, red otherwise.
fn draw_run(s: &mut String, f: &Frame, run: &[ManeuverSample], feasible: bool) {
    let (seg, direction) = (run[0].segment, run[0].direction);
    if direction == 0 {
        let (cx, cy) = f.px(Point::new(run[0].x, run[0].y));
        let _ = writeln!(
            s,
            r##"<circle class="rotation" cx="{cx:.2}" cy="{cy:.2}" r="9" fill="none" stroke="#6b3fa0" stroke-width="2.5"/>"##
        );
        return;
    }
    let (color, dash) = match (feasible, direction) {
        (false, _) => ("#c62828", if direction < 0 { r#" stroke-dasharray="8 5""# } else { "" }),
        (true, 1) => ("#0a7d32", ""),
        _ => ("#e07b00", r#" stroke-dasharray="8 5""#),
    };
    let class = if direction < 0 { "reverse" } else { "forward" };
    let pts = f.points(run.iter().map(|p| Point::new(p.x, p.y)));
    let _ = writeln!(
        s,
        r#"<polyline class="{class}" id="segment-{seg}" points="{pts}" fill="none" stroke="{color}" stroke-width="2.5"{dash}/>"#
    );
}

/// A red ring at every cusp: where one driven segment ends and the next driven segment goes
/// the other way. A turn on the spot between them does not hide the cusp (the last driven
/// segment's end is remembered across it).
fn draw_cusps(s: &mut String, f: &Frame, samples: &[ManeuverSample]) {
    let mut last: Option<(i8, Point)> = None;
    for w in samples.windows(2) {
        let boundary = w[0].segment != w[1].segment;
        if boundary && w[0].direction != 0 {
            last = Some((w[0].direction, Point::new(w[0].x, w[0].y)));
        }
        if let Some((d, p)) = last {
            if w[1].direction != 0 && w[1].direction != d && boundary {
                let (cx, cy) = f.px(p);
                let _ = writeln!(
                    s,
                    r##"<circle class="cusp" cx="{cx:.2}" cy="{cy:.2}" r="6" fill="white" stroke="#c62828" stroke-width="2.5"/>"##
                );
                last = None;
            }
        }
    }
}

/// Three lines of legend from `bottom` px (the map's lower edge) down: the title and seed; the
/// lengths, cusps, angle turned on the spot and verdict; what the colours mean.
fn draw_legend(s: &mut String, f: &Frame, report: &ManeuverReport, title: &str, bottom: Real) {
    let status = if report.feasible { "certified feasible" } else { "NOT feasible" };
    // A route that drives forward only (a forward-only robot's route-first plan) has nothing to
    // say about reversing; its legend says which curve it is instead.
    let forward_only = report.cusps == 0 && report.rotation == 0.0 && report.reverse_length <= 0.0;
    let lines = if forward_only {
        let kind = match report.segments.as_slice() {
            [crate::output::maneuver::SegmentReport::Arcs { pieces, .. }]
                if pieces.iter().any(|a| a.sharpness != 0.0) =>
            {
                "the route's clothoid turns and lines"
            }
            [crate::output::maneuver::SegmentReport::Arcs { .. }] => "the route's arcs and lines",
            _ => "smooth curve",
        };
        [
            format!("{} (seed {})", esc(title), report.seed),
            format!("length {:.3} m · {kind} · {status}", report.length),
            "green: the path (forward) · blue: the footprint along it".to_string(),
        ]
    } else {
        [
            format!("{} (seed {})", esc(title), report.seed),
            format!(
                "length {:.3} m, {:.3} m reversing · {} cusps · {:.2} rad turned on the spot · {status}",
                report.length, report.reverse_length, report.cusps, report.rotation
            ),
            "green: forward · dashed orange: reverse · red rings: cusps · purple rings: turns on the spot".to_string(),
        ]
    };
    for (i, l) in lines.iter().enumerate() {
        let y = bottom + 22.0 + 19.0 * i as Real;
        let _ = writeln!(s, r#"<text x="{:.1}" y="{y:.1}" font-size="14">{l}</text>"#, f.margin);
    }
}

/// The plan's profile along the arc length driven, as [`crate::output::profile_svg`] draws
/// a forward plan's: κ(s) against ±κ_max, dκ/ds against ±σ_max (when the report records the
/// robot's), and the body's clearance. The search's arcs, lines and clothoid pieces are drawn
/// exactly from the segments (κ piecewise linear, dκ/ds piecewise constant), a smooth curve
/// through its samples; a curvature jump within a run is red, and every stop (a cusp or a turn
/// on the spot, where κ may change standing still) a dotted line.
pub fn maneuver_profile_svg(world: &World, robot: &Robot, report: &ManeuverReport, title: &str) -> String {
    let tolerance = crate::maneuver::jump_tolerance(report.curvature_limit);
    let mut runs = Vec::new();
    let mut s0 = 0.0;
    for (i, seg) in report.segments.iter().enumerate() {
        match seg {
            SegmentReport::Arcs { pieces, .. } => {
                runs.push(ProfileRun::from_pieces(s0, pieces, tolerance));
                s0 += pieces.iter().map(|a| a.length).sum::<Real>();
            }
            SegmentReport::Curve { length, .. } => {
                let samples: Vec<(Real, Real, Real)> =
                    report.samples.iter().filter(|p| p.segment == i).map(|p| (p.s, p.kappa, p.dkappa)).collect();
                let jumps: Vec<_> = report.curvature_jumps.iter().filter(|j| j.segment == Some(i)).copied().collect();
                runs.push(ProfileRun::from_samples(&samples, &jumps));
                s0 += length;
            }
            SegmentReport::Rotation { .. } => {}
        }
    }
    let stops = report
        .stops
        .iter()
        .map(|stop| {
            let what = match stop.kind {
                StopKind::Cusp => "cusp",
                StopKind::Rotation => "turn on the spot",
            };
            (stop.s, what)
        })
        .collect();
    let input = ProfileInput {
        poses: report.samples.iter().map(|p| (p.s, p.x, p.y, p.theta)).collect(),
        runs,
        stops,
        kappa_limit: report.curvature_limit,
        sharpness_limit: report.sharpness_limit,
        feasible: report.feasible,
        max_sharpness: (report.max_sharpness, report.sharpness_proof),
        curvature_continuous: report.curvature_continuous,
    };
    draw_profile(world, robot, &input, title)
}
