// The sphere of sphere_on_block_3d.prm, a quarter (x >= 0, y >= 0; the
// input uses the symmetry planes x = 0 and y = 0): radius R = 0.1 m, its
// lowest point (the first contact point, a mesh node) at the origin, the
// centre at (0, 0, R). Tetrahedra of size hf = 1 mm within d0 = 15 mm of
// the lowest point, growing linearly to hc = 20 mm at d1 = 80 mm.
// Physical surfaces: 1 the spherical surface, 2 the face x = 0, 3 the face
// y = 0; physical volume 10.
// Regenerate:  gmsh -3 -format msh41 sphere_on_block_3d_sphere.geo
// (the coarse mesh of tests/validation: add -setnumber hf 0.002).
SetFactory("OpenCASCADE");
If (!Exists(R))  R = 0.1; EndIf
If (!Exists(hf)) hf = 0.001; EndIf
If (!Exists(hc)) hc = 0.02; EndIf
If (!Exists(d0)) d0 = 0.015; EndIf
If (!Exists(d1)) d1 = 0.08; EndIf
Sphere(1) = {0, 0, R, R, -Pi/2, Pi/2, Pi/2};
Field[1] = MathEval;
Field[1].F = Sprintf("min(%g, max(%g, %g + (Sqrt(x*x + y*y + z*z) - %g) * %g))",
                     hc, hf, hf, d0, (hc - hf) / (d1 - d0));
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
e = 1e-6;
sx() = Surface In BoundingBox{-e, -e, -e, e, R + e, 2 * R + e};
sy() = Surface In BoundingBox{-e, -e, -e, R + e, e, 2 * R + e};
all() = Boundary{Volume{1};};
Physical Surface("sphere", 1) = {all()};
Physical Surface("sphere", 1) -= {sx(), sy()};
Physical Surface("x = 0", 2) = {sx()};
Physical Surface("y = 0", 3) = {sy()};
Physical Volume("sphere", 10) = {1};
