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
# render is its own target: it may draw what speech samples and the user's character (whose
# file holds a library, read, never edited: no editing).
deps[render]="character library speech head surface io"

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

# The editor's folders depend on each other one way only, too: editor/CMakeLists.txt's
# `articula_editor_folder(NAME DEPENDS ...)` lines are the table. An editor file includes the
# engine through its public headers (articula/...) and the editor's own folders as "FOLDER/x.hpp".
declare -A edeps
while read -r name rest; do
  edeps[$name]="$rest"
done < <(sed -n 's/^articula_editor_folder(\([a-z_]*\)\( DEPENDS\)\{0,1\}\([^)]*\)).*/\1 \3/p' editor/CMakeLists.txt)
[ ${#edeps[@]} -ge 5 ] || { echo "layering: could not read the editor's folder table"; exit 1; }
eallowed() {  # eallowed FOLDER DEP
  [ "$1" = "$2" ] && return 0
  for d in ${edeps[$1]}; do [ "$d" = "$2" ] && return 0; done
  return 1
}
for folder in "${!edeps[@]}"; do
  files=$(find "editor/$folder" -name '*.[ch]pp' 2>/dev/null)
  [ -n "$files" ] || { echo "editor folder '$folder' has no files"; fail=1; }
  for f in $files; do
    while IFS= read -r inc; do
      case $inc in
        articula/*) ;;  # the engine's public API
        */*) dep=${inc%%/*}
             if [ -z "${edeps[$dep]+x}" ]; then
               echo "$f: includes \"$inc\", which is in no editor folder"; fail=1
             elif ! eallowed "$folder" "$dep"; then
               echo "$f: folder '$folder' includes '$dep' (declared: ${edeps[$folder]:-none})"; fail=1
             fi ;;
        *) echo "$f: includes \"$inc\" without its folder"; fail=1 ;;
      esac
    done < <(grep -ho '#include "[^"]*"' "$f" | sed 's/#include "\(.*\)"/\1/')
  done
done
stray=$(find editor -maxdepth 1 -name '*.[ch]pp')
[ -z "$stray" ] || { echo "editor files outside any folder: $stray"; fail=1; }
unset colour; declare -A colour
evisit() {
  local m=$1 d
  colour[$m]=grey
  for d in ${edeps[$m]}; do
    if [ "${colour[$d]:-white}" = grey ]; then echo "editor cycle through $m -> $d"; fail=1
    elif [ "${colour[$d]:-white}" = white ]; then evisit "$d"; fi
  done
  colour[$m]=black
}
for m in "${!edeps[@]}"; do [ "${colour[$m]:-white}" = white ] && evisit "$m"; done

[ $fail -eq 0 ] && echo "layering: ${#deps[@]} engine modules and ${#edeps[@]} editor folders, every include declared"
exit $fail
