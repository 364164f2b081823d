#!/usr/bin/env bash
# The Rust port's checks: format, clippy, the no_std build, then `cargo test` (unit and
# contract tests, every shared vector in f64 and f32, the property tests, the doctests).
set -euo pipefail
cd "$(dirname "$0")"
if ! command -v cargo >/dev/null; then
  echo "ports/rust: cargo not found (install Rust 1.85 or newer)" >&2
  exit 127
fi
jobs="${CARGO_BUILD_JOBS:-1}" # the machine's cores are shared: one compiler job unless told
nostd=(--manifest-path nostd-check/Cargo.toml)
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"

echo "== rust: cargo fmt --check"
cargo fmt --all --check
cargo fmt --all --check "${nostd[@]}"
echo "== rust: cargo clippy -D warnings"
cargo clippy -j "$jobs" --locked --all-targets -- -D warnings
echo "== rust: cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc -j "$jobs" --locked --no-deps --quiet
echo "== rust: no_std build (core only: a #![no_std] staticlib with its own panic handler)"
cargo build -j "$jobs" --locked --no-default-features --lib
CARGO_TARGET_DIR=target/nostd-check cargo clippy -j "$jobs" --locked "${nostd[@]}" -- -D warnings
CARGO_TARGET_DIR=target/nostd-check cargo build -j "$jobs" --locked "${nostd[@]}"
echo "== rust: cargo test"
cargo test -j "$jobs" --locked
