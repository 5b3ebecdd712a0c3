// The unit square minus a circle of radius 0.25: outer boundary physical 1, hole physical 2,
// surface physical 3, corner point physical 4.
lc = 0.25;
Point(1) = {0, 0, 0, lc};
Point(2) = {1, 0, 0, lc};
Point(3) = {1, 1, 0, lc};
Point(4) = {0, 1, 0, lc};
Point(5) = {0.5, 0.5, 0, lc};
Point(6) = {0.75, 0.5, 0, lc};
Point(7) = {0.25, 0.5, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6};
Plane Surface(1) = {1, 2};
Physical Curve(1) = {1, 2, 3, 4};
Physical Curve(2) = {5, 6};
Physical Surface(3) = {1};
Physical Point(4) = {1};
