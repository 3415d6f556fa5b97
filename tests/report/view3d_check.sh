#!/usr/bin/env bash
# The 3-D view of a `simulate --plot` page in headless Chromium: no console messages, the
# canvas is not blank, two steps of the slider give different screenshots, a step outside the
# sweep is ignored, a point's name shows on hover, and the points the view draws at a step are
# the CSV's positions of that step (`simulate --positions --csv`).
# Usage: view3d_check.sh HARDPOINT SOURCE_DIR OUT_DIR
set -euo pipefail
hardpoint=$1 src=$2 out=$3
source "$(dirname "$0")/chromium.sh"
mkdir -p "$out"
"$hardpoint" simulate "$src/examples/gt3/gt3.yaml" --motion heave --range -30:30:10 --positions \
  --csv "$out/heave.csv" --plot "$out/heave.html" >/dev/null

# The page inside a frame: the wrapper moves the slider through window.hardpointView, reads the
# canvas and the drawn points, and writes what it found into its own DOM for --dump-dom.
step=${STEP:-1}
frame_page "$out/wrapper.html" heave.html 1000 700 <<EOF
  const w = frame, view = w.hardpointView;
  const canvas = w.document.querySelector('#hp3d canvas');
  const shown = new URLSearchParams(location.search).get('step');
  w.document.getElementById('hp3d').scrollIntoView();
  if (shown !== null) { view.setStep(+shown); return; }
  // The view draws with WebGL: its pixels through a 2-D copy.
  const pixels = () => {
    const copy = w.document.createElement('canvas');
    copy.width = canvas.width, copy.height = canvas.height;
    const c2 = copy.getContext('2d');
    c2.drawImage(canvas, 0, 0);
    const d = c2.getImageData(0, 0, canvas.width, canvas.height).data;
    let ink = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) ++ink;
    return ink;
  };
  lines.push('steps ' + view.steps());
  view.setStep(0);
  const first = canvas.toDataURL();
  lines.push('ink ' + pixels());
  view.setStep(view.steps() - 1);
  lines.push('moved ' + (canvas.toDataURL() !== first ? 1 : 0));
  view.setStep($step);
  view.setStep(view.steps());   // outside the sweep: ignored
  view.setStep(-1);
  view.setStep(0.5);
  lines.push('kept ' + view.step());
  // A point's name on hover: the pointer over UPRI_UppPnt_fl.
  const [x, y] = view.client('UPRI_UppPnt_fl');
  canvas.dispatchEvent(new w.PointerEvent('pointermove', {clientX: x, clientY: y, bubbles: true}));
  lines.push('tip ' + w.document.querySelector('#hp3d .hp3d-tip').textContent.split('\n')[0]);
  for (const p of view.drawn())
    if (p.design === 0) lines.push('point ' + p.key + ' ' + p.world.join(' ') + ' ' + p.screen.join(' '));
  report();
EOF

flags=("${headless[@]}" --allow-file-access-from-files --virtual-time-budget=5000)
run() {  # run NAME ARGS...: one Chromium run with its own profile, its log in OUT/NAME.log
  local name=$1 profile status=0
  shift
  profile=$(mktemp -d)
  "$browser" "${flags[@]}" --user-data-dir="$profile" --enable-logging=stderr --v=0 "$@" 2>"$out/$name.log" || status=$?
  rm -rf "$profile"
  if ((status)); then echo "$name: chromium failed ($status)"; cat "$out/$name.log"; exit 1; fi
  if console_messages "$out/$name.log"; then echo "$name: console messages (above)"; exit 1; fi
}
# The three runs at once (each mostly waits for Chromium to start); step 6 is the last of 7.
pids=()
run dom --dump-dom "file://$out/wrapper.html" >"$out/view3d.dom" & pids+=($!)
run shot0 --hide-scrollbars --window-size=1000,700 --screenshot="$out/view3d-step0.png" "file://$out/wrapper.html?step=0" &
pids+=($!)
run shot1 --hide-scrollbars --window-size=1000,700 --screenshot="$out/view3d-last.png" "file://$out/wrapper.html?step=6" &
pids+=($!)
for pid in "${pids[@]}"; do wait "$pid" || exit 1; done

fail() { echo "view3d: $*"; exit 1; }
grep -q '^steps 7$' "$out/view3d.dom" || fail "expected 7 steps (heave -30:30:10): $(grep -m1 -E '^(steps|pending)' "$out/view3d.dom")"
ink=$(awk '/^ink /{print $2}' "$out/view3d.dom")
((ink > 2000)) || fail "the canvas is blank ($ink drawn pixels)"
grep -q '^moved 1$' "$out/view3d.dom" || fail "the first and last steps draw the same picture"
grep -q "^kept $step\$" "$out/view3d.dom" || fail "setStep outside the sweep moved the view: $(grep '^kept' "$out/view3d.dom")"
grep -q '^tip UPRI_UppPnt_fl' "$out/view3d.dom" || fail "no label on hover: $(grep '^tip' "$out/view3d.dom")"
cmp -s "$out/view3d-step0.png" "$out/view3d-last.png" && fail "the screenshots of the first and last steps are identical"

# The drawn points of step $step against the CSV row of that step (the CSV's row 1 + $step).
awk -v step="$step" -F, '
  NR == FNR { if ($1 == "point") { world[$2] = $3 " " $4 " " $5; screen[$2] = $6 " " $7 } ; next }
  FNR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  FNR == step + 2 {
    n = 0
    for (key in world) {
      split(world[key], w, " ")
      if (!((key "_x") in col)) { print "no CSV column for " key; bad = 1; continue }
      for (k = 1; k <= 3; ++k) {
        v = $(col[key "_" substr("xyz", k, 1)])
        if (w[k] - v > 0.0015 || v - w[k] > 0.0015) { print key " " substr("xyz", k, 1) ": drawn " w[k] ", CSV " v; bad = 1 }
      }
      split(screen[key], s, " ")
      if (s[1] < 0 || s[1] > 900 || s[2] < 0 || s[2] > 560) { print key " drawn outside the canvas: " screen[key]; bad = 1 }
      ++n
    }
    if (n < 40) { print "only " n " points drawn"; bad = 1 }
    printf "%d points drawn at step %d equal the CSV positions\n", n, step
  }
  END { exit bad }' FS=' ' "$out/view3d.dom" FS=, "$out/heave.csv" || fail "drawn points differ from the CSV (above)"
echo "view3d: $(grep -c '^point ' "$out/view3d.dom") points, $ink drawn pixels, screenshots differ: $out/view3d-*.png"
