#!/usr/bin/env bash
# A model written with nested `repeat` and the same model written out in full
# give byte-identical timeseries.csv.
set -u
bin="$1"; src="$2"; work="$3"
mkdir -p "$work"
d="$src/tests/data/models"
"$bin" run "$d/repeat_bogies.yaml" --out "$work/rep" > /dev/null 2>&1 || { echo "FAIL run repeat"; exit 1; }
"$bin" run "$d/repeat_bogies_full.yaml" --out "$work/full" > /dev/null 2>&1 || { echo "FAIL run full"; exit 1; }
if cmp -s "$work/rep/timeseries.csv" "$work/full/timeseries.csv"; then
  echo "PASS repeat and written-out models give identical output ($(wc -l < "$work/rep/timeseries.csv") rows, $(head -1 "$work/rep/timeseries.csv" | tr ',' '\n' | wc -l) columns)"
else
  echo "FAIL outputs differ"; diff <(head -3 "$work/rep/timeseries.csv") <(head -3 "$work/full/timeseries.csv") | head; exit 1
fi
