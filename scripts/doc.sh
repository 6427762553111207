#!/usr/bin/env bash
# The API docs of every crate, warnings as errors, equations rendered by KaTeX:
# target/doc/wheelrail_core/index.html. Run by scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
RUSTDOCFLAGS="-D warnings --html-in-header $PWD/docs/katex-header.html" \
    cargo doc --no-deps --workspace "$@"
