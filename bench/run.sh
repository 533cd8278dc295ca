#!/usr/bin/env bash
# pfem benchmark (not part of ctest). Runs the paper's Table 1 sizes for a
# few steps, PFEM (remesh every step) and plain FEM (Remesh = false) on the
# same input, alternating, and prints per step: Newton iterations and the
# build, solver, mesh and total time (medians over the steps and runs), the
# PFEM/FEM ratio per step, and the full-remesh / bare-Delaunay ratio.
#
#   bench/run.sh [sizes] [runs]     sizes: any of 2d16k 3d160k 3d400k
#
# PFEM_BASELINE=/path/to/other/pfem adds the mode pfem-base: the same PFEM
# input run by that binary, alternating with this build's in the same run,
# so that a change can be timed before/after side by side.
#
# PFEM_SOLVERS="direct klu mumps cg-amg gmres-amg cg-hypre" replaces the modes by
# PFEM with each of these Newton/Linear solver values (pfem-<solver>),
# alternating in the same run: the solver comparison of doc/performance.md.
# A value with @every (cg-amg@every) also sets Newton/AMG setup = every
# iteration (the hierarchy rebuilt at each Newton iteration); one with a
# number (cg-amg@1e-10) sets Newton/Linear tolerance to it.
#
# Every run is timed by /usr/bin/time: the table's last column is the peak
# resident memory of the run (the largest rank's under PFEM_RANKS), in
# bytes per DoF. PFEM_RANKS=2 runs every mode under mpirun -np 2.
#
# Needs a Release build in build/ (scripts/pfem-setup run).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PFEM_BUILD_DIR:-$root/build}
sizes=${1:-"2d16k 3d160k 3d400k"}
runs=${2:-3}
work=$(mktemp -d /tmp/pfem-bench.XXXX)
cmake --build "$build" --target pfem remesh_bench -j "${PFEM_JOBS:-2}" >/dev/null

# make_prm size remesh file [solver [reuse]]: the input of one mode
source "$root/bench/make_prm.sh"

# median of a column (by name) of all CSV rows of the given files
median_col() { # column file...
  local col=$1; shift
  awk -F, -v name="$col" 'FNR==1{for(i=1;i<=NF;i++) if($i==name) c=i; next}
    {print $c}' "$@" | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'
}

modes="pfem fem"
[ -n "${PFEM_BASELINE:-}" ] && modes="pfem pfem-base fem"
# PFEM_NOREUSE=1 adds the mode pfem-noreuse: Meshing/Reuse Delaunay and
# Reuse FE space = false (a new Delaunay and FE space at every step)
[ -n "${PFEM_NOREUSE:-}" ] && modes="pfem pfem-noreuse fem"
# PFEM_SPEEDUP=1: PFEM on 1 rank and on 2 (mode pfem-np2), alternating,
# and the speed-up of the step
[ -n "${PFEM_SPEEDUP:-}" ] && modes="pfem pfem-np2"
if [ -n "${PFEM_SOLVERS:-}" ]; then
  modes=""
  for s in $PFEM_SOLVERS; do modes="$modes pfem-$s"; done
fi
# lin: the Krylov iterations of a step (summed over its Newton
# iterations; 0 for a direct solver). us/el: the build phase per element and assembly, build_time /
# (elements x (Newton iterations + 1)): an upper bound of the assembly
# cost per element (it includes the step's set-up: geometry, sparsity).
# slivers: the mesher's dropped slivers per step (median); kept: the
# steps whose tessellations were all kept (Meshing/Reuse Delaunay), of
# all; dev%: the largest relative difference over the steps of the
# monitored displacement (its largest component) from the FEM run of the
# same repetition (mode fem), in percent.
printf "%-7s %-18s %8s %6s %6s %8s %8s %8s %8s %9s %6s %7s %7s %6s\n" size mode DoFs iters lin build solver mesh total "B/DoF" "us/el" slivers kept "dev%"
for size in $sizes; do
  for r in $(seq 1 "$runs"); do
    for mode in $modes; do
      remesh=true; [ $mode = fem ] && remesh=false
      binary="$build/pfem"; [ $mode = pfem-base ] && binary="$PFEM_BASELINE"
      solver=""; [ -n "${PFEM_SOLVERS:-}" ] && solver=${mode#pfem-}
      reuse=true; [ $mode = pfem-noreuse ] && reuse=false
      make_prm "$size" $remesh "$work/$size-$mode-$r.prm" "$solver" $reuse
      launch=""
      [ -n "${PFEM_RANKS:-}" ] && launch="mpirun -np $PFEM_RANKS"
      [ $mode = pfem-np2 ] && launch="mpirun -np 2"
      /usr/bin/time -f "peak_rss_kb %M" -o "$work/$size-$mode-$r.mem" \
        $launch "$binary" "$work/$size-$mode-$r.prm" > "$work/$size-$mode-$r.log"
    done
  done
  for mode in $modes; do
    csvs=$(ls "$work"/out-$size-$mode-[0-9]*/solution.csv)
    dofs=$(grep -o "[0-9]* DoFs" "$work/$size-$mode-1.log" | cut -d' ' -f1)
    # peak RSS: under mpirun, /usr/bin/time sees mpirun itself; the ranks'
    # peaks come from the kernel's accounting of the children (%M is the
    # largest of the process and its waited-for children)
    rss=$(cat "$work"/$size-$mode-[0-9]*.mem | awk '/peak_rss_kb/{print $2}' | sort -g | tail -1)
    usel=$(awk -F, 'FNR==1{for(i=1;i<=NF;i++){if($i=="build_time")b=i; if($i=="elements")e=i; if($i=="newton_iterations")n=i}; next}
      {print 1e6*$b/($e*($n+1))}' $csvs | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}')
    kept=$(awk -F, 'FNR==1{for(i=1;i<=NF;i++) if($i=="tessellated_bodies") c=i; next}
      {n++; if($c==0) k++} END{printf "%d/%d", k, n}' $csvs)
    [ $mode = fem ] && kept=-
    dev=-
    if [ $mode != fem ] && echo " $modes " | grep -q " fem "; then
      dev=$(for r in $(seq 1 "$runs"); do
        paste -d, "$work/out-$size-$mode-$r/solution.csv" "$work/out-$size-fem-$r/solution.csv"
      done | awk -F, -v dim=${size:0:1} '
        /^step/{n=NF/2; for(i=1;i<=n;i++) if($i ~ /^monitor_1_u/) c[++m]=i; next}
        {for(k=1;k<=m;k++){a=$(c[k]); b=$(c[k]+n); if(b<0)b=-b; if(b>big[NR])big[NR]=b}
         for(k=1;k<=m;k++){a=$(c[k]); b=$(c[k]+n); d=a-b; if(d<0)d=-d; if(d>e[NR])e[NR]=d}
         r=100*e[NR]/big[NR]; if(r>w)w=r}
        END{printf "%.2f", w}')
    fi
    printf "%-7s %-18s %8s %6s %6s %8.3f %8.3f %8.3f %8.3f %9.0f %6.2f %7s %7s %6s\n" "$size" "$mode" "$dofs" \
      "$(median_col newton_iterations $csvs)" "$(median_col linear_iterations $csvs)" "$(median_col build_time $csvs)" \
      "$(median_col solver_time $csvs)" "$(median_col mesh_time $csvs)" \
      "$(median_col total_time $csvs)" "$(awk -v k=$rss -v n=$dofs 'BEGIN{print 1024*k/n}')" \
      "$usel" "$(median_col slivers $csvs)" "$kept" "$dev"
  done
  [ -n "${PFEM_SOLVERS:-}" ] && continue
  if [ -n "${PFEM_SPEEDUP:-}" ]; then
    p=$(median_col total_time "$work"/out-$size-pfem-[0-9]*/solution.csv)
    q=$(median_col total_time "$work"/out-$size-pfem-np2-[0-9]*/solution.csv)
    echo "  speed-up of the step on 2 ranks (same run): $(awk -v p=$p -v q=$q 'BEGIN{printf "%.2f", p/q}')"
    continue
  fi
  p=$(median_col total_time "$work"/out-$size-pfem-[0-9]*/solution.csv)
  if [ -n "${PFEM_BASELINE:-}" ]; then
    b=$(median_col total_time "$work"/out-$size-pfem-base-*/solution.csv)
    echo "  PFEM step, this build / baseline (same run): $(awk -v p=$p -v b=$b 'BEGIN{printf "%.3f", p/b}')"
  fi
  f=$(median_col total_time "$work"/out-$size-fem-*/solution.csv)
  echo "  PFEM step / Remesh=false step (initial mesh): $(awk -v p=$p -v f=$f 'BEGIN{printf "%.2f", p/f}')"
  # The same mesh, side by side in the same run: a PFEM step against the
  # FEM work of that step (its total less remeshing and transfer).
  same=$(awk -F, 'FNR==1{for(i=1;i<=NF;i++){if($i=="mesh_time")m=i; if($i=="transfer_time")t=i; if($i=="total_time")T=i}; next}
    {print $T/($T-$m-$t)}' "$work"/out-$size-pfem-[0-9]*/solution.csv | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}')
  echo "  PFEM step / FEM step on the same mesh (same run): $(printf %.2f $same)"
  case $size in
    2d16k)  "$build/bench/remesh_bench" 2 0.0159 "$runs" 2 1 | sed 's/^/  /' ;;
    3d160k) "$build/bench/remesh_bench" 3 0.0148 "$runs" 1 0.4 0.4 | sed 's/^/  /' ;;
    3d400k) "$build/bench/remesh_bench" 3 0.0125 "$runs" 1 0.5 0.5 | sed 's/^/  /' ;;
  esac
done
echo "(work files in $work)"
