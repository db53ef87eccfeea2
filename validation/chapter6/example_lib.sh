# Sourced by the chapter-6 run scripts: a copy of an example scenario that runs from anywhere.
# absolute_example SRC DEST CACHE: SRC (an examples/chapter6 file) written to DEST with its
# aggregate templates ("aggregates" or "../aggregates", relative to the example) made absolute
# and its genesis_cache set to the folder CACHE, so that the runs of a sweep, whose scenario
# lives in the output folder, find the templates and share the compacted boxes.
absolute_example() {
  local templates
  templates=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../examples/chapter6/aggregates" && pwd)
  sed -e "s|^templates = \"\(\.\./\)\{0,1\}aggregates\"|templates = \"$templates\"|" \
      -e "s|^genesis_cache = \"genesis_cache\"|genesis_cache = \"$3\"|" "$1" > "$2"
  # Fixed strings: a folder may hold characters that a pattern reads as operators.
  grep -qF "templates = \"$templates\"" "$2" && grep -qF "genesis_cache = \"$3\"" "$2" || {
    echo "absolute_example: $1 has no templates = \"aggregates\" or genesis_cache = \"genesis_cache\" line" >&2
    return 1
  }
}
