// The cylinder of cylinder_on_block_2d.prm: a disk of radius R = 0.1 m,
// its lowest point (the first contact point, a mesh node) at the origin,
// the centre at (0, R). Triangles of size hf = 1 mm within d0 = 20 mm of
// the lowest point, growing linearly to hc = 10 mm at d1 = 80 mm.
// Physical curves: 1 the surface, 2 the top arc (within 10 deg of the top,
// where the load acts); physical surface 10.
// Regenerate:  gmsh -2 -format msh41 cylinder_on_block_2d_cylinder.geo
// (the coarse mesh of tests/validation: add -setnumber hf 0.002).
If (!Exists(R))  R = 0.1; EndIf
If (!Exists(hf)) hf = 0.001; EndIf
If (!Exists(hc)) hc = 0.01; EndIf
If (!Exists(d0)) d0 = 0.02; EndIf
If (!Exists(d1)) d1 = 0.08; EndIf
s = R * Sin(10 * Pi / 180);
c = R * Cos(10 * Pi / 180);
Point(1) = {0, R, 0, hc};       // centre
Point(2) = {0, 0, 0, hf};       // lowest point
Point(3) = {R, R, 0, hc};
Point(4) = {s, R + c, 0, hc};   // the top arc
Point(5) = {0, 2 * R, 0, hc};
Point(6) = {-s, R + c, 0, hc};
Point(7) = {-R, R, 0, hc};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 6};
Circle(5) = {6, 1, 7};
Circle(6) = {7, 1, 2};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Field[1] = Distance;
Field[1].PointsList = {2};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = hf;
Field[2].SizeMax = hc;
Field[2].DistMin = d0;
Field[2].DistMax = d1;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Physical Curve("surface", 1) = {1, 2, 5, 6};
Physical Curve("top", 2) = {3, 4};
Physical Surface("cylinder", 10) = {1};
