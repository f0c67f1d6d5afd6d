#!/usr/bin/env bash
# The plotting/HDF5/MAT module (src/io/io_module.h): the maglev binary does
# not load PLplot, HDF5 or matio at start-up; the module is loaded on first
# use, from $MAGLEV_IO_MODULE when that names it.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
build=$(dirname "$bin")
fail=0
if ! grep -q "^MAGLEV_IO_MODULE:BOOL=ON" "$build/CMakeCache.txt" 2>/dev/null; then
  echo "SKIP built with MAGLEV_IO_MODULE=OFF"; echo "0 passed, 0 failed"; exit 0
fi
n=$(ldd "$bin" | grep -c "libplplot\|libhdf5\|libmatio\|libcurl")
[ "$n" = 0 ] && echo "PASS maglev links none of libplplot, libhdf5, libmatio, libcurl: value $n reference 0" ||
  { echo "FAIL maglev links $n of libplplot, libhdf5, libmatio, libcurl"; fail=1; }
# loaded libraries of a CSV-only run (LD_DEBUG=files lists every object loaded)
LD_DEBUG=files "$bin" run "$src/models/basic/spring_mass.yaml" --duration 0.01 --out "$work/csv" \
  > /dev/null 2> "$work/ld_csv.txt"
n=$(grep -c "file=.*libplplot\|file=.*libhdf5\|file=.*libmaglev_io" "$work/ld_csv.txt")
[ "$n" = 0 ] && echo "PASS a CSV run loads no plotting/HDF5 library: value $n reference 0" ||
  { echo "FAIL a CSV run loaded $n plotting/HDF5 objects"; fail=1; }
# an HDF5 run loads the module, here from MAGLEV_IO_MODULE (a copy)
cp "$build/libmaglev_io.so" "$work/copy_io.so"
MAGLEV_IO_MODULE="$work/copy_io.so" LD_DEBUG=files "$bin" run "$src/models/basic/spring_mass.yaml" \
  --duration 0.01 --format hdf5 --out "$work/h5" > /dev/null 2> "$work/ld_h5.txt"
[ -s "$work/h5/timeseries.h5" ] && grep -q "file=$work/copy_io.so" "$work/ld_h5.txt" &&
  echo "PASS --format hdf5 loads the module named by MAGLEV_IO_MODULE and writes timeseries.h5" ||
  { echo "FAIL --format hdf5 with MAGLEV_IO_MODULE=$work/copy_io.so"; fail=1; }
# a path that is not the module: the next places are tried
MAGLEV_IO_MODULE="$work/none.so" "$bin" run "$src/models/basic/spring_mass.yaml" --duration 0.01 \
  --format mat --out "$work/mat" > "$work/mat.log" 2>&1
[ -s "$work/mat/timeseries.mat" ] && echo "PASS a wrong MAGLEV_IO_MODULE falls back to the build/install paths" ||
  { echo "FAIL fallback: $(cat "$work/mat.log")"; fail=1; }
[ $fail = 0 ] && echo "4 passed, 0 failed" || echo "failures"
exit $fail
