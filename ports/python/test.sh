#!/usr/bin/env bash
# Lints, type-checks and tests the Python port: ruff, mypy --strict, then pytest (the contract
# cases, Hypothesis properties and every shared vector in float64).
# Needs: pip install -r ports/python/requirements-dev.txt (hypothesis mypy ruff pytest numpy)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
PYTHON="${PYTHON:-python3}"

# exit 77 (the automake "skipped" code) when the toolchain is missing, so a caller can report a skip
command -v "$PYTHON" >/dev/null || { echo "python: SKIPPED: $PYTHON not found" >&2; exit 77; }
for mod in ruff mypy pytest hypothesis numpy; do
  "$PYTHON" -c "import $mod" 2>/dev/null || { echo "python: SKIPPED: module $mod missing (pip install -r ports/python/requirements-dev.txt)" >&2; exit 77; }
done

"$PYTHON" -m ruff check .
"$PYTHON" -m ruff format --check .
"$PYTHON" -m mypy --strict

seed="${RAYHIT_SEED:-$("$PYTHON" -c 'import random; print(random.randrange(2**32))')}"
echo "python: hypothesis seed $seed (replay: RAYHIT_SEED=$seed bash ports/python/test.sh)"
rc=0
out="$("$PYTHON" -m pytest -p no:cacheprovider --hypothesis-seed="$seed" 2>&1)" || rc=$?
printf '%s\n' "$out"
last="$(printf '%s\n' "$out" | tail -n 1)"
passed=0
failed=0
[[ "$last" =~ ([0-9]+)\ passed ]] && passed="${BASH_REMATCH[1]}"
[[ "$last" =~ ([0-9]+)\ failed ]] && failed="${BASH_REMATCH[1]}"
[[ "$last" =~ ([0-9]+)\ errors? ]] && failed=$((failed + BASH_REMATCH[1]))
if ((rc != 0 && failed == 0)); then failed=1; fi
echo "python: $passed passed, $failed failed"
exit "$rc"
