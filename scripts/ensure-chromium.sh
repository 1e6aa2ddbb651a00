#!/usr/bin/env bash
# The browser tests drive Debian's Chromium, never a downloaded browser. Installs it when missing.
set -euo pipefail
browser="${CHROMIUM_PATH:-/usr/bin/chromium}"
[ -x "$browser" ] && exit 0
echo "Chromium is missing at $browser; installing Debian's chromium package…" >&2
if [ "$(id -u)" -eq 0 ]; then sudo=""; elif command -v sudo >/dev/null; then sudo="sudo"; else
  echo "Cannot install it without root: run 'apt-get install -y chromium' as root, then npm test again." >&2
  exit 1
fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq chromium >/dev/null
[ -x "$browser" ] || { echo "chromium installed, but $browser is still missing" >&2; exit 1; }
