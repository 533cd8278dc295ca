// The rock slice of prm/disc_csm_3d.prm (issue 30 item 2, doc/validation.md
// 9.7): a block L long (x, the cutting direction), H deep (y <= 0, its top
// at y = 0) and from zmin to zmax across (z), with the neighbouring groove
// already cut: a rectangular notch T wide and p deep centred at z = -s
// (a simplification of the previous pass, which leaves a crushed floor and
// broken edges). The disc cuts its groove at z = 0. Tetrahedra of size hf
// in the cutting zone (depth b under the top, from the neighbour's groove
// to beyond this one: the chip between the two and the rock under the
// disc), growing to hc elsewhere. The disc starts in its own imprint: the
// rock inside a cylinder of radius R + g about the disc's axis (cx, cy),
// T + 2 gz wide, is cut away, so that the disc's contact arc starts at the gap g
// (about the contact's rest distance) from the rock, as if it had rolled
// in, instead of striking the block's end face.
SetFactory("OpenCASCADE");
If (!Exists(L)) L = 0.12; EndIf
If (!Exists(H)) H = 0.06; EndIf
If (!Exists(zmin)) zmin = -0.1; EndIf
If (!Exists(zmax)) zmax = 0.04; EndIf
If (!Exists(s)) s = 0.08; EndIf
If (!Exists(T)) T = 0.02; EndIf
If (!Exists(p)) p = 0.0075; EndIf
If (!Exists(b)) b = 0.015; EndIf
If (!Exists(hf)) hf = 0.0025; EndIf
If (!Exists(hc)) hc = 0.01; EndIf
If (!Exists(R)) R = 0.216; EndIf
If (!Exists(g)) g = 0.0008; EndIf
If (!Exists(gz)) gz = 0.002; EndIf
If (!Exists(cx)) cx = 0; EndIf
If (!Exists(cy)) cy = R - p; EndIf
Box(1) = {0, -H, zmin, L, H, zmax - zmin};
Box(2) = {-1, -p, -s - T / 2, L + 2, 1, T};
Cylinder(4) = {cx, cy, -T / 2 - gz, 0, 0, T + 2 * gz, R + g};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2, 4}; Delete; };
Field[1] = Box;
Field[1].VIn = hf;
Field[1].VOut = hc;
Field[1].XMin = -1;
Field[1].XMax = L + 1;
Field[1].YMin = -b;
Field[1].YMax = 1;
Field[1].ZMin = -s + T / 2 - hf;
Field[1].ZMax = T / 2 + 2 * hf;
Field[1].Thickness = 0.02;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Physical Volume("rock", 10) = {3};
Physical Surface("surface", 1) = Boundary{ Volume{3}; };
