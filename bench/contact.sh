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
# Mode "wear" is the contact problem with every layer's material wearing by
# Archard (k = 1e-6, H = 1e9 Pa) and the top layer a drag-pick tool on the
# layer below it (4 tools by region): the cost of the excavation module,
# compared with "contact" in the same run (issue 11: at most 10 %).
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

make_prm() { # layers file [wear]
  local layers=$1 file=$2 wear=${3:-} b y0 y1 t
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
      if [ -n "$wear" ]; then
        echo "    set Wear coefficient = 1e-6"
        echo "    set Hardness = 1e9"
      fi
      echo "  end"
      if [ -n "$wear" ] && [ "$b" = "$layers" ]; then
        echo "  subsection Wear and excavation"
        echo "    set Excavation law = drag pick"
        echo "    set Excavation coefficient = 1"
        echo "    set Rock hardness = 5e6"
        echo "    set Tools = box(-1, -1; 0.5, 9) | box(0.5, -1; 1, 9) | box(1, -1; 1.5, 9) | box(1.5, -1; 3, 9)"
        echo "  end"
      fi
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
  for mode in contact single wear; do
    layers=4; [ $mode = single ] && layers=1
    make_prm $layers "$work/$mode-$r.prm" "$([ $mode = wear ] && echo wear)"
    # the single block spans the same height without the gaps
    if [ $mode = single ]; then
      sed -i "s/set Corner 2 = 2, 1.000000/set Corner 2 = 2, 1/" "$work/$mode-$r.prm"
    fi
    "$build/pfem" "$work/$mode-$r.prm" > "$work/$mode-$r.log"
  done
done

printf "%-8s %8s %9s %6s %8s %8s %8s %8s\n" mode DoFs contact iters build solver mesh total
for mode in contact single wear; do
  csvs=$(ls "$work"/out-$mode-*/solution.csv)
  dofs=$(grep -o "[0-9]* DoFs" "$work/$mode-1.log" | cut -d' ' -f1)
  particles=$(grep -o "[0-9]* particles" "$work/$mode-1.log" | head -1 | cut -d' ' -f1)
  in_contact=0
  if [ $mode != single ]; then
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
w=$(median_col total_time "$work"/out-wear-*/solution.csv)
echo "  step with contact and wear laws / with contact: $(awk -v c=$c -v w=$w 'BEGIN{printf "%.3f", w/c}')"
# the time of a step outside its named phases: the step modules' hooks
# (wear and excavation among them), statistics and the progress line
other_col() { # files...
  awk -F, 'FNR==1{for(i=1;i<=NF;i++) c[$i]=i; next}
    {print $c["total_time"]-$c["build_time"]-$c["solver_time"]-$c["mesh_time"]-$c["transfer_time"]-$c["output_time"]}' "$@" |
    sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'
}
oc=$(other_col "$work"/out-contact-*/solution.csv)
ow=$(other_col "$work"/out-wear-*/solution.csv)
echo "  time outside the named phases per step: contact $oc s, wear $ow s;"
echo "  the excavation module: $(awk -v a=$oc -v b=$ow -v c=$c 'BEGIN{printf "%.4f s, %.2f %% of a contact step", b-a, 100*(b-a)/c}')"
echo "(work files in $work)"
