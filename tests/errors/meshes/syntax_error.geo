// A broken Gmsh geometry (tests/errors/geo_syntax_error.prm): the brace of
// Point 1 is not closed.
Point(1) = {0, 0, 0, 0.1;
