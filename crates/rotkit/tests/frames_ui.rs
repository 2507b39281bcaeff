//! The compile-fail half of the frame rules: every case in tests/frames_ui must fail to
//! compile with the message in its .stderr file (the passing counterparts are in
//! tests/frames.rs). Regenerate the messages with
//! `TRYBUILD=overwrite cargo test -p rotkit --all-features --test frames_ui`.

#[test]
fn frame_mistakes_do_not_compile() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/frames_ui/*.rs");
}
