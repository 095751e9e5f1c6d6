#!/usr/bin/env bash
# The main job on built-in defaults: set up, build the plinth executable only, and run it on
# the site-hazard default (examples/recommend_site_floor.json: 7 EN 1998-1 compatible records for
# a_g 0.25 g, ground type C, generated with no files, on the third of five floors). stdout carries
# the JSON answer and nothing else (`demo.sh > out.json`); the package check, the build log and
# the warnings go to stderr. Its answer (examples/README.md): no pad alone keeps the bronze bust
# from rocking under the safeguard criterion, so it gives the base plate (half-width 0.345 m) and
# its pad (mu_s about 0.50), or a restraint or an isolator.
set -euo pipefail
cd "$(dirname "$0")/.."
PLINTH_BUILD_TARGET=plinth scripts/setup.sh >&2
exec build/cli/plinth recommend examples/recommend_site_floor.json "$@"
