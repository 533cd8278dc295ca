#!/usr/bin/env bash
# The cost of contact (issue 3): the 2D 16k-DoF problem of bench/run.sh
# (a 2 m x 1 m rock block, h = 0.0159 m) cut into four layers stacked with a
# gap of 0.8 prior gaps, so that about 10 % of the particles are contact
# particles, against the same block in one piece; both quasi-static under
# the same top traction. Runs alternate; medians over steps and runs of the
# Table-1 columns (build, solver, mesh time per step) and of the step time,
# and the ratio with / without contact.
#
#   bench/contact.sh [runs]
#
# Needs a Release build in build/ (scripts/pfem-setup run).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PFEM_BUILD_DIR:-$root/build}
runs=${1:-3}
work=$(mktemp -d /tmp/pfem-bench-contact.XXXX)
cmake --build "$build" --target pfem -j "${PFEM_JOBS:-2}" >/dev/null

h=0.0159
# prior gap = 0.5 x the median alpha size (1.16 h for this lattice, measured)
gap=$(awk -v h=$h 'BEGIN{printf "%.6f", 0.8 * 0.5 * 1.16 * h}')

make_prm() { # layers file
  local layers=$1 file=$2 b y0 y1 t
  t=$(awk -v n="$layers" 'BEGIN{printf "%.6f", 1.0 / n}')
  {
    echo "set Dimension = 2"
    echo "set Number of bodies = $layers"
    echo "set Number of boundary conditions = 3"
    echo "subsection Time"
    echo "  set End time = 0.4"
    echo "  set Time step = 0.1"
    echo "end"
    echo "subsection Time integration"
    echo "  set Quasi-static = true"
    echo "end"
    echo "subsection Contact"
    echo "  set Static friction coefficient = 0.3"
    echo "  set Dynamic friction coefficient = 0.25"
    echo "end"
    for b in $(seq 1 "$layers"); do
      y0=$(awk -v b="$b" -v t="$t" -v g="$gap" 'BEGIN{printf "%.6f", (b-1)*(t+g)}')
      y1=$(awk -v y="$y0" -v t="$t" 'BEGIN{printf "%.6f", y+t}')
      echo "subsection Body $b"
      echo "  set Name = layer$b"
      echo "  set Geometry = rectangle"
      echo "  set Corner 1 = 0, $y0"
      echo "  set Corner 2 = 2, $y1"
      echo "  set Spacing = $h"
      echo "  subsection Material"
      echo "    set Young's modulus = 20.5e9"
      echo "    set Poisson's ratio = 0.15"
      echo "    set Density = 2500"
      echo "  end"
      echo "end"
    done
    echo "subsection Boundary condition 1"
    echo "  set Type = fixed"
    echo "  set Body = layer1"
    echo "  set Region = box(-1, -0.001; 3, 0.001)"
    echo "  set Components = y"
    echo "end"
    echo "subsection Boundary condition 2"
    echo "  set Type = fixed"
    echo "  set Body = layer1"
    echo "  set Region = box(-0.001, -0.001; 0.001, 0.001)"
    echo "  set Components = x"
    echo "end"
    echo "subsection Boundary condition 3"
    echo "  set Type = traction"
    echo "  set Body = layer$layers"
    echo "  set Region = box(-1, $(awk -v y="$y1" -v h=$h 'BEGIN{print y - 0.5 * h}'); 3, 2)"
    echo "  set Value = 0, -1e6"
    echo "  set Ramp time = 0.4"
    echo "end"
    echo "subsection Output"
    echo "  set Directory = $(dirname "$file")/out-$(basename "$file" .prm)"
    echo "  set Write VTU = false"
    echo "  set Progress = false"
    echo "end"
  } > "$file"
}

median_col() { # column file...
  local col=$1; shift
  awk -F, -v name="$col" 'FNR==1{for(i=1;i<=NF;i++) if($i==name) c=i; next}
    {print $c}' "$@" | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'
}

for r in $(seq 1 "$runs"); do
  for mode in contact single; do
    layers=4; [ $mode = single ] && layers=1
    make_prm $layers "$work/$mode-$r.prm"
    # the single block spans the same height without the gaps
    if [ $mode = single ]; then
      sed -i "s/set Corner 2 = 2, 1.000000/set Corner 2 = 2, 1/" "$work/$mode-$r.prm"
    fi
    "$build/pfem" "$work/$mode-$r.prm" > "$work/$mode-$r.log"
  done
done

printf "%-8s %8s %9s %6s %8s %8s %8s %8s\n" mode DoFs contact iters build solver mesh total
for mode in contact single; do
  csvs=$(ls "$work"/out-$mode-*/solution.csv)
  dofs=$(grep -o "[0-9]* DoFs" "$work/$mode-1.log" | cut -d' ' -f1)
  particles=$(grep -o "[0-9]* particles" "$work/$mode-1.log" | cut -d' ' -f1)
  in_contact=0
  if [ $mode = contact ]; then
    # contact particles: the facing surface rows of the three interfaces
    in_contact=$(awk -v h=$h 'BEGIN{printf "%d", 3 * 2 * (2 / h + 1)}')
  fi
  printf "%-8s %8s %8.1f%% %6s %8.3f %8.3f %8.3f %8.3f\n" "$mode" "$dofs" \
    "$(awk -v c=$in_contact -v p=$particles 'BEGIN{print 100*c/p}')" \
    "$(median_col newton_iterations $csvs)" "$(median_col build_time $csvs)" \
    "$(median_col solver_time $csvs)" "$(median_col mesh_time $csvs)" \
    "$(median_col total_time $csvs)"
done
c=$(median_col total_time "$work"/out-contact-*/solution.csv)
s=$(median_col total_time "$work"/out-single-*/solution.csv)
echo "  step with contact / step without: $(awk -v c=$c -v s=$s 'BEGIN{printf "%.2f", c/s}')"
echo "(work files in $work)"
