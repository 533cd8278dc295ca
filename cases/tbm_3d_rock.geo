// The rock block of the 3D TBM (cases/tbm_3d.prm, doc/cases.md): a block
// of L x 2B x 2B behind the face x = 0, meshed finer in the excavation
// zone: the size is hf within df of the face and grows linearly to hb at
// the back.
//
// Parameters (Body/Geometry parameters): hf, hb, df, and the block's depth L
// and half-width B.
// Physical surfaces (Boundary condition/Region = boundary id(N)): 1 the
// face x = 0, 2 the back x = L, 3 the base y = -B, 4 the top y = B, 5 and 6
// the sides z = -B and z = B. Physical volume 1: the block.
SetFactory("OpenCASCADE");
DefineConstant[ hf = 0.03, hb = 0.12, df = 0.06, L = 0.5, B = 1.0 ];
Box(1) = {0, -B, -B, L, 2 * B, 2 * B};
e = 1e-6;
Physical Volume(1) = {1};
Physical Surface(1) = Surface In BoundingBox{-e, -B - e, -B - e, e, B + e, B + e};
Physical Surface(2) = Surface In BoundingBox{L - e, -B - e, -B - e, L + e, B + e, B + e};
Physical Surface(3) = Surface In BoundingBox{-e, -B - e, -B - e, L + e, -B + e, B + e};
Physical Surface(4) = Surface In BoundingBox{-e, B - e, -B - e, L + e, B + e, B + e};
Physical Surface(5) = Surface In BoundingBox{-e, -B - e, -B - e, L + e, B + e, -B + e};
Physical Surface(6) = Surface In BoundingBox{-e, -B - e, B - e, L + e, B + e, B + e};
Mesh.MeshSizeMin = hf;
Mesh.MeshSizeMax = hb;
Field[1] = MathEval;
Field[1].F = Sprintf("%g + (%g - %g) * Min(1, Max(0, (x - %g) / (%g - %g)))",
                     hf, hb, hf, df, L, df);
Background Field = 1;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
