//! End-to-end tests of `rot plot rigid`: the picture parses (usvg) and rasterises (resvg), and
//! the frames, the screw axis and the helix are drawn where rotkit puts them under the
//! projection the help documents.

mod common;
use common::{rot, stderr};

use resvg::tiny_skia::{Pixmap, Point, Transform};
use resvg::usvg::{self, Node, Tree};
use rotkit::{Displacement3, Screw, Twist3, Vector3};
use std::sync::OnceLock;

fn plot(args: &[&str], stdin: &str) -> (String, Tree) {
    let mut a = vec!["plot", "rigid"];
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
    let size = tree.size().to_int_size();
    let mut pm = Pixmap::new(size.width(), size.height()).expect("a non-empty picture");
    resvg::render(&tree, Transform::default(), &mut pm.as_mut());
    let inked = pm
        .pixels()
        .iter()
        .filter(|p| p.alpha() > 0 && (p.red() < 200 || p.green() < 200 || p.blue() < 200))
        .count();
    assert!(
        inked > pm.pixels().len() / 100,
        "only {inked} pixels are drawn"
    );
    tree
}

fn points(tree: &Tree, id: &str) -> Vec<(f64, f64)> {
    let Some(Node::Path(p)) = tree.node_by_id(id) else {
        panic!("no path {id}")
    };
    let mut pts: Vec<Point> = p.data().points().to_vec();
    p.abs_transform().map_points(&mut pts);
    pts.iter().map(|p| (p.x as f64, p.y as f64)).collect()
}

fn centre(tree: &Tree, id: &str) -> (f64, f64) {
    let Some(Node::Path(p)) = tree.node_by_id(id) else {
        panic!("no path {id}")
    };
    let b = p.abs_bounding_box();
    (
        (b.left() + b.right()) as f64 / 2.0,
        (b.top() + b.bottom()) as f64 / 2.0,
    )
}

/// The tip of an arrow: the first vertex of its head, or the centre of the dot an arrow too
/// short to show (seen end-on) becomes.
fn tip(tree: &Tree, id: &str) -> (f64, f64) {
    let head = format!("{id}-head");
    let pts = points(tree, &head);
    if pts.len() > 4 {
        centre(tree, &head)
    } else {
        pts[0]
    }
}

/// The projection, read off the picture: the origin's dot and the tips of the reference axes
/// (length 1 for a translation shorter than 1 / 0.35).
fn projector(tree: &Tree) -> impl Fn(Vector3) -> (f64, f64) + use<> {
    let o = centre(tree, "origin");
    let e: Vec<(f64, f64)> = ["x", "y", "z"]
        .iter()
        .map(|n| tip(tree, &format!("ref-{n}")))
        .collect();
    move |p: Vector3| {
        let c = p.to_array();
        let mut r = o;
        for i in 0..3 {
            r.0 += c[i] * (e[i].0 - o.0);
            r.1 += c[i] * (e[i].1 - o.1);
        }
        r
    }
}

fn close(a: (f64, f64), b: (f64, f64), tol: f64, what: &str) {
    let d = (a.0 - b.0).hypot(a.1 - b.1);
    assert!(
        d <= tol,
        "{what}: drawn at {a:?}, expected {b:?} ({d} px off)"
    );
}

#[test]
fn frames_axis_and_helix_are_where_the_displacement_puts_them() {
    let d = Displacement3::exp(Twist3::from_array([0.3, -0.5, 1.4, 0.4, 0.8, 1.1]));
    let nums: Vec<String> = d.to_pose_wxyz().iter().map(|v| v.to_string()).collect();
    for view in ["1,0.6,0.8", "0.3,-1,0.4", "z", "-2,0.5,-1"] {
        let mut args = vec!["--from", "pose", "--view", view];
        args.extend(nums.iter().map(String::as_str));
        let (svg, tree) = plot(&args, "");
        let at = projector(&tree);
        let t = d.translation();
        close(
            centre(&tree, "moved-origin"),
            at(t),
            0.05,
            "the moved origin",
        );
        for (i, n) in ["x", "y", "z"].iter().enumerate() {
            let e = [Vector3::X, Vector3::Y, Vector3::Z][i];
            let (o, w) = (at(t), at(t + d.rotation() * e));
            if (w.0 - o.0).hypot(w.1 - o.1) > 2.0 {
                close(
                    tip(&tree, &format!("moved-{n}")),
                    w,
                    0.05,
                    &format!("{n}′ from {view}"),
                );
            }
        }
        // The helix: the origin along exp(s log D), from 0 to t.
        let h = points(&tree, "helix");
        assert_eq!(h.len(), 97);
        close(h[0], at(Vector3::ZERO), 0.02, "helix start");
        close(h[96], at(t), 0.02, "helix end");
        close(h[48], at(d.powf(0.5).translation()), 0.05, "helix halfway");
        close(
            h[24],
            at(d.powf(0.25).translation()),
            0.05,
            "helix a quarter",
        );
        // The screw axis: through p (nearest the origin) along u.
        let Screw::Rotation { axis, point, .. } = d.to_screw().unwrap() else {
            unreachable!()
        };
        close(centre(&tree, "axis-point"), at(point), 0.05, "axis point");
        let shaft = points(&tree, "screw-axis-shaft");
        let (a, b) = (at(point), at(point + axis.into_inner()));
        let dir = ((b.0 - a.0), (b.1 - a.1));
        let n = dir.0.hypot(dir.1);
        if n > 5.0 {
            for s in shaft {
                let off = ((s.0 - a.0) * dir.1 - (s.1 - a.1) * dir.0) / n;
                assert!(
                    off.abs() < 0.05,
                    "axis drawn {off} px off its line from {view}"
                );
            }
        }
        assert!(svg.contains("Screw: rotate"), "{svg}");
    }
}

#[test]
fn a_screw_given_in_degrees_reads_as_in_rot_rigid() {
    let (svg, tree) = plot(
        &[
            "--from",
            "screw",
            "--degrees",
            "0",
            "0",
            "1",
            "1",
            "0",
            "0",
            "120",
            "1.5",
        ],
        "",
    );
    assert!(
        svg.contains("rotate 120° about u = (0, 0, 1), slide 1.5"),
        "{svg}"
    );
    assert!(svg.contains("p = (1, 0, 0)"), "{svg}");
    let at = projector(&tree);
    close(
        centre(&tree, "axis-point"),
        at(Vector3::X),
        0.05,
        "axis point",
    );
    // One record on stdin works as well.
    let (svg2, _) = plot(&["--from", "screw", "--degrees"], "0 0 1 1 0 0 120 1.5\n");
    assert_eq!(svg, svg2);
}

#[test]
fn a_pure_translation_has_no_axis_and_a_straight_path() {
    let (svg, tree) = plot(&["1", "0", "0", "0", "1", "2", "0.5"], "");
    assert!(svg.contains("pure translation"), "{svg}");
    assert!(tree.node_by_id("screw-axis").is_none());
    let h = points(&tree, "helix");
    let (a, b) = (h[0], h[96]);
    for p in &h {
        let cross = (p.0 - a.0) * (b.1 - a.1) - (p.1 - a.1) * (b.0 - a.0);
        assert!(cross.abs() / (b.0 - a.0).hypot(b.1 - a.1) < 0.05, "{p:?}");
    }
    let (svg, _) = plot(&["1", "0", "0", "0", "0", "0", "0"], "");
    assert!(svg.contains("The identity"), "{svg}");
}

#[test]
fn a_far_axis_is_named_not_drawn() {
    // A tiny angle with a translation across the axis: the axis is 1e6 away.
    let (svg, tree) = plot(
        &[
            "--from", "screw", "0", "0", "1", "1e6", "0", "0", "1e-6", "0.5",
        ],
        "",
    );
    assert!(svg.contains("far away"), "{svg}");
    assert!(tree.node_by_id("screw-axis").is_none());
}

fn fails(args: &[&str], stdin: &str, message: &str) {
    let mut a = vec!["plot", "rigid"];
    a.extend_from_slice(args);
    let o = rot(&a, stdin);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "rot {a:?}: {err}");
    assert!(o.stdout.is_empty(), "rot {a:?} wrote a picture");
    assert!(
        err.contains(message),
        "rot {a:?}: {err:?} does not say {message:?}"
    );
}

#[test]
fn bad_input_is_named_by_line_and_field() {
    fails(
        &["--from", "matrix"],
        "# m\n1 0 0 0 0 1 0 0 0 0 1 0 0 0 0.5 1\n",
        "line 2, field 15 (m43)",
    );
    fails(
        &[],
        "1 0 0 0 1 2 3\n1 0 0 0 1 2 3\n",
        "line 2: a second displacement",
    );
    fails(&[], "", "no displacement");
    fails(
        &["1", "0", "0", "0", "1", "x", "3"],
        "",
        "command line, field 6 (ty)",
    );
    fails(
        &["1", "0", "0", "0", "1e300", "0", "0"],
        "",
        "too large to draw",
    );
}

#[test]
fn an_axis_beyond_the_float_range_is_said_so() {
    let (svg, tree) = plot(&["1", "1e-300", "0", "0", "0", "1e11", "0"], "");
    assert!(svg.contains("its screw axis is out of range"), "{svg}");
    assert!(svg.contains("too far away to draw"), "{svg}");
    assert!(tree.node_by_id("screw-axis").is_none());
}
