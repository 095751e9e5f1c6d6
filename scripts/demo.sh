#!/usr/bin/env bash
# The main job on built-in defaults: set up, build, and run plinth on the default example.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec build/cli/plinth recommend examples/recommend_default.json "$@"
