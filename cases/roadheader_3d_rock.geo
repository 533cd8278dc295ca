// The rock block of the 3D roadheader (cases/roadheader_3d.prm,
// doc/cases.md): the block x0 < x < x1, -B < y < B, -D < z < 0 behind the
// face z = 0, meshed unstructured. The size is hf in the zone the head
// cuts (|y| < yc, xa < x < xb, z > -dc) and grows to hb over a
// transition of width t outside it.
//
// Why unstructured: a regular lattice of particles (Geometry = box) has
// cospherical cubes that CGAL splits differently at every new
// tessellation; once particles leave the rock and the tessellation is no
// longer reused, tens of thousands of slivers are dropped per step and the
// elements next to them invert (doc/cases.md, the third attempt).
//
// Parameters (Body/Geometry parameters): hf, hb, t, the cut zone xa, xb,
// yc, dc, and the block x0, x1, B, D. The defaults are the full case's:
// 35 824 nodes (the lattice at 0.05 m it replaces had 36 941).
// Physical surfaces numbered as Geometry = box numbers a box's faces
// (Boundary condition/Region = boundary id(N)): 1 x = x0, 2 x = x1, 3 the
// base y = -B, 4 the top y = B, 5 the back z = -D, 6 the face z = 0.
// Physical volume 1: the block.
SetFactory("OpenCASCADE");
DefineConstant[ hf = 0.03, hb = 0.06, t = 0.3, xa = -0.55, xb = 0.75,
                yc = 0.55, dc = 0.3, x0 = -1.0, x1 = 1.6, B = 1.0, D = 0.8 ];
Box(1) = {x0, -B, -D, x1 - x0, 2 * B, D};
e = 1e-6;
Physical Volume(1) = {1};
Physical Surface(1) = Surface In BoundingBox{x0 - e, -B - e, -D - e, x0 + e, B + e, e};
Physical Surface(2) = Surface In BoundingBox{x1 - e, -B - e, -D - e, x1 + e, B + e, e};
Physical Surface(3) = Surface In BoundingBox{x0 - e, -B - e, -D - e, x1 + e, -B + e, e};
Physical Surface(4) = Surface In BoundingBox{x0 - e, B - e, -D - e, x1 + e, B + e, e};
Physical Surface(5) = Surface In BoundingBox{x0 - e, -B - e, -D - e, x1 + e, B + e, -D + e};
Physical Surface(6) = Surface In BoundingBox{x0 - e, -B - e, -e, x1 + e, B + e, e};
Mesh.MeshSizeMin = hf;
Mesh.MeshSizeMax = hb;
Field[1] = Box;
Field[1].VIn = hf;
Field[1].VOut = hb;
Field[1].XMin = xa;
Field[1].XMax = xb;
Field[1].YMin = -yc;
Field[1].YMax = yc;
Field[1].ZMin = -dc;
Field[1].ZMax = 1;
Field[1].Thickness = t;
Background Field = 1;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
