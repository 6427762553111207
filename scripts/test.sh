#!/usr/bin/env bash
# The test command of the README: set up, then every check and test, Rust first, Python last.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
[ -f "$HOME/.cargo/env" ] && . "$HOME/.cargo/env"

echo "== cargo fmt"; cargo fmt --all -- --check
echo "== cargo clippy"; cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo doc (warnings are errors)"; scripts/doc.sh -q
echo "== cargo test"; cargo test --workspace
echo "== benches (one pass each, test mode)"; cargo test --workspace --benches -q
echo "== pytest"; .venv/bin/python -m pytest -q python/tests
