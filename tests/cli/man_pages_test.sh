#!/usr/bin/env bash
# The man pages: one for stickslip and one per subcommand `stickslip --help` lists, each
# with the command's options, and each renders with man.
#
#     tests/cli/man_pages_test.sh STICKSLIP MAN_DIR
set -euo pipefail
bin=$1
dir=$2
fail=0
[ -f "$dir/stickslip.1" ] || { echo "no $dir/stickslip.1"; exit 1; }
for c in $("$bin" --help | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}'); do
  page=$dir/stickslip-$c.1
  if [ ! -f "$page" ]; then echo "no man page for '$c' ($page)"; fail=1; continue; fi
  grep -q "^\.TH STICKSLIP-$(echo "$c" | tr '[:lower:]' '[:upper:]') " "$page" || { echo "$page: wrong title"; fail=1; }
  # Every long option of the command's --help is in its page.
  for opt in $("$bin" $c --help | grep -o -- '--[a-z][a-z-]*' | sort -u); do
    grep -q -- "$(echo "$opt" | sed 's/-/\\\\-/g')" "$page" || { echo "$page: no $opt"; fail=1; }
  done
  if command -v man >/dev/null; then
    MANWIDTH=100 man -l "$page" >/dev/null 2>&1 || { echo "$page: man cannot render it"; fail=1; }
  fi
done
[ $fail -eq 0 ] && echo "man pages complete in $dir"
exit $fail
