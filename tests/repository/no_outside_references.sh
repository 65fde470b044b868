#!/usr/bin/env bash
# Fails when a tracked file refers to a file outside the repository: the product's source
# documents live in docs/, data in maps/, so a clone must need nothing from the machine it was
# written on. Usage: no_outside_references.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: nothing to check"
  exit 77  # ctest SKIP_RETURN_CODE
fi
self=tests/repository/no_outside_references.sh
# Paths of the machine the project was developed on, and the project's source folders outside
# the repository (a shared/ tree, ../data, the spec folder).
pattern='(\.\./)+(shared|data|spec)/|(^|[^A-Za-z0-9_.])shared/(spec|data|method|pepper|DESIGN)|(^|[[:space:]"'"'"'(=:])/(work|home|Users|root|mnt|media)/|[A-Za-z]:\\\\Users'
# -I skips binary files (map images, octrees); the recorded logs and tracks are data.
if hits=$(git grep -nIE "$pattern" -- . ":(exclude)$self" ":(exclude)maps/laser/*" ":(exclude)maps/pedestrians/*"); then
  echo "tracked files refer outside the repository (point them at docs/ or maps/):"
  echo "$hits"
  exit 1
fi
echo "no tracked file refers outside the repository ($(git ls-files | wc -l) files checked)"
