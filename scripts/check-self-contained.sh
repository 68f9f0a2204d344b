#!/usr/bin/env bash
# Fails when a tracked file reads the reference folder that sits beside the repository on the
# developers' machines: kneesim must build, run and test from its own files alone.
# Lists every offending line (file:line: text).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
self="scripts/check-self-contained.sh"
# A path into the folder: a relative one (dot-dot, then "shared"), the absolute one on the
# developers' machines, or shared/<one of its parts>. Prose that names the folder without a
# path is not a read and passes.
pattern='(\.\./)+shared(/|["'"'"'])|/work/shared|(^|[^[:alnum:]_./$])shared/(data|reference|lenhart2015-knee|DESIGN\.md|knee-data\.md|fmi-checklist\.md|STYLE\.md)'
files="$(mktemp)"
trap 'rm -f "$files"' EXIT
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git ls-files -z -- . ":!$self" > "$files"
else
  # An exported tree without git: every file but build products.
  find . \( -path ./target -o -path ./.venv -o -path ./.git -o -path ./results \) -prune \
    -o -type f ! -path "./$self" -print0 > "$files"
fi
set +e
# -d skip: a tracked symlink to a folder (python/kneesim/data/lenhart2015) is no file to read.
hits=$(xargs -0 grep -d skip -nIE "$pattern" -- < "$files")
rc=$?
set -e
if [ "$rc" -eq 0 ]; then
  echo "check-self-contained: these lines point into the reference folder beside the repository, which a clone does not have:"
  echo "$hits"
  exit 1
elif [ "$rc" -ne 123 ] && [ "$rc" -ne 1 ]; then
  echo "check-self-contained: grep failed (exit $rc)" >&2
  exit 2
fi
echo "check-self-contained: none of the $(tr -cd '\0' < "$files" | wc -c) tracked files points outside the repository"
