// The block of sphere_on_block_3d.prm, a quarter (x >= 0, y >= 0; the
// input uses the symmetry planes x = 0 and y = 0) of a 0.2 m x 0.2 m x
// 0.1 m block: x, y in [0, W], z in [-D, 0], W = D = 0.1 m, the top face at
// z = 0 with a mesh node at the origin (under the sphere). Tetrahedra of
// size hf = 1 mm within d0 = 15 mm of the origin, growing linearly to
// hc = 20 mm at d1 = 80 mm.
// Physical surfaces: 1 the bottom, 2 the face x = 0, 3 the face y = 0;
// physical volume 10.
// Regenerate:  gmsh -3 -format msh41 sphere_on_block_3d_block.geo
// (the coarse mesh of tests/validation: add -setnumber hf 0.002).
SetFactory("OpenCASCADE");
If (!Exists(W))  W = 0.1; EndIf
If (!Exists(D))  D = 0.1; EndIf
If (!Exists(hf)) hf = 0.001; EndIf
If (!Exists(hc)) hc = 0.02; EndIf
If (!Exists(d0)) d0 = 0.015; EndIf
If (!Exists(d1)) d1 = 0.08; EndIf
Box(1) = {0, 0, -D, W, W, D};
Field[1] = MathEval;
Field[1].F = Sprintf("min(%g, max(%g, %g + (Sqrt(x*x + y*y + z*z) - %g) * %g))",
                     hc, hf, hf, d0, (hc - hf) / (d1 - d0));
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
e = 1e-6;
Physical Surface("bottom", 1) =
  Surface In BoundingBox{-e, -e, -D - e, W + e, W + e, -D + e};
Physical Surface("x = 0", 2) =
  Surface In BoundingBox{-e, -e, -D - e, e, W + e, e};
Physical Surface("y = 0", 3) =
  Surface In BoundingBox{-e, -e, -D - e, W + e, e, e};
Physical Volume("block", 10) = {1};
