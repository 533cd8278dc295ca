// The rock block of prm/chisel_2d.prm (the chisel ladder of issue 30,
// doc/validation.md 9.6): L x H, triangles of size hf in a band of depth b
// under the top surface (where the tool cuts), growing to hc below it.
If (!Exists(L)) L = 0.3; EndIf
If (!Exists(H)) H = 0.1; EndIf
If (!Exists(b)) b = 0.035; EndIf
If (!Exists(hf)) hf = 0.0025; EndIf
If (!Exists(hc)) hc = 0.008; EndIf
Point(1) = {0, 0, 0, hc};
Point(2) = {L, 0, 0, hc};
Point(3) = {L, H, 0, hf};
Point(4) = {0, H, 0, hf};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Field[1] = Box;
Field[1].VIn = hf;
Field[1].VOut = hc;
Field[1].XMin = -1;
Field[1].XMax = L + 1;
Field[1].YMin = H - b;
Field[1].YMax = H + 1;
Field[1].Thickness = 0.03;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Physical Curve("surface", 1) = {1, 2, 3, 4};
Physical Surface("rock", 10) = {1};
