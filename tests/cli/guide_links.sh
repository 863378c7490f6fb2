#!/bin/sh
# tests/cli/guide_links.sh - every relative link of README.md and of the
# guide's chapters (man/guide/*.md) leads to a file of the tree: a link
# "[text](target)" or an image "![alt](target)" outside a fenced code block,
# its target (without "#anchor" or a "title") read from the folder of the
# page that has it; a link with a scheme (https:, mailto:) or to an anchor
# of its own page ("#...") is not the tree's and is left alone.  Each broken
# link is named with its page and line.  The check first shows that it finds
# a planted broken link, and only it, among good ones.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch guide_links
# broken PAGE...: "PAGE:LINE: TARGET" for each relative link that leads to
# no file
broken() {
  for page; do
    dir=$(dirname "$page")
    awk '/^[[:space:]]*(```|~~~)/ { fence = !fence; next } !fence {
        s = $0
        while ((i = index(s, "](")) > 0) {
          s = substr(s, i + 2); j = index(s, ")"); if (j == 0) break
          t = substr(s, 1, j - 1); s = substr(s, j + 1)
          sub(/[[:space:]]+".*$/, "", t); sub(/#.*$/, "", t)
          if (t == "" || t ~ /^[A-Za-z][A-Za-z0-9+.-]*:/) continue
          print FNR "\t" t
        }
      }' "$page" | while IFS='	' read -r line target; do
      case $target in /*) f=$target ;; *) f=$dir/$target ;; esac
      [ -f "$f" ] || echo "$page:$line: $target"
    done
  done
}
# the check finds a planted broken link, and only it
mkdir -p "$T/p/sub"; : > "$T/p/sub/there.md"; : > "$T/p/fig.png"
cat > "$T/p/sub/page.md" <<'EOF'
See [there](there.md), [its part](there.md#part "a title"), ![a figure](../fig.png),
[the web](https://example.org/x.md), [this page's part](#below) and
[a page that is not](gone.md).
```text
t[1](x) in a code block is no link
```
EOF
planted=$(broken "$T/p/sub/page.md")
[ "$planted" = "$T/p/sub/page.md:3: gone.md" ] || fail "the check does not find just the planted broken link: '$planted'"
# the README and the guide
pages="README.md $(ls man/guide/*.md)"
n=$(cat $pages | grep -c '](')
[ "$n" -ge 20 ] || fail "only $n lines with links in $pages: the check reads no links"
bad=$(broken $pages)
[ -z "$bad" ] || fail "links that lead to no file:
$bad"
finish
