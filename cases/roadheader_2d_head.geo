// The 2D roadheader's cutting head (cases/roadheader_2d.prm, doc/cases.md):
// a circular centre (radius Rc), the ring around it (to radius R) and n
// picks on the ring, trapezoids from a base of half-width wb on the ring to
// a tip of half-width wt at radius Rt. The first pick points straight down.
// The paper gives this geometry only in its Fig. 16: these dimensions are
// ours, chosen for a head of about 1 m across cutting a 3 m wide block.
//
// Physical surfaces: 1 the centre, 2 the ring, 11 .. 10 + n the picks
// (Body/Wear and excavation/Tools = physical group(11) | ...). A node on the
// base of a pick belongs to the ring (the lower group).
// Parameters (Body/Geometry parameters): n, the mesh size h, the centre
// (cx, cy).
DefineConstant[ n = 12, h = 0.017, cx = 0, cy = 0.49 ];
Rc = 0.25;
R  = 0.40;
Rt = 0.48;
wb = 0.035 / R;  // half-angle of a pick's base on the ring
wt = 0.015 / Rt; // half-angle of its tip

Point(1) = {cx, cy, 0, h};
Point(2) = {cx + Rc, cy, 0, h};
Point(3) = {cx, cy + Rc, 0, h};
Point(4) = {cx - Rc, cy, 0, h};
Point(5) = {cx, cy - Rc, 0, h};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

For k In {0 : n - 1}
  th = -Pi / 2 + 2 * Pi * k / n;
  b1 = newp; Point(b1) = {cx + R * Cos(th - wb), cy + R * Sin(th - wb), 0, h};
  b2 = newp; Point(b2) = {cx + R * Cos(th + wb), cy + R * Sin(th + wb), 0, h};
  t1 = newp; Point(t1) = {cx + Rt * Cos(th - wt), cy + Rt * Sin(th - wt), 0, h};
  t2 = newp; Point(t2) = {cx + Rt * Cos(th + wt), cy + Rt * Sin(th + wt), 0, h};
  base[k] = newl; Circle(base[k]) = {b1, 1, b2};
  l1 = newl; Line(l1) = {b1, t1};
  l2 = newl; Line(l2) = {t1, t2};
  l3 = newl; Line(l3) = {t2, b2};
  loop = newll; Curve Loop(loop) = {l1, l2, l3, -base[k]};
  tooth[k] = news; Plane Surface(tooth[k]) = {loop};
  first[k] = b1;
  last[k] = b2;
EndFor

// the ring's outer boundary: the bases of the picks and the arcs between
outer[] = {};
For k In {0 : n - 1}
  g = newl; Circle(g) = {last[k], 1, first[(k + 1) % n]};
  outer[] += {base[k], g};
EndFor
ringloop = newll; Curve Loop(ringloop) = outer[];
ring = news; Plane Surface(ring) = {ringloop, 1};

Physical Surface(1) = {1};
Physical Surface(2) = {ring};
For k In {0 : n - 1}
  Physical Surface(11 + k) = {tooth[k]};
EndFor
