// The block of cylinder_on_block_2d.prm: 0.4 m x 0.2 m (x in [-W, W],
// y in [-D, 0]), W = D = 0.2 m, the top surface at y = 0 with a mesh node
// at the origin (under the cylinder). Triangles of size hf = 1 mm within
// d0 = 20 mm of the origin, growing linearly to hc = 10 mm at d1 = 80 mm
// (and to 2 hc at the bottom).
// Physical curves: 1 the bottom, 2 the sides, 3 the top; surface 10.
// Regenerate:  gmsh -2 -format msh41 cylinder_on_block_2d_block.geo
// (the coarse mesh of tests/validation: add -setnumber hf 0.002).
If (!Exists(W))  W = 0.2; EndIf
If (!Exists(D))  D = 0.2; EndIf
If (!Exists(hf)) hf = 0.001; EndIf
If (!Exists(hc)) hc = 0.01; EndIf
If (!Exists(d0)) d0 = 0.02; EndIf
If (!Exists(d1)) d1 = 0.08; EndIf
Point(1) = {-W, -D, 0, 2 * hc};
Point(2) = {W, -D, 0, 2 * hc};
Point(3) = {W, 0, 0, hc};
Point(4) = {0, 0, 0, hf};
Point(5) = {-W, 0, 0, hc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 1};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Field[1] = Distance;
Field[1].PointsList = {4};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = hf;
Field[2].SizeMax = hc;
Field[2].DistMin = d0;
Field[2].DistMax = d1;
Field[3] = MathEval;
Field[3].F = Sprintf("%g - %g * y", hc, hc / D);
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Physical Curve("bottom", 1) = {1};
Physical Curve("sides", 2) = {2, 5};
Physical Curve("top", 3) = {3, 4};
Physical Surface("block", 10) = {1};
