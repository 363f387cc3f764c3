// foam_column: a tall foam column clamped at its bottom (on a bar) and held by
// the gripper at its top: the object of the paper's experiment 2 at the
// paper's scale, where one surface point can be moved ~150 mm. Units: metres.
// Frame M: origin at a bottom corner, x across, y depth (the face y = 0, with
// the markers, faces the camera), z up along the column. The gripper holds the
// top face z = H; the bottom face z = 0 is the static region.
// Rebuild the .msh with ./regenerate.sh (the options below fix the result).
SetFactory("OpenCASCADE");

W = 0.05;   // width along x, m
D = 0.05;   // depth along y, m
H = 0.25;   // height along z, m
If (!Exists(h))
  h = 0.0135; // target element size, m (gives 433 nodes, near the paper's 450)
EndIf  // -setnumber h <size> makes the finer "true" meshes of the simulated world
e = 1e-6;   // bounding-box tolerance, m

Box(1) = {0, 0, 0, W, D, H};

// Marker sites (feature points) on the front face y = 0: two near the top,
// 2 cm apart, and one at mid-height.
Point(1001) = {0.015, 0.0, H - 0.035};
Point(1002) = {0.035, 0.0, H - 0.035};
Point(1003) = {W / 2, 0.0, H / 2};
front[] = Surface In BoundingBox{-e, -e, -e, W + e, e, H + e};
Point{1001, 1002, 1003} In Surface{front[0]};

bottom[] = Surface In BoundingBox{-e, -e, -e, W + e, D + e, e};
grip[] = Surface In BoundingBox{-e, -e, H - e, W + e, D + e, H + e};

Physical Volume("object") = {1};
Physical Surface("manipulated") = {grip[]};
Physical Surface("static") = {bottom[]};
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
