# Sourced by the browser checks: $browser, Chromium (without it the check exits 77, ctest's
# "skipped"), and $headless, the flags of a clean headless run that fetches nothing (WebGL, for
# the 3-D view, on the CPU: SwiftShader).
browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z $browser ]]; then
  echo "chromium is not installed (scripts/setup --tests installs it)"
  exit 77
fi
headless=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
          --disable-component-update --disable-sync --enable-unsafe-swiftshader)
# The page's console messages in a Chromium log, less the GL driver's own notes (SwiftShader
# reports reading the WebGL canvas back for a screenshot as a "GPU stall").
console_messages() { grep -F 'CONSOLE' "$1" | grep -vF 'GL Driver Message'; }
# frame_page FILE PAGE WIDTH HEIGHT < SCRIPT: writes FILE, a page showing PAGE (beside it) in a
# frame, whose SCRIPT runs once the frame has loaded, with `frame` its window: it pushes what it
# finds onto `lines` and calls report(), which writes them into the page's DOM for --dump-dom.
frame_page() {
  {
    printf '<!DOCTYPE html><html><body style="margin:0">\n'
    printf '<iframe id="f" src="%s" width="%s" height="%s" style="border:0"></iframe>\n' "$2" "$3" "$4"
    printf '<pre id="result">pending</pre>\n<script>\n'
    printf "document.getElementById('f').addEventListener('load', () => {\n"
    printf "  const frame = document.getElementById('f').contentWindow, lines = [];\n"
    printf "  const report = () => { document.getElementById('result').textContent = '\\\\n' + lines.join('\\\\n') + '\\\\n'; };\n"
    cat
    printf '});\n</script></body></html>\n'
  } >"$1"
}
