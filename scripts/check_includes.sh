#!/usr/bin/env bash
# Fails when a module of src/gcasp includes a header of a module that is
# not below it (the order of src/gcasp/CMakeLists.txt, lowest first) or
# that its CMakeLists.txt does not name as a dependency (gcasp::<module>).
# Usage: scripts/check_includes.sh [SOURCE_DIR]; run by ctest as
# include_direction.
set -euo pipefail
root=${1:-$(dirname "${BASH_SOURCE[0]}")/..}
src="$root/src/gcasp"
mapfile -t order < <(sed -n 's/^add_subdirectory(\([a-z_]*\))$/\1/p' "$src/CMakeLists.txt")
declare -A rank
for i in "${!order[@]}"; do rank[${order[$i]}]=$i; done
status=0
for module in "${order[@]}"; do
  declared=" $( (grep -o 'gcasp::[a-z_]*' "$src/$module/CMakeLists.txt" || true) | sed 's/gcasp:://' | tr '\n' ' ') "
  while IFS=: read -r file line include; do
    used=$(sed -n 's|.*#include "gcasp/\([a-z_]*\)/.*|\1|p' <<<"$include")
    [ -z "$used" ] || [ "$used" = "$module" ] && continue
    if [ -z "${rank[$used]+x}" ]; then
      echo "$file:$line: includes gcasp/$used/, which is no module of src/gcasp/CMakeLists.txt"
      status=1
    elif [ "${rank[$used]}" -gt "${rank[$module]}" ]; then
      echo "$file:$line: $module includes $used, a module above it (src/gcasp/CMakeLists.txt lists them lowest first)"
      status=1
    elif [[ "$declared" != *" $used "* ]]; then
      echo "$file:$line: $module includes $used without naming gcasp::$used in $module/CMakeLists.txt"
      status=1
    fi
  done < <(grep -Hn '#include "gcasp/' "$src/$module"/*.h "$src/$module"/*.cc 2>/dev/null || true)
done
[ $status -eq 0 ] && echo "include_direction: ${#order[@]} modules, every include runs downward to a declared dependency"
exit $status
