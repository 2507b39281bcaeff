use resvg::tiny_skia::{Pixmap, Transform};
use resvg::usvg::{self, Tree};
#[test]
fn render() {
    let src = std::env::var("SVG").unwrap_or_default();
    if src.is_empty() {
        return;
    }
    let mut db = usvg::fontdb::Database::new();
    db.load_system_fonts();
    let opt = usvg::Options {
        fontdb: std::sync::Arc::new(db),
        ..usvg::Options::default()
    };
    let svg = std::fs::read_to_string(&src).unwrap();
    let tree = Tree::from_str(&svg, &opt).unwrap();
    let size = tree.size().to_int_size();
    let mut pm = Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(&tree, Transform::default(), &mut pm.as_mut());
    pm.save_png(src.replace(".svg", ".png")).unwrap();
}
