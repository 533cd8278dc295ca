// The disc rim of doc/models/disc_csm_3d.prm with a rounded tip: the
// cross-section (r from R - rw to R, z from -T/2 to T/2, the two outer
// corners rounded by rc) revolved about the disc's axis (cx, cy) from a0
// to a1 degrees. Use it with --set "Body 2/Mesh file=disc_csm_round_3d.geo"
// and rc in the Geometry parameters (doc/validation.md 9.7).
SetFactory("OpenCASCADE");
If (!Exists(R)) R = 0.216; EndIf
If (!Exists(T)) T = 0.02; EndIf
If (!Exists(rw)) rw = 0.01; EndIf
If (!Exists(rc)) rc = 0.003; EndIf
If (!Exists(a0)) a0 = -110; EndIf
If (!Exists(a1)) a1 = -54; EndIf
If (!Exists(cx)) cx = 0; EndIf
If (!Exists(cy)) cy = 0.2085; EndIf
If (!Exists(h)) h = 0.0025; EndIf
Point(1) = {cx + R - rw, cy, -T / 2};
Point(2) = {cx + R - rc, cy, -T / 2};
Point(3) = {cx + R - rc, cy, -T / 2 + rc};
Point(4) = {cx + R, cy, -T / 2 + rc};
Point(5) = {cx + R, cy, T / 2 - rc};
Point(6) = {cx + R - rc, cy, T / 2 - rc};
Point(7) = {cx + R - rc, cy, T / 2};
Point(8) = {cx + R - rw, cy, T / 2};
Line(1) = {1, 2};
Circle(2) = {2, 3, 4};
Line(3) = {4, 5};
Circle(4) = {5, 6, 7};
Line(5) = {7, 8};
Line(6) = {8, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Rotate {{0, 0, 1}, {cx, cy, 0}, a0 * Pi / 180} { Surface{1}; }
out[] = Extrude {{0, 0, 1}, {cx, cy, 0}, (a1 - a0) * Pi / 180} { Surface{1}; };
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Physical Volume("disc", 20) = {out[1]};
Physical Surface("surface", 2) = Boundary{ Volume{out[1]}; };
