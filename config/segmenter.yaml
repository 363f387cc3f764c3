# segmenter: CAMERA_RGBD -> OBJECT_CLOUD. Every key is optional; the values
# below are the defaults (perception/README.md says what each stage does).
hsv: {h_min: 5, h_max: 30, s_min: 120, s_max: 255, v_min: 40, v_max: 255}  # OpenCV 8-bit HSV; h_min > h_max wraps through 0
open_px: 3                  # morphological opening kernel, px (0: none)
close_px: 5                 # closing kernel, px (0: none)
min_depth: 0.2              # m, depth outside [min_depth, max_depth] is ignored
max_depth: 3.0              # m
# Statistical outlier removal on the pixel grid, before the voxel grid: a
# point's mean distance to its K nearest points among the (2 w + 1)^2 pixels
# around it; outlier above mean + ratio std of the frame (estimated twice,
# the second time without the first estimate's outliers). Fewer than K valid
# pixels in the window: isolated, an outlier.
outlier_window_px: 2        # w, in [1, 4]
outlier_neighbours: 8       # K, in [0, (2 w + 1)^2 - 1] (0: no outlier removal)
outlier_std_ratio: 2.0      # in [0.1, 10]
voxel_leaf: 0.006           # m, PCL VoxelGrid leaf (0: no down-sampling)
pcd_dir: ""                 # write every pcd_every-th cloud as <pcd_dir>/cloud_<seq>.pcd ("" = never)
pcd_every: 1
