# The benchmark input of one size (2d16k 3d160k 3d400k: the paper's Table 1
# sizes) and mode, written to a file: sourced by bench/run.sh and
# bench/output.sh. PFEM_STEPS (default 3) sets the number of steps.
make_prm() { # size remesh file [solver [reuse]]
  local size=$1 remesh=$2 file=$3 dim corner2 h solver steps dt load mon
  local reuse=${5:-true}
  case $size in
    2d16k)  dim=2; corner2="2, 1";          h=0.0159; solver=direct; load="0, -1e6"; mon="2, 0.5" ;;
    3d160k) dim=3; corner2="1, 0.4, 0.4";   h=0.0148; solver=cg-amg; load="0, 0, -1e6"; mon="1, 0.2, 0.2" ;;
    3d400k) dim=3; corner2="1, 0.5, 0.5";   h=0.0125; solver=cg-amg; load="0, 0, -1e6"; mon="1, 0.25, 0.25" ;;
  esac
  [ -n "${4:-}" ] && solver=$4
  local amg="once per step" lintol=""
  case $solver in
    *@every) solver=${solver%@every}; amg="every iteration" ;;
    *@[0-9]*) lintol=${solver#*@}; solver=${solver%@*} ;;
  esac
  local zero="0, 0"; [ $dim = 3 ] && zero="0, 0, 0"
  cat > "$file" <<PRM
set Dimension = $dim
set Number of bodies = 1
set Number of boundary conditions = 2
subsection Time
  set End time = $(awk -v n=${PFEM_STEPS:-3} 'BEGIN{print 0.005 * n}')
  set Time step = 0.005
end
subsection Newton
  set Linear solver = $solver
  set AMG setup = $amg
$([ -n "$lintol" ] && printf '  set Linear tolerance = %s' "$lintol")
end
subsection Meshing
  set Remesh = $remesh
$([ $reuse = false ] && printf '  set Reuse Delaunay = false\n  set Reuse FE space = false')
end
subsection Body 1
  set Geometry = $([ $dim = 2 ] && echo rectangle || echo box)
  set Corner 1 = $zero
  set Corner 2 = $corner2
  set Spacing = $h
  subsection Material
    set Young's modulus = 20.5e9
    set Poisson's ratio = 0.15
    set Density = 2500
    set Rayleigh a2 = 0.001
  end
end
subsection Boundary condition 1
  set Type = fixed
  set Body = 1
  set Region = boundary id(1)
end
subsection Boundary condition 2
  set Type = point load
  set Body = 1
  set Region = boundary id(2)
  set Value = $load
end
subsection Monitor
  set Points = $mon
end
subsection Output
  set Directory = $(dirname "$file")/out-$(basename "$file" .prm)
  set Write VTU = false
  set Progress = false
end
PRM
}

