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
