// The tool of prm/chisel_2d.prm (the chisel ladder of issue 30,
// doc/validation.md 9.6), a chisel (drag tool) in section: the tip at the
// origin, the rake face rising at rake angle alpha (degrees) from the
// vertical, leaning in the cutting direction (+x), the clearance face
// falling back at gamma (degrees) from the horizontal; height H, length L;
// triangle size h.
If (!Exists(alpha)) alpha = 0; EndIf
If (!Exists(gamma)) gamma = 10; EndIf
If (!Exists(H)) H = 0.04; EndIf
If (!Exists(L)) L = 0.03; EndIf
If (!Exists(h)) h = 0.001; EndIf
a = alpha * Pi / 180;
g = gamma * Pi / 180;
Point(1) = {0, 0, 0, h};
Point(2) = {H * Tan(a), H, 0, h};
Point(3) = {-L, H, 0, h};
Point(4) = {-L, L * Tan(g), 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("surface", 1) = {1, 2, 3, 4};
Physical Surface("chisel", 10) = {1};
