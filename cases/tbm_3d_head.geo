// The 3D TBM's cutting head (cases/tbm_3d.prm, doc/cases.md): a small
// hard-rock head of the paper's §5.3 (Figs. 23-24). The paper shows this
// geometry only in its figures; these dimensions are ours.
//
// The machine axis is x; the head advances along +x into the rock face
// x = 0. From the back:
// - the rear support: a cylinder of radius Rs, from x = xw - tw - ls to
//   x = xw - tw (the driven part, Table 3's "TBM rear support");
// - the wheel: a cylinder of radius Rw from x = xw - tw to its front face
//   x = xw (Table 3's "TBM cutting head");
// - n disc cutters fixed on the front face (they slide on the rock with
//   the head, as in the paper's model; they do not turn on their own
//   axles). Each is a constant-section disc of radius rd and edge width w,
//   its axle radial, on a track of radius r[k] at the angle th[k] (deg)
//   about x, tilted outward by be[k] (deg) about the track's tangent (the
//   gauge discs). Every disc's tip is at x = tip, the gap to the face.
//
// The layout: face discs on tracks 0.05 ... 0.61 m at the spacing s =
// 0.08 m (the first is the centre disc, its edge 0.04 m from the axis),
// placed at 144 deg from one another (a double spiral) so that no two
// discs come closer than 0.099 m; two gauge discs at 0.66 and 0.69 m tilted
// by 20 and 35 deg cut the tunnel's gauge, a bore of about 1.5 m.
//
// Parameters (Body/Geometry parameters): the mesh sizes hd (discs) and hw
// (wheel and support), the gap tip.
// Physical volume 1: the whole head (a single volume). The discs are told
// apart as tools by region in the input (a ball about each disc centre,
// cases/tbm_3d.prm); the rear support by a material region.
SetFactory("OpenCASCADE");
DefineConstant[ hd = 0.02, hw = 0.06, tip = -0.01 ];
rd = 0.1;   // disc radius (a 200 mm disc)
w  = 0.02;  // edge width
Rw = 0.70;  // wheel radius
tw = 0.15;  // wheel thickness
xw = -0.07; // the wheel's front face
Rs = 0.30;  // rear support radius
ls = 0.25;  // rear support length
r[]  = {0.05, 0.13, 0.21, 0.29, 0.37, 0.45, 0.53, 0.61, 0.66, 0.69};
th[] = {0, 144, 288, 72, 216, 0, 144, 288, 72, 216};
be[] = {0, 0, 0, 0, 0, 0, 0, 0, 20, 35};
n = #r[];

Cylinder(1) = {xw - tw, 0, 0, tw, 0, 0, Rw};
Cylinder(2) = {xw - tw - ls, 0, 0, ls, 0, 0, Rs};
discs[] = {};
For k In {0 : n - 1}
  t = th[k] * Pi / 180;
  b = be[k] * Pi / 180;
  // centre so that the tilted disc's foremost point (its edge's corner)
  // is at x = tip
  xc = tip - rd * Cos(b) - w / 2 * Sin(b);
  yc = r[k] * Cos(t);
  zc = r[k] * Sin(t);
  v = 10 + k;
  Cylinder(v) = {xc, yc - w / 2 * Cos(t), zc - w / 2 * Sin(t),
                 0, w * Cos(t), w * Sin(t), rd};
  If (be[k] != 0)
    // lean outward: about the tangent (0, -sin t, cos t) through the centre
    Rotate{ {0, -Sin(t), Cos(t)}, {xc, yc, zc}, b } { Volume{v}; }
  EndIf
  discs[] += {v};
EndFor
head() = BooleanUnion{ Volume{1}; Delete; }{ Volume{2, discs[]}; Delete; };

// the discs finer than the wheel: the size at a point is hd within 0.12 m
// of a disc centre's track, hw elsewhere
Mesh.MeshSizeMin = hd;
Mesh.MeshSizeMax = hw;
Field[1] = MathEval;
Field[1].F = Sprintf("%g + (%g - %g) * Min(1, Max(0, (%g - x) / 0.12))",
                     hd, hw, hd, xw);
Background Field = 1;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Physical Volume(1) = {head()};
Physical Surface(1) = Boundary{ Volume{head()}; };
