// The tool of doc/howto-cutting.md (prm/howto_cut_2d.prm): the carbide tip
// of a drag pick in section, a disk of radius R = 20 mm centred at the
// origin (the input places it with Translation), triangles of size h = 5 mm.
// Physical curve 1: the surface; physical surface 10: the tip.
// Set R and h from the input: Geometry parameters = R = 0.02; h = 0.005
If (!Exists(R)) R = 0.02; EndIf
If (!Exists(h)) h = 0.005; EndIf
Point(1) = {0, 0, 0, h};
Point(2) = {R, 0, 0, h};
Point(3) = {0, R, 0, h};
Point(4) = {-R, 0, 0, h};
Point(5) = {0, -R, 0, h};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("surface", 1) = {1, 2, 3, 4};
Physical Surface("tip", 10) = {1};
