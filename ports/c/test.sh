#!/usr/bin/env bash
# Builds and runs the C port's tests: unit cases, property sweeps and every shared vector,
# first with the strict flags, then once more under AddressSanitizer and UBSan.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
vectors="$here/../../vectors"
CC="${CC:-gcc}"
build="$(mktemp -d "${TMPDIR:-/tmp}/rayhit-c.XXXXXX")"
trap 'rm -rf "$build"' EXIT

# exit 77 (the automake "skipped" code) when the toolchain is missing, so a caller can report a skip
command -v "$CC" >/dev/null || { echo "c: SKIPPED: $CC not found" >&2; exit 77; }
for f in rayhit-vectors.txt rayhit-vectors.json; do
  [[ -f "$vectors/$f" ]] || { echo "c: missing $vectors/$f" >&2; exit 1; }
done

# -ffp-contract=off: a fused multiply-add rounds once where the kernels expect two roundings
strict=(-std=c99 -Wall -Wextra -Werror -O2 -ffp-contract=off)
sanitize=(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
seed="${RAYHIT_SEED:-$(date +%s)}"
total_pass=0
total_fail=0

run() { # label, binary, args...: runs it, echoes its output, adds its last "N passed, M failed" to the totals
  local label="$1" out rc=0 line
  shift
  out="$("$@" 2>&1)" || rc=$?
  printf '%s\n' "$out" | sed "s/^/[$label] /"
  line="$(printf '%s\n' "$out" | grep -E '[0-9]+ passed, [0-9]+ failed' | tail -n 1 || true)"
  if [[ "$line" =~ ([0-9]+)\ passed,\ ([0-9]+)\ failed ]]; then
    total_pass=$((total_pass + BASH_REMATCH[1]))
    total_fail=$((total_fail + BASH_REMATCH[2]))
  else
    total_fail=$((total_fail + 1))
  fi
  if ((rc != 0)) && [[ ! "$line" =~ [1-9][0-9]*\ failed ]]; then total_fail=$((total_fail + 1)); fi
}

for mode in strict sanitize; do
  flags=("${strict[@]}")
  [[ "$mode" == sanitize ]] && flags+=("${sanitize[@]}")
  for prog in unit properties run_vectors; do
    "$CC" "${flags[@]}" "$here/test/$prog.c" -o "$build/$prog-$mode" -lm
  done
  run "$mode unit" "$build/unit-$mode"
  run "$mode properties" "$build/properties-$mode" "$seed" 200000
  run "$mode vectors" "$build/run_vectors-$mode" "$vectors/rayhit-vectors.txt" "$vectors/rayhit-vectors.json"
done

echo "c: $total_pass passed, $total_fail failed"
((total_fail == 0))
