// A 0.1 m x 0.05 m slider in two halves, triangles, spacing 0.01 m:
// physical surface 1 the left half (x < 0.05), 2 the right half. Used by
// tests/validation/test_wear_slider.cc (tools by physical group).
h = 0.01;
Point(1) = {0, 0, 0, h};
Point(2) = {0.05, 0, 0, h};
Point(3) = {0.1, 0, 0, h};
Point(4) = {0.1, 0.05, 0, h};
Point(5) = {0.05, 0.05, 0, h};
Point(6) = {0, 0.05, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6};
Curve Loop(2) = {2, 3, 4, -7};
Plane Surface(1) = {1};
Plane Surface(2) = {2};
Physical Surface("left", 1) = {1};
Physical Surface("right", 2) = {2};
