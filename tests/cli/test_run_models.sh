#!/usr/bin/env bash
# `maglev check` and `maglev run` succeed on every model under models/
# (every YAML file with a top-level `bodies:` section).
set -u
bin="$1"; src="$2"; work="$3"
mkdir -p "$work"
fail=0; n=0
while IFS= read -r f; do
  grep -q '^bodies:' "$f" || continue
  n=$((n+1))
  name=$(echo "${f#$src/models/}" | tr '/' '_'); name="${name%.yaml}"
  if ! "$bin" check "$f" > "$work/$name.check.txt" 2>&1; then
    echo "FAIL check $f"; cat "$work/$name.check.txt"; fail=1; continue
  fi
  if "$bin" run "$f" --out "$work/$name" > "$work/$name.log" 2>&1 &&
     grep -qE '"ok": true' "$work/$name/summary.json"; then
    echo "PASS run $f ($(grep -o '"wall_time_s": [0-9.e-]*' "$work/$name/summary.json"))"
  else
    echo "FAIL run $f"; cat "$work/$name.log"; fail=1
  fi
done < <(find "$src/models" -name '*.yaml' | sort)
echo "$n models"
[ "$n" -gt 0 ] || { echo "FAIL no models found"; exit 1; }
exit $fail
