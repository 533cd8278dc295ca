// The disc of prm/disc_csm_3d.prm (issue 30 item 2): the rim of a
// constant-section disc of radius R and tip width T (along z, centred at
// z = 0), rw deep radially, as the sector of angles a0 .. a1 (degrees from
// +x about +z) that passes through the contact while the disc rolls the
// run's advance: the disc moves rigidly (its hub is not modelled), so only
// the rim that touches the rock is meshed. Centre (cx, cy).
SetFactory("OpenCASCADE");
If (!Exists(R)) R = 0.216; EndIf
If (!Exists(T)) T = 0.02; EndIf
If (!Exists(rw)) rw = 0.01; EndIf
If (!Exists(a0)) a0 = -95; EndIf
If (!Exists(a1)) a1 = -25; EndIf
If (!Exists(cx)) cx = -0.0584; EndIf
If (!Exists(cy)) cy = 0.2085; EndIf
If (!Exists(h)) h = 0.0025; EndIf
Cylinder(1) = {cx, cy, -T / 2, 0, 0, T, R, (a1 - a0) * Pi / 180};
Cylinder(2) = {cx, cy, -T / 2, 0, 0, T, R - rw};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Rotate {{0, 0, 1}, {cx, cy, 0}, a0 * Pi / 180} { Volume{3}; }
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Physical Volume("disc", 20) = {3};
Physical Surface("surface", 2) = Boundary{ Volume{3}; };
