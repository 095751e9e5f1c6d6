#!/usr/bin/env bash
# The main job on built-in defaults: set up, build the plinth executable only, and run it on
# the default example. stdout carries the JSON answer and nothing else (`demo.sh > out.json`);
# the package check, the build log and the warnings go to stderr. Its answer
# (docs/recommend.md): no pad alone keeps the marble figure from rocking under the safeguard
# criterion, so it gives the base plate (half-width 0.172 m) and its pad, or a restraint.
set -euo pipefail
cd "$(dirname "$0")/.."
PLINTH_BUILD_TARGET=plinth scripts/setup.sh >&2
exec build/cli/plinth recommend examples/recommend_default.json "$@"
