// The 3D roadheader's cutting head (cases/roadheader_3d.prm, doc/cases.md): a
// cylindrical drum of radius R and length L about the machine axis z, its
// front face at z = z0, carrying n picks (cones of base radius rb and
// height hp, normal to the drum) on a helix of `turns` turns over the
// lateral surface, and nf picks on the front face (the nose), pointing
// along -z at radii 0.22 and 0.30 m in turn, 360/nf degrees apart from
// 22.5 degrees (clear of the driven core |x|, |y| < 0.15 m): they cut the
// face ahead of the drum while it sumps. The paper gives the head only in
// its Fig. 20; the dimensions are ours: a head of 0.8 m across, 0.6 m
// long, 42 + 8 = 50 picks (§5.2's number).
//
// One volume (the drum fused with the picks, OpenCASCADE); physical volume
// 1. The centre (Table 2's "roadheader center") is the core of the drum, a
// material region of the input, and the picks are told apart by regions of
// the input (their tips), not by groups: a fused volume has one group.
// Parameters (Body/Geometry parameters): n, nf, h (mesh size), z0, rt (the
// radius of the picks' flat tips).
SetFactory("OpenCASCADE");
DefineConstant[ n = 42, nf = 8, h = 0.04, z0 = 0.14, turns = 2.5, rt = 0.015 ];
R  = 0.35;
L  = 0.6;
rb = 0.035;
hp = 0.09;

drum = newv;
Cylinder(drum) = {0, 0, z0, 0, 0, L, R};
picks[] = {};
For k In {0 : n - 1}
  s  = (k + 0.5) / n;                 // along the drum, front first
  th = 2 * Pi * turns * s;
  zc = z0 + 0.08 + s * (L - 0.16);
  c  = newv;
  // a cone from inside the drum (0.02 m deep) out to its tip
  Cone(c) = {(R - 0.02) * Cos(th), (R - 0.02) * Sin(th), zc,
             (hp + 0.02) * Cos(th), (hp + 0.02) * Sin(th), 0, rb, rt};
  picks[] += {c};
EndFor
For k In {0 : nf - 1}
  th = Pi / 8 + 2 * Pi * k / nf;
  rf = 0.22 + 0.08 * (k % 2);
  c  = newv;
  // from 0.02 m inside the drum's front out to the tip, along -z
  Cone(c) = {rf * Cos(th), rf * Sin(th), z0 + 0.02,
             0, 0, -(hp + 0.02), rb, rt};
  picks[] += {c};
EndFor
head[] = BooleanUnion{ Volume{drum}; Delete; }{ Volume{picks[]}; Delete; };
Physical Volume(1) = {head[]};
Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromCurvature = 0;
