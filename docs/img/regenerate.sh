#!/bin/sh
# Regenerates the README's pictures: `sh docs/img/regenerate.sh` (from anywhere).
# The test `committed_pictures_are_current` (crates/rot/tests/plot_cli.rs) runs each
# `rot plot` line below and fails if a committed picture differs from what it makes.
set -eu
cd "$(dirname "$0")/../.."
rot() { cargo run --release --quiet -- "$@"; }

rot plot rotation --from axis-angle --degrees 1 0.5 2 100 -o docs/img/rotation.svg
rot plot euler --seq ZYZ --degrees --compare 30 45 60 -o docs/img/euler.svg
rot plot path --from euler:ZYX --degrees --keyframes docs/img/keyframes.txt -o docs/img/path.svg
rot plot samples --method random,super-fibonacci,hopf --level 1 -o docs/img/samples.svg
rot plot planar --from pose --degrees 2 -2 60 -o docs/img/planar.svg
rot plot rigid --from screw --degrees 0 0 1 1 0 0 120 1.5 -o docs/img/rigid.svg
