#!/usr/bin/env bash
# The main job on built-in defaults: set up, build the plinth executable only, and run it on
# the default example. stdout carries the JSON answer and nothing else (`demo.sh > out.json`);
# the package check and the build log go to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
PLINTH_BUILD_TARGET=plinth scripts/setup.sh >&2
exec build/cli/plinth recommend examples/recommend_default.json "$@"
