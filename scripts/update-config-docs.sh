#!/usr/bin/env bash
# Rewrites the generated key tables in configs/README.md from the schemas compiled into
# `suffusion` (`suffusion keys`). A regression test fails while the two differ.
# Usage: scripts/update-config-docs.sh [path/to/suffusion]   (default: build/release/apps/suffusion)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build/release/apps/suffusion}
readme=configs/README.md
begin='<!-- BEGIN GENERATED: suffusion keys -->'
end='<!-- END GENERATED -->'
[ -x "$cli" ] || { echo "update-config-docs: $cli not found; build first" >&2; exit 2; }
tables=$(mktemp)
"$cli" keys > "$tables"
awk -v begin="$begin" -v end="$end" -v tables="$tables" '
  $0 == begin { print; print ""; while ((getline line < tables) > 0) print line; skip = 1; next }
  $0 == end { skip = 0 }
  !skip { print }
' "$readme" > "$readme.new"
mv "$readme.new" "$readme"
rm -f "$tables"
echo "update-config-docs: $readme updated"
