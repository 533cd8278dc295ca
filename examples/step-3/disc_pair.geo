// Two disc cutters on one axle (examples/step-3): the building block of a
// TBM head's cutting pattern. Each disc is a constant-section disc of
// radius R and edge width w (a cylinder along z); the two run at spacing s
// (centre to centre), joined by an axle of radius ra between them. The axle
// stays above the rock for any penetration below R - ra.
//
// Parameters (Body/Geometry parameters): R, w, s, ra, the mesh size h and
// the axle's centre (cx, cy); the axle is the line x = cx, y = cy.
// Physical volume 1: the whole (the tools are told apart by region in the
// input).
SetFactory("OpenCASCADE");
DefineConstant[ R = 0.1, w = 0.02, s = 0.08, ra = 0.03, h = 0.01,
                cx = -0.06, cy = 0.09 ];
Cylinder(1) = {cx, cy, -s / 2 - w / 2, 0, 0, w, R};
Cylinder(2) = {cx, cy, s / 2 - w / 2, 0, 0, w, R};
Cylinder(3) = {cx, cy, -s / 2, 0, 0, s, ra};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Mesh.MeshSizeMin = h / 2;
Mesh.MeshSizeMax = h;
Physical Volume(1) = {4};
Physical Surface(1) = Boundary{ Volume{4}; };
