#!/usr/bin/env bash
# ctest wrapper: validates every .glb in a folder (and below) with the Khronos glTF
# validator. Exits 77 (ctest: skipped) when node or the validator is absent.
# Usage: run_gltf_validator.sh DIR_WITH_GLB VALIDATOR_PACKAGE_DIR
set -euo pipefail
dir=$1
package=$2
if ! command -v node >/dev/null; then
  echo "SKIP: node is not installed (the glTF validator runs on Node.js)"
  exit 77
fi
if [[ ! -d "$package" ]]; then
  echo "SKIP: the glTF validator is not installed at $package; install it with: npm install --prefix build/node gltf-validator"
  exit 77
fi
shopt -s nullglob globstar
files=("$dir"/**/*.glb)
if ((${#files[@]} == 0)); then
  echo "no .glb files in $dir (the writer test did not run?)"
  exit 1
fi
GLTF_VALIDATOR_DIR="$(cd "$package" && pwd)" exec node "$(dirname "${BASH_SOURCE[0]}")/validate_glb.js" "${files[@]}"
