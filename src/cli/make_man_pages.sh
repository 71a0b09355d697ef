#!/usr/bin/env bash
# Writes the man pages from the --help texts: stickslip.1, and stickslip-COMMAND.1 for every
# subcommand `stickslip --help` lists (so a new command gets its page with no list to edit).
#
#     src/cli/make_man_pages.sh STICKSLIP OUT_DIR      # needs help2man (Debian: help2man)
set -euo pipefail
bin=$1
out=$2
mkdir -p "$out"
rm -f "$out"/stickslip*.1
see_also="Every command: stickslip --help. The documentation: README.md and docs/ in the source tree."
help2man --no-info --no-discard-stderr --section=1 \
  --name="drill-string stick-slip simulation, video and controller comparison" \
  --include=<(printf '[SEE ALSO]\n%s\n' "$see_also") -o "$out/stickslip.1" "$bin"
# The subcommands: the first word of each line of the help's "Subcommands:" section.
commands=$("$bin" --help | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}')
[ -n "$commands" ] || { echo "make_man_pages: no subcommands in '$bin --help'" >&2; exit 1; }
for c in $commands; do
  summary=$("$bin" --help | awk -v c="$c" '$1 == c {$1 = ""; sub(/^ +/, ""); print}')
  page="$out/stickslip-$c.1"
  help2man --no-info --no-discard-stderr --section=1 --name="$summary" \
    --help-option="$c --help" --version-option="--version" \
    --include=<(printf '[SEE ALSO]\nstickslip(1). %s\n' "$see_also") -o "$page" "$bin"
  # help2man names the page after the program: name it after the command.
  upper=$(echo "stickslip-$c" | tr '[:lower:]' '[:upper:]')
  sed -i -e "s/^\.TH STICKSLIP /.TH $upper /" -e "s/^stickslip \\\\- /stickslip-$c \\\\- /" "$page"
done
echo "man pages in $out: stickslip $(echo $commands)"
