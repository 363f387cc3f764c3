// foam_arch: a foam arch (a block with a half-cylindrical tunnel cut from
// its bottom, standing on two feet), the second reference object of femservo
// (paper: "two distinct soft objects ... with different topology", 450 nodes).
// Units: metres. Frame M: origin at the bottom corner of the left foot, x
// along the length, y across (the tunnel axis), z up. The gripper holds the
// right end face x = L; the bottom of the left foot is the static region.
// Rebuild the .msh with ./regenerate.sh (the options below fix the result).
SetFactory("OpenCASCADE");

L = 0.12;   // length along x, m
W = 0.05;   // width along y (tunnel axis), m
H = 0.06;   // height along z, m
R = 0.03;   // tunnel radius, m; its axis is (L/2, y, 0)
If (!Exists(h))
  h = 0.0109; // target element size, m (gives 444 nodes, paper: 450)
EndIf  // -setnumber h <size> makes the finer "true" meshes of the simulated world
e = 1e-6;   // bounding-box tolerance, m

Box(1) = {0, 0, 0, L, W, H};
Cylinder(2) = {L / 2, 0, 0, 0, W, 0, R};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

// Marker sites (feature points): on the top above the tunnel (two, left and
// right) and on the far end face (one), away from the gripped end face.
Point(1001) = {L / 2, 0.015, H};
Point(1002) = {L / 2, 0.035, H};
Point(1003) = {0.0, W / 2, H / 2};
top[] = Surface In BoundingBox{-e, -e, H - e, L + e, W + e, H + e};
far[] = Surface In BoundingBox{-e, -e, -e, e, W + e, H + e};
Point{1001, 1002} In Surface{top[0]};
Point{1003} In Surface{far[0]};

left_foot[] = Surface In BoundingBox{-e, -e, -e, L / 2 - R + e, W + e, e};
grip[] = Surface In BoundingBox{L - e, -e, -e, L + e, W + e, H + e};

Physical Volume("object") = {3};
Physical Surface("manipulated") = {grip[]};
Physical Surface("static") = {left_foot[]};
Physical Point("feature") = {1001, 1002, 1003};
Physical Point("feature_1") = {1001};
Physical Point("feature_2") = {1002};
Physical Point("feature_3") = {1003};

Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 6;     // Frontal-Delaunay 2D
Mesh.Algorithm3D = 1;   // Delaunay 3D
Mesh.RandomSeed = 1;
Mesh.Optimize = 1;
Mesh.ElementOrder = 1;
General.NumThreads = 1;
