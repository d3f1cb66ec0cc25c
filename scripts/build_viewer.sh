#!/bin/bash
# Rebuilds assets/report/viewer.js, the report's 3D view: assets/report/src/viewer.mjs bundled with three.js
# (from npm, pinned) into one classic script, so that index.html works from file:// with no network.
# Usage: scripts/build_viewer.sh   (needs npm; writes assets/report/viewer.js and prints its sha256)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$root/assets/report/src/viewer.mjs" "$work/"
cd "$work"
npm init -y >/dev/null
npm install --no-audit --no-fund --loglevel=error three@0.171.0 esbuild@0.24.2
npx esbuild viewer.mjs --bundle --minify --format=iife --legal-comments=eof --outfile=viewer.js
mv viewer.js "$root/assets/report/viewer.js"
sha256sum "$root/assets/report/viewer.js"
