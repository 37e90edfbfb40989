#!/usr/bin/env bash
# The include rules of the dependency direction (docs/architecture.md): each rule greps the
# project's own includes ("suffusion/...") of one part and fails naming the file, the line and
# the rule broken. The link rules are checked at configure time (cmake/DependencyRules.cmake).
#
#   tests/architecture/include_rules.sh [REPOSITORY_ROOT]
set -uo pipefail
cd "${1:-$(dirname "$0")/../..}" || exit 2
status=0

# forbid RULE DIRECTORIES PATTERN [ALLOWED]: no include of the sources in DIRECTORIES (one or more,
# space separated) matches PATTERN
# (an extended regular expression on the included path), except those matching ALLOWED.
forbid() {
  local rule=$1 directory=$2 pattern=$3 allowed=${4:-^$}
  local hits
  # shellcheck disable=SC2086 # DIRECTORY may name several folders
  hits=$(grep -rnE --include='*.hpp' --include='*.cpp' --include='*.h' '^#include "suffusion/' $directory |
         sed -E 's/^([^:]*:[0-9]+):#include "([^"]*)".*/\1 \2/' |
         awk -v pattern="$pattern" -v allowed="$allowed" '$2 ~ pattern && $2 !~ allowed')
  if [ -n "$hits" ]; then
    echo "include rule broken: $rule"
    printf '  %s\n' "$hits"
    status=1
  fi
}

forbid "the predictor's core includes nothing of ours but its own headers and the units" \
  "predictor/include predictor/src" '^suffusion/' '^suffusion/(predictor/|predictor\.h$|dam\.h$|assimilation\.h$|version\.h$|assert\.hpp$)'
forbid "the predictor's files read scenes through common, and include no solver" \
  predictor/files '^suffusion/(dem|cfd|fem)/'
forbid "dem_ref never includes fem_ref" dem_ref '^suffusion/fem/'
forbid "dem_ref takes its inputs through interfaces of its own, not the predictor's" \
  dem_ref '^suffusion/predictor/' '^suffusion/predictor/conventions\.hpp$'
forbid "fem_ref never includes dem_ref" fem_ref '^suffusion/(dem|cfd)/'
for part in predictor common dem_ref fem_ref; do
  forbid "$part does not include the training pipeline" "$part" '^suffusion/training/'
done
forbid "monitor takes readings to the predictor: it includes no reference solver nor the training pipeline" \
  monitor '^suffusion/(dem|cfd|fem|training)/'
forbid "common is infrastructure: it includes nothing but its own headers (no physics, no solver)" \
  common '^suffusion/' '^suffusion/(common/|git_describe\.hpp$)'

[ "$status" -eq 0 ] && echo "include rules: all hold"
exit "$status"
