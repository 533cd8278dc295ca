#!/usr/bin/env bash
# pfem output benchmark (not part of ctest): the size and the write time of
# one step's VTU in each Output/VTU format, on the inputs of bench/run.sh
# (the paper's Table 1 sizes), the formats alternating in the same run.
#
#   bench/output.sh [sizes] [runs]     sizes: any of 2d16k 3d160k 3d400k
#
# Prints per size and format: the bytes of the last step's VTU, the bytes
# per particle, and the median over the runs and steps of the CSV column
# output_time (the whole write: the arrays, the encoding, the file and its
# rename, the PVD). Then the ratios binary / ascii of the same run.
#
# Needs a Release build in build/ (scripts/pfem-setup run).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PFEM_BUILD_DIR:-$root/build}
sizes=${1:-"2d16k 3d160k"}
runs=${2:-3}
work=$(mktemp -d /tmp/pfem-bench-output.XXXX)
cmake --build "$build" --target pfem -j "${PFEM_JOBS:-2}" >/dev/null
source "$root/bench/make_prm.sh"

median() { sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
output_times() { # csv...: every row's output_time
  awk -F, 'FNR==1{for(i=1;i<=NF;i++) if($i=="output_time") c=i; next}
    {print $c}' "$@"
}

printf "%-7s %-7s %10s %12s %8s %10s\n" size format particles bytes B/part "write s"
for size in $sizes; do
  declare -A bytes=() seconds=()
  for format in ascii binary; do : > "$work/$size-$format.times"; done
  for r in $(seq 1 "$runs"); do
    for format in ascii binary; do
      prm=$work/$size-$format-$r.prm
      make_prm "$size" true "$prm"
      out=$work/out-$size-$format-$r
      "$build/pfem" "$prm" --set "Output/Write VTU=true" \
        --set "Output/VTU format=$format" --set "Output/Directory=$out" \
        --set "Output/Base name=run" >"$work/$size-$format-$r.log" 2>&1
      output_times "$out/run.csv" >>"$work/$size-$format.times"
      last=$(ls "$out"/run_*.vtu | sort | tail -1)
      bytes[$format]=$(stat -c %s "$last")
      particles=$(grep -o 'NumberOfPoints="[0-9]*"' "$last" | grep -o '[0-9]*')
      rm -rf "$out"
    done
  done
  for format in ascii binary; do
    seconds[$format]=$(median <"$work/$size-$format.times")
    printf "%-7s %-7s %10s %12s %8.0f %10.3f\n" "$size" "$format" "$particles" \
      "${bytes[$format]}" "$(awk -v b="${bytes[$format]}" -v n="$particles" 'BEGIN{print b/n}')" \
      "${seconds[$format]}"
  done
  awk -v b1="${bytes[binary]}" -v b0="${bytes[ascii]}" -v t1="${seconds[binary]}" \
    -v t0="${seconds[ascii]}" -v s="$size" \
    'BEGIN{printf "%-7s binary/ascii: size %.2f, write time %.2f\n", s, b1/b0, t1/t0}'
done
rm -rf "$work"
