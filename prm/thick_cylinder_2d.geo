// Quarter of a thick cylinder's cross-section: a <= r <= b, x, y >= 0,
// a = 0.1 m, b = 0.2 m, triangles, spacing 0.005 m. Area pi (b^2 - a^2) / 4
// = 0.0235619 m^2 (minus the polygonal defect of the arcs).
// Physical curves: 1 inner arc (r = a), 2 outer arc (r = b), 3 the edge on
// y = 0, 4 the edge on x = 0; physical surface 10.
a = 0.1;
b = 0.2;
h = 0.005;
Point(1) = {0, 0, 0, h};
Point(2) = {a, 0, 0, h};
Point(3) = {b, 0, 0, h};
Point(4) = {0, b, 0, h};
Point(5) = {0, a, 0, h};
Line(1) = {2, 3};
Circle(2) = {3, 1, 4};
Line(3) = {4, 5};
Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("inner", 1) = {4};
Physical Curve("outer", 2) = {2};
Physical Curve("y0", 3) = {1};
Physical Curve("x0", 4) = {3};
Physical Surface("section", 10) = {1};
