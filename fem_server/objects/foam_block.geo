// foam_block: a rectangular foam block, the first reference object of
// femservo (paper: "two distinct soft objects made of foam", 378 nodes).
// Units: metres. Frame M: origin at a bottom corner, x along the length,
// y across, z up. The gripper holds the end face x = L; the block lies on
// (or is fixed by) the bottom face z = 0.
// Rebuild the .msh with ./regenerate.sh (the options below fix the result).
SetFactory("OpenCASCADE");

L = 0.10;   // length along x, m
W = 0.06;   // width along y, m
H = 0.04;   // height along z, m
Ls = 0.08;  // the static bottom region is x in [0, Ls]: it stays clear of
            // the gripped end face, so no node is both static and manipulated
If (!Exists(h))
  h = 0.0105; // target element size, m (gives 375 nodes, paper: 378)
EndIf  // -setnumber h <size> makes the finer "true" meshes of the simulated world
e = 1e-6;   // bounding-box tolerance, m

Box(1) = {0, 0, 0, L, W, H};
Rectangle(100) = {0, 0, 0, Ls, W};
BooleanFragments{ Volume{1}; Delete; }{ Surface{100}; Delete; }

// Marker sites (feature points): far from the gripper, on the top face
// (two, left and right) and on the far end face (one).
Point(1001) = {0.015, 0.015, H};
Point(1002) = {0.015, 0.045, H};
Point(1003) = {0.0,   0.030, H / 2};
top[] = Surface In BoundingBox{-e, -e, H - e, L + e, W + e, H + e};
far[] = Surface In BoundingBox{-e, -e, -e, e, W + e, H + e};
Point{1001, 1002} In Surface{top[0]};
Point{1003} In Surface{far[0]};

bottom_static[] = Surface In BoundingBox{-e, -e, -e, Ls + e, W + e, e};
grip[] = Surface In BoundingBox{L - e, -e, -e, L + e, W + e, H + e};

Physical Volume("object") = {1};
Physical Surface("manipulated") = {grip[]};
Physical Surface("static") = {bottom_static[]};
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
