#!/usr/bin/env bash
# The engine's modules depend on each other one way only (docs/ARCHITECTURE.md). The table is
# engine/CMakeLists.txt's `articula_module(NAME DEPENDS ...)` lines; this test fails when a
# file includes a module its own module does not declare, when the engine reaches for a
# window or GUI library, or when the declared graph has a cycle.
# Usage: layering.sh SOURCE_DIR
set -uo pipefail
src=${1:?source dir}
cd "$src"
fail=0
declare -A deps
while read -r name rest; do
  deps[$name]="$rest"
done < <(sed -n 's/^articula_module(\([a-z_]*\)\( DEPENDS\)\{0,1\}\([^)]*\)).*/\1 \3/p' engine/CMakeLists.txt)
[ ${#deps[@]} -ge 5 ] || { echo "layering: could not read the module table"; exit 1; }
# render is its own target: it may draw what speech samples, and never edits (no library,
# no editing).
deps[render]="speech head surface io"

allowed() {  # allowed MODULE DEP
  [ "$1" = "$2" ] && return 0
  for d in ${deps[$1]}; do [ "$d" = "$2" ] && return 0; done
  return 1
}

check_file() {  # check_file FILE MODULE
  local file=$1 module=$2 line dep
  while IFS= read -r line; do
    dep=${line#*articula/}
    dep=${dep%%/*}
    if [ -z "${deps[$dep]+x}" ]; then
      echo "$file: includes articula/$dep/, which is no module"; fail=1
    elif ! allowed "$module" "$dep"; then
      echo "$file: module '$module' includes '$dep' (declared: ${deps[$module]:-none})"; fail=1
    fi
  done < <(grep -ho '#include "articula/[^"]*"' "$file")
  if grep -qE '#include [<"](imgui|GLFW|backends/imgui)' "$file"; then
    echo "$file: the engine includes a GUI or window library"; fail=1
  fi
  if [ "$module" != render ] && grep -qE '#include [<"](GL/|EGL/|epoxy|glad)' "$file"; then
    echo "$file: only render/ may include OpenGL or EGL"; fail=1
  fi
}

for module in "${!deps[@]}"; do
  if [ "$module" = render ]; then
    files=$(find engine/render -name '*.[ch]pp')
  else
    files=$(find "engine/src/$module" "engine/include/articula/$module" -name '*.[ch]pp' 2>/dev/null)
    [ -n "$files" ] || { echo "module '$module' has no files"; fail=1; }
  fi
  for f in $files; do check_file "$f" "$module"; done
done

# Every engine file lives in a module's folder.
stray=$(find engine/src engine/include/articula -maxdepth 1 -name '*.[ch]pp')
[ -z "$stray" ] || { echo "outside any module: $stray"; fail=1; }

# The declared graph has no cycle (depth-first, three colours).
declare -A colour
visit() {
  local m=$1 d
  colour[$m]=grey
  for d in ${deps[$m]}; do
    if [ "${colour[$d]:-white}" = grey ]; then echo "cycle through $m -> $d"; fail=1
    elif [ "${colour[$d]:-white}" = white ]; then visit "$d"; fi
  done
  colour[$m]=black
}
for m in "${!deps[@]}"; do [ "${colour[$m]:-white}" = white ] && visit "$m"; done

[ $fail -eq 0 ] && echo "layering: ${#deps[@]} modules, every include declared"
exit $fail
