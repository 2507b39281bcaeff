//! End-to-end tests of `rot plot`: every picture parses (usvg) and rasterises (resvg), and its
//! geometry is where the maths says: the drawn tips of the axes, the keyframes, the samples and
//! the pole are compared with rotkit's answers under the projection the help documents.

mod common;
use common::{rot, rot_in, stderr};

use resvg::tiny_skia::{Pixmap, Point, Transform};
use resvg::usvg::{self, Node, Tree};
use rotkit::uses::sample::super_fibonacci;
use rotkit::{Displacement2, EulerAngles, Pole, UnitQuaternion, UnitVector3, Vector2, Vector3};
use std::path::PathBuf;
use std::sync::OnceLock;

/// Runs `rot plot ARGS` and returns the SVG, which must parse and rasterise.
fn plot(args: &[&str], stdin: &str) -> (String, Tree) {
    let mut a = vec!["plot"];
    a.extend_from_slice(args);
    let o = rot(&a, stdin);
    assert!(o.status.success(), "rot {a:?} failed: {}", stderr(&o));
    let svg = String::from_utf8(o.stdout).unwrap();
    let tree = parse(&svg);
    (svg, tree)
}

fn parse(svg: &str) -> Tree {
    static FONTS: OnceLock<std::sync::Arc<usvg::fontdb::Database>> = OnceLock::new();
    let fonts = FONTS.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_system_fonts();
        std::sync::Arc::new(db)
    });
    let opt = usvg::Options {
        fontdb: fonts.clone(),
        ..usvg::Options::default()
    };
    let tree = Tree::from_str(svg, &opt).expect("usvg parses the picture");
    raster(&tree);
    tree
}

/// Rasterises the picture; it must not be blank.
fn raster(tree: &Tree) -> Pixmap {
    let size = tree.size().to_int_size();
    let mut pm = Pixmap::new(size.width(), size.height()).expect("a non-empty picture");
    resvg::render(tree, Transform::default(), &mut pm.as_mut());
    let inked = pm
        .pixels()
        .iter()
        .filter(|p| p.alpha() > 0 && (p.red() < 200 || p.green() < 200 || p.blue() < 200))
        .count();
    assert!(
        inked > pm.pixels().len() / 100,
        "only {inked} pixels are drawn"
    );
    pm
}

fn node<'a>(tree: &'a Tree, id: &str) -> &'a Node {
    tree.node_by_id(id)
        .unwrap_or_else(|| panic!("no element with id {id}"))
}

/// The points of a path element, in page coordinates.
fn points(tree: &Tree, id: &str) -> Vec<(f64, f64)> {
    let Node::Path(p) = node(tree, id) else {
        panic!("{id} is not a path")
    };
    let mut pts: Vec<Point> = p.data().points().to_vec();
    p.abs_transform().map_points(&mut pts);
    pts.iter().map(|p| (p.x as f64, p.y as f64)).collect()
}

/// Centre and radius of a circle element, in page coordinates.
fn circle(tree: &Tree, id: &str) -> ((f64, f64), f64) {
    let Node::Path(p) = node(tree, id) else {
        panic!("{id} is not a path")
    };
    let b = p.abs_bounding_box();
    (
        (
            (b.left() + b.right()) as f64 / 2.0,
            (b.top() + b.bottom()) as f64 / 2.0,
        ),
        b.width() as f64 / 2.0,
    )
}

/// The tip of an arrow: the first vertex of its head.
fn tip(tree: &Tree, id: &str) -> (f64, f64) {
    points(tree, &format!("{id}-head"))[0]
}

/// The documented projection: from the origin toward the viewer `v`; up is z (y when looking
/// along z), right is up x v.
fn basis(v: [f64; 3]) -> (Vector3, Vector3) {
    let d = Vector3::from_array(v) * (1.0 / Vector3::from_array(v).norm());
    let up0 = if d.x.hypot(d.y) < 1e-9 {
        Vector3::Y
    } else {
        Vector3::Z
    };
    let r = up0.cross(d);
    let right = r * (1.0 / r.norm());
    (right, d.cross(right))
}

/// Where the sphere `prefix`sphere draws a point of space.
fn projector(tree: &Tree, prefix: &str, view: [f64; 3]) -> impl Fn(Vector3) -> (f64, f64) + use<> {
    let ((cx, cy), r) = circle(tree, &format!("{prefix}sphere"));
    let (right, up) = basis(view);
    move |p: Vector3| (cx + r * p.dot(right), cy - r * p.dot(up))
}

fn close(a: (f64, f64), b: (f64, f64), tol: f64, what: &str) {
    let d = (a.0 - b.0).hypot(a.1 - b.1);
    assert!(
        d <= tol,
        "{what}: drawn at {a:?}, expected {b:?} ({d} px off)"
    );
}

const DEFAULT_VIEW: [f64; 3] = [1.0, 0.6, 0.8];
const E: [Vector3; 3] = [Vector3::X, Vector3::Y, Vector3::Z];
const NAMES: [&str; 3] = ["x", "y", "z"];

fn quat(w: f64, x: f64, y: f64, z: f64) -> UnitQuaternion {
    UnitQuaternion::from_wxyz([w, x, y, z]).unwrap()
}

fn about(axis: usize, deg: f64) -> UnitQuaternion {
    let e = [
        UnitVector3::x_axis(),
        UnitVector3::y_axis(),
        UnitVector3::z_axis(),
    ][axis];
    UnitQuaternion::from_axis_angle(e, deg.to_radians())
}

fn fmt_view(v: [f64; 3]) -> String {
    format!("{},{},{}", v[0], v[1], v[2])
}

// ---- rotation ----------------------------------------------------------------------------

#[test]
fn rotation_draws_each_axis_where_the_rotation_sends_it() {
    let q = quat(0.643, 0.334, 0.167, 0.669);
    for view in [
        DEFAULT_VIEW,
        [0.3, -1.0, 0.4],
        [0.0, 0.0, 1.0],
        [-2.0, 0.5, -1.0],
    ] {
        let v = fmt_view(view);
        let (_, tree) = plot(
            &[
                "rotation", "--from", "quat", "--view", &v, "0.643", "0.334", "0.167", "0.669",
            ],
            "",
        );
        let at = projector(&tree, "", view);
        for i in 0..3 {
            let moved = q * E[i];
            let (o, t) = (at(Vector3::ZERO), at(moved));
            if (t.0 - o.0).hypot(t.1 - o.1) > 2.0 {
                close(
                    tip(&tree, &format!("rot-{}", NAMES[i])),
                    t,
                    0.05,
                    &format!("R {} seen from {v}", NAMES[i]),
                );
            }
            let r = at(E[i]);
            if (r.0 - o.0).hypot(r.1 - o.1) > 2.0 {
                close(
                    tip(&tree, &format!("ref-{}", NAMES[i])),
                    r,
                    0.05,
                    &format!("reference {} seen from {v}", NAMES[i]),
                );
            }
        }
    }
}

#[test]
fn rotation_marks_the_axis_and_the_angle() {
    // 100 degrees about (1, 0.5, 2).
    let (svg, tree) = plot(
        &[
            "rotation",
            "--from",
            "axis-angle",
            "--degrees",
            "1",
            "0.5",
            "2",
            "100",
        ],
        "",
    );
    let n = Vector3::new(1.0, 0.5, 2.0) * (1.0 / 5.25f64.sqrt());
    let at = projector(&tree, "", DEFAULT_VIEW);
    // The axis runs through the centre, along n, pointing to +n.
    let shaft = points(&tree, "axis-shaft");
    let head = tip(&tree, "axis");
    let c = at(Vector3::ZERO);
    let pn = at(n);
    let (dx, dy) = (pn.0 - c.0, pn.1 - c.1);
    for p in [shaft[0], head] {
        let (ex, ey) = (p.0 - c.0, p.1 - c.1);
        assert!(
            (ex * dy - ey * dx).abs() < 0.05 * dx.hypot(dy) * ex.hypot(ey).max(1.0),
            "the axis is not drawn along n"
        );
    }
    assert!(
        (head.0 - c.0) * dx + (head.1 - c.1) * dy > 0.0,
        "the axis arrow points to -n"
    );
    close(
        (
            shaft[0].0 + head.0 - 2.0 * c.0,
            shaft[0].1 + head.1 - 2.0 * c.1,
        ),
        (0.0, 0.0),
        0.1,
        "the axis is not centred",
    );
    assert!(svg.contains("θ = 100°"), "the angle is not labelled");
    // The rotated x tip turns on a cone about n: its trace ends at R x.
    let q =
        UnitQuaternion::from_axis_angle(UnitVector3::from_vector(n).unwrap(), 100f64.to_radians());
    let trace = points(&tree, "turn-x");
    close(trace[0], at(Vector3::X), 0.05, "the x trace starts at x");
    close(
        *trace.last().unwrap(),
        at(q * Vector3::X),
        0.05,
        "the x trace ends at R x",
    );
}

#[test]
fn rotation_pixels_at_the_tips_have_the_axis_colours() {
    let (_, tree) = plot(
        &[
            "rotation",
            "--from",
            "axis-angle",
            "--degrees",
            "1",
            "0.5",
            "2",
            "100",
        ],
        "",
    );
    let pm = raster(&tree);
    let at = projector(&tree, "", DEFAULT_VIEW);
    let o = at(Vector3::ZERO);
    for (i, name) in NAMES.iter().enumerate() {
        let t = tip(&tree, &format!("rot-{name}"));
        let len = (t.0 - o.0).hypot(t.1 - o.1);
        // 5 px back from the tip, inside the arrowhead.
        let (x, y) = (t.0 - 5.0 * (t.0 - o.0) / len, t.1 - 5.0 * (t.1 - o.1) / len);
        let p = pm.pixel(x.round() as u32, y.round() as u32).unwrap();
        let rgb = [p.red(), p.green(), p.blue()];
        let want = i; // 0 red, 1 green, 2 blue
        let strongest = (0..3).max_by_key(|&k| rgb[k]).unwrap();
        assert_eq!(strongest, want, "{name} tip pixel is {rgb:?}");
        assert!(
            rgb[want] > 120 && (0..3).all(|k| k == want || rgb[k] < 140),
            "{name} tip pixel is {rgb:?}"
        );
    }
}

#[test]
fn identity_is_drawn_without_an_axis() {
    let (svg, tree) = plot(&["rotation", "1", "0", "0", "0"], "");
    assert!(tree.node_by_id("axis").is_none());
    assert!(svg.contains("no axis"));
    // The rotated frame is the reference frame.
    let at = projector(&tree, "", DEFAULT_VIEW);
    close(tip(&tree, "rot-y"), at(Vector3::Y), 0.05, "identity y");
}

#[test]
fn rotation_reads_one_record_from_stdin() {
    let (_, tree) = plot(
        &["rotation", "--from", "rotvec"],
        "# a quarter turn about z\n0 0 1.5707963267948966\n",
    );
    let at = projector(&tree, "", DEFAULT_VIEW);
    close(tip(&tree, "rot-x"), at(Vector3::Y), 0.05, "x goes to y");
}

// ---- euler -------------------------------------------------------------------------------

#[test]
fn euler_steps_are_about_moving_axes_when_intrinsic_and_fixed_axes_when_extrinsic() {
    let v = fmt_view(DEFAULT_VIEW);
    for seq in ["ZYZ", "zyz", "XYZ", "zyx"] {
        let (svg, tree) = plot(
            &[
                "euler",
                "--seq",
                seq,
                "--degrees",
                "--view",
                &v,
                "30",
                "45",
                "60",
            ],
            "",
        );
        let c: rotkit::EulerConvention = seq.parse().unwrap();
        let ax = c.sequence.axes().map(|a| a.index());
        let intrinsic = seq.chars().all(|ch| ch.is_ascii_uppercase());
        let ang = [30.0, 45.0, 60.0];
        let mut f = UnitQuaternion::identity();
        for k in 0..3 {
            let at = projector(&tree, &format!("r0s{}-", k + 1), DEFAULT_VIEW);
            // The axis of step k: the moving frame's, or the fixed frame's.
            let axis = if intrinsic { f * E[ax[k]] } else { E[ax[k]] };
            let band = points(&tree, &format!("r0s{}-axis", k + 1));
            close(
                band[0],
                at(axis * -1.25),
                0.05,
                &format!("{seq} step {} axis start", k + 1),
            );
            close(
                band[1],
                at(axis * 1.25),
                0.05,
                &format!("{seq} step {} axis end", k + 1),
            );
            f = if intrinsic {
                f * about(ax[k], ang[k])
            } else {
                about(ax[k], ang[k]) * f
            };
            for i in 0..3 {
                close(
                    tip(&tree, &format!("r0s{}-after-{}", k + 1, NAMES[i])),
                    at(f * E[i]),
                    0.05,
                    &format!("{seq} frame after step {}", k + 1),
                );
            }
        }
        // The last panel is the rotation the angles describe, as rotkit computes it.
        let q = EulerAngles::new(ang.map(f64::to_radians), c).to_quaternion();
        let at = projector(&tree, "r0s4-", DEFAULT_VIEW);
        for i in 0..3 {
            close(
                tip(&tree, &format!("r0s4-after-{}", NAMES[i])),
                at(q * E[i]),
                0.05,
                &format!("{seq} result"),
            );
        }
        let word = if intrinsic { "(moving)" } else { "(fixed)" };
        assert!(svg.contains(word), "{seq}: the caption does not say {word}");
    }
}

#[test]
fn euler_compare_row_reaches_the_same_rotation_in_reverse_order() {
    let (svg, tree) = plot(
        &[
            "euler",
            "--seq",
            "ZYX",
            "--degrees",
            "--compare",
            "10",
            "-50",
            "70",
        ],
        "",
    );
    assert!(svg.contains("extrinsic xyz (70°, -50°, 10°)"), "{svg}");
    let ((ca, _), (cb, _)) = (circle(&tree, "r0s4-sphere"), circle(&tree, "r1s4-sphere"));
    for n in NAMES {
        let (ta, tb) = (
            tip(&tree, &format!("r0s4-after-{n}")),
            tip(&tree, &format!("r1s4-after-{n}")),
        );
        close(
            (ta.0 - ca.0, ta.1 - ca.1),
            (tb.0 - cb.0, tb.1 - cb.1),
            0.05,
            "the two rows end apart",
        );
    }
    // And the middle step differs: about y' (moving) above, about the fixed y below.
    let s2a = points(&tree, "r0s2-axis");
    let s2b = points(&tree, "r1s2-axis");
    let ((c2a, _), (c2b, _)) = (circle(&tree, "r0s2-sphere"), circle(&tree, "r1s2-sphere"));
    let d =
        ((s2a[1].0 - c2a.0) - (s2b[1].0 - c2b.0)).hypot((s2a[1].1 - c2a.1) - (s2b[1].1 - c2b.1));
    assert!(d > 5.0, "intrinsic and extrinsic second steps look alike");
}

#[test]
fn euler_decomposes_any_rotation() {
    let (_, tree) = plot(
        &[
            "euler", "--seq", "zxz", "--from", "quat", "0.9", "0.1", "-0.3", "0.2",
        ],
        "",
    );
    let q = quat(0.9, 0.1, -0.3, 0.2);
    let at = projector(&tree, "r0s4-", DEFAULT_VIEW);
    for i in 0..3 {
        close(
            tip(&tree, &format!("r0s4-after-{}", NAMES[i])),
            at(q * E[i]),
            0.05,
            "decomposed result",
        );
    }
    // --seq may come from --from.
    let (_, tree) = plot(&["euler", "--from", "euler:YXY", "0.1", "0.2", "0.3"], "");
    assert!(tree.node_by_id("r0s3-axis").is_some());
}

// ---- path --------------------------------------------------------------------------------

fn temp(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rot-plot-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, contents).unwrap();
    p
}

#[test]
fn path_traces_pass_through_the_keyframes() {
    let keys = "0 1 0 0 0\n1 0.9238795325112867 0 0 0.3826834323650898\n2.5 0.5 0.5 -0.5 0.5\n4 0.7 0.1 0.7 0.1\n";
    let file = temp("keys.txt", keys);
    let view = [0.4, -0.8, 0.6];
    let v = fmt_view(view);
    for method in ["spline", "slerp"] {
        let (_, tree) = plot(
            &[
                "path",
                "--from",
                "quat",
                "--method",
                method,
                "--view",
                &v,
                "--keyframes",
                file.to_str().unwrap(),
            ],
            "",
        );
        let at = projector(&tree, "", view);
        let qs: Vec<UnitQuaternion> = keys
            .lines()
            .map(|l| {
                let x: Vec<f64> = l.split(' ').map(|t| t.parse().unwrap()).collect();
                quat(x[1], x[2], x[3], x[4])
            })
            .collect();
        let ((cx, cy), r) = circle(&tree, "sphere");
        for (i, n) in NAMES.iter().enumerate() {
            for (k, q) in qs.iter().enumerate() {
                let (c, _) = circle(&tree, &format!("key-{k}-{n}"));
                close(
                    c,
                    at(*q * E[i]),
                    0.05,
                    &format!("{method}: keyframe {k}, {n}"),
                );
            }
            // The trace starts and ends at the first and last keyframes and stays on the sphere.
            let mut runs = Vec::new();
            while let Some(Node::Path(_)) = tree.node_by_id(&format!("trace-{n}-{}", runs.len())) {
                runs.push(points(&tree, &format!("trace-{n}-{}", runs.len())));
            }
            assert!(!runs.is_empty(), "no trace of {n}");
            close(runs[0][0], at(qs[0] * E[i]), 0.05, "trace start");
            close(
                *runs.last().unwrap().last().unwrap(),
                at(qs[3] * E[i]),
                0.05,
                "trace end",
            );
            for p in runs.iter().flatten() {
                assert!(
                    (p.0 - cx).hypot(p.1 - cy) <= r + 0.05,
                    "{method}: a trace leaves the sphere"
                );
            }
        }
    }
}

#[test]
fn slerp_about_z_seen_from_above_is_an_arc_of_the_rim() {
    let (_, tree) = plot(
        &[
            "path",
            "--method",
            "slerp",
            "--from",
            "axis-angle",
            "--degrees",
            "--view",
            "z",
            "--axes",
            "x",
        ],
        "0 0 0 0 0\n1 0 0 1 90\n",
    );
    let ((cx, cy), r) = circle(&tree, "sphere");
    let run = points(&tree, "trace-x-0");
    assert!(run.len() > 100);
    for p in &run {
        assert!(
            ((p.0 - cx).hypot(p.1 - cy) - r).abs() < 0.05,
            "{p:?} is not on the rim"
        );
    }
    // From x (right) to y (up on the page).
    close(run[0], (cx + r, cy), 0.05, "start");
    close(*run.last().unwrap(), (cx, cy - r), 0.05, "end");
    assert!(
        tree.node_by_id("trace-y-0").is_none(),
        "--axes x draws only x"
    );
}

#[test]
fn slerp_segments_are_great_circles_and_the_spline_bends_them() {
    // A quarter turn about z, then a quarter turn about the new x: with slerp, x runs along
    // the equator for the first second (the rim, seen from above); the C2 spline bends it.
    let keys = "0 1 0 0 0\n1 0.7071067811865476 0 0 0.7071067811865476\n2 0.5 0.5 0.5 0.5\n";
    let mut off = Vec::new();
    for method in ["slerp", "spline"] {
        let (_, tree) = plot(
            &[
                "path", "--method", method, "--view", "z", "--axes", "x", "--steps", "201",
            ],
            keys,
        );
        let ((cx, cy), r) = circle(&tree, "sphere");
        let run = points(&tree, "trace-x-0");
        let worst = run[..100]
            .iter()
            .map(|p| ((p.0 - cx).hypot(p.1 - cy) - r).abs())
            .fold(0.0, f64::max);
        off.push(worst);
    }
    assert!(
        off[0] < 0.05,
        "slerp leaves the great circle by {} px",
        off[0]
    );
    assert!(off[1] > 0.2, "the spline does not bend ({} px)", off[1]);
}

#[test]
fn path_draws_a_sequence_as_given() {
    // What `rot integrate` prints: time and quaternion.
    let o = rot(
        &["integrate", "--to", "quat"],
        "0 0 0 1\n0.5 0 0 1\n1 0 1 1\n1.5 0 1 1\n",
    );
    assert!(o.status.success());
    let seq = String::from_utf8(o.stdout).unwrap();
    let (_, tree) = plot(&["path", "--method", "none", "--from", "quat"], &seq);
    let at = projector(&tree, "", DEFAULT_VIEW);
    for (k, l) in seq.lines().enumerate() {
        let x: Vec<f64> = l.split([' ', ',']).map(|t| t.parse().unwrap()).collect();
        let (c, _) = circle(&tree, &format!("key-{k}-z"));
        close(
            c,
            at(quat(x[1], x[2], x[3], x[4]) * Vector3::Z),
            0.05,
            "sequence record",
        );
    }
    assert!(tree.node_by_id("key-4-z").is_none());
    // Untimed records, as `rot sample` prints them.
    let (_, tree) = plot(
        &["path", "--method", "none", "--untimed"],
        "1 0 0 0\n0 1 0 0\n",
    );
    assert!(tree.node_by_id("key-1-x").is_some());
}

// ---- samples -----------------------------------------------------------------------------

#[test]
fn samples_are_drawn_where_the_set_puts_them() {
    let view = [0.2, 0.3, 1.0];
    let v = fmt_view(view);
    let (_, tree) = plot(
        &[
            "samples",
            "--method",
            "super-fibonacci",
            "--count",
            "50",
            "--show",
            "x",
            "--view",
            &v,
        ],
        "",
    );
    let at = projector(&tree, "p0-", view);
    let set = super_fibonacci::<f64>(50);
    for (i, q) in set.iter().enumerate() {
        let (c, _) = circle(&tree, &format!("p0-pt{i}"));
        close(c, at(*q * Vector3::X), 0.05, &format!("sample {i}"));
    }
    assert!(tree.node_by_id("p0-pt50").is_none());

    // The rotation-vector ball: axis times angle / pi.
    let (_, tree) = plot(&["samples", "--count", "20", "--show", "rotvec"], "");
    let at = projector(&tree, "p0-", DEFAULT_VIEW);
    for (i, q) in super_fibonacci::<f64>(20).iter().enumerate() {
        let aa = rotkit::AxisAngle::from_quaternion(*q);
        let p =
            aa.axis().map_or(Vector3::ZERO, Vector3::from) * (aa.angle() / std::f64::consts::PI);
        close(
            circle(&tree, &format!("p0-pt{i}")).0,
            at(p),
            0.05,
            "rotation vector",
        );
    }
}

#[test]
fn random_samples_are_those_of_rot_sample() {
    let o = rot(
        &[
            "sample", "--method", "random", "--count", "25", "--seed", "7", "--to", "quat",
        ],
        "",
    );
    assert!(o.status.success());
    let (_, tree) = plot(
        &[
            "samples", "--method", "random", "--count", "25", "--seed", "7",
        ],
        "",
    );
    let at = projector(&tree, "p0-", DEFAULT_VIEW);
    for (i, l) in String::from_utf8(o.stdout).unwrap().lines().enumerate() {
        let x: Vec<f64> = l.split([' ', ',']).map(|t| t.parse().unwrap()).collect();
        close(
            circle(&tree, &format!("p0-pt{i}")).0,
            at(quat(x[0], x[1], x[2], x[3]) * Vector3::Z),
            0.05,
            "random sample",
        );
    }
}

#[test]
fn sample_sets_side_by_side() {
    let (svg, tree) = plot(
        &[
            "samples",
            "--method",
            "random,super-fibonacci,hopf",
            "--level",
            "0",
        ],
        "",
    );
    // Random and spiral take the grid's size.
    for p in 0..3 {
        assert!(
            tree.node_by_id(&format!("p{p}-pt71")).is_some(),
            "panel {p}"
        );
        assert!(
            tree.node_by_id(&format!("p{p}-pt72")).is_none(),
            "panel {p}"
        );
        assert!(tree.node_by_id(&format!("p{p}-haar")).is_some());
    }
    assert!(svg.contains("Hopf grid, level 0") && svg.contains("super-Fibonacci"));
    // Rotations read from stdin.
    let (_, tree) = plot(&["samples", "--from", "quat"], "1 0 0 0\n0 0 1 0\n");
    let at = projector(&tree, "p0-", DEFAULT_VIEW);
    close(
        circle(&tree, "p0-pt1").0,
        at(-Vector3::Z),
        0.05,
        "half turn about y",
    );
}

// ---- planar ------------------------------------------------------------------------------

/// The page map of a planar picture, recovered from the drawn `before` shape (a similarity
/// with y flipped), checked on every vertex.
fn planar_map(tree: &Tree, shape: &[(f64, f64)]) -> impl Fn(Vector2) -> (f64, f64) + use<> {
    let b = points(tree, "before");
    let s = (b[1].0 - b[0].0) / (shape[1].0 - shape[0].0);
    let (ox, oy) = (b[0].0 - s * shape[0].0, b[0].1 + s * shape[0].1);
    let map = move |p: Vector2| (ox + s * p.x, oy - s * p.y);
    for (i, &(x, y)) in shape.iter().enumerate() {
        close(b[i], map(Vector2::new(x, y)), 0.05, "before vertex");
    }
    map
}

#[test]
fn planar_shape_moves_about_the_pole() {
    let shape = [(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (0.5, 1.5)];
    let text: String = shape.iter().map(|(x, y)| format!("{x} {y}\n")).collect();
    let file = temp("shape.txt", &text);
    for (args, pole) in [
        (
            vec!["--from", "pose", "--degrees", "1", "-1", "90"],
            (1.0, 0.0),
        ),
        (
            vec!["--from", "pole", "--degrees", "3", "-0.5", "-75"],
            (3.0, -0.5),
        ),
        (
            vec!["--from", "twist", "0.5", "1", "2.5"],
            (f64::NAN, f64::NAN),
        ),
    ] {
        let mut a = vec!["planar", "--shape", file.to_str().unwrap()];
        a.extend(args.iter().copied());
        let (_, tree) = plot(&a, "");
        let map = planar_map(&tree, &shape);
        // What rotkit says the displacement and its pole are.
        let x: Vec<f64> = args[args.len() - 3..]
            .iter()
            .map(|t| t.parse().unwrap())
            .collect();
        let d = match args[1] {
            "pose" => Displacement2::from_pose(x[0], x[1], x[2].to_radians()).unwrap(),
            "pole" => {
                Displacement2::from_rotation_about(Vector2::new(x[0], x[1]), x[2].to_radians())
                    .unwrap()
            }
            _ => Displacement2::exp(rotkit::Twist2::new(x[0], x[1], x[2])),
        };
        let after = points(&tree, "after");
        for (i, &(px, py)) in shape.iter().enumerate() {
            close(
                after[i],
                map(d.transform_point(Vector2::new(px, py))),
                0.05,
                "after vertex",
            );
        }
        let Pole::Rotation { center, .. } = d.to_pole().unwrap() else {
            panic!()
        };
        if !pole.0.is_nan() {
            assert!((center.x - pole.0).abs() < 1e-12 && (center.y - pole.1).abs() < 1e-12);
        }
        close(circle(&tree, "pole").0, map(center), 0.05, "pole marker");
    }
}

#[test]
fn planar_translation_and_far_poles_are_said_so() {
    let (svg, tree) = plot(&["planar", "--from", "translation", "2", "-1"], "");
    assert!(tree.node_by_id("pole").is_none());
    assert!(svg.contains("no pole"));
    let (svg, tree) = plot(&["planar", "2", "-1", "1e-9"], "");
    assert!(tree.node_by_id("pole").is_none());
    assert!(tree.node_by_id("pole-direction").is_some());
    assert!(svg.contains("off the picture"));
    // The default house, and one record on stdin.
    let (_, tree) = plot(&["planar", "--from", "matrix"], "0 -1 1 1 0 -1 0 0 1\n");
    let house = [(0.0, 0.0), (1.2, 0.0)];
    let map = planar_map(&tree, &house);
    close(
        circle(&tree, "pole").0,
        map(Vector2::new(1.0, 0.0)),
        0.05,
        "matrix pole",
    );
}

// ---- input rules -------------------------------------------------------------------------

fn fails(args: &[&str], stdin: &str, message: &str) {
    let mut a = vec!["plot"];
    a.extend_from_slice(args);
    let o = rot(&a, stdin);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "rot {a:?}: {err}");
    assert!(o.stdout.is_empty(), "rot {a:?} wrote a picture");
    assert!(
        err.contains(message),
        "rot {a:?}: {err:?} does not say {message:?}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_input_is_named_by_line_and_field() {
    fails(
        &["rotation", "--from", "quat", "1", "0", "x", "0"],
        "",
        "command line, field 3 (y): 'x' is not a number",
    );
    fails(
        &["rotation", "--from", "quat", "0", "0", "0", "0"],
        "",
        "command line",
    );
    fails(
        &["rotation", "--from", "axis-angle", "1", "0", "0"],
        "",
        "needs 4 numbers",
    );
    fails(
        &[
            "rotation", "--from", "matrix", "1", "0", "0", "0", "1", "0", "0", "0", "-1",
        ],
        "",
        "reflection",
    );
    fails(
        &["rotation"],
        "1 0 0 0\n\n1 0 0 0\n",
        "line 3: a second rotation",
    );
    fails(&["rotation"], "", "no rotation");
    fails(
        &["rotation", "--from", "rotvec"],
        "0 0 inf\n",
        "line 1, field 3 (z): 'inf' is not finite",
    );
    // Every bad keyframe is reported, with fields counted after the time.
    let o = rot(
        &["plot", "path", "--from", "quat"],
        "0 1 0 0 0\n1 1 0 zz 0\nt 1 0 0 0\n",
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        err.contains("line 2, field 4 (y): 'zz' is not a number"),
        "{err}"
    );
    assert!(err.contains("line 3, field 1 (time)"), "{err}");
    fails(
        &["path", "--from", "quat"],
        "1 1 0 0 0\n0 0 1 0 0\n",
        "line 2, field 1 (time): time 0 comes before the time 1 of line 1",
    );
    fails(
        &["path", "--untimed"],
        "1 0 0 0\n",
        "--untimed needs --method none",
    );
    fails(&["path"], "", "no records");
    fails(
        &["euler", "--from", "quat", "1", "0", "0", "0"],
        "",
        "--seq",
    );
    fails(&["euler", "--seq", "ZYZ", "1", "2"], "", "needs 3 numbers");
    fails(&["samples", "--method", "hopf"], "", "--level");
    fails(&["samples", "--method", "random"], "", "--count");
    fails(&["samples", "--count", "0"], "", "1 to");
    fails(&["samples", "--from", "quat"], "1 0 0 0\n1 2\n", "line 2");
    fails(&["planar", "1", "2"], "", "needs 3 numbers");
    fails(
        &[
            "planar", "--from", "matrix", "1", "0", "0", "0", "1", "0", "0", "0", "2",
        ],
        "",
        "command line",
    );
    fails(
        &["rotation", "--view", "0,0,0", "1", "0", "0", "0"],
        "",
        "view",
    );
    fails(
        &["rotation", "--view", "1,2", "1", "0", "0", "0"],
        "",
        "view",
    );
}

#[test]
fn output_goes_to_the_named_file_and_not_on_error() {
    let dir = std::env::temp_dir().join(format!("rot-plot-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.svg");
    let o = rot(
        &[
            "plot",
            "rotation",
            "-o",
            good.to_str().unwrap(),
            "1",
            "0",
            "0",
            "0",
        ],
        "",
    );
    assert!(o.status.success() && o.stdout.is_empty());
    parse(&std::fs::read_to_string(&good).unwrap());
    let bad = dir.join("bad.svg");
    let o = rot(
        &[
            "plot",
            "rotation",
            "-o",
            bad.to_str().unwrap(),
            "1",
            "0",
            "0",
        ],
        "",
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(!bad.exists(), "a picture was written for bad input");
}

// ---- the committed pictures ----------------------------------------------------------------

/// docs/img holds one picture per kind, made by docs/img/regenerate.sh: each must parse,
/// rasterise, and be what the script's command makes today.
#[test]
fn committed_pictures_are_current() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let script = std::fs::read_to_string(root.join("docs/img/regenerate.sh"))
        .expect("docs/img/regenerate.sh");
    let mut kinds = Vec::new();
    for line in script.lines() {
        let Some(rest) = line.trim().strip_prefix("rot plot ") else {
            continue;
        };
        let mut args: Vec<String> = rest.split_whitespace().map(String::from).collect();
        let o = args.iter().position(|a| a == "-o").expect("a -o FILE");
        let file = args.remove(o + 1);
        args.remove(o);
        // `< FILE` redirects stdin.
        let mut stdin = String::new();
        if let Some(i) = args.iter().position(|a| a == "<") {
            stdin = std::fs::read_to_string(root.join(&args[i + 1])).unwrap();
            args.truncate(i);
        }
        let mut a = vec!["plot".to_string()];
        a.extend(args);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let out = rot_in(&root, &a, &stdin);
        assert!(out.status.success(), "{a:?}: {}", stderr(&out));
        let committed = std::fs::read_to_string(root.join(&file))
            .unwrap_or_else(|_| panic!("{file} is missing"));
        parse(&committed);
        assert!(
            committed == String::from_utf8(out.stdout).unwrap(),
            "{file} is stale: run docs/img/regenerate.sh"
        );
        kinds.push(a[1].to_string());
    }
    for k in ["rotation", "euler", "path", "samples", "planar"] {
        assert!(kinds.iter().any(|x| x == k), "no committed picture of {k}");
    }
}
