#!/usr/bin/env bash
# Opens the fixture pages, and the forces and K&C pages of `hardpoint forces --plot` and
# `hardpoint kc --plot`, in headless Chromium: fails on any console message or on missing
# content, and saves a screenshot of each page into OUT_DIR.
# Usage: browser_check.sh PAGES_TOOL RUN_DIR OUT_DIR HARDPOINT SOURCE_DIR
set -euo pipefail
tool=$1 run_dir=$2 out=$3 hardpoint=$4 src=$5
source "$(dirname "$0")/chromium.sh"
mkdir -p "$out"
"$tool" "$run_dir" "$out/run-report.html" "$out/simulation.html"
"$hardpoint" forces "$src/examples/gt3/gt3.yaml" --case "$src/examples/gt3/load-cases.yaml" --plot "$out/forces.html" --quiet
"$hardpoint" kc "$src/examples/fsae/model.yaml" --plot "$out/kc.html" --quiet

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

# A page whose plots and views are SVG drawings (the forces and K&C pages), in a frame whose
# script measures, as laid out (getBBox), each drawing's lines inside its plot frame, solid and
# dashed (a tension and a compression), and counts the page's table rows (frame_page).
# drawn PAGE PLOTS SOLID DASHED ROWS: PAGE.html must show PLOTS plots, each with at least SOLID
# solid and DASHED dashed lines drawn, and ROWS table rows.
drawn() {
  local page=$1 plots=$2 solid=$3 dashed=$4 rows=$5 profile status=0
  frame_page "$out/$page-drawn.html" "$page.html" 1400 900 <<'EOF'
  const doc = frame.document;
  // A plot or view: an SVG with its frame, its curves or members in the SVG nested in it.
  for (const svg of doc.querySelectorAll('svg')) {
    if (!svg.querySelector(':scope > rect.frame')) continue;
    const inner = svg.querySelector(':scope > svg');
    let solid = 0, dashed = 0;
    for (const e of inner ? inner.querySelectorAll('path, polyline') : []) {
      const b = e.getBBox();
      if (b.width + b.height < 2) continue;
      if (e.getAttribute('stroke-dasharray')) ++dashed; else ++solid;
    }
    lines.push('plot ' + solid + ' ' + dashed + ' ' + svg.querySelector(':scope > text').textContent);
  }
  lines.push('rows ' + doc.querySelectorAll('table tr').length);
  report();
EOF
  profile=$(mktemp -d)
  local flags=("${headless[@]}" --user-data-dir="$profile" --allow-file-access-from-files)
  "$browser" "${flags[@]}" --enable-logging=stderr --v=0 --virtual-time-budget=5000 --dump-dom \
    "file://$out/$page-drawn.html" >"$out/$page.dom" 2>"$out/$page.log" || status=$?
  "$browser" "${flags[@]}" --hide-scrollbars --screenshot="$out/$page.png" --window-size=1400,3000 \
    "file://$out/$page.html" >>"$out/$page.log" 2>&1 || status=$?
  rm -rf "$profile"
  if ((status)); then echo "$page: chromium failed ($status)"; cat "$out/$page.log"; return 1; fi
  if console_messages "$out/$page.log"; then echo "$page: console messages (above)"; return 1; fi
  local found short found_rows
  found=$(grep -c '^plot ' "$out/$page.dom" || true)
  if ((found != plots)); then
    echo "$page: $found plots in the page, expected $plots ($(grep -m1 -E '^(plot|pending)' "$out/$page.dom"))"
    return 1
  fi
  short=$(awk -v s="$solid" -v d="$dashed" '$1 == "plot" && ($2 < s || $3 < d)' "$out/$page.dom")
  if [[ -n $short ]]; then
    echo "$page: plots with fewer than $solid solid or $dashed dashed lines drawn (solid, dashed, title):"
    echo "$short"
    return 1
  fi
  found_rows=$(awk '$1 == "rows" {print $2}' "$out/$page.dom")
  if ((found_rows != rows)); then echo "$page: $found_rows table rows, expected $rows"; return 1; fi
  if [[ ! -s "$out/$page.png" ]]; then echo "$page: no screenshot"; return 1; fi
  echo "$page: $found plots, each with its lines drawn, $found_rows table rows, no console messages, screenshot $out/$page.png"
}

# The pages at once (each mostly waits for Chromium and the 3-D view's script).
# run report: 3 convergence, 1 shares chart, 6 curves, 6 Pareto pairs, 4 views
check run-report 20 4 & report=$!   # and the 4 designs of fixtures/run/archive.csv
# simulation page: toe, camber, scrub_radius, mechanical_trail, roll_centre_z, wheelbase_left; 4 views
check simulation 10 0 & simulation=$!
# forces page: the 3 cases of load-cases.yaml x 4 views (the front view of each axle, side,
# top), each with tension (solid) and compression (dashed) members drawn; per case and corner
# a members' and a pickups' table, 6 rows each and their headers: 3 x 4 x 14 rows.
drawn forces 12 1 1 168 & forces=$!
# K&C page: 8 events x toe, camber and pad force, a curve per corner (4); the summary's two
# tables, 17 corner and 2 axle gradients with their headers.
drawn kc 24 4 0 21 & kc=$!
status=0
for pid in "$report" "$simulation" "$forces" "$kc"; do wait "$pid" || status=1; done
exit "$status"
