#!/usr/bin/env bash
# The main job on built-in defaults: set up, build, and run plinth on the default example. Its
# answer (docs/recommend.md): no pad alone keeps the marble figure from rocking under the
# safeguard criterion, so it gives the base plate (half-width 0.172 m) and its pad, or a restraint.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec build/cli/plinth recommend examples/recommend_default.json "$@"
