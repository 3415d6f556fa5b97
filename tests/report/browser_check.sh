#!/usr/bin/env bash
# Opens the fixture pages in headless Chromium: fails on any console message or on missing
# content, and saves a screenshot of each page into OUT_DIR.
# Usage: browser_check.sh PAGES_TOOL RUN_DIR OUT_DIR
set -euo pipefail
tool=$1 run_dir=$2 out=$3
source "$(dirname "$0")/chromium.sh"
mkdir -p "$out"
"$tool" "$run_dir" "$out/run-report.html" "$out/simulation.html"

# page, then the number of plot frames it must show (counted by hand from the fixtures), then
# the number of archive designs it must draw
check() {
  local page=$1 frames=$2 profile status=0
  profile=$(mktemp -d)
  local flags=("${headless[@]}" --user-data-dir="$profile")
  "$browser" "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "file://$out/$page.html" \
    >"$out/$page.dom" 2>"$out/$page.log" || status=$?
  "$browser" "${flags[@]}" --hide-scrollbars --screenshot="$out/$page.png" --window-size=1400,3000 \
    "file://$out/$page.html" >>"$out/$page.log" 2>&1 || status=$?
  rm -rf "$profile"
  if ((status)); then echo "$page: chromium failed ($status)"; cat "$out/$page.log"; return 1; fi
  if console_messages "$out/$page.log"; then echo "$page: console messages (above)"; return 1; fi
  local found
  found=$(grep -o 'class="frame"' "$out/$page.dom" | wc -l)
  if ((found != frames)); then echo "$page: $found plot frames in the DOM, expected $frames"; return 1; fi
  if [[ ! -s "$out/$page.png" ]]; then echo "$page: no screenshot"; return 1; fi
  # The archive in parallel coordinates: a line and a point table per design of archive.csv.
  local lines tables
  lines=$(grep -o '<polyline data-design=' "$out/$page.dom" | wc -l || true)
  tables=$(grep -o '<details data-design=' "$out/$page.dom" | wc -l || true)
  if ((lines != $3 || tables != $3)); then
    echo "$page: $lines archive lines and $tables point tables in the DOM, expected $3"; return 1
  fi
  echo "$page: $found plots, no console messages, screenshot $out/$page.png"
}

# The two pages at once (each mostly waits for Chromium and the 3-D view's script).
# run report: 3 convergence, 1 shares chart, 6 curves, 6 Pareto pairs, 4 views
check run-report 20 4 & report=$!   # and the 4 designs of fixtures/run/archive.csv
# simulation page: toe, camber, scrub_radius, mechanical_trail, roll_centre_z, wheelbase_left; 4 views
check simulation 10 0 & simulation=$!
status=0
wait "$report" || status=1
wait "$simulation" || status=1
exit "$status"
